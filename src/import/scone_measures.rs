//! SCONE measures -> our `objective.measures` (docs/scone.md, "SCONE's objective"): the
//! measure tree as SCONE computes it, each top-level measure a reported part under its SCONE
//! name. A CompositeMeasure at the top lists the parts (its weight multiplies theirs); one
//! below it becomes a part summing its children. Supported: GaitMeasure, EffortMeasure
//! (TotalForce, Uchida2016), DofLimitMeasure on the limit moment, BodyMeasure with an
//! acceleration range; thresholds other than 0 (which never acts on these non-negative
//! results) and every other option are errors naming their line.

use super::ptree::{strtod_prefix, PNode};
use super::yaml_out::{num, quoted};
use crate::error::InputError;

type R<T> = Result<T, InputError>;
type Out = Vec<(PNode, String)>;

fn unsupported(n: &PNode, block: &str) -> InputError {
    n.err(format!("`{}` in {block} is not supported (docs/scone.md lists what is)", n.key))
}

fn number(n: &PNode) -> R<f64> {
    strtod_prefix(&n.value).ok_or_else(|| n.err(format!("`{}` is not a number", n.value)))
}

/// The model's measure: `objective` gets the `measures:` list, `simulation` the
/// GaitMeasure's termination height as `fall_height`.
pub(super) fn measure(m: &PNode, objective: &mut Out, simulation: &mut Out) -> R<()> {
    let w = weight(m)?;
    let mut parts = Vec::new();
    if kind(m) == "CompositeMeasure" {
        for sub in composite_children(m)? {
            parts.push((sub.clone(), entry(sub, w, simulation)?));
        }
    } else {
        parts.push((m.clone(), entry(m, w, simulation)?));
    }
    objective.push((m.clone(), "measures:".to_string()));
    objective.extend(parts.into_iter().map(|(n, e)| (n, format!("  - {e}"))));
    Ok(())
}

fn kind(m: &PNode) -> String {
    m.get("type").map(|t| t.value.trim().to_string()).unwrap_or_default()
}

/// The `Measures` block of a CompositeMeasure.
fn composite_children(m: &PNode) -> R<Vec<&PNode>> {
    let mut out = Vec::new();
    for c in &m.children {
        match c.key.as_str() {
            "type" | "name" | "weight" | "threshold" => {}
            "Measures" => out.extend(c.children.iter()),
            _ => return Err(unsupported(c, "CompositeMeasure")),
        }
    }
    Ok(out)
}

/// Weight of a measure (threshold 0 only).
fn weight(m: &PNode) -> R<f64> {
    let mut w = 1.0;
    for c in &m.children {
        match c.key.as_str() {
            "weight" => w = number(c)?,
            "threshold" if number(c)? != 0.0 => return Err(c.err("only threshold = 0 is supported")),
            _ => {}
        }
    }
    Ok(w)
}

/// SCONE's name of a measure: `name`, else the dof, the effort type, the body or the type
/// (Measure::GetName and the measures' constructors).
fn name(m: &PNode) -> String {
    let key = |k: &str| m.get(k).map(|n| n.value.trim().to_string());
    key("name").or_else(|| match kind(m).as_str() {
        "DofLimitMeasure" => key("dof"),
        "EffortMeasure" => key("measure_type"),
        "BodyMeasure" => key("body"),
        _ => None,
    }).unwrap_or_else(|| kind(m))
}

/// One flow-mapping entry of the list: name, weight (times `scale`) and its kind.
fn entry(m: &PNode, scale: f64, simulation: &mut Out) -> R<String> {
    let w = scale * weight(m)?;
    let body = match kind(m).as_str() {
        "CompositeMeasure" => {
            let subs: R<Vec<String>> = composite_children(m)?.into_iter().map(|s| entry(s, 1.0, simulation)).collect();
            format!("measures: [{}]", subs?.join(", "))
        }
        "GaitMeasure" => gait(m, simulation)?,
        "EffortMeasure" => effort(m)?,
        "DofLimitMeasure" => dof_limit(m)?,
        "BodyMeasure" => body(m)?,
        k => return Err(m.err(format!("measure type `{k}` is not supported (CompositeMeasure, GaitMeasure, EffortMeasure, \
            DofLimitMeasure, BodyMeasure)"))),
    };
    Ok(format!("{{name: {}, weight: {}, {body}}}", quoted(&name(m)), num(w)))
}

fn gait(m: &PNode, simulation: &mut Out) -> R<String> {
    let mut keys = Vec::new();
    for c in &m.children {
        match c.key.as_str() {
            "type" | "name" | "weight" | "threshold" => {}
            k @ ("min_velocity" | "max_velocity" | "load_threshold" | "min_step_duration" | "min_norm_velocity") => {
                keys.push(format!("{k}: {}", num(number(c)?)));
            }
            "initiation_steps" => {
                let n = number(c)?;
                if !(n >= 0.0 && n.fract() == 0.0 && n < 1e6) {
                    return Err(c.err("initiation_steps must be a whole number of steps"));
                }
                keys.push(format!("initiation_steps: {n}"));
            }
            "termination_height" => simulation.push((c.clone(), format!("fall_height: {}", num(number(c)?)))),
            _ => return Err(unsupported(c, "GaitMeasure")),
        }
    }
    Ok(format!("gait: {{{}}}", keys.join(", ")))
}

fn effort(m: &PNode) -> R<String> {
    let mut kind = String::new();
    let mut keys = Vec::new();
    let mut slow: Vec<String> = Vec::new();
    for c in &m.children {
        match c.key.as_str() {
            "type" | "name" | "weight" | "threshold" => {}
            "measure_type" => kind = c.value.trim().to_string(),
            "use_cost_of_transport" => keys.push(format!("cost_of_transport: {}", number(c)? != 0.0)),
            "min_distance" => keys.push(format!("min_distance: {}", num(number(c)?))),
            "specific_tension" => keys.push(format!("specific_tension: {}", num(number(c)?))),
            "MuscleProperties" => {
                for p in &c.children {
                    let muscle = p.get("muscle").ok_or_else(|| p.err("MuscleProperties needs `muscle`"))?;
                    let r = p.get("slow_twitch_ratio").ok_or_else(|| p.err("MuscleProperties needs `slow_twitch_ratio`"))?;
                    if let Some(o) = p.children.iter().find(|k| k.key != "muscle" && k.key != "slow_twitch_ratio") {
                        return Err(unsupported(o, "MuscleProperties"));
                    }
                    let v = number(r)?;
                    if !(0.0..=1.0).contains(&v) {
                        return Err(r.err("slow_twitch_ratio must be within [0, 1]"));
                    }
                    slow.push(format!("{}: {}", quoted(muscle.value.trim().trim_end_matches('*')), num(v)));
                }
            }
            _ => return Err(unsupported(c, "EffortMeasure")),
        }
    }
    let measure = match kind.as_str() {
        // TotalForce uses neither the specific tension nor the fibre ratios (SCONE's
        // EffortMeasure::GetTotalForce); they are read and checked only.
        "TotalForce" => {
            keys.retain(|k| !k.starts_with("specific_tension"));
            slow.clear();
            "total_force"
        }
        "Uchida2016" => "uchida2016",
        o => return Err(m.err(format!("EffortMeasure `{o}` is not supported (TotalForce, Uchida2016)"))),
    };
    if !slow.is_empty() {
        keys.push(format!("slow_twitch: {{{}}}", slow.join(", ")));
    }
    keys.insert(0, format!("measure: {measure}"));
    Ok(format!("effort: {{{}}}", keys.join(", ")))
}

fn dof_limit(m: &PNode) -> R<String> {
    let mut dof = None;
    let mut keys = Vec::new();
    for c in &m.children {
        match c.key.as_str() {
            "type" | "name" | "weight" | "threshold" => {}
            "dof" => dof = Some(c.value.trim().to_string()),
            k @ ("squared_force_penalty" | "abs_force_penalty") => keys.push(format!("{k}: {}", num(number(c)?))),
            _ => return Err(unsupported(c, "DofLimitMeasure")),
        }
    }
    let dof = dof.ok_or_else(|| m.err("DofLimitMeasure needs `dof`"))?;
    keys.insert(0, format!("coordinate: {}", quoted(&dof)));
    Ok(format!("dof_limit: {{{}}}", keys.join(", ")))
}

fn body(m: &PNode) -> R<String> {
    let (mut body, mut offset, mut dir, mut range) = (None, None, None, None);
    for c in &m.children {
        match c.key.as_str() {
            "type" | "name" | "weight" | "threshold" => {}
            "body" => body = Some(c.value.trim().to_string()),
            "offset" => offset = Some(planar(c, "offset")?),
            "direction" => dir = Some(planar(c, "direction")?),
            "acceleration" => range = Some(range_penalty(c)?),
            _ => return Err(unsupported(c, "BodyMeasure")),
        }
    }
    let body = body.ok_or_else(|| m.err("BodyMeasure needs `body`"))?;
    let dir = dir.ok_or_else(|| m.err("only a BodyMeasure with a `direction` is supported (not the magnitude)"))?;
    let range = range.ok_or_else(|| m.err("only BodyMeasures with an `acceleration` range are supported"))?;
    let offset = offset.map(|o| format!(", offset: [{}, {}]", num(o[0]), num(o[1]))).unwrap_or_default();
    Ok(format!("body: {{body: {}{offset}, direction: [{}, {}], {range}}}", quoted(&body), num(dir[0]), num(dir[1])))
}

/// `[x y 0]`: a vector in the sagittal plane.
fn planar(c: &PNode, what: &str) -> R<[f64; 2]> {
    let v: Vec<f64> = c.value.trim().trim_start_matches('[').trim_end_matches(']').split_whitespace()
        .map(|t| t.parse::<f64>().map_err(|_| c.err(format!("`{t}` is not a number")))).collect::<R<_>>()?;
    match v[..] {
        [x, y, 0.0] => Ok([x, y]),
        _ => Err(c.err(format!("{what} must be [x y 0] (the model is planar)"))),
    }
}

/// A range penalty `{ min max squared_penalty abs_penalty mode = average }`.
fn range_penalty(c: &PNode) -> R<String> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    let mut keys = Vec::new();
    for k in &c.children {
        match k.key.as_str() {
            "min" => lo = number(k)?,
            "max" => hi = number(k)?,
            "squared_penalty" | "squared_range_penalty" => keys.push(format!("squared_penalty: {}", num(number(k)?))),
            "abs_penalty" | "abs_range_penalty" => keys.push(format!("abs_penalty: {}", num(number(k)?))),
            "mode" if k.value.trim() == "average" => {}
            _ => return Err(unsupported(k, "range penalty")),
        }
    }
    if !(lo <= hi) {
        return Err(c.err("min must not exceed max"));
    }
    let bound = |v: f64| if v.is_finite() { num(v) } else if v > 0.0 { ".inf".into() } else { "-.inf".into() };
    keys.insert(0, format!("min: {}, max: {}", bound(lo), bound(hi)));
    Ok(keys.join(", "))
}
