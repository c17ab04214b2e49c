#[path = "../../support/scratch.rs"]
mod scratch;
pub use scratch::Scratch;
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

/// Data rows (after the header) of a CSV file; 0 while it does not exist.
pub fn history_rows(path: &std::path::Path) -> usize {
    std::fs::read_to_string(path).map(|t| t.lines().count().saturating_sub(1)).unwrap_or(0)
}

/// Start `cmd` with its stderr kept, wait until `history` holds `rows` rows, send it
/// `signal` (`-TERM`, `-INT`), and return its exit code, its stderr and the generation its
/// stop message names after `marker` (the text just before the number).
pub fn stop_when_rows(mut cmd: std::process::Command, history: &std::path::Path, rows: usize, signal: &str, marker: &str) -> (Option<i32>, String, usize) {
    let mut child = cmd.stdout(std::process::Stdio::null()).stderr(std::process::Stdio::piped()).spawn().expect("gaitsim starts");
    wait_rows(&mut child, history, rows);
    send(signal, &child);
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    let generation = err.split(marker).nth(1).and_then(|t| t.split(';').next()?.parse().ok()).unwrap_or_else(|| panic!("no `{marker}` in: {err}"));
    (out.status.code(), err, generation)
}

/// Wait until `history` holds `rows` rows, failing at once if `child` ends first and after
/// 60 s without them.
pub fn wait_rows(child: &mut std::process::Child, history: &std::path::Path, rows: usize) {
    let t0 = std::time::Instant::now();
    while history_rows(history) < rows {
        let exited = child.try_wait().unwrap();
        assert!(exited.is_none(), "the run ended ({exited:?}) at {} of {rows} history rows", history_rows(history));
        assert!(t0.elapsed().as_secs() < 60, "no progress in {}", history.display());
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Send `signal` (`-TERM`, `-INT`) to `child`.
pub fn send(signal: &str, child: &std::process::Child) {
    assert!(std::process::Command::new("kill").args([signal, &child.id().to_string()]).status().unwrap().success());
}

/// A copy of the folder `from` (and everything in it) at `to`.
pub fn copy_tree(from: &std::path::Path, to: &std::path::Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let (src, dst) = (e.path(), to.join(e.file_name()));
        if src.is_dir() { copy_tree(&src, &dst) } else { std::fs::copy(&src, &dst).map(|_| ()).unwrap() }
    }
}
