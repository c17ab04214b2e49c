//! Convergence of an optimization, from history.csv alone (it holds every generation of
//! every run and set, and survives `--resume` on any machine): each run's best J so far by
//! generation, the generation at which each run came within 1 % of its final best, and the
//! figure `convergence.png` / `convergence.svg`.

use crate::error::InputError;
use crate::io::write_atomic;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// One run of one set: its best J so far after each of its generations.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSeries {
    /// The set, from 1 (history.csv's `set` column).
    pub set: usize,
    /// The run within the set, from 0 (history.csv's `run` column).
    pub run: usize,
    /// Generations of all earlier sets (where this set starts on the figure's x axis).
    pub start: u64,
    /// (generation within the set, best J so far); generations whose row holds no finite J
    /// are left out.
    pub points: Vec<(u64, f64)>,
}

/// What summary.yaml reports of one run's convergence.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunConvergence {
    /// The set, from 1.
    pub set: usize,
    /// The run within the set, from 0.
    pub run: usize,
    /// Its best J at its last generation.
    pub best: f64,
    /// Its last generation in history.csv (generations of the set it ran).
    pub generations: u64,
    /// The first generation whose best so far is within 1 % of `best`.
    pub within_1_percent_at: u64,
}

/// The series of every (set, run) in history.csv's text, in set then run order. A row that
/// does not parse is refused with its line (history.csv is the optimization's own file, so
/// a bad row means it was edited or damaged).
pub fn series_from_history(file: &str, text: &str) -> Result<Vec<RunSeries>, InputError> {
    let mut records = crate::optim::history::records(text);
    let header = records.next().map(|(_, r)| r).unwrap_or_default();
    if [0, 1, 2, 4].map(|k| header.get(k)) != [Some("set"), Some("run"), Some("generation"), Some("best")] {
        return Err(InputError::new(file, Some(1), "header", "not a history.csv (set,run,generation,evaluations,best,...)"));
    }
    let mut by_run: std::collections::BTreeMap<(usize, usize), Vec<(u64, f64)>> = Default::default();
    for (line, c) in records {
        let field = |k: usize, name: &str| c.get(k).ok_or_else(|| InputError::new(file, Some(line), name, "missing"));
        let int = |k: usize, name: &str| field(k, name)?.parse::<u64>().map_err(|e| InputError::new(file, Some(line), name, e.to_string()));
        let (set, run, generation) = (int(0, "set")? as usize, int(1, "run")? as usize, int(2, "generation")?);
        let best: f64 = field(4, "best")?.parse().map_err(|e: std::num::ParseFloatError| InputError::new(file, Some(line), "best", e.to_string()))?;
        by_run.entry((set, run)).or_default().push((generation, best));
    }
    // a set starts after the generations of the sets before it (a set can end early)
    let mut set_length: std::collections::BTreeMap<usize, u64> = Default::default();
    for ((set, _), rows) in &by_run {
        let last = rows.iter().map(|r| r.0).max().unwrap_or(0);
        let e = set_length.entry(*set).or_default();
        *e = (*e).max(last);
    }
    Ok(by_run.into_iter().map(|((set, run), rows)| {
        let start = set_length.range(..set).map(|(_, g)| g).sum();
        let mut best = f64::INFINITY;
        let points = rows.into_iter().filter(|r| r.1.is_finite()).map(|(g, f)| { best = best.min(f); (g, best) }).collect();
        RunSeries { set, run, start, points }
    }).collect())
}

/// Each run's final best and the first generation within 1 % of it (runs without a finite
/// J are left out).
pub fn convergence_of(series: &[RunSeries]) -> Vec<RunConvergence> {
    series.iter().filter_map(|s| {
        let &(generations, best) = s.points.last()?;
        let within = s.points.iter().find(|p| p.1 <= best + 0.01 * best.abs())?.0;
        Some(RunConvergence { set: s.set, run: s.run, best, generations, within_1_percent_at: within })
    }).collect()
}

/// convergence.png and convergence.svg of the history.csv in `dir`, written atomically;
/// returns the runs' convergence for summary.yaml.
pub(crate) fn write_convergence(dir: &Path, title: &str) -> std::io::Result<Vec<RunConvergence>> {
    let path = dir.join("history.csv");
    let text = crate::io::read_input(&path).map_err(|e| std::io::Error::other(e.to_string()))?;
    let series = series_from_history(&path.display().to_string(), &text).map_err(|e| std::io::Error::other(e.to_string()))?;
    let points: Vec<Vec<(f64, f64)>> = series.iter().map(|s| s.points.iter().map(|(g, f)| ((s.start + g) as f64, *f)).collect()).collect();
    let lines: Vec<crate::analysis::convergence_plot::ConvergenceLine> = series.iter().zip(&points)
        .map(|(s, p)| crate::analysis::convergence_plot::ConvergenceLine { run: s.run, points: p }).collect();
    let mut set_starts: Vec<(f64, usize)> = series.iter().filter(|s| s.set > 1).map(|s| (s.start as f64 + 0.5, s.set)).collect();
    set_starts.dedup();
    let (png, svg) = crate::analysis::convergence_plot::convergence_figure(title, &lines, &set_starts).map_err(std::io::Error::other)?;
    write_atomic(&dir.join("convergence.png"), &png)?;
    write_atomic(&dir.join("convergence.svg"), svg.as_bytes())?;
    Ok(convergence_of(&series))
}
