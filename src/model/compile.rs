//! YAML model file -> [`Model`]. All validation happens here, once, so the step loop can
//! trust every index and every positive parameter.

use super::format::{CoordinateFile, JointFile, ModelFile, MuscleParamsFile, SplineFile, S};
use super::{
    check_accuracy, rot, side_of, BodyFrame, ContactMaterial, ContactSphere, Coordinate, CoordinateTree, DerivedParams, Integrator, Ligament,
    LigamentLaw, Mobilizer, Model, Muscle, MuscleModel, MuscleParams, PathPoint, PathPointKind, Segment, DEFAULT_ACCURACY, MAX_DOF,
};
use crate::error::{yaml_error, InputError};
use crate::spline::Spline;
use nalgebra::Vector2;
use std::collections::HashMap;

type R<T> = Result<T, InputError>;

fn line<T>(s: &S<T>) -> Option<u64> {
    Some(s.referenced.line())
}

/// Load and compile a model file from disk (our YAML, or an OpenSim `.osim`).
pub fn load_model(path: &str) -> R<Model> {
    let text = crate::io::read_input(std::path::Path::new(path))?;
    compile_model_any(&text, path)
}

/// Whether `path` names an OpenSim model file.
pub(crate) fn is_osim(path: &str) -> bool {
    path.to_ascii_lowercase().ends_with(".osim")
}

/// Compile model text by its file type: `.osim` is translated first (errors keep pointing
/// at the `.osim` line), anything else is our YAML format.
pub fn compile_model_any(text: &str, path: &str) -> R<Model> {
    if !is_osim(path) {
        return compile_model_str(text, path);
    }
    let yaml = crate::import::osim_to_yaml(text, path)?;
    compile_model_str(&yaml.text, path).map_err(|e| yaml.remap(e, path))
}

/// The model compiled into the binary, so `gaitsim simulate` works with no files at hand.
pub(crate) const EMBEDDED_ONG2019: &str = include_str!("../../models/ong2019.yaml");

/// The embedded Ong et al. 2019 model (models/ong2019.yaml), compiled.
pub fn embedded_default_model() -> Model {
    compile_model_str(EMBEDDED_ONG2019, "models/ong2019.yaml (embedded)")
        .expect("embedded model is validated by the test suite")
}

/// Compile model YAML `text`; `file` names it in errors.
pub fn compile_model_str(text: &str, file: &str) -> R<Model> {
    let mf: ModelFile = serde_saphyr::from_str(text).map_err(|e| yaml_error(file, text, &e))?;
    compile(&mf, file)
}

fn finite(file: &str, v: &S<f64>, field: &str) -> R<f64> {
    if !v.value.is_finite() {
        return Err(InputError::new(file, line(v), field, "must be a finite number"));
    }
    Ok(v.value)
}

fn positive(file: &str, v: &S<f64>, field: &str) -> R<f64> {
    let x = finite(file, v, field)?;
    if x <= 0.0 {
        return Err(InputError::new(file, line(v), field, format!("must be positive, got {x}")));
    }
    Ok(x)
}

fn non_negative(file: &str, v: &S<f64>, field: &str) -> R<f64> {
    let x = finite(file, v, field)?;
    if x < 0.0 {
        return Err(InputError::new(file, line(v), field, format!("must not be negative, got {x}")));
    }
    Ok(x)
}

fn spline(file: &str, ln: Option<u64>, field: &str, s: &SplineFile) -> R<Spline> {
    if s.x.len() < 2 || s.x.len() != s.y.len() {
        return Err(InputError::new(file, ln, field, format!(
            "spline needs at least 2 knots and as many y as x values (got {} x, {} y)", s.x.len(), s.y.len())));
    }
    if s.x.windows(2).any(|w| !(w[1] > w[0])) || s.y.iter().any(|v| !v.is_finite()) {
        return Err(InputError::new(file, ln, field, "spline x must be strictly increasing and all values finite"));
    }
    Ok(Spline::new(&s.x, &s.y))
}

/// [x, y] or [x, y, z] (empty means zero).
fn vec23(file: &str, ln: Option<u64>, field: &str, v: &[f64]) -> R<(Vector2<f64>, f64)> {
    if v.iter().any(|x| !x.is_finite()) {
        return Err(InputError::new(file, ln, field, "must be finite numbers"));
    }
    match v.len() {
        0 => Ok((Vector2::zeros(), 0.0)),
        2 => Ok((Vector2::new(v[0], v[1]), 0.0)),
        3 => Ok((Vector2::new(v[0], v[1]), v[2])),
        n => Err(InputError::new(file, ln, field, format!("expected [x, y] or [x, y, z], got {n} numbers"))),
    }
}


fn defaults_for(model: MuscleModel) -> MuscleParams {
    // OpenSim Thelen2003Muscle constructProperties() defaults; Hyfydy m2012fast defaults.
    match model {
        MuscleModel::Thelen2003 => MuscleParams {
            max_contraction_velocity: 10.0,
            activation_time_constant: 0.015,
            deactivation_time_constant: 0.05,
            minimum_activation: 0.01,
            tendon_strain_at_max_force: 0.033,
            passive_strain_at_max_force: 0.6,
            passive_shape: 5.0,
            active_shape: 0.45,
            force_velocity_af: 0.25,
            force_velocity_flen: 1.8,
            force_velocity_extrapolation: 0.95,
            fiber_damping: 0.0,
            derived: DerivedParams::default(),
        },
        MuscleModel::M2012Fast => MuscleParams {
            max_contraction_velocity: 10.0,
            activation_time_constant: 0.01,
            deactivation_time_constant: 0.04,
            minimum_activation: 0.01,
            tendon_strain_at_max_force: 0.049,
            passive_strain_at_max_force: 0.6,
            passive_shape: 4.0,
            active_shape: 0.45,
            force_velocity_af: 0.25,
            force_velocity_flen: 1.4,
            force_velocity_extrapolation: 0.95,
            fiber_damping: 0.1,
            derived: DerivedParams::default(),
        },
    }
}

fn apply_params(file: &str, base: &mut MuscleParams, p: &MuscleParamsFile, prefix: &str) -> R<()> {
    macro_rules! set {
        ($field:ident, $check:ident) => {
            if let Some(v) = &p.$field {
                base.$field = $check(file, v, &format!("{}{}", prefix, stringify!($field)))?;
            }
        };
    }
    set!(max_contraction_velocity, positive);
    set!(activation_time_constant, positive);
    set!(deactivation_time_constant, positive);
    set!(minimum_activation, non_negative);
    set!(tendon_strain_at_max_force, positive);
    set!(passive_strain_at_max_force, positive);
    set!(passive_shape, positive);
    set!(active_shape, positive);
    set!(force_velocity_af, positive);
    set!(force_velocity_flen, positive);
    set!(force_velocity_extrapolation, positive);
    set!(fiber_damping, non_negative);
    if let Some(v) = &p.force_velocity_flen
        && v.value <= 1.0 {
            return Err(InputError::new(file, line(v), format!("{prefix}force_velocity_flen"), "must be greater than 1"));
        }
    if let Some(v) = &p.minimum_activation
        && v.value >= 1.0 {
            return Err(InputError::new(file, line(v), format!("{prefix}minimum_activation"), "must be below 1"));
        }
    Ok(())
}

/// Validate and compile a parsed model file: the body tree into rigid segments, then mass
/// properties, muscles, contact, ligaments and the head point.
pub(crate) fn compile(mf: &ModelFile, file: &str) -> R<Model> {
    let (muscle_model, integrator, step, integration_accuracy) = methods(mf, file)?;
    if mf.gravity.value.iter().any(|g| !g.is_finite()) {
        return Err(InputError::new(file, line(&mf.gravity), "gravity", "must be finite"));
    }

    let body_index = check_graph(mf, file)?;
    let Tree { coordinates, segments, frames, .. } = build_tree(mf, file, &body_index)?;
    let (bodies, segments, total_mass) = mass_properties(mf, file, frames, segments)?;
    let refs = Refs { file, body_index: &body_index, bodies: &bodies, coordinates: &coordinates, segments: &segments };
    let muscles = compile_muscles(mf, muscle_model, &refs)?;
    let (spheres, ground_height) = compile_contact(mf, &refs)?;
    let ligaments = compile_ligaments(mf, &refs)?;
    let head_point = match &mf.head_point {
        Some(h) => {
            let f = refs.body(&h.body, "head_point.body")?;
            Some((f.segment, f.origin + rot(f.angle) * Vector2::new(h.pos[0], h.pos[1])))
        }
        None => None,
    };
    let tree = CoordinateTree::new(&segments, coordinates.len());
    Ok(Model {
        name: mf.name.clone(),
        gravity: Vector2::new(mf.gravity.value[0], mf.gravity.value[1]),
        muscle_model,
        rigid_tendon: mf.rigid_tendon,
        integrator,
        step,
        integration_accuracy,
        locked_coordinates: locked_coordinates(mf, file, &coordinates)?,
        coordinates,
        segments,
        bodies,
        muscles,
        spheres,
        ground_height,
        ligaments,
        head_point,
        total_mass,
        tree,
        deficits: Vec::new(),
    })
}

/// The muscle model and the integrator with its step and accuracy.
fn methods(mf: &ModelFile, file: &str) -> R<(MuscleModel, Integrator, f64, f64)> {
    let muscle_model = match mf.muscle_model.value.as_str() {
        "thelen2003" => MuscleModel::Thelen2003,
        "m2012fast" => MuscleModel::M2012Fast,
        other => {
            return Err(InputError::new(file, line(&mf.muscle_model), "muscle_model",
                format!("unknown muscle model `{other}` (expected thelen2003 or m2012fast)")))
        }
    };
    let (integrator, step, accuracy) = match &mf.integration {
        None => (Integrator::SemiImplicitEuler, 0.001, DEFAULT_ACCURACY),
        Some(i) => {
            let m = Integrator::from_name(&i.method.value).ok_or_else(|| InputError::new(file, line(&i.method), "integration.method",
                format!("unknown method `{}` (expected {})", i.method.value, Integrator::NAMES)))?;
            let accuracy = match &i.accuracy {
                None => DEFAULT_ACCURACY,
                Some(a) if m != Integrator::SemiExplicitEuler2 => return Err(InputError::new(file, line(a), "integration.accuracy",
                    format!("only semi_explicit_euler2 takes an accuracy, not {}", m.name()))),
                Some(a) => check_accuracy(a.value).map_err(|e| InputError::new(file, line(a), "integration.accuracy", e))?,
            };
            (m, positive(file, &i.step, "integration.step")?, accuracy)
        }
    };
    Ok((muscle_model, integrator, step, accuracy))
}

/// `locked_coordinates`: names, none of them a coordinate of the model; their count.
fn locked_coordinates(mf: &ModelFile, file: &str, coordinates: &[Coordinate]) -> R<usize> {
    for (k, c) in mf.locked_coordinates.iter().enumerate() {
        if coordinates.iter().any(|d| d.name == c.value) || mf.locked_coordinates[..k].iter().any(|d| d.value == c.value) {
            return Err(InputError::new(file, line(c), "locked_coordinates",
                format!("`{}` is a coordinate of the model or listed twice (list the source model's locked, welded coordinates)", c.value)));
        }
    }
    Ok(mf.locked_coordinates.len())
}

/// Body names are unique and every body is the child of exactly one joint whose bodies
/// exist. Returns each body's index by name.
fn check_graph(mf: &ModelFile, file: &str) -> R<HashMap<String, usize>> {
    let mut body_index: HashMap<String, usize> = HashMap::new();
    for (i, b) in mf.bodies.iter().enumerate() {
        if b.name.value == "ground" || body_index.insert(b.name.value.clone(), i).is_some() {
            return Err(InputError::new(file, line(&b.name), "bodies.name",
                format!("body name `{}` is reserved or used twice", b.name.value)));
        }
        non_negative(file, &b.mass, &format!("bodies[{}].mass", b.name.value))?;
        non_negative(file, &b.inertia, &format!("bodies[{}].inertia", b.name.value))?;
    }

    // Joints: each body is the child of exactly one joint.
    let mut joint_of_child: HashMap<String, usize> = HashMap::new();
    for (ji, j) in mf.joints.iter().enumerate() {
        if !body_index.contains_key(&j.child.value) {
            return Err(InputError::new(file, line(&j.child), "joints.child",
                format!("joint `{}`: unknown body `{}`", j.name.value, j.child.value)));
        }
        if j.parent.value != "ground" && !body_index.contains_key(&j.parent.value) {
            return Err(InputError::new(file, line(&j.parent), "joints.parent",
                format!("joint `{}`: unknown body `{}`", j.name.value, j.parent.value)));
        }
        if joint_of_child.insert(j.child.value.clone(), ji).is_some() {
            return Err(InputError::new(file, line(&j.child), "joints.child",
                format!("body `{}` is the child of two joints", j.child.value)));
        }
    }
    for b in &mf.bodies {
        if !joint_of_child.contains_key(&b.name.value) {
            return Err(InputError::new(file, line(&b.name), "bodies.name",
                format!("body `{}` has no joint connecting it to the model", b.name.value)));
        }
    }

    Ok(body_index)
}

/// The segments and coordinates built so far while walking the body tree.
struct Tree<'a> {
    file: &'a str,
    coordinates: Vec<Coordinate>,
    coord_index: HashMap<String, usize>,
    segments: Vec<Segment>,
    /// Where each body sits in its segment, once placed.
    frames: Vec<Option<BodyFrame>>,
}

impl Tree<'_> {
    fn add_coord(&mut self, c: &CoordinateFile, rotational: bool) -> R<usize> {
        let file = self.file;
        if self.coord_index.contains_key(&c.name.value) {
            return Err(InputError::new(file, line(&c.name), "coordinate.name",
                format!("coordinate `{}` is defined twice", c.name.value)));
        }
        let r = c.range.value;
        if !(r[0] <= r[1]) || !c.default.is_finite() {
            return Err(InputError::new(file, line(&c.range), "coordinate.range",
                format!("coordinate `{}`: range must be [min, max] with min <= max", c.name.value)));
        }
        self.coord_index.insert(c.name.value.clone(), self.coordinates.len());
        self.coordinates.push(Coordinate { name: c.name.value.clone(), default: c.default, range: r, rotational });
        Ok(self.coordinates.len() - 1)
    }
}

/// One joint being placed: the joint, its child's index, the parent's frame (None for
/// ground) and body, the offsets in parent and child, and the child's z.
struct JointPlacement<'a> {
    j: &'a JointFile,
    child_i: usize,
    parent_frame: Option<BodyFrame>,
    parent_body: Option<usize>,
    po: Vector2<f64>,
    co: Vector2<f64>,
    child_z: f64,
}

/// Walk the tree from ground in file order of joints, so coordinate order follows the file.
fn build_tree<'a>(mf: &ModelFile, file: &'a str, body_index: &HashMap<String, usize>) -> R<Tree<'a>> {
    let mut tree = Tree { file, coordinates: Vec::new(), coord_index: HashMap::new(), segments: Vec::new(), frames: vec![None; mf.bodies.len()] };
    let mut placed = vec![false; mf.joints.len()];
    loop {
        let mut progressed = false;
        for (ji, j) in mf.joints.iter().enumerate() {
            if placed[ji] {
                continue;
            }
            let parent_frame = if j.parent.value == "ground" {
                None
            } else {
                match &tree.frames[body_index[&j.parent.value]] {
                    Some(f) => Some(f.clone()),
                    None => continue,
                }
            };
            placed[ji] = true;
            progressed = true;
            let (po, pz) = vec23(file, line(&j.name), "joints.parent_offset", &j.parent_offset)?;
            let (co, cz) = vec23(file, line(&j.name), "joints.child_offset", &j.child_offset)?;
            let parent_z = parent_frame.as_ref().map(|f| f.z).unwrap_or(0.0);
            let jp = JointPlacement { j, child_i: body_index[&j.child.value], parent_body: if j.parent.value == "ground" { None } else { Some(body_index[&j.parent.value]) },
                parent_frame, po, co, child_z: parent_z + pz - cz };
            match j.kind.value.as_str() {
                "planar" => place_planar(&mut tree, &jp)?,
                "revolute" => place_revolute(&mut tree, &jp)?,
                "weld" => place_weld(&mut tree, &jp)?,
                other => {
                    return Err(InputError::new(file, line(&j.kind), "joints.type",
                        format!("joint `{}`: unknown type `{other}` (expected planar, revolute or weld)", j.name.value)))
                }
            }
        }
        if !progressed {
            break;
        }
    }
    if let Some(ji) = placed.iter().position(|p| !p) {
        let j = &mf.joints[ji];
        return Err(InputError::new(file, line(&j.parent), "joints.parent",
            format!("joint `{}` is not connected to ground (cycle or missing parent)", j.name.value)));
    }
    if tree.coordinates.len() > MAX_DOF {
        return Err(InputError::new(file, None, "joints", format!("{} coordinates exceed the engine's limit of {MAX_DOF}", tree.coordinates.len())));
    }
    Ok(tree)
}

/// The planar root: rotation, x, y, a segment of its own.
fn place_planar(tree: &mut Tree, jp: &JointPlacement) -> R<()> {
    let (file, j, parent_frame, child_i) = (tree.file, jp.j, &jp.parent_frame, jp.child_i);
        if parent_frame.is_some() {
            return Err(InputError::new(file, line(&j.parent), "joints.parent",
                format!("joint `{}`: a planar joint must have ground as parent", j.name.value)));
        }
        if j.coordinates.len() != 3 {
            return Err(InputError::new(file, line(&j.kind), "joints.coordinates",
                format!("joint `{}`: a planar joint needs 3 coordinates (rotation, x, y)", j.name.value)));
        }
        let rotation = tree.add_coord(&j.coordinates[0], true)?;
        let tx = tree.add_coord(&j.coordinates[1], false)?;
        let ty = tree.add_coord(&j.coordinates[2], false)?;
        tree.segments.push(Segment {
            name: j.child.value.clone(), parent: None,
            mobilizer: Mobilizer::Planar { rotation, tx, ty },
            mass: 0.0, com: Vector2::zeros(), inertia: 0.0,
            dependencies: vec![rotation, tx, ty],
        });
        tree.frames[child_i] = Some(BodyFrame { name: j.child.value.clone(), segment: tree.segments.len() - 1,
            origin: Vector2::zeros(), angle: 0.0, frame_rot: rot(0.0), mass: 0.0, z: 0.0, com: Vector2::zeros(), parent: None });
    Ok(())
}

/// A revolute joint (with optional translation splines of its coordinate): a new segment.
fn place_revolute(tree: &mut Tree, jp: &JointPlacement) -> R<()> {
    let (file, j, parent_frame, child_i, parent_body, po, co, child_z) = (tree.file, jp.j, &jp.parent_frame, jp.child_i, jp.parent_body, jp.po, jp.co, jp.child_z);
        let c = j.coordinate.as_ref().ok_or_else(|| InputError::new(file, line(&j.kind), "joints.coordinate",
            format!("joint `{}`: a revolute joint needs `coordinate`", j.name.value)))?;
        if !j.coordinates.is_empty() {
            return Err(InputError::new(file, line(&j.kind), "joints.coordinates",
                format!("joint `{}`: a revolute joint takes `coordinate`, not `coordinates`", j.name.value)));
        }
        let ci = tree.add_coord(c, true)?;
        let tx = match &j.translation_x { Some(s) => Some(spline(file, line(s), "joints.translation_x", &s.value)?), None => None };
        let ty = match &j.translation_y { Some(s) => Some(spline(file, line(s), "joints.translation_y", &s.value)?), None => None };
        let (pseg, origin, angle, mut deps) = match &parent_frame {
            Some(f) => (Some(f.segment), f.origin, f.angle, tree.segments[f.segment].dependencies.clone()),
            None => (None, Vector2::zeros(), 0.0, vec![]),
        };
        deps.push(ci);
        tree.segments.push(Segment {
            name: j.child.value.clone(), parent: pseg,
            mobilizer: Mobilizer::Revolute {
                coordinate: ci, offset: origin + rot(angle) * po, frame_angle: angle, frame_rot: rot(angle),
                translation_x: tx, translation_y: ty, child_offset: co,
            },
            mass: 0.0, com: Vector2::zeros(), inertia: 0.0, dependencies: deps,
        });
        tree.frames[child_i] = Some(BodyFrame { name: j.child.value.clone(), segment: tree.segments.len() - 1,
            origin: Vector2::zeros(), angle: 0.0, frame_rot: rot(0.0), mass: 0.0, z: child_z, com: Vector2::zeros(), parent: parent_body });
    Ok(())
}

/// A weld: the child body joins its parent's segment.
fn place_weld(tree: &mut Tree, jp: &JointPlacement) -> R<()> {
    let (file, j, child_i, parent_body, po, co, child_z) = (tree.file, jp.j, jp.child_i, jp.parent_body, jp.po, jp.co, jp.child_z);
    if !j.coordinates.is_empty() || j.coordinate.is_some() || j.translation_x.is_some() || j.translation_y.is_some() {
        return Err(InputError::new(file, line(&j.kind), "joints.type",
            format!("joint `{}`: a weld joint takes no coordinates or translation splines", j.name.value)));
    }
            let f = jp.parent_frame.clone().ok_or_else(|| InputError::new(file, line(&j.parent), "joints.parent",
            format!("joint `{}`: welding a body to ground is not supported", j.name.value)))?;
        // child frame = parent frame * (offset, angle) * (-child_offset)
        let a = f.angle + j.angle;
        let origin = f.origin + rot(f.angle) * po - rot(a) * co;
        tree.frames[child_i] = Some(BodyFrame { name: j.child.value.clone(), segment: f.segment, origin, angle: a, frame_rot: rot(a), mass: 0.0, z: child_z, com: Vector2::zeros(), parent: parent_body });
    Ok(())
}

/// Mass, centre of mass and inertia of every segment from its bodies (parallel-axis
/// theorem). Returns the placed bodies, the segments and the total mass.
fn mass_properties(mf: &ModelFile, file: &str, frames: Vec<Option<BodyFrame>>, mut segments: Vec<Segment>) -> R<(Vec<BodyFrame>, Vec<Segment>, f64)> {
    let mut bodies: Vec<BodyFrame> = Vec::new();
    let mut sums: Vec<(f64, Vector2<f64>)> = vec![(0.0, Vector2::zeros()); segments.len()];
    for (bi, b) in mf.bodies.iter().enumerate() {
        let mut f = frames[bi].clone().expect("every body placed");
        f.mass = b.mass.value;
        f.com = Vector2::new(b.com[0], b.com[1]);
        let c = f.origin + rot(f.angle) * Vector2::new(b.com[0], b.com[1]);
        sums[f.segment].0 += b.mass.value;
        sums[f.segment].1 += b.mass.value * c;
        bodies.push(f);
    }
    for (si, seg) in segments.iter_mut().enumerate() {
        let m = sums[si].0;
        seg.mass = m;
        seg.com = if m > 0.0 { sums[si].1 / m } else { Vector2::zeros() };
    }
    for (bi, b) in mf.bodies.iter().enumerate() {
        let f = &bodies[bi];
        let c = f.origin + rot(f.angle) * Vector2::new(b.com[0], b.com[1]);
        let seg = &mut segments[f.segment];
        seg.inertia += b.inertia.value + b.mass.value * (c - seg.com).norm_squared();
    }
    let total_mass: f64 = segments.iter().map(|s| s.mass).sum();
    if total_mass <= 0.0 {
        return Err(InputError::new(file, None, "bodies", "total mass must be positive"));
    }

    Ok((bodies, segments, total_mass))
}

/// What the later parts of a model refer to by name: bodies and coordinates.
struct Refs<'a> {
    file: &'a str,
    body_index: &'a HashMap<String, usize>,
    bodies: &'a [BodyFrame],
    coordinates: &'a [Coordinate],
    segments: &'a [Segment],
}

impl Refs<'_> {
    fn body(&self, name: &S<String>, field: &str) -> R<&BodyFrame> {
        match self.body_index.get(&name.value) {
            Some(&i) => Ok(&self.bodies[i]),
            None => Err(InputError::new(self.file, line(name), field, format!("unknown body `{}`", name.value))),
        }
    }
    fn coord(&self, name: &S<String>, field: &str) -> R<usize> {
        self.coordinates.iter().position(|c| c.name == name.value)
            .ok_or_else(|| InputError::new(self.file, line(name), field, format!("unknown coordinate `{}`", name.value)))
    }
}

/// Every muscle with its parameters (defaults, then the file's), path and crossed coordinates.
fn compile_muscles(mf: &ModelFile, muscle_model: MuscleModel, refs: &Refs) -> R<Vec<Muscle>> {
    let (file, coordinates, segments) = (refs.file, refs.coordinates, refs.segments);
    // Muscles.
    let mut base = defaults_for(muscle_model);
    apply_params(file, &mut base, &mf.muscle_defaults, "muscle_defaults.")?;
    let mut muscles = Vec::new();
    let mut muscle_names = std::collections::HashSet::new();
    for m in &mf.muscles {
        let mname = &m.name.value;
        if !muscle_names.insert(mname.clone()) {
            return Err(InputError::new(file, line(&m.name), "muscles.name", format!("muscle `{mname}` defined twice")));
        }
        let mut params = base;
        apply_params(file, &mut params, &m.params, &format!("muscles[{mname}]."))?;
        let fmax = positive(file, &m.max_isometric_force, &format!("muscles[{mname}].max_isometric_force"))?;
        let lopt = positive(file, &m.optimal_fiber_length, &format!("muscles[{mname}].optimal_fiber_length"))?;
        let lslack = positive(file, &m.tendon_slack_length, &format!("muscles[{mname}].tendon_slack_length"))?;
        let penn = match &m.pennation_angle {
            Some(p) => {
                let v = non_negative(file, p, &format!("muscles[{mname}].pennation_angle"))?;
                if v >= 1.5 {
                    return Err(InputError::new(file, line(p), format!("muscles[{mname}].pennation_angle"), "must be below 1.5 rad"));
                }
                v
            }
            None => 0.0,
        };
        if m.path.len() < 2 {
            return Err(InputError::new(file, line(&m.name), format!("muscles[{mname}].path"), "needs at least two path points"));
        }
        let mut path = Vec::new();
        for p in &m.path {
            let field = format!("muscles[{mname}].path.body");
            let f = refs.body(&p.body, &field)?;
            let kind = match (&p.pos, &p.coordinate, &p.range, &p.x, &p.y) {
                (Some(_), None, None, None, None) => PathPointKind::Fixed,
                (Some(_), Some(c), Some(r), None, None) => PathPointKind::Conditional {
                    coordinate: refs.coord(c, &format!("muscles[{mname}].path.coordinate"))?, range: *r },
                (None, Some(c), None, Some(x), Some(y)) => PathPointKind::Moving {
                    range: coordinates[refs.coord(c, &format!("muscles[{mname}].path.coordinate"))?].range,
                    coordinate: refs.coord(c, &format!("muscles[{mname}].path.coordinate"))?,
                    x: spline(file, line(c), &format!("muscles[{mname}].path.x"), x)?,
                    y: spline(file, line(c), &format!("muscles[{mname}].path.y"), y)?,
                },
                _ => return Err(InputError::new(file, line(&p.body), format!("muscles[{mname}].path"),
                    "a path point is fixed {body, pos}, conditional {body, pos, coordinate, range} or moving {body, coordinate, x, y}")),
            };
            let (local, pz) = match &p.pos {
                Some(v) => vec23(file, line(&p.body), &format!("muscles[{mname}].path.pos"), v)?,
                None => (Vector2::zeros(), p.z.unwrap_or(0.0)),
            };
            path.push(PathPoint { segment: f.segment, frame_origin: f.origin, frame_rot: rot(f.angle),
                pos: f.origin + rot(f.angle) * local, z: f.z + pz, kind });
        }
        let crossed = crossed_coordinates(&path, segments);
        let mut muscle = Muscle { name: mname.clone(), max_isometric_force: fmax, optimal_fiber_length: lopt,
            tendon_slack_length: lslack, pennation_angle: penn, params, path, crossed,
            inv_optimal_fiber_length: 0.0, inv_tendon_slack_length: 0.0, inv_max_isometric_force: 0.0,
            fiber_width: 0.0, min_fiber_length: 0.0 };
        muscle.refresh_derived();
        muscles.push(muscle);
    }

    Ok(muscles)
}

/// The contact spheres and the ground height.
fn compile_contact(mf: &ModelFile, refs: &Refs) -> R<(Vec<ContactSphere>, f64)> {
    let file = refs.file;
    let mut spheres = Vec::new();
    let mut ground_height = 0.0;
    if let Some(c) = &mf.contact {
        ground_height = c.ground_height;
        if !c.spheres.is_empty() {
            let mat = c.material.as_ref().ok_or_else(|| InputError::new(file, None, "contact.material",
                "contact spheres need a material"))?;
            let material = ContactMaterial {
                dissipation: non_negative(file, &mat.dissipation, "contact.material.dissipation")?,
                static_friction: non_negative(file, &mat.static_friction, "contact.material.static_friction")?,
                dynamic_friction: non_negative(file, &mat.dynamic_friction, "contact.material.dynamic_friction")?,
                viscous_friction: mat.viscous_friction,
                transition_velocity: positive(file, &mat.transition_velocity, "contact.material.transition_velocity")?,
            };
            for s in &c.spheres {
                let f = refs.body(&s.body, "contact.spheres.body")?;
                let radius = positive(file, &s.radius, "contact.spheres.radius")?;
                let stiffness = match (&mat.stiffness, &mat.modulus) {
                    (Some(k), None) => positive(file, k, "contact.material.stiffness")?,
                    (None, Some(e)) => 4.0 / 3.0 * radius.sqrt() * positive(file, e, "contact.material.modulus")?,
                    _ => return Err(InputError::new(file, line(&mat.dissipation), "contact.material",
                        "give exactly one of `stiffness` (N/m^1.5) or `modulus` (Pa)")),
                };
                spheres.push(ContactSphere {
                    name: s.name.value.clone(), segment: f.segment,
                    pos: f.origin + rot(f.angle) * Vector2::new(s.pos[0], s.pos[1]),
                    radius, stiffness, material, side: side_of(&s.body.value),
                });
            }
        }
    }

    Ok((spheres, ground_height))
}

/// The ligaments (joint-limit torques) and their laws.
fn compile_ligaments(mf: &ModelFile, refs: &Refs) -> R<Vec<Ligament>> {
    let (file, coordinates) = (refs.file, refs.coordinates);
    let mut ligaments = Vec::new();
    for l in &mf.ligaments {
        let ci = refs.coord(&l.coordinate, "ligaments.coordinate")?;
        let r = l.range.value;
        if !(r[0] <= r[1]) {
            return Err(InputError::new(file, line(&l.range), "ligaments.range", "must be [min, max] with min <= max"));
        }
        let stiffness = non_negative(file, &l.stiffness, "ligaments.stiffness")?;
        let law = match l.damping_model.as_ref().map(|m| (m.value.as_str(), m)) {
            None | Some(("linear", _)) => LigamentLaw::Linear,
            Some(("proportional", _)) => LigamentLaw::Proportional,
            Some(("coordinate_limit_force", _)) => {
                let lower_stiffness = match &l.lower_stiffness { Some(k) => non_negative(file, k, "ligaments.lower_stiffness")?, None => stiffness };
                let transition = match &l.transition { Some(t) => positive(file, t, "ligaments.transition")?, None => 0.0 };
                if transition <= 0.0 || !coordinates[ci].rotational {
                    return Err(InputError::new(file, line(&l.coordinate), "ligaments.transition",
                        "coordinate_limit_force needs a positive `transition` and a rotational coordinate"));
                }
                LigamentLaw::CoordinateLimit { lower_stiffness, transition }
            }
            Some((o, m)) => return Err(InputError::new(file, line(m), "ligaments.damping_model",
                format!("`{o}`: expected linear, proportional or coordinate_limit_force"))),
        };
        if !matches!(law, LigamentLaw::CoordinateLimit { .. }) && (l.lower_stiffness.is_some() || l.transition.is_some()) {
            return Err(InputError::new(file, line(&l.coordinate), "ligaments",
                "lower_stiffness and transition belong to damping_model: coordinate_limit_force"));
        }
        if !l.damping.is_finite() || l.damping < 0.0 {
            return Err(InputError::new(file, line(&l.coordinate), "ligaments.damping", "must be a non-negative number"));
        }
        ligaments.push(Ligament { coordinate: ci, range: r, stiffness, damping: l.damping, law });
    }

    Ok(ligaments)
}

/// The coordinates a muscle crosses: those moving some but not all of its path's segments,
/// plus the ones that switch or move its points.
fn crossed_coordinates(path: &[PathPoint], segments: &[Segment]) -> Vec<usize> {
    let mut union: Vec<usize> = Vec::new();
    let mut inter: Option<Vec<usize>> = None;
    for p in path {
        let deps = &segments[p.segment].dependencies;
        for &d in deps {
            if !union.contains(&d) {
                union.push(d);
            }
        }
        inter = Some(match inter {
            None => deps.clone(),
            Some(i) => i.into_iter().filter(|d| deps.contains(d)).collect(),
        });
    }
    let inter = inter.unwrap_or_default();
    let mut crossed: Vec<usize> = union.into_iter().filter(|d| !inter.contains(d)).collect();
    for p in path {
        match &p.kind {
            PathPointKind::Conditional { coordinate, .. } | PathPointKind::Moving { coordinate, .. } => {
                if !crossed.contains(coordinate) {
                    crossed.push(*coordinate);
                }
            }
            PathPointKind::Fixed => {}
        }
    }
    crossed.sort();
    crossed
}
