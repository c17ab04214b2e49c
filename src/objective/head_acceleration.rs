//! `head_acceleration`: the squared head acceleration beyond its limits (Ong 2019 eq. 12).

use super::*;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct HeadSpec {
    pub weight: Option<Spanned<f64>>,
    /// Allowed |a_x| and |a_y| in units of g (Ong 2019: 0.25 and 0.5).
    pub(crate) limit_x: Option<Spanned<f64>>,
    pub(crate) limit_y: Option<Spanned<f64>>,
    /// `g` (default) or `m/s2` (SCONE's BodyMeasure), for the limits and the penalty.
    pub unit: Option<Spanned<String>>,
    /// Time average instead of the integral (SCONE's RangePenalty mode average); default false.
    pub(crate) average: Option<bool>,
}

pub(crate) fn head_unit(model: &Model, file: &str, spec: Option<&HeadSpec>) -> Result<f64, InputError> {
    match spec.and_then(|h| h.unit.as_ref()) {
        None => Ok(model.gravity.norm()),
        Some(u) if u.value == "g" => Ok(model.gravity.norm()),
        Some(u) if u.value == "m/s2" => Ok(1.0),
        Some(u) => Err(InputError::new(file, Some(u.referenced.line()), "objective.head_acceleration.unit", format!("`{}`: expected g or m/s2", u.value))),
    }
}

/// Squared excess of the head's acceleration over its limits, per second (unit^2), or None
/// for a model without a head point.
pub(crate) fn penalty_rate(model: &Model, obj: &Objective, st: &State) -> Option<f64> {
    let (seg, p) = model.head_point.as_ref()?;
    // in units of g (or m/s^2), like the limits: J_head is in g^2 s (docs/objective.md)
    let acc = point_acceleration(model, st, *seg, p) / obj.head_unit;
    let ex = out_of_range(acc.x, -obj.head_limit[0], obj.head_limit[0]);
    let ey = out_of_range(acc.y, -obj.head_limit[1], obj.head_limit[1]);
    Some(ex * ex + ey * ey)
}
