//! Gait analysis of a simulated walk, the way a gait lab reports one: events from the
//! vertical ground reaction, cycle-normalised curves with mean and SD, spatio-temporal
//! numbers, Ong et al. 2019's discrete measures, and comparison with Schwartz et al. 2008.
//! Conventions and definitions are in docs/analysis.md.

pub mod asymmetry;
pub(crate) mod convergence_plot;
pub mod frames;
pub mod induced;
pub mod induced_cycles;
pub(crate) mod induced_output;
pub(crate) mod normative;
pub(crate) mod output;
pub(crate) mod paper;
pub(crate) mod plot;
pub mod spread;
pub mod static_opt;

use crate::error::InputError;
use crate::io::read_numeric_csv;
use crate::model::Model;
use normative::Group;
use serde_json::{json, Value};
use std::collections::HashMap;

/// Curve names in output order.
pub(crate) const CURVE_NAMES: [&str; 9] = ["hip_flexion", "knee_flexion", "ankle_dorsiflexion", "pelvic_tilt", "hip_extension_moment",
    "knee_extension_moment", "ankle_plantarflexion_moment", "grf_horizontal", "grf_vertical"];

pub(crate) fn curve_unit(name: &str) -> &'static str {
    if name.ends_with("moment") { "N m/kg" } else if name.starts_with("grf") { "BW" } else { "deg" }
}

/// Settings of a gait analysis (`gaitsim analyze`'s flags): contact threshold, hip offset, steps
/// skipped, normative group.
#[derive(Debug, Clone)]
pub struct Options {
    /// Vertical GRF threshold for contact, in body weights.
    pub grf_threshold: f64,
    /// Added to the hip flexion angle (Ong et al. 2019 used 11.6 deg for the pelvis definition).
    pub hip_offset_deg: f64,
    /// Steps skipped at the start.
    pub skip_steps: usize,
    /// Normative group name; default: nearest in dimensionless speed.
    pub reference: Option<String>,
}

impl Default for Options {
    fn default() -> Self {
        Options { grf_threshold: 0.02, hip_offset_deg: 0.0, skip_steps: 2, reference: None }
    }
}

/// A simulated trajectory as columns.
pub struct Trajectory {
    /// Path of the trajectory file (or the label of in-memory rows), for errors.
    pub file: String,
    /// Each column by its header name (time, coordinates, speeds, muscle states, ground reactions, ...).
    pub columns: HashMap<String, Vec<f64>>,
}

impl Trajectory {
    /// Read a trajectory CSV (a `simulate` or `evaluate` trajectory.csv) from `path`.
    pub fn read(path: &str) -> Result<Trajectory, InputError> {
        Ok(Trajectory::from_table(path, read_numeric_csv(path)?))
    }

    /// A trajectory from CSV text held in memory (a rollout's rows); `label` names it in errors.
    pub(crate) fn parse(label: &str, text: &str) -> Result<Trajectory, InputError> {
        Ok(Trajectory::from_table(label, crate::io::parse_numeric_csv(label, text)?))
    }

    fn from_table(path: &str, t: crate::io::Table) -> Trajectory {
        let mut columns: HashMap<String, Vec<f64>> = HashMap::new();
        for (i, c) in t.columns.iter().enumerate() {
            columns.insert(c.clone(), t.rows.iter().map(|r| r[i]).collect());
        }
        Trajectory { file: path.to_string(), columns }
    }
    pub(crate) fn col(&self, name: &str) -> Result<&[f64], InputError> {
        self.columns.get(name).map(|v| v.as_slice())
            .ok_or_else(|| InputError::new(&self.file, Some(1), name, "column missing (write trajectories with `gaitsim evaluate`)"))
    }
}

/// Crossings of `y` through `threshold`: (rising times, falling times), linearly interpolated.
pub(crate) fn crossings(t: &[f64], y: &[f64], threshold: f64) -> (Vec<f64>, Vec<f64>) {
    let (mut up, mut down) = (Vec::new(), Vec::new());
    for k in 1..t.len().min(y.len()) {
        let (a, b) = (y[k - 1] - threshold, y[k] - threshold);
        if (a <= 0.0) != (b <= 0.0) {
            let w = a / (a - b);
            let tc = t[k - 1] + w * (t[k] - t[k - 1]);
            if b > 0.0 { up.push(tc) } else { down.push(tc) }
        }
    }
    (up, down)
}

/// Linear interpolation of (t, y) at time x (clamped at the ends).
pub(crate) fn interp(t: &[f64], y: &[f64], x: f64) -> f64 {
    if t.is_empty() {
        return f64::NAN;
    }
    let k = t.partition_point(|v| *v <= x);
    if k == 0 {
        return y[0];
    }
    if k >= t.len() {
        return y[t.len() - 1];
    }
    let w = (x - t[k - 1]) / (t[k] - t[k - 1]);
    y[k - 1] * (1.0 - w) + y[k] * w
}

/// Resample `y` over [t0, t1] at n evenly spaced points (0 to 100 % of the cycle).
pub(crate) fn normalise(t: &[f64], y: &[f64], t0: f64, t1: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| interp(t, y, t0 + (t1 - t0) * i as f64 / (n - 1) as f64)).collect()
}

pub(crate) fn mean_sd(cycles: &[Vec<f64>]) -> (Vec<f64>, Vec<f64>) {
    let n = cycles.first().map(|c| c.len()).unwrap_or(0);
    let m = cycles.len() as f64;
    let mean: Vec<f64> = (0..n).map(|i| cycles.iter().map(|c| c[i]).sum::<f64>() / m).collect();
    let sd = (0..n).map(|i| {
        if cycles.len() < 2 { 0.0 } else { (cycles.iter().map(|c| (c[i] - mean[i]).powi(2)).sum::<f64>() / (m - 1.0)).sqrt() }
    }).collect();
    (mean, sd)
}

/// Ong 2019 Table 1: RMSE of the simulated curve from the normative mean in units of the
/// normative SD, over 101 points (1 % of cycle; normative data interpolated from 2 %).
pub fn rmse_sd(sim: &[f64], mean: &[f64], sd: &[f64]) -> f64 {
    let n = sim.len();
    let z2: f64 = (0..n).map(|i| ((sim[i] - mean[i]) / sd[i]).powi(2)).sum();
    (z2 / n as f64).sqrt()
}

/// Normalised cross-correlation at zero lag (Wren et al. 2006): covariance of the
/// mean-removed curves over the product of their norms, in [-1, 1].
pub fn ncc(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let num: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let da: f64 = a.iter().map(|x| (x - ma).powi(2)).sum::<f64>().sqrt();
    let db: f64 = b.iter().map(|y| (y - mb).powi(2)).sum::<f64>().sqrt();
    num / (da * db)
}

/// 51-point normative curve resampled to `n` points.
pub(crate) fn resample_51(v: &[f64], n: usize) -> Vec<f64> {
    let t: Vec<f64> = (0..v.len()).map(|i| i as f64 * 2.0).collect();
    (0..n).map(|i| interp(&t, v, 100.0 * i as f64 / (n - 1) as f64)).collect()
}

/// One gait cycle of one leg: strike, foot off, next strike (s).
#[derive(Debug, Clone, Copy)]
pub struct Cycle {
    /// Foot strike starting the cycle (s).
    pub strike: f64,
    /// Foot off of the same foot within the cycle (s).
    pub off: f64,
    /// The same foot's next strike, ending the cycle (s).
    pub next: f64,
}

/// Mean and SD of one curve: right leg, left leg, both legs pooled.
pub(crate) type CurveStats = [(Vec<f64>, Vec<f64>); 3];

/// One leg's gait events from its vertical ground reaction (`events`).
#[derive(Debug, Clone, Default)]
pub struct LegEvents {
    /// Foot strikes, the starts of contact (s); a contact already present at t = 0 has none.
    pub strikes: Vec<f64>,
    /// Foot offs, the ends of contact (s); a contact lasting to the end has none.
    pub offs: Vec<f64>,
    /// Full cycles (strike, foot off, next strike) after the skipped steps.
    pub cycles: Vec<Cycle>,
}

/// Contact intervals of one foot from its vertical ground reaction: above `threshold`,
/// with gaps shorter than `min_gap` merged and contacts shorter than `min_contact` dropped,
/// so a heel that lifts for a few milliseconds does not make a new step.
pub fn contacts(t: &[f64], fy: &[f64], threshold: f64, min_gap: f64, min_contact: f64) -> Vec<(f64, f64)> {
    let (up, down) = crossings(t, fy, threshold);
    let mut iv: Vec<(f64, f64)> = Vec::new();
    let loaded_at_start = fy.first().is_some_and(|v| *v > threshold);
    let mut ups = up.into_iter().peekable();
    let mut downs = down.into_iter().peekable();
    let mut start = if loaded_at_start { Some(t[0]) } else { None };
    loop {
        match start {
            Some(s0) => match downs.next() {
                Some(d) if d > s0 => {
                    iv.push((s0, d));
                    start = None;
                }
                Some(_) => continue,
                None => {
                    iv.push((s0, *t.last().unwrap_or(&s0)));
                    break;
                }
            },
            None => match ups.next() {
                Some(u) => {
                    while downs.peek().is_some_and(|d| *d <= u) {
                        downs.next();
                    }
                    start = Some(u);
                }
                None => break,
            },
        }
    }
    let mut merged: Vec<(f64, f64)> = Vec::new();
    for c in iv {
        match merged.last_mut() {
            Some(last) if c.0 - last.1 < min_gap => last.1 = c.1,
            _ => merged.push(c),
        }
    }
    merged.retain(|c| c.1 - c.0 >= min_contact);
    merged
}

/// Foot strikes (starts of contact) and foot offs (ends of contact), and the full cycles
/// that start at or after the (skip + 1)-th strike of either leg. A contact present at
/// t = 0 has no strike.
pub fn events(t: &[f64], grf_y: [&[f64]; 2], threshold_n: f64, skip_steps: usize) -> [LegEvents; 2] {
    let mut legs = [LegEvents::default(), LegEvents::default()];
    for s in 0..2 {
        let c = contacts(t, grf_y[s], threshold_n, MIN_CONTACT_GAP_S, MIN_CONTACT_S);
        let t0 = t.first().copied().unwrap_or(0.0);
        let t1 = t.last().copied().unwrap_or(0.0);
        legs[s].strikes = c.iter().filter(|c| c.0 > t0).map(|c| c.0).collect();
        legs[s].offs = c.iter().filter(|c| c.1 < t1).map(|c| c.1).collect();
    }
    let mut all: Vec<f64> = legs.iter().flat_map(|l| l.strikes.iter().copied()).collect();
    all.sort_by(|a, b| a.total_cmp(b));
    let start = all.get(skip_steps).copied().unwrap_or(f64::INFINITY);
    for l in legs.iter_mut() {
        for w in l.strikes.windows(2) {
            if w[0] + 1e-9 < start {
                continue;
            }
            if let Some(&off) = l.offs.iter().find(|&&o| o > w[0] && o < w[1]) {
                l.cycles.push(Cycle { strike: w[0], off, next: w[1] });
            }
        }
    }
    legs
}

/// Everything the analysis computed, ready for output.
pub struct Analysis {
    pub(crate) source: String,
    pub(crate) model: String,
    pub(crate) options: Options,
    pub(crate) body_mass: f64,
    pub(crate) leg_length: f64,
    pub(crate) events: [LegEvents; 2],
    /// Per curve: per leg (r, l) and both legs pooled; mean and SD at 101 and at 51 points.
    pub curves: HashMap<String, CurveStats>,
    pub(crate) curves51: HashMap<String, CurveStats>,
    /// Spatio-temporal measures pooled over both legs' cycles: (name, value, unit), e.g. speed
    /// (m/s), stance (% cycle), step_length (m), cost_of_transport (J/(kg m)).
    pub spatiotemporal: Vec<(String, f64, &'static str)>,
    pub(crate) discrete: Vec<(String, f64, &'static str)>,
    /// The normative group compared against (Schwartz et al. 2008): the named one, else the
    /// nearest in dimensionless speed; None when the name matches no group.
    pub reference: Option<Group>,
    pub(crate) dimensionless_speed: f64,
    /// Per curve: (RMSE in SD, NCC) of the pooled mean against the reference.
    pub(crate) comparison: Vec<(String, f64, f64)>,
    /// Per discrete measure: (normative mean, SD, Z).
    pub(crate) discrete_z: HashMap<String, (f64, f64, f64)>,
    /// Induced accelerations under the default foot constraint and under the other one,
    /// when the caller computed them from the result's frames (`gaitsim analyze` does).
    pub(crate) induced: Option<(induced_cycles::InducedCycles, induced_cycles::InducedCycles)>,
    /// The run-to-run spread of the optimization the gait came from (its summary.yaml's
    /// `spread:` block), when the caller has one; shown in the report beside this gait.
    pub(crate) spread: Option<spread::Spread>,
    /// Each side on its own and their symmetry (asymmetry::SIDE_MEASURES order).
    pub sides: Vec<asymmetry::SideMeasure>,
}

/// Leg length for dimensionless speed: height of the hip joint centre above the ground in
/// the default standing pose (the model's default pose, lowered onto the ground).
pub(crate) fn standing_hip_height(model: &Model) -> f64 {
    let mut st = crate::scenario::start::grounded_state(model);
    crate::engine::kinematics(model, &mut st);
    let femur = model.body_index("femur_r").or_else(|| model.bodies.iter().position(|b| b.name.starts_with("femur")));
    match femur {
        Some(b) => crate::engine::body_point(model, &st, b, nalgebra::Vector2::zeros()).y - model.ground_height,
        None => f64::NAN,
    }
}

/// Contacts closer than this merge, and shorter contacts are dropped (s): a heel that lifts for
/// a few milliseconds does not make a new step.
const MIN_CONTACT_GAP_S: f64 = 0.05;
const MIN_CONTACT_S: f64 = 0.05;
/// Points per cycle: 1 % of the cycle (Ong et al. 2019 Table 1), and Schwartz 2008's 2 %.
const POINTS_101: usize = 101;
const POINTS_51: usize = 51;
/// Samples per interval when measuring the part of it in which a condition holds (double
/// support, single support).
const SUPPORT_SAMPLES: usize = 400;

/// The fraction of [a, b] in which `holds` is true, at SUPPORT_SAMPLES evenly spaced midpoints.
pub(crate) fn fraction_where(a: f64, b: f64, holds: impl Fn(f64) -> bool) -> f64 {
    let n = SUPPORT_SAMPLES;
    let count = (0..n).filter(|i| holds(a + (b - a) * (*i as f64 + 0.5) / n as f64)).count();
    count as f64 / n as f64
}

/// Analyse a trajectory of `model`. `cot` is the gross cost of transport (J/(kg m)) if known.
pub fn analyse(tr: &Trajectory, model: &Model, opts: &Options, cot: Option<f64>) -> Result<Analysis, InputError> {
    let t = tr.col("time")?;
    let bw = model.total_mass * model.gravity.norm();
    let gy = [tr.col("grf_r.y")?, tr.col("grf_l.y")?];
    let ev = events(t, gy, opts.grf_threshold * bw, opts.skip_steps);
    if ev.iter().all(|l| l.cycles.is_empty()) {
        return Err(InputError::new(&tr.file, None, "grf_r.y",
            format!("no full gait cycle after skipping {} steps (strikes r {}, l {}): the gait is too short to analyse",
                opts.skip_steps, ev[0].strikes.len(), ev[1].strikes.len())));
    }
    let signals = lab_signals(tr, model, opts, gy)?;
    let curves = cycle_curves(t, &signals, &ev, POINTS_101);
    let curves51 = cycle_curves(t, &signals, &ev, POINTS_51);
    let gait = spatiotemporal(tr, gy, &ev, opts.grf_threshold * bw)?;
    let mut spatiotemporal = gait.table;
    if let Some(c) = cot {
        spatiotemporal.push(("cost_of_transport".to_string(), c, "J/(kg m)"));
    }
    let discrete = discrete_measures(&curves, gait.speed, gait.stance);
    let inputs = asymmetry::SideInputs { t, signals: &signals, grf_y: gy, threshold_n: opts.grf_threshold * bw, heel_x: heel_x(tr, model)? };
    let sides = asymmetry::side_measures(&inputs, &ev);
    let leg = standing_hip_height(model);
    let vn = (model.gravity.norm() * leg).sqrt();
    let dimless = gait.speed / vn;
    let reference = normative::select(dimless, opts.reference.as_deref());
    if let (Some(name), None) = (&opts.reference, &reference) {
        return Err(InputError::new("command line", None, "--reference", format!("unknown group `{name}` (VerySlow, Slow, Free, Fast, VeryFast)")));
    }
    let (comparison, discrete_z) = match &reference {
        Some(g) => (compare_curves(g, &curves), discrete_z_scores(g, &discrete, vn)),
        None => (Vec::new(), HashMap::new()),
    };
    Ok(Analysis {
        source: tr.file.clone(),
        model: model.name.clone(),
        options: opts.clone(),
        body_mass: model.total_mass,
        leg_length: leg,
        events: ev,
        curves,
        curves51,
        spatiotemporal,
        discrete,
        reference,
        dimensionless_speed: dimless,
        comparison,
        discrete_z,
        induced: None,
        spread: None,
        sides,
    })
}

/// Each heel's forward position (m) at every sample: the calcaneus origin, from the
/// trajectory's coordinates through the model's kinematics. A model without calcn_r and
/// calcn_l bodies has no heel: its step lengths are left out (no cycle values), the rest of
/// the analysis stands.
fn heel_x(tr: &Trajectory, model: &Model) -> Result<[Vec<f64>; 2], InputError> {
    let n = tr.col("time")?.len();
    let heels = ["calcn_r", "calcn_l"].map(|b| model.body_index(b));
    let [Some(hr), Some(hl)] = heels else {
        return Ok([vec![f64::NAN; n], vec![f64::NAN; n]]);
    };
    let cols: Vec<&[f64]> = model.coordinates.iter().map(|c| tr.col(&c.name)).collect::<Result<_, _>>()?;
    let mut st = crate::engine::State::new(model);
    let mut out = [Vec::new(), Vec::new()];
    for i in 0..n {
        for (k, c) in cols.iter().enumerate() {
            st.q[k] = c[i];
        }
        crate::engine::kinematics(model, &mut st);
        for (side, body) in [hr, hl].into_iter().enumerate() {
            out[side].push(crate::engine::body_point(model, &st, body, nalgebra::Vector2::zeros()).x);
        }
    }
    Ok(out)
}

/// The lab's signals per leg (r, l), in CURVE_NAMES order: angles in degrees with the lab's
/// signs, internal moments in N m/kg, ground reaction in body weights.
fn lab_signals(tr: &Trajectory, model: &Model, opts: &Options, gy: [&[f64]; 2]) -> Result<HashMap<String, [Vec<f64>; 2]>, InputError> {
    let deg = 180.0 / std::f64::consts::PI;
    let m = model.total_mass;
    let bw = m * model.gravity.norm();
    let tilt = tr.col("pelvis_tilt")?;
    let mut signals: HashMap<String, [Vec<f64>; 2]> = HashMap::new();
    for (si, s) in ["r", "l"].iter().enumerate() {
        let hip = tr.col(&format!("hip_flexion_{s}"))?;
        let knee = tr.col(&format!("knee_angle_{s}"))?;
        let ankle = tr.col(&format!("ankle_angle_{s}"))?;
        let mh = tr.col(&format!("hip_flexion_{s}.moment"))?;
        let mk = tr.col(&format!("knee_angle_{s}.moment"))?;
        let ma = tr.col(&format!("ankle_angle_{s}.moment"))?;
        let gx = tr.col(&format!("grf_{s}.x"))?;
        let vals: [(&str, Vec<f64>); 9] = [
            ("hip_flexion", hip.iter().map(|v| v * deg + opts.hip_offset_deg).collect()),
            ("knee_flexion", knee.iter().map(|v| -v * deg).collect()),
            ("ankle_dorsiflexion", ankle.iter().map(|v| v * deg).collect()),
            ("pelvic_tilt", tilt.iter().map(|v| -v * deg).collect()),
            ("hip_extension_moment", mh.iter().map(|v| -v / m).collect()),
            ("knee_extension_moment", mk.iter().map(|v| v / m).collect()),
            ("ankle_plantarflexion_moment", ma.iter().map(|v| -v / m).collect()),
            ("grf_horizontal", gx.iter().map(|v| v / bw).collect()),
            ("grf_vertical", gy[si].iter().map(|v| v / bw).collect()),
        ];
        for (name, v) in vals {
            signals.entry(name.to_string()).or_insert_with(|| [Vec::new(), Vec::new()])[si] = v;
        }
    }
    Ok(signals)
}

/// Mean and SD over the cycles of each curve at `n` points: right, left and both pooled.
fn cycle_curves(t: &[f64], signals: &HashMap<String, [Vec<f64>; 2]>, ev: &[LegEvents; 2], n: usize) -> HashMap<String, CurveStats> {
    let mut store = HashMap::new();
    for name in CURVE_NAMES {
        let sig = &signals[name];
        let per: Vec<Vec<Vec<f64>>> = (0..2).map(|s| ev[s].cycles.iter().map(|c| normalise(t, &sig[s], c.strike, c.next, n)).collect()).collect();
        let pooled: Vec<Vec<f64>> = per.iter().flatten().cloned().collect();
        let ms = |c: &[Vec<f64>]| if c.is_empty() { (vec![f64::NAN; n], vec![f64::NAN; n]) } else { mean_sd(c) };
        store.insert(name.to_string(), [ms(&per[0]), ms(&per[1]), ms(&pooled)]);
    }
    store
}

/// Spatio-temporal numbers, pooled over the cycles of both legs.
struct Spatiotemporal {
    table: Vec<(String, f64, &'static str)>,
    speed: f64,
    /// Stance in % of the cycle.
    stance: f64,
}

fn spatiotemporal(tr: &Trajectory, gy: [&[f64]; 2], ev: &[LegEvents; 2], threshold_n: f64) -> Result<Spatiotemporal, InputError> {
    let t = tr.col("time")?;
    let comx = tr.col("com.x")?;
    let cycles: Vec<(usize, Cycle)> = (0..2).flat_map(|s| ev[s].cycles.iter().map(move |c| (s, *c))).collect();
    let avg = |f: &dyn Fn(usize, &Cycle) -> f64| cycles.iter().map(|(s, c)| f(*s, c)).sum::<f64>() / cycles.len() as f64;
    let stride_time = avg(&|_, c| c.next - c.strike);
    let stride_length = avg(&|_, c| interp(t, comx, c.next) - interp(t, comx, c.strike));
    let speed = stride_length / stride_time;
    let stance = avg(&|_, c| (c.off - c.strike) / (c.next - c.strike) * 100.0);
    // double support: both feet loaded, as a fraction of each cycle
    let loaded = |s: usize, x: f64| interp(t, gy[s], x) > threshold_n;
    let double_support = avg(&|s, c| fraction_where(c.strike, c.next, |x| loaded(s, x) && loaded(1 - s, x)) * 100.0);
    // step length: centre-of-mass advance from a strike to the next strike of the other foot
    let step_lengths: Vec<f64> = cycles.iter().filter_map(|(s, c)| {
        ev[1 - *s].strikes.iter().find(|&&x| x > c.strike && x < c.next).map(|&x| interp(t, comx, x) - interp(t, comx, c.strike))
    }).collect();
    let step_length = step_lengths.iter().sum::<f64>() / step_lengths.len().max(1) as f64;
    let cadence = 120.0 / stride_time;
    let table = vec![
        ("speed".to_string(), speed, "m/s"),
        ("stride_length".to_string(), stride_length, "m"),
        ("step_length".to_string(), step_length, "m"),
        ("stride_time".to_string(), stride_time, "s"),
        ("cadence".to_string(), cadence, "steps/min"),
        ("stance".to_string(), stance, "% cycle"),
        ("double_support".to_string(), double_support, "% cycle"),
        ("cycles_right".to_string(), ev[0].cycles.len() as f64, "count"),
        ("cycles_left".to_string(), ev[1].cycles.len() as f64, "count"),
    ];
    Ok(Spatiotemporal { table, speed, stance })
}

/// Ong 2019 Fig. 5 measures, from the pooled mean curves; stance ends at the mean foot off.
fn discrete_measures(curves: &HashMap<String, CurveStats>, speed: f64, stance: f64) -> Vec<(String, f64, &'static str)> {
    let c101 = |n: &str| &curves[n][2].0;
    let stance_idx = stance_index(stance);
    let max_in = |v: &[f64], hi: usize| v[..=hi].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    vec![
        ("speed".to_string(), speed, "m/s"),
        ("stance".to_string(), stance, "% cycle"),
        ("peak_ankle_plantarflexion_moment".to_string(), max_in(c101("ankle_plantarflexion_moment"), POINTS_101 - 1), "N m/kg"),
        ("peak_propulsive_grf".to_string(), max_in(c101("grf_horizontal"), stance_idx), "BW"),
        ("ankle_dorsiflexion_at_contact".to_string(), c101("ankle_dorsiflexion")[0], "deg"),
        ("mean_ankle_dorsiflexion_stance".to_string(), c101("ankle_dorsiflexion")[..=stance_idx].iter().sum::<f64>() / (stance_idx + 1) as f64, "deg"),
        ("peak_knee_flexion_stance".to_string(), max_in(c101("knee_flexion"), stance_idx), "deg"),
        ("peak_hip_flexion_stance".to_string(), max_in(c101("hip_flexion"), stance_idx), "deg"),
    ]
}

/// Index of the foot off in a 101-point curve, from stance in % of the cycle.
fn stance_index(stance: f64) -> usize {
    stance.round().clamp(1.0, (POINTS_101 - 1) as f64) as usize
}

/// Per curve: (RMSE in SD, NCC) of the pooled mean against the reference. The ground
/// reactions are compared over the group's stance only (0 % to its mean foot off), as Ong et
/// al.'s Table 1 does: in swing both curves are zero, which would inflate the NCC and dilute
/// the RMSE.
fn compare_curves(g: &Group, curves: &HashMap<String, CurveStats>) -> Vec<(String, f64, f64)> {
    let mut comparison = Vec::new();
    let stance_end = stance_index(g.foot_off.0);
    for name in CURVE_NAMES {
        if let Some((mean, sd)) = g.curves.get(name) {
            let (m101, s101) = (resample_51(mean, POINTS_101), resample_51(sd, POINTS_101));
            let sim = &curves[name][2].0;
            let n = if name.starts_with("grf") { stance_end + 1 } else { POINTS_101 };
            comparison.push((name.to_string(), rmse_sd(&sim[..n], &m101[..n], &s101[..n]), ncc(&sim[..n], &m101[..n])));
        }
    }
    comparison
}

/// Per discrete measure: (normative mean, SD, Z); the normative measures are taken from the
/// group's curves the same way as ours, up to its mean foot off.
fn discrete_z_scores(g: &Group, discrete: &[(String, f64, &'static str)], vn: f64) -> HashMap<String, (f64, f64, f64)> {
    let ni = ((g.foot_off.0 / 2.0).round() as usize).min(POINTS_51 - 1);
    let curve = |n: &str| g.curves.get(n).cloned().unwrap_or((vec![f64::NAN; POINTS_51], vec![f64::NAN; POINTS_51]));
    let (df, dfsd) = curve("ankle_dorsiflexion");
    let (kf, kfsd) = curve("knee_flexion");
    let (hf, hfsd) = curve("hip_flexion");
    // NaN samples (a diverged curve) never win
    let argmax = |v: &[f64], hi: usize| (0..=hi).filter(|&i| !v[i].is_nan()).max_by(|&a, &b| v[a].total_cmp(&v[b])).unwrap_or(0);
    let (ka, ha) = (argmax(&kf, ni), argmax(&hf, ni));
    let p = |k: &str| g.parameters.get(k).copied().unwrap_or((f64::NAN, f64::NAN));
    let norms: Vec<(&str, (f64, f64))> = vec![
        ("speed", (g.dimensionless_speed.0 * vn, g.dimensionless_speed.1 * vn)),
        ("stance", g.foot_off),
        ("peak_ankle_plantarflexion_moment", p("Max Plantarflex Mom  [N-m/kg]")),
        ("peak_propulsive_grf", p("Peak Propuls Force  [BW]")),
        ("ankle_dorsiflexion_at_contact", p("Dorsiflex at Foot Cont  [deg]")),
        ("mean_ankle_dorsiflexion_stance", (df[..=ni].iter().sum::<f64>() / (ni + 1) as f64, dfsd[..=ni].iter().sum::<f64>() / (ni + 1) as f64)),
        ("peak_knee_flexion_stance", (kf[ka], kfsd[ka])),
        ("peak_hip_flexion_stance", (hf[ha], hfsd[ha])),
    ];
    let mut z = HashMap::new();
    for (name, (mu, sd)) in norms {
        let v = discrete.iter().find(|d| d.0 == name).map(|d| d.1).unwrap_or(f64::NAN);
        z.insert(name.to_string(), (mu, sd, (v - mu) / sd));
    }
    z
}

/// A JSON number, or null for NaN and infinities (JSON has neither).
pub(crate) fn num(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

impl Analysis {
    pub(crate) fn to_json(&self) -> Value {
        let ev = |l: &LegEvents| json!({
            "foot_strikes_s": l.strikes, "foot_offs_s": l.offs,
            "cycles": l.cycles.iter().map(|c| json!({"strike_s": c.strike, "foot_off_s": c.off, "next_strike_s": c.next})).collect::<Vec<_>>(),
        });
        let mut st = serde_json::Map::new();
        for (k, v, u) in &self.spatiotemporal {
            st.insert(k.clone(), json!({"value": num(*v), "unit": u}));
        }
        let mut disc = serde_json::Map::new();
        for (k, v, u) in &self.discrete {
            let mut o = json!({"value": num(*v), "unit": u});
            if let Some((m, s, z)) = self.discrete_z.get(k) {
                o["normative_mean"] = num(*m);
                o["normative_sd"] = num(*s);
                o["z"] = num(*z);
            }
            disc.insert(k.clone(), o);
        }
        let mut cmp = serde_json::Map::new();
        for (k, r, c) in &self.comparison {
            cmp.insert(k.clone(), json!({"rmse_sd": num(*r), "ncc": num(*c), "unit": curve_unit(k)}));
        }
        let mut v = json!({
            "source": self.source,
            "model": self.model,
            "body_mass_kg": self.body_mass,
            "leg_length_m": self.leg_length,
            "leg_length_definition": "hip joint centre height above the ground, default standing pose",
            "dimensionless_speed": num(self.dimensionless_speed),
            "reference": self.reference.as_ref().map(|g| json!({"study": "Schwartz et al. 2008", "group": g.name,
                "dimensionless_speed_mean": g.dimensionless_speed.0, "dimensionless_speed_sd": g.dimensionless_speed.1})),
            "options": {"grf_threshold_bw": self.options.grf_threshold, "hip_offset_deg": self.options.hip_offset_deg,
                "skipped_steps": self.options.skip_steps},
            "conventions": "angles in degrees, flexion/dorsiflexion/anterior pelvic tilt positive; internal moments in N m/kg, hip and knee extensor and ankle plantarflexor positive; ground reaction in body weights, forward (propulsive) and upward positive",
            "events": {"right": ev(&self.events[0]), "left": ev(&self.events[1])},
            "spatiotemporal": st,
            "discrete_measures": disc,
            "comparison_with_reference": cmp,
        });
        if let Some((main, other)) = &self.induced {
            v["induced"] = induced_output::to_json(main, Some(other));
        }
        v["sides"] = serde_json::to_value(&self.sides).unwrap_or(Value::Null);
        if let Some(sp) = &self.spread {
            v["run_spread"] = serde_json::to_value(sp).unwrap_or(Value::Null);
        }
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Curves equal to the group's mean (scaled by `k` in swing for the ground reactions).
    fn curves_from(g: &Group, swing_scale: f64) -> HashMap<String, CurveStats> {
        let end = stance_index(g.foot_off.0);
        CURVE_NAMES.iter().map(|&n| {
            let mut m = resample_51(&g.curves[n].0, POINTS_101);
            if n.starts_with("grf") {
                m.iter_mut().skip(end + 1).for_each(|v| *v = *v * swing_scale + 0.3);
            }
            let stats = (m.clone(), vec![0.0; POINTS_101]);
            (n.to_string(), [stats.clone(), stats.clone(), stats])
        }).collect()
    }

    #[test]
    fn ground_reactions_are_compared_over_stance_only() {
        let g = normative::select(0.43, Some("Free")).unwrap();
        for scale in [1.0, 5.0] {
            let c = compare_curves(&g, &curves_from(&g, scale));
            for (name, rmse, ncc) in &c {
                if name.starts_with("grf") {
                    // what happens in swing does not count: the stance part is the mean itself
                    assert!(rmse.abs() < 1e-9 && (ncc - 1.0).abs() < 1e-9, "{name}: {rmse} {ncc} with swing x{scale}");
                }
            }
        }
        // an angle still counts the whole cycle: a change in late swing shows
        let mut curves = curves_from(&g, 1.0);
        curves.get_mut("knee_flexion").unwrap()[2].0[95] += 10.0;
        let c = compare_curves(&g, &curves);
        assert!(c.iter().find(|c| c.0 == "knee_flexion").unwrap().1 > 0.1);
    }
}
