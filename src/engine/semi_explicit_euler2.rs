//! Simbody 3.5.4's SemiExplicitEuler2Integrator, as OpenSim 3.3 and SCONE 2.4.4 run it: a
//! variable-step first-order symplectic Euler whose error is the difference between one full
//! step and two half steps (Richardson step doubling), the two-half-step result kept.
//!
//! Sources (github.com/simbody/simbody, tag Simbody-3.5.4, commit 73d463d3):
//! - SimTKmath/Integrators/src/SemiExplicitEuler2Integrator.cpp, attemptDAEStep (lines
//!   136-262): z and u by forward Euler from the step's start derivatives, q from the new u
//!   (N = identity for our planar mobilizers); the big step, then two half steps with a
//!   fresh evaluation at the midpoint; error = two halves - big; no local extrapolation
//!   ("CAUSES STABILITY PROBLEMS!", line 233); error order 2 (line 153).
//! - SimTKmath/Integrators/src/AbstractIntegratorRep.cpp: methodInitialize (lines 40-53; the
//!   first step is the system time scale / 10, within the user's min and max step),
//!   takeOneStep (lines 513-577: a step ends at tMax when tMax is within 0.95 to 1.001 of
//!   the current step, below 0.95 it is "artificially limited"; a failed step is retried
//!   from the same start derivatives), adjustStepSize (lines 448-502).
//! - SimTKmath/Integrators/src/IntegratorRep.h: calcErrorNorm (lines 454-488: the largest of
//!   the weighted RMS norms of the q, u and z errors), scaleDQ (q error weighted by the u
//!   weights through N; here N = I), calcRelativeScaling (lines 644-655: u and z scaled by
//!   min(w, 1/|x|) at the step's start, saveTimeAndStateAsPrevious lines 662-674);
//!   setAccuracyAndTolerancesFromUserRequests (default accuracy 1e-3, line 738).
//! - Weights: Simbody 3.5.4 gives every u and z weight 1 (SimTKcommon StateImpl.h
//!   ContinuousVarInfo, lines 265-272: no weights given -> 1; SimbodyMatterSubsystemRep.cpp
//!   line 603 and OpenSim 3.3's ModelComponent.cpp line 643 allocate without weights), so a
//!   q error counts in its own unit (rad, m), a u or z error relative to |x| once |x| > 1.
//! - Time scale: System default 0.1 s (SimTKcommon SystemGutsRep.h line 50), so the first
//!   step is 0.01 s, cut to the maximum step.
//!
//! How SCONE drives it (github.com/tgeijten/scone-core, 2.4.4-RC-5 6a315db7,
//! src/sconelib/sconeopensim3/ModelOpenSim3.cpp): setAccuracy(integration_accuracy) and
//! setMaximumStepSize(max_integration_step_size) (lines 222-223; no minimum step, RMS norm),
//! the maximum step being fixed_control_step_size (scone/model/Model.cpp line 115); with
//! use_fixed_control_step_size, AdvanceSimulationTo (lines 581-650) updates the controls and
//! calls TimeStepper::stepTo(t + fixed_control_step_size) once per control interval. stepTo
//! passes the report time as the integrator's scheduled event time (Simbody TimeStepper.cpp
//! lines 123-128), so no step crosses a control time; the step size carries over from one
//! interval to the next.
//!
//! The start of each control interval: SCONE realizes the new state to Acceleration (line
//! 633) before it updates the controls (line 609 of the next pass), and the integrator does
//! not realize it again (IntegratorRep.h realizeStateDerivatives, line 756: only below
//! Acceleration; OpenSim 3.3 caches the controls on Velocity, Model.cpp lines 643-644 and
//! 1847-1866). So the first step of every interval takes its activation rates, in the full
//! step and the first half step, from the previous interval's excitations. `prepare` records
//! those rates before the controller runs; udot and the fiber velocities do not depend on
//! the excitation. The second half step and every later step of the interval evaluate afresh.
//!
//! The auxiliary states are OpenSim 3.3's: activation rate (e - a) / tau with excitation and
//! activation clamped to [a_min, 1] (MuscleFirstOrderActivationDynamicModel.cpp lines
//! 159-172); fiber length rate the Thelen fiber velocity, zero while the fiber is at its
//! shortest and shortening (Thelen2003Muscle.cpp isFiberStateClamped, lines 980-994); the
//! states themselves are not clamped (ActivationFiberLengthMuscle.cpp lines 188-196). There is
//! no stiff-fiber treatment: the step control is what keeps stiff fibers stable.

use super::integrate::check_finite;
use super::{evaluate, State};
use crate::model::{Model, Muscle, VecN};
use crate::muscle::{self, FiberEval};

/// Simbody's default system time scale (s); the first step is a tenth of it.
const TIME_SCALE: f64 = 0.1;
/// AbstractIntegratorRep::adjustStepSize's constants.
const SAFETY: f64 = 0.9;
const MIN_SHRINK: f64 = 0.1;
const MAX_GROW: f64 = 5.0;
const HYSTERESIS_LOW: f64 = 0.9;
const HYSTERESIS_HIGH: f64 = 1.2;
/// Error order of the step-doubling estimate (attemptDAEStep: errOrder = 2).
const ERR_ORDER: f64 = 2.0;
/// Step attempts (accepted and rejected) within one call before the state counts as
/// diverged: Simbody has no such limit, but a state this stiff would never finish.
pub(crate) const MAX_ATTEMPTS: u32 = 10_000;

/// Why a rollout under this integrator counts as diverged.
pub(crate) const TOO_MANY_STEPS: &str = "semi_explicit_euler2 needed more than 10000 step attempts in one control interval";
pub(crate) const NO_PROGRESS: &str = "semi_explicit_euler2's step became too small to advance time";

/// The integrator's memory and scratch, preallocated in `State::new`.
#[derive(Debug, Clone)]
pub struct Se2 {
    /// Simbody's currentStepSize: the step the next attempt tries (0 before the first step).
    pub(crate) h: f64,
    /// Activation rates at the step's start; for an interval's first step those `prepare`
    /// recorded with the excitations then in the state (the previous interval's in a rollout).
    adot0: Vec<f64>,
    /// The step's start (Simbody's "previous" state) and its derivatives, and the full
    /// step's result (`ab`, `lb`, `qb`, `ub`) that the two half steps are compared with.
    ldot0: Vec<f64>,
    a0: Vec<f64>,
    l0: Vec<f64>,
    ab: Vec<f64>,
    lb: Vec<f64>,
    q0: VecN,
    u0: VecN,
    udot0: VecN,
    /// calcRelativeScaling of u and z at the step's start (Simbody's uScalePrev, zScalePrev).
    uscale: VecN,
    ascale: Vec<f64>,
    lscale: Vec<f64>,
    qb: VecN,
    ub: VecN,
    /// Accepted steps and rejected attempts so far.
    pub steps: u64,
    pub(crate) rejected: u64,
}

impl Se2 {
    pub(crate) fn new(nm: usize) -> Se2 {
        let v = || vec![0.0; nm];
        Se2 { h: 0.0, adot0: v(), ldot0: v(), a0: v(), l0: v(), ab: v(), lb: v(), q0: VecN::zeros(), u0: VecN::zeros(),
            udot0: VecN::zeros(), uscale: VecN::zeros(), ascale: v(), lscale: v(), qb: VecN::zeros(), ub: VecN::zeros(),
            steps: 0, rejected: 0 }
    }
}

/// OpenSim 3.3's activation rate: excitation and activation clamped to [a_min, 1].
#[inline]
pub(crate) fn activation_rate(m: &Muscle, e: f64, a: f64) -> f64 {
    let p = &m.params;
    let e = e.clamp(p.minimum_activation, 1.0);
    let a = a.clamp(p.minimum_activation, 1.0);
    (e - a) / muscle::activation_time_constant(p, e, a)
}

/// OpenSim 3.3's fiber length rate: the fiber velocity, zero for a fiber at its shortest
/// that would shorten further.
#[inline]
fn fiber_rate(m: &Muscle, l: f64, f: &FiberEval) -> f64 {
    if l <= muscle::min_fiber_length(m) && f.fiber_velocity <= 0.0 { 0.0 } else { f.fiber_velocity }
}

/// Simbody's calcRelativeScaling with weight 1: 1 until |x| > 1, then 1/|x|.
#[inline]
fn relative_scale(x: f64) -> f64 {
    if x.abs() > 1.0 { 1.0 / x.abs() } else { 1.0 }
}

/// The evaluation that starts an interval: explicit accelerations, and the activation rates
/// from the excitations in the state now (see the module text).
pub fn prepare(model: &Model, st: &mut State) {
    evaluate(model, st, 0.0);
    record_activation_rates(model, st);
}

fn record_activation_rates(model: &Model, st: &mut State) {
    for (i, m) in model.muscles.iter().enumerate() {
        st.se2.adot0[i] = activation_rate(m, st.excitation[i], st.activation[i]);
    }
}

/// Integrate from `st.time` to `st.time + dt` (a control interval), `dt` also the maximum
/// step, from the evaluation `prepare` left in `st`.
pub fn advance(model: &Model, st: &mut State, dt: f64) {
    if st.diverged {
        return;
    }
    let t_max = st.time + dt;
    if st.se2.h <= 0.0 {
        // methodInitialize: the time scale / 10, within the maximum step (no minimum is set)
        st.se2.h = (TIME_SCALE / 10.0).min(dt);
    }
    let mut attempts = 0u32;
    let mut first = true;
    while st.time < t_max {
        if !first {
            evaluate(model, st, 0.0);
            record_activation_rates(model, st);
            if st.diverged {
                return;
            }
        }
        first = false;
        save_start(model, st);
        let t0 = st.time;
        loop {
            let cur = st.se2.h;
            // takeOneStep: stop at tMax when it is near, note when it cut the step short
            let (t1, limited) = if t_max < t0 + 0.95 * cur {
                (t_max, true)
            } else if t_max > t0 + 1.001 * cur {
                (t0 + cur, false)
            } else {
                (t_max, false)
            };
            if t1 <= t0 {
                return give_up(model, st, NO_PROGRESS, true);
            }
            let err = attempt(model, st, t1 - t0);
            attempts += 1;
            if adjust_step_size(st, err, limited, dt, model.integration_accuracy) {
                st.time = t1;
                st.se2.steps += 1;
                break;
            }
            st.se2.rejected += 1;
            if attempts >= MAX_ATTEMPTS {
                return give_up(model, st, TOO_MANY_STEPS, true);
            }
        }
        for i in 0..model.ndof() {
            if st.locked[i] {
                st.q[i] = st.se2.q0[i];
                st.u[i] = 0.0;
            }
        }
        check_finite(model, st);
        if st.diverged {
            return;
        }
        if attempts >= MAX_ATTEMPTS && st.time < t_max {
            return give_up(model, st, TOO_MANY_STEPS, false);
        }
    }
}

/// The step's start values and derivatives (Simbody's "previous" state), and the scales of
/// its error norm.
fn save_start(model: &Model, st: &mut State) {
    let s = &mut st.se2;
    s.q0 = st.q;
    s.u0 = st.u;
    s.udot0 = st.udot;
    for i in 0..model.ndof() {
        s.uscale[i] = relative_scale(st.u[i]);
    }
    for (i, m) in model.muscles.iter().enumerate() {
        s.a0[i] = st.activation[i];
        s.ascale[i] = relative_scale(st.activation[i]);
        s.l0[i] = st.fiber_length[i];
        s.lscale[i] = relative_scale(st.fiber_length[i]);
        s.ldot0[i] = if model.rigid_tendon { 0.0 } else { fiber_rate(m, st.fiber_length[i], &st.fiber[i]) };
    }
}

/// One attempt of a step of `h` from the saved start (attemptDAEStep): leaves the two-half-
/// step result in `st` and returns the error norm (infinite when the midpoint evaluation
/// failed, as a failed realization in Simbody).
fn attempt(model: &Model, st: &mut State, h: f64) -> f64 {
    let hh = 0.5 * h;
    let compliant = !model.rigid_tendon;
    {
        let s = &mut st.se2;
        // the full step
        s.ub = s.u0 + s.udot0 * h;
        s.qb = s.q0 + s.ub * h;
        for i in 0..model.muscles.len() {
            s.ab[i] = s.a0[i] + h * s.adot0[i];
            s.lb[i] = s.l0[i] + h * s.ldot0[i];
        }
        // the first half step, from the same start derivatives
        st.u = s.u0 + s.udot0 * hh;
        st.q = s.q0 + st.u * hh;
        for i in 0..model.muscles.len() {
            st.activation[i] = s.a0[i] + hh * s.adot0[i];
            if compliant {
                st.fiber_length[i] = s.l0[i] + hh * s.ldot0[i];
            }
        }
    }
    // the second half step, from the derivatives at the midpoint
    evaluate(model, st, 0.0);
    if st.diverged {
        st.diverged = false;
        return f64::INFINITY;
    }
    for (i, m) in model.muscles.iter().enumerate() {
        let adot = activation_rate(m, st.excitation[i], st.activation[i]);
        st.activation[i] += hh * adot;
        if compliant {
            let ldot = fiber_rate(m, st.fiber_length[i], &st.fiber[i]);
            st.fiber_length[i] += hh * ldot;
        }
    }
    st.u += st.udot * hh;
    st.q += st.u * hh;
    error_norm(model, st)
}

/// calcErrorNorm: the largest of the RMS norms of the q error (weight 1), the u error and
/// the z error (relative scales of the step's start). Simbody's q and u count the source
/// model's locked coordinates too (zero error here); z is activation and fiber length per
/// muscle (activation alone with rigid tendons). A non-finite error stays non-finite.
fn error_norm(model: &Model, st: &State) -> f64 {
    let s = &st.se2;
    let n = model.ndof();
    let (mut sq, mut su) = (0.0, 0.0);
    for i in 0..n {
        let dq = st.q[i] - s.qb[i];
        let du = (st.u[i] - s.ub[i]) * s.uscale[i];
        sq += dq * dq;
        su += du * du;
    }
    let nq = (n + model.locked_coordinates).max(1) as f64;
    let mut sz = 0.0;
    for i in 0..model.muscles.len() {
        let da = (st.activation[i] - s.ab[i]) * s.ascale[i];
        sz += da * da;
        if !model.rigid_tendon {
            let dl = (st.fiber_length[i] - s.lb[i]) * s.lscale[i];
            sz += dl * dl;
        }
    }
    let nz = model.muscles.len() * if model.rigid_tendon { 1 } else { 2 };
    let zn = if nz == 0 { 0.0 } else { (sz / nz as f64).sqrt() };
    let (qn, un) = ((sq / nq).sqrt(), (su / nq).sqrt());
    if qn.is_nan() || un.is_nan() || zn.is_nan() {
        return f64::NAN;
    }
    qn.max(un).max(zn)
}

/// AbstractIntegratorRep::adjustStepSize, with no minimum step and `max_step` as the
/// maximum: sets the next step size and returns whether this step is accepted.
fn adjust_step_size(st: &mut State, err: f64, limited: bool, max_step: f64, accuracy: f64) -> bool {
    let cur = st.se2.h;
    let mut new = if !err.is_finite() {
        MIN_SHRINK * cur
    } else if err == 0.0 {
        MAX_GROW * cur
    } else {
        SAFETY * cur * (accuracy / err).powf(1.0 / ERR_ORDER)
    };
    if new > cur && (limited || new < HYSTERESIS_HIGH * cur) {
        new = cur;
    }
    if new < cur {
        // (a NaN error compares false here, so it shrinks as Simbody's does)
        if err <= accuracy {
            new = cur;
        } else {
            new = new.min(HYSTERESIS_LOW * cur);
        }
    }
    new = new.min(MAX_GROW * cur).max(MIN_SHRINK * cur);
    new = new.min(max_step);
    st.se2.h = new;
    new >= cur
}

/// End the interval as diverged with `reason`, at the last accepted state (`restore`: back
/// from a rejected attempt to the step's start).
fn give_up(model: &Model, st: &mut State, reason: &'static str, restore: bool) {
    if restore {
        let s = &st.se2;
        st.q = s.q0;
        st.u = s.u0;
        st.activation.copy_from_slice(&s.a0);
        if !model.rigid_tendon {
            st.fiber_length.copy_from_slice(&s.l0);
        }
    }
    st.diverged = true;
    st.diverged_reason = Some(reason);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::compile::compile_model_str;

    /// A block on a planar root, no muscles, no contact: free fall.
    fn block(locked: &str) -> Model {
        let y = format!("name: block\ngravity: [0.0, -9.81]\nmuscle_model: thelen2003\n\
integration: {{method: semi_explicit_euler2, step: 0.01, accuracy: 0.001}}\n{locked}\
bodies:\n  - {{name: block, mass: 2.0, com: [0.0, 0.0], inertia: 0.1}}\n\
joints:\n  - name: root\n    type: planar\n    parent: ground\n    child: block\n    coordinates:\n      \
- {{name: tilt, default: 0.0, range: [-1, 1]}}\n      - {{name: x, default: 0.0, range: [-1, 1]}}\n      - {{name: y, default: 5.0, range: [-10, 10]}}\n");
        compile_model_str(&y, "block.yaml").unwrap()
    }

    /// Free fall from rest, one attempt of h: the full step puts y at h^2 g, the two halves
    /// at 3/4 h^2 g (u agrees: h g both ways), so the error norm is the RMS over Simbody's
    /// q of h^2 |g| / 4, the source model's locked coordinates counted.
    #[test]
    fn free_fall_error_is_the_step_doubling_difference() {
        for (locked, nq) in [("", 3.0), ("locked_coordinates: [lumbar]\n", 4.0)] {
            let m = block(locked);
            let mut st = State::new(&m);
            prepare(&m, &mut st);
            save_start(&m, &mut st);
            let h = 0.004;
            let err = attempt(&m, &mut st, h);
            let want = h * h * 9.81 / 4.0 / f64::sqrt(nq);
            assert!((err - want).abs() < 1e-15, "nq {nq}: error {err}, want {want}");
            assert!((st.q[2] - (5.0 - 0.75 * h * h * 9.81)).abs() < 1e-14, "the two half steps are kept");
            assert!((st.u[2] + h * 9.81).abs() < 1e-14);
        }
    }

    /// adjustStepSize's rules, case by case (AbstractIntegratorRep.cpp lines 448-502).
    #[test]
    fn step_size_control_follows_simbody() {
        let m = block("");
        let mut st = State::new(&m);
        let acc = 1e-3;
        let mut try_err = |cur: f64, err: f64, limited: bool| {
            st.se2.h = cur;
            let ok = adjust_step_size(&mut st, err, limited, 0.01, acc);
            (ok, st.se2.h)
        };
        // well within the accuracy: grows by 0.9 sqrt(acc/err), at most 5x, at most the maximum step
        assert_eq!(try_err(0.001, acc / 4.0, false), (true, 0.9 * 0.001 * 2.0));
        assert_eq!(try_err(0.001, acc / 1e6, false), (true, 0.005));
        assert_eq!(try_err(0.004, acc / 1e6, false), (true, 0.01));
        // a step cut short by the interval's end does not grow the next
        assert_eq!(try_err(0.001, acc / 4.0, true), (true, 0.001));
        // growth below 1.2x is not taken
        assert_eq!(try_err(0.001, acc / 1.6, false), (true, 0.001));
        // within the accuracy but a smaller step predicted: kept
        assert_eq!(try_err(0.001, acc, false), (true, 0.001));
        // above it: rejected and shrunk by 0.9 sqrt(acc/err) (so by more than the 0.9 of
        // HysteresisLow, which with Safety 0.9 never binds), at most 10x
        let (ok, h) = try_err(0.001, 1.05 * acc, false);
        assert!(!ok && (h - 0.0009 / 1.05f64.sqrt()).abs() < 1e-18, "{h}");
        let (ok, h) = try_err(0.001, 4.0 * acc, false);
        assert!(!ok && (h - 0.00045).abs() < 1e-15, "{h}");
        assert_eq!(try_err(0.001, 1e9 * acc, false), (false, 0.0001));
        // a failed evaluation or a NaN: a tenth
        assert_eq!(try_err(0.001, f64::INFINITY, false), (false, 0.0001));
        assert_eq!(try_err(0.001, f64::NAN, false), (false, 0.0001));
        // a perfect step grows 5x
        assert_eq!(try_err(0.001, 0.0, false), (true, 0.005));
    }

    /// The first step is Simbody's time scale / 10 (10 ms) within the maximum step; steps
    /// never cross the interval's end; the step size carries over to the next interval.
    #[test]
    fn intervals_bound_the_steps_and_the_step_size_carries_over() {
        let m = block("");
        let mut st = State::new(&m);
        step(&m, &mut st, 0.02);
        assert!(st.se2.h > 0.0 && st.se2.h <= 0.02);
        assert!((st.time - 0.02).abs() < 1e-15);
        let h = st.se2.h;
        let steps = st.se2.steps;
        step(&m, &mut st, 0.0005);
        assert_eq!(st.se2.steps, steps + 1, "a short interval is one step");
        assert!((st.time - 0.0205).abs() < 1e-15);
        assert!(st.se2.h <= h, "a step limited by the interval does not grow the next");
    }

    /// An interval that would need more than `MAX_ATTEMPTS` steps ends as diverged, saying
    /// why, at a finite state inside the interval (a free fall needs h <= 1.5e-4 s at
    /// accuracy 1e-8, so 66 000 steps for 10 s).
    #[test]
    fn an_interval_needing_too_many_steps_is_diverged_with_its_reason() {
        let mut m = block("");
        m.integration_accuracy = 1e-8;
        let mut st = State::new(&m);
        step(&m, &mut st, 10.0);
        assert!(st.diverged && st.diverged_reason == Some(TOO_MANY_STEPS), "{:?}", st.diverged_reason);
        assert!(st.se2.steps + st.se2.rejected == MAX_ATTEMPTS as u64, "{} + {}", st.se2.steps, st.se2.rejected);
        assert!(st.time > 0.1 && st.time < 10.0 && st.q[2].is_finite());
        let t = st.time;
        step(&m, &mut st, 1.0);
        assert_eq!(st.time, t, "a diverged state is not stepped");
    }

    fn step(m: &Model, st: &mut State, dt: f64) {
        prepare(m, st);
        advance(m, st, dt);
    }
}
