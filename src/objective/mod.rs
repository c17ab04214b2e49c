//! The objective of Ong et al. 2019 (eq. 6-12) and SCONE-style optional terms, measured
//! during a rollout. J = w_cot J_cot + w_spd J_spd + w_inj J_inj + w_head J_head (+ effort).
//! One file per term, named after its scenario keyword, each declaring everything of its
//! term once (`Declaration`); `terms!` below lists them in output order (history.csv,
//! summary.yaml, the progress and evaluate lines), and `scoring.rs` turns their values
//! into J. Constants and choices are in docs/objective.md.

mod cost_of_transport;
mod effort;
mod head_acceleration;
mod ligament_injury;
mod measures;
mod scoring;
mod speed;

pub use cost_of_transport::{recruited_slow_fraction, umberger_power, CostOfTransport, CotSpec, MIN_COT_SPEED, MUSCLE_DENSITY, SPECIFIC_TENSION};
pub(crate) use effort::Effort;
pub(crate) use head_acceleration::HeadAcceleration;
pub(crate) use ligament_injury::LigamentInjury;
pub(crate) use measures::{GaitOutcome, Measure, MeasureSpec, Samples};
pub use speed::{out_of_range, scone_speed_term, speed_term, Speed, SpeedSpec};

use crate::engine::State;
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;

// ---------------------------------------------------------------- the terms

/// What each term of J declares, once, in its own file. Its scenario keyword is its file's
/// name (`Term::key`), and its struct has a `pub weight: f64` (set by `compile`, the
/// scenario's or the term's default).
pub(crate) trait Declaration: Sized {
    /// The term's scenario block, `objective.<key>`.
    type Spec;
    /// Its short name on the progress and evaluate lines, and the digits the progress line
    /// shows.
    const LABEL: &'static str;
    const DIGITS: usize;
    /// Only reported when weighted (effort is off in Ong's objective).
    const OPTIONAL: bool = false;
    /// The term from its block (absent: every default), checked against the model.
    fn compile(model: &Model, file: &str, spec: Option<&Self::Spec>) -> Result<Self, InputError>;
    fn unit(&self) -> &'static str;
    /// Its rate per second at an evaluated state (excitations set), integrated over the
    /// rollout; 0 for a term scored from the walk alone.
    fn rate(&self, _model: &Model, _st: &State) -> f64 {
        0.0
    }
    /// Its value at the end of the rollout, from the integral of its rate and the walk.
    fn value(&self, integral: f64, walk: &Walk) -> f64;
}

/// Every term of J, in output order: `Variant(file::Type)`, the file named after the
/// term's scenario keyword. Adding a term is its file and one line in the list below; this
/// builds the `objective:` block, the `Term` enum (dispatched by `match`, so the step loop
/// calls each term directly) and `KEYS`.
macro_rules! terms {
    ($($variant:ident($file:ident::$ty:ident),)*) => {
        /// A scenario's `objective:` block: each term's block under its keyword, or SCONE's
        /// measures alone.
        #[derive(Debug, Deserialize, Default, Clone)]
        #[serde(deny_unknown_fields)]
        pub(crate) struct ObjectiveSpec {
            $(pub(crate) $file: Option<<$file::$ty as Declaration>::Spec>,)*
            /// SCONE's measures (`.scone` files): J is their weighted sum, and no other
            /// term may be given.
            pub(crate) measures: Option<Vec<MeasureSpec>>,
        }

        /// One compiled term of J.
        #[derive(Debug, Clone)]
        pub enum Term {
            $(#[doc = concat!("The `", stringify!($file), "` term (objective/", stringify!($file), ".rs).")]
            $variant($file::$ty),)*
        }

        /// Every term's scenario keyword, in output order (history.csv's columns).
        pub(crate) const KEYS: [&str; TERM_COUNT] = [$(stringify!($file),)*];
        pub(crate) const TERM_COUNT: usize = [$(stringify!($file),)*].len();

        $(impl $file::$ty {
            /// The term's scenario keyword, its file's name.
            pub(crate) const KEY: &'static str = stringify!($file);
        })*

        impl ObjectiveSpec {
            /// Whether any term's block is given.
            fn any_term(&self) -> bool {
                false $(|| self.$file.is_some())*
            }
        }

        impl Term {
            /// Every term, from its block in `spec` or its defaults.
            fn compile_all(model: &Model, file: &str, spec: &ObjectiveSpec) -> Result<[Term; TERM_COUNT], InputError> {
                Ok([$(Term::$variant($file::$ty::compile(model, file, spec.$file.as_ref())?),)*])
            }
            /// The term's scenario keyword (`objective.<key>`, its file's name), also its history.csv column.
            pub fn key(&self) -> &'static str {
                match self { $(Term::$variant(_) => stringify!($file),)* }
            }
            pub(crate) fn label(&self) -> &'static str {
                match self { $(Term::$variant(_) => <$file::$ty as Declaration>::LABEL,)* }
            }
            pub(crate) fn digits(&self) -> usize {
                match self { $(Term::$variant(_) => <$file::$ty as Declaration>::DIGITS,)* }
            }
            fn optional(&self) -> bool {
                match self { $(Term::$variant(_) => <$file::$ty as Declaration>::OPTIONAL,)* }
            }
            pub(crate) fn weight(&self) -> f64 {
                match self { $(Term::$variant(t) => t.weight,)* }
            }
            fn set_weight(&mut self, weight: f64) {
                match self { $(Term::$variant(t) => t.weight = weight,)* }
            }
            fn unit(&self) -> &'static str {
                match self { $(Term::$variant(t) => t.unit(),)* }
            }
            #[inline]
            fn rate(&self, model: &Model, st: &State) -> f64 {
                match self { $(Term::$variant(t) => t.rate(model, st),)* }
            }
            fn value(&self, integral: f64, walk: &Walk) -> f64 {
                match self { $(Term::$variant(t) => t.value(integral, walk),)* }
            }
        }
    };
}

terms! {
    CostOfTransport(cost_of_transport::CostOfTransport),
    Speed(speed::Speed),
    LigamentInjury(ligament_injury::LigamentInjury),
    HeadAcceleration(head_acceleration::HeadAcceleration),
    Effort(effort::Effort),
}

/// Position of the term `key` in `KEYS` (and in `Objective::terms`, `Terms::values`).
fn position(key: &str) -> usize {
    KEYS.iter().position(|k| *k == key).expect("a key of `terms!`")
}

/// A weight (or other number) of the `objective:` block: the one given, or `default`.
pub(crate) fn non_negative(file: &str, v: Option<&Spanned<f64>>, default: f64, field: &str) -> Result<f64, InputError> {
    let x = v.map_or(default, |v| v.value);
    if x >= 0.0 && x.is_finite() { Ok(x) } else { Err(field_error(file, v, field, "must be a non-negative number")) }
}

/// A refusal of `objective.<field>`, at the given value's line.
pub(crate) fn field_error(file: &str, v: Option<&Spanned<f64>>, field: &str, msg: &str) -> InputError {
    InputError::new(file, v.map(|v| v.referenced.line()), format!("objective.{field}"), msg.to_string())
}

// ---------------------------------------------------------------- compiled objective

/// The compiled objective J of a scenario: Ong 2019's weighted terms, or SCONE's measures alone.
#[derive(Debug, Clone)]
pub struct Objective {
    /// Every term, in `KEYS` order.
    pub(crate) terms: [Term; TERM_COUNT],
    /// SCONE's measures; when any, J is their sum (`measures`).
    pub measures: Vec<Measure>,
}

impl Objective {
    /// Ong 2019 defaults for every absent term; or SCONE's measures alone.
    pub(crate) fn compile(model: &Model, file: &str, spec: &ObjectiveSpec) -> Result<Objective, InputError> {
        let Some(list) = &spec.measures else { return Ok(Objective { terms: Term::compile_all(model, file, spec)?, measures: Vec::new() }) };
        if spec.any_term() {
            return Err(InputError::new(file, list.first().map(|m| m.name.referenced.line()), "objective.measures",
                "SCONE's measures are the whole objective: give no other term beside them"));
        }
        let (measures, metabolics) = measures::compile(model, file, list)?;
        let mut o = Objective { terms: Term::compile_all(model, file, &ObjectiveSpec::default())?, measures };
        // J is the measures' sum; the gait measures' weight is what a fall at once costs,
        // and the other terms that carry measures have weight 1 (`scone_terms`)
        let gait_weight: f64 = o.measures.iter().filter(|m| m.items.iter().any(|i| matches!(i.1, measures::Kind::Gait(_)))).map(|m| m.weight).sum();
        for t in &mut o.terms {
            if let (Term::CostOfTransport(c), Some(m)) = (&mut *t, &metabolics) {
                c.set_metabolics(model, m.specific_tension, m.slow_twitch.clone());
            }
            let w = if t.key() == Speed::KEY { gait_weight } else if SCONE_CARRIERS.contains(&t.key()) { 1.0 } else { 0.0 };
            t.set_weight(w);
        }
        Ok(o)
    }

    /// The speed term (its band and weight).
    pub fn speed(&self) -> &Speed {
        self.terms.iter().find_map(|t| if let Term::Speed(s) = t { Some(s) } else { None }).expect("every objective has every term")
    }

    /// The cost of transport term (its metabolic model and weight).
    pub fn cost_of_transport(&self) -> &CostOfTransport {
        self.terms.iter().find_map(|t| if let Term::CostOfTransport(c) = t { Some(c) } else { None }).expect("every objective has every term")
    }

    /// The terms this objective reports, with their position in `Terms::values`: all but
    /// unweighted optional ones.
    pub fn reported(&self) -> impl Iterator<Item = (usize, &Term)> + '_ {
        self.terms.iter().enumerate().filter(|(_, t)| !t.optional() || t.weight() > 0.0)
    }

    /// A term's unit as reported; "1" for those that carry SCONE's measures.
    pub(crate) fn unit(&self, term: &Term) -> &'static str {
        if !self.measures.is_empty() && SCONE_CARRIERS.contains(&term.key()) { "1" } else { term.unit() }
    }
}

// ---------------------------------------------------------------- measurement

/// Accumulators over a rollout.
#[derive(Debug, Clone, Default)]
pub(crate) struct Measures {
    /// Each term's integral of its rate (`Objective::terms` order).
    integrals: [f64; TERM_COUNT],
    /// (time, centre-of-mass x) at the start and at every foot strike.
    pub(crate) strikes: Vec<(f64, f64)>,
    /// The last sample's rates, to take back the part of its interval that outlasts the
    /// rollout.
    last: [f64; TERM_COUNT],
    /// SCONE's measures' samples (empty without them).
    pub(crate) scone: Samples,
}

impl Measures {
    pub(crate) fn new(capacity: usize) -> Measures {
        Measures { strikes: Vec::with_capacity(capacity), ..Default::default() }
    }

    /// `new`, with room for SCONE's measures of `obj` from the initial state `st`.
    pub(crate) fn for_rollout(model: &Model, obj: &Objective, st: &State, duration: f64, capacity: usize) -> Measures {
        let mut m = Measures::new(capacity);
        if !obj.measures.is_empty() {
            m.scone = Samples::new(model, &obj.measures, st, duration);
        }
        m
    }

    /// Add one sample standing for an interval `dt` from the evaluated state `st`
    /// (excitations set).
    pub(crate) fn accumulate(&mut self, model: &Model, obj: &Objective, st: &State, dt: f64) {
        for ((term, integral), last) in obj.terms.iter().zip(&mut self.integrals).zip(&mut self.last) {
            let rate = term.rate(model, st);
            *integral += rate * dt;
            *last = rate;
        }
    }

    /// Take back `dt` (s) of the last sample's interval: the part after a fall, or after
    /// the end of a duration that is not a whole number of measure intervals.
    pub(crate) fn take_back(&mut self, dt: f64) {
        for (integral, last) in self.integrals.iter_mut().zip(&self.last) {
            *integral -= last * dt;
        }
    }

    /// The integral of the term `key`'s rate so far.
    pub(crate) fn integral(&self, key: &str) -> f64 {
        self.integrals[position(key)]
    }
}

/// How a rollout ended, as its objective scores it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ending {
    /// (time, centre-of-mass x) at the last state reached.
    pub(crate) end: (f64, f64),
    /// The time walked (fall or end) and the scenario duration (s).
    pub(crate) duration: f64,
    pub(crate) t_des: f64,
    pub(crate) fell: bool,
    /// The state became non-finite or unbounded.
    pub(crate) diverged: bool,
}

/// What every term's final value may read of the walk.
pub(crate) struct Walk<'a> {
    pub(crate) total_mass: f64,
    /// The time walked (fall or end) and the scenario duration (s).
    pub(crate) duration: f64,
    pub(crate) t_des: f64,
    /// Forward displacement of the centre of mass (m).
    pub(crate) distance: f64,
    /// (time, centre-of-mass x) at the start and at every foot strike, and at the last
    /// state reached.
    pub(crate) strikes: &'a [(f64, f64)],
    pub(crate) end: (f64, f64),
}

impl Walk<'_> {
    /// The time average of an integral (0 for a rollout that did not walk).
    pub(crate) fn average(&self, integral: f64) -> f64 {
        if self.duration > 0.0 { integral / self.duration } else { 0.0 }
    }
}

/// Terms of J for one rollout.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Terms {
    /// Each term's value, in `Objective::terms` order.
    pub values: [f64; TERM_COUNT],
    /// J: the weighted sum of `values` (with SCONE's measures, equal to the sum of `parts`); a
    /// diverged rollout scores at least a fall at once, a non-finite sum `Objective::worst`.
    pub total: f64,
    /// Gross metabolic energy (J).
    pub(crate) metabolic_energy: f64,
    /// SCONE's measures: each one's weighted result (`Objective::measures` order), and the
    /// first GaitMeasure's outcome.
    pub parts: Vec<f64>,
    /// Outcome of the first GaitMeasure among SCONE's measures (None without one).
    pub gait: Option<GaitOutcome>,
    /// Step speeds (m/s) between successive foot strikes.
    pub(crate) step_speeds: Vec<f64>,
}

impl Objective {
    /// Combine the accumulated measures into the terms and J (`scoring.rs`).
    pub(crate) fn terms(&self, model: &Model, m: &Measures, ending: &Ending) -> Terms {
        let end = ending.end;
        let distance = end.1 - m.strikes.first().map(|s| s.1).unwrap_or(end.1);
        let walk = Walk { total_mass: model.total_mass, duration: ending.duration, t_des: ending.t_des, distance, strikes: &m.strikes, end };
        let mut values = [0.0; TERM_COUNT];
        for ((value, term), integral) in values.iter_mut().zip(&self.terms).zip(&m.integrals) {
            *value = term.value(*integral, &walk);
        }
        let mut t = Terms {
            values,
            total: 0.0,
            metabolic_energy: m.integral(CostOfTransport::KEY),
            step_speeds: speed::step_speeds(&m.strikes, end).iter().map(|s| s.1).collect(),
            parts: Vec::new(),
            gait: None,
        };
        if !self.measures.is_empty() {
            self.scone_terms(model, m, ending, &mut t);
        }
        t.total = self.total(&t.values, ending.diverged);
        if ending.diverged {
            defined_after_divergence(&mut t);
        }
        t
    }
}

/// A diverged rollout's terms, each given a defined value (0 for what the non-finite state
/// made NaN or infinite, and no step speeds that are not numbers) once J, the penalty, has
/// been formed from them: summary.yaml, history.csv and the progress line then never show a
/// NaN, and J is what it was.
fn defined_after_divergence(t: &mut Terms) {
    for v in t.values.iter_mut().chain(std::iter::once(&mut t.metabolic_energy)) {
        if !v.is_finite() {
            *v = 0.0;
        }
    }
    t.step_speeds.retain(|s| s.is_finite());
    for v in t.parts.iter_mut() {
        if !v.is_finite() {
            *v = 0.0;
        }
    }
}


// ---------------------------------------------------------------- SCONE's measures

/// The terms that carry SCONE's measures, by kind (`scone_carrier`).
const SCONE_CARRIERS: [&str; 4] = [Speed::KEY, LigamentInjury::KEY, HeadAcceleration::KEY, Effort::KEY];

/// The term that carries a SCONE measure, by the kind of its first item.
fn scone_carrier(kind: Option<&measures::Kind>) -> &'static str {
    match kind {
        Some(measures::Kind::Gait(_)) => Speed::KEY,
        Some(measures::Kind::DofLimit { .. }) => LigamentInjury::KEY,
        Some(measures::Kind::Body { .. }) => HeadAcceleration::KEY,
        _ => Effort::KEY,
    }
}

impl Objective {
    /// SCONE's measures into `t`: each measure's weighted result in `parts`, and by kind
    /// the speed term (the gait measures' sum over their weight), the ligament, head and
    /// effort terms (their kind's weighted sums, weight 1), so that J = the parts' sum.
    fn scone_terms(&self, model: &Model, m: &Measures, ending: &Ending, t: &mut Terms) {
        let (parts, gait) = measures::results(model, &self.measures, &m.scone, ending.t_des.max(ending.duration), ending.fell);
        let mut sums = [0.0; TERM_COUNT];
        for (part, measure) in parts.iter().zip(&self.measures) {
            sums[position(scone_carrier(measure.items.first().map(|i| &i.1)))] += part;
        }
        let (speed, effort, w_speed) = (position(Speed::KEY), position(Effort::KEY), self.speed().weight);
        for key in SCONE_CARRIERS {
            t.values[position(key)] = sums[position(key)];
        }
        t.values[speed] = if w_speed > 0.0 { sums[speed] / w_speed } else { 0.0 };
        t.values[effort] = sums[effort] + if w_speed > 0.0 { 0.0 } else { sums[speed] };
        t.parts = parts;
        t.gait = gait;
    }
}

#[cfg(test)]
mod tests {
    use super::{Ending, Measures, Objective, ObjectiveSpec, KEYS};

    /// A rollout that diverged with NaN in its integrals reports every term as a number and
    /// keeps the penalty J (issue 35 item 5).
    #[test]
    fn a_diverged_rollout_reports_no_nan() {
        let model = crate::model::compile::embedded_default_model();
        let obj = Objective::compile(&model, "t.yaml", &ObjectiveSpec::default()).unwrap();
        let mut m = Measures::new(8);
        m.strikes.push((0.0, 0.0));
        m.integrals.iter_mut().for_each(|v| *v = f64::NAN);
        let ending = |diverged| Ending { end: (0.01, f64::NAN), duration: 0.01, t_des: 30.0, fell: true, diverged };
        let t = obj.terms(&model, &m, &ending(true));
        assert!(t.values.iter().all(|v| v.is_finite()) && t.metabolic_energy.is_finite(), "{:?} ({KEYS:?})", t.values);
        assert!(t.step_speeds.iter().all(|v| v.is_finite()));
        // J is the one the raw terms give: not finite, so the worst
        assert_eq!(t.total, obj.worst());
        // a rollout that did not diverge keeps what it measured (a NaN there is a defect to see)
        assert!(obj.terms(&model, &m, &ending(false)).values.iter().any(|v| v.is_nan()));
    }
}
