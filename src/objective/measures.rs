//! `measures`: SCONE's own measures, computed as SCONE 2.4.4 computes them, for scenarios
//! read from `.scone` files (docs/scone.md, "SCONE's objective"). J is the sum of the listed
//! measures' weighted results and every measure is reported by its SCONE name, so J and its
//! parts can be read beside what `sconecmd` prints. Sources, all in tgeijten/scone-core
//! src/sconelib/scone/: measures/GaitMeasure.cpp, EffortMeasure.cpp, DofLimitMeasure.cpp,
//! BodyMeasure.cpp, RangePenalty.h, Measure.cpp; core/Statistic.h; sampling in
//! sconeopensim3/ModelOpenSim3.cpp AdvanceSimulationTo (after every control step, from the
//! first step on, the step that ends the rollout included).

use super::cost_of_transport::{slow_twitch_fractions, CotSpec, SPECIFIC_TENSION};
use super::{out_of_range, Objective};
use crate::engine::{body_point, center_of_mass, point_acceleration, State};
use crate::error::InputError;
use crate::model::Model;
use nalgebra::Vector2;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct MeasureSpec {
    /// SCONE's measure name, as reported.
    pub(crate) name: Spanned<String>,
    /// Default 1. A composite's weight multiplies its children's.
    pub(crate) weight: Option<f64>,
    pub(crate) gait: Option<GaitSpec>,
    pub(crate) effort: Option<EffortMeasureSpec>,
    pub(crate) dof_limit: Option<DofLimitSpec>,
    pub(crate) body: Option<BodyMeasureSpec>,
    /// A CompositeMeasure: the weighted sum of these (nested ones flatten into this part).
    pub(crate) measures: Option<Vec<MeasureSpec>>,
}

/// SCONE's GaitMeasure; its termination_height is the simulation's `fall_height`.
#[derive(Debug, Deserialize, Clone, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct GaitSpec {
    /// m/s; defaults 0 and 299792458 (SCONE's).
    pub(crate) min_velocity: Option<f64>,
    pub(crate) max_velocity: Option<f64>,
    /// Leg load (body weights) at which a leg is in contact; default 0.1.
    pub(crate) load_threshold: Option<f64>,
    /// s; a new contact sooner than this after the last step is not a step; default 0.1.
    pub(crate) min_step_duration: Option<f64>,
    /// Steps left out of the score at the start; default 2.
    pub(crate) initiation_steps: Option<u32>,
    /// Floor of the velocity normaliser (m/s); default 0.1.
    pub(crate) min_norm_velocity: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct EffortMeasureSpec {
    /// `total_force` (1 + the summed muscle forces, N) or `uchida2016` (metabolic power, W).
    pub(crate) measure: Spanned<String>,
    /// The integral over body mass and max(min_distance, |centre-of-mass displacement|)
    /// instead of the time average; default false.
    pub(crate) cost_of_transport: Option<bool>,
    /// m; default 1.
    pub(crate) min_distance: Option<f64>,
    /// uchida2016 only: Pa (SCONE's default 0.25e6) and slow-twitch fractions by muscle.
    pub(crate) specific_tension: Option<f64>,
    #[serde(default)]
    pub(crate) slow_twitch: HashMap<Spanned<String>, f64>,
}

/// SCONE's DofLimitMeasure on the coordinate's limit (ligament) moment.
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct DofLimitSpec {
    pub(crate) coordinate: Spanned<String>,
    /// Factors of the squared and absolute limit moment; default 0.
    pub(crate) squared_force_penalty: Option<f64>,
    pub(crate) abs_force_penalty: Option<f64>,
}

/// SCONE's BodyMeasure with an acceleration range: the time average of the penalty of the
/// point's acceleration along `direction` outside [min, max] (m/s^2).
#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct BodyMeasureSpec {
    pub(crate) body: Spanned<String>,
    /// Point in the body's frame (m); default its origin.
    pub(crate) offset: Option<[f64; 2]>,
    pub(crate) direction: [f64; 2],
    pub(crate) min: f64,
    pub(crate) max: f64,
    pub(crate) squared_penalty: Option<f64>,
    pub(crate) abs_penalty: Option<f64>,
}

/// One SCONE measure: its name, weight and the weighted items it sums.
#[derive(Debug, Clone)]
pub struct Measure {
    pub name: String,
    pub(crate) weight: f64,
    pub(crate) items: Vec<(f64, Kind)>,
}

#[derive(Debug, Clone)]
pub(crate) enum Kind {
    Gait(Gait),
    Effort { total_force: bool, cost_of_transport: bool, min_distance: f64 },
    DofLimit { coordinate: usize, squared: f64, abs: f64 },
    Body { segment: usize, local: Vector2<f64>, direction: Vector2<f64>, range: [f64; 2], squared: f64, abs: f64 },
}

#[derive(Debug, Clone)]
pub(crate) struct Gait {
    velocity: [f64; 2],
    load_threshold: f64,
    min_step_duration: f64,
    initiation_steps: i64,
    min_norm_velocity: f64,
    /// SCONE's base bodies: the legs' foot bodies (right, left).
    feet: [usize; 2],
}

/// What a uchida2016 effort measure sets in the objective's metabolic model.
pub(crate) struct Metabolics {
    pub(crate) specific_tension: f64,
    pub(crate) slow_twitch: Vec<f64>,
}

type R<T> = Result<T, InputError>;

/// Compile the listed measures (SCONE's top-level measures, each a reported part).
pub(crate) fn compile(model: &Model, file: &str, specs: &[MeasureSpec]) -> R<(Vec<Measure>, Option<Metabolics>)> {
    let mut out = Vec::new();
    let mut metabolics = None;
    for (i, s) in specs.iter().enumerate() {
        let weight = finite(file, s, s.weight.unwrap_or(1.0), &format!("objective.measures[{i}].weight"))?;
        let mut items = Vec::new();
        flatten(model, file, s, 1.0, &format!("objective.measures[{i}]"), &mut items, &mut metabolics)?;
        out.push(Measure { name: s.name.value.clone(), weight, items });
    }
    if let Some(d) = (0..out.len()).find(|&i| out[..i].iter().any(|m| m.name == out[i].name)) {
        return Err(InputError::new(file, Some(specs[d].name.referenced.line()), "objective.measures", format!("the name `{}` is used twice", out[d].name)));
    }
    Ok((out, metabolics))
}

fn finite(file: &str, s: &MeasureSpec, v: f64, field: &str) -> R<f64> {
    if v.is_finite() { Ok(v) } else { Err(InputError::new(file, Some(s.name.referenced.line()), field, "must be a finite number")) }
}

fn flatten(model: &Model, file: &str, s: &MeasureSpec, scale: f64, field: &str, items: &mut Vec<(f64, Kind)>,
    metabolics: &mut Option<Metabolics>) -> R<()> {
    let line = Some(s.name.referenced.line());
    let given = [s.gait.is_some(), s.effort.is_some(), s.dof_limit.is_some(), s.body.is_some(), s.measures.is_some()];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(InputError::new(file, line, field, "give exactly one of gait, effort, dof_limit, body or measures"));
    }
    if let Some(children) = &s.measures {
        for (j, c) in children.iter().enumerate() {
            let w = finite(file, c, c.weight.unwrap_or(1.0), &format!("{field}.measures[{j}].weight"))?;
            flatten(model, file, c, scale * w, &format!("{field}.measures[{j}]"), items, metabolics)?;
        }
        return Ok(());
    }
    let err = |f: &str, msg: String| InputError::new(file, line, format!("{field}.{f}"), msg);
    let kind = if let Some(g) = &s.gait {
        Kind::Gait(gait(model, g).map_err(|(f, m)| err(f, m))?)
    } else if let Some(e) = &s.effort {
        effort(model, file, e, &format!("{field}.effort"), metabolics)?
    } else if let Some(d) = &s.dof_limit {
        let coordinate = model.coordinate_index(&d.coordinate.value).ok_or_else(|| InputError::new(file, Some(d.coordinate.referenced.line()),
            format!("{field}.dof_limit.coordinate"), format!("model {} has no coordinate `{}`", model.name, d.coordinate.value)))?;
        Kind::DofLimit { coordinate, squared: d.squared_force_penalty.unwrap_or(0.0), abs: d.abs_force_penalty.unwrap_or(0.0) }
    } else {
        let b = s.body.as_ref().expect("one kind is given");
        body(model, b).map_err(|(f, m)| err(&format!("body.{f}"), m))?
    };
    items.push((scale, kind));
    Ok(())
}

fn gait(model: &Model, g: &GaitSpec) -> Result<Gait, (&'static str, String)> {
    // SCONE's legs of an OpenSim 3 model (Model_Simbody::CreateLegs): the upper leg is the
    // femur and the foot the first child of its first child.
    let foot = |side: &str| {
        let femur = model.body_index(&format!("femur{side}")).ok_or(("gait", format!("model {} has no body femur{side}", model.name)))?;
        model.first_grandchild(femur).ok_or(("gait", format!("femur{side} has no child with a child")))
    };
    let v = [g.min_velocity.unwrap_or(0.0), g.max_velocity.unwrap_or(299792458.0)];
    if !(v[0] <= v[1]) || !v[0].is_finite() {
        return Err(("gait.min_velocity", "must be finite and not above max_velocity".into()));
    }
    let positive = |x: Option<f64>, default: f64, f: &'static str| match x.unwrap_or(default) {
        x if x >= 0.0 && x.is_finite() => Ok(x),
        _ => Err((f, "must be a non-negative number".to_string())),
    };
    Ok(Gait {
        velocity: v,
        load_threshold: positive(g.load_threshold, 0.1, "gait.load_threshold")?,
        min_step_duration: positive(g.min_step_duration, 0.1, "gait.min_step_duration")?,
        initiation_steps: g.initiation_steps.unwrap_or(2) as i64,
        min_norm_velocity: positive(g.min_norm_velocity, 0.1, "gait.min_norm_velocity")?,
        feet: [foot("_r")?, foot("_l")?],
    })
}

fn effort(model: &Model, file: &str, e: &EffortMeasureSpec, field: &str, metabolics: &mut Option<Metabolics>) -> R<Kind> {
    let line = Some(e.measure.referenced.line());
    let total_force = match e.measure.value.as_str() {
        "total_force" => true,
        "uchida2016" => false,
        o => return Err(InputError::new(file, line, format!("{field}.measure"), format!("`{o}`: expected total_force or uchida2016"))),
    };
    if !total_force {
        if metabolics.is_some() {
            return Err(InputError::new(file, line, format!("{field}.measure"), "only one uchida2016 effort measure is supported"));
        }
        let tension = e.specific_tension.unwrap_or(SPECIFIC_TENSION);
        if !(tension > 0.0 && tension.is_finite()) {
            return Err(InputError::new(file, line, format!("{field}.specific_tension"), "must be positive"));
        }
        let cot = CotSpec { weight: None, basal_rate: None, slow_twitch: e.slow_twitch.clone(), bhargava_recruitment: None, specific_tension: None };
        *metabolics = Some(Metabolics { specific_tension: tension, slow_twitch: slow_twitch_fractions(model, file, Some(&cot))? });
    }
    let min_distance = e.min_distance.unwrap_or(1.0);
    if !(min_distance > 0.0 && min_distance.is_finite()) {
        return Err(InputError::new(file, line, format!("{field}.min_distance"), "must be positive"));
    }
    Ok(Kind::Effort { total_force, cost_of_transport: e.cost_of_transport.unwrap_or(false), min_distance })
}

fn body(model: &Model, b: &BodyMeasureSpec) -> Result<Kind, (&'static str, String)> {
    let bi = model.body_index(&b.body.value).ok_or(("body", format!("model {} has no body `{}`", model.name, b.body.value)))?;
    let d = Vector2::new(b.direction[0], b.direction[1]);
    if !(d.norm() > 0.0 && d.norm().is_finite()) {
        return Err(("direction", "must be a non-zero vector".into()));
    }
    if !(b.min <= b.max) {
        return Err(("min", "must not exceed max".into()));
    }
    let body = &model.bodies[bi];
    let offset = b.offset.map(|o| Vector2::new(o[0], o[1])).unwrap_or_else(Vector2::zeros);
    // SCONE normalises nothing: its direction is used as given (BodyMeasure::GetPenaltyValue)
    Ok(Kind::Body { segment: body.segment, local: body.origin + body.frame_rot * offset, direction: d, range: [b.min, b.max],
        squared: b.squared_penalty.unwrap_or(0.0), abs: b.abs_penalty.unwrap_or(0.0) })
}

// ---------------------------------------------------------------- sampling

/// SCONE's Statistic with linear interpolation: the trapezoidal integral of the samples
/// from the first one, and its average over their time span (Statistic.h).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Statistic {
    total: f64,
    initial: f64,
    start: f64,
    prev_time: f64,
    prev_value: f64,
    samples: u64,
}

impl Statistic {
    pub(crate) fn add(&mut self, time: f64, value: f64) {
        if self.samples == 0 {
            self.start = time;
            self.prev_time = time;
            self.prev_value = value;
            self.initial = value;
        }
        self.total += (time - self.prev_time) * (self.prev_value + value) / 2.0;
        self.prev_time = time;
        self.prev_value = value;
        self.samples += 1;
    }
    pub(crate) fn total(&self) -> f64 {
        self.total
    }
    pub(crate) fn average(&self) -> f64 {
        match self.samples {
            0 => 0.0,
            _ if self.samples == 1 || self.prev_time == self.start => self.initial,
            _ => self.total / (self.prev_time - self.start),
        }
    }
}

/// A GaitMeasure's steps: (time, length) each, SCONE's GaitMeasure::AddStep.
#[derive(Debug, Clone, Default)]
pub(crate) struct Steps {
    contact: Option<[bool; 2]>,
    previous_distance: f64,
    steps: Vec<(f64, f64)>,
}

/// The measures' running samples over one rollout; allocated once (`Samples::new`).
#[derive(Debug, Clone, Default)]
pub(crate) struct Samples {
    stats: Vec<Statistic>,
    steps: Vec<Steps>,
    com0: Vector2<f64>,
    /// The last sample: time, gait distance and centre of mass.
    last: (f64, f64, Vector2<f64>),
}

/// SCONE's gait distance: the mean of the two rearmost of the centre of mass and the two
/// feet's centres of mass (GaitMeasure::GetGaitDist; the ground origin is at 0).
fn gait_distance(model: &Model, st: &State, com: &Vector2<f64>, feet: &[usize; 2]) -> f64 {
    let foot = |b: usize| body_point(model, st, b, model.bodies[b].com).x;
    let mut d = [com.x, foot(feet[0]), foot(feet[1])];
    d.sort_by(f64::total_cmp);
    (d[0] + d[1]) / 2.0
}

impl Samples {
    /// Empty samples for `measures`, at the rollout's initial state `st`.
    pub(crate) fn new(model: &Model, measures: &[Measure], st: &State, duration: f64) -> Samples {
        let items: Vec<&Kind> = measures.iter().flat_map(|m| m.items.iter().map(|i| &i.1)).collect();
        let com0 = center_of_mass(model, st);
        let steps = items.iter().filter_map(|k| match k {
            Kind::Gait(g) => Some(Steps { contact: None, previous_distance: gait_distance(model, st, &com0, &g.feet),
                steps: Vec::with_capacity((duration * 12.0) as usize + 4) }),
            _ => None,
        }).collect();
        Samples { stats: vec![Statistic::default(); items.len()], steps, com0, last: (0.0, 0.0, com0) }
    }

    /// One sample at the evaluated state `st` (after a control step), whose centre of mass
    /// is `com`; does not allocate while a step list has room (sized for a step every 83 ms).
    pub fn sample(&mut self, model: &Model, obj: &Objective, st: &State, com: Vector2<f64>) {
        let t = st.time;
        let (mut item, mut gait) = (0, 0);
        for m in &obj.measures {
            for (_, kind) in &m.items {
                match kind {
                    Kind::Gait(g) => {
                        let d = gait_distance(model, st, &com, &g.feet);
                        step(&mut self.steps[gait], model, st, g, t, d);
                        self.last.1 = d;
                        gait += 1;
                    }
                    Kind::Effort { total_force, .. } => {
                        let v = if *total_force {
                            1.0 + st.fiber.iter().map(|f| f.tendon_force).sum::<f64>()
                        } else {
                            obj.cost_of_transport().metabolic_power(model, st)
                        };
                        self.stats[item].add(t, v);
                    }
                    Kind::DofLimit { coordinate, squared, abs } => {
                        let m = st.ligament_torque[*coordinate];
                        self.stats[item].add(t, squared * m * m + abs * m.abs());
                    }
                    Kind::Body { segment, local, direction, range, squared, abs } => {
                        let a = direction.dot(&point_acceleration(model, st, *segment, local));
                        let v = out_of_range(a, range[0], range[1]);
                        self.stats[item].add(t, abs * v + squared * v * v);
                    }
                }
                item += 1;
            }
        }
        self.last.0 = t;
        self.last.2 = com;
    }
}

/// GaitMeasure::UpdateMeasure's step detection: a leg whose load reaches the threshold
/// while it did not at the last sample is a new contact, a step when more than
/// min_step_duration after the last step (after 0 for the first). The first sample only
/// records the contacts.
fn step(s: &mut Steps, model: &Model, st: &State, g: &Gait, t: f64, distance: f64) {
    let weight = model.total_mass * model.gravity.norm();
    let now = [st.grf[0].norm() / weight >= g.load_threshold, st.grf[1].norm() / weight >= g.load_threshold];
    let new_contact = match s.contact {
        None => false,
        Some(prev) => (now[0] && !prev[0]) || (now[1] && !prev[1]),
    };
    s.contact = Some(now);
    let since = s.steps.last().map_or(t, |p| t - p.0);
    if new_contact && since > g.min_step_duration {
        s.steps.push((t, distance - s.previous_distance));
        s.previous_distance = distance;
    }
}

/// Outcome of a GaitMeasure: its result, its steps and SCONE's `step_velocity` (the counted
/// steps' length over their time, with the time left after a fall).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GaitOutcome {
    pub(crate) result: f64,
    pub step_count: usize,
    pub(crate) step_velocity: f64,
}

/// GaitMeasure::ComputeResult after the rollout ended at `end` (s) of `duration`, `fell`
/// when by termination.
fn gait_result(g: &Gait, s: &Steps, last: (f64, f64), duration: f64, fell: bool) -> GaitOutcome {
    let mut steps = s.steps.clone();
    steps.push((last.0, last.1 - s.previous_distance));
    let n = steps.len() as i64;
    let start = (n - g.initiation_steps).clamp(0, g.initiation_steps);
    let vn = g.velocity[0].abs().min(g.velocity[1].abs()).max(g.min_norm_velocity);
    let (mut measure, mut time, mut length) = (0.0, 0.0, 0.0);
    for (i, &(t, len)) in steps.iter().enumerate() {
        let dt = if i > 0 { t - steps[i - 1].0 } else { t };
        // a final step at the time of the last one has no duration (SCONE divides by it)
        if i as i64 >= start && dt > 0.0 {
            let penalty = out_of_range(len / dt, g.velocity[0], g.velocity[1]);
            measure += dt * (1.0 - penalty / vn).clamp(-1.0, 1.0);
            time += dt;
            length += len;
        }
    }
    if last.0 < duration && fell {
        time += duration - last.0;
    }
    // SCONE reports the counted length over the time including the fall's remainder
    let step_velocity = if time > 0.0 { length / time } else { 0.0 };
    GaitOutcome { result: if time > 0.0 { 1.0 - measure / time } else { 1.0 }, step_count: steps.len(), step_velocity }
}

/// Every measure's weighted result in order, and the first GaitMeasure's outcome.
pub(crate) fn results(model: &Model, measures: &[Measure], s: &Samples, duration: f64, fell: bool) -> (Vec<f64>, Option<GaitOutcome>) {
    let (mut item, mut gait) = (0, 0);
    let mut outcome = None;
    let parts = measures.iter().map(|m| {
        let mut sum = 0.0;
        for (w, kind) in &m.items {
            let r = match kind {
                Kind::Gait(g) => {
                    let o = gait_result(g, &s.steps[gait], (s.last.0, s.last.1), duration, fell);
                    outcome.get_or_insert(o);
                    gait += 1;
                    o.result
                }
                Kind::Effort { cost_of_transport: true, min_distance, .. } => {
                    s.stats[item].total() / (model.total_mass * (s.last.2.x - s.com0.x).abs().max(*min_distance))
                }
                _ => s.stats[item].average(),
            };
            sum += w * r;
            item += 1;
        }
        m.weight * sum
    }).collect();
    (parts, outcome)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistic_is_the_trapezoid_from_the_first_sample() {
        // v(t) = t^2 sampled at 1, 2, 3: trapezoid (1+4)/2 + (4+9)/2 = 9 over 2 s
        let mut s = Statistic::default();
        for t in [1.0, 2.0, 3.0] {
            s.add(t, t * t);
        }
        assert_eq!(s.total(), 9.0);
        assert_eq!(s.average(), 4.5);
        let mut one = Statistic::default();
        one.add(0.5, 7.0);
        assert_eq!((one.total(), one.average()), (0.0, 7.0), "one sample: its value");
        assert_eq!(Statistic::default().average(), 0.0);
    }

    fn gait(v: [f64; 2]) -> Gait {
        Gait { velocity: v, load_threshold: 0.1, min_step_duration: 0.1, initiation_steps: 2, min_norm_velocity: 0.1, feet: [0, 0] }
    }

    #[test]
    fn gait_result_follows_scone_by_hand() {
        // four steps of 0.5 s and 0.6 m recorded, the rollout ending 0.25 s and 0.1 m later
        let s = Steps { contact: None, previous_distance: 2.4, steps: vec![(0.5, 0.6), (1.0, 0.6), (1.5, 0.6), (2.0, 0.6)] };
        let g = gait([1.0, 1.5]);
        // with the final step (2.25 s, 0.1 m): 5 steps, steps 2.. count (start = clamp(5 - 2, 0, 2) = 2)
        let o = gait_result(&g, &s, (2.25, 2.5), 10.0, false);
        assert_eq!(o.step_count, 5);
        // step velocities 1.2, 1.2, 0.4: penalties 0, 0, 0.6; v_n = 1; q = 1, 1, 0.4
        let measure = 0.5 + 0.5 + 0.25 * 0.4;
        assert!((o.result - (1.0 - measure / 1.25)).abs() < 1e-15, "{o:?}");
        assert!((o.step_velocity - 1.3 / 1.25).abs() < 1e-15);
        // after a fall the time left to the duration counts with q = 0
        let fell = gait_result(&g, &s, (2.25, 2.5), 10.0, true);
        assert!((fell.result - (1.0 - measure / (1.25 + 7.75))).abs() < 1e-15, "{fell:?}");
        assert!((fell.step_velocity - 1.3 / 9.0).abs() < 1e-15, "SCONE's step_velocity counts the fall's time: {fell:?}");
        // a step much too fast is penalised beyond zero (q down to -1)
        let fast = Steps { contact: None, previous_distance: 5.0, steps: vec![(0.5, 5.0)] };
        let o = gait_result(&gait([1.0, 1.0]), &fast, (0.5, 5.0), 0.5, false);
        assert_eq!((o.step_count, o.result), (2, 2.0), "a zero-length final step is left out");
    }
}
