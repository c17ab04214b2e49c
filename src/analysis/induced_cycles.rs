//! Induced accelerations over the analysed gait cycles: frame results (`induced.rs`) pooled
//! over both legs' cycles with the sources named relative to the cycle's leg (a muscle of
//! the same side by its name without side, the other side's with `_contra`), normalised to
//! 101 points per cycle, and averaged over single-limb stance.

use super::frames::Replay;
use super::induced::{frame_induced, source_names, Constraint, FrameInduced, Targets, NT};
use super::{mean_sd, normalise, Cycle};
use crate::engine::State;
use crate::error::InputError;
use crate::model::Model;
use std::collections::HashMap;

/// Mean and SD over cycles of one curve (101 points).
pub(crate) type Curve = (Vec<f64>, Vec<f64>);

/// A source's curves and single-limb-stance averages, per target.
#[derive(Debug, Clone)]
pub struct SourceStats {
    /// The source's name relative to the cycle's leg: a muscle without its side (`_contra` for the
    /// other side's), or gravity, velocity, ligaments, other.
    pub label: String,
    pub(crate) curves: Vec<Curve>,
    /// (mean, SD) over cycles of the single-limb-stance average.
    pub single_limb: Vec<(f64, f64)>,
}

/// Induced accelerations over the analysed cycles of both legs, per source and target.
#[derive(Debug, Clone)]
pub struct InducedCycles {
    pub(crate) constraint: Constraint,
    pub(crate) threshold_n: f64,
    /// Cycles pooled over both legs.
    pub cycles: usize,
    pub(crate) single_limb_cycles: usize,
    /// Mean foot off (% cycle).
    pub(crate) foot_off: f64,
    /// Each source's contributions: the muscles, then gravity, velocity, ligaments, other.
    pub sources: Vec<SourceStats>,
    /// Muscles' contributions per newton of their force.
    pub(crate) per_newton: Vec<SourceStats>,
    /// The simulation's own values of the targets and the sum of the contributions.
    pub actual: SourceStats,
    /// The sum of every source's contribution.
    pub sum: SourceStats,
    /// Per target over the analysed frames: RMS of (sum - actual) and RMS of actual.
    pub check: Vec<(f64, f64)>,
}

/// Label of source `si` for the cycles of `leg` (0 right, 1 left).
fn label(names: &[String], nm: usize, si: usize, leg: usize) -> String {
    let name = &names[si];
    if si >= nm {
        return name.clone();
    }
    let own = if leg == 0 { "_r" } else { "_l" };
    let other = if leg == 0 { "_l" } else { "_r" };
    if let Some(base) = name.strip_suffix(own) {
        base.to_string()
    } else if let Some(base) = name.strip_suffix(other) {
        format!("{base}_contra")
    } else {
        name.clone()
    }
}

/// Source index per label per leg, labels in the right leg's order.
fn label_map(model: &Model) -> (Vec<String>, Vec<[usize; 2]>) {
    let names = source_names(model);
    let nm = model.muscles.len();
    let mut labels: Vec<String> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    let mut map: Vec<[usize; 2]> = Vec::new();
    for leg in 0..2 {
        for si in 0..names.len() {
            let l = label(&names, nm, si, leg);
            let li = *index.entry(l.clone()).or_insert_with(|| {
                labels.push(l);
                map.push([usize::MAX; 2]);
                labels.len() - 1
            });
            map[li][leg] = si;
        }
    }
    (labels, map)
}

/// Single-limb stance of a cycle: from the other foot's off to its next strike.
fn single_limb(c: &Cycle, other: &super::LegEvents) -> Option<(f64, f64)> {
    let off = other.offs.iter().copied().find(|&o| o > c.strike && o < c.off)?;
    let strike = other.strikes.iter().copied().find(|&s| s > off && s <= c.off)?;
    Some((off, strike))
}

/// Induced accelerations of every frame in the analysed cycles, pooled over cycles.
pub fn induced_cycles(model: &Model, replay: &Replay, constraint: Constraint, threshold_n: f64) -> Result<InducedCycles, InputError> {
    let tg = Targets::find(model)?;
    let t = replay.times();
    let cycles: Vec<(usize, Cycle)> = (0..2).flat_map(|leg| replay.events[leg].cycles.iter().map(move |c| (leg, *c))).collect();
    if cycles.is_empty() {
        return Err(InputError::new("result", None, "grf", "no full gait cycle to analyse (the gait is too short)"));
    }
    let (t0, t1) = cycles.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, (_, c)| (a.0.min(c.strike), a.1.max(c.next)));
    // a few frames beyond the cycles, so interpolation at their ends has both neighbours
    let margin = 3.0 * replay.step;
    let mut st = State::new(model);
    let mut frames: Vec<Option<FrameInduced>> = Vec::with_capacity(t.len());
    for f in &replay.frames {
        if f.time < t0 - margin || f.time > t1 + margin {
            frames.push(None);
            continue;
        }
        f.evaluate(model, &mut st);
        frames.push(frame_induced(model, &mut st, &tg, constraint, threshold_n));
    }
    let (labels, map) = label_map(model);
    let nm = model.muscles.len();
    let stats = |pick: &dyn Fn(&FrameInduced, usize, usize) -> f64, label: String| -> SourceStats {
        source_stats(&t, &frames, &cycles, replay, label, pick)
    };
    let sources = labels.iter().enumerate().map(|(li, l)| {
        let m = map[li];
        stats(&|fr: &FrameInduced, leg: usize, k: usize| if m[leg] == usize::MAX { 0.0 } else { fr.contribution[m[leg]][leg][k] }, l.clone())
    }).collect();
    let per_newton = labels.iter().enumerate().filter(|(li, _)| map[*li].iter().all(|&s| s < nm)).map(|(li, l)| {
        let m = map[li];
        stats(&|fr: &FrameInduced, leg: usize, k: usize| fr.per_newton[m[leg]][leg][k], l.clone())
    }).collect();
    let actual = stats(&|fr: &FrameInduced, leg: usize, k: usize| fr.actual[leg][k], "actual".into());
    let sum = stats(&|fr: &FrameInduced, leg: usize, k: usize| fr.sum[leg][k], "sum".into());
    let check = (0..NT).map(|k| {
        let (mut d2, mut a2, mut n) = (0.0f64, 0.0f64, 0.0f64);
        for fr in frames.iter().flatten() {
            for leg in 0..2 {
                d2 += (fr.sum[leg][k] - fr.actual[leg][k]).powi(2);
                a2 += fr.actual[leg][k].powi(2);
                n += 1.0;
            }
        }
        ((d2 / n.max(1.0)).sqrt(), (a2 / n.max(1.0)).sqrt())
    }).collect();
    let foot_off = cycles.iter().map(|(_, c)| 100.0 * (c.off - c.strike) / (c.next - c.strike)).sum::<f64>() / cycles.len() as f64;
    let single_limb_cycles = cycles.iter().filter(|(leg, c)| single_limb(c, &replay.events[1 - leg]).is_some()).count();
    Ok(InducedCycles { constraint, threshold_n, cycles: cycles.len(), single_limb_cycles, foot_off, sources, per_newton, actual, sum, check })
}

/// Curves (101 points per cycle) and single-limb-stance averages of one quantity.
fn source_stats(t: &[f64], frames: &[Option<FrameInduced>], cycles: &[(usize, Cycle)], replay: &Replay, label: String,
    pick: &dyn Fn(&FrameInduced, usize, usize) -> f64) -> SourceStats {
    let mut curves = Vec::with_capacity(NT);
    let mut single = Vec::with_capacity(NT);
    for k in 0..NT {
        let mut per_cycle = Vec::new();
        let mut sls = Vec::new();
        for leg in 0..2 {
            let y: Vec<f64> = frames.iter().map(|f| f.as_ref().map(|f| pick(f, leg, k)).unwrap_or(f64::NAN)).collect();
            for (l, c) in cycles {
                if *l != leg {
                    continue;
                }
                per_cycle.push(normalise(t, &y, c.strike, c.next, 101));
                if let Some((a, b)) = single_limb(c, &replay.events[1 - leg]) {
                    let v: Vec<f64> = t.iter().zip(&y).filter(|(ti, _)| **ti >= a && **ti <= b).map(|(_, v)| *v).collect();
                    if !v.is_empty() {
                        sls.push(v.iter().sum::<f64>() / v.len() as f64);
                    }
                }
            }
        }
        curves.push(mean_sd(&per_cycle));
        let m = sls.iter().sum::<f64>() / sls.len().max(1) as f64;
        let sd = (sls.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (sls.len().max(2) - 1) as f64).sqrt();
        single.push(if sls.is_empty() { (f64::NAN, f64::NAN) } else { (m, sd) });
    }
    SourceStats { label, curves, single_limb: single }
}
