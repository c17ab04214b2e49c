//! Slurm back end of sweeps: one sbatch script per case, each seeding edge a job dependency
//! (`afterok`), finished cases skipped. Each job runs `gaitsim sweep SWEEP --case NAME`, so
//! it writes the local sweep's folder layout and resumes an interrupted case by itself.
//! Files: `<out>/slurm/<case>.sbatch`, `<case>-<jobid>.log` and `jobs.tsv` (every
//! submission: case, job id, UTC time), which `--status` and later submissions read.

use super::{last_generation, status, Sweep};
use crate::io::write_atomic;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// sbatch options from gaitsim's command line; None leaves the cluster's default.
#[derive(Debug, Clone, Default)]
pub(crate) struct Options {
    pub(crate) partition: Option<String>,
    /// Slurm time format, checked by [`parse_time`].
    pub(crate) time: Option<String>,
    pub(crate) cpus_per_task: Option<usize>,
    pub(crate) account: Option<String>,
}

/// Seconds before the time limit at which Slurm warns the job (`--signal=B:USR1@N`), so it
/// stops after a checkpoint and requeues itself. Slurm may send the signal up to 60 s early,
/// and a generation of the paper's protocol takes seconds, so two minutes leave room.
pub(crate) const SIGNAL_MARGIN_S: u64 = 120;

/// Seconds of a Slurm time limit: `M`, `M:S`, `H:M:S`, `D-H`, `D-H:M` or `D-H:M:S`.
pub(crate) fn parse_time(s: &str) -> Result<u64, String> {
    let bad = || format!("`{s}` is not a Slurm time limit (HH:MM:SS or D-HH:MM:SS)");
    let num = |t: &str| -> Result<u64, String> {
        if t.is_empty() || !t.bytes().all(|b| b.is_ascii_digit()) { Err(bad()) } else { t.parse().map_err(|_| bad()) }
    };
    let (days, rest) = match s.split_once('-') {
        Some((d, r)) => (Some(num(d)?), r),
        None => (None, s),
    };
    let f: Vec<u64> = rest.split(':').map(num).collect::<Result<_, _>>()?;
    let secs = match (days, f.as_slice()) {
        (None, [m]) => m * 60,
        (None, [m, s]) if *s < 60 => m * 60 + s,
        (None, [h, m, s]) | (Some(_), [h, m, s]) if *m < 60 && *s < 60 => h * 3600 + m * 60 + s,
        (Some(_), [h]) => h * 3600,
        (Some(_), [h, m]) if *m < 60 => h * 3600 + m * 60,
        _ => return Err(bad()),
    };
    let total = secs + days.unwrap_or(0) * 86400;
    if total == 0 { Err(format!("`{s}`: the time limit must be above zero")) } else { Ok(total) }
}

/// A partition or account name goes into a script: Slurm's names need nothing but these.
pub(crate) fn parse_name(s: &str) -> Result<String, String> {
    if !s.is_empty() && s.bytes().all(|b| b.is_ascii_alphanumeric() || b"_.-,".contains(&b)) {
        Ok(s.to_string())
    } else {
        Err(format!("`{s}`: expected letters, digits, `_`, `.`, `-` or `,`"))
    }
}

/// The warning margin for a time limit: [`SIGNAL_MARGIN_S`], or a quarter of a shorter limit.
fn signal_margin(opts: &Options) -> u64 {
    match opts.time.as_deref().and_then(|t| parse_time(t).ok()) {
        Some(limit) if limit < 4 * SIGNAL_MARGIN_S => (limit / 4).max(1),
        _ => SIGNAL_MARGIN_S,
    }
}

fn shell_quote(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', "'\\''"))
}

/// The folder of a sweep's scripts, logs and submission record.
pub(crate) fn slurm_dir(sw: &Sweep) -> PathBuf {
    sw.out.join("slurm")
}

/// The batch script of one case. `exe` is this gaitsim binary and `sweep_file` the sweep,
/// both absolute (they must be on a file system the compute nodes share).
pub(crate) fn script(sw: &Sweep, case: &str, opts: &Options, exe: &Path, sweep_file: &Path, workdir: &Path) -> String {
    let log = workdir.join(slurm_dir(sw)).join(format!("{case}-%j.log"));
    let mut s = format!("#!/bin/bash\n# gaitsim sweep `{}`, case `{case}`, written by `gaitsim sweep --slurm`.\n", sw.name);
    let mut opt = |line: String| { s.push_str("#SBATCH "); s.push_str(&line); s.push('\n'); };
    opt(format!("--job-name=gaitsim-{}-{case}", sw.name));
    opt(format!("--chdir={}", workdir.display()));
    opt(format!("--output={}", log.display()));
    // a requeued job appends to its log instead of truncating it
    opt("--open-mode=append".into());
    opt("--requeue".into());
    opt(format!("--signal=B:USR1@{}", signal_margin(opts)));
    // a job whose seed case failed is cancelled instead of waiting for ever
    opt("--kill-on-invalid-dep=yes".into());
    if let Some(p) = &opts.partition { opt(format!("--partition={p}")); }
    if let Some(a) = &opts.account { opt(format!("--account={a}")); }
    if let Some(t) = &opts.time { opt(format!("--time={t}")); }
    if let Some(c) = opts.cpus_per_task { opt(format!("--cpus-per-task={c}")); }
    s.push_str(&format!(r#"
echo "gaitsim: job $SLURM_JOB_ID, restart ${{SLURM_RESTART_COUNT:-0}}, on $(hostname), $(date -u +%FT%TZ)"
# The case runs in the background so that this shell can pass Slurm's signals on: USR1
# comes before the time limit, TERM on scancel or preemption. gaitsim then stops after the
# generation in progress (its checkpoint) and exits 75.
{exe} sweep {sweep} --case '{case}' --threads "${{SLURM_CPUS_PER_TASK:-1}}" --quiet &
pid=$!
why=
trap 'why=time_limit; kill -USR1 $pid 2>/dev/null' USR1
trap 'why=cancelled; kill -TERM $pid 2>/dev/null' TERM
rc=0
wait $pid || rc=$?
while kill -0 $pid 2>/dev/null; do rc=0; wait $pid || rc=$?; done
if [ "$rc" -eq 75 ] && [ "$why" = time_limit ]; then
  # checkpointed before the time limit: back into the queue, where it resumes
  echo "gaitsim: requeued before the time limit"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit $rc
"#, exe = shell_quote(exe), sweep = shell_quote(sweep_file)));
    s
}

/// One submission: (case, job id, UTC time) per line of jobs.tsv; the last one per case counts.
fn read_jobs(sw: &Sweep) -> HashMap<String, String> {
    let text = std::fs::read_to_string(slurm_dir(sw).join("jobs.tsv")).unwrap_or_default();
    let mut r = csv::ReaderBuilder::new().delimiter(b'\t').has_headers(false).flexible(true).from_reader(text.as_bytes());
    r.records().filter_map(Result::ok).filter_map(|rec| Some((rec.get(0)?.to_string(), rec.get(1)?.to_string()))).collect()
}

/// Append a submission to jobs.tsv (rewritten whole, atomically: it is a few lines per case).
fn record_job(sw: &Sweep, case: &str, id: &str) -> std::io::Result<()> {
    let path = slurm_dir(sw).join("jobs.tsv");
    let mut w = csv::WriterBuilder::new().delimiter(b'\t').has_headers(false).from_writer(std::fs::read(&path).unwrap_or_default());
    w.write_record([case, id, &crate::results::timestamp()])?;
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    write_atomic(&path, &bytes)
}

/// Run a Slurm client command; a clear error when it is missing or refuses.
pub(crate) fn slurm(cmd: &str, args: &[&str]) -> Result<String, String> {
    let out = Command::new(cmd).args(args).output().map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => format!("`{cmd}` not found: is Slurm installed here, and SLURM_CONF set if the cluster needs it?"),
        _ => format!("`{cmd}` could not start: {e}"),
    })?;
    if !out.status.success() {
        return Err(format!("`{cmd} {}` failed ({}): {}", args.join(" "), out.status, String::from_utf8_lossy(&out.stderr).trim()));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// This user's jobs in the queue: job id -> (state, reason).
fn queue() -> Result<HashMap<String, (String, String)>, String> {
    let text = slurm("squeue", &["--me", "-h", "-o", "%i|%T|%r"])?;
    Ok(text.lines().filter_map(|l| {
        let c: Vec<&str> = l.trim().split('|').collect();
        (c.len() == 3).then(|| (c[0].to_string(), (c[1].to_string(), c[2].to_string())))
    }).collect())
}

/// What a submission does with each case, in dependency order.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Step {
    /// Its result is finished.
    Done,
    /// A job of an earlier submission is still queued or running (job id, state).
    Queued(String, String),
    /// To submit, after the job of this case index (its seed case) when that is not done.
    Submit(Option<usize>),
}

/// The plan of a submission, from the folders, jobs.tsv and the queue.
pub(crate) fn plan(sw: &Sweep, queued: &HashMap<String, (String, String)>) -> Vec<Step> {
    let jobs = read_jobs(sw);
    let mut steps: Vec<Step> = Vec::new();
    for c in &sw.cases {
        let step = if status(&sw.out.join(&c.name)) == "done" {
            Step::Done
        } else if let Some((id, (state, _))) = jobs.get(&c.name).and_then(|id| queued.get(id).map(|q| (id, q))) {
            Step::Queued(id.clone(), state.clone())
        } else {
            Step::Submit(c.seed_from.filter(|d| steps[*d] != Step::Done))
        };
        steps.push(step);
    }
    steps
}

/// The dry run: every script that would be submitted, then the dependency graph.
pub(crate) fn dry_run(sw: &Sweep, opts: &Options, exe: &Path, sweep_file: &Path, workdir: &Path) -> String {
    let queued = queue().unwrap_or_default();
    let steps = plan(sw, &queued);
    let mut out = String::new();
    for (c, step) in sw.cases.iter().zip(&steps) {
        if let Step::Submit(_) = step {
            out.push_str(&format!("--- {}\n{}", slurm_dir(sw).join(format!("{}.sbatch", c.name)).display(), script(sw, &c.name, opts, exe, sweep_file, workdir)));
        }
    }
    out.push_str("--- dependency graph (nothing submitted)\n");
    for (c, step) in sw.cases.iter().zip(&steps) {
        let what = match step {
            Step::Done => "done, skipped".to_string(),
            Step::Queued(id, state) => format!("already in the queue as job {id} ({state})"),
            Step::Submit(None) => "sbatch".to_string(),
            Step::Submit(Some(d)) => format!("sbatch --dependency=afterok:<job of {}>", sw.cases[*d].name),
        };
        out.push_str(&format!("  {:<28} {what}\n", c.name));
    }
    out
}

/// Submit every case that is neither done nor queued, in dependency order. Returns one line
/// per case saying what happened.
pub(crate) fn submit(sw: &Sweep, opts: &Options, exe: &Path, sweep_file: &Path, workdir: &Path) -> Result<Vec<String>, String> {
    let queued = queue()?;
    let steps = plan(sw, &queued);
    std::fs::create_dir_all(slurm_dir(sw)).map_err(|e| format!("{}: {e}", slurm_dir(sw).display()))?;
    let mut ids: Vec<Option<String>> = vec![None; sw.cases.len()];
    let mut lines = Vec::new();
    for (k, (c, step)) in sw.cases.iter().zip(&steps).enumerate() {
        let line = match step {
            Step::Done => "done, skipped".to_string(),
            Step::Queued(id, state) => {
                ids[k] = Some(id.clone());
                format!("already in the queue as job {id} ({state})")
            }
            Step::Submit(after) => {
                let path = slurm_dir(sw).join(format!("{}.sbatch", c.name));
                write_atomic(&path, script(sw, &c.name, opts, exe, sweep_file, workdir).as_bytes()).map_err(|e| format!("{}: {e}", path.display()))?;
                let dep = after.and_then(|d| ids[d].clone()).map(|id| format!("--dependency=afterok:{id}"));
                let p = path.display().to_string();
                let args: Vec<&str> = ["--parsable"].into_iter().chain(dep.as_deref()).chain([p.as_str()]).collect();
                let out = slurm("sbatch", &args)?;
                let id = out.trim().split(';').next().unwrap_or("").to_string();
                if id.is_empty() || !id.bytes().all(|b| b.is_ascii_digit()) {
                    return Err(format!("sbatch printed `{}` instead of a job id", out.trim()));
                }
                record_job(sw, &c.name, &id).map_err(|e| format!("{}: {e}", slurm_dir(sw).join("jobs.tsv").display()))?;
                ids[k] = Some(id.clone());
                match after {
                    Some(d) => format!("submitted as job {id}, after job {} ({})", ids[*d].as_deref().unwrap_or("?"), sw.cases[*d].name),
                    None => format!("submitted as job {id}"),
                }
            }
        };
        lines.push(format!("{:<28} {line}", c.name));
    }
    Ok(lines)
}

/// Accounting of jobs no longer queued: job id -> state (first word, `CANCELLED by 0` ->
/// `CANCELLED`). Empty when the cluster keeps no accounting.
fn accounting(ids: &[&str]) -> HashMap<String, String> {
    if ids.is_empty() {
        return HashMap::new();
    }
    let list = ids.join(",");
    let text = slurm("sacct", &["-n", "-P", "-X", "-j", &list, "-o", "JobID,State"]).unwrap_or_default();
    text.lines().filter_map(|l| {
        let (id, state) = l.trim().split_once('|')?;
        Some((id.to_string(), state.split_whitespace().next()?.to_string()))
    }).collect()
}

/// One line per case: done, running (job, generation), queued, blocked or failed, from the
/// folders, jobs.tsv, squeue and sacct.
pub(crate) fn status_lines(sw: &Sweep) -> Result<Vec<String>, String> {
    let jobs = read_jobs(sw);
    // a sweep never submitted (run on a workstation) has no jobs to ask the scheduler about
    let queued = if jobs.is_empty() { HashMap::new() } else { queue()? };
    let gone: Vec<&str> = jobs.values().filter(|id| !queued.contains_key(*id)).map(|s| s.as_str()).collect();
    let acct = accounting(&gone);
    let mut states: Vec<&str> = Vec::new();
    let mut lines = Vec::new();
    for c in &sw.cases {
        let dir = sw.out.join(&c.name);
        let seed = c.seed_from.map(|d| (sw.cases[d].name.as_str(), states[d]));
        let at = last_generation(&dir).map(|(s, g)| format!("set {s} generation {g}")).unwrap_or_else(|| "no generation yet".into());
        let job = jobs.get(&c.name).map(|id| Job { id, queued: queued.get(id), accounted: acct.get(id) });
        let (state, text) = case_state(status(&dir), job, seed, &at);
        states.push(state);
        lines.push(format!("{:<28} {text}", c.name));
    }
    Ok(lines)
}

/// A case's last job: its id, queue entry (state, reason) and accounting state.
struct Job<'a> {
    id: &'a str,
    queued: Option<&'a (String, String)>,
    accounted: Option<&'a String>,
}

/// A case's state word and its line; `seed`: its seed case's name and state word.
fn case_state(folder: &str, job: Option<Job>, seed: Option<(&str, &str)>, at: &str) -> (&'static str, String) {
    if folder == "done" {
        return ("done", match job { Some(j) => format!("done (job {})", j.id), None => "done".into() });
    }
    let seed_failed = seed.filter(|(_, s)| *s == "failed" || *s == "blocked");
    match job {
        Some(Job { id, queued: Some((state, reason)), .. }) => match (state.as_str(), reason.as_str()) {
            ("RUNNING" | "COMPLETING", _) => ("running", format!("running (job {id}, {at})")),
            (_, "DependencyNeverSatisfied") => ("blocked", format!("blocked (job {id}: its seed case {} failed)", seed.map(|s| s.0).unwrap_or("?"))),
            // before the scheduler's first pass the reason may still read Resources
            _ if seed.is_some_and(|s| s.1 != "done") => ("blocked", format!("blocked (job {id} waits for {})", seed.map(|s| s.0).unwrap_or("?"))),
            _ => ("queued", format!("queued (job {id}, {state}, {reason})")),
        },
        Some(Job { id, queued: None, accounted }) => match (accounted.map(|s| s.as_str()), seed_failed) {
            (Some("CANCELLED"), Some((s, _))) => ("blocked", format!("blocked (job {id} cancelled: its seed case {s} did not finish)")),
            (Some(st), _) => ("failed", format!("failed (job {id}: {st}; stopped at {at}; `--slurm` resubmits it and it resumes)")),
            (None, _) => ("failed", format!("failed (job {id} is no longer queued and has no accounting; {folder}, {at})")),
        },
        None => match seed_failed {
            Some((s, _)) => ("blocked", format!("blocked (not submitted; its seed case {s} did not finish)")),
            None if folder == "interrupted" => ("failed", format!("interrupted, not submitted ({at})")),
            None => ("todo", "not submitted".into()),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::parse_time;

    #[test]
    fn slurm_time_limits_parse_in_every_form_slurm_accepts() {
        for (t, secs) in [("90", 5400), ("1:30", 90), ("01:00:00", 3600), ("1-0", 86400), ("1-2:30", 95400), ("2-00:00:01", 172801)] {
            assert_eq!(parse_time(t), Ok(secs), "{t}");
        }
        for t in ["", "0", "00:00:00", "1:61:00", "1:00:60", "soon", "-1", "1-", "1:2:3:4"] {
            assert!(parse_time(t).is_err(), "{t}");
        }
    }
}
