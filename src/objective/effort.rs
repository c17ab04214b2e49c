//! `effort`: SCONE-style muscle effort, activation^exponent or total force, optional.

use super::*;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct EffortSpec {
    pub weight: Spanned<f64>,
    /// Mean over time of the sum over muscles of activation^exponent (SCONE's effort); default 3.
    pub(crate) exponent: Option<Spanned<f64>>,
    /// `activation` (default: sum of activation^exponent) or `total_force` (SCONE's
    /// TotalForce: 1 + the sum of muscle forces, N).
    pub(crate) measure: Option<Spanned<String>>,
    /// Divide the integral by body mass and max(1 m, distance) instead of taking the time
    /// average (SCONE's use_cost_of_transport); default false.
    pub(crate) cost_of_transport: Option<bool>,
}

pub(crate) fn effort_measure(file: &str, spec: Option<&EffortSpec>) -> Result<bool, InputError> {
    match spec.and_then(|e| e.measure.as_ref()) {
        None => Ok(false),
        Some(m) if m.value == "activation" => Ok(false),
        Some(m) if m.value == "total_force" => Ok(true),
        Some(m) => Err(InputError::new(file, Some(m.referenced.line()), "objective.effort.measure", format!("`{}`: expected activation or total_force", m.value))),
    }
}

/// Effort per second at an evaluated state (0 unless the term is weighted). SCONE's
/// TotalForce effort is 1 + the summed muscle forces.
pub(crate) fn rate(model: &Model, obj: &Objective, st: &State) -> f64 {
    let mut effort = 0.0;
    if obj.w_effort > 0.0 {
        // tendon_force is in newtons already (the controller's force sensor divides by F_max)
        for i in 0..model.muscles.len() {
            effort += if obj.effort_total_force { st.fiber[i].tendon_force } else { st.activation[i].powf(obj.effort_exponent) };
        }
    }
    if obj.effort_total_force { 1.0 + effort } else { effort }
}
