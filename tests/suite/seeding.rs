//! Seeding an optimization from a .par as SCONE does (spot's import_mean_std): the file's
//! std column is the initial width, its mean column the initial mean, and the options that
//! change this reach the optimizer from the command line, a scenario, a sweep file and a
//! SCONE file.

use gaitsim::io::par::{format_par, seed_from_text, InitMean, InitStd, RestartStd, Seed, SeedOptions};
use gaitsim::optim::protocol::{Progress, Settings};
use gaitsim::scenario::{self, Disk, Files, OptimizerSpec};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn smoke() -> scenario::Scenario {
    scenario::load(&root().join("scenarios/smoke.yaml").display().to_string()).unwrap()
}

/// A seed file: best, mean and std differing per parameter and from the scenario's.
fn seed_file(sc: &scenario::Scenario) -> (String, Vec<f64>, Vec<f64>, Vec<f64>) {
    let p = &sc.params.params;
    let width = |i: usize| (p[i].max - p[i].min).min(1e3);
    let best: Vec<f64> = (0..p.len()).map(|i| p[i].min + 0.45 * width(i)).collect();
    let mean: Vec<f64> = (0..p.len()).map(|i| p[i].min + 0.55 * width(i)).collect();
    // small against the range, so clipping at the bounds does not bias the sample
    let std: Vec<f64> = (0..p.len()).map(|i| width(i) * (0.002 + 0.0001 * i as f64)).collect();
    (format_par(&sc.params, &best, &mean, &std), best, mean, std)
}

fn settings(seeding: SeedOptions, lambda: usize) -> Settings {
    Settings { runs: 1, max_generations: 1, max_sets: 1, min_improvement: 0.05, lambda: Some(lambda), mu: Some(lambda / 2), seed: 3,
        threads: 1, quiet: true, stop_after: None, seeding, restart_std: RestartStd::Scenario, active_cma: false }
}

/// Per-parameter standard deviation of the first generation's candidates.
fn first_generation_std(sc: &scenario::Scenario, st: &Settings, seed: &Seed) -> Vec<f64> {
    let p = Progress::start(sc, st, seed);
    let ask = p.runs[0].ask();
    let n = ask.len() as f64;
    (0..sc.params.len()).map(|i| {
        let m = ask.iter().map(|c| c.x[i]).sum::<f64>() / n;
        (ask.iter().map(|c| (c.x[i] - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    }).collect()
}

#[test]
fn a_seeded_run_samples_its_first_generation_at_the_files_width() {
    let sc = smoke();
    let (text, best, mean, std) = seed_file(&sc);
    let opt = SeedOptions::default();
    let (seed, coverage) = seed_from_text("seed.par", &text, &sc.params, &opt).unwrap();
    assert!(coverage.exact());
    assert_eq!(seed.mean, mean, "SCONE's default mean is the mean column");
    assert_eq!(seed.std, std);
    // 4000 candidates: the sample std is within ~1 % (3 sigma ~ 3.4 %) of the distribution's
    let st = settings(opt, 4000);
    let sample = first_generation_std(&sc, &st, &seed);
    for i in 0..std.len() {
        let r = sample[i] / std[i];
        assert!((r - 1.0).abs() < 0.05, "{}: sampled std {} against the file's {}", sc.params.params[i].name, sample[i], std[i]);
    }
    // the run's own record of its width (the std column of its best.par) is the file's
    let p = Progress::start(&sc, &st, &seed);
    for (a, b) in p.runs[0].stds().iter().zip(&std) {
        assert!((a / b - 1.0).abs() < 1e-12);
    }
    assert_eq!(p.best_x, mean, "the seed's mean is the first point evaluated");
    // the other column and the scenario's width, on request
    let other = SeedOptions { mean: InitMean::Best, std: InitStd::Scenario, ..opt };
    let (seed, _) = seed_from_text("seed.par", &text, &sc.params, &other).unwrap();
    assert_eq!(seed.mean, best);
    assert_eq!(seed.std, sc.params.stds());
    let sample = first_generation_std(&sc, &settings(other, 4000), &seed);
    let declared = sc.params.stds();
    let wide = (0..declared.len()).filter(|&i| declared[i] < 0.05 * (sc.params.params[i].max - sc.params.params[i].min)).count();
    assert!(wide > 10);
    for i in (0..declared.len()).filter(|&i| declared[i] < 0.05 * (sc.params.params[i].max - sc.params.params[i].min)) {
        assert!((sample[i] / declared[i] - 1.0).abs() < 0.05, "{}", sc.params.params[i].name);
    }
    // factor and offset
    let scaled = SeedOptions { std_factor: 2.0, std_offset: 1e-3, ..opt };
    let (seed, _) = seed_from_text("seed.par", &text, &sc.params, &scaled).unwrap();
    for (a, b) in seed.std.iter().zip(&std) {
        assert!((a - (2.0 * b + 1e-3)).abs() < 1e-15);
    }
}

#[test]
fn seed_files_without_a_width_keep_the_scenarios_and_a_zero_width_is_refused() {
    let sc = smoke();
    let p0 = &sc.params.params[0];
    let p1 = &sc.params.params[1];
    let v = (p0.min + p0.max) / 2.0;
    // line 1: best only; line 2: all columns, std 0
    let text = format!("{} {v}\n{} {} {} 0\n", p0.name, p1.name, p1.mean, p1.mean);
    let opt = SeedOptions::default();
    let err = seed_from_text("seed.par", &text, &sc.params, &opt).unwrap_err().to_string();
    assert!(err.contains("seed.par:2") && err.contains(&p1.name) && err.contains("> 0"), "{err}");
    let text = format!("{} {v}\n", p0.name);
    let (seed, coverage) = seed_from_text("seed.par", &text, &sc.params, &opt).unwrap();
    assert_eq!(coverage.missing.len(), sc.params.len() - 1);
    assert_eq!(seed.mean[0], v, "no mean column: the best column");
    assert_eq!(seed.std, sc.params.stds(), "no std column, or not in the file: the scenario's std");
    assert_eq!(seed.mean[1..], sc.params.means()[1..]);
}

/// `Files` that replaces one file's text (the test's variant of a shipped file).
struct Overlay<'a> {
    path: &'a Path,
    text: String,
}

impl Files for Overlay<'_> {
    fn read(&self, path: &Path) -> Result<String, gaitsim::io::ReadError> {
        if path == self.path { Ok(self.text.clone()) } else { Disk.read(path) }
    }
}

#[test]
fn seeding_options_round_trip_through_scenario_sweep_and_scone_files() {
    // our scenario file
    let smoke = root().join("scenarios/smoke.yaml");
    let text = std::fs::read_to_string(&smoke).unwrap()
        + "  init_std: scenario\n  init_std_factor: 1.5\n  init_std_offset: 0.002\n  init_mean: best\n  restart_std: previous\n";
    let sc = scenario::load_from(&smoke.display().to_string(), &Overlay { path: &smoke, text }).unwrap();
    let o = &sc.optimizer;
    assert_eq!((o.init_std, o.init_std_factor, o.init_std_offset, o.init_mean, o.restart_std),
        (Some(InitStd::Scenario), Some(1.5), Some(0.002), Some(InitMean::Best), Some(RestartStd::Previous)));
    let st = Settings::resolve(&OptimizerSpec::default(), o, 1, true).unwrap();
    assert_eq!(st.seeding, SeedOptions { mean: InitMean::Best, std: InitStd::Scenario, std_factor: 1.5, std_offset: 0.002 });
    assert_eq!(st.restart_std, RestartStd::Previous);
    // a bad value names the file and line
    let base = std::fs::read_to_string(&smoke).unwrap();
    let line = base.lines().count() + 1; // the appended line
    let text = base + "  init_std: wide\n";
    let err = scenario::load_from(&smoke.display().to_string(), &Overlay { path: &smoke, text }).unwrap_err().to_string();
    assert!(err.contains(&format!("smoke.yaml:{line}")) && err.contains("init_std"), "{err}");
    // a sweep file's optimize block overrides the scenario's
    let scratch = crate::common::Scratch::new("seeding");
    let dir = scratch.join("seeding");
    std::fs::create_dir_all(&dir).unwrap();
    let sweep = dir.join("sweep.yaml");
    std::fs::write(&sweep, format!("out: out\noptimize: {{init_std: file, init_std_factor: 3, init_mean: mean, restart_std: scenario}}\n\
cases:\n  - {{name: a, scenario: {}}}\n", smoke.display())).unwrap();
    let sw = gaitsim::sweep::load(sweep.to_str().unwrap()).unwrap();
    let st = Settings::resolve(&sw.optimize, o, 1, true).unwrap();
    assert_eq!(st.seeding, SeedOptions { mean: InitMean::Mean, std: InitStd::File, std_factor: 3.0, std_offset: 0.002 });
    assert_eq!(st.restart_std, RestartStd::Scenario);
    // SCONE's keys in a .scone file
    let scone = root().join("scenarios/ong2019/published/Unimpaired_model.scone");
    let text = std::fs::read_to_string(&scone).unwrap().replace("use_init_file = 1",
        "use_init_file = 1\n\tuse_init_file_std = 0\n\tinit_file_std_offset = 0.003\n\tuse_init_file_best_as_mean = 1");
    let sc = scenario::load_from(&scone.display().to_string(), &Overlay { path: &scone, text }).unwrap();
    let st = Settings::resolve(&OptimizerSpec::default(), &sc.optimizer, 1, true).unwrap();
    assert_eq!(st.seeding, SeedOptions { mean: InitMean::Best, std: InitStd::Scenario, std_factor: 1.0, std_offset: 0.003 });
    // the published file itself: SCONE's defaults
    let sc = scenario::load(&scone.display().to_string()).unwrap();
    let st = Settings::resolve(&OptimizerSpec::default(), &sc.optimizer, 1, true).unwrap();
    assert_eq!(st.seeding, SeedOptions::default());
    assert_eq!(st.seeding, SeedOptions { mean: InitMean::Mean, std: InitStd::File, std_factor: 1.0, std_offset: 0.0 });
}

/// Parameters of other controllers, in the shape of a published deficit solution's.
const FOREIGN: [&str; 3] = ["S00011.ankle_angle.C0 0 0 0", "S00011.knee_angle.C0 0.5 0.4 0.01", "S00110.ankle_angle.C0 -0.2 -0.1 0.02"];

/// The seed file of `seed_file` without its parameters 3 and 7, with the three `FOREIGN`
/// lines in the middle: (text, the names left out).
fn deficit_shaped(sc: &scenario::Scenario) -> (String, Vec<String>) {
    let (text, _, _, _) = seed_file(sc);
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let left_out = vec![sc.params.params[7].name.clone(), sc.params.params[3].name.clone()];
    lines.remove(7);
    lines.remove(3);
    for (k, f) in FOREIGN.iter().enumerate() {
        lines.insert(5 + 2 * k, f.to_string());
    }
    (lines.join("\n") + "\n", left_out)
}

#[test]
fn parameters_the_scenario_lacks_are_skipped_and_counted_as_scone_does() {
    let sc = smoke();
    let (full, best, mean, std) = seed_file(&sc);
    let (text, left_out) = deficit_shaped(&sc);
    let n = sc.params.len();
    let entries = gaitsim::io::par::parse_par("d.par", &text).unwrap();
    let (x, cov) = gaitsim::io::par::values_from_par("d.par", &entries, &sc.params).unwrap();
    assert_eq!(cov.imported, n - 2);
    assert_eq!(cov.skipped, ["S00011.ankle_angle.C0", "S00011.knee_angle.C0", "S00110.ankle_angle.C0"]);
    let mut missing = left_out.clone();
    missing.reverse();
    assert_eq!(cov.missing, missing, "in the scenario's order");
    let means = sc.params.means();
    for i in 0..n {
        let want = if i == 3 || i == 7 { means[i] } else { best[i] };
        assert_eq!(x[i], want, "{}", sc.params.params[i].name);
    }
    let lines = cov.describe("d.par", "mean");
    assert_eq!(lines[0], format!("d.par: imported {} of {n} parameters, skipped 3", n - 2));
    assert!(lines[1].contains("S00011.ankle_angle.C0") && lines[2].contains("2 not in d.par keep the scenario's mean"), "{lines:?}");
    // seeding: the file's mean and std where it names the parameter, the scenario's elsewhere
    let (seed, cov) = seed_from_text("d.par", &text, &sc.params, &SeedOptions::default()).unwrap();
    assert_eq!((cov.imported, cov.skipped.len(), cov.missing.len()), (n - 2, 3, 2));
    let stds = sc.params.stds();
    for i in 0..n {
        let (m, s) = if i == 3 || i == 7 { (means[i], stds[i]) } else { (mean[i], std[i]) };
        assert_eq!((seed.mean[i], seed.std[i]), (m, s), "{}", sc.params.params[i].name);
    }
    // the complete file still imports everything and skips nothing
    let (_, cov) = seed_from_text("s.par", &full, &sc.params, &SeedOptions::default()).unwrap();
    assert!(cov.exact() && cov.imported == n);
}

#[test]
fn a_par_with_foreign_parameters_stays_strict_where_physics_would_change() {
    let sc = smoke();
    let (text, _) = deficit_shaped(&sc);
    let p0 = &sc.params.params[0];
    // each case: the file's text changed at one line, and the line and field the error names
    let with_line = |k: usize, l: &str| -> String {
        let mut v: Vec<&str> = text.lines().collect();
        v[k] = l;
        v.join("\n") + "\n"
    };
    let outside = format!("{} {} {} 0.01", p0.name, p0.max + 1.0, p0.mean);
    let cases: Vec<(String, u64, String, &str)> = vec![
        (with_line(0, &outside), 1, p0.name.clone(), "outside the declared range"),
        (with_line(5, "S00011.ankle_angle.C0 zero 0 0"), 6, "S00011.ankle_angle.C0".into(), "not a number"),
        (with_line(5, "S00011.ankle_angle.C0 nan 0 0"), 6, "S00011.ankle_angle.C0".into(), "finite"),
        (with_line(5, &format!("{} inf", p0.name)), 6, p0.name.clone(), "finite"),
        (with_line(9, "S00011.ankle_angle.C0 1 1 1"), 10, "S00011.ankle_angle.C0".into(), "defined twice (first on line 6)"),
        (with_line(5, "S00011.ankle_angle.C0 1 2 3 4"), 6, "S00011.ankle_angle.C0".into(), "expected `name best [mean [std]]`"),
    ];
    for (t, line, field, msg) in cases {
        let e = seed_from_text("d.par", &t, &sc.params, &SeedOptions::default()).unwrap_err();
        assert_eq!((e.file.as_str(), e.line, e.field.as_str()), ("d.par", Some(line), field.as_str()), "{e}");
        assert!(e.message.contains(msg), "{e}");
    }
    // only parameters of another controller: refused, not run at the declared means
    let foreign = FOREIGN.join("\n") + "\n";
    let e = seed_from_text("d.par", &foreign, &sc.params, &SeedOptions::default()).unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (Some(1), "S00011.ankle_angle.C0"), "{e}");
}

/// `evaluate --par`, `optimize --init`, a scenario's init_file and a sweep case's init all
/// read a deficit-shaped file and print SCONE's counts.
#[test]
fn every_command_that_reads_a_par_prints_the_counts_and_keeps_the_values() {
    let sc = smoke();
    let n = sc.params.len();
    let scratch = crate::common::Scratch::new("seed-counts");
    let dir = scratch.join("seed-counts");
    std::fs::create_dir_all(&dir).unwrap();
    let (text, _) = deficit_shaped(&sc);
    let par = dir.join("deficit.par");
    std::fs::write(&par, &text).unwrap();
    let p = par.to_str().unwrap();
    let counts = format!("imported {} of {n} parameters, skipped 3", n - 2);
    let run = |args: &[&str]| -> String {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_gaitsim")).args(args).current_dir(root()).output().unwrap();
        let all = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
        assert!(out.status.success(), "{args:?}: {all}");
        all
    };
    let smoke_path = root().join("scenarios/smoke.yaml").display().to_string();
    let out = run(&["evaluate", &smoke_path, "--par", p, "--out", dir.join("ev").to_str().unwrap()]);
    assert!(out.contains(&format!("{p}: {counts}")) && out.contains("2 not in") && out.contains("S00110.ankle_angle.C0"), "{out}");
    let quick = ["--runs", "1", "--max-generations", "1", "--lambda", "4", "--mu", "2", "--threads", "1", "--quiet"];
    let opt = dir.join("opt");
    let out = run(&[&["optimize", &smoke_path, "--init", p, "--out", opt.to_str().unwrap()][..], &quick].concat());
    assert!(out.contains(&counts) && out.contains("keep the scenario's mean and std"), "{out}");
    // init.par records the starting mean: the file's mean column where it names the parameter
    let (_, _, mean, _) = seed_file(&sc);
    let init = gaitsim::io::par::read_par(opt.join("init.par").to_str().unwrap()).unwrap();
    assert_eq!(init[2].mean, Some(mean[2]));
    assert_eq!(init[3].mean, Some(sc.params.means()[3]));
    // the scenario's own init_file (SCONE's), relative to the scenario
    let with_init = dir.join("with_init.yaml");
    std::fs::write(&with_init, format!("base: {smoke_path}\noptimizer: {{lambda: 4, mu: 2, init_file: deficit.par}}\n")).unwrap();
    let out = run(&[&["optimize", with_init.to_str().unwrap(), "--out", dir.join("opt2").to_str().unwrap()][..], &quick].concat());
    assert!(out.contains(&counts), "{out}");
    // a sweep case's init
    let sweep = dir.join("sweep.yaml");
    std::fs::write(&sweep, format!("name: t\nout: out\noptimize: {{runs: 1, max_generations: 1, max_sets: 1, lambda: 4, mu: 2}}\ncases:\n\
  - {{name: a, scenario: {smoke_path}, init: deficit.par}}\n")).unwrap();
    let out = run(&["sweep", sweep.to_str().unwrap(), "--case", "a", "--quiet", "--threads", "1"]);
    assert!(out.contains(&format!("[t] a: {}: {counts}", dir.join("deficit.par").display())), "{out}");
}

/// A seed that converged far (the 3000-generation paper-budget solution, 1/625 of the
/// declared width) is warned about; the shipped starting point (1/4) and a 1500-generation
/// result (1/20) are not.
#[test]
fn a_far_converged_seed_is_warned_about() {
    let sc = scenario::load(&root().join("scenarios/ong2019/healthy_self_selected.yaml").display().to_string()).unwrap();
    let warn = |rel: &str| {
        let p = root().join(rel).display().to_string();
        let (seed, _) = gaitsim::io::par::read_seed(&p, &sc.params, &SeedOptions::default()).unwrap();
        (seed.width_ratio(&sc.params), gaitsim::io::par::narrow_seed_warning(&seed, &sc.params, &p))
    };
    let (r, w) = warn("results/ong2019/paper_budget/healthy_self_selected/best.par");
    assert!(r < 1.0 / 200.0 && w.is_some_and(|w| w.contains("narrower")), "ratio {r}");
    for rel in ["scenarios/ong2019/init/healthy.par", "results/ong2019/healthy_self_selected/best.par"] {
        let (r, w) = warn(rel);
        assert!(r > 1.0 / 200.0 && w.is_none(), "{rel}: ratio {r}");
    }
    assert_eq!(Seed::declared(&sc.params).width_ratio(&sc.params), 1.0);
}
