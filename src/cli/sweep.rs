//! `gaitsim sweep`: Run a sweep of optimizations (cases seeded from each other), then summarise them.

use super::CmdResult;
use super::thread_count;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    pub(crate) sweep: String,
    /// Print the plan (order, seeds, which results exist) and stop.
    #[arg(long)]
    pub(crate) dry_run: bool,
    /// Only analyse the finished cases and write the summary (run nothing).
    #[arg(long, conflicts_with = "dry_run")]
    pub(crate) summarise_only: bool,
    /// Run only this case (its seed case must be finished), as one job of a cluster would;
    /// the summary is left to `--summarise-only`.
    #[arg(long, conflicts_with_all = ["dry_run", "summarise_only"])]
    pub(crate) case: Option<String>,
    /// Submit the cases to Slurm instead: one sbatch job per case, each seeding edge an
    /// afterok dependency; finished cases are skipped, queued ones kept (docs/slurm.md).
    /// With --dry-run: print the scripts and the dependency graph, submit nothing.
    #[arg(long, conflicts_with_all = ["summarise_only", "case", "status"])]
    pub(crate) slurm: bool,
    /// Slurm partition of the jobs (default: the cluster's).
    #[arg(long, requires = "slurm", value_parser = crate::sweep::slurm::parse_name)]
    pub(crate) partition: Option<String>,
    /// Time limit per job, HH:MM:SS or D-HH:MM:SS (default: the partition's). A job warned
    /// of its limit checkpoints and requeues itself.
    #[arg(long, requires = "slurm", value_parser = check_time)]
    pub(crate) time: Option<String>,
    /// CPUs per job, which become the case's threads (default: the cluster's, usually 1).
    #[arg(long, requires = "slurm", value_parser = clap::value_parser!(u32).range(1..=4096))]
    pub(crate) cpus_per_task: Option<u32>,
    /// Slurm account charged for the jobs.
    #[arg(long, requires = "slurm", value_parser = crate::sweep::slurm::parse_name)]
    pub(crate) account: Option<String>,
    /// Show each case as done, running (job, generation), queued, blocked or failed, from
    /// the folders and Slurm's squeue and sacct.
    #[arg(long, conflicts_with_all = ["dry_run", "summarise_only", "case"])]
    pub(crate) status: bool,
    #[arg(long, value_parser = super::values::threads)]
    pub(crate) threads: Option<usize>,
    #[arg(long)]
    pub(crate) quiet: bool,
}

fn check_time(s: &str) -> Result<String, String> {
    crate::sweep::slurm::parse_time(s).map(|_| s.to_string())
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { sweep, dry_run, summarise_only, case, slurm, partition, time, cpus_per_task, account, status, threads, quiet } = a;
    let sw = crate::sweep::load(&sweep)?;
    if status {
        outln!("sweep {} -> {}", sw.name, sw.out.display());
        for l in crate::sweep::slurm::status_lines(&sw)? {
            outln!("  {l}");
        }
        return Ok(());
    }
    outln!("sweep {} -> {} ({} cases, {} at a time)", sw.name, sw.out.display(), sw.cases.len(), sw.parallel);
    for l in crate::sweep::plan(&sw) {
        outln!("  {l}");
    }
    if slurm {
        let opts = crate::sweep::slurm::Options { partition, time, cpus_per_task: cpus_per_task.map(|c| c as usize), account };
        return submit_to_slurm(&sw, &sweep, &opts, dry_run);
    }
    if dry_run {
        return Ok(());
    }
    let threads = thread_count(threads)?;
    if let Some(name) = case {
        // a scheduler's warning (time limit, scancel, preemption) stops the case after a checkpoint
        crate::optim::stop::on_signals()?;
        crate::sweep::run_one(&sw, &name, threads, quiet, &|line| eprintln!("{line}"))?;
        outln!("case {name}: {}", crate::sweep::status(&sw.out.join(&name)));
        return Ok(());
    }
    if !summarise_only {
        // a signal stops every running case after its checkpoint, and no new case starts
        crate::optim::stop::on_signals()?;
        crate::sweep::run(&sw, threads, quiet, &|line| eprintln!("{line}"))?;
    }
    let n = crate::sweep::summarise(&sw, &|line| eprintln!("{line}"))?;
    outln!("wrote {} ({} cases analysed)", sw.out.join("sweep_summary.csv").display(), n);
    Ok(())
}

/// `--slurm`: the scripts and graph (dry run), or the submission.
fn submit_to_slurm(sw: &crate::sweep::Sweep, sweep: &str, opts: &crate::sweep::slurm::Options, dry_run: bool) -> CmdResult {
    // jobs start elsewhere: every path they use is absolute
    let exe = std::env::current_exe().and_then(|p| p.canonicalize()).map_err(|e| format!("cannot locate the gaitsim binary: {e}"))?;
    let file = std::path::Path::new(sweep).canonicalize().map_err(|e| format!("{sweep}: {e}"))?;
    let workdir = std::env::current_dir()?;
    if dry_run {
        outln!("{}", crate::sweep::slurm::dry_run(sw, opts, &exe, &file, &workdir).trim_end());
        return Ok(());
    }
    for l in crate::sweep::slurm::submit(sw, opts, &exe, &file, &workdir)? {
        outln!("  {l}");
    }
    outln!("follow it with: gaitsim sweep {sweep} --status");
    Ok(())
}
