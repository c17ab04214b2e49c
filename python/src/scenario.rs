//! `Scenario`: a loaded scenario, its free parameters, and derived scenarios. A property set
//! with `set` or a deficit added with `with_deficit` is written into a derived scenario file
//! (`base:` the original, the changed sections in full) held in memory, and that file is
//! loaded by the library's `scenario::load_from`: every check, message and compiled
//! quantity (the deficit's effect on the metabolic model included) is the library's own.

use crate::tree::{set_in_section, Node, TREE_SECTIONS};
use crate::{input_err, PyErr};
use gaitsim::error::InputError;
use gaitsim::scenario::{self, Disk, Overlay, Scenario};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Arc;

#[pyclass(name = "Scenario", module = "gaitsim._gaitsim")]
pub struct PyScenario {
    sc: Arc<Scenario>,
    /// The file the user loaded.
    root: PathBuf,
    /// Changed top-level sections (YAML text) of the derived file; empty: the file itself.
    sections: BTreeMap<&'static str, String>,
}

impl PyScenario {
    pub fn shared(&self) -> Arc<Scenario> {
        Arc::clone(&self.sc)
    }

    /// The derived file's path (beside the original, so relative paths hold) and text.
    fn derived(&self) -> (PathBuf, String) {
        let stem = self.root.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        let path = self.root.with_file_name(format!("{stem}.python.yaml"));
        let base = self.root.file_name().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        let mut text = format!("# derived in Python from {}\nbase: {}\nname: {}\n", self.root.display(), json(&base), json(&self.sc.name));
        for s in self.sections.values() {
            text.push_str(s);
        }
        (path, text)
    }

    fn reload(root: PathBuf, sections: BTreeMap<&'static str, String>, name: &str) -> Result<PyScenario, InputError> {
        let mut next = PyScenario { sc: Arc::new(scenario::load(&root.display().to_string())?), root, sections };
        if !next.sections.is_empty() {
            Arc::make_mut(&mut next.sc).name = name.to_string();
            let (path, text) = next.derived();
            next.sc = Arc::new(scenario::load_from(&path.display().to_string(), &Overlay { base: &Disk, path: &path, text: &text })?);
        }
        Ok(next)
    }

    /// The `simulation:` section of the scenario as it is, one line per key.
    fn simulation_lines(&self) -> Vec<(String, String)> {
        let (sim, m) = (&self.sc.simulation, &self.sc.model);
        let mut v = vec![("duration".to_string(), format!("{}", sim.duration)), ("integrator".into(), m.integrator.name().to_string()),
            ("step".into(), format!("{}", sim.step))];
        if m.integrator == gaitsim::model::Integrator::SemiExplicitEuler2 {
            v.push(("accuracy".into(), format!("{}", m.integration_accuracy)));
        }
        v.push(("control_step".into(), format!("{}", sim.step * sim.control_every() as f64)));
        v.push(("measure_step".into(), format!("{}", sim.step * sim.measure_every() as f64)));
        v.push(("fall_height".into(), format!("{}", sim.fall_height())));
        v
    }
}

/// A string as a YAML scalar (JSON's quoting is valid YAML).
fn json(s: &str) -> String {
    serde_json::to_string(s).unwrap_or_default()
}

/// A Python value as YAML scalar text: numbers as Python prints them (repr round-trips),
/// strings quoted.
fn scalar(v: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = v.extract::<String>() {
        return Ok(json(&s));
    }
    if v.extract::<bool>().is_ok() || v.extract::<f64>().is_err() {
        return Err(PyErr::new::<pyo3::exceptions::PyValueError, _>(format!("value {} is neither a number nor a string", v.repr()?)));
    }
    Ok(v.repr()?.to_string())
}

/// A Python value (number, string, bool, None, or a list of them) as a YAML tree node.
fn node(v: &Bound<'_, PyAny>) -> PyResult<Node> {
    if v.is_none() {
        return Ok(Node::Null);
    }
    if let Ok(b) = v.cast::<pyo3::types::PyBool>() {
        return Ok(Node::Bool(b.is_true()));
    }
    if let Ok(i) = v.extract::<i64>() && v.cast::<pyo3::types::PyInt>().is_ok() {
        return Ok(Node::Int(i));
    }
    if let Ok(f) = v.extract::<f64>() {
        return Ok(Node::Float(f));
    }
    if let Ok(s) = v.extract::<String>() {
        return Ok(Node::Text(s));
    }
    if let Ok(l) = v.cast::<pyo3::types::PyList>() {
        return l.iter().map(|x| node(&x)).collect::<PyResult<Vec<_>>>().map(Node::Seq);
    }
    Err(PyErr::new::<pyo3::exceptions::PyValueError, _>(format!("value {} is not a number, string, bool, None or list", v.repr()?)))
}

/// The properties `set` knows besides any key under TREE_SECTIONS: the keys of the
/// `simulation:` section.
const SETTABLE: &[&str] = &["simulation.duration", "simulation.integrator", "simulation.step", "simulation.accuracy",
    "simulation.control_step", "simulation.measure_step", "simulation.fall_height"];

#[pyfunction]
pub fn load_scenario(path: std::path::PathBuf) -> PyResult<PyScenario> {
    PyScenario::reload(path, BTreeMap::new(), "").map_err(input_err)
}

#[pymethods]
impl PyScenario {
    #[getter]
    fn name(&self) -> String {
        self.sc.name.clone()
    }
    #[getter]
    fn file(&self) -> String {
        self.root.display().to_string()
    }
    /// True when set() or with_deficit() changed the scenario (it lives in memory only).
    #[getter]
    fn derived_text(&self) -> Option<String> {
        (!self.sections.is_empty()).then(|| self.derived().1)
    }
    #[getter]
    fn duration(&self) -> f64 {
        self.sc.simulation.duration
    }
    #[getter]
    fn step(&self) -> f64 {
        self.sc.simulation.step
    }
    #[getter]
    fn control_step(&self) -> f64 {
        self.sc.simulation.step * self.sc.simulation.control_every() as f64
    }
    #[getter]
    fn muscles(&self) -> Vec<String> {
        self.sc.model.muscles.iter().map(|m| m.name.clone()).collect()
    }
    #[getter]
    fn coordinates(&self) -> Vec<String> {
        self.sc.model.coordinates.iter().map(|c| c.name.clone()).collect()
    }
    #[getter]
    fn minimum_excitation(&self) -> f64 {
        self.sc.controller.minimum_excitation
    }
    #[getter]
    fn terms(&self) -> Vec<&'static str> {
        self.sc.objective.reported().map(|(_, t)| t.key()).collect()
    }

    /// names (list), mean, std, min, max (arrays), in the scenario's parameter order.
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let p = &self.sc.params.params;
        let d = PyDict::new(py);
        d.set_item("names", self.sc.params.names())?;
        d.set_item("mean", PyArray1::from_vec(py, p.iter().map(|p| p.mean).collect()))?;
        d.set_item("std", PyArray1::from_vec(py, p.iter().map(|p| p.std).collect()))?;
        d.set_item("min", PyArray1::from_vec(py, p.iter().map(|p| p.min).collect()))?;
        d.set_item("max", PyArray1::from_vec(py, p.iter().map(|p| p.max).collect()))?;
        Ok(d)
    }

    /// Set a scenario property (`simulation.duration`, ...), as SconePy's Scenario.set.
    fn set(&mut self, key: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        if let Some((section, rest)) = key.split_once('.').filter(|(s, r)| TREE_SECTIONS.contains(s) && !r.is_empty()) {
            let section = TREE_SECTIONS.iter().find(|s| **s == section).expect("one of them");
            let text = set_in_section(&self.root, self.sections.get(section).map(String::as_str), section, rest, node(value)?)
                .map_err(input_err)?;
            let mut sections = self.sections.clone();
            sections.insert(section, text);
            *self = PyScenario::reload(self.root.clone(), sections, &self.sc.name.clone()).map_err(input_err)?;
            return Ok(());
        }
        let Some(field) = key.strip_prefix("simulation.").filter(|_| SETTABLE.contains(&key)) else {
            return Err(input_err(InputError::new(&self.root.display().to_string(), None, key,
                format!("not a property that can be set; these can: {}, and any key under {}", SETTABLE.join(", "),
                    TREE_SECTIONS.iter().map(|s| format!("{s}.")).collect::<Vec<_>>().join(", ")))));
        };
        let v = scalar(value)?;
        let mut lines = self.simulation_lines();
        match lines.iter_mut().find(|(k, _)| k == field) {
            Some(l) => l.1 = v,
            None => lines.push((field.to_string(), v)),
        }
        if field == "integrator" && !value.extract::<String>().is_ok_and(|s| s == "semi_explicit_euler2") {
            lines.retain(|(k, _)| k != "accuracy");
        }
        let text: String = std::iter::once("simulation:\n".to_string()).chain(lines.iter().map(|(k, v)| format!("  {k}: {v}\n"))).collect();
        let mut sections = self.sections.clone();
        sections.insert("simulation", text);
        *self = PyScenario::reload(self.root.clone(), sections, &self.sc.name.clone()).map_err(input_err)?;
        Ok(())
    }

    /// A new scenario with one more deficit (scale factors; `weakness` w is
    /// max_isometric_force 1 - w), as a `deficits:` entry of a scenario file.
    #[pyo3(signature = (muscle, weakness = None, *, side = None, max_isometric_force = None, optimal_fiber_length = None,
        tendon_slack_length = None))]
    fn with_deficit(&self, muscle: &str, weakness: Option<f64>, side: Option<&str>, max_isometric_force: Option<f64>,
        optimal_fiber_length: Option<f64>, tendon_slack_length: Option<f64>) -> PyResult<PyScenario> {
        let file = self.root.display().to_string();
        let force = match (weakness, max_isometric_force) {
            (Some(_), Some(_)) => return Err(input_err(InputError::new(&file, None, "weakness",
                "give weakness or max_isometric_force, not both"))),
            (Some(w), None) => Some(1.0 - w),
            (None, f) => f,
        };
        let mut entries: Vec<String> = self.sc.model.deficits.iter().map(|d| format!("  - {{muscle: {}, {}: {}}}\n", json(&d.muscle), d.property, d.factor)).collect();
        let mut e = format!("  - {{muscle: {}", json(muscle));
        if let Some(s) = side {
            e.push_str(&format!(", side: {}", json(s)));
        }
        for (k, v) in [("max_isometric_force", force), ("optimal_fiber_length", optimal_fiber_length), ("tendon_slack_length", tendon_slack_length)] {
            if let Some(v) = v {
                e.push_str(&format!(", {k}: {}", if v.is_finite() { format!("{v:?}") } else if v.is_nan() { ".nan".into() } else if v > 0.0 { ".inf".into() } else { "-.inf".into() }));
            }
        }
        e.push_str("}\n");
        entries.push(e);
        let mut sections = self.sections.clone();
        sections.insert("deficits", format!("deficits:\n{}", entries.concat()));
        PyScenario::reload(self.root.clone(), sections, &self.sc.name).map_err(input_err)
    }

    fn __repr__(&self) -> String {
        format!("Scenario({:?}, {} parameters{})", self.sc.name, self.sc.params.len(), if self.sections.is_empty() { "" } else { ", derived" })
    }
}
