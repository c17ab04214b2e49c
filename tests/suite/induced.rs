//! Induced acceleration analysis: an analytic one-muscle case, the contributions adding up
//! to the model's own accelerations without constraints, and the size of the difference
//! that the foot constraints make on a walking gait of the published model.

use crate::common;

use gaitsim::analysis::frames::replay;
use gaitsim::analysis::induced::{frame_induced, source_names, unconstrained_accelerations, Constraint, Targets, NT, TARGETS};
use gaitsim::analysis::induced_cycles::induced_cycles;
use gaitsim::engine::{self, State};
use gaitsim::io::par::{read_par, values_from_par};
use nalgebra::Vector2;

/// A link on a pin at the origin of a base that is pinned to the ground with its coordinate
/// locked (a fixed base), one muscle from the base to the link, no gravity: the muscle's
/// induced angular acceleration is F r / I_pin.
const ONE_MUSCLE: &str = "
name: one_muscle
gravity: [0.0, 0.0]
muscle_model: thelen2003
bodies:
  - {name: base, mass: 1.0, com: [0.0, 0.0], inertia: 0.01}
  - {name: link, mass: 2.0, com: [0.0, -0.3], inertia: 0.05}
joints:
  - {name: fix, type: revolute, parent: ground, child: base, coordinate: {name: q_base, default: 0.0, range: [-3, 3]}}
  - {name: pin, type: revolute, parent: base, child: link, coordinate: {name: q, default: 0.3, range: [-3, 3]}}
muscles:
  - name: m
    max_isometric_force: 800.0
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.15
    path:
      - {body: base, pos: [0.1, 0.0]}
      - {body: link, pos: [0.05, -0.2]}
";

#[test]
fn one_muscle_on_a_fixed_base_gives_the_analytic_acceleration() {
    let model = common::from_yaml(ONE_MUSCLE);
    let mut st = State::new(&model);
    st.locked[0] = true;
    st.activation[0] = 0.6;
    engine::equilibrate_fibers(&model, &mut st);
    engine::forward(&model, &mut st);
    let f = st.fiber[0].tendon_force;
    assert!(f > 10.0, "the muscle pulls ({f} N)");
    let q = st.q[1];
    let a = Vector2::new(0.1, 0.0);
    let (s, c) = q.sin_cos();
    let b = Vector2::new(c * 0.05 + s * 0.2, s * 0.05 - c * 0.2);
    let e = (a - b).normalize();
    let torque = f * (b.x * e.y - b.y * e.x);
    let i_pin = 0.05 + 2.0 * 0.3 * 0.3;
    let udot = unconstrained_accelerations(&model, &mut st).expect("mass matrix positive definite");
    let names = source_names(&model);
    assert_eq!(names[0], "m");
    let expected = torque / i_pin;
    assert!((udot[(1, 0)] - expected).abs() < 1e-9 * expected.abs(), "induced {} against analytic {expected}", udot[(1, 0)]);
    assert!(udot[(0, 0)].abs() < 1e-12, "the locked base moves: {}", udot[(0, 0)]);
    // no gravity and no speed: nothing else accelerates the link
    for col in 1..udot.ncols() {
        assert!(udot[(1, col)].abs() < 1e-12, "{} induces {}", names[col], udot[(1, col)]);
    }
}

fn published_replay() -> (gaitsim::scenario::Scenario, gaitsim::analysis::frames::Replay) {
    let root = env!("CARGO_MANIFEST_DIR");
    let sc = gaitsim::scenario::load(&format!("{root}/scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    let par = format!("{root}/scenarios/ong2019/init/healthy.par");
    let x = values_from_par(&par, &read_par(&par).unwrap(), &sc.params).unwrap().0;
    let r = replay(&sc, &x, 0.02, 2);
    (sc, r)
}

#[test]
fn contributions_add_up_to_the_model_acceleration_and_constraints_stay_close() {
    let (sc, r) = published_replay();
    let model = &sc.model;
    let tg = Targets::find(model).unwrap();
    let mut st = State::new(model);
    // Without constraints (no foot counts as loaded) every force is a source, so the
    // contributions add up to the simulation's own accelerations and ground reactions.
    let mut worst: f64 = 0.0;
    for f in r.frames.iter().step_by(7).take(1500) {
        f.evaluate(model, &mut st);
        let fr = frame_induced(model, &mut st, &tg, Constraint::Point, f64::INFINITY).expect("evaluates");
        for leg in 0..2 {
            for k in 0..NT {
                let (s, a) = (fr.sum[leg][k], fr.actual[leg][k]);
                worst = worst.max((s - a).abs() / (1.0 + a.abs()));
            }
        }
    }
    assert!(worst < 1e-6, "unconstrained contributions miss the model's accelerations by {worst:e} (relative)");
    // With the loaded feet held, the rigid constraints stand in for the compliant contact:
    // the sum differs from the simulation, by a bounded amount (docs/analysis.md).
    for constraint in [Constraint::Point, Constraint::Rolling] {
        let ic = induced_cycles(model, &r, constraint, 10.0).unwrap();
        assert!(ic.cycles >= 10, "{} cycles", ic.cycles);
        for (k, (d, a)) in ic.check.iter().enumerate() {
            println!("{:?} {}: rms(sum - actual) {d:.3}, rms(actual) {a:.3}", constraint, TARGETS[k]);
        }
        for (k, name) in TARGETS.iter().enumerate() {
            println!("  single-limb stance {name}: sum {:.3}, actual {:.3}", ic.sum.single_limb[k].0, ic.actual.single_limb[k].0);
        }
        // over all frames, impacts included, the held feet carry the weight like the contact
        let (d, a) = ic.check[6];
        assert!(d < 0.4 * a, "{constraint:?}: vertical ground reaction off by {d:.1} N rms (actual {a:.1})");
        // in single-limb stance the constrained model supports the body as the simulation does
        let (sum, actual) = (ic.sum.single_limb[6].0, ic.actual.single_limb[6].0);
        assert!((sum - actual).abs() < 0.15 * actual, "{constraint:?}: single-limb-stance ground reaction {sum:.1} N against {actual:.1} N");
        let (sum, actual) = (ic.sum.single_limb[1].0, ic.actual.single_limb[1].0);
        assert!((sum - actual).abs() < 1.5, "{constraint:?}: single-limb-stance vertical acceleration {sum:.2} against {actual:.2} m/s^2");
        // A held foot lets the ground carry part of the weight: gravity alone accelerates the
        // mass centre down, but by less than g.
        let g = ic.sources.iter().find(|s| s.label == "gravity").unwrap().single_limb[1].0;
        assert!(g < 0.0 && g > -9.81, "{constraint:?}: gravity's single-limb-stance support {g}");
    }
}
