//! `deficits:`: weakness and contracture as scale factors on a muscle's parameters.

use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

/// Scale factors on one muscle's parameters (1 = unchanged).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct DeficitSpec {
    /// Muscle name without side (with `side`), or a full name such as `soleus_r`.
    pub(crate) muscle: Spanned<String>,
    /// `both` (default), `right` or `left` (`r`, `l` too).
    pub(crate) side: Option<Spanned<String>>,
    pub(crate) max_isometric_force: Option<Spanned<f64>>,
    pub(crate) optimal_fiber_length: Option<Spanned<f64>>,
    pub(crate) tendon_slack_length: Option<Spanned<f64>>,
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
        "right" | "r" => Ok(vec![format!("{}_r", d.muscle.value)]),
        "left" | "l" => Ok(vec![format!("{}_l", d.muscle.value)]),
        other => Err(InputError::new(file, d.side.as_ref().map(|s| s.referenced.line()), format!("deficits[{i}].side"),
            format!("`{other}`: expected both, right or left (or r, l)"))),
    }
}

/// The physical range of each factor (docs/scenarios.md, "Deficits"): weakness to any
/// positive fraction, strength at most ten times; a fiber from a tenth to twice its optimal
/// length (Ong's severe contracture is 0.55); a tendon from half to twice its slack length.
pub(crate) const FACTOR_RANGES: [(&str, f64, f64); 3] =
    [("max_isometric_force", 0.0, 10.0), ("optimal_fiber_length", 0.1, 2.0), ("tendon_slack_length", 0.5, 2.0)];

/// The factors a deficit gives, each checked against its range, with its line.
fn checked_factors(file: &str, i: usize, d: &DeficitSpec) -> Result<Vec<(&'static str, f64, u64)>, InputError> {
    let given = [&d.max_isometric_force, &d.optimal_fiber_length, &d.tendon_slack_length];
    let mut out = Vec::new();
    for ((key, lo, hi), f) in FACTOR_RANGES.iter().zip(given) {
        let Some(f) = f else { continue };
        let ok = f.value.is_finite() && f.value <= *hi && if *lo == 0.0 { f.value > 0.0 } else { f.value >= *lo };
        if !ok {
            let range = if *lo == 0.0 { format!("(0, {hi}]") } else { format!("[{lo}, {hi}]") };
            return Err(InputError::new(file, Some(f.referenced.line()), format!("deficits[{i}].{key}"),
                format!("factor {} is outside its physical range {range}", f.value)));
        }
        out.push((*key, f.value, f.referenced.line()));
    }
    if out.is_empty() {
        return Err(InputError::new(file, Some(d.muscle.referenced.line()), format!("deficits[{i}]"),
            "no factor given (max_isometric_force, optimal_fiber_length, tendon_slack_length)"));
    }
    Ok(out)
}

/// Apply deficits to a model: factors on F_max, l_opt and l_slack, recorded in
/// `model.deficits`. A muscle's property named twice is an error: the factors would
/// multiply, which no one writing two entries means.
pub(crate) fn apply_deficits(model: &mut Model, file: &str, deficits: &[DeficitSpec]) -> Result<(), InputError> {
    for (i, d) in deficits.iter().enumerate() {
        let line = Some(d.muscle.referenced.line());
        let names = deficit_muscles(model, file, i, d)?;
        let factors = checked_factors(file, i, d)?;
        for n in names {
            let mi = model.muscle_index(&n).ok_or_else(|| InputError::new(file, line, format!("deficits[{i}].muscle"),
                format!("model {} has no muscle `{n}`", model.name)))?;
            for &(property, factor, at) in &factors {
                if let Some(first) = model.deficits.iter().find(|a| a.muscle == n && a.property == property) {
                    return Err(InputError::new(file, Some(at), format!("deficits[{i}].{property}"),
                        format!("`{n}` {property} is already scaled at {}:{}; give one factor per muscle, side and property", first.file, first.line)));
                }
                let m = &mut model.muscles[mi];
                match property {
                    "max_isometric_force" => m.max_isometric_force *= factor,
                    "optimal_fiber_length" => m.optimal_fiber_length *= factor,
                    _ => m.tendon_slack_length *= factor,
                }
                model.deficits.push(crate::model::AppliedDeficit { muscle: n.clone(), property, factor, file: file.to_string(), line: at });
            }
            model.muscles[mi].refresh_derived();
        }
    }
    Ok(())
}
