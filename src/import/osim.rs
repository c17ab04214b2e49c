//! OpenSim model files (`.osim`, document versions 30000 and 40000) read natively: the XML is
//! translated, element by element, into our YAML model format (docs/models.md), with every
//! YAML line remembering the `.osim` line it came from, and then compiled as usual. The
//! subset is what planar gait models use (docs/models.md, "OpenSim model files"); anything
//! else that could change the dynamics is an error naming the element and its line, and
//! display-only content is skipped.

use super::xml::{path_leaf, Xml, R};
use super::yaml_out::{num, nums, quoted, Yaml};
use crate::error::InputError;
use roxmltree::{Document, Node};

/// OpenSim 3.x (document version 3xxxx) or 4.x (4xxxx).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Version {
    V3,
    V4,
}

/// A function of one coordinate, as OpenSim writes them.
#[derive(Debug, Clone)]
pub(super) enum Func {
    Constant(f64),
    /// y = slope x + intercept
    Linear(f64, f64),
    Spline(Vec<f64>, Vec<f64>),
}

#[derive(Debug, Clone)]
pub(super) struct Coord {
    pub(crate) name: String,
    pub(crate) default: f64,
    pub(crate) range: [f64; 2],
    pub(crate) locked: bool,
    pub(crate) line: u64,
}

#[derive(Debug, Clone)]
pub(super) struct Axis {
    pub(crate) name: String,
    pub(crate) coordinate: Option<String>,
    pub(crate) axis: [f64; 3],
    pub(crate) func: Func,
    pub(crate) line: u64,
}

#[derive(Debug, Clone)]
pub(super) struct Joint {
    pub(crate) name: String,
    pub(crate) tag: String,
    pub(crate) parent: String,
    pub(crate) child: String,
    pub(crate) parent_pos: [f64; 3],
    pub(crate) child_pos: [f64; 3],
    pub(crate) coords: Vec<Coord>,
    pub(crate) axes: Vec<Axis>,
    pub(crate) line: u64,
}

struct Body {
    name: String,
    mass: f64,
    com: [f64; 3],
    izz: f64,
    line: u64,
}

/// Convert an `.osim` document to the YAML model format.
pub fn osim_to_yaml(text: &str, file: &str) -> R<Yaml> {
    let text = &nested_class_names(text);
    let doc = Document::parse(text).map_err(|e| {
        let p = e.pos();
        InputError::new(file, Some(p.row as u64), "-", format!("not a well-formed XML document: {e}"))
    })?;
    let x = Xml { doc: &doc, file };
    let root = doc.root_element();
    if root.tag_name().name() != "OpenSimDocument" {
        return Err(x.err(root, "OpenSimDocument", "the root element must be <OpenSimDocument>"));
    }
    let version = match root.attribute("Version").and_then(|v| v.trim().parse::<u32>().ok()) {
        Some(v) if (30000..40000).contains(&v) => Version::V3,
        Some(v) if (40000..50000).contains(&v) => Version::V4,
        _ => return Err(x.err(root, "Version", "expected document Version 30000 to 49999 (OpenSim 3.x or 4.x)")),
    };
    let model = x.child(root, "Model").ok_or_else(|| x.err(root, "Model", "no <Model> element"))?;
    let stem = std::path::Path::new(file).file_stem().and_then(|s| s.to_str()).unwrap_or("model").to_string();
    let mut y = Yaml::default();
    let vnum = root.attribute("Version").unwrap_or("").trim().to_string();
    y.line(None, format!("# OpenSim model {} (document version {vnum}), converted by gaitsim.", file_name(file)));
    y.line(None, "# Each block names the .osim line it comes from; numbers are the file's unless marked.");
    y.line(None, format!("name: {}", quoted(&stem)));
    y.line(None, format!("source: {}", quoted(&format!("{} (OpenSim document version {vnum})", file_name(file)))));
    write_model(&x, model, version, &mut y)?;
    Ok(y)
}

/// OpenSim writes nested classes as tag names such as `HuntCrossleyForce::ContactParameters`,
/// which namespace-aware XML parsers reject; `::` in tag names becomes `__` (same length, so
/// line and column numbers stay those of the file).
fn nested_class_names(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = b.to_vec();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'<' {
            let mut j = i + 1;
            if j < b.len() && b[j] == b'/' {
                j += 1;
            }
            while j < b.len() && !b[j].is_ascii_whitespace() && b[j] != b'>' && b[j] != b'/' {
                if b[j] == b':' && j + 1 < b.len() && b[j + 1] == b':' {
                    out[j] = b'_';
                    out[j + 1] = b'_';
                    j += 1;
                }
                j += 1;
            }
            i = j;
        } else {
            i += 1;
        }
    }
    String::from_utf8(out).unwrap_or_else(|_| text.to_string())
}

fn file_name(file: &str) -> String {
    std::path::Path::new(file).file_name().and_then(|s| s.to_str()).unwrap_or(file).to_string()
}

const MODEL_KEYS: &[&str] = &[
    "credits", "publications", "length_units", "force_units", "gravity", "BodySet", "JointSet", "Ground",
    "ConstraintSet", "ForceSet", "MarkerSet", "ContactGeometrySet", "ControllerSet", "ComponentSet", "ProbeSet",
    "defaults", "assembly_accuracy", "WrapObjectSet", "frames", "components",
];

fn write_model(x: &Xml, model: Node, version: Version, y: &mut Yaml) -> R<()> {
    x.only(model, MODEL_KEYS)?;
    for (k, want) in [("length_units", "meters"), ("force_units", "N")] {
        if let Some(u) = x.text(model, k)
            && u != want {
                return Err(x.err(x.child(model, k).unwrap(), k, format!("`{u}`: only {want} are supported")));
            }
    }
    for k in ["ConstraintSet", "ControllerSet", "ComponentSet"] {
        if let Some(s) = x.child(model, k)
            && let Some(o) = x.objects(s).first() {
                return Err(x.err(*o, k, format!("<{}> in <{k}> is not supported", o.tag_name().name())));
            }
    }
    if let Some(c) = x.child(model, "components")
        && let Some(o) = x.elements(c).next() {
            return Err(x.err(o, "components", format!("<{}> is not supported", o.tag_name().name())));
        }
    let g = x.vec_n(model, "gravity", 3)?.unwrap_or(vec![0.0, -9.80665, 0.0]);
    if g[2] != 0.0 {
        return Err(x.err(x.child(model, "gravity").unwrap_or(model), "gravity", "gravity must lie in the x-y plane"));
    }
    y.line(x.child(model, "gravity").map(|n| x.line(n)), format!("gravity: {}  # <gravity>", nums(&g[..2])));
    let muscles = muscle_nodes(x, model)?;
    let model_kind = muscle_kind(x, &muscles)?;
    y.line(None, format!("muscle_model: {model_kind}"));
    let (bodies, joints) = match version {
        Version::V3 => read_tree_v3(x, model)?,
        Version::V4 => read_tree_v4(x, model)?,
    };
    write_bodies(&bodies, y);
    write_joints(x, &joints, y)?;
    super::osim_muscles::write_muscles(x, &muscles, version, model_kind, y)?;
    super::osim_forces::write_contact(x, model, version, y)?;
    super::osim_forces::write_ligaments(x, model, y)?;
    if let Some(h) = bodies.iter().find(|b| b.name == "head") {
        y.line(Some(h.line), "head_point: {body: head, pos: [0.0, 0.0]}  # origin of the file's `head` body");
    }
    Ok(())
}

/// The muscles of the ForceSet (other forces are read by `osim_forces`).
fn muscle_nodes<'a>(x: &Xml, model: Node<'a, 'a>) -> R<Vec<Node<'a, 'a>>> {
    let Some(fs) = x.child(model, "ForceSet") else { return Ok(vec![]) };
    let mut out = Vec::new();
    for f in x.objects(fs) {
        match f.tag_name().name() {
            "Thelen2003Muscle" | "Millard2012EquilibriumMuscle" => {
                if super::osim_forces::enabled(x, f)? {
                    out.push(f);
                }
            }
            "HuntCrossleyForce" | "CoordinateLimitForce" => {}
            t => return Err(x.err(f, t, format!("force <{t}> is not supported (supported: Thelen2003Muscle, \
                Millard2012EquilibriumMuscle, HuntCrossleyForce, CoordinateLimitForce)"))),
        }
    }
    Ok(out)
}

fn muscle_kind(x: &Xml, muscles: &[Node]) -> R<&'static str> {
    let kind = |n: &Node| if n.tag_name().name() == "Thelen2003Muscle" { "thelen2003" } else { "m2012fast" };
    let Some(first) = muscles.first() else { return Ok("thelen2003") };
    for m in muscles {
        if kind(m) != kind(first) {
            return Err(x.err(*m, m.tag_name().name(), "all muscles of a model must be of one type"));
        }
    }
    Ok(kind(first))
}

// ---------------------------------------------------------------- bodies and joints

fn read_body(x: &Xml, b: Node, version: Version) -> R<Body> {
    let name = x.name_attr(b);
    let mass = x.num(b, "mass")?.unwrap_or(0.0);
    let com = x.vec_n(b, "mass_center", 3)?.unwrap_or(vec![0.0; 3]);
    let izz = match version {
        Version::V3 => x.num(b, "inertia_zz")?.unwrap_or(0.0),
        Version::V4 => x.vec_n(b, "inertia", 6)?.map(|v| v[2]).unwrap_or(0.0),
    };
    Ok(Body { name, mass, com: [com[0], com[1], com[2]], izz, line: x.line(b) })
}

fn check_wraps(x: &Xml, b: Node) -> R<()> {
    if let Some(w) = x.child(b, "WrapObjectSet")
        && let Some(o) = x.objects(w).first() {
            return Err(x.err(*o, "WrapObjectSet", format!("wrapping surface <{}> is not supported", o.tag_name().name())));
        }
    Ok(())
}

const BODY3_KEYS: &[&str] = &["mass", "mass_center", "inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy",
    "inertia_xz", "inertia_yz", "Joint", "WrapObjectSet"];
const BODY4_KEYS: &[&str] = &["mass", "mass_center", "inertia", "WrapObjectSet", "components"];

/// OpenSim 3: each Body holds the Joint that connects it to its parent.
fn read_tree_v3(x: &Xml, model: Node) -> R<(Vec<Body>, Vec<Joint>)> {
    let set = x.child(model, "BodySet").ok_or_else(|| x.err(model, "BodySet", "no <BodySet>"))?;
    let (mut bodies, mut joints) = (Vec::new(), Vec::new());
    for b in x.objects(set) {
        x.only(b, BODY3_KEYS)?;
        check_wraps(x, b)?;
        let body = read_body(x, b, Version::V3)?;
        let jn = x.child(b, "Joint").and_then(|j| x.elements(j).next());
        if body.name == "ground" {
            if let Some(j) = jn {
                return Err(x.err(j, "Joint", "ground has no joint"));
            }
            continue;
        }
        let j = jn.ok_or_else(|| x.err(b, "Joint", format!("body `{}` has no joint", body.name)))?;
        joints.push(read_joint_v3(x, j, &body.name)?);
        bodies.push(body);
    }
    Ok((bodies, joints))
}

const JOINT3_KEYS: &[&str] = &["parent_body", "location_in_parent", "orientation_in_parent", "location",
    "orientation", "CoordinateSet", "reverse", "SpatialTransform"];

fn read_joint_v3(x: &Xml, j: Node, child: &str) -> R<Joint> {
    x.only(j, JOINT3_KEYS)?;
    let name = x.name_attr(j);
    let parent = x.text(j, "parent_body").unwrap_or("").to_string();
    let v3 = |k: &str| -> R<[f64; 3]> {
        let v = x.vec_n(j, k, 3)?.unwrap_or(vec![0.0; 3]);
        Ok([v[0], v[1], v[2]])
    };
    for k in ["orientation_in_parent", "orientation"] {
        zero_orientation(x, j, k, &v3(k)?)?;
    }
    no_reverse(x, j)?;
    let coords = match x.child(j, "CoordinateSet") {
        Some(cs) => x.objects(cs).into_iter().map(|c| read_coord(x, c)).collect::<R<Vec<_>>>()?,
        None => vec![],
    };
    let axes = read_axes(x, j)?;
    Ok(Joint { name, tag: j.tag_name().name().to_string(), parent, child: child.to_string(),
        parent_pos: v3("location_in_parent")?, child_pos: v3("location")?, coords, axes, line: x.line(j) })
}

fn zero_orientation(x: &Xml, n: Node, key: &str, v: &[f64]) -> R<()> {
    if v.iter().any(|a| *a != 0.0) {
        return Err(x.err(x.child(n, key).unwrap_or(n), key,
            format!("joint `{}`: rotated joint frames are not supported (only zero orientations)", x.name_attr(n))));
    }
    Ok(())
}

fn no_reverse(x: &Xml, j: Node) -> R<()> {
    if x.bool(j, "reverse")? == Some(true) {
        return Err(x.err(x.child(j, "reverse").unwrap_or(j), "reverse", "reversed joints are not supported"));
    }
    Ok(())
}

const COORD_KEYS: &[&str] = &["motion_type", "default_value", "default_speed_value", "range", "clamped", "locked",
    "prescribed_function", "prescribed", "is_free_to_satisfy_constraints"];

fn read_coord(x: &Xml, c: Node) -> R<Coord> {
    x.only(c, COORD_KEYS)?;
    let name = x.name_attr(c);
    for k in ["prescribed", "clamped"] {
        if x.bool(c, k)? == Some(true) {
            return Err(x.err(x.child(c, k).unwrap_or(c), k, format!("coordinate `{name}`: {k} coordinates are not supported")));
        }
    }
    if x.child(c, "prescribed_function").map(|p| x.elements(p).next().is_some()) == Some(true) {
        return Err(x.err(c, "prescribed_function", format!("coordinate `{name}`: prescribed functions are not supported")));
    }
    let range = x.vec_n(c, "range", 2)?.unwrap_or(vec![-std::f64::consts::PI, std::f64::consts::PI]);
    Ok(Coord { name, default: x.num(c, "default_value")?.unwrap_or(0.0), range: [range[0], range[1]],
        locked: x.bool(c, "locked")?.unwrap_or(false), line: x.line(c) })
}

fn read_axes(x: &Xml, j: Node) -> R<Vec<Axis>> {
    let Some(st) = x.child(j, "SpatialTransform") else { return Ok(vec![]) };
    let mut out = Vec::new();
    for a in x.elements(st) {
        if a.tag_name().name() != "TransformAxis" {
            return Err(x.err(a, "SpatialTransform", format!("<{}> is not supported", a.tag_name().name())));
        }
        x.only(a, &["coordinates", "axis", "function", "Constant", "LinearFunction", "SimmSpline", "MultiplierFunction"])?;
        let coords: Vec<String> = x.text(a, "coordinates").unwrap_or("").split_whitespace().map(str::to_string).collect();
        if coords.len() > 1 {
            return Err(x.err(a, "coordinates", "a transform axis of more than one coordinate is not supported"));
        }
        let axis = x.vec_n(a, "axis", 3)?.ok_or_else(|| x.err(a, "axis", "<TransformAxis> needs <axis>"))?;
        let func = read_function(x, a)?.unwrap_or(Func::Constant(0.0));
        out.push(Axis { name: x.name_attr(a), coordinate: coords.into_iter().next(), axis: [axis[0], axis[1], axis[2]],
            func, line: x.line(a) });
    }
    Ok(out)
}

/// The function inside `n`: OpenSim 3 wraps it in `<function>`, OpenSim 4 names it.
fn read_function(x: &Xml, n: Node) -> R<Option<Func>> {
    let f = match x.child(n, "function") {
        Some(w) => x.elements(w).next(),
        None => x.elements(n).find(|c| matches!(c.tag_name().name(), "Constant" | "LinearFunction" | "SimmSpline" | "MultiplierFunction")
            || c.attribute("name").is_some_and(|a| a == "function" || a.ends_with("_location"))),
    };
    let Some(f) = f else { return Ok(None) };
    func_of(x, f).map(Some)
}

pub(super) fn func_node(x: &Xml, f: Node) -> R<(Vec<f64>, Vec<f64>)> {
    Ok(func_of(x, f)?.knots())
}

impl Func {
    /// The function as SimmSpline knots: constants and lines need only two (a two-knot
    /// SimmSpline is a straight line that extrapolates linearly).
    pub(super) fn knots(&self) -> (Vec<f64>, Vec<f64>) {
        match self {
            Func::Spline(a, b) => (a.clone(), b.clone()),
            Func::Constant(c) => (vec![-1.0, 1.0], vec![*c, *c]),
            Func::Linear(s, i) => (vec![-1.0, 1.0], vec![i - s, i + s]),
        }
    }
}

fn func_of(x: &Xml, f: Node) -> R<Func> {
    let t = f.tag_name().name();
    match t {
        "Constant" => Ok(Func::Constant(x.num_req(f, "value")?)),
        "LinearFunction" => {
            let c = x.vec_n(f, "coefficients", 2)?.ok_or_else(|| x.err(f, "coefficients", "<LinearFunction> needs 2 coefficients"))?;
            Ok(Func::Linear(c[0], c[1]))
        }
        "SimmSpline" => {
            let xs = x.nums(f, "x")?.unwrap_or_default();
            let ys = x.nums(f, "y")?.unwrap_or_default();
            if xs.len() != ys.len() || xs.len() < 2 || xs.windows(2).any(|w| w[1] <= w[0]) {
                return Err(x.err(f, "SimmSpline", "needs at least 2 knots, x strictly increasing, as many y as x"));
            }
            Ok(Func::Spline(xs, ys))
        }
        "MultiplierFunction" => multiplier(x, f),
        other => Err(x.err(f, other, format!(
            "function <{other}> is not supported (Constant, LinearFunction, SimmSpline, MultiplierFunction of these)"))),
    }
}

/// OpenSim's MultiplierFunction: `scale` (default 1) times its inner `function`
/// (MultiplierFunction::calcValue, opensim-core 4.6 OpenSim/Common/MultiplierFunction.cpp
/// line 175). OpenSim's Scale tool wraps the coupled knee's translations and the moving path
/// points' locations in one. Each of our functions is linear in its values, so the product
/// is the same kind of function with scaled values (a SimmSpline's coefficients are linear
/// in its y).
fn multiplier(x: &Xml, f: Node) -> R<Func> {
    x.only(f, &["function", "scale"])?;
    let scale = x.num(f, "scale")?.unwrap_or(1.0);
    // OpenSim 3 and 4 both write the inner function as <function><SimmSpline/></function>
    let inner = x.child(f, "function").and_then(|w| x.elements(w).next())
        .ok_or_else(|| x.err(f, "function", "<MultiplierFunction> needs the <function> it scales"))?;
    Ok(match func_of(x, inner)? {
        Func::Constant(c) => Func::Constant(scale * c),
        Func::Linear(s, i) => Func::Linear(scale * s, scale * i),
        Func::Spline(xs, ys) => Func::Spline(xs, ys.into_iter().map(|y| scale * y).collect()),
    })
}

/// OpenSim 4: bodies in BodySet, joints in JointSet, joint frames as PhysicalOffsetFrames.
fn read_tree_v4(x: &Xml, model: Node) -> R<(Vec<Body>, Vec<Joint>)> {
    let mut bodies = Vec::new();
    if let Some(set) = x.child(model, "BodySet") {
        for b in x.objects(set) {
            x.only(b, BODY4_KEYS)?;
            check_wraps(x, b)?;
            bodies.push(read_body(x, b, Version::V4)?);
        }
    }
    let mut joints = Vec::new();
    if let Some(set) = x.child(model, "JointSet") {
        for j in x.objects(set) {
            joints.push(read_joint_v4(x, j)?);
        }
    }
    Ok((bodies, joints))
}

const JOINT4_KEYS: &[&str] = &["socket_parent_frame", "socket_child_frame", "coordinates", "frames", "SpatialTransform", "reverse"];

/// A joint's frame: a PhysicalOffsetFrame in its `<frames>`, or a body named directly.
fn joint_frame(x: &Xml, j: Node, socket: &str) -> R<(String, [f64; 3])> {
    let name = x.text(j, socket).ok_or_else(|| x.err(j, socket, format!("joint `{}` needs <{socket}>", x.name_attr(j))))?;
    let frames = x.child(j, "frames");
    let off = frames.and_then(|fs| x.elements(fs).find(|f| x.name_attr(*f) == name));
    let Some(f) = off else { return Ok((path_leaf(name).to_string(), [0.0; 3])) };
    if f.tag_name().name() != "PhysicalOffsetFrame" {
        return Err(x.err(f, "frames", format!("<{}> is not supported", f.tag_name().name())));
    }
    x.only(f, &["socket_parent", "translation", "orientation"])?;
    zero_orientation(x, f, "orientation", &x.vec_n(f, "orientation", 3)?.unwrap_or(vec![0.0; 3]))?;
    let t = x.vec_n(f, "translation", 3)?.unwrap_or(vec![0.0; 3]);
    let parent = x.text(f, "socket_parent").unwrap_or("");
    Ok((path_leaf(parent).to_string(), [t[0], t[1], t[2]]))
}

fn read_joint_v4(x: &Xml, j: Node) -> R<Joint> {
    x.only(j, JOINT4_KEYS)?;
    no_reverse(x, j)?;
    let (parent, parent_pos) = joint_frame(x, j, "socket_parent_frame")?;
    let (child, child_pos) = joint_frame(x, j, "socket_child_frame")?;
    let coords = match x.child(j, "coordinates") {
        Some(cs) => x.elements(cs).map(|c| read_coord(x, c)).collect::<R<Vec<_>>>()?,
        None => vec![],
    };
    Ok(Joint { name: x.name_attr(j), tag: j.tag_name().name().to_string(), parent, child, parent_pos, child_pos,
        coords, axes: read_axes(x, j)?, line: x.line(j) })
}

fn write_bodies(bodies: &[Body], y: &mut Yaml) {
    y.line(None, "bodies:  # <Body>: mass, mass_center (x, y), inertia_zz about the centre of mass");
    for b in bodies {
        y.line(Some(b.line), format!("  - {{name: {}, mass: {}, com: {}, inertia: {}}}  # line {}",
            quoted(&b.name), num(b.mass), nums(&b.com[..2]), num(b.izz), b.line));
    }
}

fn write_joints(x: &Xml, joints: &[Joint], y: &mut Yaml) -> R<()> {
    // every coordinate of the file is a generalized coordinate in OpenSim, a locked one
    // too (held by a constraint); we weld the locked ones, and SemiExplicitEuler2's error
    // norm counts them (docs/engine.md)
    let locked: Vec<&Coord> = joints.iter().flat_map(|j| j.coords.iter()).filter(|c| c.locked).collect();
    if !locked.is_empty() {
        let names: Vec<String> = locked.iter().map(|c| quoted(&c.name)).collect();
        y.line(Some(locked[0].line), format!("locked_coordinates: [{}]  # welded at their default_value", names.join(", ")));
    }
    y.line(None, "joints:");
    for j in joints {
        super::osim_joint::write_joint(x, j, y)?;
    }
    Ok(())
}
