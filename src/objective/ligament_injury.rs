//! `ligament_injury`: the squared ligament (joint-limit) torques over time (Ong 2019 eq. 11).

use super::*;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct InjurySpec {
    pub weight: Spanned<f64>,
    /// Time average instead of the integral (SCONE's DofLimitMeasure); default false.
    pub(crate) average: Option<bool>,
    /// Only the ligaments of these coordinates; default all.
    pub coordinates: Option<Vec<Spanned<String>>>,
}

pub(crate) fn injury_coordinates(model: &Model, file: &str, spec: Option<&InjurySpec>) -> Result<Vec<bool>, InputError> {
    let Some(list) = spec.and_then(|s| s.coordinates.as_ref()) else { return Ok(vec![true; model.ndof()]) };
    let mut on = vec![false; model.ndof()];
    for c in list {
        let i = model.coordinate_index(&c.value).ok_or_else(|| InputError::new(file, Some(c.referenced.line()),
            "objective.ligament_injury.coordinates", format!("model {} has no coordinate `{}`", model.name, c.value)))?;
        on[i] = true;
    }
    Ok(on)
}

/// Sum of the squared ligament torques of the counted coordinates (N^2 m^2).
pub(crate) fn squared_torque(model: &Model, obj: &Objective, st: &State) -> f64 {
    (0..model.ndof()).filter(|j| obj.injury_coordinates[*j]).map(|j| st.ligament_torque[j] * st.ligament_torque[j]).sum()
}
