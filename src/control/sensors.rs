//! Sensors and neural delays: each channel's samples in a ring buffer, read back delayed
//! with linear interpolation between samples.

use super::{Channel, GaitController, GaitState};
use crate::engine::State;
use crate::model::Model;

impl Channel {
    #[inline]
    pub(super) fn read(&self, model: &Model, st: &State) -> f64 {
        match *self {
            Channel::FiberLength(m) => st.fiber_length[m] * model.muscles[m].inv_optimal_fiber_length,
            Channel::FiberVelocity(m) => st.fiber[m].fiber_velocity * model.muscles[m].inv_optimal_fiber_length,
            Channel::Force(m) => st.fiber[m].tendon_force * model.muscles[m].inv_max_isometric_force,
            Channel::CoordinatePosition(c) => st.q[c],
            Channel::CoordinateVelocity(c) => st.u[c],
            Channel::LegLoad(leg) => st.grf[leg].norm() / (model.total_mass * model.gravity.norm()),
        }
    }
}

/// Per-rollout controller memory: sensor histories and leg states.
#[derive(Debug, Clone)]
pub struct ControllerState {
    /// Current state per leg; None until the first update.
    pub leg_state: [Option<GaitState>; 2],
    pub(crate) leg_load: [f64; 2],
    /// Foot centre of mass minus reference body centre of mass, x (m).
    pub(crate) sagittal_pos: [f64; 2],
    /// Number of entries into EarlyStance after the initial state (foot strikes) per leg.
    pub(crate) strikes: [u32; 2],
    pub(super) history: Vec<f64>,
    pub(super) capacity: usize,
    pub(super) samples: u64,
    /// Ring slot of the latest sample (`samples - 1` modulo `capacity`), kept so that no
    /// lookup needs an integer division.
    pub(super) latest_slot: usize,
    pub(super) sample_dt: f64,
    pub(super) sum: Vec<f64>,
    /// The next update reuses the latest sample instead of taking one (`reuse_latest_sample`).
    pub(super) reuse_latest: bool,
}

impl ControllerState {
    /// `sample_dt` is the control interval: sensors are sampled once per update.
    pub fn new(model: &Model, c: &GaitController, sample_dt: f64) -> ControllerState {
        let capacity = (c.max_delay / sample_dt).ceil() as usize + 2;
        ControllerState {
            leg_state: [None; 2],
            leg_load: [0.0; 2],
            sagittal_pos: [0.0; 2],
            strikes: [0; 2],
            history: vec![0.0; capacity * c.channels.len()],
            capacity,
            samples: 0,
            latest_slot: 0,
            sample_dt,
            sum: vec![0.0; model.muscles.len()],
            reuse_latest: false,
        }
    }

    /// Make the next `update` use the latest sample rather than take a new one.
    pub(crate) fn reuse_latest_sample(&mut self) {
        self.reuse_latest = true;
    }

    /// Channel value `delay` seconds before the latest sample, linearly interpolated
    /// between samples; before the first sample, the first sample.
    #[inline]
    pub(crate) fn delayed(&self, channel: usize, delay: f64) -> f64 {
        self.samples_back(channel, delay / self.sample_dt)
    }

    /// Channel value `back` sample intervals before the latest sample (interpolated).
    #[inline]
    fn samples_back(&self, channel: usize, back: f64) -> f64 {
        self.read(channel, self.lookup(back))
    }

    /// Where `back` sample intervals before the latest sample lies in the ring buffers:
    /// the same for every channel, so a law with several terms finds it once.
    #[inline]
    pub(super) fn lookup(&self, back: f64) -> Lookup {
        let latest = self.samples - 1;
        let oldest = self.samples.saturating_sub(self.capacity as u64);
        let x = latest as f64 - back.max(0.0);
        if x <= oldest as f64 {
            return Lookup { i0: self.slot_back((latest - oldest) as usize), i1: 0, w: None };
        }
        // x > oldest >= 0 here, so truncation is floor (and needs no libm call)
        let j0 = x as u64;
        let w = x - j0 as f64;
        if j0 >= latest {
            return Lookup { i0: self.latest_slot, i1: 0, w: None };
        }
        let i0 = self.slot_back((latest - j0) as usize);
        let i1 = if i0 + 1 == self.capacity { 0 } else { i0 + 1 };
        Lookup { i0, i1, w: Some(w) }
    }

    /// Ring slot of the sample `back` (< capacity) samples before the latest.
    #[inline]
    fn slot_back(&self, back: usize) -> usize {
        if back <= self.latest_slot { self.latest_slot - back } else { self.latest_slot + self.capacity - back }
    }

    #[inline]
    pub(super) fn read(&self, channel: usize, at: Lookup) -> f64 {
        let row = &self.history[channel * self.capacity..(channel + 1) * self.capacity];
        match at.w {
            None => row[at.i0],
            Some(w) => row[at.i0] * (1.0 - w) + row[at.i1] * w,
        }
    }
}

/// A position in the sensor ring buffers: one slot, or two slots interpolated with weight `w`.
#[derive(Clone, Copy)]
pub(super) struct Lookup {
    i0: usize,
    i1: usize,
    w: Option<f64>,
}

/// Record one sample of every sensor channel.
pub fn sample(model: &Model, c: &GaitController, cs: &mut ControllerState, st: &State) {
    let slot = if cs.samples == 0 || cs.latest_slot + 1 == cs.capacity { 0 } else { cs.latest_slot + 1 };
    for (i, ch) in c.channels.iter().enumerate() {
        cs.history[i * cs.capacity + slot] = ch.read(model, st);
    }
    cs.samples += 1;
    cs.latest_slot = slot;
}
