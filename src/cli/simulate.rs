//! `gaitsim simulate`: Open-loop forward simulation of a model under given excitations.

use crate::engine::State;
use crate::error::InputError;
use crate::io::csv_rows::{io_error, CsvRows};
use crate::scenario;
use crate::simulate::Excitation;
use crate::simulate::SimOptions;
use std::ops::ControlFlow;
use std::path::PathBuf;
use std::time::Instant;
use super::CmdResult;
use super::check_overwrite;
use super::model_arg;
use super::model_step;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// Model file (default: the embedded models/ong2019.yaml).
    #[arg(long)]
    pub(crate) model: Option<String>,
    /// Simulated time in seconds.
    #[arg(long, default_value_t = 1.0, value_parser = super::values::duration)]
    pub(crate) duration: f64,
    /// Constant excitation for every muscle (default: a demo pattern).
    #[arg(long, conflicts_with = "excitation_csv", value_parser = super::values::excitation)]
    pub(crate) excitation: Option<f64>,
    /// CSV with a `time` column and one column per muscle.
    #[arg(long)]
    pub(crate) excitation_csv: Option<String>,
    /// Initial state YAML (coordinates, speeds, activations by name).
    #[arg(long)]
    pub(crate) init: Option<String>,
    /// Comma-separated coordinates held at their initial value.
    #[arg(long, value_delimiter = ',')]
    pub(crate) lock: Vec<String>,
    /// Integration step (default: the model's).
    #[arg(long, value_parser = super::values::step)]
    pub(crate) step: Option<f64>,
    /// Output row interval in seconds.
    #[arg(long, default_value_t = 0.001, value_parser = super::values::positive)]
    pub(crate) output_interval: f64,
    /// Output CSV.
    #[arg(long, default_value = "run.csv")]
    pub(crate) out: PathBuf,
    /// Replace an existing output file.
    #[arg(long)]
    pub(crate) force: bool,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { model, duration, excitation, excitation_csv, init, lock, step, output_interval, out, force } = a;
    let model = model_arg(&model)?;
    let step = match step { Some(h) => h, None => model_step(&model)? };
    // Rows must fall on steps: use the largest step <= the requested one that divides
    // the output interval (a 2 ms model step with 1 ms output runs at 1 ms).
    let substeps = (output_interval / step - 1e-9).ceil().max(1.0);
    let effective = output_interval / substeps;
    if effective < scenario::MIN_STEP {
        return Err(InputError::new("command line", None, "--output-interval", format!(
            "rows every {output_interval} s need an integration step of {effective} s, below the smallest, {} s", scenario::MIN_STEP)).into());
    }
    if (effective - step).abs() > 1e-12 * step {
        eprintln!("note: integration step {step} s reduced to {effective} s so rows fall every {output_interval} s");
    }
    let step = effective;
    check_overwrite(&out, force)?;
    let exc = match (excitation, excitation_csv) {
        (Some(v), _) => Excitation::Constant(v),
        (None, Some(p)) => Excitation::from_csv(&model, &p)?,
        (None, None) => Excitation::Demo,
    };
    let mut st = match &init {
        Some(p) => scenario::start::load_init(&model, p)?,
        None => scenario::start::grounded_state(&model),
    };
    for name in &lock {
        let i = model.coordinate_index(name).ok_or_else(|| InputError::new("command line", None, "--lock",
            format!("unknown coordinate `{name}` in model {}", model.name)))?;
        st.locked[i] = true;
        st.u[i] = 0.0;
    }
    let t0 = Instant::now();
    // rows stream into a temporary file, renamed into place when the run is complete
    let mut rows = CsvRows::new(crate::io::AtomicFile::create(&out)?, &crate::simulate::header(&model))?;
    let mut failed = None;
    let mut write_row = |st: &State| match crate::simulate::write_row(&model, st, &mut rows) {
        Ok(()) => ControlFlow::Continue(()),
        Err(e) => {
            failed = Some(io_error(e));
            ControlFlow::Break(())
        }
    };
    let s = crate::simulate::run(&model, &mut st, &exc, &SimOptions { duration, step, output_interval }, Some(&mut write_row));
    if let Some(e) = failed {
        return Err(crate::io::with_path(e, &out).into());
    }
    rows.finish().map_err(|e| crate::io::with_path(e, &out))?.finish()?;
    eprintln!("simulated {:.3} s in {} steps of {} s ({:.2} s wall){}; wrote {}", s.simulated_time, s.steps, step,
        t0.elapsed().as_secs_f64(), if s.diverged { "; SIMULATION DIVERGED and was stopped" } else { "" }, out.display());
    Ok(())
}
