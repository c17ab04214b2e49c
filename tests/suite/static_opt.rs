//! Static optimization: the inverse dynamics of a walking rollout equals the muscles'
//! generalized forces, criterion II recovers forces that are its own optimum, a frame no
//! muscle set can balance gets a finite reported reserve, and criterion IV's LP meets its
//! equations and the min-max property (docs/static_optimization.md).


use gaitsim::analysis::frames::{replay, Replay};
use gaitsim::analysis::static_opt::*;
use gaitsim::engine::{self, State};
use gaitsim::io::par::{read_par, values_from_par};
use gaitsim::model::Model;
use gaitsim::muscle;
use gaitsim::scenario::Scenario;

const SCENARIO: &str = "scenarios/ong2019/healthy_self_selected.yaml";
const PAR: &str = "scenarios/ong2019/init/healthy.par";

fn root(p: &str) -> String {
    format!("{}/{p}", env!("CARGO_MANIFEST_DIR"))
}

/// The published model walking from the shipped initial guess, replayed for `duration` s.
fn short_walk(duration: f64) -> (Scenario, Replay) {
    let mut sc = gaitsim::scenario::load(&root(SCENARIO)).expect("scenario loads");
    sc.simulation.duration = duration;
    let entries = read_par(&root(PAR)).expect("par reads");
    let x = values_from_par(&root(PAR), &entries, &sc.params).expect("par matches").0;
    let r = replay(&sc, &x, 0.02, 2);
    (sc, r)
}

/// The published model at its default pose, evaluated, and the problem at its actuated coordinates.
fn default_pose() -> (Model, State, FrameProblem, Vec<MuscleAtFrame>) {
    let sc = gaitsim::scenario::load(&root(SCENARIO)).expect("scenario loads");
    let model = (*sc.model).clone();
    let mut st = State::new(&model);
    engine::forward(&model, &mut st);
    let coords = actuated_coordinates(&model, &st);
    let p = frame_problem(&model, &st, &coords);
    let m = muscle_states(&model, &st);
    (model, st, p, m)
}

fn times_r(p: &FrameProblem, f: &[f64]) -> Vec<f64> {
    p.moment_arms.iter().map(|arms| arms.iter().zip(f).map(|(r, f)| r * f).sum()).collect()
}

#[test]
fn inverse_dynamics_equals_the_muscle_generalized_forces_of_a_rollout() {
    let (sc, r) = short_walk(0.6);
    let model = &*sc.model;
    let mut st = State::new(model);
    let coords = actuated_coordinates(model, &st);
    let names: Vec<&str> = coords.iter().map(|&j| model.coordinates[j].name.as_str()).collect();
    assert_eq!(names, ["hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l", "knee_angle_l", "ankle_angle_l"]);
    let (mut checked, mut in_contact) = (0, 0);
    for f in r.frames.iter().step_by(7) {
        f.evaluate(model, &mut st);
        let tau = inverse_dynamics(model, &st);
        let q = muscle_generalized_forces(&st);
        let scale = coords.iter().fold(1.0f64, |a, &j| a.max(q[j].abs()));
        assert!(scale > 5.0, "muscles make moments at t = {}", f.time);
        for &j in &coords {
            assert!((tau[j] - q[j]).abs() <= 1e-9 * scale, "t = {}: {}: inverse dynamics {} vs muscles {}", f.time, model.coordinates[j].name, tau[j], q[j]);
        }
        // nothing but the muscles drives the pelvis, so its residual is zero too
        for j in (0..model.ndof()).filter(|j| !coords.contains(j)) {
            assert!(tau[j].abs() <= 1e-9 * model.total_mass * 9.81, "t = {}: pelvis residual {} at {}", f.time, tau[j], model.coordinates[j].name);
        }
        in_contact += (st.grf[0].y + st.grf[1].y > 10.0) as usize;
        checked += 1;
    }
    assert!(checked > 30 && in_contact > 30, "{checked} frames, {in_contact} with ground contact");
}

#[test]
fn the_force_activation_map_is_the_muscle_model() {
    let (sc, r) = short_walk(0.3);
    let model = &*sc.model;
    let mut st = State::new(model);
    r.frames[r.frames.len() / 2].evaluate(model, &mut st);
    for (mi, (m, mf)) in model.muscles.iter().zip(muscle_states(model, &st)).enumerate() {
        assert!((mf.force_at(mf.true_activation) - mf.true_force).abs() <= 1e-9 * m.max_isometric_force, "{}", m.name);
        // the remainder at zero activation is Thelen's passive fiber force along the tendon
        let l = st.fiber_length[mi].max(muscle::min_fiber_length(m));
        let fpe = muscle::passive_force_length(model.muscle_model, &m.params, l / m.optimal_fiber_length).0;
        let passive = fpe * muscle::cos_pennation(m, l) * m.max_isometric_force;
        assert!((mf.passive_force - passive).abs() <= 1e-6 * m.max_isometric_force, "{}: {} vs {passive}", m.name, mf.passive_force);
        assert!((mf.activation_for(mf.true_force) - mf.true_activation).abs() < 1e-9, "{}", m.name);
    }
}

/// Forces that are criterion II's optimum for the moments they make: F = F0^2 max(0, R^T l)
/// meets the KKT conditions of min sum (F/F0)^2 subject to R F = tau, F >= 0, with
/// multiplier 2 l (muscles with R^T l <= 0 are at their bound, the others stationary).
#[test]
fn criterion_ii_recovers_forces_that_are_its_optimum() {
    let (_, _, mut p, muscles) = default_pose();
    let lambda = [1.0, -0.7, 0.4, -0.3, 0.8, -1.0];
    let g: Vec<f64> = (0..muscles.len()).map(|m| p.moment_arms.iter().zip(&lambda).map(|(row, l)| row[m] * l).sum()).collect();
    let gmax = g.iter().zip(&muscles).map(|(g, m)| g * m.max_isometric_force).fold(0.0, f64::max);
    let target: Vec<f64> = g.iter().zip(&muscles).map(|(g, m)| 0.5 / gmax * m.max_isometric_force.powi(2) * g.max(0.0)).collect();
    let active = target.iter().filter(|f| **f > 0.0).count();
    assert!(active >= 4 && active < muscles.len(), "{active} muscles active in the constructed optimum");
    p.moments = times_r(&p, &target);
    for c in [Criterion::II, Criterion::III] {
        let s = solve_frame(&p, &muscles, c);
        assert!(s.solved);
        for (i, (f, t)) in s.force.iter().zip(&target).enumerate() {
            assert!((f - t).abs() <= 1e-4 * muscles[i].max_isometric_force, "{}: muscle {i}: {f} vs {t}", c.name());
        }
        assert!(s.max_reserve < 1e-3, "{}: reserve {}", c.name(), s.max_reserve);
    }
    // criterion I's optimum with the same multipliers has no F0 weighting
    let g_top = g.iter().fold(0.0f64, |a, v| a.max(*v));
    let target_i: Vec<f64> = g.iter().map(|v| 500.0 * v.max(0.0) / g_top).collect();
    p.moments = times_r(&p, &target_i);
    let s = solve_frame(&p, &muscles, Criterion::I);
    for (i, (f, t)) in s.force.iter().zip(&target_i).enumerate() {
        assert!((f - t).abs() <= 1e-3, "criterion I: muscle {i}: {f} vs {t}");
    }
}

#[test]
fn a_frame_no_muscle_can_balance_gets_a_finite_reported_reserve() {
    let (model, _, mut p, muscles) = default_pose();
    // a coordinate no muscle crosses, and a knee moment far beyond the muscles (OpenSim's
    // criterion bounds activation by 1)
    let tilt = model.coordinate_index("pelvis_tilt").expect("pelvis_tilt");
    let knee = p.coordinates.iter().position(|&j| model.coordinates[j].name == "knee_angle_r").expect("knee");
    p.coordinates.push(tilt);
    p.moment_arms.push(vec![0.0; muscles.len()]);
    p.moments = vec![0.0; p.coordinates.len()];
    p.moments[knee] = 1.0e5;
    *p.moments.last_mut().expect("row") = 50.0;
    for c in Criterion::ALL {
        let s = solve_frame(&p, &muscles, c);
        assert!(s.force.iter().chain(&s.activation).chain(&s.reserve).all(|v| v.is_finite()), "{}: non-finite result", c.name());
        let tilt_reserve = *s.reserve.last().expect("row");
        assert!((tilt_reserve - 50.0).abs() < 1e-3, "{}: pelvis_tilt reserve {tilt_reserve}", c.name());
        assert!(s.max_reserve.is_finite() && s.max_reserve >= 50.0, "{}: max reserve {}", c.name(), s.max_reserve);
        // the reserve is exactly what the muscles leave: moments - R F
        let made = times_r(&p, &s.force);
        for (k, (m, r)) in p.moments.iter().zip(&s.reserve).enumerate() {
            assert!((made[k] + r - m).abs() < 1e-6 * m.abs().max(1.0), "{}: row {k}", c.name());
        }
        if c == Criterion::OpenSim {
            assert!(s.reserve[knee] > 1.0e4, "opensim: the knee moment is beyond full activation, reserve {}", s.reserve[knee]);
            assert!(s.activation.iter().all(|a| *a <= 1.0 + 1e-9));
        }
    }
}

fn muscle(f0: f64) -> MuscleAtFrame {
    MuscleAtFrame { max_isometric_force: f0, active_force: f0, passive_force: 0.0, activation_bounds: (0.0, 1.0), true_force: 0.0,
        true_activation: 0.0, excitation: 0.0 }
}

#[test]
fn criterion_iv_meets_the_moments_and_minimises_the_largest_ratio() {
    // one joint: two agonists share the moment at one ratio, the antagonist stays off
    let p = FrameProblem { coordinates: vec![0], moment_arms: vec![vec![0.05, 0.03, -0.04]], moments: vec![40.0] };
    let ms = [muscle(1000.0), muscle(2000.0), muscle(1500.0)];
    let s = solve_frame(&p, &ms, Criterion::IV);
    let t = 40.0 / (0.05 * 1000.0 + 0.03 * 2000.0);
    // (the second stage's margin on t leaves a reserve of a few 1e-6 N m)
    assert!(s.solved && s.max_reserve < 1e-4, "reserve {}", s.max_reserve);
    assert!((s.force[0] / 1000.0 - t).abs() < 1e-5 * t && (s.force[1] / 2000.0 - t).abs() < 1e-5 * t, "{:?} vs ratio {t}", s.force);
    assert!(s.force[2].abs() < 1e-6, "antagonist {}", s.force[2]);
    // two joints and a biarticular muscle: F1 and F3 follow from F2, so the min-max is
    // the minimum over F2 of the largest ratio, found here by a fine scan
    let p = FrameProblem { coordinates: vec![0, 1], moment_arms: vec![vec![0.05, 0.03, 0.0], vec![0.0, 0.04, 0.02]], moments: vec![30.0, 20.0] };
    let ms = [muscle(800.0), muscle(1200.0), muscle(600.0)];
    let s = solve_frame(&p, &ms, Criterion::IV);
    let made = times_r(&p, &s.force);
    assert!((made[0] - 30.0).abs() < 1e-4 && (made[1] - 20.0).abs() < 1e-4, "moments {made:?}");
    let ratio = |f: &[f64]| f.iter().zip(&ms).map(|(f, m)| f / m.max_isometric_force).fold(f64::NEG_INFINITY, f64::max);
    let best = (0..=200_000).map(|k| {
        let f2 = k as f64 * 500.0 / 200_000.0;
        let f = [(30.0 - 0.03 * f2) / 0.05, f2, (20.0 - 0.04 * f2) / 0.02];
        if f.iter().all(|v| *v >= 0.0) { ratio(&f) } else { f64::INFINITY }
    }).fold(f64::INFINITY, f64::min);
    assert!((ratio(&s.force) - best).abs() < 1e-5, "largest ratio {} vs scanned minimum {best}", ratio(&s.force));
    assert!(s.force.iter().all(|f| *f >= 0.0));
}

#[test]
fn physiological_activations_stay_reachable_from_the_previous_frame() {
    let (sc, r) = short_walk(0.4);
    let model = &*sc.model;
    let mut st = State::new(model);
    let coords = actuated_coordinates(model, &st);
    let frames: Vec<FrameData> = r.frames[100..160].iter().map(|f| {
        f.evaluate(model, &mut st);
        FrameData { time: f.time, problem: frame_problem(model, &st, &coords), muscles: muscle_states(model, &st), id_error: 0.0, residual: 0.0 }
    }).collect();
    let sols = solve_frames(model, &frames, Criterion::Physiological, r.step);
    for k in 1..sols.len() {
        let dt = frames[k].time - frames[k - 1].time;
        for (i, m) in model.muscles.iter().enumerate() {
            let a0 = sols[k - 1].activation[i];
            let (lo, hi) = (muscle::step_activation(&m.params, 0.0, a0, dt), muscle::step_activation(&m.params, 1.0, a0, dt));
            let a = sols[k].activation[i];
            assert!(a >= lo - 1e-9 && a <= hi + 1e-9, "frame {k} {}: {a} outside [{lo}, {hi}]", m.name);
        }
        assert!(sols[k].solved && sols[k].max_reserve.is_finite());
    }
}

#[test]
fn on_off_agreement_counts_frames_in_the_same_state() {
    // on above 20 % of the range from the minimum
    assert_eq!(on_off(&[0.01, 0.02, 0.5, 1.01]), [false, false, true, true]);
    assert_eq!(on_off(&[0.3; 4]), [false; 4]);
    assert!((onoff_agreement(&[0.0, 0.0, 1.0, 1.0], &[0.0, 1.0, 1.0, 0.0]) - 0.5).abs() < 1e-12);
    assert!(pearson(&[1.0, 1.0, 1.0], &[1.0, 2.0, 3.0]).is_nan());
}

#[test]
fn the_command_refuses_bad_flags_and_existing_output() {
    let exe = env!("CARGO_BIN_EXE_gaitsim");
    let result = root("results/ong2019/healthy_self_selected");
    let out = std::process::Command::new(exe).args(["static-opt", &result, "--criterion", "V"]).output().expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--criterion") && err.contains("unknown criterion `V`"), "{err}");
    let scratch = crate::common::Scratch::new("so-test");
    let dir = scratch.join("so-test");
    std::fs::create_dir_all(&dir).expect("temp dir");
    std::fs::write(dir.join("x.txt"), "x").expect("file");
    let out = std::process::Command::new(exe).args(["static-opt", &result, "--criterion", "II", "--out"]).arg(&dir).output().expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--out") && err.contains("--force"), "{err}");
}

#[test]
fn the_command_writes_the_table_forces_and_report() {
    let exe = env!("CARGO_BIN_EXE_gaitsim");
    let result = root("results/ong2019/healthy_self_selected");
    let scratch = crate::common::Scratch::new("so-run");
    let dir = scratch.join("so-run");
    let out = std::process::Command::new(exe).args(["static-opt", &result, "--criterion", "ii", "--out"]).arg(&dir).output().expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(stdout.lines().filter(|l| l.starts_with("II ")).count(), 18, "{stdout}");
    let table = std::fs::read_to_string(dir.join("static_opt.csv")).expect("table");
    assert!(table.starts_with("criterion,muscle,force_rmse_N,force_r,activation_r,onoff_agreement,max_reserve_Nm\n"));
    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(dir.join("static_opt.json")).expect("json")).expect("parses");
    let c = &json["criteria"][0];
    assert_eq!(c["criterion"], "II");
    assert!(c["max_reserve_Nm"].as_f64().expect("number") < 1.0 && c["unsolved_frames"] == 0, "{c}");
    let soleus = c["muscles"].as_array().expect("muscles").iter().find(|m| m["muscle"] == "soleus_r").expect("soleus_r");
    assert!(soleus["force_r"].as_f64().expect("r") > 0.9, "{soleus}");
    assert!(json["inverse_dynamics"]["max_relative_error_vs_muscle_forces"].as_f64().expect("id") < 1e-9);
    let forces = std::fs::read_to_string(dir.join("forces_II.csv")).expect("forces");
    assert!(forces.lines().next().expect("header").starts_with("time,hamstrings_r.true_force_N,hamstrings_r.so_force_N,"));
    assert!(dir.join("forces_II.png").exists() && dir.join("forces_II.svg").exists());
    // a second run into the same folder needs --force
    let again = std::process::Command::new(exe).args(["static-opt", &result, "--criterion", "II", "--out"]).arg(&dir).output().expect("runs");
    assert!(!again.status.success());
}
