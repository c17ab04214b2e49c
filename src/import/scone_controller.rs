//! SCONE's GaitStateController -> our controller block (docs/controller.md). Each
//! comma-separated group of a ConditionalController's `states` is its own instance with its own
//! `S<mask>.` parameters (SCONE's GaitStateController), so it becomes one `conditional` entry.
//! A FeedForwardController with a degree-0 Polynomial is a constant C0 on every muscle of the
//! leg (`target: "*"`), named `S<mask>.<muscle>.C0` as in SCONE.

use super::ptree::PNode;
use super::scone::param;
use super::yaml_out::quoted;
use crate::error::InputError;

type R<T> = Result<T, InputError>;
type Out = Vec<(PNode, String)>;

fn unsupported(n: &PNode, block: &str) -> InputError {
    n.err(format!("`{}` in {block} is not supported (docs/scone.md lists what is)", n.key))
}

fn flag(n: &PNode) -> R<bool> {
    match n.value.trim() {
        "1" | "true" => Ok(true),
        "0" | "false" => Ok(false),
        v => Err(n.err(format!("`{v}`: expected 0 or 1"))),
    }
}

pub(super) fn controllers(c: &PNode, out: &mut Out) -> R<()> {
    let list: Vec<&PNode> = if c.key == "Controller" { vec![c] } else { c.children.iter().collect() };
    let [g] = list.as_slice() else {
        return Err(c.err("exactly one controller (a GaitStateController) is supported"));
    };
    if g.key != "Controller" || g.get("type").map(|t| t.value.as_str()) != Some("GaitStateController") {
        return Err(g.err("only a GaitStateController is supported as the model's controller"));
    }
    // SCONE's OpenSim 3 model takes each leg's foot as the femur's first child's first child
    // (Model_Simbody::CreateLegs, scone 2018): the talus in Ong et al.'s model.
    let symmetric = match g.get("symmetric") {
        Some(k) => flag(k)?,
        None => true,
    };
    out.push(((*g).clone(), format!("symmetric: {symmetric}\nfoot_body: upper_body_grandchild")));
    for k in &g.children {
        let l = |t: String| (k.clone(), t);
        match k.key.as_str() {
            "type" => {}
            "landing_threshold" | "stance_load_threshold" | "swing_load_threshold" | "late_stance_threshold"
            | "liftoff_threshold" => out.push(l(format!("{}: {}", k.key, param(k)?))),
            "leg_load_sensor_delay" => out.push(l(format!("leg_load_sensor_delay: {}", k.value.trim()))),
            "symmetric" => {}
            "ConditionalControllers" => {
                out.push((k.clone(), "conditional:".into()));
                for cc in &k.children {
                    conditional(cc, out)?;
                }
            }
            _ => return Err(unsupported(k, "GaitStateController")),
        }
    }
    Ok(())
}

fn conditional(cc: &PNode, out: &mut Out) -> R<()> {
    if cc.key != "ConditionalController" {
        return Err(unsupported(cc, "ConditionalControllers"));
    }
    let mut states = None;
    let mut controller = None;
    for k in &cc.children {
        match k.key.as_str() {
            "states" => states = Some(k),
            "Controller" => controller = Some(k),
            _ => return Err(unsupported(k, "ConditionalController")),
        }
    }
    let states = states.ok_or_else(|| cc.err("ConditionalController needs `states`"))?;
    let ctrl = controller.ok_or_else(|| cc.err("ConditionalController needs a Controller"))?;
    let body = controller_body(ctrl)?;
    // SCONE splits `states` on `,` and `;`: each group is its own controller instance.
    for group in states.value.split([',', ';']).map(str::trim).filter(|g| !g.is_empty()) {
        out.push((states.clone(), format!("  - states: {}", quoted(group))));
        // a child controller that sets `symmetric` keeps it; otherwise it inherits the
        // GaitStateController's (ReflexController, FeedForwardController: INIT_PROP with
        // the location's symmetry as default)
        if let Some(k) = ctrl.get("symmetric") {
            out.push((k.clone(), format!("    symmetric: {}", flag(k)?)));
        }
        out.push((ctrl.clone(), "    reflexes:".into()));
        for (n, t) in &body {
            out.push((n.clone(), t.clone()));
        }
    }
    Ok(())
}

/// The reflex entries of a FeedForwardController or ReflexController, as YAML lines.
fn controller_body(ctrl: &PNode) -> R<Vec<(PNode, String)>> {
    let kind = ctrl.get("type").map(|t| t.value.clone()).unwrap_or_default();
    let mut out = Vec::new();
    for k in &ctrl.children {
        match (kind.as_str(), k.key.as_str()) {
            (_, "type") => {}
            (_, "symmetric") => {
                flag(k)?;
            }
            ("FeedForwardController", "Function") => feed_forward(k, &mut out)?,
            ("ReflexController", "Reflexes") => {
                for r in &k.children {
                    reflex(r, &mut out)?;
                }
            }
            ("FeedForwardController" | "ReflexController", _) => return Err(unsupported(k, &kind)),
            _ => return Err(ctrl.err(format!("controller type `{kind}` is not supported (FeedForwardController, ReflexController)"))),
        }
    }
    Ok(out)
}

fn feed_forward(f: &PNode, out: &mut Out) -> R<()> {
    if f.get("type").map(|t| t.value.as_str()) != Some("Polynomial") {
        return Err(f.err("only a Polynomial function is supported"));
    }
    let mut c0 = None;
    for k in &f.children {
        match k.key.as_str() {
            "type" => {}
            "degree" | "order" => {
                if k.value.trim() != "0" {
                    return Err(k.err("only degree-0 (constant) polynomials are supported"));
                }
            }
            "coefficient0" => c0 = Some(k),
            _ => return Err(unsupported(k, "Polynomial")),
        }
    }
    let c0 = c0.ok_or_else(|| f.err("Polynomial needs coefficient0"))?;
    out.push((f.clone(), "      - target: \"*\"  # FeedForwardController: every muscle of the leg".into()));
    out.push((c0.clone(), format!("        C0: {}", param(c0)?)));
    Ok(())
}

const GAINS: &[&str] = &["KL", "L0", "KV", "V0", "KF", "F0", "KP", "P0", "C0"];

fn reflex(r: &PNode, out: &mut Out) -> R<()> {
    if r.key != "Reflex" {
        return Err(unsupported(r, "Reflexes"));
    }
    let kind = r.get("type").map(|t| t.value.clone()).unwrap_or_default();
    if kind != "MuscleReflex" && kind != "DofReflex" {
        return Err(r.err(format!("reflex type `{kind}` is not supported (MuscleReflex, DofReflex)")));
    }
    let target = r.get("target").ok_or_else(|| r.err("a reflex needs `target`"))?;
    out.push((target.clone(), format!("      - target: {}", quoted(target.value.trim()))));
    for k in &r.children {
        let l = |t: String| (k.clone(), t);
        match k.key.as_str() {
            "type" | "target" => {}
            "source" => out.push(l(format!("        source: {}", quoted(k.value.trim())))),
            "delay" | "min_control_value" | "max_control_value" => out.push(l(format!("        {}: {}", k.key, param(k)?))),
            "allow_neg_L" | "allow_neg_V" | "allow_neg_F" if kind == "MuscleReflex" => out.push(l(format!("        {}: {}", k.key, flag(k)?))),
            "allow_neg_P" | "allow_neg_V" if kind == "DofReflex" => out.push(l(format!("        {}: {}", k.key, flag(k)?))),
            g if GAINS.contains(&g) => out.push(l(format!("        {g}: {}", param(k)?))),
            _ => return Err(unsupported(k, &kind)),
        }
    }
    Ok(())
}
