//! The controller block of a scenario file, as written. Names and defaults follow SCONE's
//! GaitStateController, MuscleReflex and DofReflex so SCONE users can read it directly.

use indexmap::IndexMap;
use crate::param::ParamValue;
use serde::Deserialize;
use serde_saphyr::Spanned;

pub(crate) type Value = Spanned<ParamValue>;

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct GaitStateSpec {
    /// Read the controller from another file (relative to this one); no other keys then.
    pub(crate) include: Option<Spanned<String>>,
    /// One parameter set for both legs (default true).
    pub(crate) symmetric: Option<bool>,
    /// std of `~mean<min,max>` declarations is max(auto_std_factor |mean|, 0.01); default 0.1.
    pub(crate) auto_std_factor: Option<f64>,
    /// Lower clamp of the summed excitation; default 0.01.
    pub(crate) minimum_excitation: Option<f64>,
    /// Delay of the leg-load sensor used by the state machine (s); default 0.
    pub(crate) leg_load_sensor_delay: Option<f64>,
    /// Body whose centre of mass is the foot position; default `calcn`;
    /// `upper_body_grandchild`: the upper body's first child's first child (SCONE's OpenSim 3 legs).
    pub(crate) foot_body: Option<Spanned<String>>,
    /// Upper-leg body; its parent is the reference (pelvis); default `femur`.
    pub(crate) upper_body: Option<Spanned<String>>,
    /// Shared values referenced as `$name` from any law (fixed or free).
    #[serde(default)]
    pub(crate) parameters: IndexMap<Spanned<String>, Value>,
    /// LandingPreparation/Swing -> EarlyStance when leg load exceeds this (body weights).
    pub(crate) stance_load_threshold: Option<Value>,
    /// PreSwing -> Swing when leg load drops to this; default = stance_load_threshold.
    pub(crate) swing_load_threshold: Option<Value>,
    /// EarlyStance -> MidStance when foot minus pelvis x drops below this x leg length.
    pub(crate) late_stance_threshold: Option<Value>,
    /// MidStance -> PreSwing when foot minus pelvis x drops below this x leg length (default -1: off).
    pub(crate) liftoff_threshold: Option<Value>,
    /// Swing -> LandingPreparation when foot minus pelvis x exceeds this x leg length.
    pub(crate) landing_threshold: Option<Value>,
    /// Clipping defaults for every law (SCONE's: L, F and P may go negative, V may not).
    pub(crate) reflex_defaults: Option<ClipSpec>,
    #[serde(default)]
    pub(crate) conditional: Vec<ConditionalSpec>,
}

#[allow(non_snake_case)]
#[derive(Debug, Deserialize, Default, Clone, Copy)]
#[serde(deny_unknown_fields)]
pub(crate) struct ClipSpec {
    pub allow_neg_L: Option<bool>,
    pub(crate) allow_neg_V: Option<bool>,
    pub(crate) allow_neg_F: Option<bool>,
    pub(crate) allow_neg_P: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ConditionalSpec {
    /// Space-separated states in which these laws act (SCONE or Ong names).
    pub(crate) states: Spanned<String>,
    /// Per-leg parameters for these laws when false; default the controller's `symmetric`
    /// (SCONE's child controllers inherit it unless they set their own).
    pub(crate) symmetric: Option<bool>,
    pub(crate) reflexes: Vec<ReflexSpec>,
}

/// A muscle reflex (source is a muscle, default the target) or a DOF reflex (source is a
/// coordinate): u = C0 + KL[L - L0] + KV[V - V0] + KF[F - F0] for muscles,
/// u = C0 + [KP (P0 - q)] + [KV (V0 - q')] for coordinates; [] clips at zero unless
/// the matching allow_neg_* is true.
#[allow(non_snake_case)]
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ReflexSpec {
    pub(crate) target: Spanned<String>,
    pub(crate) source: Option<Spanned<String>>,
    pub(crate) delay: Option<Value>,
    #[serde(rename = "C0")]
    pub(crate) c0: Option<Value>,
    #[serde(rename = "KL")]
    pub(crate) kl: Option<Value>,
    #[serde(rename = "L0")]
    pub(crate) l0: Option<Value>,
    #[serde(rename = "KV")]
    pub(crate) kv: Option<Value>,
    #[serde(rename = "V0")]
    pub(crate) v0: Option<Value>,
    #[serde(rename = "KF")]
    pub(crate) kf: Option<Value>,
    #[serde(rename = "F0")]
    pub(crate) f0: Option<Value>,
    #[serde(rename = "KP")]
    pub(crate) kp: Option<Value>,
    #[serde(rename = "P0")]
    pub(crate) p0: Option<Value>,
    pub allow_neg_L: Option<bool>,
    pub(crate) allow_neg_V: Option<bool>,
    pub(crate) allow_neg_F: Option<bool>,
    pub(crate) allow_neg_P: Option<bool>,
    /// Clamp of this reflex's own output (SCONE); default unbounded.
    pub(crate) min_control_value: Option<Value>,
    pub(crate) max_control_value: Option<Value>,
}
