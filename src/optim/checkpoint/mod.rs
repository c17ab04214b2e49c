//! The checkpoint: everything an optimization needs to continue (`Progress`), written after
//! every generation as checkpoint.yaml and read back with every value checked.
//!
//! Format: YAML through serde (docs/optimization.md, "Checkpoint format"), like the folder's
//! settings.yaml and summary.yaml; floats in shortest round-trip form, so a resumed run's
//! CMA-ES state is bit-identical; `.inf` where a bound or a J is infinite (no sentinel).
//! Every value is read with its line (`Lined`), so a damaged checkpoint is refused with its
//! file, line and key. A result folder of an earlier build holds checkpoint.txt (`v1`),
//! which is still read; the first checkpoint written after a resume replaces it.

mod v1;

use crate::error::InputError;
use crate::optim::cmaes::{CmaParams, Cmaes, MAX_CONDITION, MAX_DIMENSION};
use crate::optim::protocol::{Progress, RunBest, Settings};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use serde_saphyr::FlowSeq;
use std::path::Path;

/// The checkpoint a result folder holds.
pub(crate) const FILE: &str = "checkpoint.yaml";
/// The text checkpoint of builds before checkpoint.yaml (read, never written).
pub(crate) const LEGACY_FILE: &str = "checkpoint.txt";
/// checkpoint.yaml's `gaitsim_checkpoint` (checkpoint.txt's first line was version 1).
const VERSION: u32 = 2;

/// A value and the line it was read from (0 for one about to be written). YAML gives the
/// line through serde-saphyr's `Spanned`; checkpoint.txt's reader sets it itself.
#[derive(Debug, Clone, Default)]
struct Lined<T> {
    value: T,
    line: u64,
}

impl<T> Lined<T> {
    fn new(value: T) -> Lined<T> {
        Lined { value, line: 0 }
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Lined<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = serde_saphyr::Spanned::<T>::deserialize(d)?;
        Ok(Lined { value: s.value, line: s.referenced.line() })
    }
}

impl<T: Serialize> Serialize for Lined<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.value.serialize(s)
    }
}

/// A list of numbers, written on one line (`[a, b, c]`): a covariance of n x n values
/// would otherwise take n x n lines.
type Numbers = Lined<FlowSeq<Vec<f64>>>;

fn numbers(v: &[f64]) -> Numbers {
    Lined::new(FlowSeq(v.to_vec()))
}

/// checkpoint.yaml, field by field; checkpoint.txt is read into the same form.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct CheckpointFile {
    gaitsim_checkpoint: Lined<u32>,
    parameters: Lined<FlowSeq<Vec<String>>>,
    set: Lined<u64>,
    /// The best J when the previous set ended (.inf in the first set).
    previous_set_best: Lined<f64>,
    best_f: Lined<f64>,
    best_run: Lined<u64>,
    evaluations: Lined<u64>,
    finished: Lined<bool>,
    best_x: Numbers,
    runs: Lined<Vec<RunFile>>,
}

/// One CMA-ES run of the current set: its state, then its own best in the set.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct RunFile {
    n: Lined<u64>,
    lambda: Lined<u64>,
    mu: Lined<u64>,
    seed: Lined<u64>,
    generation: Lined<u64>,
    sigma: Lined<f64>,
    #[serde(default)]
    active: Lined<bool>,
    #[serde(default)]
    halted: Lined<bool>,
    mean: Numbers,
    p_sigma: Numbers,
    p_c: Numbers,
    lower: Numbers,
    upper: Numbers,
    /// Column-major, n x n.
    cov: Numbers,
    /// J of the run's best point (.inf before its first generation); absent only in a
    /// checkpoint.txt of a build that did not keep it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    best_f: Option<Lined<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    best_x: Option<Numbers>,
}

impl RunFile {
    fn of(c: &Cmaes, best: Option<&RunBest>) -> RunFile {
        RunFile {
            n: Lined::new(c.p.n as u64),
            lambda: Lined::new(c.p.lambda as u64),
            mu: Lined::new(c.p.mu as u64),
            seed: Lined::new(c.seed),
            generation: Lined::new(c.generation),
            sigma: Lined::new(c.sigma),
            active: Lined::new(!c.p.negative_weights.is_empty()),
            halted: Lined::new(c.halted),
            mean: numbers(c.mean.as_slice()),
            p_sigma: numbers(c.p_sigma.as_slice()),
            p_c: numbers(c.p_c.as_slice()),
            lower: numbers(&c.lower),
            upper: numbers(&c.upper),
            cov: numbers(c.cov.as_slice()),
            best_f: best.map(|b| Lined::new(b.f)),
            best_x: best.and_then(|b| b.x.as_deref().map(numbers)),
        }
    }
}

/// Where a refusal points: the file, and the value's line.
struct At<'a> {
    file: &'a str,
    /// "" for the top level, "runs[1]." inside a run.
    prefix: String,
}

impl At<'_> {
    fn err<T>(&self, v: &Lined<T>, key: &str, message: impl Into<String>) -> InputError {
        InputError::new(self.file, (v.line > 0).then_some(v.line), format!("{}{key}", self.prefix), message)
    }

    /// `n` numbers, none NaN, all finite unless `infinite_ok` (bounds of unbounded parameters).
    fn vector(&self, v: &Numbers, key: &str, n: usize, infinite_ok: bool) -> Result<Vec<f64>, InputError> {
        let x = &v.value.0;
        if x.len() != n {
            return Err(self.err(v, key, format!("has {} values, expected {n}", x.len())));
        }
        if x.iter().any(|x| x.is_nan()) {
            return Err(self.err(v, key, "holds NaN"));
        }
        if !infinite_ok && x.iter().any(|x| x.is_infinite()) {
            return Err(self.err(v, key, "holds a non-finite value"));
        }
        Ok(x.clone())
    }

    /// A number that may be infinite (a J not yet found), never NaN.
    fn number(&self, v: &Lined<f64>, key: &str) -> Result<f64, InputError> {
        if v.value.is_nan() {
            return Err(self.err(v, key, "is NaN"));
        }
        Ok(v.value)
    }
}

impl Progress {
    /// checkpoint.yaml's text.
    pub fn to_yaml(&self, names: &[String]) -> String {
        let file = CheckpointFile {
            gaitsim_checkpoint: Lined::new(VERSION),
            parameters: Lined::new(FlowSeq(names.to_vec())),
            set: Lined::new(self.set as u64),
            previous_set_best: Lined::new(self.previous_set_best),
            best_f: Lined::new(self.best_f),
            best_run: Lined::new(self.best_run as u64),
            evaluations: Lined::new(self.evaluations),
            finished: Lined::new(self.finished),
            best_x: numbers(&self.best_x),
            runs: Lined::new(self.runs.iter().enumerate().map(|(i, r)| RunFile::of(r, self.run_best.get(i))).collect()),
        };
        // numbers, names and booleans always serialise; a failure would be a bug here
        serde_saphyr::to_string(&file).expect("a checkpoint serialises")
    }

    /// The progress in checkpoint.yaml's text (`file` names it in errors): refused, with
    /// the line and key, when it does not match `names` or holds a value no run can have,
    /// or (given the recorded `settings`) one no run with those settings can have.
    pub fn from_yaml(file: &str, text: &str, names: &[String], settings: Option<&Settings>) -> Result<Progress, InputError> {
        let f: CheckpointFile = serde_saphyr::from_str_with_options(text, yaml_options(text)).map_err(|e| crate::error::yaml_error(file, text, &e))?;
        if f.gaitsim_checkpoint.value != VERSION {
            return Err(At { file, prefix: String::new() }.err(&f.gaitsim_checkpoint, "gaitsim_checkpoint",
                format!("format {} is not one this gaitsim reads ({VERSION})", f.gaitsim_checkpoint.value)));
        }
        check(file, f, names, settings)
    }

    /// The progress in a checkpoint.txt (the text format of earlier builds), checked as
    /// `from_yaml` checks.
    pub fn from_v1_text(file: &str, text: &str, names: &[String], settings: Option<&Settings>) -> Result<Progress, InputError> {
        check(file, v1::parse(file, text)?, names, settings)
    }
}

/// How checkpoint.yaml is read: a covariance is n x n scalars, so as many nodes as the text
/// can hold are allowed; `.inf` passes where a value is skipped unread (`finished`).
fn yaml_options(text: &str) -> serde_saphyr::Options {
    let mut options = serde_saphyr::Options::default();
    let mut budget = serde_saphyr::Budget::default();
    (budget.max_nodes, budget.max_events) = (text.len() + 1000, 2 * text.len() + 1000);
    options.budget = Some(budget);
    options.non_finite_float_policy = serde_saphyr::NonFiniteFloatPolicy::PassThrough;
    options
}

/// The checked progress of a checkpoint read from either format.
fn check(file: &str, f: CheckpointFile, names: &[String], settings: Option<&Settings>) -> Result<Progress, InputError> {
    let top = At { file, prefix: String::new() };
    if f.parameters.value.0 != names {
        return Err(top.err(&f.parameters, "parameters", "the checkpoint's parameters differ from the scenario's"));
    }
    let set = f.set.value as usize;
    if set == 0 {
        return Err(top.err(&f.set, "set", "sets count from 1"));
    }
    let mut runs: Vec<Cmaes> = Vec::new();
    let mut run_best = Vec::new();
    for (i, r) in f.runs.value.iter().enumerate() {
        let at = At { file, prefix: format!("runs[{i}].") };
        let c = restore(&at, r)?;
        if c.p.n != names.len() {
            return Err(at.err(&r.n, "n", format!("the run has {} parameters, the scenario {}", c.p.n, names.len())));
        }
        if let Some(st) = settings {
            check_settings(&at, r, &c, st, runs.first().map(|r| r.generation))?;
        }
        runs.push(c);
        run_best.push(read_run_best(&at, r, names.len())?);
    }
    if runs.is_empty() {
        return Err(top.err(&f.runs, "runs", "the checkpoint holds no run"));
    }
    if let Some(st) = settings {
        if runs.len() != st.runs {
            return Err(top.err(&f.runs, "runs", format!("the checkpoint holds {} runs, settings.yaml records {}", runs.len(), st.runs)));
        }
        if set > st.max_sets {
            return Err(top.err(&f.set, "set", format!("set {set} is past max_sets {} (settings.yaml)", st.max_sets)));
        }
    }
    let best_run = f.best_run.value as usize;
    if best_run >= runs.len() {
        return Err(top.err(&f.best_run, "best_run", format!("must be below the number of runs ({})", runs.len())));
    }
    Ok(Progress {
        set,
        runs,
        previous_set_best: top.number(&f.previous_set_best, "previous_set_best")?,
        best_x: top.vector(&f.best_x, "best_x", names.len(), false)?,
        best_f: top.number(&f.best_f, "best_f")?,
        best_run,
        evaluations: f.evaluations.value,
        finished: f.finished.value,
        run_best_recorded: run_best.iter().all(Option::is_some),
        run_best: run_best.into_iter().map(|b| b.unwrap_or_else(RunBest::none)).collect(),
    })
}

/// A run from its checkpoint entry; every value is checked (dimensions, finite, lambda >= 2,
/// 1 <= mu <= lambda, sigma > 0, a sound distribution unless the run had halted).
fn restore(at: &At, r: &RunFile) -> Result<Cmaes, InputError> {
    let n = r.n.value as usize;
    if n == 0 || n > MAX_DIMENSION {
        return Err(at.err(&r.n, "n", format!("must be within [1, {MAX_DIMENSION}]")));
    }
    let (lambda, mu) = (r.lambda.value as usize, r.mu.value as usize);
    if !(2..=crate::scenario::MAX_LAMBDA).contains(&lambda) {
        return Err(at.err(&r.lambda, "lambda", format!("must be within [2, {}]", crate::scenario::MAX_LAMBDA)));
    }
    if mu == 0 || mu > lambda {
        return Err(at.err(&r.mu, "mu", "must be within [1, lambda]"));
    }
    let mean = at.vector(&r.mean, "mean", n, false)?;
    let cov = at.vector(&r.cov, "cov", n * n, false)?;
    let (lower, upper) = (at.vector(&r.lower, "lower", n, true)?, at.vector(&r.upper, "upper", n, true)?);
    if lower.iter().zip(&upper).any(|(l, u)| l > u) {
        return Err(at.err(&r.upper, "upper", "a bound lies below its lower bound"));
    }
    let mut c = Cmaes::new(&mean, &vec![1.0; n], &lower, &upper, Some(lambda), Some(mu), r.seed.value).active(r.active.value);
    c.generation = r.generation.value;
    c.sigma = at.number(&r.sigma, "sigma")?;
    if !(c.sigma.is_finite() && c.sigma > 0.0) {
        return Err(at.err(&r.sigma, "sigma", "must be a positive number"));
    }
    c.p_sigma = DVector::from_vec(at.vector(&r.p_sigma, "p_sigma", n, false)?);
    c.p_c = DVector::from_vec(at.vector(&r.p_c, "p_c", n, false)?);
    c.cov = DMatrix::from_vec(n, n, cov);
    c.decompose();
    c.halted = r.halted.value;
    // a halted run keeps the distribution it had (its stds go into best.par), sound or not
    if !c.halted && !c.sound() {
        return Err(at.err(&r.cov, "cov", format!("with sigma {:e}, not a sound distribution: not positive definite, or its condition exceeds {MAX_CONDITION:e}", c.sigma)));
    }
    Ok(c)
}

/// A run's own best (`best_f`, `best_x`); None when the entry has neither (a checkpoint.txt
/// of a build that did not keep them).
fn read_run_best(at: &At, r: &RunFile, n: usize) -> Result<Option<RunBest>, InputError> {
    let Some(f) = &r.best_f else {
        return match &r.best_x {
            Some(x) => Err(at.err(x, "best_x", "given without best_f")),
            None => Ok(None),
        };
    };
    let best = at.number(f, "best_f")?;
    let x = r.best_x.as_ref().map(|x| at.vector(x, "best_x", n, false)).transpose()?;
    if x.is_some() && !best.is_finite() {
        return Err(at.err(f, "best_f", "a run with a best point has a finite J"));
    }
    Ok(Some(RunBest { f: best, x }))
}

/// A checkpoint's run against the settings the optimization recorded: the same lambda, mu
/// and active CMA, a generation within max_generations and equal to the first run's.
fn check_settings(at: &At, r: &RunFile, c: &Cmaes, st: &Settings, first_generation: Option<u64>) -> Result<(), InputError> {
    let want = CmaParams::new(c.p.n, st.lambda, st.mu).with_active(st.active_cma);
    for (key, v, has, wants) in [("lambda", &r.lambda, c.p.lambda, want.lambda), ("mu", &r.mu, c.p.mu, want.mu)] {
        if has != wants {
            return Err(at.err(v, key, format!("{key} {has}, but settings.yaml records settings that give {wants}")));
        }
    }
    if c.p.negative_weights.is_empty() != want.negative_weights.is_empty() {
        return Err(at.err(&r.active, "active", format!("active CMA {}, settings.yaml records {}", !c.p.negative_weights.is_empty(), st.active_cma)));
    }
    if c.generation > st.max_generations as u64 {
        return Err(at.err(&r.generation, "generation", format!("generation {} is past max_generations {} (settings.yaml)", c.generation, st.max_generations)));
    }
    if let Some(g) = first_generation.filter(|g| *g != c.generation) {
        return Err(at.err(&r.generation, "generation", format!("generation {}, the first run's is {g}; a set's runs advance together", c.generation)));
    }
    Ok(())
}

/// The progress a result folder's checkpoint holds: checkpoint.yaml, else the checkpoint.txt
/// of an earlier build; None when it has neither (no generation was checkpointed).
pub(crate) fn read(dir: &Path, names: &[String], settings: Option<&Settings>) -> Result<Option<Progress>, InputError> {
    let (yaml, text) = (dir.join(FILE), dir.join(LEGACY_FILE));
    if yaml.exists() {
        let label = yaml.display().to_string();
        return Progress::from_yaml(&label, &crate::io::read_input(&yaml)?, names, settings).map(Some);
    }
    if text.exists() {
        let label = text.display().to_string();
        return Progress::from_v1_text(&label, &crate::io::read_input(&text)?, names, settings).map(Some);
    }
    Ok(None)
}

/// Write `progress` as `dir`'s checkpoint (atomically), then remove a checkpoint.txt of an
/// earlier build: `read` prefers checkpoint.yaml, so a stop between the two is harmless.
pub(crate) fn write(dir: &Path, progress: &Progress, names: &[String]) -> std::io::Result<()> {
    crate::io::write_atomic(&dir.join(FILE), progress.to_yaml(names).as_bytes())?;
    match std::fs::remove_file(dir.join(LEGACY_FILE)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(e),
        _ => Ok(()),
    }
}

/// Whether `dir` holds a checkpoint (either format).
pub(crate) fn exists(dir: &Path) -> bool {
    dir.join(FILE).exists() || dir.join(LEGACY_FILE).exists()
}

/// Whether `dir`'s checkpoint says the optimization finished; false when it has none or
/// it does not read (a sweep's status; a resume reports what is wrong with it).
pub fn finished(dir: &Path) -> bool {
    #[derive(Deserialize)]
    struct Finished {
        finished: bool,
    }
    if let Ok(t) = crate::io::read_text(&dir.join(FILE)) {
        return serde_saphyr::from_str_with_options::<Finished>(&t, yaml_options(&t)).is_ok_and(|f| f.finished);
    }
    crate::io::read_text(&dir.join(LEGACY_FILE)).is_ok_and(|t| t.lines().any(|l| l == "finished true"))
}

impl Cmaes {
    /// One run as a checkpoint entry (checkpoint.yaml's `runs` hold these).
    pub fn to_yaml(&self) -> String {
        serde_saphyr::to_string(&RunFile::of(self, None)).expect("a run serialises")
    }

    /// A run from the text `to_yaml` wrote, checked as a checkpoint's runs are.
    pub fn from_yaml(file: &str, text: &str) -> Result<Cmaes, InputError> {
        let r: RunFile = serde_saphyr::from_str(text).map_err(|e| crate::error::yaml_error(file, text, &e))?;
        restore(&At { file, prefix: String::new() }, &r)
    }
}
