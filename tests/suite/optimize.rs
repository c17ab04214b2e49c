//! The optimization protocol: the same seed gives the same result at 1 and 2 threads, and
//! an optimization stopped after a checkpoint and resumed ends exactly where an
//! uninterrupted one does.

use gaitsim::io::par::{RestartStd, Seed, SeedOptions};
use gaitsim::optim::protocol::{optimize, Progress, Settings};
use gaitsim::scenario;

fn smoke() -> scenario::Scenario {
    let mut sc = scenario::load(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/smoke.yaml")).unwrap();
    sc.simulation.duration = 0.6; // keep the test short
    sc
}

fn settings(threads: usize) -> Settings {
    Settings { runs: 2, max_generations: 3, max_sets: 2, min_improvement: 0.05, lambda: Some(8), mu: Some(4), seed: 11,
        threads, quiet: true, stop_after: None, seeding: SeedOptions::default(), restart_std: RestartStd::Scenario, active_cma: false }
}

fn dir(tag: &str) -> crate::common::Scratch {
    crate::common::Scratch::new(&format!("opt-{tag}"))
}

#[test]
fn same_seed_same_result_at_any_thread_count() {
    let sc = smoke();
    let x0 = Seed::declared(&sc.params);
    let mut out = Vec::new();
    for threads in [1, 2] {
        let d = dir(&format!("t{threads}"));
        let st = settings(threads);
        let mut ended = Vec::new();
        let o = optimize(&sc, &st, &d, Progress::start(&sc, &st, &x0), |_| {}, |set, _, _| { ended.push(set); Ok(()) }).unwrap();
        assert!(o.progress.finished);
        assert_eq!(ended, [1, 2], "the callback names the set that ended");
        out.push((std::fs::read_to_string(d.join("best.par")).unwrap(), std::fs::read_to_string(d.join("history.csv")).unwrap(), o.progress.best_f));
    }
    assert_eq!(out[0].0, out[1].0, "best.par differs between 1 and 2 threads");
    assert_eq!(out[0].1, out[1].1, "history differs between 1 and 2 threads");
    assert!(out[0].2.is_finite());
    // history: header plus one row per run and generation
    let rows = out[0].1.lines().count() - 1;
    assert!(rows >= 2 * 3 && rows % 2 == 0, "{rows} rows");
}

#[test]
fn resume_continues_exactly() {
    let sc = smoke();
    let x0 = Seed::declared(&sc.params);
    let st = settings(2);
    let full = dir("full");
    let a = optimize(&sc, &st, &full, Progress::start(&sc, &st, &x0), |_| {}, |_, _, _| Ok(())).unwrap();
    // stop after 2 generations (as if killed right after the checkpoint), then resume
    let part = dir("part");
    let mut stopped = st.clone();
    stopped.stop_after = Some(2);
    let b = optimize(&sc, &stopped, &part, Progress::start(&sc, &st, &x0), |_| {}, |_, _, _| Ok(())).unwrap();
    assert!(!b.progress.finished);
    // the history of a generation that was running when the process died is dropped on resume
    let mut h = std::fs::read_to_string(part.join("history.csv")).unwrap();
    h.push_str("1,0,3,999,1,1,1,0,0,0,0,0,0,0\n");
    std::fs::write(part.join("history.csv"), h).unwrap();
    let names: Vec<String> = sc.params.names();
    let text = std::fs::read_to_string(part.join("checkpoint.yaml")).unwrap();
    let p = Progress::from_yaml("checkpoint.yaml", &text, &names, None).unwrap();
    assert_eq!(p.generation(), 2);
    let c = optimize(&sc, &st, &part, p, |_| {}, |_, _, _| Ok(())).unwrap();
    assert!(c.progress.finished);
    assert_eq!(c.progress.best_f.to_bits(), a.progress.best_f.to_bits());
    assert_eq!(c.progress.best_x, a.progress.best_x);
    for f in ["best.par", "history.csv", "checkpoint.yaml"] {
        assert_eq!(std::fs::read_to_string(full.join(f)).unwrap(), std::fs::read_to_string(part.join(f)).unwrap(), "{f}");
    }
    // a checkpoint of another scenario is refused
    let mut other = names.clone();
    other[0] = "something_else".into();
    assert!(Progress::from_yaml("checkpoint.yaml", &text, &other, None).is_err());
}

/// A checkpoint.txt written before each run's best was kept (no `run_best_f` / `run_best_x`
/// lines) still resumes to the uninterrupted result; the runs' best J are recovered from
/// history.csv, and a run whose best point is unknown is named, not guessed, in the spread.
/// tests/data/checkpoint_v1/set2 is this test's optimization stopped in its last set (set 2,
/// generation 1), whose runs' bests the spread is of, written by the build before
/// checkpoint.yaml (README there).
#[test]
fn a_checkpoint_without_run_bests_resumes_to_the_same_result() {
    let sc = smoke();
    let x0 = Seed::declared(&sc.params);
    let st = settings(2);
    let full = dir("full-old");
    let a = optimize(&sc, &st, &full, Progress::start(&sc, &st, &x0), |_| {}, |_, _, _| Ok(())).unwrap();
    let part = dir("part-old");
    let fixture = std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/checkpoint_v1/set2"));
    std::fs::copy(fixture.join("history.csv"), part.join("history.csv")).unwrap();
    let text = std::fs::read_to_string(fixture.join("checkpoint.txt")).unwrap();
    assert!(text.contains("run_best_f ") && text.contains("run_best_x "), "the checkpoint keeps each run's best");
    let old: String = text.lines().filter(|l| !l.starts_with("run_best_")).map(|l| format!("{l}\n")).collect();
    let names: Vec<String> = sc.params.names();
    let p = Progress::from_v1_text("checkpoint.txt", &old, &names, None).unwrap();
    assert_eq!(p.set, 2);
    assert!(p.run_best.iter().all(|b| b.x.is_none() && b.f == f64::INFINITY));
    // resumed and stopped before its first generation: the runs' best J are those the
    // checkpoint with run bests holds, recovered from history.csv
    let kept = Progress::from_v1_text("checkpoint.txt", &text, &names, None).unwrap();
    let js = |p: &Progress| p.run_best.iter().map(|b| b.f.to_bits()).collect::<Vec<_>>();
    let mut at_once = st.clone();
    at_once.stop_after = Some(0);
    let p = optimize(&sc, &at_once, &part, p, |_| {}, |_, _, _| Ok(())).unwrap().progress;
    assert_eq!(js(&p), js(&kept));
    let c = optimize(&sc, &st, &part, p, |_| {}, |_, _, _| Ok(())).unwrap();
    for f in ["best.par", "history.csv"] {
        assert_eq!(std::fs::read_to_string(full.join(f)).unwrap(), std::fs::read_to_string(part.join(f)).unwrap(), "{f}");
    }
    // and at the end the same as without the stop
    assert_eq!(js(&c.progress), js(&a.progress));
    let sp = gaitsim::results::spread::spread(&sc, &c.progress, 2).unwrap();
    let unknown = c.progress.run_best.iter().filter(|b| b.x.is_none()).count();
    assert_eq!(sp.left_out.iter().filter(|w| w.contains("not kept")).count(), unknown);
    // a run_best_x without its J is refused with its line
    let bad = text.replacen("run_best_f ", "run_best_g ", 1);
    let e = Progress::from_v1_text("checkpoint.txt", &bad, &names, None).unwrap_err();
    assert_eq!(e.field, "run_best_x", "{e}");
}
