//! `simulation:`: duration, integrator, step and accuracy, control and objective sampling
//! intervals, and fall height.

use super::base::Sourced;
use crate::error::InputError;
use crate::model::{check_accuracy, Integrator, Model};
use serde::Deserialize;
use serde_saphyr::Spanned;

/// Step bounds (s). Above 20 ms no model of ours is stable; below 10 us a 30 s rollout is
/// 3 million steps and the delay lines grow past what any study needs (the step study of
/// docs/engine.md converges at 0.1 ms).
pub(crate) const MIN_STEP: f64 = 1e-5;
pub(crate) const MAX_STEP: f64 = 0.02;
/// Longest simulated duration (s): 100 times the paper's 30 s trials.
pub(crate) const MAX_DURATION: f64 = 3000.0;
/// Default fall height: the model has fallen when its centre of mass is below this
/// fraction of its initial height: low enough that a deep crouch still walks, high enough
/// that a fall ends the rollout before the trunk lies on the ground (docs/objective.md).
const DEFAULT_FALL_HEIGHT: f64 = 0.8;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SimulationSpec {
    pub(crate) duration: Spanned<f64>,
    pub(crate) integrator: Option<Spanned<String>>,
    pub(crate) step: Option<Spanned<f64>>,
    /// semi_explicit_euler2's accuracy (Simbody's; default 1e-3). With that integrator
    /// `step` is its maximum step and the interval of each call (docs/engine.md).
    pub(crate) accuracy: Option<Spanned<f64>>,
    /// Controller update interval (SCONE's fixed_control_step_size); default: every step.
    pub(crate) control_step: Option<Spanned<f64>>,
    /// Objective sampling interval (SCONE's fixed_measure_step_size); default: the control interval.
    pub(crate) measure_step: Option<Spanned<f64>>,
    /// The model has fallen when its centre of mass is below this fraction of its initial height.
    pub(crate) fall_height: Option<Spanned<f64>>,
}

#[derive(Debug, Clone)]
pub struct Simulation {
    pub duration: f64,
    pub step: f64,
    pub(crate) control_every: u64,
    /// Steps between two samples of the objective's integrals (docs/objective.md).
    pub(crate) measure_every: u64,
    pub(crate) fall_height: f64,
}

impl Simulation {
    /// Integration steps per controller update.
    pub fn control_every(&self) -> u64 {
        self.control_every
    }
    /// Integration steps per sample of the objective.
    pub fn measure_every(&self) -> u64 {
        self.measure_every
    }
    /// The fall height: a fraction of the initial centre-of-mass height.
    pub fn fall_height(&self) -> f64 {
        self.fall_height
    }
    /// Sample the objective every `n` integration steps (for studies of its quadrature).
    pub fn set_measure_every(&mut self, n: std::num::NonZeroU64) {
        self.measure_every = n.get();
    }
}

/// Check the block and set the model's integrator and step from it.
pub(super) fn compile(sim_s: &Sourced<SimulationSpec>, model: &mut Model) -> Result<Simulation, InputError> {
    let sim = &sim_s.value;
    let path = &sim_s.file.display().to_string();
    let at = |s: &Spanned<f64>| Some(s.referenced.line());
    let duration = sim.duration.value;
    if !(duration > 0.0 && duration <= MAX_DURATION) {
        return Err(InputError::new(path, at(&sim.duration), "simulation.duration", format!("must be within (0, {MAX_DURATION}] s")));
    }
    if let Some(i) = &sim.integrator {
        model.integrator = Integrator::from_name(&i.value).ok_or_else(|| InputError::new(path, Some(i.referenced.line()),
            "simulation.integrator", format!("`{}`: expected {}", i.value, Integrator::NAMES)))?;
    }
    if let Some(s) = &sim.step {
        if !(MIN_STEP..=MAX_STEP).contains(&s.value) {
            return Err(InputError::new(path, at(s), "simulation.step", format!("must be within [{MIN_STEP}, {MAX_STEP}] s")));
        }
        model.step = s.value;
    }
    if let Some(a) = &sim.accuracy {
        if model.integrator != Integrator::SemiExplicitEuler2 {
            return Err(InputError::new(path, at(a), "simulation.accuracy",
                format!("only semi_explicit_euler2 takes an accuracy; the integrator here is {}", model.integrator.name())));
        }
        model.integration_accuracy = check_accuracy(a.value).map_err(|e| InputError::new(path, at(a), "simulation.accuracy", e))?;
    }
    let control_every = steps_per(&sim.control_step, model.step, path, "simulation.control_step")?.unwrap_or(1);
    // SCONE's default: the measures are updated with the controller
    let measure_every = steps_per(&sim.measure_step, model.step, path, "simulation.measure_step")?.unwrap_or(control_every);
    let fall_height = match &sim.fall_height {
        None => DEFAULT_FALL_HEIGHT,
        Some(f) if f.value > 0.0 && f.value < 1.0 => f.value,
        Some(f) => return Err(InputError::new(path, at(f), "simulation.fall_height", "must be within (0, 1)")),
    };
    Ok(Simulation { duration, step: model.step, control_every, measure_every, fall_height })
}

/// An interval given in seconds as a whole number of integration steps of `step`.
fn steps_per(interval: &Option<Spanned<f64>>, step: f64, path: &str, field: &str) -> Result<Option<u64>, InputError> {
    let Some(c) = interval else { return Ok(None) };
    let r = c.value / step;
    if !(r >= 0.999 && c.value <= MAX_STEP) || (r - r.round()).abs() > 1e-6 {
        return Err(InputError::new(path, Some(c.referenced.line()), field,
            format!("must be a whole multiple of the integration step {step} s, at most {MAX_STEP} s")));
    }
    Ok(Some(r.round() as u64))
}

/// Command-line overrides of a loaded scenario's integration (`--integrator`, `--step`,
/// `--accuracy` of evaluate and bench): the control and objective sampling intervals stay
/// as the scenario has them, so the step must divide them. Without `--step`,
/// semi_explicit_euler2 takes the control interval as its step (its maximum step, as
/// SCONE's max_integration_step_size) and another integrator keeps the scenario's step
/// (so `--integrator semi_implicit_euler` on a .scone file is the fixed 1 ms of before).
pub(crate) fn override_integration(sim: &mut Simulation, model: &mut Model, integrator: Option<Integrator>, step: Option<f64>,
    accuracy: Option<f64>) -> Result<(), InputError> {
    let cl = |field: &str, m: String| InputError::new("command line", None, field, m);
    let integrator = integrator.unwrap_or(model.integrator);
    let control = sim.step * sim.control_every as f64;
    let measure = sim.step * sim.measure_every as f64;
    let h = match step {
        Some(h) => h,
        None if integrator == Integrator::SemiExplicitEuler2 && model.integrator != integrator => control,
        None => sim.step,
    };
    if !(MIN_STEP..=MAX_STEP).contains(&h) {
        return Err(cl("--step", format!("the integration step {h} s lies outside [{MIN_STEP}, {MAX_STEP}] s")));
    }
    let whole = |interval: f64| {
        let r = interval / h;
        (r >= 0.999 && (r - r.round()).abs() <= 1e-6).then(|| r.round() as u64)
    };
    let (Some(control_every), Some(measure_every)) = (whole(control), whole(measure)) else {
        return Err(cl("--step", format!("{h} s does not divide the scenario's control interval {control} s and objective \
            sampling interval {measure} s")));
    };
    if let Some(a) = accuracy {
        if integrator != Integrator::SemiExplicitEuler2 {
            return Err(cl("--accuracy", format!("only semi_explicit_euler2 takes an accuracy, not {}", integrator.name())));
        }
        model.integration_accuracy = check_accuracy(a).map_err(|e| cl("--accuracy", e))?;
    }
    model.integrator = integrator;
    model.step = h;
    sim.step = h;
    sim.control_every = control_every;
    sim.measure_every = measure_every;
    Ok(())
}
