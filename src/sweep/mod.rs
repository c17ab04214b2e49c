//! Sweeps: many optimizations in dependency order, each seeded from another case's result,
//! restartable (finished cases are skipped, interrupted ones resumed), with one summary
//! table and a Z-score figure at the end.

use crate::analysis::{self, Options};
use crate::error::{yaml_error, InputError};
use crate::io::par::{read_seed, Seed};
use crate::io::write_atomic;
use crate::optim::protocol::{settings_blame, Settings};
use crate::optim::stop::Stopped;
use crate::scenario::{self, rel, OptimizerSpec};
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

pub(crate) mod slurm;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SweepFile {
    pub(crate) name: Option<String>,
    /// Result folder of the sweep, relative to the sweep file; one sub-folder per case.
    pub(crate) out: Spanned<String>,
    /// Protocol settings for every case (override the scenarios' `optimizer:` blocks).
    pub(crate) optimize: Option<scenario::OptimizerBlock>,
    /// Cases optimized at the same time; a case gets threads / (cases running or ready)
    /// worker threads, all of them while it runs alone.
    pub(crate) parallel: Option<Spanned<usize>>,
    pub(crate) cases: Vec<CaseSpec>,
}

#[derive(Debug, Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct CaseSpec {
    pub(crate) name: Spanned<String>,
    /// Scenario file, relative to the sweep file.
    pub(crate) scenario: Spanned<String>,
    /// Initial guess: another case's best solution ...
    pub(crate) seed_from: Option<Spanned<String>>,
    /// ... or a .par file (relative to the sweep file); neither: the scenario's means.
    pub(crate) init: Option<Spanned<String>>,
}

pub(crate) struct Case {
    pub(crate) name: String,
    pub(crate) scenario: PathBuf,
    pub(crate) seed_from: Option<usize>,
    pub(crate) init: Option<PathBuf>,
}

/// A loaded sweep file: its result folder, shared protocol settings and cases in dependency order.
pub struct Sweep {
    pub(crate) name: String,
    pub(crate) file: PathBuf,
    pub(crate) out: PathBuf,
    /// The sweep's `optimize:` block, validated: settings that win over each case's `optimizer:`
    /// (empty when absent).
    pub optimize: OptimizerSpec,
    pub(crate) parallel: usize,
    /// In dependency order.
    pub(crate) cases: Vec<Case>,
}


/// Read and check the sweep file at `path`: unique case names, scenarios and `seed_from` cases
/// that exist, no cycle; paths resolved against the sweep file.
pub fn load(path: &str) -> Result<Sweep, InputError> {
    let file = PathBuf::from(path);
    let text = crate::io::read_input(&file)?;
    let sf: SweepFile = serde_saphyr::from_str(&text).map_err(|e| yaml_error(path, &text, &e))?;
    let mut index: HashMap<String, usize> = HashMap::new();
    for (i, c) in sf.cases.iter().enumerate() {
        scenario::check_name(path, Some(c.name.referenced.line()), &c.name.value).map_err(|mut e| { e.field = "cases.name".into(); e })?;
        if index.insert(c.name.value.clone(), i).is_some() {
            return Err(InputError::new(path, Some(c.name.referenced.line()), "cases.name", format!("case `{}` is listed twice", c.name.value)));
        }
        let sp = rel(&file, &c.scenario.value);
        if !sp.exists() {
            return Err(InputError::new(path, Some(c.scenario.referenced.line()), "cases.scenario", format!("{} not found", sp.display())));
        }
        if c.seed_from.is_some() && c.init.is_some() {
            return Err(InputError::new(path, Some(c.name.referenced.line()), "cases", "give seed_from or init, not both"));
        }
    }
    // topological order (Kahn), stable in file order
    let n = sf.cases.len();
    let dep: Vec<Option<usize>> = sf.cases.iter().map(|c| c.seed_from.as_ref().map(|s| {
        index.get(&s.value).copied().ok_or_else(|| InputError::new(path, Some(s.referenced.line()), "cases.seed_from", format!("no case named `{}`", s.value)))
    }).transpose()).collect::<Result<_, _>>()?;
    let mut placed = vec![false; n];
    let mut order = Vec::new();
    while order.len() < n {
        let before = order.len();
        for i in 0..n {
            if !placed[i] && dep[i].is_none_or(|d| placed[d]) {
                placed[i] = true;
                order.push(i);
            }
        }
        if order.len() == before {
            let i = (0..n).find(|i| !placed[*i]).unwrap_or(0);
            return Err(InputError::new(path, Some(sf.cases[i].name.referenced.line()), "cases.seed_from", "seeding forms a cycle"));
        }
    }
    let pos: HashMap<usize, usize> = order.iter().enumerate().map(|(k, i)| (*i, k)).collect();
    let cases = order.iter().map(|&i| {
        let c = &sf.cases[i];
        Case { name: c.name.value.clone(), scenario: rel(&file, &c.scenario.value), seed_from: dep[i].map(|d| pos[&d]),
            init: c.init.as_ref().map(|p| rel(&file, &p.value)) }
    }).collect();
    Ok(Sweep {
        name: sf.name.clone().unwrap_or_else(|| crate::io::plain_name(&file.file_stem().map(|s| s.to_string_lossy()).unwrap_or("sweep".into()))),
        out: crate::io::normalize_path(&rel(&file, &sf.out.value)),
        optimize: match sf.optimize {
            Some(o) => o.validate(path).map_err(|mut e| { e.field = e.field.replacen("optimizer.", "optimize.", 1); e })?,
            None => OptimizerSpec::default(),
        },
        parallel: match sf.parallel {
            None => 1,
            Some(p) if (1..=crate::scenario::MAX_RUNS).contains(&p.value) => p.value,
            Some(p) => return Err(InputError::new(path, Some(p.referenced.line()), "parallel", format!("must be within [1, {}]", crate::scenario::MAX_RUNS))),
        },
        file,
        cases,
    })
}

/// State of a case's result folder: done (its checkpoint says finished), interrupted
/// (started: it has recorded settings or a checkpoint) or todo.
pub(crate) fn status(dir: &Path) -> &'static str {
    use crate::optim::checkpoint;
    if checkpoint::finished(dir) {
        "done"
    } else if checkpoint::exists(dir) || dir.join(crate::results::run::SETTINGS_FILE).exists() {
        "interrupted"
    } else {
        "todo"
    }
}

pub(crate) fn plan(sw: &Sweep) -> Vec<String> {
    sw.cases.iter().map(|c| {
        let dir = sw.out.join(&c.name);
        let seed = match (&c.seed_from, &c.init) {
            (Some(d), _) => format!("seeded from {}", sw.cases[*d].name),
            (None, Some(p)) => format!("init {}", p.display()),
            _ => "scenario means".into(),
        };
        format!("{:<28} {:<12} {}  ({})", c.name, status(&dir), c.scenario.display(), seed)
    }).collect()
}

fn run_case(sw: &Sweep, k: usize, threads: usize, quiet: bool, say: &(dyn Fn(String) + Sync)) -> Result<(), String> {
    let c = &sw.cases[k];
    let dir = sw.out.join(&c.name);
    let sc = scenario::load(&c.scenario.display().to_string()).map_err(|e| e.to_string())?;
    // `_lock` keeps the case's folder to this process until its optimization ends
    let (sc, st, progress, _lock) = if status(&dir) == "interrupted" {
        let r = crate::results::run::resume(&dir, Some(&sc), &sw.optimize, threads, quiet)
            .map_err(|e| {
                // a changed scenario or optimize: block is a sweep edit; other refusals (a
                // folder another process holds, a damaged checkpoint) say what they are
                if e.changed_since_start { format!("{e} (the sweep's optimize: block or the case's scenario changed since the case started)") } else { e.to_string() }
            })?;
        (r.scenario, r.settings, r.progress, r.lock)
    } else {
        let st = Settings::resolve(&sw.optimize, &sc.optimizer, threads, quiet)
            .map_err(|e| if e.overridden { format!("{}: optimize.{}: {}", sw.file.display(), e.key, e.message) }
                else { settings_blame(&sc, &e).to_string() })?;
        let init = match (&c.seed_from, &c.init) {
            (Some(d), _) => Some(sw.out.join(&sw.cases[*d].name).join("best.par")),
            (None, Some(p)) => Some(p.clone()),
            _ => None,
        };
        let seed = match init {
            Some(p) => {
                let (seed, coverage) = read_seed(&p.display().to_string(), &sc.params, &st.seeding).map_err(|e| e.to_string())?;
                for line in coverage.describe(&p.display().to_string(), "mean and std") {
                    say(format!("[{}] {}: {line}", sw.name, c.name));
                }
                if let Some(w) = crate::io::par::narrow_seed_warning(&seed, &sc.params, &p.display().to_string()) {
                    say(format!("[{}] {}: {w}", sw.name, c.name));
                }
                seed
            }
            None => Seed::declared(&sc.params),
        };
        // init.par records the starting distribution (which case seeded this one, with what)
        let (progress, lock) = crate::results::run::start(&sc, &st, &seed, &dir, false).map_err(|e| e.to_string())?;
        (sc, st, progress, lock)
    };
    say(format!("[{}] {}: optimizing ({} runs x {} generations x {} sets, {} threads)", sw.name, c.name, st.runs, st.max_generations, st.max_sets, threads));
    let out = crate::results::optimize_into(&sc, &st, &dir, progress, |g| {
        // quiet: a line every 10 generations (as `optimize --quiet`); otherwise every generation
        if !quiet || g.generation.is_multiple_of(10) {
            say(format!("[{}] {}: {}", sw.name, c.name, g.line(&sc.objective)));
        }
    }).map_err(|e| e.to_string())?;
    if let Some(b) = &out.best {
        say(format!("[{}] {}: J {:.4}, {} {:.1} s at {:.3} m/s, {:.0} s wall", sw.name, c.name, out.progress.best_f,
            if b.fell { "fell after" } else { "walked" }, b.duration, b.speed, out.wall));
    }
    Ok(())
}

/// Run every case not yet done, in dependency order; `parallel` ready cases at a time.
/// A stop request (`optim::stop`) ends the running cases after their checkpoints and
/// starts no new one; the error is then `optim::stop::Stopped`. `say` hears every progress line
/// (the library prints nothing).
pub(crate) fn run(sw: &Sweep, threads: usize, quiet: bool, say: &(dyn Fn(String) + Sync)) -> Result<(), Box<dyn std::error::Error>> {
    let state: Vec<CaseState> = sw.cases.iter().map(|c| if status(&sw.out.join(&c.name)) == "done" { CaseState::Done } else { CaseState::Todo }).collect();
    for (c, st) in sw.cases.iter().zip(&state) {
        if *st == CaseState::Done {
            say(format!("[{}] {}: result exists, skipped", sw.name, c.name));
        }
    }
    let queue = Queue { state: std::sync::Mutex::new((state, None)), changed: std::sync::Condvar::new() };
    std::thread::scope(|s| {
        for _ in 0..sw.parallel {
            s.spawn(|| queue.work(sw, threads, quiet, say));
        }
    });
    let (state, error) = queue.state.into_inner().map_err(|_| "a sweep worker panicked")?;
    if let Some(e) = error {
        return Err(e.into());
    }
    if let Some(stopped) = stopped_cases(sw, &state, say) {
        return Err(Box::new(stopped));
    }
    if state.iter().any(|s| *s != CaseState::Done) {
        return Err("no case can start (a seed case failed?)".into());
    }
    Ok(())
}

/// The cases a stop request (SIGTERM, SIGUSR1, SIGINT) left checkpointed but unfinished, each
/// reported through `say`; the first is the command's error, so it exits with
/// `Stopped::EXIT_CODE`. Cases not yet started stay as they were.
fn stopped_cases(sw: &Sweep, state: &[CaseState], say: &dyn Fn(String)) -> Option<Stopped> {
    let mut first = None;
    for (c, _) in sw.cases.iter().zip(state).filter(|(_, s)| **s == CaseState::Stopped) {
        let stopped = stopped_case(sw, &c.name, say);
        first.get_or_insert(stopped);
    }
    first
}

/// A case a stop request left after its checkpoint, which holds all finished work: said
/// through `say` and returned as the command's error.
fn stopped_case(sw: &Sweep, name: &str, say: &dyn Fn(String)) -> Stopped {
    let (set, generation) = last_generation(&sw.out.join(name)).unwrap_or((1, 0));
    say(format!("[{}] {name}: stopped after the checkpoint of set {set} generation {generation}; the next run resumes it", sw.name));
    Stopped { what: format!("case {name}"), set, generation, resume: "run it again to resume it".into() }
}

/// Run one case alone (what a cluster job runs): skipped when its result exists, resumed
/// when it was interrupted, refused while its seed case has no result. Writes the same
/// folder as `run`.
pub(crate) fn run_one(sw: &Sweep, name: &str, threads: usize, quiet: bool, say: &(dyn Fn(String) + Sync)) -> Result<(), Box<dyn std::error::Error>> {
    let k = sw.cases.iter().position(|c| c.name == name).ok_or_else(|| InputError::new("command line", None, "--case",
        format!("`{name}` is not a case of {} ({})", sw.file.display(), sw.cases.iter().map(|c| c.name.as_str()).collect::<Vec<_>>().join(", "))))?;
    if status(&sw.out.join(name)) == "done" {
        say(format!("[{}] {name}: result exists, skipped", sw.name));
        return Ok(());
    }
    if let Some(d) = sw.cases[k].seed_from {
        let seed = &sw.cases[d].name;
        if status(&sw.out.join(seed)) != "done" {
            return Err(InputError::new("command line", None, "--case",
                format!("`{name}` is seeded from `{seed}`, which has no finished result in {} yet", sw.out.join(seed).display())).into());
        }
    }
    run_case(sw, k, threads, quiet, say).map_err(|e| format!("case {name}: {e}"))?;
    if status(&sw.out.join(name)) != "done" {
        // stopped by a signal between generations
        return Err(Box::new(stopped_case(sw, name, say)));
    }
    Ok(())
}

/// (set, generation) of the last row of a result folder's history.csv: how far the case got.
pub(crate) fn last_generation(dir: &Path) -> Option<(u64, u64)> {
    let text = std::fs::read_to_string(dir.join("history.csv")).ok()?;
    let (set, generation) = crate::optim::history::last_position(&text)?;
    Some((set as u64, generation))
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum CaseState {
    Todo,
    Running,
    Done,
    /// Stopped on request (a signal) after a checkpoint; the next run resumes it.
    Stopped,
}

/// The sweep's work queue: each worker takes the next case whose seed case is done, so a
/// finished case frees its worker at once (no worker waits for another's slower case).
struct Queue {
    /// Every case's state, and the first failure (which stops new cases from starting).
    state: std::sync::Mutex<(Vec<CaseState>, Option<String>)>,
    changed: std::sync::Condvar,
}

impl Queue {
    /// `threads` is the sweep's total: a case gets its share among the cases that can run
    /// now (all of them while it runs alone), since results do not depend on threads.
    fn work(&self, sw: &Sweep, threads: usize, quiet: bool, say: &(dyn Fn(String) + Sync)) {
        let Ok(mut g) = self.state.lock() else { return };
        loop {
            // after a failure, or once a stop is requested, no new case starts
            if g.1.is_some() || crate::optim::stop::requested() {
                return;
            }
            let ready = (0..sw.cases.len()).find(|&i| g.0[i] == CaseState::Todo
                && sw.cases[i].seed_from.is_none_or(|d| g.0[d] == CaseState::Done));
            match ready {
                Some(k) => {
                    g.0[k] = CaseState::Running;
                    let runnable = (0..sw.cases.len()).filter(|&i| g.0[i] == CaseState::Running || (g.0[i] == CaseState::Todo
                        && sw.cases[i].seed_from.is_none_or(|d| g.0[d] == CaseState::Done))).count();
                    let share = (threads / runnable.clamp(1, sw.parallel)).max(1);
                    drop(g);
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run_case(sw, k, share, quiet, say)))
                        .unwrap_or_else(|_| Err("case panicked".into()));
                    let Ok(mut g2) = self.state.lock() else { return };
                    match r {
                        // a case stopped by a signal returns after its checkpoint, unfinished
                        Ok(()) if status(&sw.out.join(&sw.cases[k].name)) != "done" => g2.0[k] = CaseState::Stopped,
                        Ok(()) => g2.0[k] = CaseState::Done,
                        Err(e) => {
                            g2.1.get_or_insert(format!("case {}: {e}", sw.cases[k].name));
                        }
                    }
                    self.changed.notify_all();
                    g = g2;
                }
                // a case that could seed the rest is still running: wait for it
                None if g.0.contains(&CaseState::Running) => match self.changed.wait(g) {
                    Ok(next) => g = next,
                    Err(_) => return,
                },
                None => return,
            }
        }
    }
}

/// sweep_summary.csv's spread columns: runs analysed, then per measure the best run's value
/// and the mean, SD, min and max over the last set's runs (summary.yaml's `spread:`).
fn spread_header() -> Vec<String> {
    let mut h = vec!["spread_runs_analysed".to_string()];
    for (k, u) in crate::analysis::spread::SPREAD_MEASURES {
        h.push(format!("{k}_best [{u}]"));
        h.extend(["mean", "sd", "min", "max"].map(|s| format!("{k}_runs_{s}")));
    }
    h
}

/// A case's cells under `spread_header` (empty for a result without a spread, as those of
/// builds before it, and for a statistic that is not defined, as the SD of one run).
fn spread_cells(sp: Option<&crate::analysis::spread::Spread>) -> Vec<String> {
    let n = 1 + 5 * crate::analysis::spread::SPREAD_MEASURES.len();
    let Some(sp) = sp else { return vec![String::new(); n] };
    let cell = |v: Option<f64>| v.filter(|v| v.is_finite()).map(|v| v.to_string()).unwrap_or_default();
    let mut cells = vec![sp.analysed.to_string()];
    for (k, _) in crate::analysis::spread::SPREAD_MEASURES {
        let m = sp.measures.iter().find(|m| m.measure == k);
        let s = m.and_then(|m| m.runs.as_ref());
        cells.push(cell(m.and_then(|m| m.best)));
        cells.extend([s.map(|s| s.mean), s.and_then(|s| s.sd), s.map(|s| s.min), s.map(|s| s.max)].map(cell));
    }
    cells
}

/// Analyse every finished case and write sweep_summary.csv and the Z-score figure.
/// Cases that cannot be analysed are reported through `say` and left out of the figure.
pub(crate) fn summarise(sw: &Sweep, say: &dyn Fn(String)) -> Result<usize, Box<dyn std::error::Error>> {
    let mut rows = Vec::new();
    let mut header: Vec<String> = vec!["case".into(), "scenario".into(), "status".into(), "J".into(), "walked_s".into(), "fell".into()];
    header.extend(spread_header());
    let mut zs: Vec<(String, Vec<(String, f64)>)> = Vec::new();
    let mut measure_names: Vec<String> = Vec::new();
    for c in &sw.cases {
        let dir = sw.out.join(&c.name);
        let st = status(&dir);
        if st != "done" {
            rows.push(vec![c.name.clone(), c.scenario.display().to_string(), st.to_string()]);
            continue;
        }
        let (tr, sc, cot) = crate::results::resolve_result(&dir.display().to_string(), &dir.join("analysis").join("evaluate"), say)?;
        let a = match analysis::analyse(&tr, &sc.model, &Options::default(), cot) {
            Ok(a) => Some(a),
            Err(e) => {
                say(format!("{}: {e}", c.name));
                None
            }
        };
        let summary = match crate::results::Summary::read(&dir.join("summary.yaml")) {
            Ok(s) => s,
            Err(e) => {
                say(format!("{}: {e}", c.name));
                crate::results::Summary::default()
            }
        };
        let mut row = vec![c.name.clone(), c.scenario.display().to_string(), st.to_string(), summary.objective.total.to_string(),
            summary.duration_s.to_string(), summary.fell.to_string()];
        row.extend(spread_cells(summary.spread.as_ref()));
        let mut a = a;
        if let Some(a) = &mut a {
            a.spread = summary.spread.clone();
        }
        if let Some(a) = &a {
            if let Err(e) = crate::analysis::output::write_all(&dir.join("analysis"), a, &sc.model, &tr) {
                say(format!("{}: analysis files not written: {e}", c.name));
            }
            if measure_names.is_empty() {
                for (k, _, u) in &a.discrete {
                    measure_names.push(k.clone());
                    header.push(format!("{k} [{u}]"));
                    header.push(format!("{k}_z"));
                }
                header.push("cost_of_transport [J/(kg m)]".into());
                header.extend(crate::analysis::asymmetry::column_names());
            }
            for (k, v, _) in &a.discrete {
                row.push(format!("{v}"));
                row.push(a.discrete_z.get(k).map(|z| format!("{}", z.2)).unwrap_or_default());
            }
            row.push(cot.map(|c| c.to_string()).unwrap_or_default());
            row.extend(crate::analysis::asymmetry::cells(&a.sides));
            zs.push((c.name.clone(), a.discrete.iter().map(|(k, _, _)| (k.clone(), a.discrete_z.get(k).map(|z| z.2).unwrap_or(f64::NAN))).collect()));
        }
        rows.push(row);
    }
    let csv = crate::io::csv_rows::table(&header, |t| {
        // a case not analysed (yet) has only the first columns: the rest are left empty
        for r in &rows {
            r.iter().map(String::as_str).chain(std::iter::repeat("")).take(header.len()).try_for_each(|c| t.text(c))?;
            t.end_row()?;
        }
        Ok(())
    })?;
    std::fs::create_dir_all(&sw.out)?;
    write_atomic(&sw.out.join("sweep_summary.csv"), csv.as_bytes())?;
    if !zs.is_empty() {
        crate::analysis::plot::z_figure(&sw.out, "sweep_z_scores", &format!("{}: Z-scores against Schwartz 2008 (Ong 2019 Fig. 5 measures)", sw.name),
            &measure_names, &zs)?;
    }
    Ok(zs.len())
}
