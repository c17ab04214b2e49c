//! Hill-type musculotendon units with compliant (or rigid) tendon.
//!
//! `thelen2003` follows OpenSim's Thelen2003Muscle (curves, force-velocity inverse with
//! linear extrapolation, fixed-width pennation, first-order activation); `m2012fast` uses
//! Hyfydy's polynomial approximation of the Millard 2012 curves with fiber damping. All
//! forces here are normalised by F_max, lengths by l_opt, velocities by v_max * l_opt.

use crate::model::{Muscle, MuscleModel, MuscleParams};

/// l_opt sin(pennation at l_opt): the fixed width of the pennation model (cached).
#[inline]
pub(crate) fn fiber_width(m: &Muscle) -> f64 {
    m.fiber_width
}

/// Shortest fiber the pennation model admits (at OpenSim's largest pennation, acos(0.1);
/// cached in `Muscle::refresh_derived`).
#[inline]
pub fn min_fiber_length(m: &Muscle) -> f64 {
    m.min_fiber_length
}

/// Cosine of the pennation angle at `fiber_length` (m) under the constant-width model,
/// floored at 0.01.
#[inline]
pub fn cos_pennation(m: &Muscle, fiber_length: f64) -> f64 {
    let s = fiber_width(m) / fiber_length;
    (1.0 - s * s).max(1e-4).sqrt()
}

/// Normalised tendon force and its slope with respect to strain.
#[inline]
pub fn tendon_force_norm(kind: MuscleModel, p: &MuscleParams, strain: f64) -> (f64, f64) {
    if strain <= 0.0 {
        return (0.0, 0.0);
    }
    match kind {
        MuscleModel::Thelen2003 => {
            // Thelen 2003 with OpenSim's exact toe constants (F_toe = 0.33, k_toe = 3).
            let e3 = std::f64::consts::E * std::f64::consts::E * std::f64::consts::E;
            let (e_toe, k_lin) = (p.derived.tendon_toe_strain, p.derived.tendon_linear_slope);
            let f_toe = 0.33;
            if strain > e_toe {
                (k_lin * (strain - e_toe) + f_toe, k_lin)
            } else {
                let c = f_toe / (e3 - 1.0);
                let k = p.derived.tendon_toe_exponent_scale; // 3 / e_toe
                let ex = (k * strain).exp();
                (c * (ex - 1.0), c * k * ex)
            }
        }
        MuscleModel::M2012Fast => {
            // Polynomial reaches 1.0 at strain 0.049; other strains rescale the curve.
            let s = 0.049 / p.tendon_strain_at_max_force;
            let e = strain * s;
            (260.972 * e * e + 7.9706 * e, (2.0 * 260.972 * e + 7.9706) * s)
        }
    }
}

/// Active force-length multiplier and slope with respect to normalised length.
#[inline]
pub fn active_force_length(kind: MuscleModel, p: &MuscleParams, l: f64) -> (f64, f64) {
    match kind {
        MuscleModel::Thelen2003 => {
            let x = l - 1.0;
            let f = (-x * x * p.derived.inv_active_shape).exp();
            (f, -2.0 * x * p.derived.inv_active_shape * f)
        }
        MuscleModel::M2012Fast => {
            if l <= 0.469 || l >= 1.805 {
                (0.0, 0.0)
            } else {
                let x = l - 1.0;
                (1.5 * x * x * x - 2.75 * x * x + 1.0, 4.5 * x * x - 5.5 * x)
            }
        }
    }
}

/// Passive force-length multiplier and slope.
#[inline]
pub fn passive_force_length(kind: MuscleModel, p: &MuscleParams, l: f64) -> (f64, f64) {
    if l <= 1.0 {
        return (0.0, 0.0);
    }
    match kind {
        MuscleModel::Thelen2003 => {
            let k = p.derived.passive_exponent_scale; // passive_shape / strain at F_max
            let inv_den = p.derived.inv_passive_denominator;
            let ex = (k * (l - 1.0)).exp();
            ((ex - 1.0) * inv_den, k * ex * inv_den)
        }
        MuscleModel::M2012Fast => {
            // Polynomial gives 1.0 near strain 0.6; other strains rescale the abscissa.
            let s = 0.6 / p.passive_strain_at_max_force;
            let x = (l - 1.0) * s;
            (1.08027 * x * x * x + 1.27368 * x * x, (3.0 * 1.08027 * x * x + 2.0 * 1.27368 * x) * s)
        }
    }
}

/// Thelen 2003 eq. 6-7 as in OpenSim: normalised fiber velocity from `fm` = a*fl*fv, with
/// linear extrapolation below zero force and above `extrapolation * flen * a * fl`.
#[inline]
pub fn thelen_velocity(p: &MuscleParams, a: f64, fal: f64, fm: f64) -> f64 {
    thelen_velocity_slope(p, a, fal, fm).0
}

/// Velocity and its derivative with respect to `fm`.
#[inline]
pub(crate) fn thelen_velocity_slope(p: &MuscleParams, a: f64, fal: f64, fm: f64) -> (f64, f64) {
    let inv_af = p.derived.inv_force_velocity_af;
    let flen = p.force_velocity_flen;
    let afl = (a * fal).max(1e-6);
    let asy_e = p.force_velocity_extrapolation * flen * afl;
    let k = 0.25 + 0.75 * a;
    let b_of = |f: f64| -> (f64, f64) {
        if f <= afl {
            (afl + f * inv_af, inv_af)
        } else {
            let c = p.derived.force_velocity_lengthening_slope; // (2 + 2/af) / (flen - 1)
            (c * (afl * flen - f), -c)
        }
    };
    // v = k (f - afl) / b(f) and its slope, with one division
    let velocity = |f: f64| -> (f64, f64) {
        let (b, db) = b_of(f);
        let inv_b = 1.0 / b;
        let v = k * (f - afl) * inv_b;
        (v, (k - v * db) * inv_b)
    };
    if fm > 0.0 && fm < asy_e {
        velocity(fm)
    } else {
        let f0 = if fm <= 0.0 { 0.0 } else { asy_e };
        let (v0, slope) = velocity(f0);
        (v0 + slope * (fm - f0), slope)
    }
}

/// m2012fast force-velocity multiplier of normalised velocity v and its slope.
#[inline]
pub fn m2012_force_velocity(v: f64) -> (f64, f64) {
    if v <= -1.0 {
        (0.0, 0.0)
    } else if v < 0.0 {
        let d = 0.227 - v;
        (0.227 * (v + 1.0) / d, 0.227 * 1.227 / (d * d))
    } else {
        let d = 0.110 + v;
        ((1.6 * v + 0.110) / d, (1.6 * 0.110 - 0.110) / (d * d))
    }
}

/// Normalised velocity at which a*fl*fv(v) + damping*v equals `fce` (monotone in v).
pub fn m2012_velocity(p: &MuscleParams, a: f64, fal: f64, fce: f64) -> f64 {
    let afl = a * fal;
    let beta = p.fiber_damping.max(1e-3);
    let g = |v: f64| {
        let (fv, dfv) = m2012_force_velocity(v);
        (afl * fv + beta * v - fce, afl * dfv + beta)
    };
    // Bracket: below v = -1 the curve is zero, above it is at most 1.6 * afl.
    let mut lo = (fce / beta).min(-1.0) - 1e-9;
    let mut hi = ((fce - 0.0) / beta).max(0.0) + 1e-9;
    let mut v = 0.0f64.clamp(lo, hi);
    for _ in 0..30 {
        let (r, dr) = g(v);
        if r.abs() < 1e-12 {
            break;
        }
        if r > 0.0 {
            hi = v;
        } else {
            lo = v;
        }
        let vn = v - r / dr;
        v = if vn > lo && vn < hi { vn } else { 0.5 * (lo + hi) };
    }
    v
}

/// State of one musculotendon unit evaluated at given activation, fiber and MTU lengths.
#[derive(Debug, Clone, Copy, Default)]
pub struct FiberEval {
    /// Tendon force (N).
    pub tendon_force: f64,
    /// Fiber lengthening velocity (m/s) that satisfies equilibrium.
    pub fiber_velocity: f64,
    pub(crate) active_fl: f64,
    pub(crate) force_velocity: f64,
    /// d(fiber velocity)/d(fiber length) (1/s), analytic, at fixed MTU length and
    /// activation (the force-length term of the active curve is left out).
    pub velocity_slope: f64,
    /// d(fiber velocity)/d(MTU length) (1/s), analytic, at fixed fiber length and activation:
    /// how fast the equilibrium moves as the MTU lengthens (the stiff-fiber update uses it).
    pub(crate) velocity_mtu_slope: f64,
}

/// Compliant tendon: tendon force from the fiber length and the velocity that keeps the
/// fiber in equilibrium with it.
#[inline]
pub fn eval_compliant(kind: MuscleModel, m: &Muscle, a: f64, fiber_length: f64, mtu_length: f64) -> FiberEval {
    eval_pennated(kind, m, a, pennate(m, fiber_length, mtu_length))
}

/// A compliant unit's fiber (clamped to its shortest), pennation and tendon strain: the
/// first part of `eval_compliant`, which needs no activation. Its division, square root
/// and division form one dependent chain; `muscle_forces` takes it for all muscles before
/// the rest, so that the chains of different muscles overlap.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Pennated {
    l: f64,
    inv_cosp: f64,
    strain: f64,
}

#[inline]
pub(crate) fn pennate(m: &Muscle, fiber_length: f64, mtu_length: f64) -> Pennated {
    let l = fiber_length.max(min_fiber_length(m));
    let cosp = cos_pennation(m, l);
    let inv_cosp = 1.0 / cosp;
    let tendon_length = mtu_length - l * cosp;
    Pennated { l, inv_cosp, strain: tendon_length * m.inv_tendon_slack_length - 1.0 }
}

/// The rest of `eval_compliant`, from `pennate`'s result.
#[inline]
pub(crate) fn eval_pennated(kind: MuscleModel, m: &Muscle, a: f64, pn: Pennated) -> FiberEval {
    let p = &m.params;
    let lopt = m.optimal_fiber_length;
    let (inv_lopt, inv_lslack) = (m.inv_optimal_fiber_length, m.inv_tendon_slack_length);
    let Pennated { l, inv_cosp, strain } = pn;
    let (ft, dft) = tendon_force_norm(kind, p, strain);
    let ln = l * inv_lopt;
    let (fal, _) = active_force_length(kind, p, ln);
    let (fpe, dfpe) = passive_force_length(kind, p, ln);
    let fce = ft * inv_cosp - fpe;
    // d(fce)/d(l): d(l cos a)/dl = 1/cos a for the fixed-width pennation model.
    let dfce_dl = -dft * inv_cosp * inv_cosp * inv_lslack - dfpe * inv_lopt;
    let (vn, dvn_dfce) = match kind {
        MuscleModel::Thelen2003 => thelen_velocity_slope(p, a, fal, fce),
        MuscleModel::M2012Fast => {
            let v = m2012_velocity(p, a, fal, fce);
            (v, 1.0 / (a * fal * m2012_force_velocity(v).1 + p.fiber_damping.max(1e-3)))
        }
    };
    let afl = (a * fal).max(1e-12);
    let fv = match kind {
        MuscleModel::Thelen2003 => fce / afl,
        MuscleModel::M2012Fast => m2012_force_velocity(vn).0,
    };
    let vscale = p.max_contraction_velocity * lopt;
    FiberEval {
        tendon_force: ft * m.max_isometric_force,
        fiber_velocity: vn * vscale,
        active_fl: fal,
        force_velocity: fv,
        velocity_slope: vscale * dvn_dfce * dfce_dl,
        velocity_mtu_slope: vscale * dvn_dfce * dft * inv_cosp * inv_lslack,
    }
}

/// Rigid tendon: fiber length follows the MTU length; force from the forward curves.
pub(crate) fn eval_rigid(kind: MuscleModel, m: &Muscle, a: f64, mtu_length: f64, mtu_speed: f64) -> (FiberEval, f64) {
    let p = &m.params;
    let lopt = m.optimal_fiber_length;
    let w = fiber_width(m);
    let along = (mtu_length - m.tendon_slack_length).max(1e-6);
    let l = (w * w + along * along).sqrt().max(min_fiber_length(m));
    let cosp = cos_pennation(m, l);
    let v = mtu_speed * along / l;
    let vn = v / (p.max_contraction_velocity * lopt);
    let ln = l / lopt;
    let (fal, _) = active_force_length(kind, p, ln);
    let (fpe, _) = passive_force_length(kind, p, ln);
    let (fv, damp) = match kind {
        MuscleModel::M2012Fast => (m2012_force_velocity(vn).0, p.fiber_damping * vn),
        MuscleModel::Thelen2003 => {
            // Invert Thelen's velocity law (monotone in a*fl*fv) by bisection.
            let afl = (a * fal).max(1e-6);
            let (mut lo, mut hi) = (-2.0 * afl - 1.0, 3.0 * afl * p.force_velocity_flen + 1.0);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if thelen_velocity(p, a, fal, mid) < vn { lo = mid } else { hi = mid }
            }
            (0.5 * (lo + hi) / afl, 0.0)
        }
    };
    let f = (a * fal * fv + fpe + damp) * cosp * m.max_isometric_force;
    (FiberEval { tendon_force: f.max(0.0), fiber_velocity: v, active_fl: fal, force_velocity: fv, velocity_slope: 0.0, velocity_mtu_slope: 0.0 }, l)
}

/// Fiber length at which tendon and fiber forces balance with zero fiber velocity
/// (OpenSim's computeInitialFiberEquilibrium), found by bisection.
pub fn equilibrium_fiber_length(kind: MuscleModel, m: &Muscle, a: f64, mtu_length: f64) -> f64 {
    let p = &m.params;
    let lopt = m.optimal_fiber_length;
    let residual = |l: f64| {
        let cosp = cos_pennation(m, l);
        let strain = (mtu_length - l * cosp) / m.tendon_slack_length - 1.0;
        let (ft, _) = tendon_force_norm(kind, p, strain);
        let ln = l / lopt;
        let (fal, _) = active_force_length(kind, p, ln);
        let (fpe, _) = passive_force_length(kind, p, ln);
        ft - (a * fal + fpe) * cosp
    };
    bisect_fiber_length(m, mtu_length, residual)
}

/// Thelen fiber length at which tendon and fiber balance while the MTU lengthens at
/// `mtu_speed` (m/s), as OpenSim's Thelen2003Muscle::initMuscleState (3.3 and 4.6): the MTU
/// speed is shared between fiber and tendon as between springs in series, fiber velocity
/// (along the tendon) = speed k_T / (k_F + k_T), and the fiber force then follows the
/// force-velocity curve. A slack tendon takes all of the speed. Zero speed gives
/// `equilibrium_fiber_length`.
pub(crate) fn equilibrium_fiber_length_moving(m: &Muscle, a: f64, mtu_length: f64, mtu_speed: f64) -> f64 {
    let kind = MuscleModel::Thelen2003;
    if mtu_speed == 0.0 {
        return equilibrium_fiber_length(kind, m, a, mtu_length);
    }
    let p = &m.params;
    let (lopt, fmax, lslack) = (m.optimal_fiber_length, m.max_isometric_force, m.tendon_slack_length);
    let width = fiber_width(m);
    let vscale = p.max_contraction_velocity * lopt;
    let residual = |l: f64| {
        let cosp = cos_pennation(m, l);
        let tl = mtu_length - l * cosp;
        let (ft, dft) = tendon_force_norm(kind, p, tl / lslack - 1.0);
        let ln = l / lopt;
        let (fal, dfal) = active_force_length(kind, p, ln);
        let (fpe, dfpe) = passive_force_length(kind, p, ln);
        let fm = ft / cosp - fpe; // active force the tendon asks for, / F_max
        let fv = (fm / (a * fal).max(1e-9)).clamp(0.0, p.force_velocity_flen);
        // springs in series: fiber along the tendon (OpenSim's dFmAT_dlceAT) and tendon
        let dfm_dl = (a * fv * dfal + dfpe) * fmax / lopt;
        let sin2 = (width / l).powi(2);
        let dfmat_dl = dfm_dl * cosp + (a * fal * fv + fpe) * fmax * sin2 / (l * (1.0 - sin2).max(1e-8).sqrt());
        let k_f = dfmat_dl * cosp;
        let k_t = dft * fmax / lslack;
        let v_fiber = if tl > lslack && (k_f + k_t).abs() > 1e-12 { mtu_speed * k_t / (k_f + k_t) * cosp } else { 0.0 };
        thelen_velocity(p, a, fal, fm) - v_fiber / vscale
    };
    bisect_fiber_length(m, mtu_length, residual)
}

/// The fiber length where `residual` (tendon minus fiber side, falling with length) is
/// zero, by bisection between the shortest admissible fiber and max(MTU length, 3 l_opt).
fn bisect_fiber_length(m: &Muscle, mtu_length: f64, residual: impl Fn(f64) -> f64) -> f64 {
    let mut lo = min_fiber_length(m);
    let mut hi = (mtu_length.max(lo * 1.01)).max(3.0 * m.optimal_fiber_length);
    if residual(lo) <= 0.0 {
        return lo;
    }
    if residual(hi) > 0.0 {
        return hi;
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if residual(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

/// First-order activation dynamics (OpenSim's MuscleFirstOrderActivationDynamicModel):
/// time constant grows with activation when activating and shrinks when deactivating.
#[inline]
pub(crate) fn activation_time_constant(p: &MuscleParams, u: f64, a: f64) -> f64 {
    if u > a {
        p.activation_time_constant * (0.5 + 1.5 * a)
    } else {
        p.deactivation_time_constant / (0.5 + 1.5 * a)
    }
}

/// Implicit Euler step of activation (unconditionally stable; time constant frozen at a).
#[inline]
pub fn step_activation(p: &MuscleParams, u: f64, a: f64, dt: f64) -> f64 {
    let u = u.clamp(p.minimum_activation, 1.0);
    let tau = activation_time_constant(p, u, a);
    ((a + dt * u / tau) / (1.0 + dt / tau)).clamp(p.minimum_activation, 1.0)
}
