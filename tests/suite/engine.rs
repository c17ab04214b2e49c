//! Physics checks of the multibody engine: analytic cases, energy, convergence, symmetry,
//! static equilibrium on the contact law.

use crate::common;
use crate::common::*;
use gaitsim::engine::{self, mechanical_energy, State};
use gaitsim::model::{Integrator, Model};

fn run(model: &Model, st: &mut State, duration: f64, dt: f64) {
    let n = (duration / dt).round() as usize;
    for _ in 0..n {
        engine::step(model, st, dt);
        assert!(!st.diverged, "diverged at t = {}", st.time);
    }
}

#[test]
fn free_fall_matches_analytic_parabola() {
    let mut m = passive_skeleton();
    m.integrator = Integrator::Rk4;
    let mut st = State::new(&m);
    let ty = m.coordinate_index("pelvis_ty").unwrap();
    let tx = m.coordinate_index("pelvis_tx").unwrap();
    st.u[tx] = 1.3;
    st.u[ty] = 0.4;
    let (y0, x0) = (st.q[ty], st.q[tx]);
    run(&m, &mut st, 0.5, 0.001);
    let t = st.time;
    // With no joint motion the tree is one rigid body and its origin falls on a parabola.
    let g = m.gravity.y;
    assert!((st.q[ty] - (y0 + 0.4 * t + 0.5 * g * t * t)).abs() < 1e-9, "y = {}", st.q[ty]);
    assert!((st.q[tx] - (x0 + 1.3 * t)).abs() < 1e-9);
    for i in 0..m.ndof() {
        if i != tx && i != ty {
            assert!(st.q[i].abs() < 1e-9, "{} moved", m.coordinates[i].name);
        }
    }
}

#[test]
fn small_pendulum_period_matches_analytic() {
    let m = pendulum_chain(1, "rk4", 0.0005);
    let mut st = State::new(&m);
    st.q[0] = 0.01;
    // physical pendulum: T = 2 pi sqrt(I_pivot / (m g l))
    let (mass, l, ic): (f64, f64, f64) = (1.0, 0.25, 0.02);
    let period = 2.0 * std::f64::consts::PI * ((ic + mass * l * l) / (mass * 9.81 * l)).sqrt();
    // time of the first sign change of q from +amplitude = a quarter period
    let dt = 0.0005;
    let mut prev = st.q[0];
    let mut crossing = None;
    while st.time < period {
        engine::step(&m, &mut st, dt);
        if prev > 0.0 && st.q[0] <= 0.0 {
            let frac = prev / (prev - st.q[0]);
            crossing = Some(st.time - dt + frac * dt);
            break;
        }
        prev = st.q[0];
    }
    let quarter = crossing.expect("pendulum swings through zero");
    assert!((quarter - period / 4.0).abs() / (period / 4.0) < 1e-4, "quarter {quarter} vs {}", period / 4.0);
}

#[test]
fn passive_skeleton_conserves_energy() {
    // Free-floating 10-dof skeleton with the spline-coupled knee, no damping anywhere.
    let mut m = passive_skeleton();
    m.integrator = Integrator::Rk4;
    let mut st = State::new(&m);
    let names = ["hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "lumbar_extension", "pelvis_tilt"];
    let speeds = [2.0, -3.0, 4.0, -1.5, 2.5, 1.0, 0.7];
    for (n, s) in names.iter().zip(speeds) {
        st.u[m.coordinate_index(n).unwrap()] = s;
    }
    st.q[m.coordinate_index("knee_angle_l").unwrap()] = -0.8;
    let (k0, p0) = mechanical_energy(&m, &mut st);
    run(&m, &mut st, 1.0, 0.0005);
    let (k1, p1) = mechanical_energy(&m, &mut st);
    let e0 = k0 + p0;
    let drift = ((k1 + p1) - e0).abs() / k0;
    assert!(drift < 1e-6, "relative energy drift {drift} (E0 {e0}, E1 {})", k1 + p1);
    // and it really moved
    assert!((k1 - k0).abs() > 1e-3 * k0 || (p1 - p0).abs() > 1e-3);
}

#[test]
fn pendulum_chain_conserves_energy_with_semi_implicit_euler_bounded() {
    // Symplectic Euler does not drift secularly: the error stays bounded and shrinks with dt.
    let mut errs = vec![];
    for dt in [0.002, 0.001] {
        let m = pendulum_chain(3, "semi_implicit_euler", dt);
        let mut st = State::new(&m);
        st.q[0] = 1.0;
        st.q[1] = -0.5;
        let (k0, p0) = mechanical_energy(&m, &mut st);
        let mut worst: f64 = 0.0;
        for _ in 0..(3.0 / dt) as usize {
            engine::step(&m, &mut st, dt);
            let (k, p) = mechanical_energy(&m, &mut st);
            worst = worst.max(((k + p) - (k0 + p0)).abs());
        }
        errs.push(worst);
    }
    let scale = 9.81 * 3.0; // order of the potential energy swing, J
    assert!(errs[0] / scale < 0.05, "energy error {:?}", errs);
    assert!(errs[1] < 0.7 * errs[0], "energy error does not shrink with dt: {:?}", errs);
}

fn final_state(m: &Model, dt: f64, t: f64) -> gaitsim::model::VecN {
    let mut st = State::new(m);
    st.q[0] = 1.2;
    st.q[1] = -0.7;
    st.q[2] = 0.3;
    let n = (t / dt).round() as usize;
    for _ in 0..n {
        engine::step(m, &mut st, dt);
    }
    st.q
}

#[test]
fn integrators_converge_at_their_order() {
    let t = 0.4;
    let reference = final_state(&pendulum_chain(3, "rk4", 1e-4), 1e-4, t);
    for (method, order) in [("rk4", 4.0), ("semi_implicit_euler", 1.0)] {
        let mut errs = vec![];
        for dt in [0.004, 0.002, 0.001] {
            let q = final_state(&pendulum_chain(3, method, dt), dt, t);
            errs.push((q - reference).norm());
        }
        let observed = (errs[1] / errs[2]).log2();
        assert!((observed - order).abs() < 0.35, "{method}: observed order {observed}, errors {errs:?}");
    }
}

#[test]
fn left_and_right_stay_identical_from_symmetric_start() {
    let m = model("ong2019");
    let mut st = State::new(&m);
    gaitsim::scenario::start::place_on_ground(&m, &mut st);
    for side in ["r", "l"] {
        st.q[m.coordinate_index(&format!("hip_flexion_{side}")).unwrap()] = 0.2;
        st.q[m.coordinate_index(&format!("knee_angle_{side}")).unwrap()] = -0.3;
        st.u[m.coordinate_index(&format!("ankle_angle_{side}")).unwrap()] = 0.5;
    }
    gaitsim::scenario::start::place_on_ground(&m, &mut st);
    for (i, mm) in m.muscles.iter().enumerate() {
        st.excitation[i] = if mm.name.starts_with("soleus") || mm.name.starts_with("vasti") { 0.4 } else { 0.05 };
    }
    let dt = m.step;
    let mut moved = 0.0f64;
    for _ in 0..500 {
        engine::step(&m, &mut st, dt);
        for c in ["hip_flexion", "knee_angle", "ankle_angle"] {
            let r = st.q[m.coordinate_index(&format!("{c}_r")).unwrap()];
            let l = st.q[m.coordinate_index(&format!("{c}_l")).unwrap()];
            assert!((r - l).abs() < 1e-9, "{c}: right {r} left {l} at t = {}", st.time);
            moved = moved.max((r - 0.2).abs());
        }
    }
    assert!(moved > 1e-3, "the legs did not move");
}

#[test]
fn resting_body_sinks_by_the_hunt_crossley_law() {
    // One rigid body on one sphere, sliding joint only in y (via a planar root with the
    // other coordinates locked): at rest m g = k d^1.5.
    let y = "name: block\ngravity: [0.0, -9.81]\nmuscle_model: thelen2003\nintegration: {method: semi_implicit_euler, step: 0.0005}\n\
bodies:\n  - {name: block, mass: 20.0, com: [0.0, 0.0], inertia: 0.1}\n\
joints:\n  - name: root\n    type: planar\n    parent: ground\n    child: block\n    coordinates:\n      - {name: tilt, default: 0.0, range: [-1, 1]}\n      - {name: x, default: 0.0, range: [-1, 1]}\n      - {name: y, default: 0.06, range: [-1, 1]}\n\
contact:\n  material: {stiffness: 500000.0, dissipation: 1.0, static_friction: 0.8, dynamic_friction: 0.8, transition_velocity: 0.1}\n  spheres:\n    - {name: s, body: block, pos: [0.0, 0.0], radius: 0.05}\n";
    let m = from_yaml(y);
    let mut st = State::new(&m);
    st.locked[0] = true;
    st.locked[1] = true;
    run(&m, &mut st, 3.0, 0.0005);
    let depth = 0.05 - st.q[2];
    let expected = (20.0 * 9.81 / 500000.0f64).powf(2.0 / 3.0);
    assert!((depth - expected).abs() / expected < 1e-3, "depth {depth} vs {expected}");
    assert!(st.u[2].abs() < 1e-6);
}

#[test]
fn standing_model_carries_its_weight_on_the_feet() {
    let m = model("ong2019");
    let mut st = State::new(&m);
    gaitsim::scenario::start::place_on_ground(&m, &mut st);
    for name in ["pelvis_tilt", "pelvis_tx", "hip_flexion_r", "hip_flexion_l", "knee_angle_r", "knee_angle_l", "ankle_angle_r", "ankle_angle_l"] {
        st.locked[m.coordinate_index(name).unwrap()] = true;
    }
    run(&m, &mut st, 2.0, m.step);
    engine::forward(&m, &mut st);
    let weight = m.total_mass * -m.gravity.y;
    let total = st.grf[0].y + st.grf[1].y;
    assert!((total - weight).abs() / weight < 1e-3, "GRF {total} vs weight {weight}");
    assert!((st.grf[0].y - st.grf[1].y).abs() < 1e-6 * weight, "feet share the load equally");
    // each sphere obeys F = k d^1.5 at rest
    for (i, s) in m.spheres.iter().enumerate() {
        let c = st.seg[s.segment].point(&s.pos);
        let d = (s.radius - c.y).max(0.0);
        let f = st.sphere_force[i].y;
        assert!((f - s.stiffness * d.powf(1.5)).abs() < 1e-3 * weight, "sphere {}: {f} vs law", s.name);
    }
}

#[test]
fn mass_matrix_gives_the_kinetic_energy_of_the_segments() {
    // 1/2 u^T M u (composite-rigid-body mass matrix) against the sum over segments of
    // 1/2 m |v_com|^2 + 1/2 I w^2 from their own kinematics, at scattered poses and speeds of
    // the published model (its knees translate along splines)
    let m = common::model("ong2019");
    let mut st = State::new(&m);
    let mut seed = 12345u64;
    let mut uniform = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    for _ in 0..20 {
        for i in 0..m.ndof() {
            st.q[i] = m.coordinates[i].default + 0.6 * uniform();
            st.u[i] = 3.0 * uniform();
        }
        let (kinetic, _) = mechanical_energy(&m, &mut st);
        let mut direct = 0.0;
        for (si, s) in m.segments.iter().enumerate() {
            let k = &st.seg[si];
            let v = k.point_velocity(&k.point(&s.com));
            direct += 0.5 * s.mass * v.norm_squared() + 0.5 * s.inertia * k.omega * k.omega;
        }
        assert!((kinetic - direct).abs() < 1e-10 * direct.max(1.0), "{kinetic} J from M, {direct} J from the segments");
    }
}

/// Simbody's SemiExplicitEuler2 on a passive pendulum chain: as the accuracy tightens the
/// steps shrink (more of them, by about sqrt(10) a decade: the error estimate is second
/// order) and the error against a converged RK4 run shrinks with them (first order in the
/// step, so also about sqrt(10) a decade). A 10 ms interval is the maximum step.
#[test]
fn semi_explicit_euler2_error_and_step_count_follow_the_accuracy() {
    let t = 0.4;
    let reference = final_state(&pendulum_chain(3, "rk4", 1e-4), 1e-4, t);
    let (mut errs, mut steps) = (vec![], vec![]);
    for acc in [1e-3, 1e-4, 1e-5, 1e-6] {
        let mut m = pendulum_chain(3, "semi_explicit_euler2", 0.01);
        m.integration_accuracy = acc;
        let mut st = State::new(&m);
        st.q[0] = 1.2;
        st.q[1] = -0.7;
        st.q[2] = 0.3;
        for _ in 0..(t / 0.01).round() as usize {
            engine::step(&m, &mut st, 0.01);
        }
        assert!(!st.diverged && (st.time - t).abs() < 1e-12);
        errs.push((st.q - reference).norm());
        steps.push(st.se2.steps);
    }
    for k in 1..errs.len() {
        let (e, s) = (errs[k - 1] / errs[k], steps[k] as f64 / steps[k - 1] as f64);
        assert!((2.0..5.0).contains(&e), "error per decade of accuracy: {errs:?}");
        assert!((2.0..5.0).contains(&s), "steps per decade of accuracy: {steps:?}");
    }
}

/// The published solution (case (a)) over its first 0.2 s: the joint angles at each control
/// time approach the converged run (accuracy 1e-7) as the accuracy tightens, with more steps.
/// SCONE 2.4.4 at the published 1e-3 was within 3.2e-3 rad of its own converged run; ours
/// is within 3.9e-3 (docs/scone.md).
#[test]
fn published_solution_converges_with_the_accuracy() {
    let root = env!("CARGO_MANIFEST_DIR");
    let par = format!("{root}/scenarios/ong2019/published/import/initializations/SpecifiedSpeed-125.par");
    let run = |acc: f64| {
        let mut sc = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/published/Unimpaired_model.scone")).unwrap();
        sc.override_integration(None, None, Some(acc)).unwrap();
        sc.simulation.duration = 0.2;
        let entries = gaitsim::io::par::parse_par(&par, &std::fs::read_to_string(&par).unwrap()).unwrap();
        let x = gaitsim::io::par::values_from_par(&par, &entries, &sc.params).unwrap().0;
        let mut r = gaitsim::rollout::Rollout::new(&sc, &x);
        let mut qs = vec![];
        let mut see = |st: &State, _: &gaitsim::control::ControllerState| qs.push(st.q);
        while r.step_observed(&mut see) {}
        let s = r.summary();
        assert!(!s.fell);
        (qs, s.substeps)
    };
    let (reference, _) = run(1e-7);
    let rotational: Vec<usize> = {
        let sc = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/published/Unimpaired_model.scone")).unwrap();
        sc.model.coordinates.iter().enumerate().filter(|(_, c)| !c.name.ends_with("_tx") && !c.name.ends_with("_ty")).map(|(i, _)| i).collect()
    };
    let mut last = (f64::INFINITY, 0);
    for acc in [1e-3, 1e-4, 1e-5] {
        let (qs, steps) = run(acc);
        assert_eq!(qs.len(), reference.len());
        let d = qs.iter().zip(&reference).map(|(a, b)| rotational.iter().map(|&i| (a[i] - b[i]).abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
        assert!(d < 0.6 * last.0 && steps > last.1, "accuracy {acc}: {d} rad in {steps} steps after {last:?}");
        if acc == 1e-3 {
            assert!(d < 4.5e-3, "at the published 1e-3: {d} rad from the converged run");
        }
        last = (d, steps);
    }
}
