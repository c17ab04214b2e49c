//! What an optimization reports of its own convergence and certainty (docs/optimization.md):
//! the set stop rule (`min_improvement`), convergence.png / .svg built from history.csv, the
//! generation each run came within 1 % of its final best, and the run-to-run spread of the
//! last set's best gaits in summary.yaml.

use gaitsim::analysis::spread::{measure_spread, Stats, SPREAD_MEASURES};
use gaitsim::io::par::{RestartStd, Seed, SeedOptions};
use gaitsim::optim::protocol::{score, Progress, Settings};
use gaitsim::results::convergence::{convergence_of, series_from_history, RunSeries};
use gaitsim::results::{optimize_into, Summary};
use gaitsim::scenario::{self, Scenario};
use std::collections::BTreeSet;
use std::path::Path;

fn smoke(duration: f64) -> Scenario {
    let mut sc = scenario::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/smoke.yaml")).unwrap();
    sc.simulation.duration = duration;
    sc
}

fn settings(max_generations: usize, max_sets: usize, min_improvement: f64) -> Settings {
    Settings { runs: 2, max_generations, max_sets, min_improvement, lambda: Some(8), mu: Some(4), seed: 5, threads: 2, quiet: true,
        stop_after: None, seeding: SeedOptions::default(), restart_std: RestartStd::Previous, active_cma: false }
}

/// Optimize `sc` from its declared means into a fresh folder with `st`; the folder and its summary.yaml.
fn optimized(sc: &Scenario, st: &Settings, tag: &str) -> (crate::common::Scratch, Summary) {
    optimized_from(sc, st, &Seed::declared(&sc.params), tag)
}

fn optimized_from(sc: &Scenario, st: &Settings, seed: &Seed, tag: &str) -> (crate::common::Scratch, Summary) {
    let dir = crate::common::Scratch::new(&format!("conv-{tag}"));
    let o = optimize_into(sc, st, &dir, Progress::start(sc, st, seed), |_| {}).unwrap();
    assert!(o.progress.finished);
    let s = Summary::read(&dir.join("summary.yaml")).unwrap();
    (dir, s)
}

/// The sets history.csv holds rows of.
fn sets_run(dir: &Path) -> BTreeSet<usize> {
    std::fs::read_to_string(dir.join("history.csv")).unwrap().lines().skip(1).map(|l| l.split(',').next().unwrap().parse().unwrap()).collect()
}

/// Lowest J in history.csv's rows of sets up to `set`.
fn best_through(dir: &Path, set: usize) -> f64 {
    std::fs::read_to_string(dir.join("history.csv")).unwrap().lines().skip(1).filter_map(|l| {
        let c: Vec<&str> = l.split(',').collect();
        (c[0].parse::<usize>().unwrap() <= set).then(|| c[4].parse::<f64>().unwrap())
    }).fold(f64::INFINITY, f64::min)
}

/// Ong et al.'s rule: a set whose best is not at least `min_improvement` better than the
/// previous set's ends the optimization; one that is goes on. The threshold is placed just
/// above and just below what set 2 actually improved, and at the paper's 5 % and at 99 %.
#[test]
fn a_set_that_improves_by_less_than_min_improvement_is_the_last() {
    let sc = smoke(0.6);
    let paper = settings(2, 3, 0.05);
    let (a, sa) = optimized(&sc, &paper, "paper");
    // set 1's best includes the starting point, which the protocol evaluates before set 1
    let start = score(&sc, &Seed::declared(&sc.params).mean).cost;
    let (b1, b2) = (best_through(&a, 1).min(start), best_through(&a, 2).min(start));
    let improvement = 1.0 - b2 / b1;
    assert!(improvement > 0.05 && improvement < 0.99, "set 2 improved by {improvement}: the scenario no longer tests the rule");
    assert_eq!(sets_run(&a), BTreeSet::from([1, 2, 3]), "set 2 improved by {improvement} > 5 %: set 3 runs");
    assert_eq!(sa.convergence.iter().map(|c| c.set).collect::<BTreeSet<_>>(), BTreeSet::from([1, 2, 3]));
    for (min_improvement, sets) in [(0.99, 2), (improvement + 1e-3, 2), (improvement - 1e-3, 3)] {
        let (d, s) = optimized(&sc, &settings(2, 3, min_improvement), &format!("mi{sets}"));
        assert_eq!(sets_run(&d), (1..=sets).collect(), "min_improvement {min_improvement} (set 2 improved by {improvement})");
        assert_eq!(s.spread.as_ref().map(|p| p.set), Some(sets), "the spread is of the last set's runs");
    }
}

const HISTORY: &str = "set,run,generation,evaluations,best,median,sigma,best_duration_s,best_speed_m_s,J\n\
    1,0,1,9,50,60,1,0,0,50\n1,1,1,17,40,60,1,0,0,40\n1,0,2,25,45,60,1,0,0,45\n1,1,2,33,41,60,1,0,0,41\n\
    1,0,3,41,20,60,1,0,0,20\n1,1,3,49,39.9,60,1,0,0,39.9\n2,0,1,57,19,60,1,0,0,19\n2,1,1,65,18,60,1,0,0,18\n\
    2,0,2,73,18.95,60,1,0,0,18.95\n2,1,2,81,30,60,1,0,0,30\n";

/// history.csv becomes one series per (set, run) of the best J so far, each set placed after
/// the generations of the sets before it; each run's within-1 % generation follows.
#[test]
fn convergence_series_are_each_runs_best_so_far_from_history() {
    let s = series_from_history("history.csv", HISTORY).unwrap();
    let series = |set, run, start, points: &[(u64, f64)]| RunSeries { set, run, start, points: points.to_vec() };
    assert_eq!(s, vec![
        series(1, 0, 0, &[(1, 50.0), (2, 45.0), (3, 20.0)]),
        series(1, 1, 0, &[(1, 40.0), (2, 40.0), (3, 39.9)]),
        series(2, 0, 3, &[(1, 19.0), (2, 18.95)]),
        series(2, 1, 3, &[(1, 18.0), (2, 18.0)]),
    ]);
    let c: Vec<(usize, usize, f64, u64, u64)> = convergence_of(&s).iter().map(|c| (c.set, c.run, c.best, c.generations, c.within_1_percent_at)).collect();
    // run 1 of set 1: 40 is within 1 % of 39.9, so from generation 1; run 0 of set 2: 19 is
    // within 1 % of 18.95 (0.26 %)
    assert_eq!(c, vec![(1, 0, 20.0, 3, 3), (1, 1, 39.9, 3, 1), (2, 0, 18.95, 2, 1), (2, 1, 18.0, 2, 1)]);
    // a damaged row is refused with its line and field
    let bad = HISTORY.replace("1,1,2,33,41,", "1,1,2,33,forty,");
    let e = series_from_history("history.csv", &bad).unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (Some(5), "best"), "{e}");
    assert!(series_from_history("history.csv", "a,b,c\n").is_err(), "not a history.csv");
}

/// After an optimization the folder holds a valid PNG and an SVG whose lines are the
/// series of history.csv: one polyline per run and set in the run's colour, with as many
/// points as the run has generations; summary.yaml has each run's convergence.
#[test]
fn convergence_figure_has_a_line_per_run_from_history() {
    let sc = smoke(0.6);
    let st = settings(3, 2, 0.0);
    let (dir, summary) = optimized(&sc, &st, "figure");
    let history = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let series = series_from_history("history.csv", &history).unwrap();
    assert_eq!(series.len(), st.runs * sets_run(&dir).len());
    let png = std::fs::read(dir.join("convergence.png")).unwrap();
    let image = image::load_from_memory_with_format(&png, image::ImageFormat::Png).expect("a valid PNG");
    assert_eq!((image.width(), image.height()), (1100, 600));
    let svg = std::fs::read_to_string(dir.join("convergence.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    let colours = ["#1F77B4", "#FF7F0E"];
    for (run, colour) in colours.iter().enumerate() {
        // plotted lines of this run (the legend's sample is a 2-point line)
        let lines: Vec<usize> = svg.split("<polyline").skip(1).filter(|p| p[..p.find("/>").unwrap()].to_uppercase().contains(&format!("STROKE=\"{colour}\"")))
            .map(|p| { let pts = p.split("points=\"").nth(1).unwrap(); pts[..pts.find('"').unwrap()].split_whitespace().count() }).filter(|n| *n > 2).collect();
        let want: Vec<usize> = series.iter().filter(|s| s.run == run).map(|s| s.points.len()).collect();
        assert_eq!(lines, want, "run {run}'s lines");
    }
    assert_eq!(summary.convergence, convergence_of(&series));
}

/// Mean, SD (n - 1) and range on known numbers; a NaN (a diverged run) is skipped.
#[test]
fn spread_statistics_on_known_values() {
    let s = Stats::of(&[1.0, 2.0, f64::NAN, 3.0, 4.0]).unwrap();
    assert_eq!((s.n, s.mean, s.min, s.max), (4, 2.5, 1.0, 4.0));
    assert!((s.sd.unwrap() - (5.0f64 / 3.0).sqrt()).abs() < 1e-15, "{:?}", s.sd);
    let one = Stats::of(&[7.0, f64::INFINITY]).unwrap();
    assert_eq!((one.n, one.mean, one.sd, one.min, one.max), (1, 7.0, None, 7.0, 7.0));
    assert!(Stats::of(&[f64::NAN]).is_none() && Stats::of(&[]).is_none());
    // a run that could not be analysed counts out of every measure
    let m = measure_spread(Some(&[1.0; 6]), &[Some(vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]), None, Some(vec![3.0, 2.0, 1.0, 0.0, -1.0, f64::NAN])]);
    assert_eq!(m.len(), SPREAD_MEASURES.len());
    assert_eq!(m[0].runs.as_ref().map(|s| (s.n, s.mean, s.min, s.max)), Some((2, 2.0, 1.0, 3.0)));
    assert_eq!(m[5].runs.as_ref().map(|s| (s.n, s.mean)), Some((1, 6.0)));
    assert_eq!(m[3].best, Some(1.0));
}

/// A tiny optimization's summary.yaml holds the spread of its last set's runs: J over the
/// runs' bests as the checkpoint keeps them, each measure over the analysed runs, and
/// best.par's measures as an evaluation of best.par gives them. It starts from the
/// committed healthy gait and walks 4 s, so the runs' bests have full cycles to analyse.
#[test]
fn summary_holds_the_spread_of_the_last_sets_runs() {
    let sc = smoke(4.0);
    let st = settings(2, 1, 0.05);
    let par = concat!(env!("CARGO_MANIFEST_DIR"), "/results/ong2019/healthy_self_selected/best.par");
    let seed = gaitsim::io::par::read_seed(par, &sc.params, &st.seeding).unwrap().0;
    let (dir, summary) = optimized_from(&sc, &st, &seed, "spread");
    let sp = summary.spread.expect("a spread block");
    assert_eq!((sp.set, sp.runs), (1, st.runs));
    let names = sc.params.names();
    let p = Progress::from_yaml("checkpoint.yaml", &std::fs::read_to_string(dir.join("checkpoint.yaml")).unwrap(), &names, None).unwrap();
    let run_j: Vec<f64> = p.run_best.iter().map(|b| b.f).collect();
    assert_eq!(sp.j, Stats::of(&run_j));
    // each run's kept best is the point that scored its J
    for b in &p.run_best {
        assert_eq!(score(&sc, b.x.as_ref().unwrap()).cost.to_bits(), b.f.to_bits());
    }
    assert_eq!(sp.analysed, st.runs, "every run walks a full cycle: {:?}", sp.left_out);
    assert_eq!(sp.analysed + sp.left_out.len(), sp.runs);
    let eval = crate::common::Scratch::new("conv-eval");
    gaitsim::results::evaluate_into(&sc, &p.best_x, &eval, 0.01, None, None).unwrap();
    let tr = gaitsim::analysis::Trajectory::read(&eval.join("trajectory.csv").display().to_string()).unwrap();
    let best = gaitsim::analysis::spread::measures_of(&gaitsim::analysis::analyse(&tr, &sc.model, &Default::default(), None).unwrap());
    for (m, want) in sp.measures.iter().zip(&best) {
        assert_eq!(m.best, Some(*want), "{}", m.measure);
        assert_eq!(m.runs.as_ref().map(|s| s.n), Some(sp.analysed), "{}", m.measure);
    }
}
