//! The frames of a gait, solved under one criterion, and how well each muscle's result
//! agrees with the forces and activations the simulation produced.

use super::{actuated_coordinates, inverse_dynamics, muscle_generalized_forces, muscle_states, problem_with_moments, solve_frame,
    Criterion, FrameProblem, FrameSolution, MuscleAtFrame, ONOFF_FRACTION};
use crate::analysis::ncc;
use crate::muscle;
use crate::analysis::frames::Replay;
use crate::engine::State;
use crate::model::Model;
use rayon::prelude::*;

/// One analysed frame, evaluated once and shared by every criterion.
#[derive(Debug, Clone)]
pub struct FrameData {
    /// Simulated time of the frame (s).
    pub time: f64,
    /// The frame's equations: moment arms and inverse-dynamics joint moments to balance.
    pub problem: FrameProblem,
    /// Each muscle's state at the frame, in model order.
    pub muscles: Vec<MuscleAtFrame>,
    /// Largest |inverse dynamics - muscle generalized force| over the actuated coordinates,
    /// relative to the largest muscle moment of the frame (at least 1 N m).
    pub id_error: f64,
    /// Largest |inverse dynamics| at the other coordinates (N, N m): the pelvis residual.
    pub residual: f64,
}

/// Gait cycles of both legs as (start, end) times.
fn cycle_intervals(replay: &Replay) -> Vec<(f64, f64)> {
    replay.events.iter().flat_map(|l| l.cycles.iter().map(|c| (c.strike, c.next))).collect()
}

/// The frames inside the analysed gait cycles of either leg, evaluated.
pub fn analysed_frames(model: &Model, replay: &Replay) -> Vec<FrameData> {
    let cycles = cycle_intervals(replay);
    let mut st = State::new(model);
    let coords = actuated_coordinates(model, &st);
    let mut out = Vec::new();
    for f in replay.frames.iter().filter(|f| cycles.iter().any(|(a, b)| f.time >= *a && f.time <= *b)) {
        f.evaluate(model, &mut st);
        let tau = inverse_dynamics(model, &st);
        let problem = problem_with_moments(model, &st, &coords, &tau);
        let q_muscle = muscle_generalized_forces(&st);
        let scale = coords.iter().fold(1.0f64, |a, &j| a.max(q_muscle[j].abs()));
        let id_error = coords.iter().fold(0.0f64, |a, &j| a.max((tau[j] - q_muscle[j]).abs())) / scale;
        let residual = (0..model.ndof()).filter(|j| !coords.contains(j)).fold(0.0f64, |a, j| a.max(tau[j].abs()));
        out.push(FrameData { time: f.time, problem, muscles: muscle_states(model, &st), id_error, residual });
    }
    out
}

/// Solve every frame by criterion `c`. Frames are independent except under the
/// physiological criterion, whose activation bounds follow from the previous frame's
/// result through the model's activation dynamics (`muscle::step_activation` at excitation
/// 0 and 1 over the frame interval); a frame more than 1.5 `step` after the previous one,
/// and the first, start from [minimum activation, 1].
pub fn solve_frames(model: &Model, frames: &[FrameData], c: Criterion, step: f64) -> Vec<FrameSolution> {
    if c != Criterion::Physiological {
        return frames.par_iter().map(|f| solve_frame(&f.problem, &f.muscles, c)).collect();
    }
    let mut out: Vec<FrameSolution> = Vec::with_capacity(frames.len());
    let mut prev: Option<(f64, Vec<f64>)> = None;
    for f in frames {
        let mut muscles = f.muscles.clone();
        for (i, m) in muscles.iter_mut().enumerate() {
            let p = &model.muscles[i].params;
            m.activation_bounds = match &prev {
                Some((t, a)) if f.time - t <= 1.5 * step => {
                    let dt = f.time - t;
                    (muscle::step_activation(p, 0.0, a[i], dt), muscle::step_activation(p, 1.0, a[i], dt))
                }
                _ => (p.minimum_activation, 1.0),
            };
        }
        let s = solve_frame(&f.problem, &muscles, c);
        prev = Some((f.time, s.activation.clone()));
        out.push(s);
    }
    out
}

/// Agreement of one muscle's static-optimization result with the simulation.
#[derive(Debug, Clone, Copy)]
pub struct MuscleScore {
    pub(crate) force_rmse: f64,
    /// Pearson correlation (NaN where a signal is constant, e.g. a muscle never recruited).
    pub(crate) force_r: f64,
    /// Pearson correlation of the SO activation with the simulated excitation (the EMG analogue).
    pub(crate) activation_r: f64,
    /// ... and with the simulated activation.
    pub(crate) true_activation_r: f64,
    /// Fraction of frames where SO activation and excitation are both on or both off.
    pub(crate) onoff_agreement: f64,
}

/// Pearson correlation, NaN when either signal has no variance.
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let r = ncc(a, b);
    if r.is_finite() { r } else { f64::NAN }
}

/// On when above ONOFF_FRACTION of the signal's range over the frames, from its minimum;
/// a constant signal is off throughout.
pub fn on_off(x: &[f64]) -> Vec<bool> {
    let lo = x.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let range = hi - lo;
    let flat = !(range > 1e-9 * hi.abs().max(1e-9));
    x.iter().map(|v| !flat && *v > lo + ONOFF_FRACTION * range).collect()
}

/// Fraction of samples where the two signals are both on or both off.
pub fn onoff_agreement(a: &[f64], b: &[f64]) -> f64 {
    let (oa, ob) = (on_off(a), on_off(b));
    oa.iter().zip(&ob).filter(|(x, y)| x == y).count() as f64 / a.len().max(1) as f64
}

/// Agreement of muscle `m`'s solutions with the simulation: force RMSE (N) and Pearson r, the
/// activation's r with excitation and with activation, on/off agreement.
pub fn score_muscle(frames: &[FrameData], sols: &[FrameSolution], m: usize) -> MuscleScore {
    let truth: Vec<f64> = frames.iter().map(|f| f.muscles[m].true_force).collect();
    let force: Vec<f64> = sols.iter().map(|s| s.force[m]).collect();
    let act: Vec<f64> = sols.iter().map(|s| s.activation[m]).collect();
    let exc: Vec<f64> = frames.iter().map(|f| f.muscles[m].excitation).collect();
    let true_act: Vec<f64> = frames.iter().map(|f| f.muscles[m].true_activation).collect();
    let mse = truth.iter().zip(&force).map(|(t, f)| (t - f).powi(2)).sum::<f64>() / truth.len().max(1) as f64;
    MuscleScore {
        force_rmse: mse.sqrt(),
        force_r: pearson(&force, &truth),
        activation_r: pearson(&act, &exc),
        true_activation_r: pearson(&act, &true_act),
        onoff_agreement: onoff_agreement(&act, &exc),
    }
}

/// The reserves of one criterion over the analysed frames.
#[derive(Debug, Clone)]
pub struct ReserveSummary {
    /// Largest |reserve| (N m), its time and coordinate name.
    pub(crate) max: f64,
    pub(crate) time: f64,
    pub(crate) coordinate: String,
    /// Mean over frames of each frame's largest |reserve| (N m).
    pub(crate) mean_of_frame_max: f64,
    /// Largest |reserve| per coordinate (N m).
    pub(crate) per_coordinate: Vec<(String, f64)>,
    /// Frames whose largest reserve is above 1 N m, and frames the solver did not converge on.
    pub(crate) frames_above_1nm: usize,
    pub(crate) unsolved_frames: usize,
}

/// Largest, mean and per-coordinate reserve moments (N m) of one criterion's solutions.
pub fn reserve_summary(model: &Model, frames: &[FrameData], sols: &[FrameSolution]) -> ReserveSummary {
    let coords = frames.first().map(|f| f.problem.coordinates.clone()).unwrap_or_default();
    let name = |c: usize| model.coordinates[coords[c]].name.clone();
    let (mut max, mut time, mut at) = (0.0f64, frames.first().map(|f| f.time).unwrap_or(0.0), 0);
    let mut per = vec![0.0f64; coords.len()];
    for (f, s) in frames.iter().zip(sols) {
        for (c, r) in s.reserve.iter().enumerate() {
            per[c] = per[c].max(r.abs());
            if r.abs() > max {
                (max, time, at) = (r.abs(), f.time, c);
            }
        }
    }
    ReserveSummary {
        max,
        time,
        coordinate: if coords.is_empty() { "-".into() } else { name(at) },
        mean_of_frame_max: sols.iter().map(|s| s.max_reserve).sum::<f64>() / sols.len().max(1) as f64,
        per_coordinate: per.iter().enumerate().map(|(c, v)| (name(c), *v)).collect(),
        frames_above_1nm: sols.iter().filter(|s| s.max_reserve > 1.0).count(),
        unsolved_frames: sols.iter().filter(|s| !s.solved).count(),
    }
}

/// One criterion's results over the analysed frames.
pub struct CriterionResult {
    pub(crate) criterion: Criterion,
    pub(crate) solutions: Vec<FrameSolution>,
    pub(crate) scores: Vec<MuscleScore>,
    pub(crate) reserves: ReserveSummary,
    pub(crate) seconds: f64,
}

/// Solve and score every frame by criterion `c` (`step`: the frame interval, s, for the
/// physiological criterion's activation dynamics); times the solve.
pub fn run_criterion(model: &Model, frames: &[FrameData], c: Criterion, step: f64) -> CriterionResult {
    let t0 = std::time::Instant::now();
    let solutions = solve_frames(model, frames, c, step);
    let scores = (0..model.muscles.len()).map(|m| score_muscle(frames, &solutions, m)).collect();
    let reserves = reserve_summary(model, frames, &solutions);
    CriterionResult { criterion: c, solutions, scores, reserves, seconds: t0.elapsed().as_secs_f64() }
}
