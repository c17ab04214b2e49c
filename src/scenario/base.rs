//! `base:`: a scenario inherits the sections of another file, section by section.

use super::files::Files;
use super::{rel, ScenarioFile};
use crate::control::format::GaitStateSpec;
use crate::error::{yaml_error, InputError};
use crate::objective::ObjectiveSpec;
use serde_saphyr::Spanned;
use std::path::{Path, PathBuf};

/// How deep `base:` files may nest; deeper is taken for a cycle.
const MAX_BASE_DEPTH: usize = 4;

/// A section and the file it came from (for relative paths and error messages).
pub(super) struct Sourced<T> {
    pub(crate) value: T,
    pub(crate) file: PathBuf,
}

/// The sections of a scenario after resolving its chain of `base:` files.
#[derive(Default)]
pub(super) struct Sections {
    pub(crate) model: Option<Sourced<Spanned<String>>>,
    pub(crate) deficits: Option<Sourced<Vec<super::DeficitSpec>>>,
    pub(crate) initial_state: Option<Sourced<super::InitialStateSpec>>,
    pub(crate) simulation: Option<Sourced<super::SimulationSpec>>,
    pub(crate) controller: Option<Sourced<GaitStateSpec>>,
    pub(crate) objective: Option<Sourced<ObjectiveSpec>>,
    pub(crate) optimizer: Option<Sourced<super::optimizer::OptimizerBlock>>,
    /// The scenario's own name (never inherited from a base).
    pub(crate) name: Option<Spanned<String>>,
    /// The files read, base first.
    pub(crate) files: Vec<PathBuf>,
}

/// Read a scenario and its chain of bases; later (derived) files win section by section.
pub(super) fn read_chain(path: &Path, fs: &dyn Files, depth: usize) -> Result<Sections, InputError> {
    let label = path.display().to_string();
    let text = if is_scone(path) { scone_yaml(path, fs)?.text } else { super::read_with(fs, path)? };
    let sf: ScenarioFile = serde_saphyr::from_str(&text).map_err(|e| yaml_error(&label, &text, &e))?;
    if is_scone(path) && sf.base.is_some() {
        return Err(InputError::new(&label, None, "base", "a SCONE file has no base"));
    }
    let mut out = match &sf.base {
        Some(b) => {
            let line = Some(b.referenced.line());
            if depth >= MAX_BASE_DEPTH {
                return Err(InputError::new(&label, line, "base", "bases nest too deep (a cycle?)"));
            }
            let bp = rel(path, &b.value);
            if let Err(e) = fs.read(&bp) {
                return Err(InputError::new(&label, line, "base", e.describe(&bp)));
            }
            read_chain(&bp, fs, depth + 1).map_err(|e| e.referenced_from(&label, line, "base"))?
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
    over(&mut out.optimizer, sf.optimizer, path);
    if depth == 0 {
        out.name = sf.name;
    }
    Ok(out)
}

/// Whether `path` is a SCONE scenario (`.scone`), read through the importer.
pub fn is_scone(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()).is_some_and(|e| e.eq_ignore_ascii_case("scone"))
}

/// A `.scone` file as our YAML scenario, with its line map back into the SCONE files.
pub fn scone_yaml(path: &Path, fs: &dyn Files) -> Result<crate::import::yaml_out::Yaml, InputError> {
    crate::import::scone_to_yaml(path, &|p: &Path| fs.read(p).map_err(|e| e.into_io()))
}
