//! Sweeps: dependency order, seeding, skipping finished cases, the summary table; and the
//! scenario `base:` inheritance the sweep scenarios are written with.

use std::process::Command;

fn gaitsim(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gaitsim")).args(args).current_dir(env!("CARGO_MANIFEST_DIR")).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stdout).to_string(), String::from_utf8_lossy(&out.stderr).to_string())
}

#[test]
fn derived_scenarios_change_one_thing() {
    let root = env!("CARGO_MANIFEST_DIR");
    let base = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/speed_1.25.yaml")).unwrap();
    let slow = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/speed_0.50.yaml")).unwrap();
    assert_eq!(slow.name, "speed_0.50");
    assert!((slow.objective.speed().min - 0.45).abs() < 1e-12 && (slow.objective.speed().max - 0.55).abs() < 1e-12);
    assert_eq!(slow.params.len(), base.params.len());
    assert_eq!(slow.simulation.duration, base.simulation.duration);
    let weak = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/deficits/pf_weak_severe.yaml")).unwrap();
    let healthy = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    for m in ["soleus_r", "gastroc_l"] {
        let i = weak.model.muscle_index(m).unwrap();
        assert_eq!(weak.model.muscles[i].max_isometric_force, 0.0625 * healthy.model.muscles[i].max_isometric_force);
    }
    assert_eq!(weak.simulation.duration, 30.0);
    assert_eq!(weak.objective.speed().min, 0.75);
    // 7 speeds and 18 deficits
    for v in ["0.50", "0.75", "1.00", "1.25", "1.50", "1.75", "2.00"] {
        assert!(std::path::Path::new(&format!("{root}/scenarios/ong2019/speed_{v}.yaml")).exists());
    }
    let n = std::fs::read_dir(format!("{root}/scenarios/ong2019/deficits")).unwrap().count();
    assert_eq!(n, 18);
    // a missing base names the file and line
    let scratch = crate::common::Scratch::new("base");
    let dir = scratch.join("base");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("d.yaml"), "name: x\nbase: nowhere.yaml\n").unwrap();
    let e = gaitsim::scenario::load(dir.join("d.yaml").to_str().unwrap()).unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (Some(2), "base"), "{e}");
}

#[test]
fn sweeps_run_in_order_skip_finished_cases_and_summarise() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scratch = crate::common::Scratch::new("sweep");
    let dir = scratch.join("sweep");
    std::fs::create_dir_all(&dir).unwrap();
    let sweep = dir.join("sweep.yaml");
    // listed out of order: b is seeded from a, c from b; a starts from a par file that
    // differs from the scenario means
    std::fs::write(dir.join("start.par"), "S00110.soleus.KF 2.5\n").unwrap();
    std::fs::write(&sweep, format!("name: t\nout: out\noptimize: {{runs: 1, max_generations: 1, max_sets: 1, lambda: 4, mu: 2}}\ncases:\n\
  - {{name: c, scenario: {root}/scenarios/smoke.yaml, seed_from: b}}\n\
  - {{name: a, scenario: {root}/scenarios/smoke.yaml, init: start.par}}\n\
  - {{name: b, scenario: {root}/scenarios/smoke.yaml, seed_from: a}}\n")).unwrap();
    let s = sweep.to_str().unwrap();
    let (ok, out, err) = gaitsim(&["sweep", s, "--dry-run"]);
    assert!(ok, "{err}");
    let order: Vec<&str> = out.lines().skip(1).map(|l| l.split_whitespace().next().unwrap()).collect();
    assert_eq!(order, ["a", "b", "c"], "dependency order");
    assert!(out.contains("todo") && !dir.join("out").exists(), "dry run writes nothing");
    let (ok, _, err) = gaitsim(&["sweep", s, "--quiet", "--threads", "2"]);
    assert!(ok, "{err}");
    for c in ["a", "b", "c"] {
        assert!(dir.join("out").join(c).join("best.par").exists(), "case {c}");
    }
    let table = std::fs::read_to_string(dir.join("out/sweep_summary.csv")).unwrap();
    assert_eq!(table.lines().count(), 4, "{table}");
    // b starts from a's best solution, c from b's
    let best = |f: &str| -> Vec<String> {
        std::fs::read_to_string(dir.join(f)).unwrap().lines().map(|l| l.split_whitespace().take(2).collect::<Vec<_>>().join(" ")).collect()
    };
    // SCONE's seeding: b starts at the mean and width a ended with (best.par's mean and std columns)
    let column = |f: &str, k: usize| -> Vec<String> {
        std::fs::read_to_string(dir.join(f)).unwrap().lines().map(|l| { let c: Vec<&str> = l.split_whitespace().collect(); format!("{} {}", c[0], c[k]) }).collect()
    };
    assert_eq!(column("out/b/init.par", 1), column("out/a/best.par", 2));
    assert_eq!(column("out/b/init.par", 3), column("out/a/best.par", 3));
    assert_eq!(column("out/c/init.par", 1), column("out/b/best.par", 2));
    assert!(best("out/a/init.par").contains(&"S00110.soleus.KF 2.5".to_string()), "a starts from its init file");
    let soleus = |f: &str| -> f64 {
        let l = best(f).into_iter().find(|l| l.starts_with("S00110.soleus.KF")).unwrap();
        l.split_whitespace().nth(1).unwrap().parse().unwrap()
    };
    // the scenario's mean is 1.0 (scenarios/ong2019/controller.yaml)
    assert!((soleus("out/b/init.par") - 1.0).abs() > 1e-6, "b does not start from the scenario means");
    let (ok, _, err) = gaitsim(&["sweep", s, "--quiet"]);
    assert!(ok && err.matches("skipped").count() == 3, "finished cases are skipped: {err}");
    // an unknown seed is refused with its line
    std::fs::write(&sweep, format!("out: out\ncases:\n  - {{name: a, scenario: {root}/scenarios/smoke.yaml, seed_from: zz}}\n")).unwrap();
    let (ok, _, err) = gaitsim(&["sweep", s, "--dry-run"]);
    assert!(!ok && err.contains(":3:") && err.contains("seed_from"), "{err}");
}

#[test]
fn one_case_runs_alone_once_its_seed_case_is_done() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scratch = crate::common::Scratch::new("sweep-case");
    let dir = scratch.join("sweep-case");
    std::fs::create_dir_all(&dir).unwrap();
    let sweep = dir.join("sweep.yaml");
    std::fs::write(&sweep, format!("name: t\nout: out\noptimize: {{runs: 1, max_generations: 1, max_sets: 1, lambda: 4, mu: 2}}\ncases:\n\
  - {{name: a, scenario: {root}/scenarios/smoke.yaml}}\n\
  - {{name: b, scenario: {root}/scenarios/smoke.yaml, seed_from: a}}\n")).unwrap();
    let s = sweep.to_str().unwrap();
    // b waits for a: refused, naming the flag and the seed case, and nothing is written
    let (ok, _, err) = gaitsim(&["sweep", s, "--case", "b", "--quiet"]);
    assert!(!ok && err.contains("--case") && err.contains("`a`"), "{err}");
    assert!(!dir.join("out/b").exists(), "a refused case writes nothing");
    let (ok, _, err) = gaitsim(&["sweep", s, "--case", "nosuch"]);
    assert!(!ok && err.contains("--case") && err.contains("a, b"), "{err}");
    let (ok, out, err) = gaitsim(&["sweep", s, "--case", "a", "--quiet"]);
    assert!(ok && out.contains("case a: done"), "{out}{err}");
    assert!(!dir.join("out/b").exists() && !dir.join("out/sweep_summary.csv").exists(), "only the named case runs");
    // --status of a sweep never submitted to Slurm reads the folders alone: no squeue on PATH
    let st = Command::new(env!("CARGO_BIN_EXE_gaitsim")).args(["sweep", s, "--status"]).env("PATH", dir.join("no-bin"))
        .current_dir(root).output().unwrap();
    let (st_out, st_err) = (String::from_utf8_lossy(&st.stdout), String::from_utf8_lossy(&st.stderr));
    assert!(st.status.success(), "--status without a scheduler: {st_err}");
    let line = |case: &str| st_out.lines().find(|l| l.trim_start().starts_with(case)).unwrap_or("").to_string();
    assert!(line("a ").contains("done") && line("b ").contains("not submitted"), "{st_out}");
    let (ok, _, err) = gaitsim(&["sweep", s, "--case", "b", "--quiet"]);
    assert!(ok, "{err}");
    // b started from a's result, as in a whole-sweep run
    let col = |f: &str, k: usize| -> Vec<String> {
        std::fs::read_to_string(dir.join(f)).unwrap().lines().map(|l| { let c: Vec<&str> = l.split_whitespace().collect(); format!("{} {}", c[0], c[k]) }).collect()
    };
    assert_eq!(col("out/b/init.par", 1), col("out/a/best.par", 2));
    let (ok, _, err) = gaitsim(&["sweep", s, "--case", "a", "--quiet"]);
    assert!(ok && err.contains("skipped"), "a finished case is skipped: {err}");
    let (ok, _, err) = gaitsim(&["sweep", s, "--summarise-only"]);
    assert!(ok, "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("out/sweep_summary.csv")).unwrap().lines().count(), 3);
}

#[test]
fn a_case_stopped_by_sigterm_exits_75_after_a_checkpoint_and_resumes_exactly() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scratch = crate::common::Scratch::new("sweep-stop");
    let dir = scratch.join("sweep-stop");
    std::fs::create_dir_all(&dir).unwrap();
    for out in ["stopped", "whole"] {
        std::fs::write(dir.join(format!("{out}.yaml")), format!("name: t\nout: {out}\noptimize: {{runs: 1, max_generations: 60, max_sets: 1, lambda: 16, mu: 8}}\ncases:\n\
  - {{name: a, scenario: {root}/scenarios/smoke.yaml}}\n")).unwrap();
    }
    let rows = |f: &str| crate::common::history_rows(&dir.join(f));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_gaitsim"));
    cmd.args(["sweep", "stopped.yaml", "--case", "a", "--quiet", "--threads", "1"]).current_dir(&dir);
    let (code, err, stopped) = crate::common::stop_when_rows(cmd, &dir.join("stopped/a/history.csv"), 5, "-TERM",
        "stopped after the checkpoint of set 1 generation ");
    assert_eq!(code, Some(75), "{err}");
    assert!(stopped < 60, "stopped mid-way");
    assert_eq!(rows("stopped/a/history.csv"), stopped, "history holds exactly the checkpointed generations");
    // while another process holds the case's folder, its resume is refused for that reason
    // alone, not blamed on an edit of the sweep
    let held = std::fs::File::open(dir.join("stopped/a/.gaitsim-lock")).unwrap();
    held.try_lock().unwrap();
    let (ok, _, err) = gaitsim(&["sweep", &dir.join("stopped.yaml").display().to_string(), "--case", "a", "--quiet"]);
    assert!(!ok && err.contains("another gaitsim process") && !err.contains("changed since"), "{err}");
    drop(held);
    // an edited optimize: block is refused with the hint that the sweep changed
    let edited = std::fs::read_to_string(dir.join("stopped.yaml")).unwrap().replace("max_generations: 60", "max_generations: 61");
    std::fs::write(dir.join("edited.yaml"), edited).unwrap();
    let (ok, _, err) = gaitsim(&["sweep", &dir.join("edited.yaml").display().to_string(), "--case", "a", "--quiet"]);
    assert!(!ok && err.contains("differs from") && err.contains("changed since the case started"), "{err}");
    for file in ["stopped.yaml", "whole.yaml"] {
        let (ok, _, err) = gaitsim(&["sweep", &dir.join(file).display().to_string(), "--case", "a", "--quiet"]);
        assert!(ok, "{err}");
    }
    for f in ["best.par", "history.csv", "checkpoint.yaml"] {
        assert_eq!(std::fs::read_to_string(dir.join("stopped/a").join(f)).unwrap(), std::fs::read_to_string(dir.join("whole/a").join(f)).unwrap(), "{f}");
    }
}

#[test]
fn a_whole_local_sweep_stopped_by_sigterm_exits_75_starts_nothing_new_and_resumes() {
    let root = env!("CARGO_MANIFEST_DIR");
    let scratch = crate::common::Scratch::new("sweep-stop-all");
    let dir = scratch.join("sweep-stop-all");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("s.yaml"), format!("name: t\nout: out\nparallel: 1\noptimize: {{runs: 1, max_generations: 40, max_sets: 1, lambda: 16, mu: 8}}\ncases:\n\
  - {{name: a, scenario: {root}/scenarios/smoke.yaml}}\n\
  - {{name: b, scenario: {root}/scenarios/smoke.yaml, seed_from: a}}\n")).unwrap();
    let rows = |f: &str| crate::common::history_rows(&dir.join(f));
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_gaitsim"));
    cmd.args(["sweep", "s.yaml", "--quiet", "--threads", "1"]).current_dir(&dir);
    let (code, err, stopped) = crate::common::stop_when_rows(cmd, &dir.join("out/a/history.csv"), 3, "-TERM",
        "a: stopped after the checkpoint of set 1 generation ");
    assert_eq!(code, Some(75), "{err}");
    assert!(stopped < 40, "stopped mid-way: {err}");
    assert_eq!(rows("out/a/history.csv"), stopped, "history holds exactly the checkpointed generations");
    assert!(!dir.join("out/b").exists(), "the case waiting for a did not start: {err}");
    assert!(!dir.join("out/sweep_summary.csv").exists(), "no summary of a stopped sweep");
    // the next run resumes a and then runs b
    let (ok, _, err) = gaitsim(&["sweep", &dir.join("s.yaml").display().to_string(), "--quiet", "--threads", "1"]);
    assert!(ok, "{err}");
    assert_eq!((rows("out/a/history.csv"), rows("out/b/history.csv")), (40, 40), "{err}");
}
