//! The objective of Ong et al. 2019 (eq. 6-12) and SCONE-style optional terms, measured
//! during a rollout. J = w_cot J_cot + w_spd J_spd + w_inj J_inj + w_head J_head (+ effort).
//! Constants and choices are in docs/objective.md.

use crate::engine::{point_acceleration, State};
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;

// ---------------------------------------------------------------- scenario block

#[derive(Debug, Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub struct ObjectiveSpec {
    pub cost_of_transport: Option<CotSpec>,
    pub speed: Option<SpeedSpec>,
    pub ligament_injury: Option<InjurySpec>,
    pub head_acceleration: Option<HeadSpec>,
    pub effort: Option<EffortSpec>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct InjurySpec {
    pub weight: f64,
    /// Time average instead of the integral (SCONE's DofLimitMeasure); default false.
    pub average: Option<bool>,
    /// Only the ligaments of these coordinates; default all.
    pub coordinates: Option<Vec<Spanned<String>>>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct CotSpec {
    pub weight: Option<f64>,
    /// Basal rate coefficient (W/kg of body mass); OpenSim default 1.2.
    pub basal_rate: Option<f64>,
    /// Fraction of slow-twitch fibers by muscle name without side; default 0.5.
    #[serde(default)]
    pub slow_twitch: HashMap<Spanned<String>, f64>,
    /// Orderly recruitment, slow fibers first (Bhargava et al. 2004, as Uchida et al. 2016,
    /// OpenSim's UchidaUmbergerMuscleMetabolics and SCONE's Uchida2016 measure); default true.
    pub bhargava_recruitment: Option<bool>,
    /// Pa, for muscle mass = F_max / tension * density * l_opt; default 0.25e6 (OpenSim).
    pub specific_tension: Option<f64>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct SpeedSpec {
    pub weight: Option<f64>,
    /// m/s; absent = unbounded.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// SCONE's GaitMeasure penalty per step: clamp(1 - violation / v_n, -1, 1) with
    /// v_n = max(min(|min|, |max|), 0.1), instead of max(0, 1 - violation); default false.
    pub scone: Option<bool>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct HeadSpec {
    pub weight: Option<f64>,
    /// Allowed |a_x| and |a_y| in units of g (Ong 2019: 0.25 and 0.5).
    pub limit_x: Option<f64>,
    pub limit_y: Option<f64>,
    /// `g` (default) or `m/s2` (SCONE's BodyMeasure), for the limits and the penalty.
    pub unit: Option<Spanned<String>>,
    /// Time average instead of the integral (SCONE's RangePenalty mode average); default false.
    pub average: Option<bool>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub struct EffortSpec {
    pub weight: f64,
    /// Mean over time of the sum over muscles of activation^exponent (SCONE's effort); default 3.
    pub exponent: Option<f64>,
    /// `activation` (default: sum of activation^exponent) or `total_force` (SCONE's
    /// TotalForce: 1 + the sum of muscle forces, N).
    pub measure: Option<Spanned<String>>,
    /// Divide the integral by body mass and max(1 m, distance) instead of taking the time
    /// average (SCONE's use_cost_of_transport); default false.
    pub cost_of_transport: Option<bool>,
}

// ---------------------------------------------------------------- compiled objective

#[derive(Debug, Clone)]
pub struct Objective {
    pub w_cot: f64,
    pub w_speed: f64,
    pub w_injury: f64,
    pub w_head: f64,
    pub w_effort: f64,
    pub effort_exponent: f64,
    pub speed_min: f64,
    pub speed_max: f64,
    /// g-multiples.
    pub head_limit: [f64; 2],
    pub basal_rate: f64,
    /// Per muscle: mass (kg) and slow-twitch fraction.
    pub muscle_mass: Vec<f64>,
    pub slow_twitch: Vec<f64>,
    pub bhargava_recruitment: bool,
    pub speed_scone: bool,
    pub injury_average: bool,
    /// Per coordinate: whether its ligament torque counts in the injury term.
    pub injury_coordinates: Vec<bool>,
    /// m/s^2 per unit of the head limits and penalty (g, or 1 for m/s^2).
    pub head_unit: f64,
    pub head_average: bool,
    pub effort_total_force: bool,
    pub effort_cot: bool,
}

/// OpenSim Umberger2010MuscleMetabolicsProbe defaults: specific tension and density.
pub const SPECIFIC_TENSION: f64 = 0.25e6;
pub const MUSCLE_DENSITY: f64 = 1059.7;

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

    /// Ong 2019 defaults for every absent term.
    pub fn compile(model: &Model, file: &str, spec: &ObjectiveSpec) -> Result<Objective, InputError> {
        let bad = |field: &str, msg: &str| InputError::new(file, None, format!("objective.{field}"), msg.to_string());
        let nonneg = |v: f64, field: &str| if v >= 0.0 && v.is_finite() { Ok(v) } else { Err(bad(field, "must be a non-negative number")) };
        let cot = spec.cost_of_transport.clone();
        let speed = spec.speed.clone();
        let head = spec.head_acceleration.clone();
        let mut slow_twitch = vec![0.5; model.muscles.len()];
        if let Some(c) = &cot {
            for (k, v) in &c.slow_twitch {
                if !(0.0..=1.0).contains(v) {
                    return Err(InputError::new(file, Some(k.referenced.line()), format!("objective.cost_of_transport.slow_twitch.{}", k.value), "must be within [0, 1]"));
                }
                let mut found = false;
                for (i, m) in model.muscles.iter().enumerate() {
                    if m.name == k.value || m.name.strip_suffix("_r").or(m.name.strip_suffix("_l")) == Some(k.value.as_str()) {
                        slow_twitch[i] = *v;
                        found = true;
                    }
                }
                if !found {
                    return Err(InputError::new(file, Some(k.referenced.line()), "objective.cost_of_transport.slow_twitch",
                        format!("model {} has no muscle `{}`", model.name, k.value)));
                }
            }
        }
        let o = Objective {
            w_cot: nonneg(cot.as_ref().and_then(|c| c.weight).unwrap_or(1.0), "cost_of_transport.weight")?,
            w_speed: nonneg(speed.as_ref().and_then(|s| s.weight).unwrap_or(10000.0), "speed.weight")?,
            w_injury: nonneg(spec.ligament_injury.as_ref().map(|w| w.weight).unwrap_or(0.1), "ligament_injury.weight")?,
            w_head: nonneg(head.as_ref().and_then(|h| h.weight).unwrap_or(0.25), "head_acceleration.weight")?,
            w_effort: nonneg(spec.effort.as_ref().map(|e| e.weight).unwrap_or(0.0), "effort.weight")?,
            effort_exponent: spec.effort.as_ref().and_then(|e| e.exponent).unwrap_or(3.0),
            speed_min: speed.as_ref().and_then(|s| s.min).unwrap_or(f64::NEG_INFINITY),
            speed_max: speed.as_ref().and_then(|s| s.max).unwrap_or(f64::INFINITY),
            head_limit: [nonneg(head.as_ref().and_then(|h| h.limit_x).unwrap_or(0.25), "head_acceleration.limit_x")?,
                nonneg(head.as_ref().and_then(|h| h.limit_y).unwrap_or(0.5), "head_acceleration.limit_y")?],
            basal_rate: nonneg(cot.as_ref().and_then(|c| c.basal_rate).unwrap_or(1.2), "cost_of_transport.basal_rate")?,
            muscle_mass: {
                let tension = cot.as_ref().and_then(|c| c.specific_tension).unwrap_or(SPECIFIC_TENSION);
                if !(tension > 0.0 && tension.is_finite()) {
                    return Err(bad("cost_of_transport.specific_tension", "must be positive"));
                }
                model.muscles.iter().map(|m| m.max_isometric_force / tension * MUSCLE_DENSITY * m.optimal_fiber_length).collect()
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
        };
        if !(o.speed_min <= o.speed_max) {
            return Err(bad("speed", "min must not exceed max"));
        }
        Ok(o)
    }
}

fn injury_coordinates(model: &Model, file: &str, spec: Option<&InjurySpec>) -> Result<Vec<bool>, InputError> {
    let Some(list) = spec.and_then(|s| s.coordinates.as_ref()) else { return Ok(vec![true; model.ndof()]) };
    let mut on = vec![false; model.ndof()];
    for c in list {
        let i = model.coordinate_index(&c.value).ok_or_else(|| InputError::new(file, Some(c.referenced.line()),
            "objective.ligament_injury.coordinates", format!("model {} has no coordinate `{}`", model.name, c.value)))?;
        on[i] = true;
    }
    Ok(on)
}

fn head_unit(model: &Model, file: &str, spec: Option<&HeadSpec>) -> Result<f64, InputError> {
    match spec.and_then(|h| h.unit.as_ref()) {
        None => Ok(model.gravity.norm()),
        Some(u) if u.value == "g" => Ok(model.gravity.norm()),
        Some(u) if u.value == "m/s2" => Ok(1.0),
        Some(u) => Err(InputError::new(file, Some(u.referenced.line()), "objective.head_acceleration.unit", format!("`{}`: expected g or m/s2", u.value))),
    }
}

fn effort_measure(file: &str, spec: Option<&EffortSpec>) -> Result<bool, InputError> {
    match spec.and_then(|e| e.measure.as_ref()) {
        None => Ok(false),
        Some(m) if m.value == "activation" => Ok(false),
        Some(m) if m.value == "total_force" => Ok(true),
        Some(m) => Err(InputError::new(file, Some(m.referenced.line()), "objective.effort.measure", format!("`{}`: expected activation or total_force", m.value))),
    }
}

// ---------------------------------------------------------------- metabolics

/// Fraction of the active fibers that are slow-twitch at excitation `u` when slow fibers are
/// recruited first (Bhargava et al. 2004): at low excitation nearly all active fibers are
/// slow, at full excitation the muscle's own fraction `slow`.
#[inline]
pub fn recruited_slow_fraction(slow: f64, u: f64) -> f64 {
    if u <= 0.0 {
        return 1.0;
    }
    let (sin, cos) = (0.5 * std::f64::consts::PI * u.min(1.0)).sin_cos();
    let us = slow * sin;
    let uf = (1.0 - slow) * (1.0 - cos);
    us / (us + uf)
}

/// Metabolic power of one muscle (W): Umberger et al. 2003 as in OpenSim's
/// Umberger2010MuscleMetabolicsProbe, with the modifications of Uchida et al. 2016
/// (lengthening heat 4 alpha_S,ST as in Umberger 2003, negative mechanical work included,
/// total power not negative), then the 1 W/kg minimum heat rate.
///
/// `u` excitation, `a` activation, `l` fiber length / l_opt, `v` fiber velocity in
/// l_opt/s (lengthening positive), `f_iso` active force-length multiplier, `f_active`
/// active fiber force (N), `v_fiber` fiber velocity (m/s), `vmax` in l_opt/s.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn umberger_power(mass: f64, slow: f64, u: f64, a: f64, l: f64, v: f64, f_iso: f64, f_active: f64, v_fiber: f64, vmax: f64) -> f64 {
    const S: f64 = 1.5; // aerobic
    let big_a = if u > a { u } else { 0.5 * (u + a) };
    let h_am = 128.0 * (1.0 - slow) + 25.0;
    let am = S * big_a.powf(0.6) * if l <= 1.0 { h_am } else { 0.4 * h_am + 0.6 * h_am * f_iso };
    let alpha_ft = 153.0 / vmax;
    let alpha_st = 100.0 / (vmax / 2.5);
    let mut sl = if v <= 0.0 {
        let st = (-alpha_st * v).min(100.0);
        let ft = -alpha_ft * v;
        S * big_a * big_a * (st * slow + ft * (1.0 - slow))
    } else {
        S * big_a * 4.0 * alpha_st * v
    };
    if l > 1.0 {
        sl *= f_iso;
    }
    let w = -f_active.max(0.0) * v_fiber / mass;
    // Uchida 2016 / OpenSim: the total may not be negative; raise the heat to make it zero
    if am + sl + w < 0.0 {
        sl = -am - w;
    }
    let heat = (am + sl).max(1.0);
    ((heat + w) * mass).max(0.0)
}

// ---------------------------------------------------------------- measurement

/// Accumulators over a rollout.
#[derive(Debug, Clone, Default)]
pub struct Measures {
    pub metabolic_energy: f64,
    pub ligament_integral: f64,
    pub head_integral: f64,
    pub effort_integral: f64,
    /// (time, centre-of-mass x) at the start and at every foot strike.
    pub strikes: Vec<(f64, f64)>,
}

impl Measures {
    pub fn new(capacity: usize) -> Measures {
        Measures { strikes: Vec::with_capacity(capacity), ..Default::default() }
    }

    /// Add one step of length `dt` at the evaluated state `st` (excitations set).
    pub fn accumulate(&mut self, model: &Model, obj: &Objective, st: &State, dt: f64) {
        let mut power = obj.basal_rate * model.total_mass;
        let mut effort = 0.0;
        for (i, m) in model.muscles.iter().enumerate() {
            let f = &st.fiber[i];
            let lopt = m.optimal_fiber_length;
            let a = st.activation[i];
            let f_active = m.max_isometric_force * a * f.active_fl * f.force_velocity;
            let u = st.excitation[i];
            let slow = if obj.bhargava_recruitment { recruited_slow_fraction(obj.slow_twitch[i], u) } else { obj.slow_twitch[i] };
            power += umberger_power(obj.muscle_mass[i], slow, u, a, st.fiber_length[i] / lopt,
                f.fiber_velocity / lopt, f.active_fl, f_active, f.fiber_velocity, m.params.max_contraction_velocity);
            if obj.w_effort > 0.0 {
                effort += if obj.effort_total_force { f.tendon_force * m.max_isometric_force } else { a.powf(obj.effort_exponent) };
            }
        }
        self.metabolic_energy += power * dt;
        // SCONE's TotalForce effort is 1 + the summed muscle forces
        self.effort_integral += if obj.effort_total_force { (1.0 + effort) * dt } else { effort * dt };
        let t2: f64 = (0..model.ndof()).filter(|j| obj.injury_coordinates[*j]).map(|j| st.ligament_torque[j] * st.ligament_torque[j]).sum();
        self.ligament_integral += t2 * dt;
        if let Some((seg, p)) = &model.head_point {
            // in units of g (or m/s^2), like the limits: J_head is in g^2 s (docs/objective.md)
            let acc = point_acceleration(model, st, *seg, p) / obj.head_unit;
            let ex = out_of_range(acc.x, -obj.head_limit[0], obj.head_limit[0]);
            let ey = out_of_range(acc.y, -obj.head_limit[1], obj.head_limit[1]);
            self.head_integral += (ex * ex + ey * ey) * dt;
        }
    }
}

/// Ong 2019 eq. 10: distance of x outside [lo, hi] (0 inside).
#[inline]
pub fn out_of_range(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo { lo - x } else if x > hi { x - hi } else { 0.0 }
}

/// Terms of J for one rollout.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Terms {
    pub cost_of_transport: f64,
    pub speed: f64,
    pub ligament_injury: f64,
    pub head_acceleration: f64,
    pub effort: f64,
    pub total: f64,
    /// Gross metabolic energy (J) and the distance (m) it is divided by.
    pub metabolic_energy: f64,
    pub distance: f64,
    /// Step speeds (m/s) between successive foot strikes.
    pub step_speeds: Vec<f64>,
}

/// J_spd (Ong 2019 eq. 9-10 with t_des as normaliser): 1 - sum_s (t_s / t_des) v_pen,s,
/// v_pen = max(0, 1 - out_of_range(v_s)). `marks` are (time, com x) at the start and at each
/// foot strike; the stretch after the last strike is a step too. After a fall the rest of
/// t_des counts as a step with v_pen = 0.
pub fn speed_term(marks: &[(f64, f64)], end: (f64, f64), t_des: f64, vmin: f64, vmax: f64) -> (f64, Vec<f64>) {
    let steps = step_speeds(marks, end);
    let sum: f64 = steps.iter().map(|(dt, v)| dt / t_des * (1.0 - out_of_range(*v, vmin, vmax)).max(0.0)).sum();
    ((1.0 - sum).clamp(0.0, 1.0), steps.iter().map(|s| s.1).collect())
}

/// (duration, mean speed) of every step between successive marks, the stretch to `end`
/// included.
fn step_speeds(marks: &[(f64, f64)], end: (f64, f64)) -> Vec<(f64, f64)> {
    let mut pts: Vec<(f64, f64)> = marks.to_vec();
    if pts.last().map(|p| end.0 - p.0 > 1e-9).unwrap_or(true) {
        pts.push(end);
    }
    pts.windows(2).filter(|w| w[1].0 - w[0].0 > 0.0).map(|w| (w[1].0 - w[0].0, (w[1].1 - w[0].1) / (w[1].0 - w[0].0))).collect()
}

/// SCONE's GaitMeasure (docs/scone.md): 1 - sum_s dt_s q_s / (sum_s dt_s + fall time), with
/// q = clamp(1 - violation / v_n, -1, 1), v_n = max(min(|v_min|, |v_max|), 0.1); the time
/// left to t_des after a fall counts with q = 0.
pub fn scone_speed_term(marks: &[(f64, f64)], end: (f64, f64), t_des: f64, vmin: f64, vmax: f64) -> (f64, Vec<f64>) {
    let vn = vmin.abs().min(vmax.abs()).max(0.1);
    let steps = step_speeds(marks, end);
    let sum: f64 = steps.iter().map(|(dt, v)| dt * (1.0 - out_of_range(*v, vmin, vmax) / vn).clamp(-1.0, 1.0)).sum();
    let total: f64 = steps.iter().map(|s| s.0).sum();
    let fall = (t_des - total).max(0.0);
    (if total + fall > 0.0 { 1.0 - sum / (total + fall) } else { 1.0 }, steps.iter().map(|s| s.1).collect())
}

impl Objective {
    /// Combine the accumulated measures into J. `duration` is the time walked (fall or end),
    /// `t_des` the scenario duration, `distance` the forward displacement of the centre of mass.
    pub fn terms(&self, model: &Model, m: &Measures, end: (f64, f64), duration: f64, t_des: f64) -> Terms {
        let distance = end.1 - m.strikes.first().map(|s| s.1).unwrap_or(end.1);
        // An average speed below 0.1 m/s is scored as 0.1 m/s, so standing still or walking
        // backwards cannot make the cost of transport small or negative.
        let d_eff = distance.max(0.1 * duration).max(1e-3);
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
            distance,
            step_speeds: speeds,
        };
        t.total = self.w_cot * t.cost_of_transport + self.w_speed * t.speed + self.w_injury * t.ligament_injury
            + self.w_head * t.head_acceleration + self.w_effort * t.effort;
        if !t.total.is_finite() {
            t.total = self.worst();
        }
        t
    }
}
