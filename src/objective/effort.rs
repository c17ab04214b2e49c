//! `effort`: SCONE-style muscle effort, activation^exponent or total force, optional.

use super::{non_negative, Declaration, Walk};
use crate::engine::State;
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct EffortSpec {
    pub(crate) weight: Spanned<f64>,
    /// Mean over time of the sum over muscles of activation^exponent (SCONE's effort); default 3.
    pub(crate) exponent: Option<Spanned<f64>>,
    /// `activation` (default: sum of activation^exponent) or `total_force` (SCONE's
    /// TotalForce: 1 + the sum of muscle forces, N).
    pub(crate) measure: Option<Spanned<String>>,
    /// Divide the integral by body mass and max(1 m, distance) instead of taking the time
    /// average (SCONE's use_cost_of_transport); default false.
    pub(crate) cost_of_transport: Option<bool>,
}

/// SCONE's EffortMeasure default exponent (activation cubed).
const EXPONENT: f64 = 3.0;

/// J_eff: the time average (or the integral over mass and distance) of the muscles' effort.
#[derive(Debug, Clone)]
pub struct Effort {
    /// 0 by default: Ong's objective has no effort term.
    pub(crate) weight: f64,
    exponent: f64,
    /// SCONE's TotalForce instead of activation^exponent.
    total_force: bool,
    cost_of_transport: bool,
}

impl Declaration for Effort {
    type Spec = EffortSpec;
    const LABEL: &'static str = "effort";
    const DIGITS: usize = 3;
    const OPTIONAL: bool = true;

    fn compile(_model: &Model, file: &str, spec: Option<&EffortSpec>) -> Result<Effort, InputError> {
        Ok(Effort {
            weight: non_negative(file, spec.map(|e| &e.weight), 0.0, "effort.weight")?,
            exponent: spec.and_then(|e| e.exponent.as_ref()).map_or(EXPONENT, |v| v.value),
            total_force: total_force(file, spec)?,
            cost_of_transport: spec.and_then(|e| e.cost_of_transport).unwrap_or(false),
        })
    }

    fn unit(&self) -> &'static str {
        if self.total_force { "N" } else { "1" }
    }

    /// Effort per second at an evaluated state (0 unless the term is weighted). SCONE's
    /// TotalForce effort is 1 + the summed muscle forces.
    fn rate(&self, model: &Model, st: &State) -> f64 {
        let mut effort = 0.0;
        if self.weight > 0.0 {
            // tendon_force is in newtons already (the controller's force sensor divides by F_max)
            for i in 0..model.muscles.len() {
                effort += if self.total_force { st.fiber[i].tendon_force } else { st.activation[i].powf(self.exponent) };
            }
        }
        if self.total_force { 1.0 + effort } else { effort }
    }

    fn value(&self, integral: f64, walk: &Walk) -> f64 {
        if self.cost_of_transport { integral / (walk.total_mass * walk.distance.abs().max(1.0)) } else { walk.average(integral) }
    }
}

fn total_force(file: &str, spec: Option<&EffortSpec>) -> Result<bool, InputError> {
    match spec.and_then(|e| e.measure.as_ref()) {
        None => Ok(false),
        Some(m) if m.value == "activation" => Ok(false),
        Some(m) if m.value == "total_force" => Ok(true),
        Some(m) => Err(InputError::new(file, Some(m.referenced.line()), "objective.effort.measure", format!("`{}`: expected activation or total_force", m.value))),
    }
}
