//! Scenario files and SCONE parameter files: what loads, what is refused (with file, line
//! and field), and that a .par file survives a write/read round trip.

use crate::common;

use gaitsim::io::par::{format_par, parse_par, values_from_par};
use gaitsim::rollout::rollout;
use gaitsim::scenario::start::{initial_state, static_ground_force};
use gaitsim::scenario;
use std::path::PathBuf;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scenario_path(rel: &str) -> String {
    root().join(rel).display().to_string()
}

/// Write `text` as a scenario next to the shipped ones (so relative paths resolve) and load it.
fn load_text(name: &str, text: &str) -> Result<scenario::Scenario, gaitsim::error::InputError> {
    let dir = crate::common::Scratch::new(&format!("scen-{name}"));
    let p = dir.join("s.yaml");
    let text = text.replace("ROOT", &root().display().to_string());
    std::fs::write(&p, text).unwrap();
    scenario::load(p.to_str().unwrap())
}

const GOOD: &str = "model: ROOT/models/ong2019.yaml
initial_state:
  file: ROOT/scenarios/scone/init/InitStateH0918Gait10ActA.yaml
  ground_load: 0.5
simulation:
  duration: 1
controller:
  stance_load_threshold: \"~0.2<0.01,1>\"
  conditional:
    - states: ES MS
      reflexes:
        - {target: soleus, KF: \"~1.2<0,10>\", delay: 0.02}
";

#[test]
fn the_shipped_scenarios_have_the_documented_parameters() {
    let sc = scenario::load(&scenario_path("scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    assert_eq!(sc.params.len(), 90, "Ong 2019: 90 design variables");
    let init = sc.params.params.iter().filter(|p| p.name.ends_with(".offset")).count();
    assert_eq!(init, 16, "7 angles, 7 angular velocities, pelvis forward and vertical velocity");

    // SCONE's tutorial: the published .par names every parameter, in the same order.
    let sc = scenario::load(&scenario_path("scenarios/scone/h0918_rs2.yaml")).unwrap();
    let par = root().join("../shared/reference/scone/H0918GaitRS2Hfd4.par");
    if let Ok(text) = std::fs::read_to_string(&par) {
        let entries = parse_par("H0918GaitRS2Hfd4.par", &text).unwrap();
        let names: Vec<&str> = entries.iter().map(|e| e.name.as_str()).collect();
        let ours: Vec<&str> = sc.params.params.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ours);
        let (x, coverage) = values_from_par("p", &entries, &sc.params).unwrap();
        assert!(coverage.exact());
        assert_eq!(x[sc.params.index_of("S00011.vasti.KF").unwrap()], 0.82139952);
    } else {
        assert_eq!(sc.params.len(), 53);
    }
}

#[test]
fn par_files_round_trip() {
    let sc = scenario::load(&scenario_path("scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    let n = sc.params.len();
    // awkward values: many digits, tiny, negative, integral
    let best: Vec<f64> = (0..n).map(|i| {
        let p = &sc.params.params[i];
        (p.mean + p.std * ((i as f64 * 0.731).sin() / 3.0)).clamp(p.min, p.max)
    }).collect();
    let mean: Vec<f64> = (0..n).map(|i| 1.0 / (i as f64 + 3.0)).collect();
    let std: Vec<f64> = (0..n).map(|i| 1e-7 * (i + 1) as f64).collect();
    let text = format_par(&sc.params, &best, &mean, &std);
    let entries = parse_par("rt.par", &text).unwrap();
    assert_eq!(entries.len(), n);
    for (i, e) in entries.iter().enumerate() {
        assert_eq!(e.name, sc.params.params[i].name);
        assert_eq!(e.best.to_bits(), best[i].to_bits(), "{}", e.name);
        assert_eq!(e.mean.unwrap().to_bits(), mean[i].to_bits());
        assert_eq!(e.std.unwrap().to_bits(), std[i].to_bits());
    }
    let (x, coverage) = values_from_par("rt.par", &entries, &sc.params).unwrap();
    assert!(coverage.exact());
    assert_eq!(x, best);
    // atomic write and read back from disk
    let scratch = crate::common::Scratch::new("par");
    let dir = scratch.join("par");
    let p = dir.join("best.par");
    gaitsim::io::par::write_par(&p, &sc.params, &best, &mean, &std).unwrap();
    let back = gaitsim::io::par::read_par(p.to_str().unwrap()).unwrap();
    assert_eq!(back, entries);
}

#[test]
fn bad_par_files_name_line_and_parameter() {
    let sc = load_text("par", GOOD).unwrap();
    let e = parse_par("x.par", "stance_load_threshold 0.2 0.2 0.01\nS00011.soleus.KF abc\n").unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (Some(2), "S00011.soleus.KF"), "{e}");
    let e = parse_par("x.par", "a 1\na 2\n").unwrap_err();
    assert_eq!(e.line, Some(2), "{e}");
    // a file of another controller (no entry is a parameter here) is refused at its first line
    let entries = parse_par("x.par", "S00011.gastroc.KF 1\nS00011.tib_ant.KL 2\n").unwrap();
    let e = values_from_par("x.par", &entries, &sc.params).unwrap_err();
    assert_eq!((e.line, e.field.as_str()), (Some(1), "S00011.gastroc.KF"), "{e}");
    assert!(e.message.contains("none of the file's 2 parameters"), "{e}");
    let entries = parse_par("x.par", "S00011.soleus.KF 11\n").unwrap();
    let e = values_from_par("x.par", &entries, &sc.params).unwrap_err();
    assert!(e.message.contains("outside"), "{e}");
    // a partial file keeps the declared means and reports which
    let entries = parse_par("x.par", "S00011.soleus.KF 2.5\n").unwrap();
    let (x, coverage) = values_from_par("x.par", &entries, &sc.params).unwrap();
    assert_eq!(coverage.missing, ["stance_load_threshold"]);
    assert_eq!(x, [0.2, 2.5]);
}

/// Every bad file is refused with the file, the line and the field.
#[test]
fn bad_scenarios_are_refused_with_file_line_and_field() {
    let cases: Vec<(&str, String, u64, &str)> = vec![
        ("unknown_key", GOOD.replace("  duration: 1\n", "  duration: 1\n  durration: 2\n"), 7, "durration"),
        ("bad_type", GOOD.replace("duration: 1", "duration: long"), 6, "duration"),
        ("bad_muscle", GOOD.replace("target: soleus", "target: solues"), 12, "target"),
        ("bad_state", GOOD.replace("states: ES MS", "states: ES Stance"), 10, "states"),
        ("bad_decl", GOOD.replace("~1.2<0,10>", "~12<0,10>"), 12, "KF"),
        ("bad_bounds", GOOD.replace("~1.2<0,10>", "~1.2<0,10"), 12, "KF"),
        ("dof_gain_on_muscle", GOOD.replace("KF: \"~1.2<0,10>\"", "KP: 1.0"), 12, "KP"),
        ("missing_model", GOOD.replace("models/ong2019.yaml", "models/nope.yaml"), 1, "model"),
        ("bad_control_step", GOOD.replace("  duration: 1\n", "  duration: 1\n  control_step: 0.0015\n"), 7, "control_step"),
        ("bad_measure_step", GOOD.replace("  duration: 1\n", "  duration: 1\n  measure_step: 0.0001\n"), 7, "measure_step"),
        ("bad_deficit", GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, side: both, max_isometric_force: -1}\ninitial_state:"), 3, "max_isometric_force"),
        ("deficit_factor_1e300", GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus,\n     max_isometric_force: 1e300}\ninitial_state:"), 4, "max_isometric_force"),
        ("deficit_contracture_0.01", GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, optimal_fiber_length: 0.01}\ninitial_state:"), 3, "optimal_fiber_length"),
        ("deficit_side_up", GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, side: up, max_isometric_force: 0.5}\ninitial_state:"), 3, "side"),
        ("deficit_twice", GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, max_isometric_force: 0.5}\n  - {muscle: soleus, side: left, max_isometric_force: 0.5}\ninitial_state:"), 4, "max_isometric_force"),
        ("bad_deficit_muscle", GOOD.replace("initial_state:", "deficits:\n  - {muscle: solues, max_isometric_force: 0.5}\ninitial_state:"), 3, "muscle"),
        ("unknown_shared", GOOD.replace("delay: 0.02", "delay: $nope"), 12, "delay"),
        ("accuracy_of_a_fixed_step", GOOD.replace("  duration: 1\n", "  duration: 1\n  accuracy: 0.001\n"), 7, "simulation.accuracy"),
        ("accuracy_too_tight", GOOD.replace("  duration: 1\n", "  duration: 1\n  integrator: semi_explicit_euler2\n  accuracy: 1e-12\n"), 8, "simulation.accuracy"),
        ("accuracy_negative", GOOD.replace("  duration: 1\n", "  duration: 1\n  integrator: semi_explicit_euler2\n  accuracy: -0.1\n"), 8, "simulation.accuracy"),
        ("unknown_integrator", GOOD.replace("  duration: 1\n", "  duration: 1\n  integrator: semi_explicit_euler\n"), 7, "simulation.integrator"),
        // SCONE's measures (objective.measures): alone, one kind each, names once, known parts
        ("measures_beside_terms", format!("{GOOD}objective:\n  speed: {{weight: 1}}\n  measures:\n    - {{name: G, gait: {{}}}}\n"), 16, "objective.measures"),
        ("measure_two_kinds", format!("{GOOD}objective:\n  measures:\n    - {{name: G, gait: {{}}, dof_limit: {{coordinate: knee_angle_r}}}}\n"), 15, "objective.measures[0]"),
        ("measure_unknown_coordinate", format!("{GOOD}objective:\n  measures:\n    - {{name: K, dof_limit: {{coordinate: knee}}}}\n"), 15, "dof_limit.coordinate"),
        ("measure_unknown_effort", format!("{GOOD}objective:\n  measures:\n    - {{name: E, effort: {{measure: wang2012}}}}\n"), 15, "effort.measure"),
        ("measure_named_twice", format!("{GOOD}objective:\n  measures:\n    - {{name: G, gait: {{}}}}\n    - {{name: G, gait: {{}}}}\n"), 16, "objective.measures"),
        ("measure_unknown_body", format!("{GOOD}objective:\n  measures:\n    - {{name: H, body: {{body: nose, direction: [0, 1], min: -1, max: 1}}}}\n"), 15, "body.body"),
        ("measure_weight_nan", format!("{GOOD}objective:\n  measures:\n    - {{name: G, weight: .nan, gait: {{}}}}\n"), 15, "weight"),
    ];
    for (name, text, line, field) in cases {
        let e = match load_text(name, &text) {
            Ok(_) => panic!("{name}: accepted"),
            Err(e) => e,
        };
        let msg = e.to_string();
        assert!(e.file.ends_with("s.yaml"), "{name}: file {msg}");
        assert_eq!(e.line, Some(line), "{name}: {msg}");
        assert!(e.field.contains(field), "{name}: field `{}` in {msg}", e.field);
    }
    // a missing include names the including file and line
    let text = GOOD.replace("controller:\n  stance_load_threshold: \"~0.2<0.01,1>\"\n", "controller:\n  include: nowhere.yaml\nunused:\n");
    let text = text.split("unused:").next().unwrap().to_string();
    let e = load_text("include", &text).unwrap_err();
    assert!(e.field.contains("include") && e.line == Some(8), "{e}");
}

#[test]
fn deficits_scale_the_named_muscles() {
    let text = GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, side: both, max_isometric_force: 0.25}\n  - {muscle: gastroc_l, optimal_fiber_length: 0.7}\ninitial_state:");
    let sc = load_text("deficit", &text).unwrap();
    let base = common::model("ong2019");
    let m = |model: &gaitsim::model::Model, n: &str| model.muscles[model.muscle_index(n).unwrap()].clone();
    for s in ["soleus_r", "soleus_l"] {
        assert_eq!(m(&sc.model, s).max_isometric_force, 0.25 * m(&base, s).max_isometric_force);
    }
    assert_eq!(m(&sc.model, "gastroc_l").optimal_fiber_length, 0.7 * m(&base, "gastroc_l").optimal_fiber_length);
    assert_eq!(m(&sc.model, "gastroc_r").optimal_fiber_length, m(&base, "gastroc_r").optimal_fiber_length);
    assert_eq!(m(&sc.model, "soleus_r").optimal_fiber_length, m(&base, "soleus_r").optimal_fiber_length);
    // the muscle's cached values follow the deficit: the shortest fiber scales with l_opt
    let (short, long) = (m(&sc.model, "gastroc_l"), m(&base, "gastroc_l"));
    let ratio = gaitsim::muscle::min_fiber_length(&short) / gaitsim::muscle::min_fiber_length(&long);
    assert!((ratio - 0.7).abs() < 1e-12, "shortest fiber scaled by {ratio}, not 0.7");
}

/// A deficit names its side; the model records each factor it applied, where it was declared,
/// and a second property scaled on another muscle or side is no duplicate.
#[test]
fn deficits_name_their_side_and_are_recorded() {
    let text = GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, side: right, max_isometric_force: 0.25}\n  - {muscle: soleus, side: left, optimal_fiber_length: 0.7}\n  - {muscle: soleus_l, max_isometric_force: 0.5}\ninitial_state:");
    let sc = load_text("deficit-sides", &text).unwrap();
    let base = common::model("ong2019");
    let f = |model: &gaitsim::model::Model, n: &str| model.muscles[model.muscle_index(n).unwrap()].max_isometric_force;
    assert_eq!(f(&sc.model, "soleus_r"), 0.25 * f(&base, "soleus_r"));
    assert_eq!(f(&sc.model, "soleus_l"), 0.5 * f(&base, "soleus_l"));
    let applied: Vec<(String, &str, f64, u64)> = sc.model.deficits.iter().map(|d| (d.muscle.clone(), d.property, d.factor, d.line)).collect();
    assert_eq!(applied, vec![("soleus_r".to_string(), "max_isometric_force", 0.25, 3), ("soleus_l".to_string(), "optimal_fiber_length", 0.7, 4),
        ("soleus_l".to_string(), "max_isometric_force", 0.5, 5)]);
}

/// A weakness of the right soleus and gastrocnemius, on the initial pose with its fibers in
/// equilibrium, changes those two muscles' forces and no other: every left muscle, and every
/// other right one, gives the same force bit for bit (muscles are independent actuators).
#[test]
fn a_unilateral_weakness_on_a_static_pose_changes_only_that_sides_muscles() {
    let weak = GOOD.replace("initial_state:", "deficits:\n  - {muscle: soleus, side: right, max_isometric_force: 0.5}\n  - {muscle: gastroc, side: right, max_isometric_force: 0.5}\ninitial_state:");
    let forces = |name: &str, text: &str| {
        let sc = load_text(name, text).unwrap();
        let mut st = initial_state(&sc, &sc.params.means());
        gaitsim::engine::forward(&sc.model, &mut st);
        let names: Vec<String> = sc.model.muscles.iter().map(|m| m.name.clone()).collect();
        (names, st.fiber.iter().map(|f| f.tendon_force).collect::<Vec<f64>>())
    };
    let (names, healthy) = forces("static-healthy", GOOD);
    let (_, weakened) = forces("static-weak", &weak);
    for (i, n) in names.iter().enumerate() {
        if n == "soleus_r" || n == "gastroc_r" {
            assert!(weakened[i] < healthy[i] && weakened[i] > 0.0, "{n}: {} N weakened against {} N healthy", weakened[i], healthy[i]);
        } else {
            assert_eq!(weakened[i].to_bits(), healthy[i].to_bits(), "{n} changed from {} N to {} N", healthy[i], weakened[i]);
        }
    }
}

#[test]
fn initial_state_carries_the_requested_ground_load() {
    for load in [0.5, 1.0] {
        let sc = load_text(&format!("load{load}"), &GOOD.replace("ground_load: 0.5", &format!("ground_load: {load}"))).unwrap();
        let mut st = initial_state(&sc, &sc.params.means());
        let bw = sc.model.total_mass * sc.model.gravity.norm();
        let f = static_ground_force(&sc.model, &mut st);
        assert!((f / bw - load).abs() < 1e-6, "ground carries {} BW, asked {load}", f / bw);
    }
}

#[test]
fn offsets_move_the_initial_state() {
    let sc = scenario::load(&scenario_path("scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    let mut x = sc.params.means();
    let knee = sc.params.index_of("knee_angle_r.offset").unwrap();
    let vx = sc.params.index_of("pelvis_tx_u.offset").unwrap();
    let a = initial_state(&sc, &x);
    x[knee] = 0.1;
    x[vx] = -0.2;
    let b = initial_state(&sc, &x);
    let k = sc.model.coordinate_index("knee_angle_r").unwrap();
    let t = sc.model.coordinate_index("pelvis_tx").unwrap();
    assert!((b.q[k] - a.q[k] - 0.1).abs() < 1e-12);
    assert!((b.u[t] - a.u[t] + 0.2).abs() < 1e-12);
}

#[test]
fn rollouts_are_deterministic_and_report_falls() {
    let sc = scenario::load(&scenario_path("scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    let x = sc.params.means();
    let a = rollout(&sc, &x);
    let b = rollout(&sc, &x);
    assert_eq!(a.duration.to_bits(), b.duration.to_bits());
    assert_eq!(a.distance.to_bits(), b.distance.to_bits());
    // the untuned controller does not walk 30 s: the fall is detected, not simulated through
    assert!(a.fell && a.fall_time.is_some() && a.duration < 30.0);
}

/// The objective is sampled with the controller unless `measure_step` says otherwise
/// (SCONE's fixed_measure_step_size defaults to fixed_control_step_size).
#[test]
fn measure_step_defaults_to_the_control_interval() {
    let with = |extra: &str| load_text("m", &GOOD.replace("  duration: 1\n", &format!("  duration: 1\n  step: 0.002\n{extra}"))).unwrap().simulation;
    let s = with("");
    assert_eq!((s.control_every(), s.measure_every()), (1, 1));
    let s = with("  control_step: 0.004\n");
    assert_eq!((s.control_every(), s.measure_every()), (2, 2));
    let s = with("  control_step: 0.004\n  measure_step: 0.01\n");
    assert_eq!((s.control_every(), s.measure_every()), (2, 5));
}

/// SCONE places the model where the ground carries `initial_load` as Model::
/// GetTotalContactForce reads it: each leg's contact force vector, friction included, by its
/// length (scone-core Model.cpp). Our healthy result in the published setup starts with the
/// right foot sliding forward, so a search on the vertical force alone starts lower and misses
/// that target (it did before this was fixed). Here the legs' forces are summed from the
/// spheres themselves, apart from the function the search uses.
#[test]
fn scone_initial_load_counts_the_friction_of_a_sliding_foot() {
    let sc = scenario::load(&scenario_path("scenarios/ong2019/published/Unimpaired_model.scone")).unwrap();
    let par = scenario_path("results/ong2019/healthy_self_selected/best.par");
    let entries = gaitsim::io::par::read_par(&par).unwrap();
    let x = values_from_par(&par, &entries, &sc.params).unwrap().0;
    let mut st = initial_state(&sc, &x);
    gaitsim::engine::forward(&sc.model, &mut st);
    let mut legs = [nalgebra::Vector2::zeros(); 2];
    for (s, f) in sc.model.spheres.iter().zip(&st.sphere_force) {
        match s.side { 1 => legs[0] += f, -1 => legs[1] += f, _ => {} }
    }
    let bw = sc.model.total_mass * sc.model.gravity.norm();
    let load = sc.initial.ground_load.expect("the published setup sets an initial load");
    let total: f64 = legs.iter().map(|f| f.norm()).sum::<f64>() / bw;
    let vertical: f64 = legs.iter().map(|f| f.y).sum::<f64>() / bw;
    let horizontal: f64 = legs.iter().map(|f| f.x.abs()).sum::<f64>() / bw;
    // the case is one that tells the two readings apart: friction is a large part of the load
    assert!(horizontal > 0.3 * vertical, "the foot does not slide: {horizontal} BW along, {vertical} BW up");
    // SCONE's fix_accuracy: within 10 % of the target, by the length of the leg forces
    assert!((total - load).abs() <= 0.1 * load, "contact force {total} BW (vertical {vertical}), target {load} BW");
}

/// Copy `from` (a folder) into `to`, recursively.
fn copy_tree(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let t = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() { copy_tree(&e.path(), &t) } else { std::fs::copy(e.path(), &t).map(|_| ()).unwrap() }
    }
}

/// Published setups are named like `Unimpaired_model%5.scone`: they load, and the name that
/// becomes results/<name>/ is made plain; a name that would leave results/ is still refused.
#[test]
fn scenario_files_named_with_percent_load_under_a_plain_name() {
    let scratch = crate::common::Scratch::new("pct-name");
    let dir = scratch.join("pct-name");
    let published = root().join("scenarios/ong2019/published");
    copy_tree(&published.join("import"), &dir.join("import"));
    let scone = dir.join("Unimpaired_model%5.scone");
    std::fs::copy(published.join("Unimpaired_model.scone"), &scone).unwrap();
    let sc = scenario::load(scone.to_str().unwrap()).unwrap();
    assert_eq!(sc.name, "Unimpaired_model_5");
    assert_eq!(sc.params.len(), 90);
    let st = gaitsim::optim::protocol::Settings::resolve(&scenario::OptimizerSpec::default(), &sc.optimizer, 1, true).unwrap();
    let out = gaitsim::results::run::default_dir(&sc, &st, &None);
    assert!(out.starts_with("results/Unimpaired_model_5") && out.components().count() == 3, "{}", out.display());
    assert!(out.file_name().unwrap().to_str().unwrap().ends_with(&format!("-s{}", st.seed)), "{}", out.display());
    // a YAML scenario so named, end to end: the default result folder
    let smoke = root().join("scenarios/smoke.yaml");
    let yaml = dir.join("smoke 100%+.yaml");
    std::fs::write(&yaml, format!("base: {}\n", smoke.display())).unwrap();
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_gaitsim")).current_dir(&dir)
        .args(["optimize", yaml.to_str().unwrap(), "--runs", "1", "--max-generations", "1", "--lambda", "4", "--mu", "2", "--threads", "1", "--quiet"])
        .output().unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let made: Vec<_> = std::fs::read_dir(dir.join("results/smoke_100_+")).unwrap().map(|e| e.unwrap().path()).collect();
    assert!(made.len() == 1 && made[0].join("best.par").exists(), "{made:?}");
    // still refused: a stem of `..`, and written names with a path in them
    let dots = dir.join("...yaml");
    std::fs::write(&dots, format!("base: {}\n", smoke.display())).unwrap();
    let e = scenario::load(dots.to_str().unwrap()).unwrap_err();
    assert!(e.field == "name" && e.message.contains("comes from the file name"), "{e}");
    for bad in ["..", "../up", "/tmp/abs", "a%5"] {
        std::fs::write(&yaml, format!("base: {}\nname: \"{bad}\"\n", smoke.display())).unwrap();
        let e = scenario::load(yaml.to_str().unwrap()).unwrap_err();
        assert_eq!((e.line, e.field.as_str()), (Some(2), "name"), "{bad}: {e}");
    }
}

/// `symmetric: false` beside an `include:` makes the included controller per leg (the
/// unilateral study's scenarios); another key beside it is still refused, naming the line.
#[test]
fn an_included_controller_can_be_made_per_leg() {
    let sc = scenario::load(&scenario_path("scenarios/ong2019/unilateral/pf_weak_mild_right.yaml")).unwrap();
    let healthy = scenario::load(&scenario_path("scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
    assert!(!sc.controller.symmetric && healthy.controller.symmetric);
    assert_eq!((healthy.params.len(), sc.params.len()), (16 + 74, 16 + 2 * 74));
    let text = format!("base: {}\ncontroller: {{include: {}, stance_load_threshold: 0.2}}\n",
        scenario_path("scenarios/ong2019/healthy_self_selected.yaml"), scenario_path("scenarios/ong2019/controller.yaml"));
    let e = load_text("include-extra", &text).unwrap_err().to_string();
    assert!(e.contains(":2") && e.contains("controller.include") && e.contains("but `symmetric`"), "{e}");
}

/// The objective's numbers are checked with their line, as every other section's.
#[test]
fn objective_errors_name_their_line() {
    let base = scenario_path("scenarios/ong2019/healthy_self_selected.yaml");
    for (block, field) in [("speed: {weight: -1}", "objective.speed.weight"), ("speed: {min: 2, max: 1}", "objective.speed.max"),
        ("head_acceleration: {limit_y: .nan}", "objective.head_acceleration.limit_y"),
        ("cost_of_transport: {specific_tension: 0}", "objective.cost_of_transport.specific_tension")] {
        let e = load_text("objective-line", &format!("base: {base}\nname: o\nobjective:\n  {block}\n")).unwrap_err().to_string();
        assert!(e.contains("s.yaml:4") && e.contains(field), "{block}: {e}");
    }
}

/// docs/optimization.md's settings table is the declarations' (scenario/optimizer.rs): a
/// setting added, bounded or documented anew shows up in the table or fails here.
#[test]
fn the_optimizer_settings_table_in_the_docs_is_current() {
    let docs = std::fs::read_to_string(root().join("docs/optimization.md")).unwrap();
    let table = scenario::reference_table();
    assert!(docs.contains(&table), "docs/optimization.md lacks the current settings table; paste this under \"Settings\":\n{table}");
}
