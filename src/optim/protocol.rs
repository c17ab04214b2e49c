//! The optimization protocol (Ong et al. 2019, after SCONE): a set of N CMA-ES runs from
//! the same initial guess, run in lockstep so each generation's N x lambda rollouts are
//! evaluated in parallel; when a set ends, its best solution seeds the next set; stop when
//! a set improves on the previous one by no more than `min_improvement`, or at `max_sets`.
//!
//! Everything needed to continue is checkpointed after every generation (atomically), so an
//! interrupted optimization resumes with at most the running generation lost.

use crate::io::par::{format_par, RestartStd, Seed};
use crate::error::InputError;
use crate::io::write_atomic;
use crate::objective::{Objective, Terms};
use crate::optim::history::{self, RowKey, Rows};
use crate::optim::cmaes::Cmaes;
use crate::rollout::{rollout, RolloutSummary};
use crate::scenario::Scenario;
use std::path::{Path, PathBuf};
use std::time::Instant;

pub use crate::scenario::{Settings, SettingsError};

/// A refusal of a setting from the scenario's `optimizer:` block, at the key's line.
pub(crate) fn settings_blame(sc: &Scenario, e: &SettingsError) -> InputError {
    let scenario_file = sc.file.display().to_string();
    let (file, line) = sc.optimizer.blame(e.key).unwrap_or((&scenario_file, None));
    InputError::new(file, line, format!("optimizer.{}", e.key), e.message.clone())
}

/// Result of one candidate rollout as the optimizer sees it.
#[derive(Debug, Clone)]
pub struct Score {
    /// J of the rollout (`Objective::worst` after a panic or a non-finite J).
    pub cost: f64,
    pub(crate) summary: Option<RolloutSummary>,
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
    /// The current set, from 1.
    pub set: usize,
    /// The set's CMA-ES runs (SCONE's parallel optimizations), in lockstep.
    pub runs: Vec<Cmaes>,
    pub(crate) previous_set_best: f64,
    /// Best parameter vector found over all sets (written to best.par).
    pub best_x: Vec<f64>,
    /// J of `best_x` (infinite before the first evaluation).
    pub best_f: f64,
    /// Index of the run that found best_x (for the .par mean and std columns).
    pub(crate) best_run: usize,
    /// Rollouts scored so far over all sets, the starting point included.
    pub evaluations: u64,
    /// The protocol has stopped: `max_sets` reached, or a set improved by no more than
    /// `min_improvement`.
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
    /// J of the run's best point.
    pub f: f64,
    /// The run's best parameter vector.
    pub x: Option<Vec<f64>>,
}

impl RunBest {
    pub(crate) fn none() -> RunBest {
        RunBest { f: f64::INFINITY, x: None }
    }
}

fn mix(a: u64, b: u64) -> u64 {
    crate::optim::cmaes::splitmix_finalise(a ^ b.wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// A run whose largest step size falls below this has converged (its set ends early).
const CONVERGED_STD: f64 = 1e-12;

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
    pub(crate) fn best_cma(&self) -> &Cmaes {
        &self.runs[self.best_run.min(self.runs.len() - 1)]
    }

    /// Generations done in the current set (the runs move in lockstep).
    pub fn generation(&self) -> u64 {
        self.runs.first().map(|r| r.generation).unwrap_or(0)
    }

    /// J of each run's best in the current set, from history.csv's rows of that set, for a
    /// checkpoint that did not keep them; the vector is known only for the run that found
    /// the overall best in this set (it is best_x).
    pub(crate) fn recover_run_bests(&mut self, history: &str) {
        if self.run_best_recorded {
            return;
        }
        for (set, run, best) in history::run_bests(history) {
            if set == self.set && run < self.run_best.len() && best < self.run_best[run].f {
                self.run_best[run].f = best;
            }
        }
        if let Some(b) = self.run_best.get_mut(self.best_run)
            && b.f.to_bits() == self.best_f.to_bits() {
                b.x = Some(self.best_x.clone());
            }
        self.run_best_recorded = true;
    }
}

/// What `optimize` returns: the protocol state at the end (or at a stop) and this call's best
/// rollout, wall time (s) and rollout count.
pub struct Outcome {
    /// Protocol state when the call returned; `finished` false after a stop.
    pub progress: Progress,
    pub(crate) best: Option<RolloutSummary>,
    pub(crate) wall: f64,
    pub(crate) rollouts: u64,
}

/// What the protocol reports after every generation (the library prints nothing; callers
/// show a progress bar or a log line from this).
pub struct GenerationReport<'a> {
    /// The current set, from 1.
    pub set: usize,
    /// Generation just done within the current set, from 1.
    pub generation: usize,
    /// Generations done over all sets, and the most there can be.
    pub position: u64,
    /// Most generations there can be: max_generations x max_sets.
    pub length: u64,
    /// Best J so far over all sets.
    pub best_f: f64,
    /// The best rollout found in this call (None right after a resume).
    pub(crate) best: Option<&'a RolloutSummary>,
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
    rows: Rows,
    best_summary: Option<RolloutSummary>,
    rollouts: u64,
}

/// Run (or continue) the protocol, writing into `dir`: checkpoint.yaml, history.csv, best.par.
/// `on_generation` hears after every generation; `on_set_end(set, progress, best)` whenever
/// a set ends, with the number of the set that ended.
pub fn optimize(sc: &Scenario, st: &Settings, dir: &Path, mut progress: Progress, mut on_generation: impl FnMut(&GenerationReport),
    mut on_set_end: impl FnMut(usize, &Progress, &RolloutSummary) -> std::io::Result<()>) -> std::io::Result<Outcome> {
    let names: Vec<String> = sc.params.names();
    let history = match std::fs::read_to_string(dir.join("history.csv")) {
        Ok(t) => history::trim(&t, progress.set, progress.generation()),
        Err(_) => format!("{}\n", history::header()),
    };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(st.threads.max(1)).build()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    let t0 = Instant::now();
    progress.recover_run_bests(&history);
    // history.csv as of the checkpoint (a stop between writes may have left rows past it),
    // then appended to generation by generation
    write_atomic(&dir.join("history.csv"), history.as_bytes())?;
    drop(history);
    let mut call = Call { rows: Rows::new(), best_summary: None, rollouts: 0 };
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
        crate::optim::checkpoint::write(dir, &progress, &names)?;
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
        call.rows.push(RowKey(progress.set, r, run.generation + 1, progress.evaluations), [costs[kbest], sorted[sorted.len() / 2], sigma],
            s[kbest].summary.as_ref());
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
/// and `history::trim` drops it on resume.
fn write_results(sc: &Scenario, dir: &Path, progress: &Progress, rows: &mut Rows) -> std::io::Result<()> {
    let new = rows.take();
    if !new.is_empty() {
        crate::io::append(&dir.join("history.csv"), &new)?;
    }
    let r = progress.best_cma();
    write_atomic(&dir.join("best.par"), format_par(&sc.params, &progress.best_x, r.mean.as_slice(), &r.stds()).as_bytes())
}

/// Copy every input file of a scenario under `dir/inputs/`, keeping their relative layout,
/// so the copied scenario loads from there as it is.
pub(crate) fn copy_inputs(sc: &Scenario, dir: &Path) -> std::io::Result<PathBuf> {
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

pub(crate) fn terms_line(obj: &Objective, t: &Terms) -> String {
    let terms: Vec<String> = obj.reported().map(|(i, x)| format!("{} {:.5}", x.key(), t.values[i])).collect();
    format!("J {:.4} from {} (unweighted terms)", t.total, terms.join(", "))
}
