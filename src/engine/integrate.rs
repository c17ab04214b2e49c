//! The one integrator dispatch: which evaluation a step needs (`prepare`), the update
//! (`advance`), and both (`step`); semi-implicit Euler (linearly implicit contact and
//! ligaments, implicit activation, exponential-Euler stiff fibers), classic RK4, and
//! Simbody's SemiExplicitEuler2 (semi_explicit_euler2.rs, adaptive within each call), each
//! followed by the finiteness check that turns a diverged state into a fall.

use super::{evaluate, semi_explicit_euler2, State};
use crate::model::{Integrator, Model, Muscle, VecN, MAX_DOF};
use crate::muscle::{self, FiberEval};

pub(crate) fn check_finite(model: &Model, st: &mut State) {
    let n = model.ndof();
    let bad = (0..n).any(|i| !st.q[i].is_finite() || !st.u[i].is_finite() || st.u[i].abs() > 1e4)
        || st.fiber_length.iter().any(|l| !l.is_finite())
        || st.activation.iter().any(|a| !a.is_finite());
    if bad {
        st.diverged = true;
    }
}

/// Advance one step of `dt` with the model's integrator (for semi_explicit_euler2, `dt` is
/// the interval it integrates adaptively, and its maximum step).
pub fn step(model: &Model, st: &mut State, dt: f64) {
    match model.integrator {
        Integrator::SemiImplicitEuler => step_semi_implicit(model, st, dt),
        Integrator::Rk4 => {
            step_rk4(model, st, dt);
            check_finite(model, st);
        }
        Integrator::SemiExplicitEuler2 => {
            semi_explicit_euler2::prepare(model, st);
            semi_explicit_euler2::advance(model, st, dt);
        }
    }
}

/// Semi-implicit Euler: u from linearly implicit forces, q from the new u, activation by
/// implicit Euler, fibers by exponential Euler on their linearisation (stable for stiff
/// Thelen fibers at low activation). First order; see docs/engine.md for the step-size study.
pub(crate) fn step_semi_implicit(model: &Model, st: &mut State, dt: f64) {
    evaluate(model, st, dt);
    advance_semi_implicit(model, st, dt);
}

/// The update half of `step_semi_implicit`, using the evaluation already in `st`
/// (`evaluate(model, st, dt)`), so output can be read from that same evaluation.
pub(crate) fn advance_semi_implicit(model: &Model, st: &mut State, dt: f64) {
    st.u += st.udot * dt;
    st.q += st.u * dt;
    for (mi, m) in model.muscles.iter().enumerate() {
        let a = st.activation[mi];
        st.activation[mi] = muscle::step_activation(&m.params, st.excitation[mi], a, dt);
        if !model.rigid_tendon {
            let l = st.fiber_length[mi] + fiber_change(&st.fiber[mi], st.mtu_speed[mi], dt);
            st.fiber_length[mi] = l.max(muscle::min_fiber_length(m));
        }
    }
    st.time += dt;
    check_finite(model, st);
}

/// Fiber length change over a step of `dt`. Forward Euler with the equilibrium velocity while
/// the fiber is soft (most accurate there, see docs/engine.md). Once s dt is large (stiff
/// low-activation Thelen fibers), the exact solution of the linearised ODE
/// l' = v + s (l - l_n) + c w t, with c = dv/d(MTU length) and w the MTU lengthening speed:
/// dl = v dt phi1(s dt) + c w dt^2 phi2(s dt). Such a fiber follows its moving equilibrium;
/// leaving out the c w term made it lag one step of MTU motion behind, and the stiff tendon
/// turned that lag into a force error (16 deg of joint angle within 1 s at 1 ms steps).
pub fn fiber_change(f: &FiberEval, mtu_speed: f64, dt: f64) -> f64 {
    let z = dt * f.velocity_slope.min(0.0);
    if z > -STIFF_FIBER {
        return dt * f.fiber_velocity;
    }
    let e = z.exp_m1();
    let phi1 = e / z;
    let phi2 = (e - z) / (z * z);
    dt * f.fiber_velocity * phi1 + f.velocity_mtu_slope * mtu_speed * dt * dt * phi2
}

/// |s dt| above which a fiber counts as stiff and gets the exponential update.
pub(crate) const STIFF_FIBER: f64 = 1.5;

pub(crate) fn activation_rate(m: &Muscle, u: f64, a: f64) -> f64 {
    let u = u.clamp(m.params.minimum_activation, 1.0);
    (u - a) / muscle::activation_time_constant(&m.params, u, a)
}

/// Classic RK4 on (q, u, activation, fiber length); explicit, for reference solutions.
pub fn step_rk4(model: &Model, st: &mut State, dt: f64) {
    let nm = model.muscles.len();
    st.rk_q = st.q;
    st.rk_u = st.u;
    st.rk_a.copy_from_slice(&st.activation);
    st.rk_l.copy_from_slice(&st.fiber_length);
    st.rk_acc_q = VecN::zeros();
    st.rk_acc_u = VecN::zeros();
    for i in 0..nm {
        st.rk_acc_a[i] = 0.0;
        st.rk_acc_l[i] = 0.0;
    }
    let weights = [1.0, 2.0, 2.0, 1.0];
    let offsets = [0.5, 0.5, 1.0];
    for stage in 0..4 {
        evaluate(model, st, 0.0);
        let w = weights[stage] / 6.0;
        let qdot = st.u;
        let udot = st.udot;
        st.rk_acc_q += qdot * w;
        st.rk_acc_u += udot * w;
        for (i, m) in model.muscles.iter().enumerate() {
            let adot = activation_rate(m, st.excitation[i], st.activation[i]);
            let ldot = if model.rigid_tendon { 0.0 } else { st.fiber[i].fiber_velocity };
            st.rk_acc_a[i] += adot * w;
            st.rk_acc_l[i] += ldot * w;
            if stage < 3 {
                st.activation[i] = st.rk_a[i] + offsets[stage] * dt * adot;
                st.fiber_length[i] = st.rk_l[i] + offsets[stage] * dt * ldot;
            }
        }
        if stage < 3 {
            st.q = st.rk_q + qdot * (offsets[stage] * dt);
            st.u = st.rk_u + udot * (offsets[stage] * dt);
        }
    }
    st.q = st.rk_q + st.rk_acc_q * dt;
    st.u = st.rk_u + st.rk_acc_u * dt;
    for (i, m) in model.muscles.iter().enumerate() {
        st.activation[i] = (st.rk_a[i] + st.rk_acc_a[i] * dt).clamp(m.params.minimum_activation, 1.0);
        st.fiber_length[i] = (st.rk_l[i] + st.rk_acc_l[i] * dt).max(muscle::min_fiber_length(m));
    }
    for i in 0..MAX_DOF {
        if st.locked[i] {
            st.q[i] = st.rk_q[i];
            st.u[i] = 0.0;
        }
    }
    st.time += dt;
}

/// Evaluate the state as the model's integrator needs it before `advance`: semi-implicit
/// Euler with its linearly implicit forces and fiber slopes over `dt`; RK4 explicitly (for
/// readouts; its stages evaluate again); semi_explicit_euler2 explicitly, recording the
/// activation rates of the excitations in the state now (its first step uses them, as
/// SCONE's cached start derivatives: semi_explicit_euler2.rs). Sensors and output rows read
/// this evaluation.
pub fn prepare(model: &Model, st: &mut State, dt: f64) {
    match model.integrator {
        Integrator::SemiImplicitEuler => evaluate(model, st, dt),
        Integrator::Rk4 => evaluate(model, st, 0.0),
        Integrator::SemiExplicitEuler2 => semi_explicit_euler2::prepare(model, st),
    }
}

/// Complete the step of `dt` from the evaluation `prepare` left in `st`; `prepare` then
/// `advance` is exactly `step`.
pub fn advance(model: &Model, st: &mut State, dt: f64) {
    match model.integrator {
        Integrator::SemiImplicitEuler => advance_semi_implicit(model, st, dt),
        Integrator::Rk4 => {
            step_rk4(model, st, dt);
            check_finite(model, st);
        }
        Integrator::SemiExplicitEuler2 => semi_explicit_euler2::advance(model, st, dt),
    }
}
