//! Scenario files: one YAML file names the model, its deficits, the initial state, the
//! controller and the simulation settings (SCONE's single-file setup). `load` compiles it
//! into an immutable `Scenario` whose free parameters form one ordered vector.


use crate::control::format::GaitStateSpec;
use crate::control::GaitController;
use crate::objective::{Objective, ObjectiveSpec};
use crate::error::{yaml_error, InputError};
use crate::model::compile::compile_model_any;
use crate::model::{Integrator, Model};
use crate::param::{parse_decl, ParamRef, ParamSet, ParamValue};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Another scenario file (relative to this one) whose sections this file inherits; each
    /// top-level section written here replaces the base's section as a whole.
    pub base: Option<Spanned<String>>,
    pub name: Option<String>,
    /// Model file, relative to the scenario file.
    pub model: Option<Spanned<String>>,
    pub deficits: Option<Vec<DeficitSpec>>,
    pub initial_state: Option<InitialStateSpec>,
    pub simulation: Option<SimulationSpec>,
    pub controller: Option<GaitStateSpec>,
    pub objective: Option<ObjectiveSpec>,
    pub optimizer: Option<OptimizerSpec>,
}

/// A section and the file it came from (for relative paths and error messages).
struct Sourced<T> {
    value: T,
    file: PathBuf,
}

/// The sections of a scenario after resolving its chain of `base:` files.
#[derive(Default)]
struct Sections {
    model: Option<Sourced<Spanned<String>>>,
    deficits: Option<Sourced<Vec<DeficitSpec>>>,
    initial_state: Option<Sourced<InitialStateSpec>>,
    simulation: Option<Sourced<SimulationSpec>>,
    controller: Option<Sourced<GaitStateSpec>>,
    objective: Option<Sourced<ObjectiveSpec>>,
    optimizer: Option<OptimizerSpec>,
    /// The scenario's own name (never inherited from a base).
    name: Option<String>,
    /// The files read, base first.
    files: Vec<PathBuf>,
}

/// Read a scenario and its chain of bases; later (derived) files win section by section.
fn read_chain(path: &Path, fs: &dyn Files, depth: usize) -> Result<Sections, InputError> {
    let label = path.display().to_string();
    let text = if is_scone(path) { scone_yaml(path, fs)?.text } else { read_with(fs, path)? };
    let sf: ScenarioFile = serde_saphyr::from_str(&text).map_err(|e| yaml_error(&label, &text, &e))?;
    if is_scone(path) && sf.base.is_some() {
        return Err(InputError::new(&label, None, "base", "a SCONE file has no base"));
    }
    let mut out = match &sf.base {
        Some(b) => {
            if depth >= 4 {
                return Err(InputError::new(&label, Some(b.referenced.line()), "base", "bases nest too deep (a cycle?)"));
            }
            let bp = rel(path, &b.value);
            if fs.read(&bp).is_err() {
                return Err(InputError::new(&label, Some(b.referenced.line()), "base", format!("{} not found", bp.display())));
            }
            read_chain(&bp, fs, depth + 1)?
        }
        None => Sections::default(),
    };
    out.files.push(path.to_path_buf());
    fn over<T>(slot: &mut Option<Sourced<T>>, v: Option<T>, file: &Path) {
        if let Some(value) = v {
            *slot = Some(Sourced { value, file: file.to_path_buf() });
        }
    }
    over(&mut out.model, sf.model, path);
    over(&mut out.deficits, sf.deficits, path);
    over(&mut out.initial_state, sf.initial_state, path);
    over(&mut out.simulation, sf.simulation, path);
    over(&mut out.controller, sf.controller, path);
    over(&mut out.objective, sf.objective, path);
    if sf.optimizer.is_some() { out.optimizer = sf.optimizer; }
    if depth == 0 { out.name = sf.name; }
    Ok(out)
}

/// Whether `path` is a SCONE scenario (`.scone`), read through the importer.
pub fn is_scone(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("scone"))
}

/// A `.scone` file as our YAML scenario, with its line map back into the SCONE files.
pub fn scone_yaml(path: &Path, fs: &dyn Files) -> Result<crate::import::yaml_out::Yaml, InputError> {
    crate::import::scone_to_yaml(path, &|p: &Path| fs.read(p))
}

/// CMA-ES and protocol settings; command-line options override them.
#[derive(Debug, Deserialize, Default, Clone)]
#[serde(deny_unknown_fields)]
pub struct OptimizerSpec {
    pub lambda: Option<usize>,
    pub mu: Option<usize>,
    /// Parallel optimizations per set.
    pub runs: Option<usize>,
    /// Generations per set.
    pub max_generations: Option<usize>,
    /// Maximum number of sets.
    pub max_sets: Option<usize>,
    /// A set must improve the previous set's best by more than this fraction to continue.
    pub min_improvement: Option<f64>,
    pub seed: Option<u64>,
    /// Initial guess (.par, relative to the scenario file) when no `--init` is given
    /// (SCONE's init_file with use_init_file).
    pub init_file: Option<String>,
    /// Initial width of a run seeded from a `.par`: `file` (its std column, SCONE's
    /// use_init_file_std) or `scenario` (the declared std).
    pub init_std: Option<crate::io::par::InitStd>,
    /// File std x init_std_factor + init_std_offset (SCONE's init_file_std_factor/offset).
    pub init_std_factor: Option<f64>,
    pub init_std_offset: Option<f64>,
    /// Seeding column: `mean` (SCONE's default) or `best` (use_init_file_best_as_mean).
    pub init_mean: Option<crate::io::par::InitMean>,
    /// Width of the second and later sets, which restart from the previous set's best:
    /// `scenario` (the declared std) or `previous` (the std the previous set's best run
    /// ended with, as a SCONE run seeded from that set's .par would start).
    pub restart_std: Option<crate::io::par::RestartStd>,
    /// Active CMA-ES (negative recombination weights for the covariance update).
    pub active_cma: Option<bool>,
}

/// Scale factors on one muscle's parameters (1 = unchanged).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeficitSpec {
    /// Muscle name without side (with `side`), or a full name such as `soleus_r`.
    pub muscle: Spanned<String>,
    /// `both` (default), `r` or `l`.
    pub side: Option<Spanned<String>>,
    pub max_isometric_force: Option<Spanned<f64>>,
    pub optimal_fiber_length: Option<Spanned<f64>>,
    pub tendon_slack_length: Option<Spanned<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialStateSpec {
    /// STATE.yaml (coordinates, speeds, activations), relative to the scenario file.
    pub file: Option<Spanned<String>>,
    /// Free offset added to every state variable not excluded (SCONE's
    /// initial_state_offset); parameter `<coordinate>.offset` or `<coordinate>_u.offset`.
    pub offset: Option<Spanned<ParamValue>>,
    /// Offset for speeds, if different from `offset`.
    pub speed_offset: Option<Spanned<ParamValue>>,
    /// `;`-separated patterns with `*` (SCONE's initial_state_offset_exclude); speeds are
    /// named `<coordinate>_u`.
    pub offset_exclude: Option<String>,
    /// Set pelvis_ty so the ground carries this fraction of body weight (SCONE's
    /// initial_load); absent: keep the file's height.
    pub ground_load: Option<f64>,
    /// Initialise as SCONE does (ground load search and activations from the controller's
    /// first output); default false. `.scone` files set it.
    pub scone: Option<bool>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulationSpec {
    pub duration: Spanned<f64>,
    pub integrator: Option<Spanned<String>>,
    pub step: Option<Spanned<f64>>,
    /// Controller update interval (SCONE's fixed_control_step_size); default: every step.
    pub control_step: Option<Spanned<f64>>,
    /// The model has fallen when its centre of mass is below this fraction of its initial height.
    pub fall_height: Option<Spanned<f64>>,
}

#[derive(Debug, Clone)]
pub struct Simulation {
    pub duration: f64,
    pub step: f64,
    pub control_every: u64,
    pub fall_height: f64,
}

/// An initial state variable: coordinate value or speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StateVar {
    Position(usize),
    Speed(usize),
}

#[derive(Debug, Clone)]
pub struct InitialState {
    pub q: Vec<f64>,
    pub u: Vec<f64>,
    pub activation: Vec<f64>,
    pub offsets: Vec<(StateVar, ParamRef)>,
    pub ground_load: Option<f64>,
    /// SCONE's initialisation: ground load found as ModelOpenSim3::FixTkState does, and
    /// activations from the controller's first output (rollout.rs).
    pub scone_init: bool,
}

/// A compiled scenario: immutable, shared by all rollouts.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub file: PathBuf,
    pub model: Arc<Model>,
    pub params: ParamSet,
    pub controller: GaitController,
    pub initial: InitialState,
    pub simulation: Simulation,
    pub objective: Objective,
    pub optimizer: OptimizerSpec,
    /// Every file the scenario was built from (scenario, includes, model, init), for copying
    /// into result folders.
    pub sources: Vec<PathBuf>,
}

/// `p` relative to the folder of `base` (absolute paths stay as they are).
pub fn rel(base: &Path, p: &str) -> PathBuf {
    let p = Path::new(p);
    if p.is_absolute() { p.to_path_buf() } else { base.parent().unwrap_or(Path::new(".")).join(p) }
}

/// `*` matches any run of characters.
pub fn glob_match(pattern: &str, s: &str) -> bool {
    match pattern.split_once('*') {
        None => pattern == s,
        Some((head, tail)) => {
            let Some(rest) = s.strip_prefix(head) else { return false };
            (0..=rest.len()).any(|i| rest.is_char_boundary(i) && glob_match(tail, &rest[i..]))
        }
    }
}

/// Where scenario files come from: the file system, or the copies built into the binary.
pub trait Files {
    fn read(&self, path: &Path) -> std::io::Result<String>;
}

pub struct Disk;
impl Files for Disk {
    fn read(&self, path: &Path) -> std::io::Result<String> {
        std::fs::read_to_string(path)
    }
}

/// The default scenario and everything it names, built into the binary, so the main job
/// runs from the binary alone. Paths are the repository's.
pub struct Embedded;
pub const EMBEDDED_SCENARIO: &str = "scenarios/ong2019/healthy_self_selected.yaml";
pub const EMBEDDED_INIT_PAR: &str = "scenarios/ong2019/init/healthy.par";
const EMBEDDED_FILES: &[(&str, &str)] = &[
    ("scenarios/ong2019/healthy_self_selected.yaml", include_str!("../../scenarios/ong2019/healthy_self_selected.yaml")),
    ("scenarios/ong2019/controller.yaml", include_str!("../../scenarios/ong2019/controller.yaml")),
    ("scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto",
        include_str!("../../scenarios/ong2019/published/import/initializations/f0918_init_walk_20170205.sto")),
    ("scenarios/ong2019/init/healthy.par", include_str!("../../scenarios/ong2019/init/healthy.par")),
    ("models/ong2019.yaml", include_str!("../../models/ong2019.yaml")),
];
/// The built-in files (repository path, content).
pub fn embedded_files() -> &'static [(&'static str, &'static str)] {
    EMBEDDED_FILES
}

impl Embedded {
    pub fn get(path: &Path) -> Option<&'static str> {
        let p = crate::io::normalize_path(path);
        EMBEDDED_FILES.iter().find(|(k, _)| Path::new(k) == p).map(|(_, v)| *v)
    }
}
impl Files for Embedded {
    fn read(&self, path: &Path) -> std::io::Result<String> {
        Embedded::get(path).map(str::to_string).ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "not embedded"))
    }
}

fn read_with(fs: &dyn Files, path: &Path) -> Result<String, InputError> {
    fs.read(path).map_err(|e| InputError::new(&path.display().to_string(), None, "-", format!("cannot read: {e}")))
}

/// Apply deficits to a model: factors on F_max, l_opt and l_slack.
pub fn apply_deficits(model: &mut Model, file: &str, deficits: &[DeficitSpec]) -> Result<(), InputError> {
    for (i, d) in deficits.iter().enumerate() {
        let line = Some(d.muscle.referenced.line());
        let side = d.side.as_ref().map(|s| s.value.as_str()).unwrap_or("both");
        let names: Vec<String> = if model.muscle_index(&d.muscle.value).is_some() {
            if d.side.is_some() {
                return Err(InputError::new(file, line, format!("deficits[{i}].side"), "give `side` only with a muscle name without _r/_l"));
            }
            vec![d.muscle.value.clone()]
        } else {
            match side {
                "both" => vec![format!("{}_r", d.muscle.value), format!("{}_l", d.muscle.value)],
                "r" | "l" => vec![format!("{}_{side}", d.muscle.value)],
                other => return Err(InputError::new(file, d.side.as_ref().map(|s| s.referenced.line()), format!("deficits[{i}].side"),
                    format!("`{other}`: expected both, r or l"))),
            }
        };
        let factors = [("max_isometric_force", &d.max_isometric_force), ("optimal_fiber_length", &d.optimal_fiber_length),
            ("tendon_slack_length", &d.tendon_slack_length)];
        if factors.iter().all(|(_, f)| f.is_none()) {
            return Err(InputError::new(file, line, format!("deficits[{i}]"), "no factor given (max_isometric_force, optimal_fiber_length, tendon_slack_length)"));
        }
        for (k, f) in factors {
            if let Some(f) = f
                && !(f.value > 0.0 && f.value.is_finite()) {
                    return Err(InputError::new(file, Some(f.referenced.line()), format!("deficits[{i}].{k}"), "factor must be positive"));
                }
        }
        for n in names {
            let mi = model.muscle_index(&n).ok_or_else(|| InputError::new(file, line, format!("deficits[{i}].muscle"),
                format!("model {} has no muscle `{n}`", model.name)))?;
            let m = &mut model.muscles[mi];
            if let Some(f) = &d.max_isometric_force { m.max_isometric_force *= f.value; }
            if let Some(f) = &d.optimal_fiber_length { m.optimal_fiber_length *= f.value; }
            if let Some(f) = &d.tendon_slack_length { m.tendon_slack_length *= f.value; }
        }
    }
    Ok(())
}

/// Load and compile a scenario file.
pub fn load(path: &str) -> Result<Scenario, InputError> {
    load_from(path, &Disk)
}

/// The built-in default scenario (Ong 2019 healthy, self-selected speed).
pub fn load_embedded() -> Result<Scenario, InputError> {
    load_from(EMBEDDED_SCENARIO, &Embedded)
}

pub fn load_from(path: &str, fs: &dyn Files) -> Result<Scenario, InputError> {
    let file = PathBuf::from(path);
    if is_scone(&file) {
        // Errors against the converted YAML point back into the SCONE files.
        let yaml = scone_yaml(&file, fs)?;
        return load_sections(path, fs).map_err(|e| yaml.remap(e, path));
    }
    load_sections(path, fs)
}

fn load_sections(path: &str, fs: &dyn Files) -> Result<Scenario, InputError> {
    let file = PathBuf::from(path);
    let Sections { model: model_s, deficits: deficits_s, initial_state: init_s, simulation: sim_s, controller: ctrl_s,
        objective: obj_s, optimizer, name, files: chain } = read_chain(&file, fs, 0)?;
    let mut sources = vec![file.clone()];
    sources.extend(chain.into_iter().filter(|p| *p != file));
    let missing = |k: &str| InputError::new(path, None, k, format!("missing field `{k}` (here or in a base scenario)"));
    let model_s = model_s.ok_or_else(|| missing("model"))?;
    let sim_s = sim_s.ok_or_else(|| missing("simulation"))?;
    let ctrl_s = ctrl_s.ok_or_else(|| missing("controller"))?;

    let mpath = model_s.file.display().to_string();
    let model_path = rel(&model_s.file, &model_s.value.value);
    let model_text = fs.read(&model_path).map_err(|_| InputError::new(&mpath, Some(model_s.value.referenced.line()), "model",
        format!("model file {} not found", model_path.display())))?;
    let mut model = compile_model_any(&model_text, &model_path.display().to_string())?;
    sources.push(model_path);
    if let Some(d) = &deficits_s {
        apply_deficits(&mut model, &d.file.display().to_string(), &d.value)?;
    }

    let sim = &sim_s.value;
    let spath = sim_s.file.display().to_string();
    let path_owned = spath.clone();
    let path: &str = &path_owned;
    let duration = sim.duration.value;
    if !(duration > 0.0 && duration.is_finite()) {
        return Err(InputError::new(path, Some(sim.duration.referenced.line()), "simulation.duration", "must be positive"));
    }
    if let Some(i) = &sim.integrator {
        model.integrator = match i.value.as_str() {
            "semi_implicit_euler" => Integrator::SemiImplicitEuler,
            "rk4" => Integrator::Rk4,
            o => return Err(InputError::new(path, Some(i.referenced.line()), "simulation.integrator",
                format!("`{o}`: expected semi_implicit_euler or rk4"))),
        };
    }
    if let Some(s) = &sim.step {
        if !(s.value > 0.0 && s.value <= 0.02) {
            return Err(InputError::new(path, Some(s.referenced.line()), "simulation.step", "must be in (0, 0.02] s"));
        }
        model.step = s.value;
    }
    let control_every = match &sim.control_step {
        None => 1,
        Some(c) => {
            let r = c.value / model.step;
            if !(r >= 0.999) || (r - r.round()).abs() > 1e-6 {
                return Err(InputError::new(path, Some(c.referenced.line()), "simulation.control_step",
                    format!("must be a whole multiple of the integration step {} s", model.step)));
            }
            r.round() as u64
        }
    };
    let fall_height = match &sim.fall_height {
        None => 0.8,
        Some(f) if f.value > 0.0 && f.value < 1.0 => f.value,
        Some(f) => return Err(InputError::new(path, Some(f.referenced.line()), "simulation.fall_height", "must be within (0, 1)")),
    };

    let mut params = ParamSet::default();
    let n = model.ndof();
    let mut initial = InitialState {
        q: model.default_q().iter().take(n).copied().collect(),
        u: vec![0.0; n],
        activation: model.muscles.iter().map(|m| m.params.minimum_activation).collect(),
        offsets: Vec::new(),
        ground_load: None,
        scone_init: false,
    };
    if let Some(init_from) = &init_s {
        let is = &init_from.value;
        let ipath_owned = init_from.file.display().to_string();
        let path: &str = &ipath_owned;
        if let Some(f) = &is.file {
            let ip = rel(&init_from.file, &f.value);
            let ips = ip.display().to_string();
            let itext = fs.read(&ip).map_err(|_| InputError::new(path, Some(f.referenced.line()), "initial_state.file", format!("{} not found", ips)))?;
            let st = crate::simulate::load_init_str(&model, &ips, &itext)?;
            initial.q = st.q.iter().take(n).copied().collect();
            initial.u = st.u.iter().take(n).copied().collect();
            initial.activation = st.activation.clone();
            sources.push(ip);
        }
        let exclude: Vec<&str> = is.offset_exclude.as_deref().unwrap_or("").split(';').map(str::trim).filter(|s| !s.is_empty()).collect();
        let decl = |v: &Spanned<ParamValue>, field: &str| -> Result<crate::param::Decl, InputError> {
            match &v.value {
                ParamValue::Number(x) => Ok(crate::param::Decl::Fixed(*x)),
                ParamValue::Text(t) => parse_decl(t, 0.1).map_err(|e| InputError::new(path, Some(v.referenced.line()), field, e)),
            }
        };
        let qd = is.offset.as_ref().map(|v| decl(v, "initial_state.offset")).transpose()?;
        let ud = match &is.speed_offset {
            Some(v) => Some(decl(v, "initial_state.speed_offset")?),
            None => qd,
        };
        for (speed, d) in [(false, qd), (true, ud)] {
            let Some(d) = d else { continue };
            for (ci, c) in model.coordinates.iter().enumerate() {
                let name = if speed { format!("{}_u", c.name) } else { c.name.clone() };
                if exclude.iter().any(|p| glob_match(p, &name)) {
                    continue;
                }
                let r = params.declare(&format!("{name}.offset"), d);
                if r != ParamRef::Fixed(0.0) {
                    initial.offsets.push((if speed { StateVar::Speed(ci) } else { StateVar::Position(ci) }, r));
                }
            }
        }
        initial.scone_init = is.scone.unwrap_or(false);
        if let Some(g) = is.ground_load {
            if !(0.0..=3.0).contains(&g) || model.coordinate_index("pelvis_ty").is_none() {
                return Err(InputError::new(path, None, "initial_state.ground_load", "must be within [0, 3] and needs a pelvis_ty coordinate"));
            }
            initial.ground_load = Some(g);
        }
    }

    // The controller may live in another file (`include:`), relative to this one.
    let cfile = ctrl_s.file.clone();
    let cpath_owned = cfile.display().to_string();
    let (ctrl_spec, ctrl_file): (GaitStateSpec, PathBuf) = match ctrl_s.value.include.clone() {
        Some(inc) => {
            let path: &str = &cpath_owned;
            let c = &ctrl_s.value;
            if c.symmetric.is_some() || !c.conditional.is_empty() || c.stance_load_threshold.is_some() || !c.parameters.0.is_empty() {
                return Err(InputError::new(path, Some(inc.referenced.line()), "controller.include", "an included controller takes no other keys here"));
            }
            let ip = rel(&cfile, &inc.value);
            let it = read_with(fs, &ip).map_err(|_| InputError::new(path, Some(inc.referenced.line()), "controller.include", format!("{} not found", ip.display())))?;
            let ips = ip.display().to_string();
            let spec: GaitStateSpec = serde_saphyr::from_str(&it).map_err(|e| yaml_error(&ips, &it, &e))?;
            if spec.include.is_some() {
                return Err(InputError::new(&ips, spec.include.as_ref().map(|s| s.referenced.line()), "include", "nested includes are not supported"));
            }
            sources.push(ip.clone());
            (spec, ip)
        }
        None => (ctrl_s.value, cfile.clone()),
    };
    let controller = GaitController::compile(&model, &ctrl_file.display().to_string(), &ctrl_spec, &mut params)?;
    let objective = match &obj_s {
        Some(o) => Objective::compile(&model, &o.file.display().to_string(), &o.value)?,
        None => Objective::compile(&model, path, &ObjectiveSpec::default())?,
    };

    let name = name.unwrap_or_else(|| file.file_stem().and_then(|s| s.to_str()).unwrap_or("scenario").to_string());
    let step = model.step;
    Ok(Scenario {
        name,
        file,
        model: Arc::new(model),
        params,
        controller,
        initial,
        simulation: Simulation { duration, step, control_every, fall_height },
        objective,
        optimizer: optimizer.unwrap_or_default(),
        sources,
    })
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
