//! The optimization protocol (Ong et al. 2019, after SCONE): a set of N CMA-ES runs from
//! the same initial guess, run in lockstep so each generation's N x lambda rollouts are
//! evaluated in parallel; when a set ends, its best solution seeds the next set; stop when
//! a set improves on the previous one by no more than `min_improvement`, or at `max_sets`.
//!
//! Everything needed to continue is checkpointed after every generation (atomically), so an
//! interrupted optimization resumes with at most the running generation lost.

use crate::io::par::{format_par, RestartStd, Seed, SeedOptions};
use crate::error::InputError;
use crate::io::write_atomic;
use crate::objective::{Objective, Terms, KEYS};
use crate::optim::checkpoint::Fields;
use crate::optim::cmaes::Cmaes;
use crate::rollout::{rollout, RolloutSummary};
use crate::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Protocol settings. The serialised form (without threads, quiet and stop_after, which do
/// not change results) is what a result folder records (results::run).
#[derive(Debug, Clone, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Settings {
    pub runs: usize,
    pub max_generations: usize,
    pub max_sets: usize,
    pub min_improvement: f64,
    pub lambda: Option<usize>,
    pub mu: Option<usize>,
    pub seed: u64,
    #[serde(skip)]
    pub threads: usize,
    #[serde(skip)]
    pub quiet: bool,
    /// Return after this many generations in this call, as if the process were stopped
    /// right after a checkpoint (tests of resuming use it).
    #[serde(skip)]
    pub stop_after: Option<u64>,
    /// How a run seeded from a `.par` takes its mean and width.
    pub seeding: SeedOptions,
    /// Width of the second and later sets.
    pub restart_std: RestartStd,
    /// Active CMA-ES (docs/optimization.md).
    pub active_cma: bool,
}

impl Settings {
    /// `over` (command line, sweep file) wins over `base` (the scenario's `optimizer:`
    /// block); then the defaults: 4 runs, 200 generations, 3 sets, 5 %, seed 1, Table 1
    /// lambda and mu. Refuses mu > lambda.
    /// A refusal names the key (`mu`, `init_std_factor`) and whether `over` set it, so the
    /// caller can blame the flag or the file.
    pub fn resolve(over: &crate::scenario::OptimizerSpec, base: &crate::scenario::OptimizerSpec, threads: usize, quiet: bool) -> Result<Settings, SettingsError> {
        let st = Settings {
            runs: over.runs.or(base.runs).unwrap_or(DEFAULT_RUNS),
            max_generations: over.max_generations.or(base.max_generations).unwrap_or(DEFAULT_MAX_GENERATIONS),
            max_sets: over.max_sets.or(base.max_sets).unwrap_or(DEFAULT_MAX_SETS),
            min_improvement: over.min_improvement.or(base.min_improvement).unwrap_or(DEFAULT_MIN_IMPROVEMENT),
            lambda: over.lambda.or(base.lambda),
            mu: over.mu.or(base.mu),
            seed: over.seed.or(base.seed).unwrap_or(DEFAULT_SEED),
            threads,
            quiet,
            stop_after: None,
            seeding: SeedOptions {
                mean: over.init_mean.or(base.init_mean).unwrap_or(SeedOptions::default().mean),
                std: over.init_std.or(base.init_std).unwrap_or(SeedOptions::default().std),
                std_factor: over.init_std_factor.or(base.init_std_factor).unwrap_or(1.0),
                std_offset: over.init_std_offset.or(base.init_std_offset).unwrap_or(0.0),
            },
            restart_std: over.restart_std.or(base.restart_std).unwrap_or(DEFAULT_RESTART_STD),
            active_cma: over.active_cma.or(base.active_cma).unwrap_or(DEFAULT_ACTIVE_CMA),
        };
        let err = |key, overridden: bool, message| SettingsError { key, overridden, message };
        if !(st.seeding.std_factor.is_finite() && st.seeding.std_factor > 0.0) {
            return Err(err("init_std_factor", over.init_std_factor.is_some(), format!("must be a positive number, not {}", st.seeding.std_factor)));
        }
        if !st.seeding.std_offset.is_finite() {
            return Err(err("init_std_offset", over.init_std_offset.is_some(), format!("must be finite, not {}", st.seeding.std_offset)));
        }
        match (st.lambda, st.mu) {
            (Some(l), Some(m)) if m > l => Err(err("mu", over.mu.is_some() || over.lambda.is_some(), format!("mu ({m}) must not exceed lambda ({l})"))),
            _ => Ok(st),
        }
    }
}

/// A protocol setting that cannot be used: its key, whether the overriding settings (command
/// line, sweep file) or the scenario's `optimizer:` block set it, and why.
#[derive(Debug, Clone)]
pub struct SettingsError {
    pub key: &'static str,
    pub(crate) overridden: bool,
    pub message: String,
}

/// A refusal of a setting from the scenario's `optimizer:` block, at the key's line.
pub fn settings_blame(sc: &Scenario, e: &SettingsError) -> InputError {
    let scenario_file = sc.file.display().to_string();
    let (file, line) = sc.optimizer.blame(e.key).unwrap_or((&scenario_file, None));
    InputError::new(file, line, format!("optimizer.{}", e.key), e.message.clone())
}

/// Result of one candidate rollout as the optimizer sees it.
#[derive(Debug, Clone)]
pub struct Score {
    pub cost: f64,
    pub summary: Option<RolloutSummary>,
}

/// Evaluate one parameter vector. A panic or a non-finite cost scores as
/// `Objective::worst` (10 x the speed weight), so one bad rollout never ends an optimization.
pub fn score(sc: &Scenario, x: &[f64]) -> Score {
    let worst = sc.objective.worst();
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| rollout(sc, x))) {
        Ok(s) if s.terms.total.is_finite() => Score { cost: s.terms.total, summary: Some(s) },
        Ok(s) => Score { cost: worst, summary: Some(s) },
        Err(_) => Score { cost: worst, summary: None },
    }
}

/// Protocol state, checkpointed after every generation.
#[derive(Debug, Clone)]
pub struct Progress {
    pub set: usize,
    pub runs: Vec<Cmaes>,
    pub(crate) previous_set_best: f64,
    pub best_x: Vec<f64>,
    pub best_f: f64,
    /// Index of the run that found best_x (for the .par mean and std columns).
    pub(crate) best_run: usize,
    pub evaluations: u64,
    pub finished: bool,
    /// Each run's best point in the current set (after the last set: the independent
    /// searches whose spread `results::spread` reports).
    pub run_best: Vec<RunBest>,
    /// False for a checkpoint written before run bests were kept, until `optimize` has
    /// recovered their J from history.csv (`recover_run_bests`).
    pub(crate) run_best_recorded: bool,
}

/// The best point one run of the current set has found: its J (infinite before the run's
/// first generation) and its parameter vector. The vector is None only for a run resumed
/// from a checkpoint that did not keep it, until the run finds a better point.
#[derive(Debug, Clone, PartialEq)]
pub struct RunBest {
    pub f: f64,
    pub x: Option<Vec<f64>>,
}

impl RunBest {
    fn none() -> RunBest {
        RunBest { f: f64::INFINITY, x: None }
    }
}

fn mix(a: u64, b: u64) -> u64 {
    crate::optim::cmaes::splitmix_finalise(a ^ b.wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// Protocol defaults when neither the command line nor the scenario sets them: a short
/// version of Ong et al.'s (10 runs, 1500 generations per set, sets until the best improves
/// by less than 5 %), sized for a workstation; scenarios for the study set their own.
pub const DEFAULT_RUNS: usize = 4;
pub const DEFAULT_MAX_GENERATIONS: usize = 200;
pub const DEFAULT_MAX_SETS: usize = 3;
pub const DEFAULT_MIN_IMPROVEMENT: f64 = 0.05;
pub const DEFAULT_SEED: u64 = 1;
/// A run whose largest step size falls below this has converged (its set ends early).
const CONVERGED_STD: f64 = 1e-12;

/// Whether runs use active CMA unless a scenario says otherwise (measured: docs/optimization.md).
pub const DEFAULT_ACTIVE_CMA: bool = false;

/// Width of later sets unless a scenario says otherwise (measured: docs/optimization.md).
pub const DEFAULT_RESTART_STD: RestartStd = RestartStd::Previous;

/// The runs of one set, all starting from `mean` with per-parameter width `std`.
fn new_set(sc: &Scenario, st: &Settings, set: usize, mean: &[f64], std: &[f64]) -> Vec<Cmaes> {
    let lower: Vec<f64> = sc.params.params.iter().map(|p| p.min).collect();
    let upper: Vec<f64> = sc.params.params.iter().map(|p| p.max).collect();
    let mean: Vec<f64> = mean.iter().enumerate().map(|(i, v)| v.clamp(lower[i], upper[i])).collect();
    (0..st.runs).map(|r| Cmaes::new(&mean, std, &lower, &upper, st.lambda, st.mu, mix(st.seed, (set * 1000 + r) as u64 + 1))
        .active(st.active_cma)).collect()
}

impl Progress {
    /// A new optimization from `seed`; its mean is also the first point evaluated.
    pub fn start(sc: &Scenario, st: &Settings, seed: &Seed) -> Progress {
        Progress {
            set: 1,
            runs: new_set(sc, st, 1, &seed.mean, &seed.std),
            previous_set_best: f64::INFINITY,
            best_x: seed.mean.clone(),
            best_f: f64::INFINITY,
            best_run: 0,
            evaluations: 0,
            finished: false,
            run_best: vec![RunBest::none(); st.runs],
            run_best_recorded: true,
        }
    }

    /// A first set of the given runs, nothing evaluated yet, the first run's mean as the
    /// best point (the fuzz target's example checkpoint, which has no scenario).
    pub(crate) fn of_runs(runs: Vec<Cmaes>) -> Progress {
        let best_x = runs.first().map(|r| r.mean.as_slice().to_vec()).unwrap_or_default();
        let n = runs.len();
        Progress { set: 1, runs, previous_set_best: f64::INFINITY, best_x, best_f: f64::INFINITY, best_run: 0, evaluations: 0,
            finished: false, run_best: vec![RunBest::none(); n], run_best_recorded: true }
    }

    /// The run that found the best solution (its mean and width go into best.par).
    pub fn best_cma(&self) -> &Cmaes {
        &self.runs[self.best_run.min(self.runs.len() - 1)]
    }

    pub fn generation(&self) -> u64 {
        self.runs.first().map(|r| r.generation).unwrap_or(0)
    }

    pub fn to_text(&self, names: &[String]) -> String {
        let mut s = String::new();
        s.push_str("gaitsim-checkpoint 1\n");
        s.push_str(&format!("parameters {}\n", names.join(" ")));
        s.push_str(&format!("set {}\nprevious_set_best {:?}\nbest_f {:?}\nbest_run {}\nevaluations {}\nfinished {}\n",
            self.set, self.previous_set_best, self.best_f, self.best_run, self.evaluations, self.finished));
        s.push_str(&format!("best_x {}\n", self.best_x.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(" ")));
        for (i, r) in self.runs.iter().enumerate() {
            s.push_str(&format!("=== run {i}\n"));
            s.push_str(&r.to_text());
            // the run's own best, after the CMA-ES state (a checkpoint without these lines
            // is of an earlier build; `from_text` reads both)
            if let Some(b) = self.run_best.get(i) {
                s.push_str(&format!("run_best_f {:?}\n", b.f));
                if let Some(x) = &b.x {
                    s.push_str(&format!("run_best_x {}\n", x.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(" ")));
                }
            }
        }
        s
    }

    /// J of each run's best in the current set, from history.csv's rows of that set, for a
    /// checkpoint that did not keep them; the vector is known only for the run that found
    /// the overall best in this set (it is best_x).
    pub(crate) fn recover_run_bests(&mut self, history: &str) {
        if self.run_best_recorded {
            return;
        }
        for l in history.lines().skip(1) {
            if let Some((set, run, best)) = history_run_best(l)
                && set == self.set && run < self.run_best.len() && best < self.run_best[run].f {
                    self.run_best[run].f = best;
                }
        }
        if let Some(b) = self.run_best.get_mut(self.best_run)
            && b.f.to_bits() == self.best_f.to_bits() {
                b.x = Some(self.best_x.clone());
            }
        self.run_best_recorded = true;
    }

    /// The progress in a checkpoint's text (`file` names it in errors): refused, with the
    /// line and key, when it does not match `names` or holds a value no run can have, or
    /// (given the recorded `settings`) one no run with those settings can have.
    pub fn from_text(file: &str, text: &str, names: &[String], settings: Option<&Settings>) -> Result<Progress, InputError> {
        let mut parts = text.split("=== run ");
        let head_text = parts.next().unwrap_or("");
        let head = Fields::parse(file, head_text, 1);
        if !head_text.starts_with("gaitsim-checkpoint 1") {
            return Err(InputError::new(file, Some(1), "gaitsim-checkpoint", "not a gaitsim checkpoint"));
        }
        let stored: Vec<&str> = head.text("parameters")?.split_whitespace().collect();
        if stored != names {
            return Err(head.err("parameters", "the checkpoint's parameters differ from the scenario's"));
        }
        let set = head.int("set")? as usize;
        if set == 0 {
            return Err(head.err("set", "sets count from 1"));
        }
        let mut runs = Vec::new();
        let mut run_best: Vec<Option<RunBest>> = Vec::new();
        let mut line = 1 + head_text.lines().count() as u64;
        for p in parts {
            let body = p.split_once('\n').map(|(_, b)| b).unwrap_or("");
            let fields = Fields::parse(file, body, line + 1);
            let c = Cmaes::from_fields(&fields)?;
            if c.p.n != names.len() {
                return Err(fields.err("n", format!("the run has {} parameters, the scenario {}", c.p.n, names.len())));
            }
            if let Some(st) = settings {
                check_run(&fields, &c, st, runs.first().map(|r: &Cmaes| r.generation))?;
            }
            runs.push(c);
            run_best.push(read_run_best(&fields, names.len())?);
            line += 1 + body.lines().count() as u64;
        }
        if runs.is_empty() {
            return Err(InputError::new(file, Some(line), "=== run", "the checkpoint holds no run"));
        }
        if let Some(st) = settings {
            if runs.len() != st.runs {
                return Err(InputError::new(file, Some(line), "=== run", format!("the checkpoint holds {} runs, settings.yaml records {}", runs.len(), st.runs)));
            }
            if set > st.max_sets {
                return Err(head.err("set", format!("set {set} is past max_sets {} (settings.yaml)", st.max_sets)));
            }
        }
        let best_run = head.int("best_run")? as usize;
        if best_run >= runs.len() {
            return Err(head.err("best_run", format!("must be below the number of runs ({})", runs.len())));
        }
        Ok(Progress {
            set,
            runs,
            previous_set_best: head.num("previous_set_best")?,
            best_x: head.vec("best_x", names.len())?,
            best_f: head.num("best_f")?,
            best_run,
            evaluations: head.int("evaluations")?,
            finished: head.text("finished")? == "true",
            run_best_recorded: run_best.iter().all(Option::is_some),
            run_best: run_best.into_iter().map(|b| b.unwrap_or_else(RunBest::none)).collect(),
        })
    }
}

/// A checkpoint run section's own best (`run_best_f`, `run_best_x`); None when the section
/// has neither (a checkpoint of a build that did not keep them).
fn read_run_best(f: &Fields, n: usize) -> Result<Option<RunBest>, InputError> {
    if !f.has("run_best_f") {
        if f.has("run_best_x") {
            return Err(f.err("run_best_x", "given without run_best_f"));
        }
        return Ok(None);
    }
    let best = f.num("run_best_f")?;
    let x = if f.has("run_best_x") { Some(f.vec("run_best_x", n)?) } else { None };
    if x.is_some() && !best.is_finite() {
        return Err(f.err("run_best_f", "a run with a best point has a finite J"));
    }
    Ok(Some(RunBest { f: best, x }))
}

/// A checkpoint's run against the settings the optimization recorded: the same lambda, mu
/// and active CMA, a generation within max_generations and equal to the first run's.
fn check_run(f: &Fields, c: &Cmaes, st: &Settings, first_generation: Option<u64>) -> Result<(), InputError> {
    let want = crate::optim::cmaes::CmaParams::new(c.p.n, st.lambda, st.mu).with_active(st.active_cma);
    for (key, has, wants) in [("lambda", c.p.lambda, want.lambda), ("mu", c.p.mu, want.mu)] {
        if has != wants {
            return Err(f.err(key, format!("{key} {has}, but settings.yaml records settings that give {wants}")));
        }
    }
    if c.p.negative_weights.is_empty() != want.negative_weights.is_empty() {
        return Err(f.err("active", format!("active CMA {}, settings.yaml records {}", !c.p.negative_weights.is_empty(), st.active_cma)));
    }
    if c.generation > st.max_generations as u64 {
        return Err(f.err("generation", format!("generation {} is past max_generations {} (settings.yaml)", c.generation, st.max_generations)));
    }
    if let Some(g) = first_generation.filter(|g| *g != c.generation) {
        return Err(f.err("generation", format!("generation {}, the first run's is {g}; a set's runs advance together", c.generation)));
    }
    Ok(())
}

/// history.csv's header: the protocol's columns, then every term of J (`objective::KEYS`).
pub fn history_header() -> String {
    format!("set,run,generation,evaluations,best,median,sigma,best_duration_s,best_speed_m_s,{}", KEYS.join(","))
}

/// Where a history row belongs: set, run, generation, evaluations so far.
struct RowKey(usize, usize, u64, u64);

/// One history.csv row: the generation's best and median J, the run's sigma, and the
/// generation's best rollout.
fn history_row(RowKey(set, run, generation, evals): RowKey, [best, median, sigma]: [f64; 3], s: Option<&RolloutSummary>) -> String {
    let values = s.map(|s| s.terms.values).unwrap_or_default();
    let (d, v) = s.map(|s| (s.duration, s.speed)).unwrap_or((0.0, 0.0));
    let mut row = format!("{set},{run},{generation},{evals},{best},{median},{sigma},{d},{v}");
    for value in values {
        row.push_str(&format!(",{value}"));
    }
    row.push('\n');
    row
}

/// (set, generation) of a history.csv row; None for a row that does not parse.
pub fn history_position(row: &str) -> Option<(usize, u64)> {
    let mut c = row.split(',');
    let set = c.next()?.parse().ok()?;
    let generation = c.nth(1)?.parse().ok()?;
    Some((set, generation))
}

/// (set, run, best J of the generation) of a history.csv row; None for a row that does not
/// parse or holds no finite J.
pub fn history_run_best(row: &str) -> Option<(usize, usize, f64)> {
    let mut c = row.split(',');
    let set = c.next()?.parse().ok()?;
    let run = c.next()?.parse().ok()?;
    let best: f64 = c.nth(2)?.parse().ok()?;
    best.is_finite().then_some((set, run, best))
}

/// Keep history rows up to the checkpoint's generation (rows of a generation that was
/// running when the process stopped are dropped; that generation is redone).
fn trim_history(text: &str, set: usize, generation: u64) -> String {
    let mut out = String::new();
    for (i, l) in text.lines().enumerate() {
        if i == 0 {
            out.push_str(l);
            out.push('\n');
            continue;
        }
        let (s, g) = history_position(l).unwrap_or((usize::MAX, u64::MAX));
        if s < set || (s == set && g <= generation) {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

pub struct Outcome {
    pub progress: Progress,
    pub best: Option<RolloutSummary>,
    pub wall: f64,
    pub rollouts: u64,
}

/// What the protocol reports after every generation (the library prints nothing; callers
/// show a progress bar or a log line from this).
pub struct GenerationReport<'a> {
    pub set: usize,
    pub generation: usize,
    /// Generations done over all sets, and the most there can be.
    pub position: u64,
    pub length: u64,
    pub best_f: f64,
    /// The best rollout found in this call (None right after a resume).
    pub best: Option<&'a RolloutSummary>,
    pub(crate) rollouts_per_s: f64,
}

impl GenerationReport<'_> {
    /// One line: set, generation, best J and its terms, how far and fast the best walks.
    pub fn line(&self, obj: &Objective) -> String {
        match self.best {
            Some(b) => {
                let terms: Vec<String> = obj.reported().map(|(i, t)| format!("{} {:.*}", t.label(), t.digits(), b.terms.values[i])).collect();
                format!("set {} generation {}: best J {:.3} ({}; walks {:.1} s at {:.2} m/s) {:.1} rollouts/s",
                    self.set, self.generation, self.best_f, terms.join(", "), b.duration, b.speed, self.rollouts_per_s)
            }
            None => format!("set {} generation {}: best J {:.3}", self.set, self.generation, self.best_f),
        }
    }
}

/// What one call of `optimize` keeps between generations.
struct Call {
    /// history.csv rows of the generation being run, appended to the file once it ends
    /// (the file is not held in memory: it grows with every generation).
    rows: String,
    best_summary: Option<RolloutSummary>,
    rollouts: u64,
}

/// Run (or continue) the protocol, writing into `dir`: checkpoint.txt, history.csv, best.par.
/// `on_generation` hears after every generation; `on_set_end(set, progress, best)` whenever
/// a set ends, with the number of the set that ended.
pub fn optimize(sc: &Scenario, st: &Settings, dir: &Path, mut progress: Progress, mut on_generation: impl FnMut(&GenerationReport),
    mut on_set_end: impl FnMut(usize, &Progress, &RolloutSummary) -> std::io::Result<()>) -> std::io::Result<Outcome> {
    let names: Vec<String> = sc.params.names();
    let history = match std::fs::read_to_string(dir.join("history.csv")) {
        Ok(t) => trim_history(&t, progress.set, progress.generation()),
        Err(_) => format!("{}\n", history_header()),
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(st.threads.max(1)).build()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    let t0 = Instant::now();
    progress.recover_run_bests(&history);
    // history.csv as of the checkpoint (a stop between writes may have left rows past it),
    // then appended to generation by generation
    write_atomic(&dir.join("history.csv"), history.as_bytes())?;
    drop(history);
    let mut call = Call { rows: String::new(), best_summary: None, rollouts: 0 };
    if progress.evaluations > 0 {
        // resumed: best.par may be behind or ahead of the checkpoint too
        write_results(sc, dir, &progress, &mut call.rows)?;
    }
    if !progress.best_f.is_finite() && !progress.finished {
        // The starting point itself competes: CMA-ES samples around the mean but never
        // evaluates it, and a short optimization must not return worse than it started.
        let s0 = score(sc, &progress.best_x);
        progress.best_f = s0.cost;
        call.best_summary = s0.summary;
        progress.evaluations += 1;
        call.rollouts += 1;
    }
    let mut done_here = 0u64;
    while !progress.finished {
        // a stop (test hook, or a scheduler's signal) comes right after a checkpoint
        if st.stop_after.is_some_and(|n| done_here >= n) || crate::optim::stop::requested() {
            return Ok(Outcome { progress, best: None, wall: t0.elapsed().as_secs_f64(), rollouts: call.rollouts });
        }
        done_here += 1;
        let rate = run_generation(sc, &pool, &mut progress, &mut call);
        let generation = progress.generation() as usize;
        let set_done = generation >= st.max_generations || progress.runs.iter().all(|r| r.halted || r.max_std() < CONVERGED_STD);
        let ended_set = progress.set;
        if set_done {
            end_set(sc, st, &mut progress);
        }
        write_results(sc, dir, &progress, &mut call.rows)?;
        on_generation(&GenerationReport { set: progress.set, generation, position: ((progress.set - 1) * st.max_generations + generation) as u64,
            length: (st.max_generations * st.max_sets) as u64, best_f: progress.best_f, best: call.best_summary.as_ref(), rollouts_per_s: rate });
        if set_done {
            let s = call.best_summary.clone().unwrap_or_else(|| score(sc, &progress.best_x).summary.unwrap_or_default());
            on_set_end(ended_set, &progress, &s)?;
        }
        // last: a checkpoint never claims more than the files on disk hold
        write_atomic(&dir.join("checkpoint.txt"), progress.to_text(&names).as_bytes())?;
    }
    // the best rollout of this call is already known; rerun it only after a resume that found nothing better
    let best = call.best_summary.or_else(|| score(sc, &progress.best_x).summary);
    Ok(Outcome { progress, best, wall: t0.elapsed().as_secs_f64(), rollouts: call.rollouts })
}

/// One generation of every run, all rollouts in parallel: ask, score, keep the best, add
/// the history rows, tell. Returns the rollouts per second.
fn run_generation(sc: &Scenario, pool: &rayon::ThreadPool, progress: &mut Progress, call: &mut Call) -> f64 {
    let asks: Vec<Vec<crate::optim::cmaes::Candidate>> = progress.runs.iter().map(|r| r.ask()).collect();
    let flat: Vec<(usize, usize)> = asks.iter().enumerate().flat_map(|(r, a)| (0..a.len()).map(move |k| (r, k))).collect();
    let tg = Instant::now();
    let scores: Vec<Score> = crate::optim::parallel::map_each(pool, &flat, |&(r, k)| score(sc, &asks[r][k].x));
    let dt = tg.elapsed().as_secs_f64();
    call.rollouts += scores.len() as u64;
    progress.evaluations += scores.len() as u64;
    let mut i = 0;
    for (r, a) in asks.iter().enumerate() {
        let s = &scores[i..i + a.len()];
        i += a.len();
        if a.is_empty() {
            // a halted run (Cmaes::sound) sits out the rest of its set
            progress.runs[r].tell(a, &[]);
            continue;
        }
        let costs: Vec<f64> = s.iter().map(|x| x.cost).collect();
        let mut sorted = costs.clone();
        sorted.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
        let kbest = (0..costs.len()).min_by(|&a, &b| costs[a].partial_cmp(&costs[b]).unwrap_or(std::cmp::Ordering::Equal)).unwrap_or(0);
        if costs[kbest] < progress.best_f {
            progress.best_f = costs[kbest];
            progress.best_x = a[kbest].x.clone();
            progress.best_run = r;
            call.best_summary = s[kbest].summary.clone();
        }
        if costs[kbest] < progress.run_best[r].f {
            progress.run_best[r] = RunBest { f: costs[kbest], x: Some(a[kbest].x.clone()) };
        }
        let run = &mut progress.runs[r];
        let sigma = run.sigma;
        call.rows.push_str(&history_row(RowKey(progress.set, r, run.generation + 1, progress.evaluations), [costs[kbest], sorted[sorted.len() / 2], sigma],
            s[kbest].summary.as_ref()));
        run.tell(a, &costs);
    }
    scores.len() as f64 / dt.max(1e-9)
}

/// A set has ended: finish, or start the next set from the best so far.
fn end_set(sc: &Scenario, st: &Settings, progress: &mut Progress) {
    let set_best = progress.best_f;
    let improved = !progress.previous_set_best.is_finite() || set_best < progress.previous_set_best * (1.0 - st.min_improvement);
    if progress.set >= st.max_sets || !improved {
        progress.finished = true;
        return;
    }
    progress.previous_set_best = set_best;
    progress.set += 1;
    let std = match st.restart_std {
        RestartStd::Scenario => sc.params.stds(),
        RestartStd::Previous => progress.best_cma().stds(),
    };
    progress.runs = new_set(sc, st, progress.set, &progress.best_x, &std);
    progress.run_best = vec![RunBest::none(); st.runs];
}

/// history.csv's new `rows` (appended, then cleared) and best.par as of `progress` (the
/// checkpoint is written after them). A row cut short by a stop lies past the checkpoint,
/// and `trim_history` drops it on resume.
fn write_results(sc: &Scenario, dir: &Path, progress: &Progress, rows: &mut String) -> std::io::Result<()> {
    if !rows.is_empty() {
        crate::io::append(&dir.join("history.csv"), rows.as_bytes())?;
        rows.clear();
    }
    let r = progress.best_cma();
    write_atomic(&dir.join("best.par"), format_par(&sc.params, &progress.best_x, r.mean.as_slice(), &r.stds()).as_bytes())
}

/// Copy every input file of a scenario under `dir/inputs/`, keeping their relative layout,
/// so the copied scenario loads from there as it is.
pub fn copy_inputs(sc: &Scenario, dir: &Path) -> std::io::Result<PathBuf> {
    let abs: Vec<PathBuf> = sc.sources.iter().map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone())).collect();
    let norm: Vec<PathBuf> = abs.iter().map(|p| crate::io::normalize_path(p)).collect();
    let mut root = norm[0].parent().map(Path::to_path_buf).unwrap_or_default();
    for p in &norm[1..] {
        while !p.starts_with(&root) {
            if !root.pop() {
                break;
            }
        }
    }
    let inputs = dir.join("inputs");
    for p in &norm {
        let rel = p.strip_prefix(&root).unwrap_or(p);
        let dst = inputs.join(rel);
        let data = std::fs::read(p)?;
        write_atomic(&dst, &data)?;
    }
    Ok(inputs.join(norm[0].strip_prefix(&root).unwrap_or(&norm[0])))
}

pub fn terms_line(obj: &Objective, t: &Terms) -> String {
    let terms: Vec<String> = obj.reported().map(|(i, x)| format!("{} {:.5}", x.key(), t.values[i])).collect();
    format!("J {:.4} from {} (unweighted terms)", t.total, terms.join(", "))
}
