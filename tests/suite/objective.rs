//! Objective terms: metabolic power in limiting cases worked by hand from Umberger 2003 /
//! Uchida 2016, the speed term's stated limits, and head acceleration against kinematics.

use crate::common;

use gaitsim::engine::{forward, point_acceleration, State};
use gaitsim::objective::{out_of_range, recruited_slow_fraction, speed_term, umberger_power};

const MASS: f64 = 0.5; // kg
const VMAX: f64 = 10.0; // l_opt/s

#[test]
fn metabolic_power_limits() {
    // resting muscle: the heat rate floor of 1 W/kg
    assert!((umberger_power(MASS, 0.5, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, VMAX) - 1.0 * MASS).abs() < 1e-12);
    // full isometric activation at l_opt: activation-maintenance only, 1.5 (128 (1 - 0.5) + 25)
    let am = 1.5 * (128.0 * 0.5 + 25.0);
    assert!((umberger_power(MASS, 0.5, 1.0, 1.0, 1.0, 0.0, 1.0, 1000.0, 0.0, VMAX) - am * MASS).abs() < 1e-9);
    // slow fibers cost less to maintain
    assert!(umberger_power(MASS, 0.8, 1.0, 1.0, 1.0, 0.0, 1.0, 1000.0, 0.0, VMAX) < am * MASS);
    // shortening at 1 l_opt/s, 1000 N active force, l_opt 0.1 m: shortening heat with
    // alpha_ST = 100 / (VMAX / 2.5) = 25, alpha_FT = 153 / VMAX = 15.3, plus work F v / m
    let v = -1.0;
    let sl = 1.5 * (25.0 * 0.5 + 15.3 * 0.5) * -v;
    let w = 1000.0 * 0.1 / MASS;
    let p = umberger_power(MASS, 0.5, 1.0, 1.0, 1.0, v, 1.0, 1000.0, v * 0.1, VMAX);
    assert!((p - (am + sl + w) * MASS).abs() < 1e-9, "{p}");
    // lengthening: heat 4 alpha_ST v (Uchida 2016 / Umberger 2003), negative work included
    let v = 0.5;
    let hl = 1.5 * 4.0 * 25.0 * v;
    let w = -1000.0 * (v * 0.1) / MASS;
    let p = umberger_power(MASS, 0.5, 1.0, 1.0, 1.0, v, 1.0, 1000.0, v * 0.1, VMAX);
    let expected = (am + hl + w).max(0.0) * MASS;
    assert!((p - expected).abs() < 1e-9, "{p} vs {expected}");
    // on the descending limb the maintenance heat scales with 0.4 + 0.6 f_iso
    let p = umberger_power(MASS, 0.5, 1.0, 1.0, 1.3, 0.0, 0.5, 500.0, 0.0, VMAX);
    assert!((p - am * (0.4 + 0.6 * 0.5) * MASS).abs() < 1e-9);
}

#[test]
fn slow_fibers_are_recruited_first() {
    // Bhargava 2004: only slow fibers at vanishing excitation, the muscle's own mix at full
    assert_eq!(recruited_slow_fraction(0.3, 0.0), 1.0);
    assert!((recruited_slow_fraction(0.3, 1e-6) - 1.0).abs() < 1e-5);
    assert!((recruited_slow_fraction(0.3, 1.0) - 0.3).abs() < 1e-12);
    // u = 0.5, half slow: sin(pi/4) / (sin(pi/4) + 1 - cos(pi/4)) = 1/sqrt(2)
    assert!((recruited_slow_fraction(0.5, 0.5) - 0.5f64.sqrt()).abs() < 1e-12);
    let mut last = 1.0;
    for k in 1..=100 {
        let r = recruited_slow_fraction(0.5, k as f64 / 100.0);
        assert!(r <= last + 1e-15 && r >= 0.5 - 1e-12, "not monotonic at {k}: {r}");
        last = r;
    }
    // so a weakly excited muscle costs less to keep active than with a fixed 50 % mix
    let u = 0.05;
    let recruited = umberger_power(MASS, recruited_slow_fraction(0.5, u), u, u, 1.0, 0.0, 1.0, 10.0, 0.0, VMAX);
    let fixed = umberger_power(MASS, 0.5, u, u, 1.0, 0.0, 1.0, 10.0, 0.0, VMAX);
    let ratio = (128.0 * (1.0 - recruited_slow_fraction(0.5, u)) + 25.0) / (128.0 * 0.5 + 25.0);
    assert!((recruited / fixed - ratio).abs() < 1e-9, "{recruited} {fixed} {ratio}");
}

#[test]
fn metabolic_power_is_never_negative() {
    // strong eccentric work must not produce energy (Uchida 2016)
    for k in 0..200 {
        let t = k as f64 / 200.0;
        let v = 4.0 * t;
        let p = umberger_power(MASS, 0.3 + 0.4 * t, 0.2 + 0.8 * t, 0.5, 0.8 + 0.4 * t, v, 0.9, 3000.0, v * 0.1, VMAX);
        assert!(p >= 0.0, "negative metabolic power {p}");
    }
}

#[test]
fn speed_term_limits() {
    let (t_des, lo, hi) = (10.0, 1.2, 1.3);
    // every step in range for the full duration: 0
    let marks: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 1.25 * i as f64)).collect();
    let (j, speeds) = speed_term(&marks, (10.0, 12.5), t_des, lo, hi);
    assert!(j.abs() < 1e-12 && speeds.len() == 10, "{j}");
    // a fall at once: 1
    let (j, _) = speed_term(&[(0.0, 0.0)], (0.0, 0.0), t_des, lo, hi);
    assert_eq!(j, 1.0);
    // in range for half the time, then a fall: 0.5 (walking longer lowers J_spd)
    let (j, _) = speed_term(&marks[..6], (5.0, 6.25), t_des, lo, hi);
    assert!((j - 0.5).abs() < 1e-12, "{j}");
    // all steps 0.5 m/s too slow: each step earns half
    let slow: Vec<(f64, f64)> = (0..10).map(|i| (i as f64, 0.7 * i as f64)).collect();
    let (j, _) = speed_term(&slow, (10.0, 7.0), t_des, lo, hi);
    assert!((j - 0.5).abs() < 1e-12, "{j}");
    assert!((out_of_range(1.0, 1.2, 1.3) - 0.2).abs() < 1e-12);
    assert!((out_of_range(1.5, 1.2, 1.3) - 0.2).abs() < 1e-12);
    assert_eq!(out_of_range(1.25, 1.2, 1.3), 0.0);
}

#[test]
fn head_acceleration_matches_kinematics() {
    // free fall from rest with no internal forces: every point accelerates at g
    let model = common::passive_skeleton();
    let mut st = State::new(&model);
    st.q[model.coordinate_index("pelvis_ty").unwrap()] = 3.0;
    forward(&model, &mut st);
    let torso = model.segments.iter().position(|s| s.name == "pelvis").unwrap();
    let a = point_acceleration(&model, &st, torso, &nalgebra::Vector2::new(0.0, 0.6));
    assert!((a - model.gravity).norm() < 1e-9, "{a:?}");
    // a swinging pendulum chain: the analytic acceleration equals the central difference
    // of the point velocity
    let chain = common::pendulum_chain(3, "rk4", 1e-5);
    let mut st = State::new(&chain);
    for i in 0..3 {
        st.q[i] = 0.3 * (i as f64 + 1.0);
        st.u[i] = 0.5 - 0.4 * i as f64;
    }
    let tip = nalgebra::Vector2::new(0.1, -0.5);
    let vel = |st: &mut State| {
        gaitsim::engine::kinematics(&chain, st);
        let k = &st.seg[2];
        k.point_velocity(&k.point(&tip))
    };
    forward(&chain, &mut st);
    let a = point_acceleration(&chain, &st, 2, &tip);
    let h = 1e-5;
    let mut fwd = st.clone();
    gaitsim::engine::step_rk4(&chain, &mut fwd, h);
    let mut back = st.clone();
    gaitsim::engine::step_rk4(&chain, &mut back, -h);
    let fd = (vel(&mut fwd) - vel(&mut back)) / (2.0 * h);
    assert!((a - fd).norm() < 1e-5 * (1.0 + a.norm()), "{a:?} vs {fd:?}");
}

/// Sampling the objective every fifth step (SCONE's measure step) leaves the gait exactly as
/// it was and moves J by its quadrature only: well inside the integration error of the
/// 2 ms step (0.42 %, docs/engine.md), yet not zero, so the sparse samples are weighted.
#[test]
fn a_coarser_measure_step_changes_only_the_quadrature_of_j() {
    let root = env!("CARGO_MANIFEST_DIR");
    let (scenario, par) = (format!("{root}/scenarios/ong2019/healthy_self_selected.yaml"), format!("{root}/scenarios/ong2019/init/healthy.par"));
    let mut sc = gaitsim::scenario::load(&scenario).expect("scenario loads");
    sc.simulation.duration = 5.0;
    let entries = gaitsim::io::par::read_par(&par).expect("par reads");
    let x = gaitsim::io::par::values_from_par(&par, &entries, &sc.params).expect("par matches").0;
    sc.simulation.set_measure_every(std::num::NonZeroU64::MIN);
    let every = gaitsim::rollout::rollout(&sc, &x);
    sc.simulation.set_measure_every(std::num::NonZeroU64::new(5).unwrap());
    let fifth = gaitsim::rollout::rollout(&sc, &x);
    assert!(!every.fell && every.steps >= 6, "walks: {every:?}");
    assert_eq!((every.distance.to_bits(), every.duration.to_bits(), every.steps), (fifth.distance.to_bits(), fifth.duration.to_bits(), fifth.steps));
    let rel = (fifth.terms.total - every.terms.total).abs() / every.terms.total;
    assert!(rel > 0.0 && rel < 0.002, "J {} against {} (relative {rel})", fifth.terms.total, every.terms.total);
}
