//! Scenario files: one YAML file names the model, its deficits, the initial state, the
//! controller and the simulation settings (SCONE's single-file setup). `load` compiles it
//! into an immutable `Scenario` whose free parameters form one ordered vector. One file per
//! top-level keyword: `base.rs`, `deficits.rs`, `initial_state.rs`, `simulation.rs`,
//! `controller.rs` (`include:`), `optimizer.rs`; `objective:` lives in `crate::objective`;
//! `files.rs` says where files come from (disk or the binary); `start.rs` builds the state a
//! run starts from.

mod base;
mod controller;
mod deficits;
mod files;
mod initial_state;
mod optimizer;
mod simulation;
pub mod start;

pub use base::{is_scone, scone_yaml};
pub(crate) use deficits::{apply_deficits, DeficitSpec, FACTOR_RANGES as DEFICIT_FACTOR_RANGES};
pub use files::{embedded_files, Disk, Embedded, Files, Overlay, EMBEDDED_INIT_PAR, EMBEDDED_SCENARIO};
pub(crate) use initial_state::{InitialState, InitialStateSpec, StateVar};
pub use optimizer::{reference_table, OptimizerBlock, OptimizerFlags, OptimizerSpec, Settings, SettingsError, MAX_LAMBDA, MAX_RUNS};
pub(crate) use simulation::{Simulation, SimulationSpec, MAX_DURATION, MAX_STEP, MIN_STEP};

use crate::control::format::GaitStateSpec;
use crate::control::GaitController;
use crate::error::InputError;
use crate::model::compile::compile_model_any;
use crate::model::Model;
use crate::objective::{Objective, ObjectiveSpec};
use crate::param::ParamSet;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Longest scenario name: it becomes a folder name under results/.
pub(crate) const MAX_NAME_LEN: usize = 100;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ScenarioFile {
    /// Another scenario file (relative to this one) whose sections this file inherits; each
    /// top-level section written here replaces the base's section as a whole.
    pub(crate) base: Option<Spanned<String>>,
    pub(crate) name: Option<Spanned<String>>,
    /// Model file, relative to the scenario file.
    pub(crate) model: Option<Spanned<String>>,
    pub(crate) deficits: Option<Vec<DeficitSpec>>,
    pub(crate) initial_state: Option<InitialStateSpec>,
    pub(crate) simulation: Option<SimulationSpec>,
    pub(crate) controller: Option<GaitStateSpec>,
    pub(crate) objective: Option<ObjectiveSpec>,
    pub(crate) optimizer: Option<OptimizerBlock>,
}

/// A compiled scenario: immutable, shared by all rollouts.
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The scenario's `name:`, else its file's stem; names its folder under results/.
    pub name: String,
    pub(crate) file: PathBuf,
    /// The musculoskeletal model, with the scenario's deficits applied.
    pub model: Arc<Model>,
    /// Free parameters the optimizer searches (SCONE's parameters), in declaration order.
    pub params: ParamSet,
    /// The compiled reflex controller (SCONE's GaitStateController).
    pub controller: GaitController,
    /// The initial state: pose, speeds and activations, with their parameter offsets.
    pub initial: InitialState,
    /// Duration (s), integration step (s), control and measure intervals, fall height.
    pub simulation: Simulation,
    /// The objective J (Ong 2019's terms, or SCONE's measures).
    pub objective: Objective,
    /// The scenario's `optimizer:` block, validated; the command line and a sweep win over it.
    pub optimizer: OptimizerSpec,
    /// Every file the scenario was built from (scenario, includes, model, init), for copying
    /// into result folders.
    pub(crate) sources: Vec<PathBuf>,
}

/// `p` relative to the folder of `base` (absolute paths stay as they are).
pub fn rel(base: &Path, p: &str) -> PathBuf {
    let p = Path::new(p);
    if p.is_absolute() { p.to_path_buf() } else { base.parent().unwrap_or(Path::new(".")).join(p) }
}

/// `*` matches any run of characters.
pub(crate) fn glob_match(pattern: &str, s: &str) -> bool {
    match pattern.split_once('*') {
        None => pattern == s,
        Some((head, tail)) => {
            let Some(rest) = s.strip_prefix(head) else { return false };
            (0..=rest.len()).any(|i| rest.is_char_boundary(i) && glob_match(tail, &rest[i..]))
        }
    }
}

/// Load and compile a scenario file.
pub fn load(path: &str) -> Result<Scenario, InputError> {
    load_from(path, &Disk)
}

/// The built-in default scenario (Ong 2019 healthy, self-selected speed).
pub(crate) fn load_embedded() -> Result<Scenario, InputError> {
    load_from(EMBEDDED_SCENARIO, &Embedded)
}

/// Load and compile the scenario at `path`, reading it and every file it names from `fs`; a
/// SCONE .scone is converted first, its errors pointing back into the SCONE files.
pub fn load_from(path: &str, fs: &dyn Files) -> Result<Scenario, InputError> {
    let file = PathBuf::from(path);
    if is_scone(&file) {
        // Errors against the converted YAML point back into the SCONE files.
        let yaml = scone_yaml(&file, fs)?;
        return load_sections(path, fs).map_err(|e| yaml.remap(e, path));
    }
    load_sections(path, fs)
}

/// Read `path` through `fs`, the error naming the file.
fn read_with(fs: &dyn Files, path: &Path) -> Result<String, InputError> {
    fs.read(path).map_err(|e| e.on(path))
}

/// The scenario's name: one plain folder name (it names the result folder under results/).
pub(crate) fn check_name(file: &str, line: Option<u64>, n: &str) -> Result<String, InputError> {
    let bad = n.is_empty() || n.len() > MAX_NAME_LEN || n == "." || n == ".."
        || !n.chars().all(|c| c.is_alphanumeric() || "._-+".contains(c));
    if bad {
        let shown: String = n.chars().take(40).collect();
        return Err(InputError::new(file, line, "name", format!(
            "`{shown}{}` is not a plain name: use 1 to {MAX_NAME_LEN} letters, digits and . _ - + (it names a folder under results/)",
            if n.chars().count() > 40 { "..." } else { "" })));
    }
    Ok(n.to_string())
}

/// The model the scenario names, read relative to the file that names it, deficits applied.
fn load_model(model_s: &base::Sourced<Spanned<String>>, deficits: Option<&base::Sourced<Vec<DeficitSpec>>>, fs: &dyn Files,
    sources: &mut Vec<PathBuf>) -> Result<Model, InputError> {
    let mpath = model_s.file.display().to_string();
    let line = Some(model_s.value.referenced.line());
    let model_path = rel(&model_s.file, &model_s.value.value);
    let model_text = fs.read(&model_path).map_err(|e| InputError::new(&mpath, line, "model", e.describe(&model_path)))?;
    let mut model = compile_model_any(&model_text, &model_path.display().to_string()).map_err(|e| e.referenced_from(&mpath, line, "model"))?;
    sources.push(model_path);
    if let Some(d) = deficits {
        apply_deficits(&mut model, &d.file.display().to_string(), &d.value)?;
    }
    Ok(model)
}

fn load_sections(path: &str, fs: &dyn Files) -> Result<Scenario, InputError> {
    let file = PathBuf::from(path);
    let base::Sections { model: model_s, deficits: deficits_s, initial_state: init_s, simulation: sim_s, controller: ctrl_s,
        objective: obj_s, optimizer, name, files: chain } = base::read_chain(&file, fs, 0)?;
    let mut sources = vec![file.clone()];
    sources.extend(chain.into_iter().filter(|p| *p != file));
    let missing = |k: &str| InputError::new(path, None, k, format!("missing field `{k}` (here or in a base scenario)"));
    let model_s = model_s.ok_or_else(|| missing("model"))?;
    let sim_s = sim_s.ok_or_else(|| missing("simulation"))?;
    let ctrl_s = ctrl_s.ok_or_else(|| missing("controller"))?;
    let name = match &name {
        Some(n) => check_name(path, Some(n.referenced.line()), &n.value)?,
        None => {
            let stem = crate::io::plain_name(&file.file_stem().map(|s| s.to_string_lossy()).unwrap_or("scenario".into()));
            check_name(path, None, &stem).map_err(|mut e| { e.message.push_str(" (the name comes from the file name)"); e })?
        }
    };
    let optimizer = match optimizer {
        Some(o) => o.value.validate(&o.file.display().to_string())?,
        None => OptimizerSpec::default(),
    };
    let mut model = load_model(&model_s, deficits_s.as_ref(), fs, &mut sources)?;
    let simulation = simulation::compile(&sim_s, &mut model)?;
    let mut params = ParamSet::default();
    let initial = initial_state::compile(init_s.as_ref(), &model, fs, &mut params, &mut sources)?;
    let n_offsets = params.len();
    let (ctrl_spec, ctrl_file) = controller::resolve(ctrl_s, fs, &mut sources)?;
    let controller = GaitController::compile(&model, &ctrl_file.display().to_string(), &ctrl_spec, &mut params)?;
    if let Some(pair) = crate::param::std_ratio_violation(&params.stds()) {
        return Err(std_ratio_error(&params, pair, (n_offsets, init_s.as_ref()), &ctrl_file));
    }
    let objective = match &obj_s {
        Some(o) => Objective::compile(&model, &o.file.display().to_string(), &o.value)?,
        None => Objective::compile(&model, &sim_s.file.display().to_string(), &ObjectiveSpec::default())?,
    };
    Ok(Scenario {
        name,
        file,
        model: Arc::new(model),
        params,
        controller,
        initial,
        simulation,
        objective,
        optimizer,
        sources,
    })
}

impl Scenario {
    /// `simulation::override_integration` on this scenario's model and simulation.
    pub fn override_integration(&mut self, integrator: Option<crate::model::Integrator>, step: Option<f64>,
        accuracy: Option<f64>) -> Result<(), InputError> {
        simulation::override_integration(&mut self.simulation, Arc::make_mut(&mut self.model), integrator, step, accuracy)
    }
}

/// The error for initial stds too far apart (`param::std_ratio_violation`), at the
/// declaration of the widest: an initial-state offset (the first `n_offsets` parameters)
/// or a controller parameter.
fn std_ratio_error(params: &ParamSet, pair: (usize, usize), (n_offsets, init): (usize, Option<&base::Sourced<InitialStateSpec>>), ctrl_file: &Path) -> InputError {
    let names = params.names();
    let message = crate::param::std_ratio_message(&names, &params.stds(), pair);
    match init.filter(|_| pair.0 < n_offsets) {
        Some(i) => {
            let speed = names[pair.0].ends_with("_u.offset") && i.value.speed_offset.is_some();
            let (key, v) = if speed { ("initial_state.speed_offset", &i.value.speed_offset) } else { ("initial_state.offset", &i.value.offset) };
            InputError::new(&i.file.display().to_string(), v.as_ref().map(|v| v.referenced.line()), format!("{key} ({})", names[pair.0]), message)
        }
        None => InputError::new(&ctrl_file.display().to_string(), None, names[pair.0].clone(), message),
    }
}

#[cfg(test)]
mod tests {
    use super::glob_match;
    #[test]
    fn globs() {
        assert!(glob_match("*_tx", "pelvis_tx"));
        assert!(glob_match("*_u", "knee_angle_r_u"));
        assert!(!glob_match("*_u", "knee_angle_r"));
        assert!(glob_match("pelvis_*", "pelvis_ty"));
        assert!(glob_match("*", ""));
        assert!(!glob_match("a*b", "ac"));
    }
}
