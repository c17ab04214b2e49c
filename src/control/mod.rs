//! Reflex gait controller (SCONE's GaitStateController family): a five-state machine per
//! leg selects which reflex laws act; the laws read delayed sensors (fiber length,
//! velocity, force; coordinate position and velocity) and their outputs are summed per
//! muscle and clamped.
//!
//! Three layers, as everywhere in gaitsim:
//! - `GaitController`: compiled from the scenario once, immutable, shared; numbers are
//!   `ParamRef`s into the free-parameter vector.
//! - `ControllerParams`: the laws with numbers resolved for one parameter vector.
//! - `ControllerState`: per-rollout sensor histories (ring buffers) and leg states,
//!   preallocated; `update` does not allocate.

pub mod format;

use crate::engine::{body_point, State};
use crate::error::InputError;
use crate::model::Model;
use crate::param::{parse_decl, ParamRef, ParamSet, ParamValue};
use format::{ClipSpec, GaitStateSpec, ReflexSpec, Value};
use nalgebra::Vector2;
use std::collections::HashMap;

/// Gait states in SCONE's bit order (the `S01011` masks of parameter names).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GaitState {
    EarlyStance = 0,
    MidStance = 1,
    PreSwing = 2,
    Swing = 3,
    LandingPreparation = 4,
}

impl GaitState {
    pub const ALL: [GaitState; 5] =
        [GaitState::EarlyStance, GaitState::MidStance, GaitState::PreSwing, GaitState::Swing, GaitState::LandingPreparation];

    /// Accepts SCONE's names, Ong et al.'s abbreviations and gaitsim's names.
    pub fn parse(s: &str) -> Option<GaitState> {
        Some(match s {
            "EarlyStance" | "ES" | "early_stance" => GaitState::EarlyStance,
            "LateStance" | "MS" | "mid_stance" => GaitState::MidStance,
            "Liftoff" | "LiftOff" | "PS" | "pre_swing" => GaitState::PreSwing,
            "Swing" | "S" | "swing" => GaitState::Swing,
            "Landing" | "LP" | "landing_preparation" => GaitState::LandingPreparation,
            _ => return None,
        })
    }
    pub fn abbreviation(self) -> &'static str {
        ["ES", "MS", "PS", "S", "LP"][self as usize]
    }
}

/// What a sensor channel measures. Muscle quantities are normalised as in SCONE: fiber
/// length by l_opt, fiber velocity by l_opt (1/s), tendon force by F_max.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Channel {
    FiberLength(usize),
    FiberVelocity(usize),
    Force(usize),
    CoordinatePosition(usize),
    CoordinateVelocity(usize),
    LegLoad(usize),
}

impl Channel {
    #[inline]
    fn read(&self, model: &Model, st: &State) -> f64 {
        match *self {
            Channel::FiberLength(m) => st.fiber_length[m] * model.muscles[m].inv_optimal_fiber_length,
            Channel::FiberVelocity(m) => st.fiber[m].fiber_velocity * model.muscles[m].inv_optimal_fiber_length,
            Channel::Force(m) => st.fiber[m].tendon_force * model.muscles[m].inv_max_isometric_force,
            Channel::CoordinatePosition(c) => st.q[c],
            Channel::CoordinateVelocity(c) => st.u[c],
            Channel::LegLoad(leg) => st.grf[leg].norm() / (model.total_mass * model.gravity.norm()),
        }
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Thresholds<T> {
    pub stance_load: T,
    pub swing_load: T,
    pub late_stance: T,
    pub liftoff: T,
    pub landing: T,
}

#[derive(Debug, Clone)]
pub struct Leg {
    /// Index into `State::grf` (0 right, 1 left).
    pub side: usize,
    pub(crate) foot_body: usize,
    pub(crate) base_body: usize,
    /// SCONE's leg length: summed distances between body origins from foot to upper leg,
    /// at the model's default pose; position thresholds are in units of it.
    pub length: f64,
    pub(crate) thresholds: Thresholds<ParamRef>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TermKind {
    /// gain * [sensor - offset]
    Muscle,
    /// [gain * (offset - sensor)]
    Dof,
}

#[derive(Debug, Clone)]
pub struct Term<T> {
    pub(crate) channel: usize,
    pub(crate) gain: T,
    pub offset: T,
    pub(crate) allow_negative: bool,
    pub kind: TermKind,
}

#[derive(Debug, Clone)]
pub struct Law<T> {
    pub leg: usize,
    /// Bit `s` set: active in GaitState `s`.
    pub(crate) mask: u8,
    pub target: usize,
    pub delay: T,
    pub constant: T,
    pub terms: Vec<Term<T>>,
    /// Clamp of this law's own output before it is added to the muscle (SCONE's
    /// min_control_value / max_control_value; default unbounded).
    pub(crate) min_output: T,
    pub(crate) max_output: T,
}

impl Law<f64> {
    /// The law's output `u` held to its range as SCONE's xo::clamped holds it: below the
    /// lower bound it is the lower bound, else above the upper the upper. Free bounds sampled
    /// the wrong way round thus give a value instead of f64::clamp's panic; for ordered
    /// bounds the two agree bit for bit.
    #[inline]
    fn output(&self, u: f64) -> f64 {
        if u < self.min_output {
            self.min_output
        } else if u > self.max_output {
            self.max_output
        } else {
            u
        }
    }
}

/// The compiled controller, shared by all rollouts of a scenario.
#[derive(Debug, Clone)]
pub struct GaitController {
    pub legs: Vec<Leg>,
    pub laws: Vec<Law<ParamRef>>,
    pub(crate) channels: Vec<Channel>,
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

struct Ctx<'a> {
    model: &'a Model,
    file: &'a str,
    set: &'a mut ParamSet,
    auto_std: f64,
    shared: HashMap<String, ParamRef>,
}

impl Ctx<'_> {
    fn value(&mut self, name: &str, field: &str, v: &Value) -> Result<ParamRef, InputError> {
        let line = Some(v.referenced.line());
        match &v.value {
            ParamValue::Number(x) => {
                if !x.is_finite() {
                    return Err(InputError::new(self.file, line, field, "must be finite"));
                }
                Ok(ParamRef::Fixed(*x))
            }
            ParamValue::Text(t) if t.starts_with('$') => self.shared.get(&t[1..]).copied().ok_or_else(|| {
                InputError::new(self.file, line, field, format!("`{t}` is not declared under `parameters:`"))
            }),
            ParamValue::Text(t) => {
                let d = parse_decl(t, self.auto_std).map_err(|e| InputError::new(self.file, line, field, e))?;
                Ok(self.set.declare(name, d))
            }
        }
    }

    /// `value`, and a free parameter it declares also known by its name in the other
    /// controller form (`other`, its symmetric name when `per_leg`, else a per-leg name).
    fn value_also(&mut self, name: &str, other: &str, per_leg: bool, field: &str, v: &Value) -> Result<ParamRef, InputError> {
        let r = self.value(name, field, v)?;
        if matches!(&v.value, ParamValue::Text(t) if !t.starts_with('$')) {
            self.set.add_alias(other, r, per_leg);
        }
        Ok(r)
    }
}

fn side_suffix(side: usize) -> &'static str {
    if side == 0 { "_r" } else { "_l" }
}

/// `foot_body` value for SCONE's OpenSim 3 legs (Model_Simbody::CreateLegs): the first
/// child of the first child of the upper leg body, e.g. the talus under femur -> tibia.
pub const GRANDCHILD_FOOT: &str = "upper_body_grandchild";

/// Leg length after SCONE's Leg::MeasureLength, at the default pose.
fn scone_leg_length(model: &Model, foot: usize, upper: usize) -> f64 {
    let mut st = State::new(model);
    crate::engine::kinematics(model, &mut st);
    let origin = |b: usize| body_point(model, &st, b, Vector2::zeros());
    let mut d = 0.0;
    let mut b = foot;
    while b != upper {
        match model.bodies[b].parent {
            Some(p) => {
                d += (origin(b) - origin(p)).norm();
                b = p;
            }
            None => break,
        }
    }
    d
}

impl GaitController {
    /// Compile a controller block given as YAML text (`file` names it in errors).
    pub fn from_yaml(model: &Model, file: &str, text: &str, set: &mut ParamSet) -> Result<GaitController, InputError> {
        let spec: GaitStateSpec = serde_saphyr::from_str(text).map_err(|e| crate::error::yaml_error(file, text, &e))?;
        if spec.include.is_some() {
            return Err(InputError::new(file, spec.include.as_ref().map(|s| s.referenced.line()), "include", "include is resolved by scenario files only"));
        }
        GaitController::compile(model, file, &spec, set)
    }

    /// Compile a controller block; free parameters are appended to `set` in file order.
    pub fn compile(model: &Model, file: &str, spec: &GaitStateSpec, set: &mut ParamSet) -> Result<GaitController, InputError> {
        let symmetric = spec.symmetric.unwrap_or(true);
        let mut ctx = Ctx { model, file, set, auto_std: spec.auto_std_factor.unwrap_or(crate::param::DEFAULT_AUTO_STD_FACTOR), shared: HashMap::new() };
        if !(ctx.auto_std > 0.0) {
            return Err(InputError::new(file, None, "auto_std_factor", "must be positive"));
        }
        let minimum_excitation = spec.minimum_excitation.unwrap_or(MINIMUM_EXCITATION);
        if !(0.0..1.0).contains(&minimum_excitation) {
            return Err(InputError::new(file, None, "minimum_excitation", "must be within [0, 1)"));
        }
        let leg_load_delay = spec.leg_load_sensor_delay.unwrap_or(0.0);
        if !(0.0..=MAX_DELAY).contains(&leg_load_delay) {
            return Err(InputError::new(file, None, "leg_load_sensor_delay", format!("must be within [0, {MAX_DELAY}] s")));
        }
        for (k, v) in &spec.parameters.0 {
            let r = ctx.value(&k.value, &format!("parameters.{}", k.value), v)?;
            ctx.shared.insert(k.value.clone(), r);
        }
        let legs = compile_legs(&mut ctx, spec, symmetric)?;

        let clip = spec.reflex_defaults.unwrap_or_default();
        let mut channels: Vec<Channel> = (0..2).map(Channel::LegLoad).collect();
        let mut laws = Vec::new();
        let mut max_delay = leg_load_delay;
        let mut all_symmetric = symmetric;
        for (ci, cc) in spec.conditional.iter().enumerate() {
            let (mask, mask_name) = state_mask(file, ci, cc)?;
            let symmetric = cc.symmetric.unwrap_or(symmetric);
            all_symmetric &= symmetric;
            for (ri, r) in cc.reflexes.iter().enumerate() {
                for leg in 0..2 {
                    // `*`: every muscle of the leg (SCONE's FeedForwardController), in model order
                    let targets: Vec<String> = if r.target.value == "*" {
                        leg_muscles(model, leg)
                    } else {
                        vec![r.target.value.clone()]
                    };
                    for target in &targets {
                        let law = compile_law(&mut ctx, &mut channels, r, target, &clip, leg, symmetric, &mask_name, mask,
                            &format!("conditional[{ci}].reflexes[{ri}]"))?;
                        let upper = law.delay.upper(ctx.set);
                        if !(upper <= MAX_DELAY) {
                            return Err(InputError::new(file, r.delay.as_ref().map(|v| v.referenced.line()),
                                format!("conditional[{ci}].reflexes[{ri}].delay"), format!("may reach {upper} s; it must stay within [0, {MAX_DELAY}] s")));
                        }
                        max_delay = max_delay.max(upper);
                        laws.push(law);
                    }
                }
            }
        }
        Ok(GaitController { legs, laws, channels, minimum_excitation, leg_load_delay, max_delay, symmetric: all_symmetric,
            muscles: model.muscles.len() })
    }

    /// Resolve every number for one parameter vector.
    pub fn params(&self, x: &[f64]) -> ControllerParams {
        let r = |p: &ParamRef| p.get(x);
        let laws: Vec<Law<f64>> = self.laws.iter().map(|l| Law {
            leg: l.leg, mask: l.mask, target: l.target, delay: r(&l.delay).max(0.0), constant: r(&l.constant),
            min_output: r(&l.min_output), max_output: r(&l.max_output),
            terms: l.terms.iter().map(|t| Term { channel: t.channel, gain: r(&t.gain), offset: r(&t.offset),
                allow_negative: t.allow_negative, kind: t.kind }).collect(),
        }).collect();
        let (active, start) = active_laws(&laws, self.muscles);
        ControllerParams {
            active,
            start,
            thresholds: self.legs.iter().map(|l| {
                let t = &l.thresholds;
                Thresholds { stance_load: r(&t.stance_load), swing_load: r(&t.swing_load), late_stance: r(&t.late_stance),
                    liftoff: r(&t.liftoff), landing: r(&t.landing) }
            }).collect(),
            laws,
        }
    }
}

/// Index of a pair of leg states in `ControllerParams::active` (None, before the first
/// update, counts as a sixth state).
fn state_pair(legs: [Option<GaitState>; 2]) -> usize {
    let code = |s: Option<GaitState>| s.map_or(5, |s| s as usize);
    code(legs[0]) * 6 + code(legs[1])
}

/// For every pair of leg states: the sums the muscles start from, and the active laws that
/// are not folded into them, in law order. A feed-forward law is folded when no feedback law
/// on its muscle comes before it, so each muscle's sum is formed in the same order as by
/// adding every active law in turn (bit for bit).
fn active_laws(laws: &[Law<f64>], muscles: usize) -> (Vec<Vec<u32>>, Vec<f64>) {
    let mut active = vec![Vec::new(); 36];
    let mut start = vec![0.0; 36 * muscles];
    let mut fed_back = vec![false; muscles];
    for (pair, list) in active.iter_mut().enumerate() {
        let states = [pair / 6, pair % 6];
        let base = &mut start[pair * muscles..(pair + 1) * muscles];
        fed_back.iter_mut().for_each(|f| *f = false);
        for (li, law) in laws.iter().enumerate() {
            let s = states[law.leg];
            if s < 5 && law.mask & (1 << s) != 0 {
                if law.terms.is_empty() && !fed_back[law.target] {
                    base[law.target] += law.output(law.constant);
                } else {
                    fed_back[law.target] = true;
                    list.push(li as u32);
                }
            }
        }
    }
    (active, start)
}

/// Names without side of the muscles of one leg, in model order.
fn leg_muscles(model: &Model, leg: usize) -> Vec<String> {
    let sfx = side_suffix(leg);
    model.muscles.iter().filter_map(|m| m.name.strip_suffix(sfx).map(str::to_string)).collect()
}

/// Excitation floor (OpenSim 3.3 clamps excitations to [0.01, 1]; docs/controller.md).
pub const MINIMUM_EXCITATION: f64 = 0.01;
/// Leg load (fraction of body weight) above which a leg is in stance, when the controller
/// does not declare `stance_load_threshold` (Ong et al.'s declares a free one per leg).
pub const STANCE_LOAD_THRESHOLD: f64 = 0.1;

/// Longest neural delay (s): human reflex delays are 5 to 40 ms (Ong 2019's controller);
/// the sensor histories are sized by the longest, so a typo must not size them.
pub const MAX_DELAY: f64 = 1.0;

/// Where a law's parameters are declared: their name prefix (SCONE's `S<states>.<target>-<source>`)
/// and the scenario field they are written under.
struct LawNames<'a> {
    base: String,
    /// The prefix in the other controller form (per-leg when `base` is symmetric).
    other: String,
    per_leg: bool,
    field: &'a str,
}

impl LawNames<'_> {
    /// The parameter `key` of the law, or `default` when the law does not give it.
    fn value(&self, ctx: &mut Ctx, key: &str, v: &Option<Value>, default: f64) -> Result<ParamRef, InputError> {
        match v {
            Some(v) => ctx.value_also(&format!("{}.{key}", self.base), &format!("{}.{key}", self.other), self.per_leg,
                &format!("{}.{key}", self.field), v),
            None => Ok(ParamRef::Fixed(default)),
        }
    }
}

/// Index of sensor channel `c`, added if new (laws share channels).
fn channel_index(channels: &mut Vec<Channel>, c: Channel) -> usize {
    match channels.iter().position(|x| *x == c) {
        Some(i) => i,
        None => {
            channels.push(c);
            channels.len() - 1
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn compile_law(ctx: &mut Ctx, channels: &mut Vec<Channel>, r: &ReflexSpec, tname: &str, clip: &ClipSpec, leg: usize,
    symmetric: bool, mask_name: &str, mask: u8, field: &str) -> Result<Law<ParamRef>, InputError> {
    let model = ctx.model;
    let file = ctx.file;
    let sfx = side_suffix(leg);
    let osfx = side_suffix(1 - leg);
    let tline = Some(r.target.referenced.line());
    let target_name = format!("{tname}{sfx}");
    let target = model.muscle_index(&target_name).ok_or_else(|| InputError::new(file, tline, format!("{field}.target"),
        format!("model {} has no muscle `{target_name}` (give the name without _r/_l)", model.name)))?;
    // SCONE: a source ending in `_o` is on the opposite leg.
    let (src_base, src_sfx) = match &r.source {
        Some(s) => match s.value.strip_suffix("_o") {
            Some(b) => (b.to_string(), osfx),
            None => (s.value.clone(), sfx),
        },
        None => (tname.to_string(), sfx),
    };
    let sline = r.source.as_ref().map(|s| s.referenced.line()).or(tline);
    let src_muscle = model.muscle_index(&format!("{src_base}{src_sfx}"));
    let src_coord = model.coordinate_index(&format!("{src_base}{src_sfx}")).or_else(|| model.coordinate_index(&src_base));
    // SCONE's names (Reflex::GetParName, Location::GetParName): without sides when
    // symmetric, else every name with its side, a coordinate's included
    let name = |per_leg: bool| {
        let src = match &r.source {
            Some(s) if s.value != tname => format!("-{}", if per_leg { format!("{src_base}{src_sfx}") } else { s.value.clone() }),
            _ => String::new(),
        };
        format!("S{mask_name}.{tname}{}{src}", if per_leg { sfx } else { "" })
    };
    let names = LawNames { base: name(!symmetric), other: name(symmetric), per_leg: !symmetric, field };
    let delay = names.value(ctx, "delay", &r.delay, 0.0)?;
    let constant = names.value(ctx, "C0", &r.c0, 0.0)?;
    let terms = match (src_muscle, src_coord) {
        (Some(mi), _) => muscle_terms(ctx, channels, r, clip, &names, mi, &src_base)?,
        (None, Some(ci)) => coordinate_terms(ctx, channels, r, clip, &names, ci, &src_base)?,
        (None, None) => return Err(InputError::new(file, sline, format!("{field}.source"),
            format!("`{src_base}` is neither a muscle nor a coordinate of model {}", model.name))),
    };
    if let ParamRef::Fixed(d) = delay
        && !(0.0..=MAX_DELAY).contains(&d) {
            return Err(InputError::new(file, r.delay.as_ref().map(|v| v.referenced.line()), format!("{field}.delay"),
                format!("must be within [0, {MAX_DELAY}] s")));
        }
    let min_output = names.value(ctx, "min_control_value", &r.min_control_value, f64::NEG_INFINITY)?;
    let max_output = names.value(ctx, "max_control_value", &r.max_control_value, f64::INFINITY)?;
    if let (ParamRef::Fixed(lo), ParamRef::Fixed(hi)) = (min_output, max_output)
        && lo > hi {
            return Err(InputError::new(file, r.max_control_value.as_ref().map(|v| v.referenced.line()), format!("{field}.max_control_value"),
                format!("{hi} is below min_control_value {lo}")));
        }
    Ok(Law { leg, mask, target, delay, constant, terms, min_output, max_output })
}

/// Length, velocity and force feedback from muscle `mi` (SCONE's MuscleReflex).
fn muscle_terms(ctx: &mut Ctx, channels: &mut Vec<Channel>, r: &ReflexSpec, clip: &ClipSpec, names: &LawNames, mi: usize,
    src_base: &str) -> Result<Vec<Term<ParamRef>>, InputError> {
    let (file, field) = (ctx.file, names.field);
    for (key, what) in [("KP", &r.kp), ("P0", &r.p0)] {
        if let Some(v) = what {
            return Err(InputError::new(file, Some(v.referenced.line()), format!("{field}.{key}"),
                format!("`{key}` belongs to coordinate reflexes; source `{src_base}` is a muscle")));
        }
    }
    let specs = [
        ("KL", &r.kl, "L0", &r.l0, 1.0, Channel::FiberLength(mi), r.allow_neg_L.or(clip.allow_neg_L).unwrap_or(true)),
        ("KV", &r.kv, "V0", &r.v0, 0.0, Channel::FiberVelocity(mi), r.allow_neg_V.or(clip.allow_neg_V).unwrap_or(false)),
        ("KF", &r.kf, "F0", &r.f0, 0.0, Channel::Force(mi), r.allow_neg_F.or(clip.allow_neg_F).unwrap_or(true)),
    ];
    let mut terms = Vec::new();
    for (gk, g, ok, o, odef, ch, neg) in specs {
        let gain = names.value(ctx, gk, g, 0.0)?;
        if gain == ParamRef::Fixed(0.0) {
            if let Some(v) = o {
                return Err(InputError::new(file, Some(v.referenced.line()), format!("{field}.{ok}"), format!("`{ok}` without `{gk}`")));
            }
            continue;
        }
        let offset = names.value(ctx, ok, o, odef)?;
        terms.push(Term { channel: channel_index(channels, ch), gain, offset, allow_negative: neg, kind: TermKind::Muscle });
    }
    Ok(terms)
}

/// Position and velocity feedback from coordinate `ci` (SCONE's DofReflex).
fn coordinate_terms(ctx: &mut Ctx, channels: &mut Vec<Channel>, r: &ReflexSpec, clip: &ClipSpec, names: &LawNames, ci: usize,
    src_base: &str) -> Result<Vec<Term<ParamRef>>, InputError> {
    let (file, field) = (ctx.file, names.field);
    for (key, what) in [("KL", &r.kl), ("L0", &r.l0), ("KF", &r.kf), ("F0", &r.f0)] {
        if let Some(v) = what {
            return Err(InputError::new(file, Some(v.referenced.line()), format!("{field}.{key}"),
                format!("`{key}` belongs to muscle reflexes; source `{src_base}` is a coordinate")));
        }
    }
    let specs = [
        ("KP", &r.kp, "P0", &r.p0, Channel::CoordinatePosition(ci), r.allow_neg_P.or(clip.allow_neg_P).unwrap_or(true)),
        ("KV", &r.kv, "V0", &r.v0, Channel::CoordinateVelocity(ci), r.allow_neg_V.unwrap_or(true)),
    ];
    let mut terms = Vec::new();
    for (gk, g, ok, o, ch, neg) in specs {
        let gain = names.value(ctx, gk, g, 0.0)?;
        let offset = names.value(ctx, ok, o, 0.0)?;
        if gain != ParamRef::Fixed(0.0) {
            terms.push(Term { channel: channel_index(channels, ch), gain, offset, allow_negative: neg, kind: TermKind::Dof });
        }
    }
    Ok(terms)
}

/// Numbers of one controller instance (one candidate of the optimizer).
#[derive(Debug, Clone)]
pub struct ControllerParams {
    pub(crate) thresholds: Vec<Thresholds<f64>>,
    pub laws: Vec<Law<f64>>,
    /// Indices of the laws active in each pair of leg states (`state_pair`), but for the
    /// feed-forward laws folded into `start`.
    active: Vec<Vec<u32>>,
    /// Per pair of leg states, each muscle's sum of its folded feed-forward laws.
    start: Vec<f64>,
}

/// Per-rollout controller memory: sensor histories and leg states.
#[derive(Debug, Clone)]
pub struct ControllerState {
    /// Current state per leg; None until the first update.
    pub leg_state: [Option<GaitState>; 2],
    pub(crate) leg_load: [f64; 2],
    /// Foot centre of mass minus reference body centre of mass, x (m).
    pub(crate) sagittal_pos: [f64; 2],
    /// Number of entries into EarlyStance after the initial state (foot strikes) per leg.
    pub strikes: [u32; 2],
    history: Vec<f64>,
    capacity: usize,
    samples: u64,
    /// Ring slot of the latest sample (`samples - 1` modulo `capacity`), kept so that no
    /// lookup needs an integer division.
    latest_slot: usize,
    sample_dt: f64,
    sum: Vec<f64>,
    /// The next update reuses the latest sample instead of taking one (`reuse_latest_sample`).
    reuse_latest: bool,
}

impl ControllerState {
    /// `sample_dt` is the control interval: sensors are sampled once per update.
    pub fn new(model: &Model, c: &GaitController, sample_dt: f64) -> ControllerState {
        let capacity = (c.max_delay / sample_dt).ceil() as usize + 2;
        ControllerState {
            leg_state: [None; 2],
            leg_load: [0.0; 2],
            sagittal_pos: [0.0; 2],
            strikes: [0; 2],
            history: vec![0.0; capacity * c.channels.len()],
            capacity,
            samples: 0,
            latest_slot: 0,
            sample_dt,
            sum: vec![0.0; model.muscles.len()],
            reuse_latest: false,
        }
    }

    /// Make the next `update` use the latest sample rather than take a new one.
    pub fn reuse_latest_sample(&mut self) {
        self.reuse_latest = true;
    }

    /// Channel value `delay` seconds before the latest sample, linearly interpolated
    /// between samples; before the first sample, the first sample.
    #[inline]
    pub fn delayed(&self, channel: usize, delay: f64) -> f64 {
        self.samples_back(channel, delay / self.sample_dt)
    }

    /// Channel value `back` sample intervals before the latest sample (interpolated).
    #[inline]
    fn samples_back(&self, channel: usize, back: f64) -> f64 {
        self.read(channel, self.lookup(back))
    }

    /// Where `back` sample intervals before the latest sample lies in the ring buffers:
    /// the same for every channel, so a law with several terms finds it once.
    #[inline]
    fn lookup(&self, back: f64) -> Lookup {
        let latest = self.samples - 1;
        let oldest = self.samples.saturating_sub(self.capacity as u64);
        let x = latest as f64 - back.max(0.0);
        if x <= oldest as f64 {
            return Lookup { i0: self.slot_back((latest - oldest) as usize), i1: 0, w: None };
        }
        // x > oldest >= 0 here, so truncation is floor (and needs no libm call)
        let j0 = x as u64;
        let w = x - j0 as f64;
        if j0 >= latest {
            return Lookup { i0: self.latest_slot, i1: 0, w: None };
        }
        let i0 = self.slot_back((latest - j0) as usize);
        let i1 = if i0 + 1 == self.capacity { 0 } else { i0 + 1 };
        Lookup { i0, i1, w: Some(w) }
    }

    /// Ring slot of the sample `back` (< capacity) samples before the latest.
    #[inline]
    fn slot_back(&self, back: usize) -> usize {
        if back <= self.latest_slot { self.latest_slot - back } else { self.latest_slot + self.capacity - back }
    }

    #[inline]
    fn read(&self, channel: usize, at: Lookup) -> f64 {
        let row = &self.history[channel * self.capacity..(channel + 1) * self.capacity];
        match at.w {
            None => row[at.i0],
            Some(w) => row[at.i0] * (1.0 - w) + row[at.i1] * w,
        }
    }
}

/// A position in the sensor ring buffers: one slot, or two slots interpolated with weight `w`.
#[derive(Clone, Copy)]
struct Lookup {
    i0: usize,
    i1: usize,
    w: Option<f64>,
}

/// One controller update at the current state (forces of `st` already evaluated):
/// sample sensors, advance the leg state machines, set `st.excitation`.
pub fn update(model: &Model, c: &GaitController, p: &ControllerParams, cs: &mut ControllerState, st: &mut State) {
    // after SCONE's initialisation the first control step reads the t = 0 frame again
    if !std::mem::take(&mut cs.reuse_latest) {
        sample(model, c, cs, st);
    }
    update_from_history(model, c, p, cs, st);
}

/// Record one sample of every sensor channel.
pub fn sample(model: &Model, c: &GaitController, cs: &mut ControllerState, st: &State) {
    let slot = if cs.samples == 0 || cs.latest_slot + 1 == cs.capacity { 0 } else { cs.latest_slot + 1 };
    for (i, ch) in c.channels.iter().enumerate() {
        cs.history[i * cs.capacity + slot] = ch.read(model, st);
    }
    cs.samples += 1;
    cs.latest_slot = slot;
}

/// Advance the leg state machines and set `st.excitation` from the recorded samples.
fn update_from_history(model: &Model, c: &GaitController, p: &ControllerParams, cs: &mut ControllerState, st: &mut State) {
    update_leg_states(model, c, p, cs, st);
    let (pair, n) = (state_pair(cs.leg_state), cs.sum.len());
    debug_assert_eq!(n, c.muscles, "the start sums are laid out per muscle of the model");
    cs.sum.copy_from_slice(&p.start[pair * n..(pair + 1) * n]);
    // Laws come in runs that share a delay (a muscle's laws, its leg's laws), so the
    // position in the histories is found once per run, not once per law.
    let mut found: Option<(f64, Lookup)> = None;
    for &li in &p.active[pair] {
        let law = &p.laws[li as usize];
        let u = if law.terms.is_empty() {
            law.constant // feed-forward: no history to look up
        } else {
            let at = match found {
                Some((delay, at)) if delay == law.delay => at,
                _ => {
                    let at = cs.lookup(law.delay / cs.sample_dt);
                    found = Some((law.delay, at));
                    at
                }
            };
            add_terms(cs, law, at)
        };
        cs.sum[law.target] += law.output(u);
    }
    for (i, s) in cs.sum.iter().enumerate() {
        // NaN sensors (a diverging rollout) become the minimum, never a NaN excitation.
        st.excitation[i] = if s.is_nan() { c.minimum_excitation } else { s.clamp(c.minimum_excitation, 1.0) };
    }
}

/// A law's constant plus its feedback terms, read at `at`, the law's delay in the histories.
fn add_terms(cs: &ControllerState, law: &Law<f64>, at: Lookup) -> f64 {
    let mut u = law.constant;
    for t in &law.terms {
        let x = cs.read(t.channel, at);
        u += match t.kind {
            TermKind::Muscle => {
                let d = x - t.offset;
                t.gain * if t.allow_negative { d } else { d.max(0.0) }
            }
            TermKind::Dof => {
                let v = t.gain * (t.offset - x);
                if t.allow_negative { v } else { v.max(0.0) }
            }
        };
    }
    u
}

/// Sample the state machine's inputs (leg load, foot position) and advance it.
pub fn update_leg_states(model: &Model, c: &GaitController, p: &ControllerParams, cs: &mut ControllerState, st: &State) {
    for (i, leg) in c.legs.iter().enumerate() {
        cs.leg_load[i] = cs.delayed(leg.side, c.leg_load_delay);
        let foot = body_point(model, st, leg.foot_body, model.bodies[leg.foot_body].com);
        let base = body_point(model, st, leg.base_body, model.bodies[leg.base_body].com);
        cs.sagittal_pos[i] = foot.x - base.x;
    }
    let lengths = [c.legs[0].length, c.legs[1].length];
    let new = next_states(cs.leg_state, cs.leg_load, cs.sagittal_pos, &p.thresholds, lengths);
    for ((old, new), strikes) in cs.leg_state.iter().zip(new).zip(&mut cs.strikes) {
        if old.is_some() && new == Some(GaitState::EarlyStance) && *old != new {
            *strikes += 1;
        }
    }
    cs.leg_state = new;
}

/// SCONE's GaitStateController::UpdateLegStates as a pure function of the two legs'
/// loads (body weights) and foot positions (foot minus pelvis x, m). In Ong et al.'s terms:
/// ES -> MS when the foot passes `late_stance` x leg length behind the pelvis;
/// ES or MS -> PS when the other leg takes load in front of this one (it enters ES);
/// MS -> PS also when the foot passes `liftoff` x leg length (off by default);
/// PS -> S when the load drops to `swing_load`; S -> LP when the foot passes `landing`
/// x leg length in front; LP -> ES (or S -> ES, in front of the other foot) when the load
/// exceeds `stance_load`. `None` (start-up) resolves from load and position alone.
pub fn next_states(prev: [Option<GaitState>; 2], load: [f64; 2], pos: [f64; 2], th: &[Thresholds<f64>], leg_length: [f64; 2]) -> [Option<GaitState>; 2] {
    use GaitState::*;
    let stance = [load[0] > th[0].stance_load, load[1] > th[1].stance_load];
    let mut out = prev;
    for i in 0..2 {
        let o = i ^ 1;
        let t = &th[i];
        let late = pos[i] < leg_length[i] * t.late_stance;
        let liftoff = pos[i] < leg_length[i] * t.liftoff;
        let landing = pos[i] > leg_length[i] * t.landing;
        let swing = load[i] <= t.swing_load;
        let other_ahead_loaded = stance[o] && pos[i] < pos[o];
        out[i] = Some(match prev[i] {
            None => {
                if stance[i] {
                    if other_ahead_loaded { PreSwing } else if late { MidStance } else { EarlyStance }
                } else if landing {
                    LandingPreparation
                } else {
                    Swing
                }
            }
            Some(EarlyStance) => if other_ahead_loaded { PreSwing } else if late { MidStance } else { EarlyStance },
            Some(MidStance) => if other_ahead_loaded || liftoff { PreSwing } else { MidStance },
            Some(PreSwing) => if swing { Swing } else { PreSwing },
            Some(Swing) => {
                if stance[i] && pos[i] > pos[o] {
                    EarlyStance
                } else if !stance[i] && landing {
                    LandingPreparation
                } else {
                    Swing
                }
            }
            Some(LandingPreparation) => if stance[i] { EarlyStance } else { LandingPreparation },
        });
    }
    out
}

/// Both legs: their foot, upper and base bodies, SCONE's leg length, and the state-machine
/// thresholds (shared parameters when symmetric, `leg1_r.` and `leg0_l.` ones otherwise).
fn compile_legs(ctx: &mut Ctx, spec: &GaitStateSpec, symmetric: bool) -> Result<Vec<Leg>, InputError> {
    let (model, file) = (ctx.model, ctx.file);
    let body = |name: &str, field: &str, line: Option<u64>| {
        model.body_index(name).ok_or_else(|| InputError::new(file, line, field, format!("model {} has no body `{name}`", model.name)))
    };
    let foot = spec.foot_body.as_ref().map(|s| (s.value.clone(), Some(s.referenced.line()))).unwrap_or(("calcn".into(), None));
    let upper = spec.upper_body.as_ref().map(|s| (s.value.clone(), Some(s.referenced.line()))).unwrap_or(("femur".into(), None));
    let mut legs = Vec::new();
    for side in 0..2 {
        let sfx = side_suffix(side);
        let upper_body = body(&format!("{}{sfx}", upper.0), "upper_body", upper.1)?;
        let foot_body = if foot.0 == GRANDCHILD_FOOT {
            model.first_grandchild(upper_body).ok_or_else(|| InputError::new(file, foot.1, "foot_body",
                format!("`{}{sfx}` has no child with a child", upper.0)))?
        } else {
            body(&format!("{}{sfx}", foot.0), "foot_body", foot.1)?
        };
        let base_body = model.bodies[upper_body].parent.ok_or_else(|| {
            InputError::new(file, upper.1, "upper_body", format!("`{}{sfx}` has no parent body", upper.0))
        })?;
        // SCONE's leg names (Leg.cpp, `leg<index>_<side>`): ModelOpenSim3 creates the left
        // leg first (ModelOpenSim3.cpp, "create legs"), so leg0_l and leg1_r
        let leg_prefix = format!("leg{}{sfx}.", 1 - side);
        let mut th = |name: &str, v: &Option<Value>, default: ParamRef| -> Result<ParamRef, InputError> {
            let (own, other) = if symmetric { (name.to_string(), format!("{leg_prefix}{name}")) } else { (format!("{leg_prefix}{name}"), name.to_string()) };
            match v {
                Some(v) => ctx.value_also(&own, &other, !symmetric, name, v),
                None => Ok(default),
            }
        };
        let stance_load = th("stance_load_threshold", &spec.stance_load_threshold, ParamRef::Fixed(STANCE_LOAD_THRESHOLD))?;
        let thresholds = Thresholds {
            stance_load,
            swing_load: th("swing_load_threshold", &spec.swing_load_threshold, stance_load)?,
            late_stance: th("late_stance_threshold", &spec.late_stance_threshold, ParamRef::Fixed(0.0))?,
            liftoff: th("liftoff_threshold", &spec.liftoff_threshold, ParamRef::Fixed(-1.0))?,
            landing: th("landing_threshold", &spec.landing_threshold, ParamRef::Fixed(0.0))?,
        };
        legs.push(Leg { side, foot_body, base_body, length: scone_leg_length(model, foot_body, upper_body), thresholds });
    }
    Ok(legs)
}

/// The state mask of a conditional block (SCONE's `states`, groups already split) and its
/// parameter-name form (`S01000`, highest state first, as SCONE's bitset).
fn state_mask(file: &str, ci: usize, cc: &format::ConditionalSpec) -> Result<(u8, String), InputError> {
    let line = Some(cc.states.referenced.line());
    let mut mask = 0u8;
    for tok in cc.states.value.split([' ', ',', ';']).filter(|t| !t.is_empty()) {
        let s = GaitState::parse(tok).ok_or_else(|| InputError::new(file, line, format!("conditional[{ci}].states"),
            format!("unknown state `{tok}` (EarlyStance/ES, LateStance/MS, Liftoff/PS, Swing/S, Landing/LP)")))?;
        mask |= 1 << s as u8;
    }
    if mask == 0 {
        return Err(InputError::new(file, line, format!("conditional[{ci}].states"), "no states given"));
    }
    let mask_name: String = (0..5).rev().map(|b| if mask & (1 << b) != 0 { '1' } else { '0' }).collect();
    Ok((mask, mask_name))
}
