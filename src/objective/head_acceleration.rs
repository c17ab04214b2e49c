//! `head_acceleration`: the squared head acceleration beyond its limits (Ong 2019 eq. 12).

use super::{non_negative, out_of_range, Declaration, Walk};
use crate::engine::{point_acceleration, State};
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct HeadSpec {
    pub(crate) weight: Option<Spanned<f64>>,
    /// Allowed |a_x| and |a_y| in units of g (Ong 2019: 0.25 and 0.5).
    pub(crate) limit_x: Option<Spanned<f64>>,
    pub(crate) limit_y: Option<Spanned<f64>>,
    /// `g` (default) or `m/s2` (SCONE's BodyMeasure), for the limits and the penalty.
    pub(crate) unit: Option<Spanned<String>>,
    /// Time average instead of the integral (SCONE's RangePenalty mode average); default false.
    pub(crate) average: Option<bool>,
}

/// Ong et al. 2019's weight (eq. 6).
const WEIGHT: f64 = 0.25;
/// Head acceleration limits (g), fore-aft and vertical (Ong et al. 2019, eq. 12).
const LIMIT: [f64; 2] = [0.25, 0.5];

/// J_head: the integral (or time average) of the head's squared acceleration beyond its
/// limits.
#[derive(Debug, Clone)]
pub struct HeadAcceleration {
    pub(crate) weight: f64,
    /// In `unit`s.
    limit: [f64; 2],
    /// m/s^2 per unit of the limits and penalty (g, or 1 for m/s^2).
    unit: f64,
    average: bool,
}

impl Declaration for HeadAcceleration {
    type Spec = HeadSpec;
    const LABEL: &'static str = "head";
    const DIGITS: usize = 2;

    fn compile(model: &Model, file: &str, head: Option<&HeadSpec>) -> Result<HeadAcceleration, InputError> {
        Ok(HeadAcceleration {
            weight: non_negative(file, head.and_then(|h| h.weight.as_ref()), WEIGHT, "head_acceleration.weight")?,
            limit: [non_negative(file, head.and_then(|h| h.limit_x.as_ref()), LIMIT[0], "head_acceleration.limit_x")?,
                non_negative(file, head.and_then(|h| h.limit_y.as_ref()), LIMIT[1], "head_acceleration.limit_y")?],
            unit: head_unit(model, file, head)?,
            average: head.and_then(|h| h.average).unwrap_or(false),
        })
    }

    fn unit(&self) -> &'static str {
        match (self.unit == 1.0, self.average) {
            (false, false) => "g^2 s",
            (false, true) => "g^2",
            (true, false) => "(m/s^2)^2 s",
            (true, true) => "(m/s^2)^2",
        }
    }

    /// Squared excess of the head's acceleration over its limits, per second (unit^2); 0
    /// for a model without a head point.
    fn rate(&self, model: &Model, st: &State) -> f64 {
        let Some((seg, p)) = model.head_point.as_ref() else { return 0.0 };
        // in units of g (or m/s^2), like the limits: J_head is in g^2 s (docs/objective.md)
        let acc = point_acceleration(model, st, *seg, p) / self.unit;
        let ex = out_of_range(acc.x, -self.limit[0], self.limit[0]);
        let ey = out_of_range(acc.y, -self.limit[1], self.limit[1]);
        ex * ex + ey * ey
    }

    fn value(&self, integral: f64, walk: &Walk) -> f64 {
        if self.average { walk.average(integral) } else { integral }
    }
}

fn head_unit(model: &Model, file: &str, spec: Option<&HeadSpec>) -> Result<f64, InputError> {
    match spec.and_then(|h| h.unit.as_ref()) {
        None => Ok(model.gravity.norm()),
        Some(u) if u.value == "g" => Ok(model.gravity.norm()),
        Some(u) if u.value == "m/s2" => Ok(1.0),
        Some(u) => Err(InputError::new(file, Some(u.referenced.line()), "objective.head_acceleration.unit", format!("`{}`: expected g or m/s2", u.value))),
    }
}
