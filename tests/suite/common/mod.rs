#![allow(dead_code)]
use gaitsim::model::compile::{compile_model_str, load_model};
use gaitsim::model::Model;

pub fn model(name: &str) -> Model {
    load_model(&format!("{}/models/{name}.yaml", env!("CARGO_MANIFEST_DIR"))).expect("model loads")
}

/// The gait10dof18musc skeleton without muscles: a passive 10-dof tree with the coupled knee.
pub fn passive_skeleton() -> Model {
    let mut m = model("gait10dof18musc");
    m.muscles.clear();
    m
}

pub fn from_yaml(text: &str) -> Model {
    compile_model_str(text, "test.yaml").expect("test model compiles")
}

/// A chain of `n` uniform links hanging from a ground pin (no muscles, no contact).
pub fn pendulum_chain(n: usize, integrator: &str, step: f64) -> Model {
    let mut y = format!(
        "name: chain\ngravity: [0.0, -9.81]\nmuscle_model: thelen2003\nintegration: {{method: {integrator}, step: {step}}}\nbodies:\n"
    );
    for i in 0..n {
        y += &format!("  - {{name: link{i}, mass: {}, com: [0.0, -0.25], inertia: {}}}\n", 1.0 + 0.3 * i as f64, 0.02 + 0.01 * i as f64);
    }
    y += "joints:\n";
    for i in 0..n {
        let parent = if i == 0 { "ground".to_string() } else { format!("link{}", i - 1) };
        let off = if i == 0 { 0.0 } else { -0.5 };
        y += &format!(
            "  - {{name: j{i}, type: revolute, parent: {parent}, child: link{i}, parent_offset: [0.0, {off}], coordinate: {{name: q{i}, default: 0.0, range: [-10, 10]}}}}\n"
        );
    }
    from_yaml(&y)
}
