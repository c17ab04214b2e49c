//! Compiling the scenario's controller block into a `GaitController`: legs and their
//! state-machine thresholds, then every reflex law, its parameters declared in file order
//! under SCONE's names.

use super::format::{self, ClipSpec, GaitStateSpec, ReflexSpec, Value};
use super::{Channel, GaitController, GaitState, Law, Leg, Term, TermKind, Thresholds, GRANDCHILD_FOOT, MAX_DELAY, MINIMUM_EXCITATION,
    STANCE_LOAD_THRESHOLD};
use crate::engine::{body_point, State};
use crate::error::InputError;
use crate::model::Model;
use crate::param::{parse_decl, ParamRef, ParamSet, ParamValue};
use nalgebra::Vector2;
use std::collections::HashMap;

/// What every law of one controller block is compiled against.
struct Ctx<'a> {
    model: &'a Model,
    file: &'a str,
    set: &'a mut ParamSet,
    auto_std: f64,
    shared: HashMap<String, ParamRef>,
    /// The sensor channels the laws read so far (laws share channels).
    channels: Vec<Channel>,
    /// The block's `reflex_defaults`.
    clip: ClipSpec,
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
    pub(crate) fn compile(model: &Model, file: &str, spec: &GaitStateSpec, set: &mut ParamSet) -> Result<GaitController, InputError> {
        let symmetric = spec.symmetric.unwrap_or(true);
        let mut ctx = Ctx { model, file, set, auto_std: spec.auto_std_factor.unwrap_or(crate::param::DEFAULT_AUTO_STD_FACTOR),
            shared: HashMap::new(), channels: (0..2).map(Channel::LegLoad).collect(), clip: spec.reflex_defaults.unwrap_or_default() };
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
        for (k, v) in &spec.parameters {
            let r = ctx.value(&k.value, &format!("parameters.{}", k.value), v)?;
            ctx.shared.insert(k.value.clone(), r);
        }
        let legs = compile_legs(&mut ctx, spec, symmetric)?;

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
                        let field = format!("conditional[{ci}].reflexes[{ri}]");
                        let site = LawSite { reflex: r, target, leg, symmetric, mask, mask_name: &mask_name, field: &field };
                        let law = compile_law(&mut ctx, &site)?;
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
        Ok(GaitController { legs, laws, channels: ctx.channels, minimum_excitation, leg_load_delay, max_delay, symmetric: all_symmetric,
            muscles: model.muscles.len() })
    }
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

/// Names without side of the muscles of one leg, in model order.
fn leg_muscles(model: &Model, leg: usize) -> Vec<String> {
    let sfx = side_suffix(leg);
    model.muscles.iter().filter_map(|m| m.name.strip_suffix(sfx).map(str::to_string)).collect()
}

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

/// One law to compile: a reflex entry of a conditional block applied to one target
/// muscle of one leg.
struct LawSite<'a> {
    reflex: &'a ReflexSpec,
    /// Target muscle without its side (`*` already expanded).
    target: &'a str,
    leg: usize,
    symmetric: bool,
    /// The conditional block's states, as a bit mask and in SCONE's name form.
    mask: u8,
    mask_name: &'a str,
    /// The scenario field of the reflex entry, for errors.
    field: &'a str,
}

fn compile_law(ctx: &mut Ctx, site: &LawSite) -> Result<Law<ParamRef>, InputError> {
    let (model, file) = (ctx.model, ctx.file);
    let LawSite { reflex: r, target: tname, leg, symmetric, mask, mask_name, field } = *site;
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
        (Some(mi), _) => muscle_terms(ctx, r, &names, mi, &src_base)?,
        (None, Some(ci)) => coordinate_terms(ctx, r, &names, ci, &src_base)?,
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
fn muscle_terms(ctx: &mut Ctx, r: &ReflexSpec, names: &LawNames, mi: usize, src_base: &str) -> Result<Vec<Term<ParamRef>>, InputError> {
    let (file, field) = (ctx.file, names.field);
    for (key, what) in [("KP", &r.kp), ("P0", &r.p0)] {
        if let Some(v) = what {
            return Err(InputError::new(file, Some(v.referenced.line()), format!("{field}.{key}"),
                format!("`{key}` belongs to coordinate reflexes; source `{src_base}` is a muscle")));
        }
    }
    let specs = [
        ("KL", &r.kl, "L0", &r.l0, 1.0, Channel::FiberLength(mi), r.allow_neg_L.or(ctx.clip.allow_neg_L).unwrap_or(true)),
        ("KV", &r.kv, "V0", &r.v0, 0.0, Channel::FiberVelocity(mi), r.allow_neg_V.or(ctx.clip.allow_neg_V).unwrap_or(false)),
        ("KF", &r.kf, "F0", &r.f0, 0.0, Channel::Force(mi), r.allow_neg_F.or(ctx.clip.allow_neg_F).unwrap_or(true)),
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
        terms.push(Term { channel: channel_index(&mut ctx.channels, ch), gain, offset, allow_negative: neg, kind: TermKind::Muscle });
    }
    Ok(terms)
}

/// Position and velocity feedback from coordinate `ci` (SCONE's DofReflex).
fn coordinate_terms(ctx: &mut Ctx, r: &ReflexSpec, names: &LawNames, ci: usize, src_base: &str) -> Result<Vec<Term<ParamRef>>, InputError> {
    let (file, field) = (ctx.file, names.field);
    for (key, what) in [("KL", &r.kl), ("L0", &r.l0), ("KF", &r.kf), ("F0", &r.f0)] {
        if let Some(v) = what {
            return Err(InputError::new(file, Some(v.referenced.line()), format!("{field}.{key}"),
                format!("`{key}` belongs to muscle reflexes; source `{src_base}` is a coordinate")));
        }
    }
    let specs = [
        ("KP", &r.kp, "P0", &r.p0, Channel::CoordinatePosition(ci), r.allow_neg_P.or(ctx.clip.allow_neg_P).unwrap_or(true)),
        ("KV", &r.kv, "V0", &r.v0, Channel::CoordinateVelocity(ci), r.allow_neg_V.unwrap_or(true)),
    ];
    let mut terms = Vec::new();
    for (gk, g, ok, o, ch, neg) in specs {
        let gain = names.value(ctx, gk, g, 0.0)?;
        let offset = names.value(ctx, ok, o, 0.0)?;
        if gain != ParamRef::Fixed(0.0) {
            terms.push(Term { channel: channel_index(&mut ctx.channels, ch), gain, offset, allow_negative: neg, kind: TermKind::Dof });
        }
    }
    Ok(terms)
}
