//! The YAML model file as written by people: names, not indices. `compile` turns it into a
//! [`crate::model::Model`]. Every field that later validation may reject is `Spanned` so the
//! error can name its line.

use serde::Deserialize;
use serde_saphyr::Spanned;

pub type S<T> = Spanned<T>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    pub name: String,
    #[serde(default)]
    pub source: String,
    pub gravity: S<[f64; 2]>,
    pub muscle_model: S<String>,
    #[serde(default)]
    pub(crate) rigid_tendon: bool,
    #[serde(default)]
    pub(crate) integration: Option<IntegrationFile>,
    /// Coordinates the source model locks (an .osim's `<locked>true`), welded here at their
    /// default values: only SemiExplicitEuler2's error norm counts them (docs/engine.md).
    #[serde(default)]
    pub(crate) locked_coordinates: Vec<S<String>>,
    pub bodies: Vec<BodyFile>,
    pub joints: Vec<JointFile>,
    #[serde(default)]
    pub(crate) muscle_defaults: MuscleParamsFile,
    #[serde(default)]
    pub muscles: Vec<MuscleFile>,
    #[serde(default)]
    pub contact: Option<ContactFile>,
    #[serde(default)]
    pub ligaments: Vec<LigamentFile>,
    #[serde(default)]
    pub(crate) head_point: Option<PointFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegrationFile {
    pub method: S<String>,
    pub step: S<f64>,
    /// semi_explicit_euler2 only (default 1e-3).
    #[serde(default)]
    pub accuracy: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyFile {
    pub name: S<String>,
    pub mass: S<f64>,
    pub com: [f64; 2],
    pub inertia: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoordinateFile {
    pub name: S<String>,
    #[serde(default)]
    pub default: f64,
    pub range: S<[f64; 2]>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct SplineFile {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointFile {
    pub name: S<String>,
    #[serde(rename = "type")]
    pub kind: S<String>,
    pub parent: S<String>,
    pub child: S<String>,
    /// [x, y] or [x, y, z]; z (out of plane) only affects 3-D path lengths.
    #[serde(default)]
    pub parent_offset: Vec<f64>,
    #[serde(default)]
    pub(crate) child_offset: Vec<f64>,
    /// Weld only: fixed rotation of the child relative to the parent (rad).
    #[serde(default)]
    pub(crate) angle: f64,
    /// Planar root only, in the order rotation, x, y.
    #[serde(default)]
    pub coordinates: Vec<CoordinateFile>,
    /// Revolute only.
    #[serde(default)]
    pub coordinate: Option<CoordinateFile>,
    #[serde(default)]
    pub(crate) translation_x: Option<S<SplineFile>>,
    #[serde(default)]
    pub(crate) translation_y: Option<S<SplineFile>>,
}

/// Muscle parameters that may be given once in `muscle_defaults` and overridden per muscle.
#[derive(Debug, Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub struct MuscleParamsFile {
    pub(crate) max_contraction_velocity: Option<S<f64>>,
    pub(crate) activation_time_constant: Option<S<f64>>,
    pub(crate) deactivation_time_constant: Option<S<f64>>,
    pub minimum_activation: Option<S<f64>>,
    pub tendon_strain_at_max_force: Option<S<f64>>,
    pub passive_strain_at_max_force: Option<S<f64>>,
    pub(crate) passive_shape: Option<S<f64>>,
    pub active_shape: Option<S<f64>>,
    pub force_velocity_af: Option<S<f64>>,
    pub force_velocity_flen: Option<S<f64>>,
    pub force_velocity_extrapolation: Option<S<f64>>,
    pub fiber_damping: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MuscleFile {
    pub name: S<String>,
    pub max_isometric_force: S<f64>,
    pub optimal_fiber_length: S<f64>,
    pub tendon_slack_length: S<f64>,
    #[serde(default)]
    pub pennation_angle: Option<S<f64>>,
    #[serde(flatten)]
    pub params: MuscleParamsFile,
    pub path: Vec<PathPointFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathPointFile {
    pub body: S<String>,
    /// Fixed and conditional points: [x, y] or [x, y, z].
    #[serde(default)]
    pub pos: Option<Vec<f64>>,
    /// Moving points: constant out-of-plane offset.
    #[serde(default)]
    pub(crate) z: Option<f64>,
    /// Conditional points: active while `coordinate` is inside `range`.
    /// Moving points: the coordinate the splines `x`, `y` depend on.
    #[serde(default)]
    pub coordinate: Option<S<String>>,
    #[serde(default)]
    pub range: Option<[f64; 2]>,
    #[serde(default)]
    pub x: Option<SplineFile>,
    #[serde(default)]
    pub y: Option<SplineFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactFile {
    #[serde(default)]
    pub(crate) ground_height: f64,
    #[serde(default)]
    pub material: Option<MaterialFile>,
    #[serde(default)]
    pub spheres: Vec<SphereFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialFile {
    /// k in F = k d^1.5 (1 + 1.5 c v), N/m^1.5, per sphere.
    pub stiffness: Option<S<f64>>,
    /// Alternatively an effective modulus E (Pa): k = 4/3 sqrt(R) E.
    pub(crate) modulus: Option<S<f64>>,
    pub dissipation: S<f64>,
    pub static_friction: S<f64>,
    pub dynamic_friction: S<f64>,
    #[serde(default)]
    pub(crate) viscous_friction: f64,
    pub transition_velocity: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SphereFile {
    pub name: S<String>,
    pub body: S<String>,
    pub pos: [f64; 2],
    pub radius: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LigamentFile {
    pub coordinate: S<String>,
    pub range: S<[f64; 2]>,
    pub stiffness: S<f64>,
    #[serde(default)]
    pub damping: f64,
    /// `linear` (default): -k x - c u beyond the limit (OpenSim CoordinateLimitForce-like);
    /// `proportional`: -k x (1 + c x_dot), damping scaled by the limit torque (Hyfydy joint limits);
    /// `coordinate_limit_force`: OpenSim's CoordinateLimitForce (docs/models.md).
    pub(crate) damping_model: Option<S<String>>,
    /// `coordinate_limit_force` only: stiffness below the lower limit (default: `stiffness`,
    /// which then is the upper one) and the width of OpenSim's smooth onset (rad).
    pub(crate) lower_stiffness: Option<S<f64>>,
    pub(crate) transition: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointFile {
    pub body: S<String>,
    pub pos: [f64; 2],
}
