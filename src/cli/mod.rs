//! Command-line interface. Every command returns a Result; main prints the error and
//! exits non-zero, so bad input never panics.

use crate::error::InputError;
use crate::model::compile::{embedded_default_model, load_model};
use crate::model::Model;
use crate::io::par::{read_par, values_from_par};
use crate::optim::protocol::Settings;
use crate::scenario::Scenario;
use clap::{Parser, Subcommand};

/// println! without the panic when stdout is closed early (`gaitsim ... | head -1`).
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// The `gaitsim` command line.
#[derive(Parser)]
#[command(name = "gaitsim", version = crate::VERSION, about = "Predictive gait simulation: planar musculoskeletal model, reflex control, CMA-ES")]
pub struct Cli {
    /// The subcommand to run.
    #[command(subcommand)]
    pub command: Command,
}

mod simulate;
mod geometry;
mod bench;
pub mod optimize;
mod analyze;
mod sweep;
mod check;
mod convert;
mod evaluate;
mod static_opt;
mod induced;
mod values;

/// What every command returns; main prints the error and exits non-zero.
pub(crate) type CmdResult = Result<(), Box<dyn std::error::Error>>;

/// `gaitsim`'s subcommands, each in its own file under cli/.
#[derive(Subcommand)]
pub enum Command {
    /// Open-loop forward simulation of a model under given excitations.
    Simulate(simulate::Args),
    /// Muscle lengths and moment arms at given poses.
    Geometry(geometry::Args),
    /// Single-threaded rollout speed of the full model.
    Bench(bench::Args),
    /// Optimize a scenario's free parameters with CMA-ES (sets of parallel runs).
    Optimize(optimize::Args),
    /// Gait analysis of a result against normative data (Schwartz et al. 2008).
    Analyze(analyze::Args),
    /// Induced accelerations of a result: which sources support and propel the body.
    Induced(induced::Args),
    /// Run a sweep of optimizations (cases seeded from each other), then summarise them.
    Sweep(sweep::Args),
    /// Validate a scenario and the model it names; list its free parameters.
    Check(check::Args),
    /// Write a SCONE scenario (.scone) or OpenSim model (.osim) in our YAML formats.
    Convert(convert::Args),
    /// One closed-loop rollout of a scenario (parameter means, or a .par file's best values).
    Evaluate(evaluate::Args),
    /// Static optimization of a result's gait (criteria I-IV, physiological, opensim), scored against the simulation.
    StaticOpt(static_opt::Args),
}

pub(crate) fn model_arg(m: &Option<String>) -> Result<Model, InputError> {
    match m {
        Some(p) => load_model(p),
        None => Ok(embedded_default_model()),
    }
}

/// `--integrator`, `--step`, `--accuracy` on a loaded scenario (`Scenario::override_integration`).
/// The values are clap's, already within their ranges (`values`).
pub(crate) fn integration_overrides(sc: &mut Scenario, integrator: Option<crate::model::Integrator>, step: Option<f64>,
    accuracy: Option<f64>) -> Result<(), InputError> {
    if integrator.is_none() && step.is_none() && accuracy.is_none() {
        return Ok(());
    }
    sc.override_integration(integrator, step, accuracy)
}

/// How the scenario integrates, for the one-line reports: the integrator, its step (the
/// maximum step of semi_explicit_euler2) and accuracy.
pub(crate) fn integration_label(m: &Model) -> String {
    match m.integrator {
        crate::model::Integrator::SemiExplicitEuler2 => format!("semi_explicit_euler2 at accuracy {} (max step {} s)", m.integration_accuracy, m.step),
        i => format!("{} at {} s", i.name(), m.step),
    }
}

/// The model file's own step, for a command given no `--step`: within the same bounds as
/// the flag (`values::step`), so a model that asks for 1e-9 s is refused, not run for hours.
pub(crate) fn model_step(model: &Model) -> Result<f64, InputError> {
    values::step(&model.step.to_string())
        .map_err(|m| InputError::new("command line", None, "--step", format!("the model's integration.step: {m}; give --step")))
}

/// An output file is replaced only with --force.
pub(crate) fn check_overwrite(path: &std::path::Path, force: bool) -> Result<(), InputError> {
    crate::io::guard_overwrite(path, crate::io::Replacing::File, force, "--out")
}

/// Parameter vector of a scenario: declared means, or a .par file's best values.
pub(crate) fn scenario_values(sc: &Scenario, par: &Option<String>) -> Result<Vec<f64>, InputError> {
    match par {
        None => Ok(sc.params.means()),
        Some(p) => {
            let entries = read_par(p)?;
            let (x, coverage) = values_from_par(p, &entries, &sc.params)?;
            for line in coverage.describe(p, "mean") {
                eprintln!("{line}");
            }
            Ok(x)
        }
    }
}

/// The starting distribution of an optimization seeded from the .par at `p`.
pub(crate) fn scenario_seed(sc: &Scenario, p: &str, st: &Settings) -> Result<crate::io::par::Seed, InputError> {
    let (seed, coverage) = crate::io::par::read_seed(p, &sc.params, &st.seeding)?;
    let mut lines = coverage.describe(p, "mean and std");
    lines[0].push_str(&format!(" (mean from the {} column, width from the {})",
        if st.seeding.mean == crate::io::par::InitMean::Mean { "mean" } else { "best" },
        if st.seeding.std == crate::io::par::InitStd::File { "file's std column" } else { "scenario" }));
    for line in lines {
        eprintln!("{line}");
    }
    if let Some(w) = crate::io::par::narrow_seed_warning(&seed, &sc.params, p) {
        eprintln!("{w}");
    }
    Ok(seed)
}

/// Most worker threads per core: more only adds switching (and a typo such as
/// `--threads 100000` would spawn until the system refuses).
const MAX_THREADS_PER_CORE: usize = 8;

pub(crate) fn cores() -> usize {
    std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)
}

/// The `--threads` count: the one given, else every core; checked by `check_threads`.
pub fn thread_count(threads: Option<usize>) -> Result<usize, InputError> {
    check_threads(threads.unwrap_or_else(cores))
}

/// `n` when within [1, 8 x cores] (`MAX_THREADS_PER_CORE`), else a refusal of `--threads`.
pub fn check_threads(n: usize) -> Result<usize, InputError> {
    let max = MAX_THREADS_PER_CORE * cores();
    if n == 0 || n > max {
        return Err(InputError::new("command line", None, "--threads", format!(
            "must be within [1, {max}] ({MAX_THREADS_PER_CORE} per core on this machine), not {n}")));
    }
    Ok(n)
}

/// An analysis folder's analysis is replaced only with --force.
pub(crate) fn prepare_out(out: &std::path::Path, force: bool) -> Result<(), InputError> {
    let replacing = crate::io::Replacing::AnyOf { files: &["analysis.json", "compare.json"], what: "an analysis" };
    crate::io::guard_overwrite(out, replacing, force, "--out")
}

/// Run the parsed command line's subcommand.
pub fn run(cli: Cli) -> CmdResult {
    match cli.command {
        Command::Simulate(a) => simulate::run(a),
        Command::Geometry(a) => geometry::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Optimize(a) => optimize::run(a),
        Command::Analyze(a) => analyze::run(a),
        Command::Induced(a) => induced::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Check(a) => check::run(a),
        Command::Convert(a) => convert::run(a),
        Command::Evaluate(a) => evaluate::run(a),
        Command::StaticOpt(a) => static_opt::run(a),
    }
}
