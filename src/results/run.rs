//! An optimization's folder: started with its inputs, its starting distribution (init.par)
//! and its settings recorded (settings.yaml), so that `--resume` continues exactly the run
//! that was started, whatever flags or files have changed since.

use crate::error::InputError;
use crate::io::par::{InitMean, InitStd, Seed, SeedOptions};
use crate::io::write_atomic;
use crate::optim::protocol::{Progress, Settings};
use crate::scenario::{self, OptimizerSpec, Scenario};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

pub const SETTINGS_FILE: &str = "settings.yaml";
pub const CHECKPOINT_FILE: &str = "checkpoint.txt";
pub const INIT_FILE: &str = "init.par";

/// The settings an optimization started with, and the scenario copy it runs. Threads are
/// not recorded: results are the same at any thread count.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Recorded {
    pub gaitsim: String,
    /// The scenario copy the optimization runs, relative to the folder.
    pub scenario: String,
    /// Digest of the scenario's files when it started (`io::digest`).
    pub(crate) inputs_digest: String,
    pub settings: Settings,
}

impl Recorded {
    /// Refuse a setting given now (flag or sweep file) that differs from the recorded one.
    /// The error names the setting's flag (`--max-generations`).
    fn check_unchanged(&self, over: &OptimizerSpec, file: &Path) -> Result<(), InputError> {
        let (st, rec) = (&self.settings, file.display());
        let same = |key: &str, given: Option<String>, recorded: String| match given {
            Some(g) if g != recorded => Err(InputError::new("command line", None, format!("--{}", key.replace('_', "-")), format!("{g} differs from the {recorded} this optimization started with ({rec}); \
                a resumed optimization keeps its settings: drop the option, or start a new one with --out"))),
            _ => Ok(()),
        };
        let opt = |v: Option<usize>| v.map(|x| x.to_string()).unwrap_or_else(|| "default".into());
        let name = |v: &dyn std::fmt::Debug| format!("{v:?}").to_lowercase();
        same("runs", over.runs.map(|v| v.to_string()), st.runs.to_string())?;
        same("max_generations", over.max_generations.map(|v| v.to_string()), st.max_generations.to_string())?;
        same("max_sets", over.max_sets.map(|v| v.to_string()), st.max_sets.to_string())?;
        same("min_improvement", over.min_improvement.map(|v| v.to_string()), st.min_improvement.to_string())?;
        same("lambda", over.lambda.map(|v| v.to_string()), opt(st.lambda))?;
        same("mu", over.mu.map(|v| v.to_string()), opt(st.mu))?;
        same("seed", over.seed.map(|v| v.to_string()), st.seed.to_string())?;
        same("init_mean", over.init_mean.map(|v| name(&v)), name(&st.seeding.mean))?;
        same("init_std", over.init_std.map(|v| name(&v)), name(&st.seeding.std))
    }
}

/// Whether an optimization has run in `dir` (it has a checkpoint or a best.par).
pub fn has_run(dir: &Path) -> bool {
    dir.join(CHECKPOINT_FILE).exists() || dir.join("best.par").exists()
}

/// Files a folder holds before its first checkpoint: a folder with nothing else may be
/// started again (its start was interrupted).
fn unstarted_only(dir: &Path) -> bool {
    let Ok(rd) = std::fs::read_dir(dir) else { return true };
    rd.flatten().all(|e| {
        let n = e.file_name().to_string_lossy().to_string();
        n == "inputs" || n == SETTINGS_FILE || n == INIT_FILE || crate::io::is_temporary(&n)
    })
}

/// Start an optimization in `dir`: refused if `dir` holds anything but an interrupted
/// start. Writes inputs/ (the scenario's files, or the built-in ones), init.par (the
/// starting distribution) and, last, settings.yaml.
pub fn start(sc: &Scenario, st: &Settings, seed: &Seed, dir: &Path, embedded: bool) -> Result<Progress, Box<dyn std::error::Error>> {
    if dir.exists() && !unstarted_only(dir) {
        return Err(InputError::new("command line", None, "--out", format!(
            "{} exists and is not empty; pass --resume {} to continue it, or another --out", dir.display(), dir.display())).into());
    }
    if dir.exists() {
        // an interrupted start: nothing of value, only copies; begin again
        let _ = std::fs::remove_dir_all(dir.join("inputs"));
        crate::io::remove_temporaries(dir)?;
    }
    std::fs::create_dir_all(dir).map_err(|e| crate::io::with_path(e, dir))?;
    let copy = if embedded {
        for (k, v) in scenario::embedded_files() {
            write_atomic(&dir.join("inputs").join(k), v.as_bytes())?;
        }
        dir.join("inputs").join(scenario::EMBEDDED_SCENARIO)
    } else {
        crate::optim::protocol::copy_inputs(sc, dir)?
    };
    crate::io::par::write_par(&dir.join(INIT_FILE), &sc.params, &seed.mean, &seed.mean, &seed.std)?;
    let rel = copy.strip_prefix(dir).unwrap_or(&copy).display().to_string();
    let rec = Recorded { gaitsim: crate::VERSION.to_string(), scenario: rel, inputs_digest: sources_digest(sc)?, settings: st.clone() };
    write_atomic(&dir.join(SETTINGS_FILE), serde_saphyr::to_string(&rec)?.as_bytes())?;
    Ok(Progress::start(sc, st, seed))
}

/// Digest of every file a scenario was built from.
pub fn sources_digest(sc: &Scenario) -> std::io::Result<String> {
    let mut data = Vec::new();
    for p in &sc.sources {
        let bytes = match scenario::Embedded::get(p) {
            Some(t) if !p.exists() => t.as_bytes().to_vec(),
            _ => std::fs::read(p).map_err(|e| crate::io::with_path(e, p))?,
        };
        data.extend_from_slice(&(bytes.len() as u64).to_le_bytes());
        data.extend_from_slice(&bytes);
    }
    Ok(crate::io::digest(&data))
}

/// What `resume` continues: the recorded scenario and settings, and the progress.
pub struct Resumed {
    pub scenario: Scenario,
    pub settings: Settings,
    pub progress: Progress,
}

/// Continue the optimization in `dir` with the settings it started with. `given` (a
/// scenario named now) must have the same content as the recorded copy, and `over` (flags,
/// a sweep's settings) may not differ from the record. No checkpoint yet: start again from
/// the recorded init.par.
pub fn resume(dir: &Path, given: Option<&Scenario>, over: &OptimizerSpec, threads: usize, quiet: bool) -> Result<Resumed, InputError> {
    let sfile = dir.join(SETTINGS_FILE);
    let label = sfile.display().to_string();
    if !sfile.exists() && dir.is_dir() && unstarted_only(dir) {
        return Err(InputError::new(&dir.display().to_string(), None, "--resume", format!(
            "its start was interrupted before the settings were recorded: run the same `gaitsim optimize ... --out {}` again", dir.display())));
    }
    if !sfile.exists() {
        return Err(InputError::new(&dir.display().to_string(), None, "--resume", format!(
            "no {SETTINGS_FILE}: not an optimization folder, or one made by a gaitsim before 2026-12 (start it again with --out)")));
    }
    let text = crate::io::read_input(&sfile)?;
    let rec: Recorded = serde_saphyr::from_str(&text).map_err(|e| crate::error::yaml_error(&label, &text, &e))?;
    let copy = dir.join(&rec.scenario);
    let sc = scenario::load(&copy.display().to_string())?;
    if let Some(g) = given {
        let d = sources_digest(g).map_err(|e| InputError::new(&g.file.display().to_string(), None, "SCENARIO", e.to_string()))?;
        if d != rec.inputs_digest {
            return Err(InputError::new(&g.file.display().to_string(), None, "SCENARIO", format!(
                "differs from the scenario this optimization started with (copy in {}); resume without naming a scenario, or start a new optimization",
                copy.display())));
        }
    }
    rec.check_unchanged(over, &sfile)?;
    crate::io::remove_temporaries(dir).map_err(|e| InputError::new(&dir.display().to_string(), None, "--resume", e.to_string()))?;
    let settings = Settings { threads, quiet, stop_after: None, ..rec.settings.clone() };
    let ck = dir.join(CHECKPOINT_FILE);
    let progress = if ck.exists() {
        let ckl = ck.display().to_string();
        Progress::from_text(&ckl, &crate::io::read_input(&ck)?, &sc.params.names())?
    } else {
        let init = dir.join(INIT_FILE).display().to_string();
        let seed = crate::io::par::read_seed(&init, &sc.params, &SeedOptions { mean: InitMean::Mean, std: InitStd::File, std_factor: 1.0, std_offset: 0.0 })?.0;
        Progress::start(&sc, &settings, &seed)
    };
    Ok(Resumed { scenario: sc, settings, progress })
}

/// The result folder of a new optimization: `--out`, or results/<scenario>/<time>-s<seed>.
pub fn default_dir(sc: &Scenario, st: &Settings, out: &Option<PathBuf>) -> PathBuf {
    out.clone().unwrap_or_else(|| PathBuf::from("results").join(&sc.name).join(format!("{}-s{}", super::timestamp(), st.seed)))
}
