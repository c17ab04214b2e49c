//! gaitsim from Python (docs/python.md): the library's own scenario loading, parameter files,
//! rollouts, optimization and analysis behind a small pyo3 module, `gaitsim._gaitsim`; the
//! Python package `gaitsim` (python/gaitsim/) wraps it. Nothing here simulates, parses or
//! scores by itself: every number comes from the `gaitsim` crate, as the CLI's do.
//! `env.rs`: the stepping core of the Gymnasium environments.

mod env;
mod scenario;
mod tree;

use gaitsim::error::InputError;
use gaitsim::rollout::RolloutSummary;
use gaitsim::scenario::Scenario;
use numpy::prelude::*;
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub(crate) use scenario::PyScenario;

/// An input error as the CLI prints it (file, line, field, message), as ValueError.
pub(crate) fn input_err(e: InputError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A command's error as the CLI prints it: bad input as ValueError, a file system error as
/// OSError, anything else as RuntimeError.
pub(crate) fn cmd_err(e: Box<dyn std::error::Error>) -> PyErr {
    if let Some(i) = e.downcast_ref::<InputError>() {
        return PyValueError::new_err(i.to_string());
    }
    if e.downcast_ref::<std::io::Error>().is_some() {
        return PyOSError::new_err(e.to_string());
    }
    PyRuntimeError::new_err(e.to_string())
}

/// Run `f`, turning a panic (a bug: inputs are checked before) into a RuntimeError instead
/// of letting it reach the interpreter.
pub(crate) fn guarded<T>(f: impl FnOnce() -> T) -> PyResult<T> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| {
        let msg = p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default();
        PyRuntimeError::new_err(format!("internal error in gaitsim (please report it): {msg}"))
    })
}

/// A parameter vector from Python, checked as a .par file's values are (`values_from_par`):
/// one value per free parameter, finite, within its declared range. `what` names it.
pub(crate) fn check_x(sc: &Scenario, x: &[f64], what: &str) -> Result<(), InputError> {
    let set = &sc.params;
    if x.len() != set.len() {
        return Err(InputError::new(what, None, "shape", format!("{} values given; the scenario {} has {} free parameters (see `gaitsim check`)",
            x.len(), sc.name, set.len())));
    }
    for (v, p) in x.iter().zip(&set.params) {
        if !v.is_finite() {
            return Err(InputError::new(what, None, p.name.clone(), format!("value {v} is not a finite number")));
        }
        if *v < p.min || *v > p.max {
            return Err(InputError::new(what, None, p.name.clone(), format!("value {v} lies outside the declared range [{}, {}]", p.min, p.max)));
        }
    }
    Ok(())
}

/// A summary as summary.yaml has it (`results::Summary`), as JSON text.
pub(crate) fn summary_json(sc: &Scenario, s: &RolloutSummary, par: Option<&str>) -> PyResult<String> {
    serde_json::to_string(&gaitsim::results::Summary::new(sc, s, par)).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// A rayon pool of `threads` workers (None: every core), the count checked as `--threads`.
pub(crate) fn pool(threads: Option<usize>) -> PyResult<rayon::ThreadPool> {
    let t = gaitsim::cli::thread_count(threads).map_err(input_err)?;
    rayon::ThreadPoolBuilder::new().num_threads(t).build().map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// The rows of a C-contiguous float64 matrix, `cols` wide, as one slice.
pub(crate) fn matrix<'a>(a: &'a PyReadonlyArray2<'_, f64>, what: &str, cols: usize) -> PyResult<(&'a [f64], usize)> {
    let shape = a.shape();
    if shape[1] != cols {
        return Err(input_err(InputError::new(what, None, "shape", format!("({}, {}) given; expected (n, {cols})", shape[0], shape[1]))));
    }
    let s = a.as_slice().map_err(|_| PyValueError::new_err(format!("{what}: the array must be C-contiguous (numpy.ascontiguousarray)")))?;
    Ok((s, shape[0]))
}

/// One rollout of `x` with its trajectory rows (the CLI's trajectory.csv) every
/// `output_interval` s: the summary as JSON, the header and the rows.
#[pyfunction]
#[pyo3(signature = (scenario, x, output_interval = 0.01, par = None, trajectory = true))]
fn evaluate<'py>(py: Python<'py>, scenario: &PyScenario, x: PyReadonlyArray1<'py, f64>, output_interval: f64, par: Option<String>,
    trajectory: bool) -> PyResult<(String, Vec<String>, Bound<'py, PyArray1<f64>>)> {
    let sc = scenario.shared();
    let x = x.as_slice().map_err(|_| PyValueError::new_err("x: the array must be contiguous"))?.to_vec();
    check_x(&sc, &x, "x").map_err(input_err)?;
    let interval = if output_interval.is_finite() && output_interval > 0.0 { output_interval } else {
        return Err(input_err(InputError::new("command line", None, "--output-interval", format!("must be a positive number, got {output_interval}"))));
    };
    let every = ((interval / sc.simulation.step).round() as u64).max(1);
    let (s, table) = py.detach(|| guarded(|| match trajectory {
        true => gaitsim::rollout::rollout_recorded(&sc, &x, every),
        false => Ok((gaitsim::rollout::rollout(&sc, &x), String::new())),
    }))?.map_err(|e| PyOSError::new_err(e.to_string()))?;
    let header = gaitsim::rollout::header(&sc.model);
    let mut data = Vec::with_capacity(if trajectory { table.len() / 8 } else { 0 });
    // the header line first, then the rows
    for line in table.lines().skip(1) {
        for f in line.split(',') {
            data.push(f.parse::<f64>().unwrap_or(f64::NAN));
        }
    }
    Ok((summary_json(&sc, &s, par.as_deref())?, header, PyArray1::from_vec(py, data)))
}

/// The values of a .par file for a scenario, as `gaitsim evaluate --par` takes them.
#[pyfunction]
fn values_from_par<'py>(py: Python<'py>, scenario: &PyScenario, path: String) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let sc = scenario.shared();
    let entries = gaitsim::io::par::read_par(&path).map_err(input_err)?;
    let (x, _) = gaitsim::io::par::values_from_par(&path, &entries, &sc.params).map_err(input_err)?;
    Ok(PyArray1::from_vec(py, x))
}

/// Rollouts of the rows of `xs` (n x d) on a pool of `threads`, the GIL released: per
/// rollout J, fell, duration, distance, speed, steps, and every reported term.
#[pyfunction]
#[pyo3(signature = (scenario, xs, threads = None))]
fn evaluate_batch<'py>(py: Python<'py>, scenario: &PyScenario, xs: PyReadonlyArray2<'py, f64>, threads: Option<usize>) -> PyResult<Bound<'py, PyDict>> {
    let sc = scenario.shared();
    let d = sc.params.len();
    let (flat, n) = matrix(&xs, "X", d)?;
    for (i, row) in flat.chunks(d.max(1)).enumerate() {
        check_x(&sc, row, &format!("X[{i}]")).map_err(input_err)?;
    }
    let rows: Vec<Vec<f64>> = flat.chunks(d.max(1)).take(n).map(|r| r.to_vec()).collect();
    let pool = pool(threads)?;
    let out: Vec<RolloutSummary> = py.detach(|| guarded(|| gaitsim::optim::parallel::map_each(&pool, &rows, |x| gaitsim::rollout::rollout(&sc, x))))?;
    let dict = PyDict::new(py);
    let col = |f: &dyn Fn(&RolloutSummary) -> f64| PyArray1::from_vec(py, out.iter().map(f).collect());
    dict.set_item("J", col(&|s| s.terms.total))?;
    dict.set_item("fell", PyArray1::from_vec(py, out.iter().map(|s| s.fell).collect::<Vec<bool>>()))?;
    dict.set_item("duration", col(&|s| s.duration))?;
    dict.set_item("distance", col(&|s| s.distance))?;
    dict.set_item("speed", col(&|s| s.speed))?;
    dict.set_item("steps", PyArray1::from_vec(py, out.iter().map(|s| s.steps as i64).collect::<Vec<i64>>()))?;
    let terms = PyDict::new(py);
    for (i, t) in sc.objective.reported() {
        terms.set_item(t.key(), col(&|s| s.terms.values[i]))?;
    }
    dict.set_item("terms", terms)?;
    Ok(dict)
}

/// `gaitsim optimize` with these command-line arguments (after `optimize`), reporting
/// every generation to `progress` (a dict); the GIL is released while it runs. A Ctrl-C or
/// an exception in `progress` stops it after the generation's checkpoint, then re-raises.
#[pyfunction]
#[pyo3(signature = (args, progress = None))]
fn optimize<'py>(py: Python<'py>, args: Vec<String>, progress: Option<Py<PyAny>>) -> PyResult<String> {
    use clap::Parser;
    let argv = std::iter::once("gaitsim".to_string()).chain(std::iter::once("optimize".to_string())).chain(args);
    let cli = gaitsim::cli::Cli::try_parse_from(argv).map_err(|e| PyValueError::new_err(e.to_string().trim_end().to_string()))?;
    let gaitsim::cli::Command::Optimize(a) = cli.command else { return Err(PyRuntimeError::new_err("not an optimize command")) };
    gaitsim::optim::stop::clear();
    let mut raised: Option<PyErr> = None;
    let result = py.detach(|| guarded(|| gaitsim::cli::optimize::run_with(a, false, |sc, g| {
        if raised.is_some() {
            return;
        }
        Python::attach(|py| {
            let report = || -> PyResult<()> {
                py.check_signals()?;
                if let Some(cb) = &progress {
                    let d = PyDict::new(py);
                    d.set_item("set", g.set)?;
                    d.set_item("generation", g.generation)?;
                    d.set_item("position", g.position)?;
                    d.set_item("length", g.length)?;
                    d.set_item("best_J", g.best_f)?;
                    d.set_item("line", g.line(&sc.objective))?;
                    cb.bind(py).call1((d,))?;
                }
                Ok(())
            };
            if let Err(e) = report() {
                raised = Some(e);
                gaitsim::optim::stop::request();
            }
        })
    }).map_err(cmd_err)));
    gaitsim::optim::stop::clear();
    let (sc, dir, outcome) = result??;
    if let Some(e) = raised {
        return Err(e);
    }
    let best = match &outcome.best {
        Some(b) => summary_json(&sc, b, Some("best.par"))?,
        None => "null".to_string(),
    };
    let p = &outcome.progress;
    Ok(serde_json::json!({
        "dir": dir.display().to_string(), "best_J": p.best_f, "finished": p.finished, "set": p.set, "evaluations": p.evaluations,
        "rollouts": outcome.rollouts, "wall_s": outcome.wall, "threads": outcome.threads, "best_par": dir.join("best.par").display().to_string(),
        "best": serde_json::from_str::<serde_json::Value>(&best).unwrap_or(serde_json::Value::Null),
    }).to_string())
}

/// `gaitsim analyze` with these command-line arguments (after `analyze`); returns the
/// folder it wrote (analysis.json is read by the Python side).
#[pyfunction]
fn analyze(py: Python<'_>, args: Vec<String>) -> PyResult<()> {
    use clap::Parser;
    let argv = ["gaitsim".to_string(), "analyze".to_string()].into_iter().chain(args);
    let cli = gaitsim::cli::Cli::try_parse_from(argv).map_err(|e| PyValueError::new_err(e.to_string().trim_end().to_string()))?;
    py.detach(|| guarded(|| gaitsim::cli::run(cli).map_err(cmd_err)))?
}

#[pymodule]
fn _gaitsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("VERSION", gaitsim::VERSION)?;
    m.add_function(wrap_pyfunction!(scenario::load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(values_from_par, m)?)?;
    m.add_function(wrap_pyfunction!(evaluate_batch, m)?)?;
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    m.add_function(wrap_pyfunction!(analyze, m)?)?;
    m.add_class::<PyScenario>()?;
    m.add_class::<env::EnvCore>()?;
    m.add_class::<env::VecEnvCore>()?;
    Ok(())
}
