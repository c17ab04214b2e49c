//! One closed-loop rollout of a scenario for one parameter vector: from the initial state
//! (`scenario::start`), the step loop with the reflex controller in the loop, which every
//! command runs; what a caller records of it (trajectory rows, frames) it sees through an
//! `Observer`. A fall (centre of mass below `fall_height` of its start) or a diverged state
//! ends it.

use crate::control::{self, ControllerState};
use crate::engine::{self, center_of_mass, State};
use crate::io::csv_rows::{io_error, CsvRows};
use crate::model::Model;
use crate::objective::{Ending, Measures, Terms};
use crate::scenario::{start, Scenario};
use crate::simulate;
use nalgebra::Vector2;
use std::io::Write;

/// What a rollout reports at its end: how long and how far it walked, how it ended, and J.
#[derive(Debug, Clone, Default)]
pub struct RolloutSummary {
    /// Simulated time until the end or the fall (s).
    pub duration: f64,
    /// It ended early: the centre of mass fell below `fall_height` of its start, or the state diverged.
    pub fell: bool,
    /// Simulated time of the fall (s); None when it walked to the end.
    pub fall_time: Option<f64>,
    /// The state became non-finite or unbounded (counted as a fall).
    pub(crate) diverged: bool,
    /// Why, when the integrator gave up rather than the state (semi_explicit_euler2's
    /// step limit).
    pub(crate) diverged_reason: Option<&'static str>,
    /// semi_explicit_euler2's accepted and rejected steps (0 for the fixed-step integrators).
    pub substeps: u64,
    pub(crate) rejected_substeps: u64,
    /// Forward displacement of the centre of mass (m).
    pub distance: f64,
    /// Average forward speed of the centre of mass (m/s): `distance` over the time simulated.
    pub speed: f64,
    /// Foot strikes (entries into early stance) over both legs.
    pub steps: u32,
    pub(crate) initial_com_height: f64,
    pub(crate) integration_steps: u64,
    /// Objective terms and J.
    pub terms: Terms,
}

/// Trajectory header: the `simulate` columns, then joint moments, leg states and excitations.
pub fn header(model: &Model) -> Vec<String> {
    let mut h = simulate::header(model);
    h.extend(model.coordinates.iter().map(|c| format!("{}.moment", c.name)));
    h.extend(["state_r".to_string(), "state_l".to_string()]);
    h.extend(model.muscles.iter().map(|m| format!("{}.excitation", m.name)));
    h
}

fn row<W: Write>(model: &Model, st: &State, cs: &ControllerState, out: &mut CsvRows<W>) -> csv::Result<()> {
    simulate::row_fields(model, st, out)?;
    // internal joint moment: muscle plus ligament generalized force at each coordinate
    for j in 0..model.ndof() {
        out.number(st.muscle_torque[j] + st.ligament_torque[j])?;
    }
    for s in cs.leg_state {
        out.number(s.map(|s| s as i32 as f64).unwrap_or(-1.0))?;
    }
    for e in &st.excitation {
        out.number(*e)?;
    }
    out.end_row()
}

/// Sees each step of a rollout (`Rollout::step_observed`) once it is evaluated and the
/// controller has set the excitations: step `k` (from 0) and its state. Any
/// `FnMut(&State, &ControllerState)` is one.
pub trait Observer {
    /// Called with step `k` (from 0), its state and the controller's state.
    fn observe(&mut self, k: u64, st: &State, cs: &ControllerState);
}

impl<F: FnMut(&State, &ControllerState)> Observer for F {
    #[inline]
    fn observe(&mut self, _: u64, st: &State, cs: &ControllerState) {
        self(st, cs)
    }
}

/// The trajectory rows of a rollout as CSV (`header` columns): a row every `every` steps
/// and one at the end of the scenario's duration. Allocates nothing per row once `out`
/// has room.
pub struct TrajectoryWriter<'m, W: Write> {
    model: &'m Model,
    rows: CsvRows<W>,
    every: u64,
    last: u64,
    /// The first failed row (no row is written after it).
    error: Option<csv::Error>,
}

impl<'m, W: Write> TrajectoryWriter<'m, W> {
    /// Rows of `rollout` into `out`, the header first.
    pub fn new(rollout: &Rollout<'m>, every: u64, out: W) -> std::io::Result<Self> {
        let model = &*rollout.sc.model;
        Ok(TrajectoryWriter { model, rows: CsvRows::new(out, &header(model))?, every: every.max(1), last: rollout.nsteps, error: None })
    }

    /// The rows written, handed on to `out`, which is returned.
    pub(crate) fn finish(self) -> std::io::Result<W> {
        match self.error {
            Some(e) => Err(io_error(e)),
            None => self.rows.finish(),
        }
    }
}

impl<W: Write> Observer for TrajectoryWriter<'_, W> {
    fn observe(&mut self, k: u64, st: &State, cs: &ControllerState) {
        if self.error.is_none() && (k.is_multiple_of(self.every) || k == self.last) {
            self.error = row(self.model, st, cs, &mut self.rows).err();
        }
    }
}

/// One closed-loop rollout in progress: everything it needs is allocated in `new`, so
/// `step` (the loop body every command and test runs) does not allocate.
#[derive(Clone)]
pub struct Rollout<'a> {
    sc: &'a Scenario,
    cp: control::ControllerParams,
    /// Model state at the current step.
    pub st: State,
    /// Reflex controller state: each leg's gait state and load, foot strikes, delayed sensor history.
    pub cs: ControllerState,
    measures: Measures,
    /// Index of the next integration step; the rollout ends after step `nsteps`.
    k: u64,
    nsteps: u64,
    com0: Vector2<f64>,
    fall_y: f64,
    strikes_seen: u32,
    /// (time, centre-of-mass x) at the last state reached.
    end: (f64, f64),
    out: RolloutSummary,
    /// Excitations that replace the controller's at every control update (`set_excitation`);
    /// empty: the controller's own.
    excitation: Vec<f64>,
}

impl<'a> Rollout<'a> {
    /// The initial state for `x` (SCONE's initialisation when the scenario asks for it).
    pub fn new(sc: &'a Scenario, x: &[f64]) -> Rollout<'a> {
        let model: &Model = &sc.model;
        let sim = &sc.simulation;
        let cp = sc.controller.params(x);
        let (st, cs) = start::rollout_start(sc, &cp, x);
        let com0 = center_of_mass(model, &st);
        let mut measures = Measures::for_rollout(model, &sc.objective, &st, sim.duration, (sim.duration * 4.0) as usize + 8);
        measures.strikes.push((0.0, com0.x));
        Rollout { sc, cp, st, cs, measures, k: 0, nsteps: (sim.duration / sim.step).round() as u64, com0, fall_y: sim.fall_height * com0.y,
            strikes_seen: 0, end: (0.0, com0.x), out: RolloutSummary { initial_com_height: com0.y, ..Default::default() },
            excitation: Vec::new() }
    }

    /// From the next control update on, the excitations are `u` (one per muscle, each held
    /// to the controller's range [minimum_excitation, 1]; NaN reads as the minimum, as the
    /// controller's own output) instead of the controller's; the controller still samples
    /// its sensors and runs the leg state machine, so foot strikes and J are counted as in
    /// any rollout. Allocates on the first call only.
    pub fn set_excitation(&mut self, u: &[f64]) {
        let lo = self.sc.controller.minimum_excitation;
        self.excitation.clear();
        self.excitation.extend(u.iter().take(self.st.excitation.len()).map(|v| if v.is_nan() { lo } else { v.clamp(lo, 1.0) }));
        self.excitation.resize(self.st.excitation.len(), lo);
    }

    /// Whether the rollout has ended by a fall (or a diverged state).
    pub fn fell(&self) -> bool {
        self.out.fell
    }

    /// The scenario this rollout runs.
    pub fn scenario(&self) -> &'a Scenario {
        self.sc
    }

    /// One integration step: evaluate, control, check for a fall, measure, advance.
    /// Returns false once the rollout has ended (fell, diverged or reached its duration).
    pub fn step(&mut self) -> bool {
        self.step_observed(&mut |_: &State, _: &ControllerState| {})
    }

    /// `step`, showing `observe` the state at each step's time once it is evaluated and
    /// the controller has set the excitations (what a trajectory row records).
    pub fn step_observed<O: Observer + ?Sized>(&mut self, observe: &mut O) -> bool {
        let (sc, model, sim) = (self.sc, &*self.sc.model, &self.sc.simulation);
        let (st, cs, k) = (&mut self.st, &mut self.cs, self.k);
        if k > self.nsteps || self.out.fell {
            return false;
        }
        // One evaluation serves the sensors, the observer and (semi-implicit) the step.
        engine::prepare(model, st, sim.step);
        if k % sim.control_every == 0 {
            control::update(model, &sc.controller, &self.cp, cs, st);
            if !self.excitation.is_empty() {
                st.excitation.copy_from_slice(&self.excitation);
            }
        }
        observe.observe(k, st, cs);
        let com = center_of_mass(model, st);
        // SCONE samples its measures after every control step, the one that ends the
        // rollout by a fall included (ModelOpenSim3::AdvanceSimulationTo)
        if !sc.objective.measures.is_empty() && k > 0 && k % sim.control_every == 0 && !st.diverged && com.y.is_finite() {
            self.measures.scone.sample(model, &sc.objective, st, com);
        }
        if st.diverged || !com.y.is_finite() || com.y < self.fall_y {
            self.out.fell = true;
            self.out.diverged = st.diverged || !com.y.is_finite();
            self.out.diverged_reason = st.diverged_reason;
            self.out.fall_time = Some(st.time);
            return false;
        }
        self.out.distance = com.x - self.com0.x;
        self.end = (st.time, com.x);
        let strikes = cs.strikes[0] + cs.strikes[1];
        if strikes != self.strikes_seen {
            self.strikes_seen = strikes;
            self.measures.strikes.push((st.time, com.x));
        }
        self.k += 1;
        if k == self.nsteps {
            return false;
        }
        if k % sim.measure_every == 0 {
            // the sample stands for the interval up to the next one (SCONE's measure step)
            self.measures.accumulate(model, &sc.objective, st, sim.step * sim.measure_every as f64);
        }
        engine::advance(model, st, sim.step);
        // time as a multiple of the step, not a running sum: 15 000 additions of 2 ms end
        // 6e-12 s short of 30 s, which the speed term scored as a tiny shortfall
        st.time = self.k as f64 * sim.step;
        self.out.integration_steps += 1;
        true
    }

    /// Duration, distance, steps and the objective terms of the rollout so far.
    pub fn summary(mut self) -> RolloutSummary {
        let (out, measures) = (std::mem::take(&mut self.out), std::mem::take(&mut self.measures));
        self.summarise(out, measures)
    }

    /// `summary` of the rollout so far, leaving it to go on (its accounts are copied).
    pub fn summary_so_far(&self) -> RolloutSummary {
        self.summarise(self.out.clone(), self.measures.clone())
    }

    fn summarise(&self, mut out: RolloutSummary, mut measures: Measures) -> RolloutSummary {
        let (model, obj) = (&*self.sc.model, &self.sc.objective);
        out.duration = self.st.time;
        out.substeps = self.st.se2.steps;
        out.rejected_substeps = self.st.se2.rejected;
        out.speed = if self.st.time > 0.0 { out.distance / self.st.time } else { 0.0 };
        out.steps = self.cs.strikes[0] + self.cs.strikes[1];
        // Every step before the last state reached took a sample when its index was a
        // multiple of the interval, so the samples reach the next multiple of it; what lies
        // beyond the walked steps is taken back (in steps, so that a rollout ending on a
        // sample's boundary is left exactly as it was summed).
        let (h, every) = (self.sc.simulation.step, self.sc.simulation.measure_every);
        let walked = (self.st.time / h).round() as u64;
        let sampled_to = walked.div_ceil(every) * every;
        if sampled_to > walked {
            measures.take_back((sampled_to - walked) as f64 * h);
        }
        let ending = Ending { end: self.end, duration: out.duration, t_des: self.sc.simulation.duration, fell: out.fell, diverged: out.diverged };
        out.terms = obj.terms(model, &measures, &ending);
        out
    }
}

/// Run the scenario with parameters `x`.
pub fn rollout(sc: &Scenario, x: &[f64]) -> RolloutSummary {
    let mut r = Rollout::new(sc, x);
    while r.step() {}
    r.summary()
}

/// `rollout`, recording a trajectory row every `every` integration steps (rows are states
/// at their time, forces included): the summary and the CSV text, header first.
pub fn rollout_recorded(sc: &Scenario, x: &[f64], every: u64) -> std::io::Result<(RolloutSummary, String)> {
    let mut r = Rollout::new(sc, x);
    let mut rows = TrajectoryWriter::new(&r, every, Vec::new())?;
    while r.step_observed(&mut rows) {}
    let text = String::from_utf8(rows.finish()?).map_err(std::io::Error::other)?;
    Ok((r.summary(), text))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rollout that ends inside the last measure interval (here 104 ms walked, 10 ms
    /// samples) counts that sample only up to its end: the integrals equal samples weighted
    /// by the time each stands for within the rollout.
    #[test]
    fn the_last_measure_interval_ends_with_the_rollout() {
        let root = env!("CARGO_MANIFEST_DIR");
        let mut sc = crate::scenario::load(&format!("{root}/scenarios/ong2019/healthy_self_selected.yaml")).unwrap();
        sc.simulation.duration = 0.104;
        sc.simulation.set_measure_every(std::num::NonZeroU64::new(5).unwrap());
        let x = sc.params.means();
        let h = sc.simulation.step;
        let n = (sc.simulation.duration / h).round() as u64; // 52 steps, the last sample at 50
        let mut expect = Measures::new(4);
        let mut k = 0u64;
        let mut r = Rollout::new(&sc, &x);
        let mut see = |st: &State, _: &ControllerState| {
            if k.is_multiple_of(5) && k < n {
                expect.accumulate(&sc.model, &sc.objective, st, h * (n - k).min(5) as f64);
            }
            k += 1;
        };
        while r.step_observed(&mut see) {}
        let got = r.summary();
        assert!(!got.fell && (got.duration - 0.104).abs() < 1e-12, "{got:?}");
        let energy = expect.integral(crate::objective::CostOfTransport::KEY);
        let rel = (got.terms.metabolic_energy - energy).abs() / energy;
        assert!(rel < 1e-12, "metabolic energy {} against {energy}", got.terms.metabolic_energy);
    }
}
