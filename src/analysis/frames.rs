//! A result replayed frame by frame, for the analyses that need the whole state rather than
//! trajectory.csv's columns (induced accelerations, static optimization): one compact frame
//! per integration step, re-evaluated on demand, and the gait cycles from its ground reaction.

use super::{events, LegEvents};
use crate::engine::{self, State};
use crate::model::{Model, VecN};
use crate::rollout::Rollout;
use crate::scenario::Scenario;

/// The state variables of one step, enough to evaluate every force again.
#[derive(Debug, Clone)]
pub struct Frame {
    /// Simulated time of the step (s).
    pub time: f64,
    pub(crate) q: VecN,
    pub(crate) u: VecN,
    pub(crate) activation: Vec<f64>,
    pub(crate) fiber_length: Vec<f64>,
    /// The controller's output at this step (the simulated EMG).
    pub(crate) excitation: Vec<f64>,
}

impl Frame {
    /// Load this frame into `st` and evaluate it with explicit accelerations (`engine::forward`):
    /// afterwards `st` holds the segment kinematics, muscle forces, moment arms, contact and
    /// ligament forces and u' of this instant.
    pub fn evaluate(&self, model: &Model, st: &mut State) {
        st.time = self.time;
        st.q = self.q;
        st.u = self.u;
        st.activation.copy_from_slice(&self.activation);
        st.fiber_length.copy_from_slice(&self.fiber_length);
        st.excitation.copy_from_slice(&self.excitation);
        st.diverged = false;
        engine::forward(model, st);
    }
}

/// A replayed rollout: every step's frame, the vertical ground reaction per side and the gait
/// events found in it (analysis::events, the same rules as `gaitsim analyze`).
pub struct Replay {
    /// Every integration step's state, in time order.
    pub frames: Vec<Frame>,
    /// The scenario's integration step (s) between frames.
    pub step: f64,
    pub(crate) events: [LegEvents; 2],
}

impl Replay {
    pub(crate) fn times(&self) -> Vec<f64> {
        self.frames.iter().map(|f| f.time).collect()
    }
}

/// Replay `x` in `sc` and keep every step. Events use a contact threshold of
/// `grf_threshold` body weights and skip the first `skip_steps` strikes, as `analyze` does.
pub fn replay(sc: &Scenario, x: &[f64], grf_threshold: f64, skip_steps: usize) -> Replay {
    let model: &Model = &sc.model;
    let mut r = Rollout::new(sc, x);
    let mut frames = Vec::new();
    let mut grf_y = [Vec::new(), Vec::new()];
    let mut keep = |st: &State, _: &crate::control::ControllerState| {
        frames.push(Frame { time: st.time, q: st.q, u: st.u, activation: st.activation.clone(), fiber_length: st.fiber_length.clone(),
            excitation: st.excitation.clone() });
        grf_y[0].push(st.grf[0].y);
        grf_y[1].push(st.grf[1].y);
    };
    while r.step_observed(&mut keep) {}
    let t: Vec<f64> = frames.iter().map(|f| f.time).collect();
    let bw = model.total_mass * model.gravity.norm();
    let events = events(&t, [&grf_y[0], &grf_y[1]], grf_threshold * bw, skip_steps);
    Replay { frames, step: sc.simulation.step, events }
}
