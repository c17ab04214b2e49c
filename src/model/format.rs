//! The YAML model file as written by people: names, not indices. `compile` turns it into a
//! [`crate::model::Model`]. Every field that later validation may reject is `Spanned` so the
//! error can name its line.

use serde::Deserialize;
use serde_saphyr::Spanned;

pub(crate) type S<T> = Spanned<T>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ModelFile {
    pub(crate) name: String,
    /// Where the model's numbers come from (models/ names its sources); read so that the
    /// key is accepted, used by no computation.
    #[serde(default, rename = "source")]
    pub(crate) _source: String,
    pub(crate) gravity: S<[f64; 2]>,
    pub(crate) muscle_model: S<String>,
    #[serde(default)]
    pub(crate) rigid_tendon: bool,
    #[serde(default)]
    pub(crate) integration: Option<IntegrationFile>,
    /// Coordinates the source model locks (an .osim's `<locked>true`), welded here at their
    /// default values: only SemiExplicitEuler2's error norm counts them (docs/engine.md).
    #[serde(default)]
    pub(crate) locked_coordinates: Vec<S<String>>,
    pub(crate) bodies: Vec<BodyFile>,
    pub(crate) joints: Vec<JointFile>,
    #[serde(default)]
    pub(crate) muscle_defaults: MuscleParamsFile,
    #[serde(default)]
    pub(crate) muscles: Vec<MuscleFile>,
    #[serde(default)]
    pub(crate) contact: Option<ContactFile>,
    #[serde(default)]
    pub(crate) ligaments: Vec<LigamentFile>,
    #[serde(default)]
    pub(crate) head_point: Option<PointFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct IntegrationFile {
    pub(crate) method: S<String>,
    pub(crate) step: S<f64>,
    /// semi_explicit_euler2 only (default 1e-3).
    #[serde(default)]
    pub(crate) accuracy: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct BodyFile {
    pub(crate) name: S<String>,
    pub(crate) mass: S<f64>,
    pub(crate) com: [f64; 2],
    pub(crate) inertia: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct CoordinateFile {
    pub(crate) name: S<String>,
    #[serde(default)]
    pub(crate) default: f64,
    pub(crate) range: S<[f64; 2]>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct SplineFile {
    pub(crate) x: Vec<f64>,
    pub(crate) y: Vec<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct JointFile {
    pub(crate) name: S<String>,
    #[serde(rename = "type")]
    pub(crate) kind: S<String>,
    pub(crate) parent: S<String>,
    pub(crate) child: S<String>,
    /// [x, y] or [x, y, z]; z (out of plane) only affects 3-D path lengths.
    #[serde(default)]
    pub(crate) parent_offset: Vec<f64>,
    #[serde(default)]
    pub(crate) child_offset: Vec<f64>,
    /// Weld only: fixed rotation of the child relative to the parent (rad).
    #[serde(default)]
    pub(crate) angle: f64,
    /// Planar root only, in the order rotation, x, y.
    #[serde(default)]
    pub(crate) coordinates: Vec<CoordinateFile>,
    /// Revolute only.
    #[serde(default)]
    pub(crate) coordinate: Option<CoordinateFile>,
    #[serde(default)]
    pub(crate) translation_x: Option<S<SplineFile>>,
    #[serde(default)]
    pub(crate) translation_y: Option<S<SplineFile>>,
}

/// Muscle parameters that may be given once in `muscle_defaults` and overridden per muscle.
#[derive(Debug, Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct MuscleParamsFile {
    pub(crate) max_contraction_velocity: Option<S<f64>>,
    pub(crate) activation_time_constant: Option<S<f64>>,
    pub(crate) deactivation_time_constant: Option<S<f64>>,
    pub(crate) minimum_activation: Option<S<f64>>,
    pub(crate) tendon_strain_at_max_force: Option<S<f64>>,
    pub(crate) passive_strain_at_max_force: Option<S<f64>>,
    pub(crate) passive_shape: Option<S<f64>>,
    pub(crate) active_shape: Option<S<f64>>,
    pub(crate) force_velocity_af: Option<S<f64>>,
    pub(crate) force_velocity_flen: Option<S<f64>>,
    pub(crate) force_velocity_extrapolation: Option<S<f64>>,
    pub(crate) fiber_damping: Option<S<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MuscleFile {
    pub(crate) name: S<String>,
    pub(crate) max_isometric_force: S<f64>,
    pub(crate) optimal_fiber_length: S<f64>,
    pub(crate) tendon_slack_length: S<f64>,
    #[serde(default)]
    pub(crate) pennation_angle: Option<S<f64>>,
    #[serde(flatten)]
    pub(crate) params: MuscleParamsFile,
    pub(crate) path: Vec<PathPointFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PathPointFile {
    pub(crate) body: S<String>,
    /// Fixed and conditional points: [x, y] or [x, y, z].
    #[serde(default)]
    pub(crate) pos: Option<Vec<f64>>,
    /// Moving points: constant out-of-plane offset.
    #[serde(default)]
    pub(crate) z: Option<f64>,
    /// Conditional points: active while `coordinate` is inside `range`.
    /// Moving points: the coordinate the splines `x`, `y` depend on.
    #[serde(default)]
    pub(crate) coordinate: Option<S<String>>,
    #[serde(default)]
    pub(crate) range: Option<[f64; 2]>,
    #[serde(default)]
    pub(crate) x: Option<SplineFile>,
    #[serde(default)]
    pub(crate) y: Option<SplineFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ContactFile {
    #[serde(default)]
    pub(crate) ground_height: f64,
    #[serde(default)]
    pub(crate) material: Option<MaterialFile>,
    #[serde(default)]
    pub(crate) spheres: Vec<SphereFile>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct MaterialFile {
    /// k in F = k d^1.5 (1 + 1.5 c v), N/m^1.5, per sphere.
    pub(crate) stiffness: Option<S<f64>>,
    /// Alternatively an effective modulus E (Pa): k = 4/3 sqrt(R) E.
    pub(crate) modulus: Option<S<f64>>,
    pub(crate) dissipation: S<f64>,
    pub(crate) static_friction: S<f64>,
    pub(crate) dynamic_friction: S<f64>,
    #[serde(default)]
    pub(crate) viscous_friction: f64,
    pub(crate) transition_velocity: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SphereFile {
    pub(crate) name: S<String>,
    pub(crate) body: S<String>,
    pub(crate) pos: [f64; 2],
    pub(crate) radius: S<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct LigamentFile {
    pub(crate) coordinate: S<String>,
    pub(crate) range: S<[f64; 2]>,
    pub(crate) stiffness: S<f64>,
    #[serde(default)]
    pub(crate) damping: f64,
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
pub(crate) struct PointFile {
    pub(crate) body: S<String>,
    pub(crate) pos: [f64; 2],
}
