//! Each leg on its own: per-side gait measures over that leg's cycles, and how far the two
//! sides differ. A unilateral deficit shows here first; a symmetric gait shows a difference
//! within its own cycle-to-cycle spread.
//!
//! Asymmetry (docs/analysis.md, "Left and right"): for measures on a ratio scale (times,
//! lengths, moments, impulses: zero means none) the symmetry index of Robinson, Herzog &
//! Nigg 1987 (J Manipulative Physiol Ther 10:172-176), SI = 100 (R - L) / (0.5 (R + L)) %,
//! signed, right minus left. For angles, whose zero is the lab's convention (an offset
//! would change any ratio), the difference R - L in degrees.

use super::spread::Stats;
use super::{fraction_where, interp, Cycle, LegEvents};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Whether a ratio of two values of a measure means something.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Zero is none of it (a time, a length, a moment): the symmetry index applies.
    Ratio,
    /// Zero is a convention (an angle): the difference is reported instead.
    Interval,
}

/// How many per-side measures there are.
const N: usize = 9;

/// The per-side measures: key, unit, scale.
pub const SIDE_MEASURES: [(&str, &str, Scale); N] = [
    ("step_length", "m", Scale::Ratio),
    ("stance_time", "s", Scale::Ratio),
    ("swing_time", "s", Scale::Ratio),
    ("single_support_time", "s", Scale::Ratio),
    ("peak_ankle_plantarflexion_moment", "N m/kg", Scale::Ratio),
    ("push_off_impulse", "BW s", Scale::Ratio),
    ("ankle_dorsiflexion_at_contact", "deg", Scale::Interval),
    ("peak_knee_flexion_stance", "deg", Scale::Interval),
    ("peak_hip_flexion_stance", "deg", Scale::Interval),
];

/// One measure of both sides, over each side's cycles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SideMeasure {
    /// Name of the measure (`SIDE_MEASURES`).
    pub measure: String,
    /// Its unit (m, s, N m/kg, BW s or deg).
    pub unit: String,
    /// Over the right leg's cycles; None when no cycle gives a finite value.
    pub right: Option<Stats>,
    /// Over the left leg's cycles; None when no cycle gives a finite value.
    pub left: Option<Stats>,
    /// Right mean minus left mean.
    pub difference: Option<f64>,
    /// The cycle-to-cycle spread of that difference: the SD of a right cycle's value minus a
    /// left cycle's, sqrt(SD_R^2 + SD_L^2).
    pub difference_spread: Option<f64>,
    /// Robinson et al. 1987's index (%), for ratio-scale measures.
    pub symmetry_index: Option<f64>,
}

/// What the per-side measures are taken from: the trajectory's time, each side's signals
/// (`lab_signals`, lab conventions), vertical ground reaction (N) and heel position (m).
pub(crate) struct SideInputs<'a> {
    pub(crate) t: &'a [f64],
    pub(crate) signals: &'a HashMap<String, [Vec<f64>; 2]>,
    pub(crate) grf_y: [&'a [f64]; 2],
    pub(crate) threshold_n: f64,
    /// Heel x of each side at each sample (m).
    pub(crate) heel_x: [Vec<f64>; 2],
}

/// Every measure of SIDE_MEASURES for both sides, in that order.
pub(crate) fn side_measures(inp: &SideInputs, ev: &[LegEvents; 2]) -> Vec<SideMeasure> {
    let per_cycle: [Vec<[f64; N]>; 2] =
        [0, 1].map(|s| ev[s].cycles.iter().map(|c| cycle_measures(inp, s, c)).collect());
    SIDE_MEASURES.iter().enumerate().map(|(k, (key, unit, scale))| {
        let [r, l] = [0, 1].map(|s| Stats::of(&per_cycle[s].iter().map(|m| m[k]).collect::<Vec<f64>>()));
        let both = r.as_ref().zip(l.as_ref());
        let difference = both.map(|(r, l)| r.mean - l.mean);
        let difference_spread = both.and_then(|(r, l)| Some((r.sd?.powi(2) + l.sd?.powi(2)).sqrt()));
        let symmetry_index = match scale {
            Scale::Ratio => both.map(|(r, l)| robinson_index(r.mean, l.mean)).filter(|v| v.is_finite()),
            Scale::Interval => None,
        };
        SideMeasure { measure: key.to_string(), unit: unit.to_string(), right: r, left: l, difference, difference_spread, symmetry_index }
    }).collect()
}

/// Robinson, Herzog & Nigg 1987: 100 (R - L) / (0.5 (R + L)), in %.
pub(crate) fn robinson_index(right: f64, left: f64) -> f64 {
    100.0 * (right - left) / (0.5 * (right + left))
}

/// The samples within [a, b] of an increasing time column.
fn window(t: &[f64], a: f64, b: f64) -> std::ops::Range<usize> {
    t.partition_point(|x| *x < a)..t.partition_point(|x| *x <= b)
}

/// SIDE_MEASURES of side `s` in one of its cycles.
fn cycle_measures(inp: &SideInputs, s: usize, c: &Cycle) -> [f64; N] {
    let (t, o) = (inp.t, 1 - s);
    let sig = |name: &str| &inp.signals[name][s][..];
    let stance = window(t, c.strike, c.off);
    let max_in = |v: &[f64], w: std::ops::Range<usize>| v[w].iter().copied().fold(f64::NAN, f64::max);
    // step length: this heel ahead of the other at this foot's strike
    let step_length = interp(t, &inp.heel_x[s], c.strike) - interp(t, &inp.heel_x[o], c.strike);
    // single support: this foot loaded, the other unloaded (sampled as double support is)
    let single_support = (c.off - c.strike) * fraction_where(c.strike, c.off, |x| interp(t, inp.grf_y[o], x) <= inp.threshold_n);
    // push-off impulse: the propulsive (forward) part of this foot's horizontal reaction over its stance
    let gx = sig("grf_horizontal");
    let push: f64 = stance.clone().zip(stance.clone().skip(1)).map(|(i, j)| 0.5 * (gx[i].max(0.0) + gx[j].max(0.0)) * (t[j] - t[i])).sum();
    [
        step_length,
        c.off - c.strike,
        c.next - c.off,
        single_support,
        max_in(sig("ankle_plantarflexion_moment"), window(t, c.strike, c.next)),
        push,
        interp(t, sig("ankle_dorsiflexion"), c.strike),
        max_in(sig("knee_flexion"), stance.clone()),
        max_in(sig("hip_flexion"), stance),
    ]
}

/// The report's table: each side's mean and SD over its cycles, the difference and its
/// spread, and the symmetry index.
pub(crate) fn sides_html(sides: &[SideMeasure]) -> String {
    use super::output::f;
    let mut h = String::from("<h2>Left and right</h2><table><tr><th>measure</th><th>unit</th><th>right mean</th><th>right SD</th>\
        <th>left mean</th><th>left SD</th><th>right - left</th><th>spread of the difference</th><th>symmetry index (%)</th><th>cycles r/l</th></tr>\n");
    for m in sides {
        let g = |s: &Option<Stats>, k: &dyn Fn(&Stats) -> Option<f64>| f(s.as_ref().and_then(k).unwrap_or(f64::NAN), 3);
        let n = |s: &Option<Stats>| s.as_ref().map(|s| s.n).unwrap_or(0);
        h.push_str(&format!("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}/{}</td></tr>\n",
            m.measure.replace('_', " "), m.unit, g(&m.right, &|s| Some(s.mean)), g(&m.right, &|s| s.sd), g(&m.left, &|s| Some(s.mean)),
            g(&m.left, &|s| s.sd), f(m.difference.unwrap_or(f64::NAN), 3), f(m.difference_spread.unwrap_or(f64::NAN), 3),
            f(m.symmetry_index.unwrap_or(f64::NAN), 1), n(&m.right), n(&m.left)));
    }
    h.push_str("<p>Each side over its own cycles (foot strike to foot strike). Symmetry index: Robinson, Herzog &amp; Nigg 1987, \
        100 (R - L) / (0.5 (R + L)), for measures whose zero means none of it; angles get the difference only. A difference \
        within its spread is cycle-to-cycle scatter (docs/analysis.md).</p>\n");
    h
}

/// Table columns of the per-side measures (the sweep summary's): per measure the right and
/// left means, then the symmetry index, or for an angle the difference.
pub(crate) fn column_names() -> Vec<String> {
    SIDE_MEASURES.iter().flat_map(|(k, u, scale)| {
        let last = match scale { Scale::Ratio => format!("{k}_symmetry_index [%]"), Scale::Interval => format!("{k}_right_minus_left [{u}]") };
        [format!("{k}_right [{u}]"), format!("{k}_left [{u}]"), last]
    }).collect()
}

/// One gait's cells under `column_names` (empty where a side had no cycle).
pub(crate) fn cells(sides: &[SideMeasure]) -> Vec<String> {
    let cell = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_default();
    SIDE_MEASURES.iter().flat_map(|(k, _, scale)| {
        let m = sides.iter().find(|m| m.measure == *k);
        let mean = |s: Option<&Stats>| cell(s.map(|s| s.mean));
        let last = match scale { Scale::Ratio => m.and_then(|m| m.symmetry_index), Scale::Interval => m.and_then(|m| m.difference) };
        [mean(m.and_then(|m| m.right.as_ref())), mean(m.and_then(|m| m.left.as_ref())), cell(last)]
    }).collect()
}
