//! The shipped models load; bad model files give errors naming file, line and field.

use gaitsim::model::compile::{compile_model_str, load_model};

#[test]
fn shipped_models_load() {
    for (name, dof, spheres) in [("gait10dof18musc", 10, 0), ("h0918v3", 9, 4), ("ong2019", 9, 6)] {
        let m = load_model(&format!("{}/models/{name}.yaml", env!("CARGO_MANIFEST_DIR"))).unwrap();
        assert_eq!(m.ndof(), dof, "{name}");
        assert_eq!(m.muscles.len(), 18, "{name}");
        assert_eq!(m.spheres.len(), spheres, "{name}");
        assert!((m.total_mass - 75.16).abs() < 0.1 || name == "h0918v3", "{name} mass {}", m.total_mass);
    }
    gaitsim::model::compile::embedded_default_model();
}

const GOOD: &str = "name: t
gravity: [0.0, -9.81]
muscle_model: thelen2003
bodies:
  - {name: pelvis, mass: 10.0, com: [0.0, 0.0], inertia: 0.1}
  - {name: thigh, mass: 5.0, com: [0.0, -0.2], inertia: 0.05}
joints:
  - name: root
    type: planar
    parent: ground
    child: pelvis
    coordinates:
      - {name: tilt, default: 0.0, range: [-1, 1]}
      - {name: tx, default: 0.0, range: [-1, 1]}
      - {name: ty, default: 1.0, range: [-1, 2]}
  - name: hip
    type: revolute
    parent: pelvis
    child: thigh
    coordinate: {name: hip_flexion, default: 0.0, range: [-1, 1]}
muscles:
  - name: m1
    max_isometric_force: 1000.0
    optimal_fiber_length: 0.1
    tendon_slack_length: 0.2
    path:
      - {body: pelvis, pos: [0.05, 0.0]}
      - {body: thigh, pos: [0.05, -0.3]}
";

fn err(text: &str) -> String {
    match compile_model_str(text, "bad.yaml") {
        Ok(_) => panic!("bad model accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

fn assert_names(msg: &str, line: u64, field: &str) {
    assert!(msg.starts_with(&format!("bad.yaml:{line}:")), "no file:line {line} in: {msg}");
    assert!(msg.contains(field), "field `{field}` not named in: {msg}");
}

#[test]
fn good_model_compiles() {
    compile_model_str(GOOD, "good.yaml").unwrap();
}

#[test]
fn unknown_body_names_its_line() {
    let msg = err(&GOOD.replace("- {body: thigh, pos: [0.05, -0.3]}", "- {body: shank, pos: [0.05, -0.3]}"));
    assert_names(&msg, 28, "path.body");
    assert!(msg.contains("shank"));
}

#[test]
fn unknown_parent_body() {
    let msg = err(&GOOD.replace("parent: pelvis", "parent: pelvs"));
    assert_names(&msg, 18, "joints.parent");
}

#[test]
fn unknown_coordinate_in_path_point() {
    let msg = err(&GOOD.replace("- {body: pelvis, pos: [0.05, 0.0]}", "- {body: pelvis, pos: [0.05, 0.0], coordinate: knee, range: [0, 1]}"));
    assert_names(&msg, 27, "path.coordinate");
    assert!(msg.contains("knee"));
}

#[test]
fn negative_mass() {
    let msg = err(&GOOD.replace("mass: 5.0", "mass: -5.0"));
    assert_names(&msg, 6, "mass");
    assert!(msg.contains("negative"));
}

#[test]
fn missing_field() {
    let msg = err(&GOOD.replace("    optimal_fiber_length: 0.1\n", ""));
    assert!(msg.starts_with("bad.yaml:"), "{msg}");
    assert!(msg.contains("optimal_fiber_length"), "{msg}");
    assert!(msg.split(':').nth(1).unwrap().trim().parse::<u64>().is_ok(), "no line in {msg}");
}

#[test]
fn unknown_key() {
    let msg = err(&GOOD.replace("    tendon_slack_length: 0.2\n", "    tendon_slack_length: 0.2\n    tendon_slak: 3\n"));
    assert!(msg.starts_with("bad.yaml:"), "{msg}");
    assert!(msg.contains("tendon_slak"), "{msg}");
}

#[test]
fn nonpositive_muscle_parameter() {
    let msg = err(&GOOD.replace("max_isometric_force: 1000.0", "max_isometric_force: 0.0"));
    assert_names(&msg, 23, "max_isometric_force");
}

#[test]
fn unknown_muscle_model_and_joint_type() {
    assert_names(&err(&GOOD.replace("muscle_model: thelen2003", "muscle_model: hill")), 3, "muscle_model");
    assert_names(&err(&GOOD.replace("type: revolute", "type: ball")), 17, "joints.type");
}

#[test]
fn unreadable_file() {
    let e = load_model("/nonexistent/model.yaml").unwrap_err().to_string();
    assert!(e.contains("/nonexistent/model.yaml"), "{e}");
}
