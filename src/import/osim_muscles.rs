//! OpenSim muscles -> our muscle entries. Thelen2003Muscle maps property by property onto
//! `thelen2003`; properties the file leaves out take the defaults of the OpenSim version that
//! wrote the document (docs/models.md cites them). Millard2012EquilibriumMuscle runs as
//! `m2012fast` (Hyfydy's polynomial approximation of Millard's curves) with the file's
//! strains, time constants and damping.

use super::osim::{func_node, Version};
use super::xml::{path_leaf, Xml, R};
use super::yaml_out::{num, nums, quoted, Yaml};
use roxmltree::Node;

/// Thelen2003Muscle defaults for properties a file omits, as (our key, value).
/// OpenSim 3.3 (Ong et al.'s version): opensim-core branch OpenSim32 at dc916c09,
/// OpenSim/Actuators/Thelen2003Muscle.cpp constructProperties() lines 161-173
/// (`constructProperty_Flen(1.4); //was 1.8`, `FmaxTendonStrain(0.04); // was 0.033`);
/// activation 0.015/0.050 s; v_max 10 l_opt/s from Muscle; minimum activation 0.01 from the
/// internal MuscleFirstOrderActivationDynamicModel (not a file property in 3.3).
pub(crate) const THELEN_DEFAULTS_V3: &[(&str, f64)] = &[
    ("max_contraction_velocity", 10.0),
    ("activation_time_constant", 0.015),
    ("deactivation_time_constant", 0.05),
    ("minimum_activation", 0.01),
    ("tendon_strain_at_max_force", 0.04),
    ("passive_strain_at_max_force", 0.6),
    ("passive_shape", 5.0),
    ("active_shape", 0.45),
    ("force_velocity_af", 0.25),
    ("force_velocity_flen", 1.4),
    ("force_velocity_extrapolation", 0.95),
];
/// OpenSim 4.x: the same values (tag 4.6, Thelen2003Muscle.cpp lines 177-193), where
/// minimum_activation became a property (default 0.01).
pub(crate) const THELEN_DEFAULTS_V4: &[(&str, f64)] = THELEN_DEFAULTS_V3;

/// OpenSim property -> our key (Thelen2003Muscle).
const THELEN_MAP: &[(&str, &str)] = &[
    ("max_contraction_velocity", "max_contraction_velocity"),
    ("activation_time_constant", "activation_time_constant"),
    ("deactivation_time_constant", "deactivation_time_constant"),
    ("minimum_activation", "minimum_activation"),
    ("FmaxTendonStrain", "tendon_strain_at_max_force"),
    ("FmaxMuscleStrain", "passive_strain_at_max_force"),
    ("KshapePassive", "passive_shape"),
    ("KshapeActive", "active_shape"),
    ("Af", "force_velocity_af"),
    ("Flen", "force_velocity_flen"),
    ("fv_linear_extrap_threshold", "force_velocity_extrapolation"),
];

const MILLARD_MAP: &[(&str, &str)] = &[
    ("max_contraction_velocity", "max_contraction_velocity"),
    ("activation_time_constant", "activation_time_constant"),
    ("deactivation_time_constant", "deactivation_time_constant"),
    ("minimum_activation", "minimum_activation"),
    ("fiber_damping", "fiber_damping"),
];

const COMMON_KEYS: &[&str] = &["isDisabled", "appliesForce", "min_control", "max_control", "GeometryPath",
    "optimal_force", "max_isometric_force", "optimal_fiber_length", "tendon_slack_length",
    "pennation_angle_at_optimal", "ignore_tendon_compliance", "ignore_activation_dynamics",
    "maximum_pennation_angle", "default_activation", "default_fiber_length"];
const THELEN_EXTRA: &[&str] = &["max_contraction_velocity", "activation_time_constant", "deactivation_time_constant",
    "minimum_activation", "FmaxTendonStrain", "FmaxMuscleStrain", "KshapeActive", "KshapePassive", "Af", "Flen",
    "fv_linear_extrap_threshold"];
const MILLARD_EXTRA: &[&str] = &["max_contraction_velocity", "activation_time_constant", "deactivation_time_constant",
    "minimum_activation", "fiber_damping", "ActiveForceLengthCurve", "ForceVelocityCurve", "FiberForceLengthCurve",
    "TendonForceLengthCurve", "use_fiber_damping"];

pub(super) fn write_muscles(x: &Xml, muscles: &[Node], version: Version, kind: &str, y: &mut Yaml) -> R<()> {
    if muscles.is_empty() {
        return Ok(());
    }
    if kind == "thelen2003" {
        let (defaults, who) = match version {
            Version::V3 => (THELEN_DEFAULTS_V3, "OpenSim 3.3"),
            Version::V4 => (THELEN_DEFAULTS_V4, "OpenSim 4.x"),
        };
        y.line(None, format!("muscle_defaults:  # {who} Thelen2003Muscle defaults for properties the file omits (docs/models.md)"));
        for (k, v) in defaults {
            y.line(None, format!("  {k}: {}", num(*v)));
        }
    }
    y.line(None, "muscles:");
    for m in muscles {
        write_muscle(x, *m, kind, y)?;
    }
    Ok(())
}

fn write_muscle(x: &Xml, m: Node, kind: &str, y: &mut Yaml) -> R<()> {
    let thelen = kind == "thelen2003";
    let known: Vec<&str> = COMMON_KEYS.iter().chain(if thelen { THELEN_EXTRA } else { MILLARD_EXTRA }).copied().collect();
    x.only(m, &known)?;
    let name = x.name_attr(m);
    let src = Some(x.line(m));
    for k in ["ignore_tendon_compliance", "ignore_activation_dynamics"] {
        if x.bool(m, k)? == Some(true) {
            return Err(x.err(x.child(m, k).unwrap_or(m), k, format!("muscle `{name}`: {k} is not supported")));
        }
    }
    check_controls(x, m, &name)?;
    if let Some(p) = x.num(m, "maximum_pennation_angle")?
        && (p - 0.1f64.acos()).abs() > 1e-6 {
            return Err(x.err(x.child(m, "maximum_pennation_angle").unwrap_or(m), "maximum_pennation_angle",
                format!("muscle `{name}`: only OpenSim's default acos(0.1) is supported")));
        }
    y.line(src, format!("  - name: {}  # <{}> line {}", quoted(&name), m.tag_name().name(), x.line(m)));
    for (k, ours) in [("max_isometric_force", "max_isometric_force"), ("optimal_fiber_length", "optimal_fiber_length"),
        ("tendon_slack_length", "tendon_slack_length"), ("pennation_angle_at_optimal", "pennation_angle")] {
        let v = x.num(m, k)?.ok_or_else(|| x.err(m, k, format!("muscle `{name}` needs <{k}>")))?;
        y.line(x.child(m, k).map(|n| x.line(n)), format!("    {ours}: {}", num(v)));
    }
    for (k, ours) in if thelen { THELEN_MAP } else { MILLARD_MAP } {
        if let Some(v) = x.num(m, k)? {
            y.line(x.child(m, k).map(|n| x.line(n)), format!("    {ours}: {}", num(v)));
        }
    }
    if !thelen {
        millard_curves(x, m, y)?;
    }
    let path = x.child(m, "GeometryPath").ok_or_else(|| x.err(m, "GeometryPath", format!("muscle `{name}` has no <GeometryPath>")))?;
    write_path(x, path, &name, y)
}

fn check_controls(x: &Xml, m: Node, name: &str) -> R<()> {
    if let Some(v) = x.num(m, "min_control")?
        && !(0.0..=0.01).contains(&v) {
            return Err(x.err(x.child(m, "min_control").unwrap_or(m), "min_control",
                format!("muscle `{name}`: min_control must be within [0, 0.01] (the controller's excitation floor)")));
        }
    if let Some(v) = x.num(m, "max_control")?
        && v != 1.0 {
            return Err(x.err(x.child(m, "max_control").unwrap_or(m), "max_control", format!("muscle `{name}`: max_control must be 1")));
        }
    Ok(())
}

/// Millard curves: the strains at one normalised force carry over to m2012fast.
fn millard_curves(x: &Xml, m: Node, y: &mut Yaml) -> R<()> {
    for (curve, ours) in [("TendonForceLengthCurve", "tendon_strain_at_max_force"),
        ("FiberForceLengthCurve", "passive_strain_at_max_force")] {
        if let Some(c) = x.child(m, curve)
            && let Some(v) = x.num(c, "strain_at_one_norm_force")? {
                y.line(Some(x.line(c)), format!("    {ours}: {}", num(v)));
            }
    }
    Ok(())
}

fn write_path(x: &Xml, path: Node, name: &str, y: &mut Yaml) -> R<()> {
    x.only(path, &["PathPointSet", "PathWrapSet"])?;
    if let Some(w) = x.child(path, "PathWrapSet")
        && let Some(o) = x.objects(w).first() {
            return Err(x.err(*o, "PathWrapSet", format!("muscle `{name}`: path wrapping is not supported")));
        }
    let set = x.child(path, "PathPointSet").ok_or_else(|| x.err(path, "PathPointSet", format!("muscle `{name}` has no path points")))?;
    y.line(None, "    path:");
    for p in x.objects(set) {
        y.line(Some(x.line(p)), format!("      - {}  # <{}> line {}", path_point(x, p, name)?, p.tag_name().name(), x.line(p)));
    }
    Ok(())
}

fn point_body(x: &Xml, p: Node, name: &str) -> R<String> {
    x.text(p, "body").or_else(|| x.text(p, "socket_parent_frame")).map(|b| path_leaf(b).to_string())
        .ok_or_else(|| x.err(p, "body", format!("muscle `{name}`: path point without a body")))
}

fn path_point(x: &Xml, p: Node, name: &str) -> R<String> {
    let body = quoted(&point_body(x, p, name)?);
    let loc = x.vec_n(p, "location", 3)?;
    match p.tag_name().name() {
        "PathPoint" => {
            x.only(p, &["location", "body", "socket_parent_frame"])?;
            let loc = loc.ok_or_else(|| x.err(p, "location", "path point needs <location>"))?;
            Ok(format!("{{body: {body}, pos: {}}}", nums(&loc)))
        }
        "ConditionalPathPoint" => {
            x.only(p, &["location", "body", "socket_parent_frame", "range", "coordinate", "socket_coordinate"])?;
            let loc = loc.ok_or_else(|| x.err(p, "location", "path point needs <location>"))?;
            let r = x.vec_n(p, "range", 2)?.ok_or_else(|| x.err(p, "range", "conditional path point needs <range>"))?;
            let c = x.text(p, "coordinate").or_else(|| x.text(p, "socket_coordinate"))
                .ok_or_else(|| x.err(p, "coordinate", "conditional path point needs its coordinate"))?;
            Ok(format!("{{body: {body}, pos: {}, coordinate: {}, range: {}}}", nums(&loc), quoted(path_leaf(c)), nums(&r)))
        }
        "MovingPathPoint" => moving_point(x, p, &body, loc),
        t => Err(x.err(p, t, format!("muscle `{name}`: path point <{t}> is not supported"))),
    }
}

/// A moving point: x and y are splines of one coordinate; z must be constant.
fn moving_point(x: &Xml, p: Node, body: &str, loc: Option<Vec<f64>>) -> R<String> {
    x.only(p, &["location", "body", "socket_parent_frame", "x_location", "y_location", "z_location", "x_coordinate",
        "y_coordinate", "z_coordinate", "socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"])?;
    let loc = loc.unwrap_or(vec![0.0; 3]);
    let mut coord: Option<String> = None;
    let mut splines = Vec::new();
    for (i, a) in ["x", "y", "z"].iter().enumerate() {
        let c = x.text(p, &format!("{a}_coordinate")).or_else(|| x.text(p, &format!("socket_{a}_coordinate"))).map(path_leaf);
        let f = x.child(p, &format!("{a}_location")).and_then(|n| x.elements(n).next());
        let (xs, ys) = match f {
            Some(f) => func_node(x, f)?,
            None => (vec![-1.0, 1.0], vec![loc[i], loc[i]]),
        };
        if let (Some(c), true) = (c, i < 2) {
            match &coord {
                Some(prev) if prev != c => return Err(x.err(p, "coordinate", "x and y of a moving point must follow one coordinate")),
                _ => coord = Some(c.to_string()),
            }
        }
        splines.push((xs, ys));
    }
    let (zx, zy) = &splines[2];
    let z = zy[0];
    if zy.iter().any(|v| *v != z) || zx.is_empty() {
        return Err(x.err(p, "z_location", "a moving point's z must be constant in a planar model"));
    }
    let c = coord.ok_or_else(|| x.err(p, "x_coordinate", "moving path point needs its coordinate"))?;
    Ok(format!("{{body: {body}, coordinate: {}, x: {{x: {}, y: {}}}, y: {{x: {}, y: {}}}, z: {}}}", quoted(&c),
        nums(&splines[0].0), nums(&splines[0].1), nums(&splines[1].0), nums(&splines[1].1), num(z)))
}
