//! The scoring policy, in one place: J is the weighted sum of the terms; a rollout that
//! tells nothing about the gait (non-finite J, or a panic in `optim::protocol::score`)
//! scores `worst`; a diverged one no less than a fall at once. A fall itself is scored by
//! the speed term: the time left to the scenario's duration counts as a step with no credit
//! (speed.rs), and by SCONE's GaitMeasure the same way (measures.rs).

use super::{Objective, TERM_COUNT};

impl Objective {
    /// J of a rollout that tells nothing about the gait: ten times a fall at the start, so
    /// it ranks below every rollout that ran.
    pub(crate) fn worst(&self) -> f64 {
        self.speed().weight.max(1.0) * 10.0
    }

    /// The least J of a diverged rollout: a fall at once (the speed term at its maximum, 1).
    fn diverged_floor(&self) -> f64 {
        self.speed().weight
    }

    /// J from the terms' `values` (`Objective::terms` order), the weighted sum in that
    /// order.
    pub(crate) fn total(&self, values: &[f64; TERM_COUNT], diverged: bool) -> f64 {
        let sum = self.terms.iter().zip(values).map(|(t, v)| t.weight() * v).reduce(|a, b| a + b).unwrap_or(0.0);
        let total = if sum.is_finite() { sum } else { self.worst() };
        // a diverged state says nothing about effort: score it as a fall at once
        if diverged { total.max(self.diverged_floor()) } else { total }
    }
}
