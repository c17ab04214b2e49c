//! The result folder: one recorded rollout (trajectory.csv, summary.yaml), an optimization
//! kept current on disk (best.par, set<N>.par, summary.yaml), and finding what a folder
//! holds again (`resolve_result`, for analyze and sweep summaries).

use crate::error::InputError;
use crate::io::par::{read_par, values_from_par};
use crate::io::write_atomic;
use crate::optim::protocol::{optimize, GenerationReport, Progress, Settings};
use crate::rollout::{self, RolloutSummary};
use crate::scenario::{self, Scenario};
use std::time::Instant;

/// One recorded rollout into `dir`: trajectory.csv (a row every `output_interval` s,
/// rounded to whole steps) and summary.yaml. Returns the summary and the wall time.
pub fn evaluate_into(sc: &Scenario, x: &[f64], dir: &std::path::Path, output_interval: f64, par: Option<&str>) -> std::io::Result<(RolloutSummary, f64)> {
    let every = ((output_interval / sc.simulation.step).round() as u64).max(1);
    let mut table = rollout::header(&sc.model);
    table.push('\n');
    let t0 = Instant::now();
    let s = rollout::rollout(sc, x, Some((&mut table, every)));
    let wall = t0.elapsed().as_secs_f64();
    write_atomic(&dir.join("trajectory.csv"), table.as_bytes())?;
    write_atomic(&dir.join("summary.yaml"), summary_yaml(sc, &s, par).as_bytes())?;
    Ok((s, wall))
}

/// Run the optimization protocol into `dir` and keep its files current: `set<N>.par` and
/// summary.yaml whenever a set ends, and summary.yaml of the best rollout at the end when no
/// set ended with the run finished (resuming an optimization that had already finished).
pub fn optimize_into(sc: &Scenario, st: &Settings, dir: &std::path::Path, progress: Progress,
    on_generation: impl FnMut(&GenerationReport)) -> std::io::Result<crate::optim::protocol::Outcome> {
    let mut summary_is_final = false;
    let outcome = optimize(sc, st, dir, progress, on_generation, |set, p, s| {
        write_atomic(&dir.join(format!("set{set}.par")), std::fs::read(dir.join("best.par"))?.as_slice())?;
        write_atomic(&dir.join("summary.yaml"), summary_yaml(sc, s, Some("best.par")).as_bytes())?;
        summary_is_final = p.finished;
        Ok(())
    })?;
    if let (false, Some(b)) = (summary_is_final, &outcome.best) {
        write_atomic(&dir.join("summary.yaml"), summary_yaml(sc, b, Some("best.par")).as_bytes())?;
    }
    Ok(outcome)
}

/// summary.yaml of a rollout.
pub fn summary_yaml(sc: &Scenario, s: &RolloutSummary, par: Option<&str>) -> String {
    let mut y = String::new();
    y.push_str(&format!("gaitsim: {}\n", crate::VERSION));
    y.push_str(&format!("scenario: {}\n", sc.name));
    y.push_str(&format!("scenario_file: {}\n", sc.file.display()));
    y.push_str(&format!("model: {}\n", sc.model.name));
    if let Some(p) = par {
        y.push_str(&format!("parameters: {p}\n"));
    }
    y.push_str(&format!("duration_s: {}\n", s.duration));
    y.push_str(&format!("fell: {}\n", s.fell));
    match s.fall_time {
        Some(t) => y.push_str(&format!("fall_time_s: {t}\n")),
        None => y.push_str("fall_time_s: null\n"),
    }
    y.push_str(&format!("diverged: {}\n", s.diverged));
    y.push_str(&format!("distance_m: {}\n", s.distance));
    y.push_str(&format!("speed_m_s: {}\n", s.speed));
    y.push_str(&format!("steps: {}\n", s.steps));
    y.push_str(&format!("initial_com_height_m: {}\n", s.initial_com_height));
    y.push_str(&format!("integration_step_s: {}\n", sc.simulation.step));
    y.push_str(&format!("integration_steps: {}\n", s.integration_steps));
    let t = &s.terms;
    let o = &sc.objective;
    y.push_str("objective:\n");
    y.push_str(&format!("  J: {}\n", t.total));
    for term in o.reported() {
        y.push_str(&format!("  {}: {{value: {}, weight: {}, unit: {}}}\n", term.key, (term.value)(t), (term.weight)(o), (term.unit)(o)));
    }
    y.push_str(&format!("  metabolic_energy_J: {}\n", t.metabolic_energy));
    let sp: Vec<String> = t.step_speeds.iter().map(|v| format!("{v:.4}")).collect();
    y.push_str(&format!("  step_speeds_m_s: [{}]\n", sp.join(", ")));
    y
}

/// UTC date-time `YYYYMMDD-HHMMSS` from the system clock (civil-from-days, H. Hinnant).
pub fn timestamp() -> String {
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

/// Value of `key: X` or `key: {value: X` in a summary.yaml (top level or nested).
pub fn summary_value(text: &str, key: &str) -> Option<String> {
    text.lines().find_map(|l| {
        let l = l.trim();
        let rest = l.strip_prefix(key)?.strip_prefix(':')?.trim();
        let rest = rest.strip_prefix("{value:").map(|r| r.split(',').next().unwrap_or("").trim()).unwrap_or(rest);
        Some(rest.trim_matches('"').to_string())
    })
}

/// Find the trajectory, the scenario (for the model) and the cost of transport of a result
/// folder; an optimize folder is evaluated first (into RESULT/evaluate/).
pub fn resolve_result(dir: &str) -> Result<(crate::analysis::Trajectory, Scenario, Option<f64>), Box<dyn std::error::Error>> {
    let d = std::path::Path::new(dir);
    let (eval_dir, sc) = if d.join("trajectory.csv").exists() && d.join("summary.yaml").exists() {
        let text = std::fs::read_to_string(d.join("summary.yaml"))?;
        let sf = summary_value(&text, "scenario_file").ok_or_else(|| InputError::new(&d.join("summary.yaml").display().to_string(), None,
            "scenario_file", "summary names no scenario"))?;
        let cands = [std::path::PathBuf::from(&sf), d.join(&sf)];
        let p = cands.iter().find(|p| p.exists()).ok_or_else(|| InputError::new(&d.join("summary.yaml").display().to_string(), None,
            "scenario_file", format!("scenario {sf} not found")))?;
        (d.to_path_buf(), scenario::load(&p.display().to_string())?)
    } else if d.join("best.par").exists() {
        // the scenario copy in inputs/ whose free parameters match best.par
        let entries = read_par(&d.join("best.par").display().to_string())?;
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
                        && values_from_par("best.par", &entries, &sc.params).is_ok() && sc.params.len() == entries.len() {
                            found = Some(sc);
                        }
            }
        }
        let sc = found.ok_or_else(|| InputError::new(&d.display().to_string(), None, "inputs", "no scenario in inputs/ matches best.par"))?;
        let ev = d.join("evaluate");
        if ev.join("trajectory.csv").exists() {
            eprintln!("using the existing evaluation in {}", ev.display());
        } else {
            let x = values_from_par("best.par", &entries, &sc.params)?.0;
            evaluate_into(&sc, &x, &ev, 0.01, Some("../best.par"))?;
            eprintln!("evaluated best.par into {}", ev.display());
        }
        (ev, sc)
    } else {
        return Err(InputError::new(dir, None, "RESULT", "neither an evaluate folder (trajectory.csv, summary.yaml) nor an optimize folder (best.par)").into());
    };
    let text = std::fs::read_to_string(eval_dir.join("summary.yaml"))?;
    let cot = summary_value(&text, "cost_of_transport").and_then(|v| v.parse().ok());
    let tr = crate::analysis::Trajectory::read(&eval_dir.join("trajectory.csv").display().to_string())?;
    Ok((tr, sc, cot))
}
