//! The reflex laws for one parameter vector, and their sum per muscle at each update.

use super::sensors::Lookup;
use super::{update_leg_states, ControllerParams, ControllerState, GaitController, GaitState, Law, Term, TermKind, Thresholds};
use crate::engine::State;
use crate::model::Model;
use crate::param::ParamRef;

impl Law<f64> {
    /// The law's output `u` held to its range as SCONE's xo::clamped holds it: below the
    /// lower bound it is the lower bound, else above the upper the upper. Free bounds sampled
    /// the wrong way round thus give a value instead of f64::clamp's panic; for ordered
    /// bounds the two agree bit for bit.
    #[inline]
    pub(super) fn output(&self, u: f64) -> f64 {
        if u < self.min_output {
            self.min_output
        } else if u > self.max_output {
            self.max_output
        } else {
            u
        }
    }
}

impl GaitController {
    /// Resolve every number for one parameter vector.
    pub fn params(&self, x: &[f64]) -> ControllerParams {
        let r = |p: &ParamRef| p.get(x);
        let laws: Vec<Law<f64>> = self.laws.iter().map(|l| Law {
            leg: l.leg, mask: l.mask, target: l.target, delay: r(&l.delay).max(0.0), constant: r(&l.constant),
            min_output: r(&l.min_output), max_output: r(&l.max_output),
            terms: l.terms.iter().map(|t| Term { channel: t.channel, gain: r(&t.gain), offset: r(&t.offset),
                allow_negative: t.allow_negative, kind: t.kind }).collect(),
        }).collect();
        let (active, start) = active_laws(&laws, self.muscles);
        ControllerParams {
            active,
            start,
            thresholds: self.legs.iter().map(|l| {
                let t = &l.thresholds;
                Thresholds { stance_load: r(&t.stance_load), swing_load: r(&t.swing_load), late_stance: r(&t.late_stance),
                    liftoff: r(&t.liftoff), landing: r(&t.landing) }
            }).collect(),
            laws,
        }
    }
}

/// Index of a pair of leg states in `ControllerParams::active` (None, before the first
/// update, counts as a sixth state).
fn state_pair(legs: [Option<GaitState>; 2]) -> usize {
    let code = |s: Option<GaitState>| s.map_or(5, |s| s as usize);
    code(legs[0]) * 6 + code(legs[1])
}

/// For every pair of leg states: the sums the muscles start from, and the active laws that
/// are not folded into them, in law order. A feed-forward law is folded when no feedback law
/// on its muscle comes before it, so each muscle's sum is formed in the same order as by
/// adding every active law in turn (bit for bit).
fn active_laws(laws: &[Law<f64>], muscles: usize) -> (Vec<Vec<u32>>, Vec<f64>) {
    let mut active = vec![Vec::new(); 36];
    let mut start = vec![0.0; 36 * muscles];
    let mut fed_back = vec![false; muscles];
    for (pair, list) in active.iter_mut().enumerate() {
        let states = [pair / 6, pair % 6];
        let base = &mut start[pair * muscles..(pair + 1) * muscles];
        fed_back.iter_mut().for_each(|f| *f = false);
        for (li, law) in laws.iter().enumerate() {
            let s = states[law.leg];
            if s < 5 && law.mask & (1 << s) != 0 {
                if law.terms.is_empty() && !fed_back[law.target] {
                    base[law.target] += law.output(law.constant);
                } else {
                    fed_back[law.target] = true;
                    list.push(li as u32);
                }
            }
        }
    }
    (active, start)
}

/// Advance the leg state machines and set `st.excitation` from the recorded samples.
pub(super) fn update_from_history(model: &Model, c: &GaitController, p: &ControllerParams, cs: &mut ControllerState, st: &mut State) {
    update_leg_states(model, c, p, cs, st);
    let (pair, n) = (state_pair(cs.leg_state), cs.sum.len());
    debug_assert_eq!(n, c.muscles, "the start sums are laid out per muscle of the model");
    cs.sum.copy_from_slice(&p.start[pair * n..(pair + 1) * n]);
    // Laws come in runs that share a delay (a muscle's laws, its leg's laws), so the
    // position in the histories is found once per run, not once per law.
    let mut found: Option<(f64, Lookup)> = None;
    for &li in &p.active[pair] {
        let law = &p.laws[li as usize];
        let u = if law.terms.is_empty() {
            law.constant // feed-forward: no history to look up
        } else {
            let at = match found {
                Some((delay, at)) if delay == law.delay => at,
                _ => {
                    let at = cs.lookup(law.delay / cs.sample_dt);
                    found = Some((law.delay, at));
                    at
                }
            };
            add_terms(cs, law, at)
        };
        cs.sum[law.target] += law.output(u);
    }
    for (i, s) in cs.sum.iter().enumerate() {
        // NaN sensors (a diverging rollout) become the minimum, never a NaN excitation.
        st.excitation[i] = if s.is_nan() { c.minimum_excitation } else { s.clamp(c.minimum_excitation, 1.0) };
    }
}

/// A law's constant plus its feedback terms, read at `at`, the law's delay in the histories.
fn add_terms(cs: &ControllerState, law: &Law<f64>, at: Lookup) -> f64 {
    let mut u = law.constant;
    for t in &law.terms {
        let x = cs.read(t.channel, at);
        u += match t.kind {
            TermKind::Muscle => {
                let d = x - t.offset;
                t.gain * if t.allow_negative { d } else { d.max(0.0) }
            }
            TermKind::Dof => {
                let v = t.gain * (t.offset - x);
                if t.allow_negative { v } else { v.max(0.0) }
            }
        };
    }
    u
}
