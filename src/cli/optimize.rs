//! `gaitsim optimize`: Optimize a scenario's free parameters with CMA-ES (sets of parallel runs).

use crate::error::InputError;
use crate::optim::protocol::Progress;
use crate::optim::protocol::Settings;
use crate::results::optimize_into;
use crate::scenario;
use crate::scenario::Scenario;
use std::path::PathBuf;
use super::CmdResult;
use super::scenario_seed;
use super::thread_count;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
/// `gaitsim optimize`'s arguments (the Python package parses them too, then calls `run_with`).
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// Scenario file (default: the built-in scenarios/ong2019/healthy_self_selected.yaml).
    pub(crate) scenario: Option<String>,
    /// Initial guess: a .par file (default: the scenario's init_file or means; for the
    /// built-in scenario, the built-in scenarios/ong2019/init/healthy.par).
    #[arg(long)]
    pub(crate) init: Option<String>,
    /// CMA-ES and protocol settings (declared in scenario/optimizer.rs); each wins over the
    /// scenario's `optimizer:` key of the same name.
    #[command(flatten)]
    pub(crate) settings: scenario::OptimizerFlags,
    /// Worker threads (default: all cores).
    #[arg(long, value_parser = super::values::threads)]
    pub(crate) threads: Option<usize>,
    /// Result folder (default: results/<scenario name>/<date-time>-s<seed>); must not exist.
    #[arg(long, conflicts_with = "resume")]
    pub(crate) out: Option<PathBuf>,
    /// Continue the optimization in this result folder from its last checkpoint.
    #[arg(long)]
    pub(crate) resume: Option<PathBuf>,
    /// No progress bar; a line every 10 generations.
    #[arg(long)]
    pub(crate) quiet: bool,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let quiet = a.quiet;
    let bar = if quiet { indicatif::ProgressBar::hidden() } else {
        indicatif::ProgressBar::new(0).with_style(indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} generation  {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()))
    };
    // SIGTERM, SIGUSR1 or a first Ctrl-C stop it after the generation in progress
    let (sc, dir, outcome) = run_with(a, true, |sc, g| {
        bar.set_length(g.length);
        bar.set_position(g.position);
        bar.set_message(g.line(&sc.objective));
        if quiet && g.generation.is_multiple_of(10) {
            eprintln!("{}", g.line(&sc.objective));
        }
    })?;
    bar.finish();
    if let Some(b) = &outcome.best {
        outln!("best J {:.4}: {}", outcome.progress.best_f, crate::optim::protocol::terms_line(&sc.objective, &b.terms));
        outln!("best rollout: {} {:.2} s, {:.3} m/s, {} steps", if b.fell { "fell after" } else { "walked" }, b.duration, b.speed, b.steps);
    }
    outln!("{} rollouts in {:.1} s wall ({:.1} rollouts/s, {} threads); {} sets, {} evaluations in total",
        outcome.rollouts, outcome.wall, outcome.rollouts as f64 / outcome.wall.max(1e-9), outcome.threads, outcome.progress.set, outcome.progress.evaluations);
    outln!("wrote {}", dir.join("best.par").display());
    if !outcome.progress.finished && crate::optim::stop::requested() {
        let p = &outcome.progress;
        return Err(Box::new(crate::optim::stop::Stopped { what: "the optimization".into(), set: p.set as u64, generation: p.generation(),
            resume: format!("`gaitsim optimize --resume {}` continues it", dir.display()) }));
    }
    Ok(())
}

/// What an optimization run returns to its caller: the protocol's outcome and the thread count.
pub struct RunOutcome {
    /// Protocol state at the end; `finished` false after a stop.
    pub progress: Progress,
    /// The best point's rollout; None after a stop.
    pub best: Option<crate::rollout::RolloutSummary>,
    /// Wall-clock time of this call (s).
    pub wall: f64,
    /// Rollouts run in this call.
    pub rollouts: u64,
    /// Worker threads used.
    pub threads: usize,
}

/// `run` without its output: the flags checked, the folder started (or resumed), the
/// optimization run with `on_generation` after every generation. With `signals`, SIGTERM,
/// SIGUSR1 and SIGINT request a stop (the command line; a library caller such as the Python
/// package calls `optim::stop::request` itself). Returns the scenario, the folder and the outcome.
pub fn run_with(a: Args, signals: bool, mut on_generation: impl FnMut(&Scenario, &crate::optim::protocol::GenerationReport))
    -> Result<(Scenario, PathBuf, RunOutcome), Box<dyn std::error::Error>> {
    let Args { scenario, init, settings, threads, out, resume, quiet } = a;
    let over = settings.spec();
    let threads = thread_count(threads)?;
    // `_lock` keeps the folder to this process until the optimization ends
    let (sc, st, dir, progress, _lock) = match &resume {
        Some(d) => {
            if init.is_some() {
                return Err(InputError::new("command line", None, "--init", "a resumed optimization keeps its starting point").into());
            }
            let given = scenario.as_deref().map(scenario::load).transpose()?;
            let r = crate::results::run::resume(d, given.as_ref(), &over, threads, quiet)?;
            report_resume(d, &r.progress);
            (r.scenario, r.settings, d.clone(), r.progress, r.lock)
        }
        None => {
            let embedded = scenario.is_none();
            let sc = match &scenario {
                Some(p) => scenario::load(p)?,
                None => scenario::load_embedded()?,
            };
            let st = Settings::resolve(&over, &sc.optimizer, threads, quiet).map_err(|e| if e.overridden {
                InputError::new("command line", None, format!("--{}", e.key.replace('_', "-")), e.message)
            } else {
                crate::optim::protocol::settings_blame(&sc, &e)
            })?;
            let dir = crate::results::run::default_dir(&sc, &st, &out);
            let seed = starting_point(&sc, &st, &init, embedded)?;
            let (progress, lock) = crate::results::run::start(&sc, &st, &seed, &dir, embedded)?;
            (sc, st, dir, progress, lock)
        }
    };
    eprintln!("optimizing {} ({} parameters): {} runs x lambda {} per generation, up to {} generations x {} sets, {} threads; results in {}",
        sc.name, sc.params.len(), st.runs, progress.runs[0].p.lambda, st.max_generations, st.max_sets, st.threads, dir.display());
    if signals {
        crate::optim::stop::on_signals()?;
    }
    let outcome = optimize_into(&sc, &st, &dir, progress, |g| on_generation(&sc, g))?;
    let outcome = RunOutcome { progress: outcome.progress, best: outcome.best, wall: outcome.wall, rollouts: outcome.rollouts, threads: st.threads };
    Ok((sc, dir, outcome))
}

fn report_resume(d: &std::path::Path, p: &Progress) {
    if p.finished {
        eprintln!("{}: this optimization already finished (set {}, best J {:.4})", d.display(), p.set, p.best_f);
    } else if p.evaluations == 0 {
        eprintln!("{}: no generation was checkpointed; starting it again with its recorded settings", d.display());
    } else {
        eprintln!("resuming {} at set {} generation {} (best J {:.4})", d.display(), p.set, p.generation(), p.best_f);
    }
}

/// The starting distribution: `--init`, the built-in init, the scenario's init_file, or
/// its declared means and stds.
fn starting_point(sc: &Scenario, st: &Settings, init: &Option<String>, embedded: bool) -> Result<crate::io::par::Seed, InputError> {
    Ok(match (init, embedded) {
        (Some(p), _) => scenario_seed(sc, p, st)?,
        (None, true) => {
            let text = scenario::Embedded::get(std::path::Path::new(scenario::EMBEDDED_INIT_PAR)).unwrap_or("");
            crate::io::par::seed_from_text(scenario::EMBEDDED_INIT_PAR, text, &sc.params, &st.seeding)?.0
        }
        (None, false) => match &sc.optimizer.init_file {
            // the scenario's own initial guess (SCONE's init_file), relative to it
            Some(f) => scenario_seed(sc, &scenario::rel(&sc.file, f).display().to_string(), st)?,
            None => crate::io::par::Seed::declared(&sc.params),
        },
    })
}
