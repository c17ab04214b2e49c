//! Sweeps through a real Slurm cluster on this machine: Debian's slurm-wlm and munge,
//! started by tools/slurm/local-cluster.sh (docs/slurm.md). A machine where Slurm cannot
//! start fails these tests and says why; they never pass without a cluster.

#[path = "support/scratch.rs"]
mod scratch;
use scratch::Scratch;
use std::path::Path;
use std::process::Command;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The cluster's client environment (SLURM_CONF ...), starting the cluster once per test run.
fn cluster() -> &'static [(String, String)] {
    static ENV: OnceLock<Result<Vec<(String, String)>, String>> = OnceLock::new();
    let env = ENV.get_or_init(|| {
        let root = env!("CARGO_MANIFEST_DIR");
        let out = Command::new(format!("{root}/tools/slurm/local-cluster.sh")).arg("start").output()
            .map_err(|e| format!("tools/slurm/local-cluster.sh could not run: {e}"))?;
        if !out.status.success() {
            return Err(format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)));
        }
        let dir = std::env::var("GAITSIM_SLURM_DIR").unwrap_or_else(|_| "/tmp/gaitsim-slurm".into());
        let text = std::fs::read_to_string(Path::new(&dir).join("env.sh")).map_err(|e| format!("{dir}/env.sh: {e}"))?;
        Ok(text.lines().filter_map(|l| l.strip_prefix("export ")?.split_once('=').map(|(k, v)| (k.to_string(), v.trim_matches('"').to_string()))).collect())
    });
    match env {
        Ok(v) => v,
        Err(e) => panic!("Slurm could not start on this machine, so the Slurm tests fail:\n{e}"),
    }
}

fn run(cmd: &str, args: &[&str], cwd: &Path) -> (bool, String, String) {
    let out = Command::new(cmd).args(args).envs(cluster().iter().cloned()).current_dir(cwd).output()
        .unwrap_or_else(|e| panic!("{cmd}: {e}"));
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn gaitsim(args: &[&str], cwd: &Path) -> (bool, String, String) {
    run(env!("CARGO_BIN_EXE_gaitsim"), args, cwd)
}

/// gaitsim without the cluster's environment (input checks need no Slurm).
fn gaitsim_alone(args: &[&str], cwd: &Path) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gaitsim")).args(args).current_dir(cwd).output().unwrap();
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn wait_for(what: &str, timeout_s: u64, mut done: impl FnMut() -> bool) {
    let t0 = Instant::now();
    while !done() {
        assert!(t0.elapsed() < Duration::from_secs(timeout_s), "timed out after {timeout_s} s waiting for {what}");
        std::thread::sleep(Duration::from_millis(500));
    }
}

fn case_done(dir: &Path) -> bool {
    gaitsim::optim::checkpoint::finished(dir)
}

fn history_rows(dir: &Path) -> usize {
    std::fs::read_to_string(dir.join("history.csv")).map(|t| t.lines().count().saturating_sub(1)).unwrap_or(0)
}

/// Job ids from the lines `NAME   submitted as job ID...` of a submission.
fn job_ids(out: &str) -> Vec<(String, String)> {
    out.lines().filter_map(|l| {
        let (name, rest) = l.trim().split_once(char::is_whitespace)?;
        let id = rest.trim().strip_prefix("submitted as job ")?.split(|c: char| !c.is_ascii_digit()).next()?;
        Some((name.to_string(), id.to_string()))
    }).collect()
}

/// (State, Start, End) of a job from sacct; times in ISO form, which sort as they compare.
fn accounting(id: &str, cwd: &Path) -> (String, String, String) {
    let (ok, out, err) = run("sacct", &["-n", "-P", "-X", "-j", id, "-o", "State,Start,End"], cwd);
    assert!(ok, "sacct: {err}");
    let c: Vec<String> = out.lines().next().unwrap_or_default().split('|').map(str::to_string).collect();
    assert_eq!(c.len(), 3, "sacct -j {id}: `{out}`");
    (c[0].clone(), c[1].clone(), c[2].clone())
}

fn in_queue(id: &str, cwd: &Path) -> bool {
    let (_, out, _) = run("squeue", &["-h", "-o", "%i"], cwd);
    out.lines().any(|l| l.trim() == id)
}

fn temp_dir(tag: &str) -> Scratch {
    Scratch::new(&format!("slurm-{tag}"))
}

/// Two sweep files of the same cases, one for Slurm and one run here, to compare results.
fn sweep_pair(dir: &Path, optimize: &str, cases: &str) {
    for (file, out) in [("cluster.yaml", "cluster"), ("local.yaml", "local")] {
        std::fs::write(dir.join(file), format!("name: t\nout: {out}\noptimize: {optimize}\ncases:\n{cases}")).unwrap();
    }
}

fn same_file(a: &Path, b: &Path) {
    let (ta, tb) = (std::fs::read_to_string(a).unwrap(), std::fs::read_to_string(b).unwrap());
    assert!(ta == tb, "{} and {} differ", a.display(), b.display());
}

#[test]
fn a_chained_sweep_runs_through_slurm_in_seeding_order() {
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = temp_dir("chain");
    sweep_pair(&dir, "{runs: 1, max_generations: 8, max_sets: 1, lambda: 8, mu: 4}", &format!("\
  - {{name: b, scenario: {root}/scenarios/smoke.yaml, seed_from: a}}\n\
  - {{name: a, scenario: {root}/scenarios/smoke.yaml}}\n\
  - {{name: c, scenario: {root}/scenarios/smoke.yaml, seed_from: b}}\n"));
    let (ok, out, err) = gaitsim(&["sweep", "cluster.yaml", "--slurm", "--dry-run", "--time", "00:10:00"], &dir);
    assert!(ok && out.contains("sbatch --dependency=afterok:<job of a>") && out.contains("--time=00:10:00"), "{out}{err}");
    assert!(!dir.join("cluster").exists(), "a dry run submits and writes nothing");
    let (ok, out, err) = gaitsim(&["sweep", "cluster.yaml", "--slurm", "--time", "00:10:00", "--cpus-per-task", "1"], &dir);
    assert!(ok, "{out}{err}");
    let ids = job_ids(&out);
    assert_eq!(ids.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), ["a", "b", "c"], "{out}");
    let (ok, status, err) = gaitsim(&["sweep", "cluster.yaml", "--status"], &dir);
    assert!(ok && status.lines().any(|l| l.trim_start().starts_with('c') && l.contains("blocked")), "c waits for b: {status}{err}");
    let (ok, out, err) = gaitsim(&["sweep", "local.yaml", "--quiet"], &dir);
    assert!(ok, "{out}{err}");
    wait_for("the three Slurm jobs", 300, || ids.iter().all(|(n, id)| case_done(&dir.join("cluster").join(n)) && !in_queue(id, &dir)));
    // the seeding order held: each job started after its seed case's job ended
    let times: Vec<(String, String, String)> = ids.iter().map(|(_, id)| accounting(id, &dir)).collect();
    for (k, (state, start, end)) in times.iter().enumerate() {
        assert_eq!(state, "COMPLETED", "job {}", ids[k].1);
        assert!(start <= end);
        if k > 0 {
            assert!(start >= &times[k - 1].2, "{} started {start}, before {} ended {}", ids[k].0, ids[k - 1].0, times[k - 1].2);
        }
    }
    // the same seeds give the same results as a local run
    for n in ["a", "b", "c"] {
        for f in ["best.par", "init.par", "history.csv"] {
            same_file(&dir.join("cluster").join(n).join(f), &dir.join("local").join(n).join(f));
        }
    }
    let (ok, status, _) = gaitsim(&["sweep", "cluster.yaml", "--status"], &dir);
    assert!(ok && status.matches("done (job").count() == 3, "{status}");
    let (ok, out, err) = gaitsim(&["sweep", "cluster.yaml", "--slurm"], &dir);
    assert!(ok && out.matches("done, skipped").count() == 3 && job_ids(&out).is_empty(), "finished cases are not resubmitted: {out}{err}");
    let (ok, _, err) = gaitsim(&["sweep", "cluster.yaml", "--summarise-only"], &dir);
    assert!(ok, "{err}");
    assert_eq!(std::fs::read_to_string(dir.join("cluster/sweep_summary.csv")).unwrap().lines().count(), 4);
}

/// One case long enough to be stopped mid-way (about 100 generations of the smoke scenario).
const LONG: &str = "{runs: 2, max_generations: 100, max_sets: 1, lambda: 16, mu: 8}";

/// A one-case sweep submitted with `flags`, once its job has done 10 generations:
/// (folder, job id).
fn long_case_running(tag: &str, flags: &[&str]) -> (Scratch, String) {
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = temp_dir(tag);
    sweep_pair(&dir, LONG, &format!("  - {{name: a, scenario: {root}/scenarios/smoke.yaml}}\n"));
    let args: Vec<&str> = ["sweep", "cluster.yaml", "--slurm"].into_iter().chain(flags.iter().copied()).collect();
    let (ok, out, err) = gaitsim(&args, &dir);
    assert!(ok, "{out}{err}");
    let id = job_ids(&out).pop().expect("a job id").1;
    wait_for("10 generations", 120, || history_rows(&dir.join("cluster/a")) >= 20);
    (dir, id)
}

/// Wait for job `id` to finish the case, then compare it with the same case run here
/// uninterrupted: nothing lost and nothing redone gives the same history and result.
fn finishes_as_if_uninterrupted(dir: &Path, id: &str) {
    let (ok, out, err) = gaitsim(&["sweep", "local.yaml", "--quiet"], dir);
    assert!(ok, "{out}{err}");
    let case = dir.join("cluster/a");
    wait_for("the job to finish the case", 300, || case_done(&case) && !in_queue(id, dir));
    for f in ["best.par", "history.csv"] {
        same_file(&case.join(f), &dir.join("local/a").join(f));
    }
}

#[test]
fn a_cancelled_case_resumes_from_its_checkpoint_when_resubmitted() {
    let (dir, id) = long_case_running("cancel", &[]);
    let case = dir.join("cluster/a");
    let (ok, _, err) = run("scancel", &[&id], &dir);
    assert!(ok, "{err}");
    wait_for("the cancelled job to leave the queue", 60, || !in_queue(&id, &dir));
    assert!(!case_done(&case), "cancelled before the end");
    let (ok, status, _) = gaitsim(&["sweep", "cluster.yaml", "--status"], &dir);
    assert!(ok && status.contains(&format!("failed (job {id}: CANCELLED")), "{status}");
    // scancel's TERM stops the case after a checkpoint: the log says which generation
    let log = std::fs::read_to_string(dir.join(format!("cluster/slurm/a-{id}.log"))).unwrap();
    let stopped: usize = log.split("stopped after the checkpoint of set 1 generation ").nth(1)
        .and_then(|t| t.split(';').next()?.parse().ok()).unwrap_or_else(|| panic!("no stop line in the log:\n{log}"));
    assert_eq!(history_rows(&case), 2 * stopped, "history holds exactly the checkpointed generations");
    let (ok, out, err) = gaitsim(&["sweep", "cluster.yaml", "--slurm"], &dir);
    assert!(ok, "{out}{err}");
    let again = job_ids(&out).pop().expect("a second job").1;
    assert_ne!(again, id);
    finishes_as_if_uninterrupted(&dir, &again);
}

#[test]
fn a_case_warned_of_its_time_limit_requeues_itself_and_resumes() {
    let (dir, id) = long_case_running("requeue", &["--time", "00:30:00"]);
    // what `--signal=B:USR1@...` sends before the time limit, sent now
    let (ok, _, err) = run("scancel", &["--signal=USR1", "--batch", &id], &dir);
    assert!(ok, "{err}");
    finishes_as_if_uninterrupted(&dir, &id);
    let log = std::fs::read_to_string(dir.join(format!("cluster/slurm/a-{id}.log"))).unwrap();
    assert!(log.contains("requeued before the time limit") && log.contains("restart 1"), "{log}");
    assert_eq!(accounting(&id, &dir).0, "COMPLETED");
}

#[test]
fn bad_sweeps_and_flags_are_refused_before_anything_is_submitted() {
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = temp_dir("bad");
    let smoke = format!("{root}/scenarios/smoke.yaml");
    std::fs::write(dir.join("cycle.yaml"), format!("out: out\ncases:\n  - {{name: a, scenario: {smoke}, seed_from: b}}\n  - {{name: b, scenario: {smoke}, seed_from: a}}\n")).unwrap();
    std::fs::write(dir.join("missing.yaml"), format!("out: out\ncases:\n  - {{name: a, scenario: {smoke}, seed_from: zz}}\n")).unwrap();
    for (file, line) in [("cycle.yaml", ":3:"), ("missing.yaml", ":3:")] {
        let (ok, _, err) = gaitsim_alone(&["sweep", file, "--slurm"], &dir);
        assert!(!ok && err.contains(file) && err.contains(line) && err.contains("seed_from"), "{err}");
    }
    std::fs::write(dir.join("ok.yaml"), format!("out: out\ncases:\n  - {{name: a, scenario: {smoke}}}\n")).unwrap();
    for (flag, value) in [("--time", "1:61:00"), ("--time", "soon"), ("--cpus-per-task", "0"), ("--partition", "a b"), ("--account", "x;rm")] {
        let (ok, _, err) = gaitsim_alone(&["sweep", "ok.yaml", "--slurm", flag, value], &dir);
        assert!(!ok && err.contains(flag), "{flag} {value}: {err}");
    }
    let (ok, _, err) = gaitsim_alone(&["sweep", "ok.yaml", "--time", "01:00:00"], &dir);
    assert!(!ok && err.contains("--slurm"), "{err}");
    assert!(!dir.join("out").exists(), "nothing was submitted or written");
}
