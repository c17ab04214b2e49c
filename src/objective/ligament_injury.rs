//! `ligament_injury`: the squared ligament (joint-limit) torques over time (Ong 2019 eq. 11).

use super::{non_negative, Declaration, Walk};
use crate::engine::State;
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct InjurySpec {
    pub(crate) weight: Spanned<f64>,
    /// Time average instead of the integral (SCONE's DofLimitMeasure); default false.
    pub(crate) average: Option<bool>,
    /// Only the ligaments of these coordinates; default all.
    pub(crate) coordinates: Option<Vec<Spanned<String>>>,
}

/// Ong et al. 2019's weight (eq. 6).
const WEIGHT: f64 = 0.1;

/// J_inj: the integral (or time average) of the squared ligament torques.
#[derive(Debug, Clone)]
pub struct LigamentInjury {
    pub(crate) weight: f64,
    average: bool,
    /// Per coordinate: whether its ligament torque counts.
    coordinates: Vec<bool>,
}

impl Declaration for LigamentInjury {
    type Spec = InjurySpec;
    const LABEL: &'static str = "inj";
    const DIGITS: usize = 1;

    fn compile(model: &Model, file: &str, spec: Option<&InjurySpec>) -> Result<LigamentInjury, InputError> {
        Ok(LigamentInjury {
            weight: non_negative(file, spec.map(|w| &w.weight), WEIGHT, "ligament_injury.weight")?,
            average: spec.and_then(|l| l.average).unwrap_or(false),
            coordinates: counted_coordinates(model, file, spec)?,
        })
    }

    fn unit(&self) -> &'static str {
        if self.average { "N^2 m^2" } else { "N^2 m^2 s" }
    }

    /// Sum of the squared ligament torques of the counted coordinates (N^2 m^2).
    fn rate(&self, model: &Model, st: &State) -> f64 {
        (0..model.ndof()).filter(|j| self.coordinates[*j]).map(|j| st.ligament_torque[j] * st.ligament_torque[j]).sum()
    }

    fn value(&self, integral: f64, walk: &Walk) -> f64 {
        if self.average { walk.average(integral) } else { integral }
    }
}

fn counted_coordinates(model: &Model, file: &str, spec: Option<&InjurySpec>) -> Result<Vec<bool>, InputError> {
    let Some(list) = spec.and_then(|s| s.coordinates.as_ref()) else { return Ok(vec![true; model.ndof()]) };
    let mut on = vec![false; model.ndof()];
    for c in list {
        let i = model.coordinate_index(&c.value).ok_or_else(|| InputError::new(file, Some(c.referenced.line()),
            "objective.ligament_injury.coordinates", format!("model {} has no coordinate `{}`", model.name, c.value)))?;
        on[i] = true;
    }
    Ok(on)
}
