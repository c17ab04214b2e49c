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

pub(crate) const SETTINGS_FILE: &str = "settings.yaml";
pub(crate) const INIT_FILE: &str = "init.par";

/// The settings an optimization started with, and the scenario copy it runs. Threads are
/// not recorded: results are the same at any thread count.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Recorded {
    pub(crate) gaitsim: String,
    /// The scenario copy the optimization runs, relative to the folder.
    pub(crate) scenario: String,
    /// Digest of the scenario's files when it started (`io::digest`).
    pub(crate) inputs_digest: String,
    pub(crate) settings: Settings,
}

impl Recorded {
    /// Refuse a setting given now (flag or sweep file) that differs from the recorded one.
    /// The error names the setting's flag (`--max-generations`).
    fn check_unchanged(&self, over: &OptimizerSpec, file: &Path) -> Result<(), InputError> {
        match self.settings.changed(over) {
            Some((key, given, recorded)) => Err(InputError::new("command line", None, format!("--{}", key.replace('_', "-")), format!(
                "{given} differs from the {recorded} this optimization started with ({}); \
                a resumed optimization keeps its settings: drop the option, or start a new one with --out", file.display())).changed_since_start()),
            None => Ok(()),
        }
    }
}

/// The lock file of an optimization folder (see `FolderLock`).
pub(crate) const LOCK_FILE: &str = ".gaitsim-lock";

/// An advisory lock (flock) on an optimization folder, held by the one process that writes
/// it, from its start or resume to its end. A second process on the same folder (a sweep's
/// case run by hand beside its Slurm job, two resumes) is refused instead of interleaving
/// its checkpoints with the first one's. The operating system releases the lock when the
/// process ends, however it ends, so a kill leaves no stale lock; the empty file stays.
#[derive(Debug)]
pub(crate) struct FolderLock {
    _file: std::fs::File,
}

/// Take `dir`'s lock (the folder must exist); `flag` names the option that chose `dir`.
pub(crate) fn lock_folder(dir: &Path, flag: &str) -> Result<FolderLock, InputError> {
    let path = dir.join(LOCK_FILE);
    let fail = |msg: String| InputError::new(&dir.display().to_string(), None, flag, msg);
    let file = std::fs::OpenOptions::new().create(true).truncate(false).write(true).open(&path)
        .map_err(|e| fail(format!("cannot open its lock file {}: {e}", path.display())))?;
    match file.try_lock() {
        Ok(()) => Ok(FolderLock { _file: file }),
        Err(std::fs::TryLockError::WouldBlock) => Err(fail(format!(
            "another gaitsim process is writing this optimization (it holds {}); wait for it to end or stop it, then resume",
            path.display()))),
        Err(std::fs::TryLockError::Error(e)) => Err(fail(format!("cannot lock {}: {e}", path.display()))),
    }
}

/// Files that say nothing about a folder's content: temporaries of killed writers, the lock.
fn incidental(name: &str) -> bool {
    name == LOCK_FILE || crate::io::is_temporary(name)
}

/// Written first when a folder is started and removed once settings.yaml is in place: a
/// folder with this marker and no settings.yaml is a start that was interrupted.
const STARTING_MARKER: &str = ".gaitsim-starting";

/// Whether `dir` exists and holds nothing but temporary files of killed writers.
fn only_temporaries(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|rd| rd.flatten().all(|e| incidental(&e.file_name().to_string_lossy())))
}

/// Whether `dir` is an interrupted start: the marker, no settings.yaml, and nothing but
/// what a start writes. Such a folder may be started again (its contents are copies).
fn unstarted_only(dir: &Path) -> bool {
    let Ok(rd) = std::fs::read_dir(dir) else { return false };
    let names: Vec<String> = rd.flatten().map(|e| e.file_name().to_string_lossy().to_string()).collect();
    names.iter().any(|n| n == STARTING_MARKER)
        && names.iter().all(|n| n == STARTING_MARKER || n == "inputs" || n == INIT_FILE || incidental(n))
}

/// Start an optimization in `dir`: refused if `dir` holds anything but an interrupted
/// start. Writes inputs/ (the scenario's files, or the built-in ones), init.par (the
/// starting distribution) and, last, settings.yaml. The folder stays locked while the
/// returned lock lives.
pub(crate) fn start(sc: &Scenario, st: &Settings, seed: &Seed, dir: &Path, embedded: bool) -> Result<(Progress, FolderLock), Box<dyn std::error::Error>> {
    let refuse = || InputError::new("command line", None, "--out", format!(
        "{} exists and is not empty; pass --resume {} to continue it, or another --out", dir.display(), dir.display()));
    // holds more than an interrupted start (checked before taking the lock, so that a
    // refused start leaves no lock file in somebody else's folder, and again under it)
    let occupied = || !only_temporaries(dir) && !unstarted_only(dir);
    let cannot = |path: &Path, e: std::io::Error| InputError::new("command line", None, "--out", format!("cannot create the folder {}: {e}", path.display()));
    if let Some(file) = dir.ancestors().find(|a| a.exists() && !a.is_dir()) {
        let what = if file == dir { "is a file, not a result folder".to_string() } else { format!("lies below {}, a file", file.display()) };
        return Err(InputError::new("command line", None, "--out", format!("{} {what}", dir.display())).into());
    }
    if dir.exists() && occupied() {
        return Err(refuse().into());
    }
    if let Some(parent) = dir.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| cannot(parent, e))?;
    }
    match std::fs::create_dir(dir) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && dir.is_dir() => {}
        Err(e) => return Err(cannot(dir, e).into()),
    }
    let lock = lock_folder(dir, "--out")?;
    // another start may have filled the folder meanwhile
    if occupied() {
        return Err(refuse().into());
    }
    // a new folder, or an interrupted start (nothing of value, only its own copies): begin again
    std::fs::remove_dir_all(dir.join("inputs")).or_else(|e| if e.kind() == std::io::ErrorKind::NotFound { Ok(()) } else { Err(e) })?;
    crate::io::remove_temporaries(dir)?;
    write_atomic(&dir.join(STARTING_MARKER), b"")?;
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
    std::fs::remove_file(dir.join(STARTING_MARKER))?;
    Ok((Progress::start(sc, st, seed), lock))
}

/// Digest of every file a scenario was built from.
pub(crate) fn sources_digest(sc: &Scenario) -> std::io::Result<String> {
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
pub(crate) struct Resumed {
    pub(crate) scenario: Scenario,
    pub(crate) settings: Settings,
    pub(crate) progress: Progress,
    /// Held until the resumed optimization ends.
    pub(crate) lock: FolderLock,
}

/// Continue the optimization in `dir` with the settings it started with. `given` (a
/// scenario named now) must have the same content as the recorded copy, and `over` (flags,
/// a sweep's settings) may not differ from the record. No checkpoint yet: start again from
/// the recorded init.par.
pub(crate) fn resume(dir: &Path, given: Option<&Scenario>, over: &OptimizerSpec, threads: usize, quiet: bool) -> Result<Resumed, InputError> {
    let sfile = dir.join(SETTINGS_FILE);
    let label = sfile.display().to_string();
    if !sfile.exists() && (unstarted_only(dir) || only_temporaries(dir)) {
        return Err(InputError::new(&dir.display().to_string(), None, "--resume", format!(
            "its start was interrupted before the settings were recorded: run the same `gaitsim optimize ... --out {}` again", dir.display())));
    }
    if !sfile.exists() {
        return Err(InputError::new(&dir.display().to_string(), None, "--resume", format!(
            "no {SETTINGS_FILE}: not an optimization folder, or one made by a gaitsim before 2026-12 (start it again with --out)")));
    }
    let lock = lock_folder(dir, "--resume")?;
    let text = crate::io::read_input(&sfile)?;
    let rec: Recorded = serde_saphyr::from_str(&text).map_err(|e| crate::error::yaml_error(&label, &text, &e))?;
    let copy = dir.join(&rec.scenario);
    let sc = scenario::load(&copy.display().to_string())?;
    if let Some(g) = given {
        let d = sources_digest(g).map_err(|e| InputError::new(&g.file.display().to_string(), None, "SCENARIO", e.to_string()))?;
        if d != rec.inputs_digest {
            return Err(InputError::new(&g.file.display().to_string(), None, "SCENARIO", format!(
                "differs from the scenario this optimization started with (copy in {}); resume without naming a scenario, or start a new optimization",
                copy.display())).changed_since_start());
        }
    }
    rec.check_unchanged(over, &sfile)?;
    crate::io::remove_temporaries(dir).map_err(|e| InputError::new(&dir.display().to_string(), None, "--resume", e.to_string()))?;
    let _ = std::fs::remove_file(dir.join(STARTING_MARKER)); // a kill right after settings.yaml
    let settings = Settings { threads, quiet, stop_after: None, ..rec.settings.clone() };
    let progress = if let Some(p) = crate::optim::checkpoint::read(dir, &sc.params.names(), Some(&settings))? {
        p
    } else {
        let init = dir.join(INIT_FILE).display().to_string();
        let seed = crate::io::par::read_seed(&init, &sc.params, &SeedOptions { mean: InitMean::Mean, std: InitStd::File, std_factor: 1.0, std_offset: 0.0 })?.0;
        Progress::start(&sc, &settings, &seed)
    };
    Ok(Resumed { scenario: sc, settings, progress, lock })
}

/// The result folder of a new optimization: `--out`, or results/<scenario>/<time>-s<seed>.
pub fn default_dir(sc: &Scenario, st: &Settings, out: &Option<PathBuf>) -> PathBuf {
    out.clone().unwrap_or_else(|| PathBuf::from("results").join(&sc.name).join(format!("{}-s{}", super::timestamp(), st.seed)))
}
