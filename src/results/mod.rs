//! The result folder: one recorded rollout (trajectory.csv, summary.yaml), an optimization
//! kept current on disk (best.par, set<N>.par, summary.yaml), and finding what a folder
//! holds again (`resolve_result`, for analyze and sweep summaries). `run.rs`: starting and
//! resuming an optimization's folder; `summary.rs`: summary.yaml.

pub mod convergence;
pub mod run;
pub mod spread;
pub(crate) mod summary;

pub use summary::Summary;

use crate::error::InputError;
use crate::io::par::{read_par, values_from_par};
use crate::io::write_atomic;
use crate::optim::protocol::{optimize, GenerationReport, Progress, Settings};
use crate::rollout::{self, RolloutSummary};
use crate::scenario::{self, Scenario};
use std::time::Instant;

/// One recorded rollout into `dir`: trajectory.csv (a row every `output_interval` s,
/// rounded to whole steps) and summary.yaml. Returns the summary and the wall time.
/// `digest` (of the inputs, for a cached evaluation) is recorded in the summary.
pub fn evaluate_into(sc: &Scenario, x: &[f64], dir: &std::path::Path, output_interval: f64, par: Option<&str>,
    digest: Option<String>) -> std::io::Result<(RolloutSummary, f64)> {
    let every = ((output_interval / sc.simulation.step).round() as u64).max(1);
    let t0 = Instant::now();
    let (s, table) = rollout::rollout_recorded(sc, x, every)?;
    let wall = t0.elapsed().as_secs_f64();
    write_atomic(&dir.join("trajectory.csv"), table.as_bytes())?;
    let summary = Summary { inputs_digest: digest, ..Summary::new(sc, &s, par) };
    write_atomic(&dir.join("summary.yaml"), summary.to_yaml().map_err(std::io::Error::other)?.as_bytes())?;
    Ok((s, wall))
}

/// Run the optimization protocol into `dir` and keep its files current: `set<N>.par`,
/// summary.yaml and the convergence figure whenever a set ends (before the checkpoint that
/// records it), and at the end `set<N>.par`, the figure and summary.yaml of the best
/// rollout again, now with each run's convergence and the run-to-run spread (runs + 1
/// rollouts, once); this also repairs a folder whose process stopped after its last
/// checkpoint but before these.
pub fn optimize_into(sc: &Scenario, st: &Settings, dir: &std::path::Path, progress: Progress,
    on_generation: impl FnMut(&GenerationReport)) -> std::io::Result<crate::optim::protocol::Outcome> {
    let title = format!("{}: best J so far by generation, a line per run", sc.name);
    let write_summary = |s: &RolloutSummary, convergence, spread| {
        let summary = Summary { convergence, spread, ..Summary::new(sc, s, Some("best.par")) };
        write_atomic(&dir.join("summary.yaml"), summary.to_yaml().map_err(std::io::Error::other)?.as_bytes())
    };
    let mut summary_is_final = false;
    let outcome = optimize(sc, st, dir, progress, on_generation, |set, p, s| {
        write_atomic(&dir.join(format!("set{set}.par")), std::fs::read(dir.join("best.par"))?.as_slice())?;
        // the last set's figure follows at the end, with the spread
        let convergence = if p.finished { Vec::new() } else { convergence::write_convergence(dir, &title)? };
        write_summary(s, convergence, None)?;
        summary_is_final = p.finished;
        Ok(())
    })?;
    if outcome.progress.finished {
        let set = outcome.progress.set;
        if !summary_is_final {
            write_atomic(&dir.join(format!("set{set}.par")), std::fs::read(dir.join("best.par"))?.as_slice())?;
        }
        let convergence = convergence::write_convergence(dir, &title)?;
        let spread = spread::spread(sc, &outcome.progress, st.threads)?;
        if let Some(b) = &outcome.best {
            write_summary(b, convergence, Some(spread))?;
        }
    }
    Ok(outcome)
}

/// UTC date-time `YYYYMMDD-HHMMSS` from the system clock (civil-from-days, H. Hinnant).
pub(crate) fn timestamp() -> String {
    let secs = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs()).unwrap_or(0) as i64;
    let (days, rem) = (secs.div_euclid(86400), secs.rem_euclid(86400));
    let z = days + 719468;
    let era = z.div_euclid(146097);
    let doe = z - era * 146097;
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!("{y:04}{m:02}{d:02}-{:02}{:02}{:02}", rem / 3600, rem % 3600 / 60, rem % 60)
}

/// Find the trajectory, the scenario (for the model) and the cost of transport of a result
/// folder. An optimize folder's best.par is evaluated into `cache` (an `evaluate/` folder
/// under the caller's output), reused only while best.par and the scenario are unchanged.
/// `say` hears whether the cached evaluation was used or made (the library prints nothing).
pub fn resolve_result(dir: &str, cache: &std::path::Path, say: &dyn Fn(String)) -> Result<(crate::analysis::Trajectory, Scenario, Option<f64>), Box<dyn std::error::Error>> {
    let d = std::path::Path::new(dir);
    let (eval_dir, sc) = if d.join("trajectory.csv").exists() && d.join("summary.yaml").exists() {
        let sp = d.join("summary.yaml");
        let sf = Summary::read(&sp)?.scenario_file;
        let cands = [std::path::PathBuf::from(&sf), d.join(&sf)];
        let p = cands.iter().find(|p| p.exists()).ok_or_else(|| InputError::new(&sp.display().to_string(), None,
            "scenario_file", format!("scenario {sf} not found")))?;
        (d.to_path_buf(), scenario::load(&p.display().to_string())?)
    } else if d.join("best.par").exists() {
        let par = d.join("best.par");
        let entries = read_par(&par.display().to_string())?;
        let sc = optimized_scenario(d, &entries)?;
        let digest = evaluation_digest(&par, &sc)?;
        let cached = Summary::read(&cache.join("summary.yaml")).ok().and_then(|s| s.inputs_digest);
        if cache.join("trajectory.csv").exists() && cached.as_deref() == Some(digest.as_str()) {
            say(format!("using the evaluation of the same best.par in {}", cache.display()));
        } else {
            let x = values_from_par("best.par", &entries, &sc.params)?.0;
            let p = std::path::absolute(&par).unwrap_or(par.clone());
            evaluate_into(&sc, &x, cache, EVALUATION_INTERVAL, Some(&p.display().to_string()), Some(digest))?;
            say(format!("evaluated {} into {}", par.display(), cache.display()));
        }
        (cache.to_path_buf(), sc)
    } else {
        return Err(InputError::new(dir, None, "RESULT", "neither an evaluate folder (trajectory.csv, summary.yaml) nor an optimize folder (best.par)").into());
    };
    let cot = Summary::read(&eval_dir.join("summary.yaml"))?.term("cost_of_transport");
    let tr = crate::analysis::Trajectory::read(&eval_dir.join("trajectory.csv").display().to_string())?;
    Ok((tr, sc, cot))
}

/// Trajectory rows of an evaluation for analysis: every 10 ms (gait events to 5 ms).
const EVALUATION_INTERVAL: f64 = 0.01;

/// The scenario an optimize folder ran: the one settings.yaml records, else the copy in
/// inputs/ whose free parameters match best.par.
fn optimized_scenario(d: &std::path::Path, entries: &[crate::io::par::ParEntry]) -> Result<Scenario, Box<dyn std::error::Error>> {
    if let Ok(text) = crate::io::read_text(&d.join(run::SETTINGS_FILE))
        && let Ok(rec) = serde_saphyr::from_str::<run::Recorded>(&text) {
            return Ok(scenario::load(&d.join(rec.scenario).display().to_string())?);
        }
    let mut found = None;
    let mut stack = vec![d.join("inputs")];
    while let Some(p) = stack.pop() {
        let Ok(rd) = std::fs::read_dir(&p) else { continue };
        let mut items: Vec<_> = rd.filter_map(|e| e.ok()).map(|e| e.path()).collect();
        items.sort();
        for q in items {
            if q.is_dir() {
                stack.push(q);
            } else if q.extension().is_some_and(|e| e == "yaml")
                && let Ok(sc) = scenario::load(&q.display().to_string())
                    && values_from_par("best.par", entries, &sc.params).is_ok_and(|(_, c)| c.exact()) {
                        found = Some(sc);
                    }
        }
    }
    Ok(found.ok_or_else(|| InputError::new(&d.display().to_string(), None, "inputs", "no scenario in inputs/ matches best.par"))?)
}

/// Which results this build's rollouts give: the digest of the recorded golden runs and
/// golden evaluation (tests/data/golden). A change that alters any result, or any column
/// or number format of trajectory.csv, must regenerate them, and the test
/// `golden::the_behaviour_mark_is_the_digest_of_the_recorded_runs` then fails until this is
/// updated; that retires every evaluation cached by an earlier build, which would
/// otherwise be reused for the same best.par and scenario.
pub const BEHAVIOUR: &str = "45758a1a72e1c266";

/// Digest of a parameter file, the scenario it is evaluated in and the build's `BEHAVIOUR`.
fn evaluation_digest(par: &std::path::Path, sc: &Scenario) -> std::io::Result<String> {
    let p = std::fs::read(par).map_err(|e| crate::io::with_path(e, par))?;
    Ok(keyed_by_behaviour(&format!("{}{}", crate::io::digest(&p), run::sources_digest(sc)?), BEHAVIOUR))
}

/// The cache key of the inputs' digest under a behaviour mark.
fn keyed_by_behaviour(inputs: &str, behaviour: &str) -> String {
    crate::io::digest(format!("{}{behaviour}", crate::io::digest(inputs.as_bytes())).as_bytes())
}

/// The digest `BEHAVIOUR` holds: each recorded run's file, its length first, in order.
pub fn behaviour_digest(files: &[Vec<u8>]) -> String {
    let mut data = Vec::new();
    for f in files {
        data.extend_from_slice(&(f.len() as u64).to_le_bytes());
        data.extend_from_slice(f);
    }
    crate::io::digest(&data)
}

/// The scenario and parameter vector of a result folder, for replaying it frame by frame
/// (`analysis::frames`): an optimize folder's best.par in the scenario it ran, or an
/// evaluate folder's summary.yaml (its scenario file and parameter file; none: the means).
pub(crate) fn load_result(dir: &str) -> Result<(Scenario, Vec<f64>), Box<dyn std::error::Error>> {
    let d = std::path::Path::new(dir);
    if d.join("best.par").exists() {
        let par = d.join("best.par");
        let entries = read_par(&par.display().to_string())?;
        let sc = optimized_scenario(d, &entries)?;
        let x = values_from_par(&par.display().to_string(), &entries, &sc.params)?.0;
        return Ok((sc, x));
    }
    let sp = d.join("summary.yaml");
    if !sp.exists() {
        return Err(InputError::new(dir, None, "RESULT", "neither an optimize folder (best.par) nor an evaluate folder (summary.yaml)").into());
    }
    let s = Summary::read(&sp)?;
    let find = |f: &str| [std::path::PathBuf::from(f), d.join(f)].into_iter().find(|p| p.exists());
    let scp = find(&s.scenario_file).ok_or_else(|| InputError::new(&sp.display().to_string(), None, "scenario_file",
        format!("scenario {} not found", s.scenario_file)))?;
    let sc = scenario::load(&scp.display().to_string())?;
    let x = match &s.parameters {
        None => sc.params.means(),
        Some(p) => {
            let pp = find(p).ok_or_else(|| InputError::new(&sp.display().to_string(), None, "parameters", format!("parameter file {p} not found")))?;
            let entries = read_par(&pp.display().to_string())?;
            values_from_par(&pp.display().to_string(), &entries, &sc.params)?.0
        }
    };
    Ok((sc, x))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An evaluation cached under another behaviour mark is not the same key, so a build
    /// whose results differ evaluates again instead of reusing it.
    #[test]
    fn the_cache_key_changes_with_the_behaviour_mark() {
        let inputs = "0123456789abcdeffedcba9876543210";
        assert_eq!(keyed_by_behaviour(inputs, BEHAVIOUR), keyed_by_behaviour(inputs, BEHAVIOUR));
        assert_ne!(keyed_by_behaviour(inputs, BEHAVIOUR), keyed_by_behaviour(inputs, "0000000000000000"));
        assert_ne!(keyed_by_behaviour(inputs, BEHAVIOUR), crate::io::digest(inputs.as_bytes()));
    }
}
