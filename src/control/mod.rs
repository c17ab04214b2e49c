//! Reflex gait controller (SCONE's GaitStateController family): a five-state machine per
//! leg selects which reflex laws act; the laws read delayed sensors (fiber length,
//! velocity, force; coordinate position and velocity) and their outputs are summed per
//! muscle and clamped.
//!
//! Three layers, as everywhere in gaitsim:
//! - `GaitController`: compiled from the scenario once, immutable, shared; numbers are
//!   `ParamRef`s into the free-parameter vector (`compile.rs`).
//! - `ControllerParams`: the laws with numbers resolved for one parameter vector (`laws.rs`).
//! - `ControllerState`: per-rollout sensor histories (ring buffers) and leg states,
//!   preallocated (`sensors.rs`); `update` does not allocate.
//!
//! The leg state machine is `state_machine.rs`; the scenario block's format is `format.rs`.

mod compile;
pub(crate) mod format;
mod laws;
mod sensors;
mod state_machine;

pub use sensors::{sample, ControllerState};
pub use state_machine::{next_states, update_leg_states};

use crate::engine::State;
use crate::model::Model;
use crate::param::ParamRef;

/// Gait states in SCONE's bit order (the `S01011` masks of parameter names).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaitState {
    /// Loaded after foot strike (SCONE's EarlyStance, Ong et al.'s ES).
    EarlyStance = 0,
    /// Still loaded, foot behind the pelvis past `late_stance` (SCONE's LateStance, MS).
    MidStance = 1,
    /// Unloading after the other leg has landed in front (SCONE's Liftoff, PS).
    PreSwing = 2,
    /// Foot off the ground (SCONE's Swing, S).
    Swing = 3,
    /// Swinging foot ahead of the pelvis past `landing`, before contact (SCONE's Landing, LP).
    LandingPreparation = 4,
}


/// What a sensor channel measures. Muscle quantities are normalised as in SCONE: fiber
/// length by l_opt, fiber velocity by l_opt (1/s), tendon force by F_max.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Channel {
    FiberLength(usize),
    FiberVelocity(usize),
    Force(usize),
    CoordinatePosition(usize),
    CoordinateVelocity(usize),
    LegLoad(usize),
}

/// Transition thresholds of one leg's state machine (SCONE's GaitStateController `*_threshold`
/// keys): `ParamRef`s as compiled, `f64` once resolved for a parameter vector.
#[derive(Debug, Clone, Copy)]
pub struct Thresholds<T> {
    /// Leg load (body weights) above which Swing or LandingPreparation becomes EarlyStance
    /// (stance_load_threshold; default 0.1).
    pub stance_load: T,
    /// Leg load (body weights) at or below which PreSwing becomes Swing (swing_load_threshold;
    /// default the stance threshold).
    pub swing_load: T,
    /// EarlyStance -> MidStance when foot minus pelvis x falls below this x leg length
    /// (late_stance_threshold; default 0).
    pub late_stance: T,
    /// MidStance -> PreSwing when foot minus pelvis x falls below this x leg length
    /// (liftoff_threshold; default -1, which never triggers).
    pub liftoff: T,
    /// Swing -> LandingPreparation when foot minus pelvis x exceeds this x leg length
    /// (landing_threshold; default 0).
    pub landing: T,
}

/// One leg as the controller sees it: the bodies its state machine reads, its length and its
/// thresholds (SCONE's Leg, named `leg1_r` and `leg0_l`).
#[derive(Debug, Clone)]
pub struct Leg {
    /// Index into `State::grf` (0 right, 1 left).
    pub(crate) side: usize,
    pub(crate) foot_body: usize,
    pub(crate) base_body: usize,
    /// SCONE's leg length: summed distances between body origins from foot to upper leg,
    /// at the model's default pose; position thresholds are in units of it.
    pub length: f64,
    pub(crate) thresholds: Thresholds<ParamRef>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum TermKind {
    /// gain * [sensor - offset]
    Muscle,
    /// [gain * (offset - sensor)]
    Dof,
}

#[derive(Debug, Clone)]
pub(crate) struct Term<T> {
    pub(crate) channel: usize,
    pub(crate) gain: T,
    pub(crate) offset: T,
    pub(crate) allow_negative: bool,
    pub(crate) kind: TermKind,
}

#[derive(Debug, Clone)]
pub(crate) struct Law<T> {
    pub(crate) leg: usize,
    /// Bit `s` set: active in GaitState `s`.
    pub(crate) mask: u8,
    pub(crate) target: usize,
    pub(crate) delay: T,
    pub(crate) constant: T,
    pub(crate) terms: Vec<Term<T>>,
    /// Clamp of this law's own output before it is added to the muscle (SCONE's
    /// min_control_value / max_control_value; default unbounded).
    pub(crate) min_output: T,
    pub(crate) max_output: T,
}

/// The compiled controller, shared by all rollouts of a scenario.
#[derive(Debug, Clone)]
pub struct GaitController {
    /// The two legs, right (0) then left (1).
    pub legs: Vec<Leg>,
    pub(crate) laws: Vec<Law<ParamRef>>,
    pub(crate) channels: Vec<Channel>,
    /// Floor of every summed excitation (controller key `minimum_excitation`; default 0.01).
    pub minimum_excitation: f64,
    pub(crate) leg_load_delay: f64,
    /// Upper bound of every delay (s), sizing the sensor histories.
    pub(crate) max_delay: f64,
    /// Every parameter shared by the legs (no `symmetric: false` on the controller or a
    /// conditional entry).
    pub symmetric: bool,
    /// Muscles of the model (the length of the excitation sums).
    pub(crate) muscles: usize,
}

/// `foot_body` value for SCONE's OpenSim 3 legs (Model_Simbody::CreateLegs): the first
/// child of the first child of the upper leg body, e.g. the talus under femur -> tibia.
pub(crate) const GRANDCHILD_FOOT: &str = "upper_body_grandchild";

/// Excitation floor (OpenSim 3.3 clamps excitations to [0.01, 1]; docs/controller.md).
pub(crate) const MINIMUM_EXCITATION: f64 = 0.01;
/// Leg load (fraction of body weight) above which a leg is in stance, when the controller
/// does not declare `stance_load_threshold` (Ong et al.'s declares a free one per leg).
pub(crate) const STANCE_LOAD_THRESHOLD: f64 = 0.1;

/// Longest neural delay (s): human reflex delays are 5 to 40 ms (Ong 2019's controller);
/// the sensor histories are sized by the longest, so a typo must not size them.
pub(crate) const MAX_DELAY: f64 = 1.0;

/// Numbers of one controller instance (one candidate of the optimizer).
#[derive(Debug, Clone)]
pub struct ControllerParams {
    pub(crate) thresholds: Vec<Thresholds<f64>>,
    pub(crate) laws: Vec<Law<f64>>,
    /// Indices of the laws active in each pair of leg states (`state_pair`), but for the
    /// feed-forward laws folded into `start`.
    pub(super) active: Vec<Vec<u32>>,
    /// Per pair of leg states, each muscle's sum of its folded feed-forward laws.
    pub(super) start: Vec<f64>,
}

/// One controller update at the current state (forces of `st` already evaluated):
/// sample sensors, advance the leg state machines, set `st.excitation`.
pub fn update(model: &Model, c: &GaitController, p: &ControllerParams, cs: &mut ControllerState, st: &mut State) {
    // after SCONE's initialisation the first control step reads the t = 0 frame again
    if !std::mem::take(&mut cs.reuse_latest) {
        sample(model, c, cs, st);
    }
    laws::update_from_history(model, c, p, cs, st);
}
