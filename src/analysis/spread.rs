//! How certain a predicted gait is: the runs of an optimization's last set are independent
//! searches of one problem, so the spread of their best gaits over runs (mean, SD, range)
//! is the run-to-run scatter a predicted adaptation must stand out from. This file holds
//! the statistics, summary.yaml's `spread:` block and the report table; `results::spread`
//! runs the rollouts.

use super::Analysis;
use serde::{Deserialize, Serialize};

/// The gait measures whose spread is reported: (key in `Analysis::discrete` or
/// `Analysis::spatiotemporal`, unit).
pub const SPREAD_MEASURES: [(&str, &str); 6] = [("speed", "m/s"), ("stance", "% cycle"), ("step_length", "m"),
    ("peak_ankle_plantarflexion_moment", "N m/kg"), ("ankle_dorsiflexion_at_contact", "deg"), ("peak_knee_flexion_stance", "deg")];

/// Mean, SD and range of the finite values among `values` (a diverged run's NaN is
/// skipped, and counted out by `n`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    /// Values the statistics are of.
    pub n: usize,
    /// Mean of the finite values.
    pub mean: f64,
    /// Sample standard deviation (n - 1 in the denominator); None with fewer than 2 values.
    pub sd: Option<f64>,
    /// Smallest finite value.
    pub min: f64,
    /// Largest finite value.
    pub max: f64,
}

impl Stats {
    /// None when no value is finite.
    pub fn of(values: &[f64]) -> Option<Stats> {
        let v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        let n = v.len();
        let mean = v.iter().sum::<f64>() / n as f64;
        let sd = (n >= 2).then(|| (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt());
        let min = v.iter().copied().fold(f64::INFINITY, f64::min);
        let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Some(Stats { n, mean, sd, min, max })
    }
}

/// One measure over the runs, beside the best run's value (best.par's gait).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasureSpread {
    /// Key of the measure (`SPREAD_MEASURES`).
    pub measure: String,
    pub(crate) unit: String,
    /// The optimization's best (best.par); None when its gait could not be analysed.
    pub best: Option<f64>,
    /// Over the runs whose gait could be analysed; None when none could.
    pub runs: Option<Stats>,
}

/// The SPREAD_MEASURES of one analysed gait, in order (NaN where a curve was not defined).
pub fn measures_of(a: &Analysis) -> Vec<f64> {
    SPREAD_MEASURES.iter().map(|(key, _)| {
        a.discrete.iter().chain(&a.spatiotemporal).find(|m| m.0 == *key).map(|m| m.1).unwrap_or(f64::NAN)
    }).collect()
}

/// Each measure's spread: `runs[k]` is run k's measures (None: not analysable), `best` the
/// best run's.
pub fn measure_spread(best: Option<&[f64]>, runs: &[Option<Vec<f64>>]) -> Vec<MeasureSpread> {
    SPREAD_MEASURES.iter().enumerate().map(|(i, (key, unit))| {
        let values: Vec<f64> = runs.iter().flatten().map(|m| m[i]).collect();
        MeasureSpread { measure: key.to_string(), unit: unit.to_string(), best: best.map(|b| b[i]).filter(|v| v.is_finite()),
            runs: Stats::of(&values) }
    }).collect()
}

/// summary.yaml's `spread:` block.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    /// The set whose runs these are (the last).
    pub set: usize,
    /// Runs in the set.
    pub runs: usize,
    /// Runs whose best gait gave every measure a cycle to be taken from.
    pub analysed: usize,
    /// J of the runs' bests (from the optimization; every run with a best point).
    #[serde(rename = "J")]
    pub j: Option<Stats>,
    /// Each `SPREAD_MEASURES` entry's spread, in order.
    pub measures: Vec<MeasureSpread>,
    /// Runs left out of the measures, and why (no best point kept, fell, no full cycle).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub left_out: Vec<String>,
}

/// The report's table of a spread: each measure's best value, mean, SD, range and count.
pub(crate) fn spread_html(sp: &Spread) -> String {
    let (set, analysed, runs, measures) = (sp.set, sp.analysed, sp.runs, &sp.measures);
    use super::output::f;
    let mut h = format!("<h2>Run-to-run spread (set {set}: {analysed} of {runs} runs' best gaits analysed)</h2>\
        <table><tr><th>measure</th><th>unit</th><th>best run</th><th>mean</th><th>SD</th><th>min</th><th>max</th><th>runs</th></tr>\n");
    for m in measures {
        let s = m.runs.as_ref();
        let cell = |g: &dyn Fn(&Stats) -> f64| f(s.map(g).unwrap_or(f64::NAN), 3);
        h.push_str(&format!("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            m.measure.replace('_', " "), m.unit, f(m.best.unwrap_or(f64::NAN), 3), cell(&|s| s.mean),
            cell(&|s| s.sd.unwrap_or(f64::NAN)), cell(&|s| s.min), cell(&|s| s.max), s.map(|s| s.n).unwrap_or(0)));
    }
    h.push_str("</table>\n");
    for why in &sp.left_out {
        h.push_str(&format!("<p>Left out: {}</p>\n", super::output::esc(why)));
    }
    h.push_str("<p>The runs of the last set are independent searches from the same start; a difference between two \
        conditions smaller than this spread is within run-to-run scatter (docs/optimization.md).</p>\n");
    h
}
