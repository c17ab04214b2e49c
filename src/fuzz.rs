//! One entry point per file reader for the fuzz targets in fuzz/ (cargo-fuzz, nightly) and
//! for the test that replays their corpora on stable Rust (tests/suite/fuzz_corpora.rs).
//!
//! Each entry takes arbitrary bytes. It passes when the reader refuses them with an error,
//! or accepts them and what it built then runs a few integration steps with every state
//! variable finite (a step that diverges is the penalised fall, and allowed). Anything else
//! is a panic here, which libFuzzer reports as a crash: a reader that panics, a state that
//! turns NaN without the divergence check seeing it, or a checkpoint that does not read back
//! the way it was written. Time and memory per input are bounded by libFuzzer's -timeout and
//! -rss_limit_mb (fuzz/run.sh).

use crate::engine::{self, State};
use crate::error::InputError;
use crate::io::ReadError;
use crate::model::Model;
use crate::optim::cmaes::Cmaes;
use crate::optim::protocol::{Progress, Settings};
use crate::rollout::Rollout;
use crate::scenario::{Files, Overlay, EMBEDDED_SCENARIO};
use crate::scenario::{self, Scenario};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// Integration steps run on whatever a reader accepts: enough to pass the first control
/// update, the first measure sample and the contact of a standing model.
const STEPS: usize = 40;

/// Where the fuzzed `.scone` sits: beside the published files it includes.
const SCONE_PATH: &str = "scenarios/ong2019/published/Unimpaired_model.scone";

/// Files read from memory (the repository's scenarios/ and models/, read once), so that no
/// input writes to or depends on the disk after the first call.
struct Memory(HashMap<PathBuf, String>);

impl Files for Memory {
    fn read(&self, path: &Path) -> Result<String, ReadError> {
        self.0.get(&crate::io::normalize_path(path)).cloned().ok_or(ReadError::NotFound)
    }
}

/// The repository's text files under scenarios/ and models/ (relative paths), falling back
/// to the embedded copies when `root` has none (a binary run outside the repository).
fn repository(root: &Path) -> &'static Memory {
    static FILES: OnceLock<Memory> = OnceLock::new();
    FILES.get_or_init(|| {
        let mut map: HashMap<PathBuf, String> = crate::scenario::embedded_files().iter()
            .map(|(k, v)| (PathBuf::from(k), v.to_string())).collect();
        for dir in ["scenarios", "models"] {
            collect(root, Path::new(dir), &mut map);
        }
        Memory(map)
    })
}

fn collect(root: &Path, rel: &Path, map: &mut HashMap<PathBuf, String>) {
    let Ok(entries) = std::fs::read_dir(root.join(rel)) else { return };
    for e in entries.flatten() {
        let rel = rel.join(e.file_name());
        if e.path().is_dir() {
            collect(root, &rel, map);
        } else if let Ok(text) = std::fs::read_to_string(e.path()) {
            map.insert(rel, text);
        }
    }
}

/// The built-in default scenario, loaded once.
fn default_scenario() -> &'static Scenario {
    static SC: OnceLock<Scenario> = OnceLock::new();
    SC.get_or_init(|| scenario::load_embedded().expect("the embedded scenario loads"))
}

/// What a reader made of one input.
#[derive(Debug)]
pub enum Outcome {
    /// Refused with an error (the expected end for malformed input).
    Refused(InputError),
    /// Accepted and stepped; whether the steps diverged (a fall, allowed).
    Accepted {
        /// True when the steps diverged (a fall, which passes).
        diverged: bool,
    },
}

/// The input as text, or its refusal naming `file`.
fn text<'a>(data: &'a [u8], file: &str) -> Result<&'a str, Outcome> {
    std::str::from_utf8(data).map_err(|_| Outcome::Refused(InputError::new(file, None, "", "not UTF-8")))
}

/// Every state variable finite, unless the divergence check has already ended the run.
fn assert_finite(st: &State, what: &str) {
    if st.diverged {
        return;
    }
    let finite = st.q.iter().chain(st.u.iter()).chain(&st.activation).chain(&st.fiber_length).all(|v| v.is_finite());
    assert!(finite, "{what}: a non-finite state at t = {} that the divergence check did not catch", st.time);
}

/// A few open-loop steps of a model from `st` at the model's own step (minimum excitation).
fn step_model(model: &Model, mut st: State, what: &str) -> Outcome {
    assert_finite(&st, what);
    let dt = if model.step.is_finite() && model.step > 0.0 { model.step.min(1e-3) } else { 1e-4 };
    for _ in 0..STEPS {
        engine::step(model, &mut st, dt);
        assert_finite(&st, what);
        if st.diverged {
            break;
        }
    }
    Outcome::Accepted { diverged: st.diverged }
}

/// A few closed-loop steps of a scenario at parameters `x`.
fn step_scenario(sc: &Scenario, x: &[f64], what: &str) -> Outcome {
    let mut r = Rollout::new(sc, x);
    assert_finite(&r.st, what);
    for _ in 0..STEPS {
        let going = r.step();
        assert_finite(&r.st, what);
        if !going {
            break;
        }
    }
    let fell = r.fell();
    let s = r.summary();
    assert!(!s.diverged || fell, "{what}: a diverged rollout not counted as a fall");
    Outcome::Accepted { diverged: s.diverged }
}

fn refused(e: InputError) -> Outcome {
    // An error must say where: a file, and a line or a field.
    let shown = e.to_string();
    assert!(!shown.trim().is_empty(), "an empty error message");
    Outcome::Refused(e)
}

/// A scenario from `text` at `path`, the repository's files around it, stepped at `x`
/// (None: its means).
fn scenario_at(root: &Path, path: &str, text: &str, x: Option<&[f64]>, what: &str) -> Outcome {
    let fs = Overlay { base: repository(root), path: Path::new(path), text };
    match scenario::load_from(path, &fs) {
        Ok(sc) => step_scenario(&sc, x.map_or_else(|| sc.params.means(), <[f64]>::to_vec).as_slice(), what),
        Err(e) => refused(e),
    }
}

/// A SCONE scenario, read as the published Unimpaired_model.scone with its includes.
pub(crate) fn scone(root: &Path, data: &[u8]) -> Outcome {
    match text(data, SCONE_PATH) {
        Ok(t) => scenario_at(root, SCONE_PATH, t, None, "scone"),
        Err(refusal) => refusal,
    }
}

/// A YAML scenario, read as the embedded default scenario (its controller include, model,
/// state file and the other repository files around it).
pub(crate) fn scenario_yaml(root: &Path, data: &[u8]) -> Outcome {
    match text(data, EMBEDDED_SCENARIO) {
        Ok(t) => scenario_at(root, EMBEDDED_SCENARIO, t, None, "scenario"),
        Err(refusal) => refusal,
    }
}

/// A model file, OpenSim (`.osim`) or ours (YAML), placed on the ground and stepped.
fn model_file(data: &[u8], file: &str) -> Outcome {
    let t = match text(data, file) {
        Ok(t) => t,
        Err(refusal) => return refusal,
    };
    match crate::model::compile::compile_model_any(t, file) {
        Ok(m) => step_model(&m, crate::scenario::start::grounded_state(&m), file),
        Err(e) => refused(e),
    }
}

pub(crate) fn osim(data: &[u8]) -> Outcome {
    model_file(data, "fuzz.osim")
}

pub(crate) fn model_yaml(data: &[u8]) -> Outcome {
    model_file(data, "fuzz.yaml")
}

/// An OpenSim states file as the default model's initial state.
pub(crate) fn sto(data: &[u8]) -> Outcome {
    let t = match text(data, "fuzz.sto") {
        Ok(t) => t,
        Err(refusal) => return refusal,
    };
    let sc = default_scenario();
    match crate::scenario::start::load_init_str(&sc.model, "fuzz.sto", t) {
        Ok(st) => step_model(&sc.model, st, "sto"),
        Err(e) => refused(e),
    }
}

/// A `.par` file against the default scenario: read as parameter values and as a seed;
/// the values are then rolled out.
pub(crate) fn par(data: &[u8]) -> Outcome {
    let t = match text(data, "fuzz.par") {
        Ok(t) => t,
        Err(refusal) => return refusal,
    };
    let sc = default_scenario();
    let entries = match crate::io::par::parse_par("fuzz.par", t) {
        Ok(e) => e,
        Err(e) => return refused(e),
    };
    let opts = crate::io::par::SeedOptions::default();
    if let Ok((seed, _)) = crate::io::par::seed_from_par("fuzz.par", &entries, &sc.params, &opts) {
        let fine = seed.mean.iter().chain(&seed.std).all(|v| v.is_finite()) && seed.std.iter().all(|s| *s >= 0.0);
        assert!(fine, "par: a seed with a non-finite mean or a negative std {:?}", seed.std);
    }
    match crate::io::par::values_from_par("fuzz.par", &entries, &sc.params) {
        Ok((x, _)) => step_scenario(sc, &x, "par"),
        Err(e) => refused(e),
    }
}

/// An excitation CSV driving the default model from its standing state.
pub(crate) fn excitation(data: &[u8]) -> Outcome {
    let t = match text(data, "fuzz.csv") {
        Ok(t) => t,
        Err(refusal) => return refusal,
    };
    let sc = default_scenario();
    let model = &sc.model;
    let exc = match crate::simulate::Excitation::from_csv_text(model, "fuzz.csv", t) {
        Ok(e) => e,
        Err(e) => return refused(e),
    };
    let mut st = crate::scenario::start::grounded_state(model);
    let opts = crate::simulate::SimOptions { duration: STEPS as f64 * model.step, step: model.step, output_interval: 1.0 };
    let s = crate::simulate::run(model, &mut st, &exc, &opts, None);
    assert_finite(&st, "excitation");
    Outcome::Accepted { diverged: s.diverged }
}

/// The parameters of the checkpoint target: three, so that a whole checkpoint (each run's
/// 3 x 3 covariance) stays small enough to mutate quickly; the reader does not depend on
/// the scenario beyond its names and recorded settings.
const CHECKPOINT_NAMES: [&str; 3] = ["hip.K", "knee.K", "ankle.K"];

fn checkpoint_names() -> Vec<String> {
    CHECKPOINT_NAMES.iter().map(|s| s.to_string()).collect()
}

/// Settings of the checkpoint target's optimization: 2 runs of lambda 4, mu 2.
fn checkpoint_settings() -> Settings {
    let mut st = Settings::resolve(&Default::default(), &Default::default(), 1, true).expect("the defaults resolve");
    (st.runs, st.lambda, st.mu) = (2, Some(4), Some(2));
    st
}

/// A checkpoint the target accepts: both runs three generations into a quadratic bowl
/// (tests/data/fuzz/checkpoint/example.yaml holds it as the target's seed; example.txt is
/// the same checkpoint in the checkpoint.txt format of earlier builds).
pub fn example_checkpoint() -> String {
    let st = checkpoint_settings();
    let runs = (0..st.runs).map(|r| {
        let mut c = Cmaes::new(&[0.5; 3], &[0.1; 3], &[0.0; 3], &[1.0; 3], st.lambda, st.mu, r as u64 + 1);
        for _ in 0..3 {
            let asked = c.ask();
            let costs: Vec<f64> = asked.iter().map(|k| k.x.iter().map(|v| (v - 0.3).powi(2)).sum()).collect();
            c.tell(&asked, &costs);
        }
        c
    }).collect();
    Progress::of_runs(runs).to_yaml(&checkpoint_names())
}

/// The checkpoint readers: checkpoint.yaml's and that of checkpoint.txt (earlier builds).
type CheckpointReader = fn(&str, &str, &[String], Option<&Settings>) -> Result<Progress, InputError>;
const CHECKPOINT_READERS: [(&str, CheckpointReader); 2] = [("checkpoint.yaml", Progress::from_yaml), ("checkpoint.txt", Progress::from_v1_text)];

/// A checkpoint of `CHECKPOINT_NAMES` in either format, with and without its recorded
/// settings; one that is accepted writes to a checkpoint.yaml that reads back to the same
/// text, and its sound runs sample finite candidates.
pub(crate) fn checkpoint(data: &[u8]) -> Outcome {
    let t = match text(data, "checkpoint") {
        Ok(t) => t,
        Err(refusal) => return refusal,
    };
    let names = checkpoint_names();
    let mut refusal = None;
    for (file, read) in CHECKPOINT_READERS {
        if let Ok(p) = read(file, t, &names, Some(&checkpoint_settings())) {
            check_progress(&p, &names);
        }
        match read(file, t, &names, None) {
            Ok(p) => {
                check_progress(&p, &names);
                return Outcome::Accepted { diverged: false };
            }
            // the refusal of the format the text claims (checkpoint.txt's starts with its name)
            Err(e) if refusal.is_none() || t.starts_with("gaitsim-checkpoint 1") => refusal = Some(e),
            Err(_) => {}
        }
    }
    refused(refusal.expect("every reader refused"))
}

fn check_progress(p: &Progress, names: &[String]) {
    let written = p.to_yaml(names);
    let again = Progress::from_yaml("checkpoint.yaml", &written, names, None)
        .unwrap_or_else(|e| panic!("checkpoint: an accepted checkpoint, written again, is refused: {e}"));
    assert_eq!(again.to_yaml(names), written, "checkpoint: writing is not stable");
    for c in &p.runs {
        if c.sound() {
            assert!(c.ask().iter().all(|k| k.x.iter().all(|v| v.is_finite())), "checkpoint: a sound run samples a non-finite candidate");
        }
    }
}

/// Structured input for the path from a parsed scenario to its first steps: the bytes pick
/// the default scenario's parameters within their bounds (two bytes each), then one deficit
/// (muscle, side, property, factor within its allowed range) and the integration step.
pub(crate) fn first_step(root: &Path, data: &[u8]) -> Outcome {
    let sc = default_scenario();
    let mut bytes = data.iter().copied();
    let mut unit = || f64::from(u16::from_le_bytes([bytes.next().unwrap_or(0), bytes.next().unwrap_or(0)])) / 65535.0;
    let x: Vec<f64> = sc.params.params.iter().map(|p| p.min + (p.max - p.min) * unit()).collect();
    let muscles = ["hamstrings", "bifemsh", "glut_max", "iliopsoas", "rect_fem", "vasti", "gastroc", "soleus", "tib_ant"];
    let muscle = muscles[(unit() * 8.999) as usize];
    let side = ["right", "left", "both"][(unit() * 2.999) as usize];
    let (key, lo, hi) = crate::scenario::DEFICIT_FACTOR_RANGES[(unit() * 2.999) as usize];
    let factor = if lo == 0.0 { hi * unit().max(1e-3) } else { lo + (hi - lo) * unit() };
    let step = [1e-4, 2e-4, 5e-4, 1e-3][(unit() * 3.999) as usize];
    let yaml = format!("base: healthy_self_selected.yaml\nsimulation: {{duration: 1, step: {step}, control_step: {step}, measure_step: 0.01}}\n\
        deficits:\n  - {{muscle: {muscle}, side: {side}, {key}: {factor}}}\n");
    scenario_at(root, "scenarios/ong2019/fuzz_first_step.yaml", &yaml, Some(&x), "first_step")
}

/// The entry points by target name (fuzz/fuzz_targets/<name>.rs, fuzz/corpus/<name>/).
pub const TARGETS: &[&str] = &["scone", "osim", "par", "sto", "scenario_yaml", "model_yaml", "checkpoint", "excitation", "first_step"];

/// Run target `name` on `data`; None for an unknown name.
pub fn run(name: &str, root: &Path, data: &[u8]) -> Option<Outcome> {
    Some(match name {
        "scone" => scone(root, data),
        "osim" => osim(data),
        "par" => par(data),
        "sto" => sto(data),
        "scenario_yaml" => scenario_yaml(root, data),
        "model_yaml" => model_yaml(data),
        "checkpoint" => checkpoint(data),
        "excitation" => excitation(data),
        "first_step" => first_step(root, data),
        _ => return None,
    })
}
