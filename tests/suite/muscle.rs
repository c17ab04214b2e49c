//! Muscle curves at their known points and fiber equilibrium.

use crate::common::model;
use gaitsim::model::{Muscle, MuscleModel};
use gaitsim::muscle::*;

fn ong_soleus() -> (MuscleModel, Muscle) {
    let m = model("ong2019");
    let i = m.muscle_index("soleus_r").unwrap();
    (m.muscle_model, m.muscles[i].clone())
}

#[test]
fn thelen_curves_at_known_points() {
    let (kind, m) = ong_soleus();
    let p = &m.params;
    assert_eq!(active_force_length(kind, p, 1.0).0, 1.0);
    // Gaussian width: fl(1 +- sqrt(gamma)) = e^-1
    let w = p.active_shape.sqrt();
    assert!((active_force_length(kind, p, 1.0 + w).0 - (-1f64).exp()).abs() < 1e-12);
    assert_eq!(passive_force_length(kind, p, 1.0).0, 0.0);
    assert!((passive_force_length(kind, p, 1.0 + p.passive_strain_at_max_force).0 - 1.0).abs() < 1e-12);
    // tendon: F = F_max at the strain given as "strain at F_max", 0 when slack
    assert!((tendon_force_norm(kind, p, p.tendon_strain_at_max_force).0 - 1.0).abs() < 1e-12);
    assert_eq!(tendon_force_norm(kind, p, -0.01).0, 0.0);
    // force-velocity: isometric at fv = 1, v = -v_max at fv = 0 (a = 1, l = l_opt)
    assert!(thelen_velocity(p, 1.0, 1.0, 1.0).abs() < 1e-12);
    assert!((thelen_velocity(p, 1.0, 1.0, 0.0) + 1.0).abs() < 1e-12);
    // eccentric: the force that reaches +v_max, by hand from Thelen's curve (a = fl = 1,
    // v = (F - 1)(Flen - 1) / ((2 + 2/Af)(Flen - F))) and its linear extension beyond
    // F_e = extrapolation x Flen
    let (mut lo, mut hi) = (1.0, 3.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if thelen_velocity(p, 1.0, 1.0, mid) < 1.0 { lo = mid } else { hi = mid }
    }
    let (af, flen) = (p.force_velocity_af, p.force_velocity_flen);
    let c = (flen - 1.0) / (2.0 + 2.0 / af);
    let fe = p.force_velocity_extrapolation * flen;
    let ve = c * (fe - 1.0) / (flen - fe);
    let expected = if ve >= 1.0 { (1.0 + flen / c) / (1.0 + 1.0 / c) } else { fe + (1.0 - ve) * (flen - fe).powi(2) / (c * (flen - 1.0)) };
    assert!((lo - expected).abs() < 1e-9, "fv(+vmax) = {lo}, by hand {expected}");
    assert!(lo > 1.0, "eccentric force exceeds isometric");
    // continuous at the extrapolation threshold
    let thr = p.force_velocity_extrapolation * p.force_velocity_flen;
    let a = thelen_velocity(p, 1.0, 1.0, thr - 1e-9);
    let b = thelen_velocity(p, 1.0, 1.0, thr + 1e-9);
    assert!((a - b).abs() < 1e-6);
}

#[test]
fn m2012fast_curves_at_known_points() {
    let m = model("h0918v3");
    let mu = &m.muscles[0];
    let p = &mu.params;
    let k = MuscleModel::M2012Fast;
    assert_eq!(active_force_length(k, p, 1.0).0, 1.0);
    assert_eq!(active_force_length(k, p, 0.4).0, 0.0);
    assert!((tendon_force_norm(k, p, 0.049).0 - 1.0).abs() < 0.02);
    assert_eq!(m2012_force_velocity(0.0).0, 1.0);
    assert_eq!(m2012_force_velocity(-1.0).0, 0.0);
    assert!((m2012_force_velocity(1.0).0 - 1.71 / 1.11).abs() < 1e-12);
    // the velocity solve inverts the curve including damping
    for &v in &[-0.8, -0.2, 0.0, 0.3, 0.9] {
        let f = 0.7 * m2012_force_velocity(v).0 + p.fiber_damping * v;
        assert!((m2012_velocity(p, 0.7, 1.0, f) - v).abs() < 1e-9, "v = {v}");
    }
}

#[test]
fn isometric_force_at_optimal_length_and_full_activation() {
    let (kind, m) = ong_soleus();
    let p = &m.params;
    let cos0 = m.pennation_angle.cos();
    // tendon strain at which the tendon carries F_max cos(alpha0)
    let (mut lo, mut hi) = (0.0, 0.2);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if tendon_force_norm(kind, p, mid).0 < cos0 { lo = mid } else { hi = mid }
    }
    let mtu = m.optimal_fiber_length * cos0 + m.tendon_slack_length * (1.0 + lo);
    let l = equilibrium_fiber_length(kind, &m, 1.0, mtu);
    assert!((l - m.optimal_fiber_length).abs() < 1e-9, "equilibrium fiber {l}");
    let e = eval_compliant(kind, &m, 1.0, l, mtu);
    assert!((e.tendon_force - m.max_isometric_force * cos0).abs() < 1e-6 * m.max_isometric_force);
    assert!(e.fiber_velocity.abs() < 1e-6, "isometric: v = {}", e.fiber_velocity);
}

#[test]
fn activation_rises_faster_than_it_falls() {
    let (_, m) = ong_soleus();
    let p = &m.params;
    let mut a = p.minimum_activation;
    let mut t_up = 0.0;
    while a < 0.9 {
        a = step_activation(p, 1.0, a, 1e-4);
        t_up += 1e-4;
    }
    let mut t_down = 0.0;
    while a > 0.1 {
        a = step_activation(p, 0.0, a, 1e-4);
        t_down += 1e-4;
    }
    assert!(t_up < t_down, "rise {t_up} s, fall {t_down} s");
    assert!(t_up > 0.01 && t_up < 0.1);
}

#[test]
fn analytic_fiber_velocity_slope_matches_finite_difference() {
    for name in ["ong2019", "h0918v3"] {
        let m = model(name);
        for mu in &m.muscles {
            for &(a, ln, strain) in &[(0.05, 0.9, 0.01), (0.5, 1.05, 0.03), (1.0, 0.8, 0.045)] {
                let l = ln * mu.optimal_fiber_length;
                let cos = cos_pennation(mu, l);
                let mtu = l * cos + mu.tendon_slack_length * (1.0 + strain);
                let e = eval_compliant(m.muscle_model, mu, a, l, mtu);
                let h = 1e-7 * mu.optimal_fiber_length;
                let e2 = eval_compliant(m.muscle_model, mu, a, l + h, mtu);
                let e1 = eval_compliant(m.muscle_model, mu, a, l - h, mtu);
                let fd = (e2.fiber_velocity - e1.fiber_velocity) / (2.0 * h);
                // the active force-length term is left out of the analytic slope on purpose
                let tol = 0.3 * fd.abs() + 1.0;
                assert!((fd - e.velocity_slope).abs() < tol, "{name} {}: fd {fd} analytic {}", mu.name, e.velocity_slope);
            }
        }
    }
}

/// Tendon force (N) of `m` at activation `a` over 50 ms while its MTU lengthens at `speed`
/// m/s from equilibrium, sampled every 1 ms: stepping the fiber with `fiber_change` at
/// `h`, passing `forcing_speed` as the MTU speed it is told about.
fn lengthening_forces(kind: MuscleModel, m: &Muscle, a: f64, speed: f64, h: f64, forcing_speed: f64) -> Vec<f64> {
    let l_mtu0 = m.tendon_slack_length + m.optimal_fiber_length * 0.95;
    let mut l = equilibrium_fiber_length(kind, m, a, l_mtu0);
    let n = (0.001 / h).round() as usize;
    let mut out = Vec::new();
    for k in 0..50 * n {
        let l_mtu = l_mtu0 + speed * h * k as f64;
        let f = eval_compliant(kind, m, a, l, l_mtu);
        if k % n == 0 {
            out.push(f.tendon_force);
        }
        l += gaitsim::engine::fiber_change(&f, forcing_speed, h);
    }
    out
}

#[test]
fn stiff_fibers_follow_their_moving_equilibrium() {
    // A relaxed tibialis anterior (activation 0.01) is stretched at 0.3 m/s, as in swing.
    // Its fiber is stiff (s dt < -1.5 at 1 ms), so the update is exponential; with the MTU
    // lengthening included in it, 1 ms steps track the converged force (1 us forward Euler
    // steps). Told the MTU is still, the same update lags a step behind: 8 N, 13 % of the force.
    let model = model("ong2019");
    let m = &model.muscles[model.muscle_index("tib_ant_r").unwrap()];
    let kind = model.muscle_model;
    let (a, w) = (0.01, 0.3);
    let reference = lengthening_forces(kind, m, a, w, 1e-6, w);
    // from 5 ms on: the onset of the stretch is a kink that any one-step method smooths
    let error = |f: &[f64]| f.iter().zip(&reference).skip(5).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let with = error(&lengthening_forces(kind, m, a, w, 1e-3, w));
    let without = error(&lengthening_forces(kind, m, a, w, 1e-3, 0.0));
    let peak = reference.iter().cloned().fold(0.0, f64::max);
    println!("peak {peak:.1} N, error with MTU motion {with:.3} N, without {without:.3} N");
    assert!(peak > 10.0, "the stretch must load the tendon ({peak} N)");
    assert!(with < 0.01 * peak, "1 ms error {with} N of {peak} N");
    assert!(with < 0.1 * without, "{with} N with the MTU motion, {without} N without");
}
