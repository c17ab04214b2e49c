//! clap value parsers for the command line's range checks: clap refuses the value before the
//! command runs, naming the flag (`invalid value '-1' for '--duration <DURATION>': must be a
//! positive number`), and a typed value reaches the command. One function per kind of
//! value; the limits are the scenario's (`scenario::MIN_STEP`, `MAX_DURATION`, the
//! optimizer's settings carry their own parsers, scenario/optimizer.rs), so a flag and a
//! scenario key accept the same values.

use crate::model::Integrator;
use crate::scenario;

fn number(s: &str) -> Result<f64, String> {
    s.trim().parse::<f64>().map_err(|_| format!("`{s}` is not a number"))
}

/// A finite number above 0 (`--output-interval`).
pub(crate) fn positive(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v.is_finite() && v > 0.0 { Ok(v) } else { Err(format!("must be a positive number, got {v}")) }
}

/// An integration step within [`scenario::MIN_STEP`, `scenario::MAX_STEP`] s, so a typo is
/// refused rather than run for hours or allocated.
pub fn step(s: &str) -> Result<f64, String> {
    let h = positive(s)?;
    if (scenario::MIN_STEP..=scenario::MAX_STEP).contains(&h) { Ok(h) } else {
        Err(format!("the integration step {h} s lies outside [{}, {}] s", scenario::MIN_STEP, scenario::MAX_STEP))
    }
}

/// A simulated duration: positive and at most `scenario::MAX_DURATION`.
pub(crate) fn duration(s: &str) -> Result<f64, String> {
    let d = positive(s)?;
    if d <= scenario::MAX_DURATION { Ok(d) } else { Err(format!("must be at most {} s, not {d}", scenario::MAX_DURATION)) }
}

/// semi_explicit_euler2's accuracy (`model::check_accuracy`'s range).
pub(crate) fn accuracy(s: &str) -> Result<f64, String> {
    crate::model::check_accuracy(number(s)?)
}

/// An excitation within [0, 1].
pub(crate) fn excitation(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if (0.0..=1.0).contains(&v) { Ok(v) } else { Err(format!("must be within [0, 1], got {v}")) }
}

/// A vertical force threshold as a fraction of body weight, within (0, 1).
pub(crate) fn body_weights(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v > 0.0 && v < 1.0 { Ok(v) } else { Err(format!("must be within (0, 1) body weights, got {v}")) }
}

/// A force of at least 0 N.
pub(crate) fn force(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v >= 0.0 && v.is_finite() { Ok(v) } else { Err(format!("must be a force of at least 0 N, got {v}")) }
}

/// A pelvis-definition offset in degrees: a few (Ong et al.'s 11.6); a quarter turn is
/// already no pelvis.
pub(crate) fn hip_offset(s: &str) -> Result<f64, String> {
    let v = number(s)?;
    if v.abs() <= 90.0 { Ok(v) } else { Err(format!("must be within [-90, 90] degrees, got {v}")) }
}

pub(crate) fn integrator(s: &str) -> Result<Integrator, String> {
    Integrator::from_name(s).ok_or_else(|| format!("unknown integrator `{s}` ({})", Integrator::NAMES))
}

/// `--threads`: within [1, 8 per core] (`super::check_threads`).
pub(crate) fn threads(s: &str) -> Result<usize, String> {
    let n = s.trim().parse::<usize>().map_err(|_| format!("`{s}` is not a whole number"))?;
    super::check_threads(n).map_err(|e| e.message)
}
