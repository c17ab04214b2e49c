//! `gaitsim evaluate`: One closed-loop rollout of a scenario (parameter means, or a .par file's best values).

use crate::results::evaluate_into;
use crate::scenario;
use std::path::PathBuf;
use super::CmdResult;
use super::check_overwrite;
use super::integration_label;
use super::integration_overrides;
use super::scenario_values;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    pub(crate) scenario: String,
    /// SCONE-format parameter file (name best mean std).
    #[arg(long)]
    pub(crate) par: Option<String>,
    /// Output folder for trajectory.csv and summary.yaml.
    #[arg(long, default_value = "evaluate")]
    pub(crate) out: PathBuf,
    /// Trajectory row interval in seconds (rounded to whole integration steps).
    #[arg(long, default_value_t = 0.01, value_parser = super::values::positive)]
    pub(crate) output_interval: f64,
    /// Replace existing output files.
    #[arg(long)]
    pub(crate) force: bool,
    /// Integrator override: semi_implicit_euler, rk4 or semi_explicit_euler2 (a .scone file
    /// naming SemiExplicitEuler2 runs semi_explicit_euler2; `--integrator semi_implicit_euler`
    /// runs it at the fixed 1 ms of before).
    #[arg(long, value_parser = super::values::integrator)]
    pub(crate) integrator: Option<crate::model::Integrator>,
    /// Integration step override (s); semi_explicit_euler2's maximum step. Must divide the
    /// control interval.
    #[arg(long, value_parser = super::values::step)]
    pub(crate) step: Option<f64>,
    /// semi_explicit_euler2's accuracy override (the .scone file's integration_accuracy).
    #[arg(long, value_parser = super::values::accuracy)]
    pub(crate) accuracy: Option<f64>,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { scenario, par, out, output_interval, force, integrator, step, accuracy } = a;
    let mut sc = scenario::load(&scenario)?;
    integration_overrides(&mut sc, integrator, step, accuracy)?;
    let x = scenario_values(&sc, &par)?;
    let traj = out.join("trajectory.csv");
    let summ = out.join("summary.yaml");
    check_overwrite(&traj, force)?;
    check_overwrite(&summ, force)?;
    // an optimization folder: not while its optimization writes it (--force replaces files, not a running process's)
    let _lock = if out.join(crate::results::run::LOCK_FILE).exists() { Some(crate::results::run::lock_folder(&out, "--out")?) } else { None };
    let (s, wall) = evaluate_into(&sc, &x, &out, output_interval, par.as_deref(), None)?;
    match s.fall_time {
        Some(t) => outln!("fell at {t:.3} s{}", match (s.diverged, s.diverged_reason) {
            (true, Some(r)) => format!(" (simulation diverged: {r})"),
            (true, None) => " (simulation diverged)".to_string(),
            _ => String::new(),
        }),
        None => outln!("walked the full {:.3} s", s.duration),
    }
    outln!("integration: {}{}", integration_label(&sc.model), if s.substeps > 0 {
        format!(", {} steps, {} rejected", s.substeps, s.rejected_substeps) } else { String::new() });
    outln!("distance {:.3} m, speed {:.3} m/s, {} steps; {:.2} s wall (real-time factor {:.0})", s.distance, s.speed, s.steps,
        wall, s.duration / wall.max(1e-9));
    let t = &s.terms;
    let sum: Vec<String> = if sc.objective.measures.is_empty() {
        sc.objective.reported().map(|(i, x)| format!("{} x {} {:.4}", x.weight(), x.label(), t.values[i])).collect()
    } else {
        // SCONE's measures by name, as sconecmd prints them
        sc.objective.measures.iter().zip(&t.parts).map(|(m, p)| format!("{} {p:.4}", m.name)).collect()
    };
    outln!("J {:.4} = {}", t.total, sum.join(" + "));
    if let Some(g) = &t.gait {
        outln!("GaitMeasure: {} steps, step velocity {:.3} m/s", g.step_count, g.step_velocity);
    }
    outln!("wrote {} and {}", traj.display(), summ.display());
    Ok(())
}
