//! `deficits:`: weakness and contracture as scale factors on a muscle's parameters.

use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

/// Scale factors on one muscle's parameters (1 = unchanged).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeficitSpec {
    /// Muscle name without side (with `side`), or a full name such as `soleus_r`.
    pub muscle: Spanned<String>,
    /// `both` (default), `r` or `l`.
    pub side: Option<Spanned<String>>,
    pub max_isometric_force: Option<Spanned<f64>>,
    pub optimal_fiber_length: Option<Spanned<f64>>,
    pub tendon_slack_length: Option<Spanned<f64>>,
}

/// The muscles one deficit names (one side, both sides, or a full name).
fn deficit_muscles(model: &Model, file: &str, i: usize, d: &DeficitSpec) -> Result<Vec<String>, InputError> {
    let line = Some(d.muscle.referenced.line());
    let side = d.side.as_ref().map(|s| s.value.as_str()).unwrap_or("both");
    if model.muscle_index(&d.muscle.value).is_some() {
        if d.side.is_some() {
            return Err(InputError::new(file, line, format!("deficits[{i}].side"), "give `side` only with a muscle name without _r/_l"));
        }
        return Ok(vec![d.muscle.value.clone()]);
    }
    match side {
        "both" => Ok(vec![format!("{}_r", d.muscle.value), format!("{}_l", d.muscle.value)]),
        "r" | "l" => Ok(vec![format!("{}_{side}", d.muscle.value)]),
        other => Err(InputError::new(file, d.side.as_ref().map(|s| s.referenced.line()), format!("deficits[{i}].side"),
            format!("`{other}`: expected both, r or l"))),
    }
}

/// Apply deficits to a model: factors on F_max, l_opt and l_slack.
pub fn apply_deficits(model: &mut Model, file: &str, deficits: &[DeficitSpec]) -> Result<(), InputError> {
    for (i, d) in deficits.iter().enumerate() {
        let line = Some(d.muscle.referenced.line());
        let names = deficit_muscles(model, file, i, d)?;
        let factors = [("max_isometric_force", &d.max_isometric_force), ("optimal_fiber_length", &d.optimal_fiber_length),
            ("tendon_slack_length", &d.tendon_slack_length)];
        if factors.iter().all(|(_, f)| f.is_none()) {
            return Err(InputError::new(file, line, format!("deficits[{i}]"), "no factor given (max_isometric_force, optimal_fiber_length, tendon_slack_length)"));
        }
        for (k, f) in factors {
            if let Some(f) = f
                && !(f.value > 0.0 && f.value.is_finite()) {
                    return Err(InputError::new(file, Some(f.referenced.line()), format!("deficits[{i}].{k}"), "factor must be positive"));
                }
        }
        for n in names {
            let mi = model.muscle_index(&n).ok_or_else(|| InputError::new(file, line, format!("deficits[{i}].muscle"),
                format!("model {} has no muscle `{n}`", model.name)))?;
            let m = &mut model.muscles[mi];
            if let Some(f) = &d.max_isometric_force { m.max_isometric_force *= f.value; }
            if let Some(f) = &d.optimal_fiber_length { m.optimal_fiber_length *= f.value; }
            if let Some(f) = &d.tendon_slack_length { m.tendon_slack_length *= f.value; }
            m.refresh_derived();
        }
    }
    Ok(())
}
