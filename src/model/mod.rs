//! The compiled, immutable model (MuJoCo's `mjModel`): indices instead of names, splines
//! precomputed, welded bodies merged into rigid segments. Shared read-only across threads
//! (`Arc<Model>`); everything that changes during a rollout lives in [`crate::engine::State`].

pub mod compile;
pub(crate) mod format;

use nalgebra::{SMatrix, SVector, Vector2};
pub(crate) use crate::spline::Spline;

/// Rotation by angle `a` (rad), counter-clockwise.
#[inline]
pub(crate) fn rot(a: f64) -> nalgebra::Matrix2<f64> {
    let (s, c) = a.sin_cos();
    nalgebra::Matrix2::new(c, -s, s, c)
}

/// Upper bound on generalized coordinates; fixed-size vectors keep the step loop on the stack.
pub(crate) const MAX_DOF: usize = 12;

/// Accuracy bounds of `semi_explicit_euler2` (model `integration.accuracy`, scenario
/// `simulation.accuracy`, `--accuracy`). Simbody takes any positive number; below 1e-8 this
/// first-order method needs microsecond steps, and above 1 the error test passes every step.
pub(crate) const MIN_ACCURACY: f64 = 1e-8;
pub(crate) const MAX_ACCURACY: f64 = 1.0;
/// Simbody's default accuracy (IntegratorRep::setAccuracyAndTolerancesFromUserRequests),
/// also SCONE's default integration_accuracy (ModelOpenSim3.cpp).
pub(crate) const DEFAULT_ACCURACY: f64 = 1e-3;

/// `v` as an accuracy: within [`MIN_ACCURACY`, `MAX_ACCURACY`], or the message saying so.
pub(crate) fn check_accuracy(v: f64) -> Result<f64, String> {
    if (MIN_ACCURACY..=MAX_ACCURACY).contains(&v) {
        Ok(v)
    } else {
        Err(format!("accuracy {v} must be within [{MIN_ACCURACY}, {MAX_ACCURACY}]"))
    }
}
/// Generalized coordinates, speeds or forces, `MAX_DOF` long; entries past `Model::ndof` stay zero.
pub type VecN = SVector<f64, MAX_DOF>;
pub(crate) type MatN = SMatrix<f64, MAX_DOF, MAX_DOF>;

/// Musculotendon model used for every muscle (model key `muscle_model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MuscleModel {
    /// OpenSim's Thelen2003Muscle.
    Thelen2003,
    /// Hyfydy's polynomial approximation of the Millard 2012 curves, with fiber damping.
    M2012Fast,
}

/// Time integration method (model key `integration.method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// Semi-implicit Euler with linearly implicit contact, ligament and fiber terms.
    SemiImplicitEuler,
    /// Classic explicit Runge-Kutta 4 (reference runs, passive systems).
    Rk4,
    /// Simbody 3.5.4's SemiExplicitEuler2Integrator: variable-step symplectic Euler, a full
    /// step against two half steps for its error, at `Model::integration_accuracy`; the
    /// model step is its maximum step and the interval it integrates per call
    /// (docs/engine.md, src/engine/semi_explicit_euler2.rs).
    SemiExplicitEuler2,
}

impl Integrator {
    /// The names used in model, scenario and command-line input.
    pub(crate) const NAMES: &'static str = "semi_implicit_euler, rk4 or semi_explicit_euler2";
    pub(crate) fn from_name(name: &str) -> Option<Integrator> {
        match name {
            "semi_implicit_euler" => Some(Integrator::SemiImplicitEuler),
            "rk4" => Some(Integrator::Rk4),
            "semi_explicit_euler2" => Some(Integrator::SemiExplicitEuler2),
            _ => None,
        }
    }
    /// The name `from_name` reads.
    pub fn name(self) -> &'static str {
        match self {
            Integrator::SemiImplicitEuler => "semi_implicit_euler",
            Integrator::Rk4 => "rk4",
            Integrator::SemiExplicitEuler2 => "semi_explicit_euler2",
        }
    }
}

/// A generalized coordinate (OpenSim's Coordinate).
#[derive(Debug, Clone)]
pub struct Coordinate {
    /// OpenSim name, e.g. `hip_flexion_r` or `pelvis_tx`.
    pub name: String,
    /// Default value (rad, or m for translations), where `State::new` starts.
    pub default: f64,
    /// Range [min, max] (rad or m); moving path points are clamped to it, as in OpenSim.
    pub range: [f64; 2],
    /// true for angles (output in degrees in .mot files later, limits in rad here)
    pub(crate) rotational: bool,
}

// Built once per model and shared; the size of the spline variant does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub(crate) enum Mobilizer {
    /// Planar root: rotation, x, y, all in ground.
    Planar { rotation: usize, tx: usize, ty: usize },
    /// Revolute about z, located at `offset` (+ optional translation splines of its own
    /// coordinate) in the parent segment, rotated by `frame_angle` relative to the parent
    /// segment; `child_offset` is the joint location in the child segment frame.
    Revolute {
        coordinate: usize,
        offset: Vector2<f64>,
        frame_angle: f64,
        /// `rot(frame_angle)`, computed once (the angle is constant).
        frame_rot: nalgebra::Matrix2<f64>,
        translation_x: Option<Spline>,
        translation_y: Option<Spline>,
        child_offset: Vector2<f64>,
    },
}

/// A rigid segment: one model body, or several welded together, moved by one joint
/// (Simbody's mobilized body).
#[derive(Debug, Clone)]
pub struct Segment {
    /// Name of the joint's child body that starts the segment.
    pub name: String,
    /// None = ground.
    pub(crate) parent: Option<usize>,
    pub(crate) mobilizer: Mobilizer,
    /// Mass of the welded bodies (kg).
    pub mass: f64,
    /// Centre of mass in the segment frame.
    pub com: Vector2<f64>,
    /// About the centre of mass.
    pub inertia: f64,
    /// Coordinates that move this segment (its ancestors' and its own).
    pub(crate) dependencies: Vec<usize>,
}

/// An original body of the model file, placed rigidly in a segment (welded bodies share one).
#[derive(Debug, Clone)]
pub struct BodyFrame {
    /// Body name as in the model file, e.g. `calcn_r`.
    pub name: String,
    pub(crate) segment: usize,
    pub(crate) origin: Vector2<f64>,
    pub(crate) angle: f64,
    /// `rot(angle)`, computed once.
    pub(crate) frame_rot: nalgebra::Matrix2<f64>,
    pub(crate) mass: f64,
    /// Out-of-plane position of the body origin (planar motion keeps it constant).
    pub(crate) z: f64,
    /// Centre of mass in the body's own frame.
    pub(crate) com: Vector2<f64>,
    /// Parent body in the model file's joint tree (None for the root).
    pub(crate) parent: Option<usize>,
}

#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub(crate) enum PathPointKind {
    Fixed,
    Conditional { coordinate: usize, range: [f64; 2] },
    /// `range`: the coordinate's range, to which OpenSim clamps the point's location.
    Moving { coordinate: usize, x: Spline, y: Spline, range: [f64; 2] },
}

#[derive(Debug, Clone)]
pub(crate) struct PathPoint {
    pub(crate) segment: usize,
    /// Body frame inside the segment (moving points are given in body coordinates).
    pub(crate) frame_origin: Vector2<f64>,
    /// Rotation of that body frame in the segment (constant, so computed once).
    pub(crate) frame_rot: nalgebra::Matrix2<f64>,
    /// Position in the segment frame (fixed and conditional points).
    pub(crate) pos: Vector2<f64>,
    /// Out-of-plane coordinate; path segments are measured in 3-D like OpenSim's.
    pub(crate) z: f64,
    pub(crate) kind: PathPointKind,
}

/// Hill-curve parameters of one muscle (from `muscle_defaults` or its own entry); the
/// defaults are OpenSim's Thelen2003Muscle or Hyfydy's m2012fast.
#[derive(Debug, Clone, Copy)]
pub struct MuscleParams {
    pub(crate) max_contraction_velocity: f64,
    pub(crate) activation_time_constant: f64,
    pub(crate) deactivation_time_constant: f64,
    /// Floor of activation (OpenSim's minimum_activation; default 0.01).
    pub minimum_activation: f64,
    /// Tendon strain at F_max (OpenSim's FmaxTendonStrain; 0.033 thelen2003, 0.049 m2012fast).
    pub tendon_strain_at_max_force: f64,
    /// Fiber strain at which passive force reaches F_max (OpenSim's FmaxMuscleStrain; 0.6).
    pub passive_strain_at_max_force: f64,
    pub(crate) passive_shape: f64,
    /// Width of the Gaussian active force-length curve (OpenSim's KshapeActive; 0.45), thelen2003 only.
    pub active_shape: f64,
    /// Force-velocity shape factor (OpenSim's Af; 0.25), thelen2003 only.
    pub force_velocity_af: f64,
    /// Largest lengthening force, in isometric forces (OpenSim's Flen; 1.8; above 1), thelen2003 only.
    pub force_velocity_flen: f64,
    /// Fraction of `force_velocity_flen` above which the inverse force-velocity curve is
    /// extrapolated linearly (OpenSim's fv_linear_extrap_threshold; 0.95).
    pub force_velocity_extrapolation: f64,
    /// Fiber damping, normalised (F_max per v_max l_opt); m2012fast only, default 0.1, at least 1e-3 in use.
    pub fiber_damping: f64,
    /// Constants computed from the parameters above (`cache_derived`).
    pub(crate) derived: DerivedParams,
}

/// Quotients and reciprocals of a muscle's parameters, cached so that the step loop multiplies
/// instead of dividing (a division costs several multiplications).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct DerivedParams {
    /// Thelen tendon: strain where the exponential toe region ends, and the slope of the
    /// linear region beyond it (OpenSim's Thelen2003Muscle constants), cached.
    pub(crate) tendon_toe_strain: f64,
    pub(crate) tendon_linear_slope: f64,
    /// Thelen force-velocity when lengthening: (2 + 2 / af) / (flen - 1).
    pub(crate) force_velocity_lengthening_slope: f64,
    pub(crate) inv_active_shape: f64,
    pub(crate) inv_force_velocity_af: f64,
    /// Thelen passive curve: passive_shape / passive_strain_at_max_force, and
    /// 1 / (exp(passive_shape) - 1).
    pub(crate) passive_exponent_scale: f64,
    pub(crate) inv_passive_denominator: f64,
    /// 3 / tendon_toe_strain (OpenSim's k_toe = 3 over the toe strain).
    pub(crate) tendon_toe_exponent_scale: f64,
}

impl MuscleParams {
    /// Fill the cached constants from the parameters; call after any parameter changes.
    pub(crate) fn cache_derived(&mut self) {
        let e0 = self.tendon_strain_at_max_force;
        let e3 = std::f64::consts::E * std::f64::consts::E * std::f64::consts::E;
        self.derived.tendon_toe_strain = 99.0 * e0 * e3 / (166.0 * e3 - 67.0);
        self.derived.tendon_linear_slope = 0.67 / (e0 - self.derived.tendon_toe_strain);
        self.derived.inv_active_shape = 1.0 / self.active_shape;
        self.derived.inv_force_velocity_af = 1.0 / self.force_velocity_af;
        self.derived.force_velocity_lengthening_slope = (2.0 + 2.0 / self.force_velocity_af) * (1.0 / (self.force_velocity_flen - 1.0));
        self.derived.passive_exponent_scale = self.passive_shape / self.passive_strain_at_max_force;
        self.derived.inv_passive_denominator = 1.0 / (self.passive_shape.exp() - 1.0);
        self.derived.tendon_toe_exponent_scale = 3.0 / self.derived.tendon_toe_strain;
    }
}

/// Largest pennation the fixed-width model allows (OpenSim: acos(0.1)).
pub(crate) const MAX_PENNATION_SIN: f64 = 0.994_987_437_106_62; // sin(acos(0.1))

/// A musculotendon unit (OpenSim's Muscle with its GeometryPath).
#[derive(Debug, Clone)]
pub struct Muscle {
    /// OpenSim name, e.g. `glut_max_r`.
    pub name: String,
    /// F_max (N).
    pub max_isometric_force: f64,
    /// l_opt (m).
    pub optimal_fiber_length: f64,
    /// Tendon slack length (m).
    pub tendon_slack_length: f64,
    /// Pennation angle at l_opt (rad); the fiber keeps its width as it changes length.
    pub pennation_angle: f64,
    /// Curve parameters.
    pub params: MuscleParams,
    pub(crate) path: Vec<PathPoint>,
    /// Coordinates whose motion changes this muscle's length.
    pub crossed: Vec<usize>,
    /// Cached by `refresh_derived` from the fields above: reciprocals for the step loop, the
    /// fiber width (l_opt sin(pennation)) and the shortest fiber the pennation model admits.
    pub(crate) inv_optimal_fiber_length: f64,
    pub(crate) inv_tendon_slack_length: f64,
    pub(crate) inv_max_isometric_force: f64,
    pub(crate) fiber_width: f64,
    pub(crate) min_fiber_length: f64,
}

impl Muscle {
    /// Recompute every cached value; call after changing any of the muscle's parameters
    /// (compilation does, and so do deficits).
    pub(crate) fn refresh_derived(&mut self) {
        self.params.cache_derived();
        let lopt = self.optimal_fiber_length;
        self.inv_optimal_fiber_length = 1.0 / lopt;
        self.inv_tendon_slack_length = 1.0 / self.tendon_slack_length;
        self.inv_max_isometric_force = 1.0 / self.max_isometric_force;
        self.fiber_width = lopt * self.pennation_angle.sin();
        self.min_fiber_length = (self.fiber_width / MAX_PENNATION_SIN).max(0.01 * lopt);
    }
}

/// Hunt-Crossley contact and friction properties (OpenSim's HuntCrossleyForce).
#[derive(Debug, Clone, Copy)]
pub struct ContactMaterial {
    /// Dissipation c (s/m) in F = k d^1.5 (1 + 1.5 c d_dot).
    pub dissipation: f64,
    pub(crate) static_friction: f64,
    pub(crate) dynamic_friction: f64,
    pub(crate) viscous_friction: f64,
    /// Slip speed (m/s) at which friction peaks at the static coefficient (OpenSim's transition_velocity).
    pub transition_velocity: f64,
}

/// A contact sphere on a segment, pressed into the ground plane (OpenSim's ContactSphere
/// against a ContactHalfSpace).
#[derive(Debug, Clone)]
pub struct ContactSphere {
    /// OpenSim name, e.g. `r_heel`.
    pub name: String,
    /// Index into `Model::segments`.
    pub segment: usize,
    /// Centre in the segment frame.
    pub pos: Vector2<f64>,
    /// Radius (m).
    pub radius: f64,
    /// k in F = k d^1.5 (1 + 1.5 c d_dot).
    pub stiffness: f64,
    /// Contact and friction properties.
    pub material: ContactMaterial,
    /// +1 right, -1 left, 0 neither (from the body name suffix).
    pub side: i8,
}

/// How a ligament's torque grows beyond its range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum LigamentLaw {
    /// -k x - c u beyond the limit.
    Linear,
    /// -k x (1 + c x_dot): damping proportional to the elastic torque (Hyfydy joint limits).
    Proportional,
    /// OpenSim's CoordinateLimitForce: stiffness ramps in over `transition` outside each limit
    /// with Simbody's quintic step, and damping is scaled by the same ramp.
    CoordinateLimit { lower_stiffness: f64, transition: f64 },
}

/// A passive torque on one coordinate beyond its range (OpenSim's CoordinateLimitForce, or a
/// linear or proportional limit spring).
#[derive(Debug, Clone)]
pub struct Ligament {
    /// Index into `Model::coordinates`.
    pub coordinate: usize,
    pub(crate) range: [f64; 2],
    /// Upper-limit stiffness for CoordinateLimit, the only stiffness otherwise (N m/rad).
    pub(crate) stiffness: f64,
    pub(crate) damping: f64,
    pub(crate) law: LigamentLaw,
}

/// The compiled model, immutable and shared by all rollouts (MuJoCo's `mjModel`).
#[derive(Debug, Clone)]
pub struct Model {
    pub(crate) name: String,
    /// Gravitational acceleration in ground (m/s^2), e.g. [0, -9.80665].
    pub gravity: Vector2<f64>,
    /// Musculotendon model of every muscle.
    pub muscle_model: MuscleModel,
    pub(crate) rigid_tendon: bool,
    /// Time integration method.
    pub integrator: Integrator,
    /// Integration step (s): the fixed step, or SemiExplicitEuler2's largest step and the interval of each call.
    pub step: f64,
    /// SemiExplicitEuler2's accuracy (Simbody's Integrator::setAccuracy; Simbody's default
    /// 1e-3); unused by the fixed-step integrators.
    pub integration_accuracy: f64,
    /// Coordinates that the source model has but locks, welded here (the model file's
    /// `locked_coordinates`): Simbody keeps each as a generalized coordinate held by a
    /// constraint, so SemiExplicitEuler2's RMS error norm over q and u counts them, with zero error.
    pub(crate) locked_coordinates: usize,
    /// Generalized coordinates, in state order.
    pub coordinates: Vec<Coordinate>,
    /// Rigid segments, parents before children.
    pub segments: Vec<Segment>,
    /// The model file's bodies, each placed in a segment.
    pub bodies: Vec<BodyFrame>,
    /// Muscles, in model order (the order of `State::activation` and the excitations).
    pub muscles: Vec<Muscle>,
    /// Contact spheres against the ground.
    pub spheres: Vec<ContactSphere>,
    pub(crate) ground_height: f64,
    /// Joint-limit torques.
    pub ligaments: Vec<Ligament>,
    pub(crate) head_point: Option<(usize, Vector2<f64>)>,
    /// Sum of all body masses (kg); leg load and costs are per body weight of it.
    pub total_mass: f64,
    /// The coordinate tree: per coordinate, the segment it moves, the coordinate before it
    /// on the path from the root, and all its ancestors. The mass matrix is zero between
    /// coordinates on different branches.
    pub(crate) tree: CoordinateTree,
    /// Deficits applied by the scenario (weakness, contracture), in the order applied.
    pub deficits: Vec<AppliedDeficit>,
}

/// One scale factor a scenario's `deficits:` applied to one muscle's property.
#[derive(Debug, Clone, PartialEq)]
pub struct AppliedDeficit {
    /// Name of the muscle changed.
    pub muscle: String,
    /// `max_isometric_force`, `optimal_fiber_length` or `tendon_slack_length`.
    pub property: &'static str,
    /// Multiplier applied to the property (e.g. 0.5 halves it).
    pub factor: f64,
    /// Where it was declared: file and line.
    pub(crate) file: String,
    /// Line of the declaration.
    pub line: u64,
}

#[derive(Debug, Clone, Default)]
pub(crate) struct CoordinateTree {
    pub(crate) segment: Vec<usize>,
    pub(crate) parent: Vec<Option<usize>>,
    /// Per coordinate, its ancestors from the parent to the root.
    pub(crate) ancestors: Vec<Vec<usize>>,
}

impl CoordinateTree {
    /// From the segments' dependency lists (root first, each ending in the segment's own
    /// coordinates).
    pub(crate) fn new(segments: &[Segment], n: usize) -> CoordinateTree {
        let mut t = CoordinateTree { segment: vec![0; n], parent: vec![None; n], ancestors: vec![Vec::new(); n] };
        for (si, s) in segments.iter().enumerate() {
            let own = match &s.mobilizer {
                Mobilizer::Planar { .. } => 3,
                Mobilizer::Revolute { .. } => 1,
            };
            let deps = &s.dependencies;
            for k in deps.len() - own..deps.len() {
                t.segment[deps[k]] = si;
                t.parent[deps[k]] = if k == 0 { None } else { Some(deps[k - 1]) };
            }
        }
        // (a coordinate no joint uses keeps no parent; its mass-matrix row is zero)
        for c in 0..n {
            let mut p = t.parent[c];
            while let Some(a) = p {
                t.ancestors[c].push(a);
                p = t.parent[a];
            }
        }
        t
    }
}

impl Model {
    /// Number of generalized coordinates.
    pub fn ndof(&self) -> usize {
        self.coordinates.len()
    }
    /// Index of the coordinate named `name`.
    pub fn coordinate_index(&self, name: &str) -> Option<usize> {
        self.coordinates.iter().position(|c| c.name == name)
    }
    /// Index of the muscle named `name`.
    pub fn muscle_index(&self, name: &str) -> Option<usize> {
        self.muscles.iter().position(|m| m.name == name)
    }
    /// The first child (in model order) of the first child of body `b`: SCONE's foot of an
    /// OpenSim 3 leg below the upper-leg body (Model_Simbody::CreateLegs).
    pub(crate) fn first_grandchild(&self, b: usize) -> Option<usize> {
        let first_child = |p: usize| self.bodies.iter().position(|x| x.parent == Some(p));
        first_child(b).and_then(first_child)
    }

    /// Index of the body named `name` (in `bodies`).
    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }
    /// The coordinates' default values.
    pub fn default_q(&self) -> VecN {
        let mut q = VecN::zeros();
        for (i, c) in self.coordinates.iter().enumerate() {
            q[i] = c.default;
        }
        q
    }
}

/// Side of a name by OpenSim's `_r` / `_l` suffix convention.
pub(crate) fn side_of(name: &str) -> i8 {
    if name.ends_with("_r") {
        1
    } else if name.ends_with("_l") {
        -1
    } else {
        0
    }
}
