//! Kill the smoke optimization just before each of its atomic renames (as kill -9 at that
//! moment would), resume it, and compare with an uninterrupted run: best.par, history.csv,
//! set1.par and the checkpoint must be byte-identical, and no temporary file may remain.
//! The fault is injected by gaitsim's GAITSIM_FAULT_KILL_AT_RENAME hook (io::write_atomic).

use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_gaitsim");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// The smoke optimization into `out`, killed at rename `kill_at` (0: never).
fn optimize(out: &Path, kill_at: usize) -> std::process::Output {
    let mut c = Command::new(BIN);
    c.current_dir(ROOT).args(["optimize", "scenarios/smoke.yaml", "--threads", "2", "--seed", "3", "--quiet", "--out"])
        .arg(out);
    if kill_at > 0 {
        c.env("GAITSIM_FAULT_KILL_AT_RENAME", kill_at.to_string());
    }
    c.output().expect("gaitsim runs")
}

/// `gaitsim optimize --resume OUT --threads N --quiet`.
fn resume_command(out: &Path, threads: &str) -> Command {
    let mut c = Command::new(BIN);
    c.current_dir(ROOT).args(["optimize", "--resume"]).arg(out).args(["--threads", threads, "--quiet"]);
    c
}

fn resume(out: &Path) -> std::process::Output {
    resume_command(out, "2").output().expect("gaitsim runs")
}

/// A resume in the background, its stderr kept, for a test that must not wait on it.
fn spawn_resume(out: &Path) -> std::process::Child {
    resume_command(out, "1").stdout(std::process::Stdio::null()).stderr(std::process::Stdio::piped()).spawn().expect("gaitsim starts")
}

fn temporaries(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if gaitsim::io::is_temporary(&e.file_name().to_string_lossy()) {
                found.push(p);
            }
        }
    }
    found
}

const COMPARED: [&str; 4] = ["best.par", "history.csv", "set1.par", "checkpoint.yaml"];

#[test]
fn a_kill_at_any_rename_resumes_to_the_uninterrupted_result() {
    let scratch = crate::common::Scratch::new("kill");
    let base = scratch.join("kill");
    let reference = base.join("reference");
    let o = optimize(&reference, 0);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let want: Vec<Vec<u8>> = COMPARED.iter().map(|f| std::fs::read(reference.join(f)).expect(f)).collect();
    let mut kills = 0;
    let mut mismatches = Vec::new();
    for n in 1..200 {
        let dir = base.join(format!("kill{n}"));
        let o = optimize(&dir, n);
        if o.status.success() {
            break; // fewer than n renames: every kill point has been tried
        }
        assert!(o.status.code().is_none_or(|c| c != 1), "kill {n}: a refusal, not a kill: {}", String::from_utf8_lossy(&o.stderr));
        kills += 1;
        // killed before its settings were recorded: the folder is started again, as the
        // refusal to resume says; otherwise resumed
        let r = if dir.join("settings.yaml").exists() { resume(&dir) } else {
            let refused = resume(&dir);
            assert!(!refused.status.success() && String::from_utf8_lossy(&refused.stderr).contains("again"), "kill {n}: {}",
                String::from_utf8_lossy(&refused.stderr));
            optimize(&dir, 0)
        };
        assert!(r.status.success(), "kill {n}: resume failed: {}", String::from_utf8_lossy(&r.stderr));
        for (f, w) in COMPARED.iter().zip(&want) {
            if std::fs::read(dir.join(f)).ok().as_ref() != Some(w) {
                mismatches.push(format!("kill at rename {n}: {f} differs"));
            }
        }
        let t = temporaries(&dir);
        assert!(t.is_empty(), "kill {n}: temporary files left: {t:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
    eprintln!("kill points tried: {kills}, mismatches: {}", mismatches.len());
    assert!(kills >= 10, "only {kills} renames: the hook is not reached");
    assert!(mismatches.is_empty(), "{mismatches:#?}");
}

/// One process per optimization folder: while an optimization runs, a resume of its folder
/// (or a second start into it) is refused with the folder and flag named; once the first
/// is killed (kill -9: no clean-up), the folder resumes at once,
/// since the operating system dropped the lock with the process.
#[test]
fn a_running_optimization_keeps_its_folder_to_itself() {
    let scratch = crate::common::Scratch::new("lock");
    let out = scratch.join("lock");
    // every child is killed however the test ends, so a failure leaves no optimization running
    let mut first = Reaped::new(Command::new(BIN).current_dir(ROOT)
        .args(["optimize", "scenarios/smoke.yaml", "--threads", "1", "--seed", "3", "--quiet", "--max-generations", "2000", "--out"])
        .arg(&out).stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null()).spawn().expect("gaitsim starts"));
    let ck = out.join("checkpoint.yaml");
    let t0 = std::time::Instant::now();
    while !ck.exists() {
        assert!(t0.elapsed().as_secs() < 120, "no checkpoint within 120 s");
        assert!(first.get().try_wait().expect("wait").is_none(), "the first optimization ended early");
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    // a refused resume ends at once; one that the lock let through would run for minutes
    let mut second = Reaped::new(spawn_resume(&out));
    let t1 = std::time::Instant::now();
    while second.get().try_wait().expect("wait").is_none() {
        assert!(t1.elapsed().as_secs() < 30, "a second process resumed a running optimization (still running after 30 s)");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let second = second.output();
    let err = String::from_utf8_lossy(&second.stderr);
    assert!(!second.status.success(), "a second process resumed a running optimization");
    assert!(err.contains("--resume") && err.contains("another gaitsim process") && err.contains(&out.display().to_string()), "{err}");
    let again = Command::new(BIN).current_dir(ROOT).args(["optimize", "scenarios/smoke.yaml", "--quiet", "--out"]).arg(&out).output().expect("runs");
    assert!(!again.status.success(), "a second start into a running optimization's folder succeeded");
    assert!(String::from_utf8_lossy(&again.stderr).contains("--out"));
    // nor does an evaluation with --force write its summary.yaml over the running one's
    let ev = Command::new(BIN).current_dir(ROOT).args(["evaluate", "scenarios/smoke.yaml", "--force", "--par"]).arg(out.join("best.par"))
        .arg("--out").arg(&out).output().expect("runs");
    let ev_err = String::from_utf8_lossy(&ev.stderr);
    assert!(!ev.status.success() && ev_err.contains("--out") && ev_err.contains("another gaitsim process"), "evaluate --force into a running optimization: {ev_err}");
    assert!(!out.join("trajectory.csv").exists(), "the refused evaluation wrote trajectory.csv");
    first.get().kill().expect("kill -9");
    first.get().wait().expect("reaped");
    // no stale lock: a resume now runs (it is still running 2 s later, not refused)
    let mut third = Reaped::new(spawn_resume(&out));
    std::thread::sleep(std::time::Duration::from_secs(2));
    let still_running = third.get().try_wait().expect("wait").is_none();
    let _ = third.get().kill();
    let o = third.output();
    assert!(still_running, "the resume after a kill did not run: {}", String::from_utf8_lossy(&o.stderr));
}

/// Ctrl-C (SIGINT) stops `gaitsim optimize` after the generation in progress: exit 75, the
/// history holds exactly the checkpointed generations, and `--resume` ends byte-identical
/// to an uninterrupted run.
#[test]
fn ctrl_c_stops_optimize_at_a_checkpoint_and_resume_finishes_it_exactly() {
    let scratch = crate::common::Scratch::new("sigint");
    let base = scratch.join("sigint");
    let (stopped, whole) = (base.join("stopped"), base.join("whole"));
    let args = ["optimize", "scenarios/smoke.yaml", "--max-generations", "30", "--threads", "1", "--seed", "3", "--quiet", "--out"];
    let history = stopped.join("history.csv");
    let mut cmd = Command::new(BIN);
    cmd.current_dir(ROOT).args(args).arg(&stopped);
    // A test run started as a background job (nohup ... &) inherits SIGINT ignored, which
    // gaitsim keeps by design (the next test): give the child the default disposition, as a
    // terminal's Ctrl-C finds it.
    use std::os::unix::process::CommandExt;
    // SAFETY: only async-signal-safe signal(2) runs between fork and exec.
    unsafe {
        cmd.pre_exec(|| {
            libc::signal(libc::SIGINT, libc::SIG_DFL);
            Ok(())
        });
    }
    let (code, err, generation) = crate::common::stop_when_rows(cmd, &history, 6, "-INT", "after the checkpoint of set 1 generation ");
    assert_eq!(code, Some(75), "{err}");
    assert!(generation < 30 && err.contains("--resume"), "{err}");
    // two runs of the smoke scenario: one row per run and generation
    assert_eq!(crate::common::history_rows(&history), 2 * generation, "history holds exactly the checkpointed generations");
    let r = resume(&stopped);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let o = Command::new(BIN).current_dir(ROOT).args(args).arg(&whole).output().expect("gaitsim runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in COMPARED {
        assert_eq!(std::fs::read_to_string(stopped.join(f)).unwrap(), std::fs::read_to_string(whole.join(f)).unwrap(), "{f}");
    }
}

/// A background job of a shell without job control starts with SIGINT ignored, so that a
/// Ctrl-C meant for the script in the foreground does not reach it. `gaitsim optimize`
/// keeps it so: SIGINT leaves it running (its history keeps growing), and SIGTERM still
/// stops it at a checkpoint (exit 75).
#[test]
fn an_optimization_started_with_sigint_ignored_keeps_ignoring_it() {
    let scratch = crate::common::Scratch::new("sigign");
    let out = scratch.join("sigign");
    let history = out.join("history.csv");
    let script = format!("trap '' INT; exec '{BIN}' optimize scenarios/smoke.yaml --max-generations 2000 --threads 1 --seed 3 --quiet --out '{}'", out.display());
    let child = Command::new("sh").current_dir(ROOT).args(["-c", &script]).stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped()).spawn().expect("sh starts");
    let mut run = Reaped::new(child);
    crate::common::wait_rows(run.get(), &history, 6);
    crate::common::send("-INT", run.get());
    let at_sigint = crate::common::history_rows(&history);
    // still running: the rows after the SIGINT keep coming
    crate::common::wait_rows(run.get(), &history, at_sigint + 6);
    crate::common::send("-TERM", run.get());
    let t0 = std::time::Instant::now();
    let status = loop {
        if let Some(s) = run.get().try_wait().unwrap() {
            break s;
        }
        assert!(t0.elapsed().as_secs() < 60, "SIGTERM did not stop the optimization within 60 s");
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(&mut run.get().stderr.take().expect("stderr piped"), &mut err).unwrap();
    assert_eq!(status.code(), Some(75), "{err}");
    assert!(err.contains("stopped on request"), "{err}");
}

/// A child process killed however the test ends (before its folder's Scratch goes, which
/// is declared first and so dropped after it).
struct Reaped(Option<std::process::Child>);

impl Reaped {
    fn new(child: std::process::Child) -> Reaped {
        Reaped(Some(child))
    }

    fn get(&mut self) -> &mut std::process::Child {
        self.0.as_mut().expect("held until taken")
    }

    /// Wait for the child and take its output (its stdout and stderr as piped at spawn).
    fn output(mut self) -> std::process::Output {
        self.0.take().expect("held until taken").wait_with_output().expect("reaped")
    }
}

impl Drop for Reaped {
    fn drop(&mut self) {
        if let Some(mut child) = self.0.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

/// history.csv is appended to generation by generation (its rows are not held in memory);
/// a stop in the middle of an append leaves a row cut short past the checkpoint. Resuming
/// drops it with the other rows past the checkpoint: the result is the uninterrupted one.
#[test]
fn a_history_row_cut_short_is_dropped_on_resume() {
    let scratch = crate::common::Scratch::new("torn-history");
    let reference = scratch.join("reference");
    let o = optimize(&reference, 0);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // killed at the first rename after which history.csv holds rows and a checkpoint is
    // on disk: between the files of a generation, a few generations in
    let (dir, text) = (1..200).find_map(|n| {
        let dir = scratch.join(format!("torn{n}"));
        let o = optimize(&dir, n);
        assert!(!o.status.success(), "the run ended before a kill point with rows and a checkpoint");
        let text = std::fs::read_to_string(dir.join("history.csv")).unwrap_or_default();
        (text.lines().count() >= 3 && dir.join("checkpoint.yaml").exists()).then_some((dir, text))
    }).unwrap();
    let history = dir.join("history.csv");
    let last = text.lines().last().unwrap().to_string();
    // a row of a later generation, cut short in its middle
    let torn: String = last.replacen(&last.split(',').nth(2).unwrap().to_string(), "99", 1).chars().take(last.len() / 2).collect();
    std::fs::write(&history, format!("{text}{torn}")).unwrap();
    let r = resume(&dir);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    for f in COMPARED {
        assert!(std::fs::read(dir.join(f)).unwrap() == std::fs::read(reference.join(f)).unwrap(), "{f} differs from the uninterrupted run");
    }
}

/// A result folder stopped by the build before checkpoint.yaml (tests/data/checkpoint_v1/smoke:
/// the smoke optimization killed in its second generation, a checkpoint.txt of generation 2
/// and history rows past it) resumes to what an uninterrupted run of the same scenario copy
/// writes, byte for byte, and its checkpoint.txt gives way to checkpoint.yaml.
#[test]
fn a_checkpoint_txt_of_an_earlier_build_resumes_to_the_uninterrupted_result() {
    let scratch = crate::common::Scratch::new("v1-resume");
    let fixture = Path::new(ROOT).join("tests/data/checkpoint_v1/smoke");
    let old = scratch.join("old");
    copy_dir(&fixture, &old);
    let r = resume(&old);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(!old.join("checkpoint.txt").exists() && old.join("checkpoint.yaml").exists(), "checkpoint.txt not replaced");
    // the uninterrupted run reads the same inputs (the folder's copy), with the same defaults
    let whole = scratch.join("whole");
    let o = Command::new(BIN).current_dir(ROOT).arg("optimize").arg(fixture.join("inputs/scenarios/smoke.yaml"))
        .args(["--threads", "2", "--quiet", "--out"]).arg(&whole).output().expect("gaitsim runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in COMPARED {
        assert_eq!(std::fs::read(old.join(f)).ok(), std::fs::read(whole.join(f)).ok(), "{f} differs");
    }
    // summary.yaml names the scenario file each run was given
    let summary = |d: &Path| std::fs::read_to_string(d.join("summary.yaml")).unwrap().lines()
        .filter(|l| !l.starts_with("scenario_file:")).collect::<Vec<_>>().join("\n");
    assert_eq!(summary(&old), summary(&whole));
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        if e.path().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}
