//! The objective of Ong et al. 2019 (eq. 6-12) and SCONE-style optional terms, measured
//! during a rollout. J = w_cot J_cot + w_spd J_spd + w_inj J_inj + w_head J_head (+ effort).
//! One file per term, named after its scenario keyword; `TERMS` names each once for every
//! output (history.csv, summary.yaml, the progress and evaluate lines). Constants and
//! choices are in docs/objective.md.

mod cost_of_transport;
mod effort;
mod head_acceleration;
mod ligament_injury;
mod measures;
mod speed;

pub use cost_of_transport::{metabolic_power, recruited_slow_fraction, umberger_power, CotSpec, MUSCLE_DENSITY, SPECIFIC_TENSION};
pub use effort::EffortSpec;
pub use head_acceleration::HeadSpec;
pub use ligament_injury::InjurySpec;
pub use measures::{GaitOutcome, Measure, MeasureSpec, Samples};
pub use speed::{out_of_range, scone_speed_term, speed_term, SpeedSpec};

use crate::engine::{point_acceleration, State};
use crate::error::InputError;
use crate::model::Model;
use effort::effort_measure;
use head_acceleration::head_unit;
use ligament_injury::injury_coordinates;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;

// ---------------------------------------------------------------- scenario block

#[derive(Debug, Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    pub(crate) cost_of_transport: Option<CotSpec>,
    pub speed: Option<SpeedSpec>,
    pub(crate) ligament_injury: Option<InjurySpec>,
    pub(crate) head_acceleration: Option<HeadSpec>,
    pub(crate) effort: Option<EffortSpec>,
    /// SCONE's measures (`.scone` files): J is their weighted sum, and no other term may
    /// be given.
    pub(crate) measures: Option<Vec<MeasureSpec>>,
}

// ---------------------------------------------------------------- compiled objective

#[derive(Debug, Clone)]
pub struct Objective {
    pub(crate) w_cot: f64,
    pub(crate) w_speed: f64,
    pub(crate) w_injury: f64,
    pub(crate) w_head: f64,
    pub(crate) w_effort: f64,
    pub(crate) effort_exponent: f64,
    pub speed_min: f64,
    pub speed_max: f64,
    /// g-multiples.
    pub(crate) head_limit: [f64; 2],
    pub(crate) basal_rate: f64,
    /// Per muscle: mass (kg) and the metabolic model's constants, and slow-twitch fraction.
    pub(crate) metabolic_constants: Vec<cost_of_transport::MetabolicConstants>,
    pub(crate) slow_twitch: Vec<f64>,
    pub(crate) bhargava_recruitment: bool,
    pub(crate) speed_scone: bool,
    pub(crate) injury_average: bool,
    /// Per coordinate: whether its ligament torque counts in the injury term.
    pub(crate) injury_coordinates: Vec<bool>,
    /// m/s^2 per unit of the head limits and penalty (g, or 1 for m/s^2).
    pub(crate) head_unit: f64,
    pub(crate) head_average: bool,
    pub(crate) effort_total_force: bool,
    pub(crate) effort_cot: bool,
    /// SCONE's measures; when any, J is their sum (`measures`).
    pub measures: Vec<Measure>,
}

impl Objective {
    /// J of a rollout that tells nothing about the gait (non-finite J, or a panic): ten
    /// times a fall at the start, so it ranks below every rollout that ran.
    pub fn worst(&self) -> f64 {
        self.w_speed.max(1.0) * 10.0
    }

    /// The least J of a diverged rollout: a fall at once (the speed term at its maximum, 1).
    pub fn diverged_floor(&self) -> f64 {
        self.w_speed
    }

    /// Ong 2019 defaults for every absent term; or SCONE's measures alone.
    pub fn compile(model: &Model, file: &str, spec: &ObjectiveSpec) -> Result<Objective, InputError> {
        let Some(list) = &spec.measures else { return Objective::compile_terms(model, file, spec) };
        let others = [spec.cost_of_transport.is_some(), spec.speed.is_some(), spec.ligament_injury.is_some(),
            spec.head_acceleration.is_some(), spec.effort.is_some()];
        if others.iter().any(|o| *o) {
            return Err(InputError::new(file, list.first().map(|m| m.name.referenced.line()), "objective.measures",
                "SCONE's measures are the whole objective: give no other term beside them"));
        }
        let (measures, metabolics) = measures::compile(model, file, list)?;
        let mut o = Objective::compile_terms(model, file, &ObjectiveSpec::default())?;
        if let Some(m) = metabolics {
            o.slow_twitch = m.slow_twitch;
            o.metabolic_constants = metabolic_constants(model, m.specific_tension);
        }
        // J is the measures' sum; the gait measures' weight is what a fall at once costs
        o.w_speed = measures.iter().filter(|m| m.items.iter().any(|i| matches!(i.1, measures::Kind::Gait(_)))).map(|m| m.weight).sum();
        // and the other terms carry the weighted sums of their kind (`Objective::terms`)
        (o.w_cot, o.w_injury, o.w_head, o.w_effort) = (0.0, 1.0, 1.0, 1.0);
        o.measures = measures;
        Ok(o)
    }

    fn compile_terms(model: &Model, file: &str, spec: &ObjectiveSpec) -> Result<Objective, InputError> {
        let bad = |field: &str, v: Option<&Spanned<f64>>, msg: &str| {
            InputError::new(file, v.map(|v| v.referenced.line()), format!("objective.{field}"), msg.to_string())
        };
        // a number given in the file, or its default
        let nonneg = |v: Option<&Spanned<f64>>, default: f64, field: &str| {
            let x = v.map_or(default, |v| v.value);
            if x >= 0.0 && x.is_finite() { Ok(x) } else { Err(bad(field, v, "must be a non-negative number")) }
        };
        let given = |v: Option<&Spanned<f64>>| v.map(|v| v.value);
        let cot = spec.cost_of_transport.clone();
        let speed = spec.speed.clone();
        let head = spec.head_acceleration.clone();
        let slow_twitch = cost_of_transport::slow_twitch_fractions(model, file, cot.as_ref())?;
        let o = Objective {
            w_cot: nonneg(cot.as_ref().and_then(|c| c.weight.as_ref()), W_COT, "cost_of_transport.weight")?,
            w_speed: nonneg(speed.as_ref().and_then(|s| s.weight.as_ref()), W_SPEED, "speed.weight")?,
            w_injury: nonneg(spec.ligament_injury.as_ref().map(|w| &w.weight), W_INJURY, "ligament_injury.weight")?,
            w_head: nonneg(head.as_ref().and_then(|h| h.weight.as_ref()), W_HEAD, "head_acceleration.weight")?,
            w_effort: nonneg(spec.effort.as_ref().map(|e| &e.weight), 0.0, "effort.weight")?,
            effort_exponent: given(spec.effort.as_ref().and_then(|e| e.exponent.as_ref())).unwrap_or(EFFORT_EXPONENT),
            speed_min: given(speed.as_ref().and_then(|s| s.min.as_ref())).unwrap_or(f64::NEG_INFINITY),
            speed_max: given(speed.as_ref().and_then(|s| s.max.as_ref())).unwrap_or(f64::INFINITY),
            head_limit: [nonneg(head.as_ref().and_then(|h| h.limit_x.as_ref()), HEAD_LIMIT[0], "head_acceleration.limit_x")?,
                nonneg(head.as_ref().and_then(|h| h.limit_y.as_ref()), HEAD_LIMIT[1], "head_acceleration.limit_y")?],
            basal_rate: nonneg(cot.as_ref().and_then(|c| c.basal_rate.as_ref()), BASAL_RATE, "cost_of_transport.basal_rate")?,
            metabolic_constants: {
                let given_tension = cot.as_ref().and_then(|c| c.specific_tension.as_ref());
                let tension = given(given_tension).unwrap_or(SPECIFIC_TENSION);
                if !(tension > 0.0 && tension.is_finite()) {
                    return Err(bad("cost_of_transport.specific_tension", given_tension, "must be positive"));
                }
                metabolic_constants(model, tension)
            },
            slow_twitch,
            bhargava_recruitment: cot.as_ref().and_then(|c| c.bhargava_recruitment).unwrap_or(true),
            speed_scone: speed.as_ref().and_then(|s| s.scone).unwrap_or(false),
            injury_average: spec.ligament_injury.as_ref().and_then(|l| l.average).unwrap_or(false),
            injury_coordinates: injury_coordinates(model, file, spec.ligament_injury.as_ref())?,
            head_unit: head_unit(model, file, head.as_ref())?,
            head_average: head.as_ref().and_then(|h| h.average).unwrap_or(false),
            effort_total_force: effort_measure(file, spec.effort.as_ref())?,
            effort_cot: spec.effort.as_ref().and_then(|e| e.cost_of_transport).unwrap_or(false),
            measures: Vec::new(),
        };
        if !(o.speed_min <= o.speed_max) {
            return Err(bad("speed.max", speed.as_ref().and_then(|s| s.max.as_ref()), "min must not exceed max"));
        }
        Ok(o)
    }
}

/// Each muscle's metabolic constants, its mass from F_max / `tension` x density x l_opt.
fn metabolic_constants(model: &Model, tension: f64) -> Vec<cost_of_transport::MetabolicConstants> {
    model.muscles.iter().map(|m| cost_of_transport::MetabolicConstants::new(m.max_isometric_force / tension * MUSCLE_DENSITY * m.optimal_fiber_length,
        m.params.max_contraction_velocity)).collect()
}

// ---------------------------------------------------------------- measurement

/// Accumulators over a rollout.
#[derive(Debug, Clone, Default)]
pub struct Measures {
    pub(crate) metabolic_energy: f64,
    pub(crate) ligament_integral: f64,
    pub(crate) head_integral: f64,
    pub(crate) effort_integral: f64,
    /// (time, centre-of-mass x) at the start and at every foot strike.
    pub strikes: Vec<(f64, f64)>,
    /// The last sample's rates (metabolic power, effort, squared ligament torque, head
    /// penalty), to take back the part of its interval that outlasts the rollout.
    last: [f64; 4],
    /// SCONE's measures' samples (empty without them).
    pub scone: Samples,
}

impl Measures {
    pub fn new(capacity: usize) -> Measures {
        Measures { strikes: Vec::with_capacity(capacity), ..Default::default() }
    }

    /// `new`, with room for SCONE's measures of `obj` from the initial state `st`.
    pub fn for_rollout(model: &Model, obj: &Objective, st: &State, duration: f64, capacity: usize) -> Measures {
        let mut m = Measures::new(capacity);
        if !obj.measures.is_empty() {
            m.scone = Samples::new(model, &obj.measures, st, duration);
        }
        m
    }

    /// Add one sample standing for an interval `dt` from the evaluated state `st`
    /// (excitations set).
    pub fn accumulate(&mut self, model: &Model, obj: &Objective, st: &State, dt: f64) {
        let rates = [cost_of_transport::metabolic_power(model, obj, st), effort::rate(model, obj, st),
            ligament_injury::squared_torque(model, obj, st), head_acceleration::penalty_rate(model, obj, st).unwrap_or(0.0)];
        self.metabolic_energy += rates[0] * dt;
        self.effort_integral += rates[1] * dt;
        self.ligament_integral += rates[2] * dt;
        self.head_integral += rates[3] * dt;
        self.last = rates;
    }

    /// Take back `dt` (s) of the last sample's interval: the part after a fall, or after
    /// the end of a duration that is not a whole number of measure intervals.
    pub(crate) fn take_back(&mut self, dt: f64) {
        self.metabolic_energy -= self.last[0] * dt;
        self.effort_integral -= self.last[1] * dt;
        self.ligament_integral -= self.last[2] * dt;
        self.head_integral -= self.last[3] * dt;
    }
}

/// Terms of J for one rollout.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Terms {
    pub(crate) cost_of_transport: f64,
    pub speed: f64,
    pub(crate) ligament_injury: f64,
    pub(crate) head_acceleration: f64,
    pub(crate) effort: f64,
    pub total: f64,
    /// Gross metabolic energy (J).
    pub(crate) metabolic_energy: f64,
    /// SCONE's measures: each one's weighted result (`Objective::measures` order), and the
    /// first GaitMeasure's outcome.
    pub parts: Vec<f64>,
    pub gait: Option<GaitOutcome>,
    /// Step speeds (m/s) between successive foot strikes.
    pub(crate) step_speeds: Vec<f64>,
}

impl Objective {
    /// Combine the accumulated measures into J. `duration` is the time walked (fall or end),
    /// `t_des` the scenario duration, `distance` the forward displacement of the centre of mass.
    pub fn terms(&self, model: &Model, m: &Measures, end: (f64, f64), duration: f64, t_des: f64, fell: bool) -> Terms {
        let distance = end.1 - m.strikes.first().map(|s| s.1).unwrap_or(end.1);
        // An average speed below 0.1 m/s is scored as 0.1 m/s, so standing still or walking
        // backwards cannot make the cost of transport small or negative.
        let d_eff = distance.max(MIN_COT_SPEED * duration).max(1e-3);
        let cot = m.metabolic_energy / (model.total_mass * d_eff);
        let (spd, speeds) = if self.speed_scone {
            scone_speed_term(&m.strikes, end, t_des, self.speed_min, self.speed_max)
        } else {
            speed_term(&m.strikes, end, t_des, self.speed_min, self.speed_max)
        };
        let avg = |x: f64| if duration > 0.0 { x / duration } else { 0.0 };
        let effort = if self.effort_cot { m.effort_integral / (model.total_mass * distance.abs().max(1.0)) } else { avg(m.effort_integral) };
        let mut t = Terms {
            cost_of_transport: cot,
            speed: spd,
            ligament_injury: if self.injury_average { avg(m.ligament_integral) } else { m.ligament_integral },
            head_acceleration: if self.head_average { avg(m.head_integral) } else { m.head_integral },
            effort,
            total: 0.0,
            metabolic_energy: m.metabolic_energy,
            step_speeds: speeds,
            parts: Vec::new(),
            gait: None,
        };
        if !self.measures.is_empty() {
            self.scone_terms(model, m, duration, t_des, fell, &mut t);
        }
        t.total = self.w_cot * t.cost_of_transport + self.w_speed * t.speed + self.w_injury * t.ligament_injury
            + self.w_head * t.head_acceleration + self.w_effort * t.effort;
        if !t.total.is_finite() {
            t.total = self.worst();
        }
        t
    }
}

impl Objective {
    /// SCONE's measures into `t`: each measure's weighted result in `parts`, and by kind
    /// the speed term (the gait measures' sum over their weight), the ligament, head and
    /// effort terms (their kind's weighted sums, weight 1), so that J = the parts' sum.
    fn scone_terms(&self, model: &Model, m: &Measures, duration: f64, t_des: f64, fell: bool, t: &mut Terms) {
        let (parts, gait) = measures::results(model, &self.measures, &m.scone, t_des.max(duration), fell);
        let (mut speed, mut injury, mut head, mut effort) = (0.0, 0.0, 0.0, 0.0);
        for (part, measure) in parts.iter().zip(&self.measures) {
            match measure.items.first().map(|i| &i.1) {
                Some(measures::Kind::Gait(_)) => speed += part,
                Some(measures::Kind::DofLimit { .. }) => injury += part,
                Some(measures::Kind::Body { .. }) => head += part,
                _ => effort += part,
            }
        }
        t.speed = if self.w_speed > 0.0 { speed / self.w_speed } else { 0.0 };
        (t.ligament_injury, t.head_acceleration, t.effort) = (injury, head, effort + if self.w_speed > 0.0 { 0.0 } else { speed });
        t.parts = parts;
        t.gait = gait;
    }
}

/// One term of J as every output names it: its scenario keyword, a short label, its unit,
/// its value and weight, and the digits shown on the progress line.
pub struct TermInfo {
    pub key: &'static str,
    pub(crate) label: &'static str,
    pub unit: fn(&Objective) -> &'static str,
    pub value: fn(&Terms) -> f64,
    pub weight: fn(&Objective) -> f64,
    pub digits: usize,
    /// Only reported when weighted (effort is off in Ong's objective).
    pub(crate) optional: bool,
}

/// The terms of J in output order (history.csv columns, summary.yaml, progress line).
/// Ong et al. 2019's weights (eq. 6): J = J_cot + 10000 J_speed + 0.1 J_inj + 0.25 J_head.
pub const W_COT: f64 = 1.0;
pub const W_SPEED: f64 = 10000.0;
pub const W_INJURY: f64 = 0.1;
pub const W_HEAD: f64 = 0.25;
/// Head acceleration limits (g), fore-aft and vertical (Ong et al. 2019, eq. 12).
pub const HEAD_LIMIT: [f64; 2] = [0.25, 0.5];
/// Basal metabolic rate (W/kg) added to the muscles' heat and work (OpenSim default, Umberger 2003).
pub const BASAL_RATE: f64 = 1.2;
/// Exponent of the optional effort term: SCONE's EffortMeasure default (activation cubed).
pub const EFFORT_EXPONENT: f64 = 3.0;
/// Slowest average speed (m/s) the cost of transport divides by, so standing still or
/// walking backwards cannot make it small or negative.
pub const MIN_COT_SPEED: f64 = 0.1;

pub const TERMS: [TermInfo; 5] = [
    TermInfo { key: "cost_of_transport", label: "cot", unit: |_| "J/(kg m)", value: |t| t.cost_of_transport, weight: |o| o.w_cot, digits: 3, optional: false },
    TermInfo { key: "speed", label: "spd", unit: |_| "1", value: |t| t.speed, weight: |o| o.w_speed, digits: 4, optional: false },
    TermInfo { key: "ligament_injury", label: "inj", unit: |o| if !o.measures.is_empty() { "1" } else if o.injury_average { "N^2 m^2" } else { "N^2 m^2 s" },
        value: |t| t.ligament_injury, weight: |o| o.w_injury, digits: 1, optional: false },
    TermInfo { key: "head_acceleration", label: "head", unit: |o| match (o.head_unit == 1.0, o.head_average) {
            _ if !o.measures.is_empty() => "1",
            (false, false) => "g^2 s", (false, true) => "g^2", (true, false) => "(m/s^2)^2 s", (true, true) => "(m/s^2)^2" },
        value: |t| t.head_acceleration, weight: |o| o.w_head, digits: 2, optional: false },
    TermInfo { key: "effort", label: "effort", unit: |o| if o.effort_total_force && o.measures.is_empty() { "N" } else { "1" }, value: |t| t.effort, weight: |o| o.w_effort,
        digits: 3, optional: true },
];

impl Objective {
    /// The terms this objective reports: all but unweighted optional ones.
    pub fn reported(&self) -> impl Iterator<Item = &'static TermInfo> + '_ {
        TERMS.iter().filter(move |t| !t.optional || (t.weight)(self) > 0.0)
    }
}
