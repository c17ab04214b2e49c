//! `speed`: the penalty for steps outside the speed band, or a fall (Ong 2019 eq. 9-10), and
//! SCONE's GaitMeasure form.

use super::{field_error, non_negative, Declaration, Walk};
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

/// The scenario's `objective.speed` block: weight, speed band (m/s) and penalty form.
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct SpeedSpec {
    pub(crate) weight: Option<Spanned<f64>>,
    /// m/s; absent = unbounded.
    pub(crate) min: Option<Spanned<f64>>,
    pub(crate) max: Option<Spanned<f64>>,
    /// SCONE's GaitMeasure penalty per step: clamp(1 - violation / v_n, -1, 1) with
    /// v_n = max(min(|min|, |max|), 0.1), instead of max(0, 1 - violation); default false.
    pub(crate) scone: Option<bool>,
}

/// Ong et al. 2019's weight (eq. 6).
const WEIGHT: f64 = 10000.0;

/// J_spd: 1 for a fall at once, 0 for a walk within the band throughout.
#[derive(Debug, Clone)]
pub struct Speed {
    /// Weight w_spd of the term in J (Ong 2019 eq. 6; default 10 000).
    pub weight: f64,
    /// The band (m/s); unbounded by default.
    pub min: f64,
    /// Upper end of the band (m/s); infinite when unbounded.
    pub max: f64,
    /// SCONE's GaitMeasure penalty (`scone_speed_term`).
    scone: bool,
}

impl Declaration for Speed {
    type Spec = SpeedSpec;
    const LABEL: &'static str = "spd";
    const DIGITS: usize = 4;

    fn compile(_model: &Model, file: &str, speed: Option<&SpeedSpec>) -> Result<Speed, InputError> {
        let s = Speed {
            weight: non_negative(file, speed.and_then(|s| s.weight.as_ref()), WEIGHT, "speed.weight")?,
            min: speed.and_then(|s| s.min.as_ref()).map_or(f64::NEG_INFINITY, |v| v.value),
            max: speed.and_then(|s| s.max.as_ref()).map_or(f64::INFINITY, |v| v.value),
            scone: speed.and_then(|s| s.scone).unwrap_or(false),
        };
        if !(s.min <= s.max) {
            return Err(field_error(file, speed.and_then(|s| s.max.as_ref()), "speed.max", "min must not exceed max"));
        }
        Ok(s)
    }

    fn unit(&self) -> &'static str {
        "1"
    }

    fn value(&self, _: f64, walk: &Walk) -> f64 {
        let term = if self.scone { scone_speed_term } else { speed_term };
        term(walk.strikes, walk.end, walk.t_des, self.min, self.max).0
    }
}

/// Ong 2019 eq. 10: distance of x outside [lo, hi] (0 inside).
#[inline]
pub fn out_of_range(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo { lo - x } else if x > hi { x - hi } else { 0.0 }
}

/// J_spd (Ong 2019 eq. 9-10 with t_des as normaliser): 1 - sum_s (t_s / t_des) v_pen,s,
/// v_pen = max(0, 1 - out_of_range(v_s)). `marks` are (time, com x) at the start and at each
/// foot strike; the stretch after the last strike is a step too. After a fall the rest of
/// t_des counts as a step with v_pen = 0.
pub fn speed_term(marks: &[(f64, f64)], end: (f64, f64), t_des: f64, vmin: f64, vmax: f64) -> (f64, Vec<f64>) {
    let steps = step_speeds(marks, end);
    let sum: f64 = steps.iter().map(|(dt, v)| dt / t_des * (1.0 - out_of_range(*v, vmin, vmax)).max(0.0)).sum();
    ((1.0 - sum).clamp(0.0, 1.0), steps.iter().map(|s| s.1).collect())
}

/// (duration, mean speed) of every step between successive marks, the stretch to `end`
/// included.
pub(crate) fn step_speeds(marks: &[(f64, f64)], end: (f64, f64)) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = marks.to_vec();
    if pts.last().map(|p| end.0 - p.0 > 1e-9).unwrap_or(true) {
        pts.push(end);
    }
    pts.windows(2).filter(|w| w[1].0 - w[0].0 > 0.0).map(|w| (w[1].0 - w[0].0, (w[1].1 - w[0].1) / (w[1].0 - w[0].0))).collect()
}

/// SCONE's GaitMeasure (docs/scone.md): 1 - sum_s dt_s q_s / (sum_s dt_s + fall time), with
/// q = clamp(1 - violation / v_n, -1, 1), v_n = max(min(|v_min|, |v_max|), 0.1); the time
/// left to t_des after a fall counts with q = 0.
pub fn scone_speed_term(marks: &[(f64, f64)], end: (f64, f64), t_des: f64, vmin: f64, vmax: f64) -> (f64, Vec<f64>) {
    let vn = vmin.abs().min(vmax.abs()).max(0.1);
    let steps = step_speeds(marks, end);
    let sum: f64 = steps.iter().map(|(dt, v)| dt * (1.0 - out_of_range(*v, vmin, vmax) / vn).clamp(-1.0, 1.0)).sum();
    let total: f64 = steps.iter().map(|s| s.0).sum();
    let fall = (t_des - total).max(0.0);
    (if total + fall > 0.0 { 1.0 - sum / (total + fall) } else { 1.0 }, steps.iter().map(|s| s.1).collect())
}
