//! One closed-loop rollout of a scenario for one parameter vector: initial state from the
//! scenario and its offsets, then the step loop with the reflex controller in the loop.
//! A fall (centre of mass below `fall_height` of its start) or a diverged state ends it.

use crate::contact::hunt_crossley;
use crate::control::{self, ControllerState};
use crate::engine::{self, center_of_mass, State};
use crate::io::push_num;
use crate::model::Model;
use nalgebra::Vector2;
use crate::scenario::{Scenario, StateVar};
use crate::objective::{Ending, Measures, Terms};
use crate::simulate;

/// Vertical ground force of a static pose (penetration only, no velocity terms).
pub fn static_ground_force(model: &Model, st: &mut State) -> f64 {
    engine::kinematics(model, st);
    model.spheres.iter().map(|s| {
        let Some((depth, _)) = engine::sphere_contact(model, st, s) else { return 0.0 };
        hunt_crossley(s.stiffness, s.material.dissipation, depth, 0.0).0
    }).sum()
}

/// SCONE's Model::GetTotalContactForce: for each leg the length of its contact force vector
/// (the sum over its spheres of normal and friction force at the state's velocities), summed
/// over the legs (scone-core Model.cpp GetTotalContactForce, Leg.cpp GetContactForce,
/// ContactForceOpenSim3.cpp UpdateForceValues). A sliding foot adds its friction here, so
/// this is more than the vertical load whenever a foot moves along the ground.
pub fn scone_total_contact_force(model: &Model, st: &mut State) -> f64 {
    engine::ground_contact(model, st);
    st.grf.iter().map(|f| f.norm()).sum()
}

/// SCONE's ModelOpenSim3::FixTkState for initial_load: step pelvis_ty up by 0.1 m until the
/// contact force is at most the target, down until it exceeds it, then bisect until it is
/// within 10 % (SCONE's fix_accuracy); if that fails, keep the height. The force compared is
/// `scone_total_contact_force`, as in SCONE (ModelOpenSim3.cpp FixTkState).
pub fn set_ground_load_scone(model: &Model, st: &mut State, load: f64) {
    const STEP: f64 = 0.1;
    const RANGE: f64 = 10.0;
    const ACCURACY: f64 = 0.1;
    let Some(ty) = model.coordinate_index("pelvis_ty") else { return };
    let target = load * model.total_mass * model.gravity.norm();
    let init = st.q[ty];
    let mut top = init;
    while scone_total_contact_force(model, st) > target && top - init < RANGE {
        top += STEP;
        st.q[ty] = top;
    }
    let mut bottom = top;
    loop {
        bottom -= STEP;
        st.q[ty] = bottom;
        if !(scone_total_contact_force(model, st) <= target && bottom - init > -RANGE) {
            break;
        }
    }
    for _ in 0..100 {
        let mid = 0.5 * (top + bottom);
        st.q[ty] = mid;
        let f = scone_total_contact_force(model, st);
        if (f - target).abs() / target <= ACCURACY {
            return;
        }
        if f > target { bottom = mid } else { top = mid }
    }
    st.q[ty] = init;
}

/// SCONE's InitializeController: fibers balanced at `INITIAL_EQUILIBRATION_ACTIVATION`, the
/// controller's first output computed from that state, activations set to it and the fibers
/// balanced again; the sensor histories then start afresh.
/// Returns the controller state holding that first sample: SCONE records no other at t = 0,
/// so until t > delay the delayed sensors read the state at the first equilibrium, and
/// the first control step reuses it (Model_Simbody.cpp, InitializeController and
/// SetStateValues, scone 8ea2a91c 2018).
fn scone_initial_activations(sc: &Scenario, cp: &control::ControllerParams, st: &mut State) -> ControllerState {
    let model: &Model = &sc.model;
    st.activation.iter_mut().for_each(|a| *a = INITIAL_EQUILIBRATION_ACTIVATION);
    engine::equilibrate_fibers(model, st);
    let mut cs = ControllerState::new(model, &sc.controller, sc.simulation.step * sc.simulation.control_every as f64);
    engine::forward(model, st);
    control::update(model, &sc.controller, cp, &mut cs, st);
    for (a, (u, m)) in st.activation.iter_mut().zip(st.excitation.iter().zip(&model.muscles)) {
        *a = u.clamp(m.params.minimum_activation, 1.0);
    }
    engine::equilibrate_fibers(model, st);
    cs.reuse_latest_sample();
    cs
}

/// SCONE's Model::initial_equilibration_activation default (scone-core Model.cpp).
/// The ground load search lowers the pelvis in 5 cm steps down to 50 cm below contact
/// (far deeper than any load a stance can carry), then bisects.
const GROUND_LOAD_SEARCH_STEP: f64 = 0.05;
const GROUND_LOAD_SEARCH_DEPTH: f64 = 0.5;

pub const INITIAL_EQUILIBRATION_ACTIVATION: f64 = 0.05;

/// Set pelvis_ty so the ground carries `load` x body weight (bisection; the force grows
/// monotonically as the model is lowered).
pub fn set_ground_load(model: &Model, st: &mut State, load: f64) {
    let Some(ty) = model.coordinate_index("pelvis_ty") else { return };
    simulate::place_on_ground(model, st);
    let target = load * model.total_mass * model.gravity.norm();
    if target <= 0.0 {
        return;
    }
    let top = st.q[ty];
    let (mut hi, mut lo) = (top, top - GROUND_LOAD_SEARCH_STEP);
    st.q[ty] = lo;
    while static_ground_force(model, st) < target && lo > top - GROUND_LOAD_SEARCH_DEPTH {
        lo -= GROUND_LOAD_SEARCH_STEP;
        st.q[ty] = lo;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        st.q[ty] = mid;
        if static_ground_force(model, st) > target { lo = mid } else { hi = mid }
    }
    st.q[ty] = 0.5 * (lo + hi);
}

/// The initial state for parameter vector `x`: file values plus offsets, placed at the
/// scenario's ground load, fibers in zero-velocity equilibrium.
pub fn initial_state(sc: &Scenario, x: &[f64]) -> State {
    let model = &sc.model;
    let mut st = State::new(model);
    let init = &sc.initial;
    for i in 0..model.ndof() {
        st.q[i] = init.q[i];
        st.u[i] = init.u[i];
    }
    st.activation.copy_from_slice(&init.activation);
    st.excitation.copy_from_slice(&init.activation);
    for (v, r) in &init.offsets {
        match *v {
            StateVar::Position(i) => st.q[i] += r.get(x),
            StateVar::Speed(i) => st.u[i] += r.get(x),
        }
    }
    if let Some(load) = init.ground_load {
        if init.scone_init { set_ground_load_scone(model, &mut st, load) } else { set_ground_load(model, &mut st, load) }
    }
    engine::equilibrate_fibers(model, &mut st);
    st
}

#[derive(Debug, Clone, Default)]
pub struct RolloutSummary {
    /// Simulated time until the end or the fall (s).
    pub duration: f64,
    pub fell: bool,
    pub fall_time: Option<f64>,
    /// The state became non-finite or unbounded (counted as a fall).
    pub diverged: bool,
    /// Why, when the integrator gave up rather than the state (semi_explicit_euler2's
    /// step limit).
    pub diverged_reason: Option<&'static str>,
    /// semi_explicit_euler2's accepted and rejected steps (0 for the fixed-step integrators).
    pub substeps: u64,
    pub rejected_substeps: u64,
    /// Forward displacement of the centre of mass (m).
    pub distance: f64,
    pub speed: f64,
    /// Foot strikes (entries into early stance) over both legs.
    pub steps: u32,
    pub(crate) initial_com_height: f64,
    pub(crate) integration_steps: u64,
    /// Objective terms and J.
    pub terms: Terms,
}

/// Trajectory header: the `simulate` columns, then leg states and excitations.
pub fn header(model: &Model) -> String {
    let mut h = simulate::header(model);
    for c in &model.coordinates {
        h.push_str(&format!(",{}.moment", c.name));
    }
    h.push_str(",state_r,state_l");
    for m in &model.muscles {
        h.push_str(&format!(",{}.excitation", m.name));
    }
    h
}

fn row(model: &Model, st: &State, cs: &ControllerState, out: &mut String) {
    simulate::row_fields(model, st, out);
    // internal joint moment: muscle plus ligament generalized force at each coordinate
    for j in 0..model.ndof() {
        out.push(',');
        push_num(out, st.muscle_torque[j] + st.ligament_torque[j]);
    }
    for s in cs.leg_state {
        out.push(',');
        push_num(out, s.map(|s| s as i32 as f64).unwrap_or(-1.0));
    }
    for e in &st.excitation {
        out.push(',');
        push_num(out, *e);
    }
    out.push('\n');
}

/// Sees the state of each step once it is evaluated and controlled (`Rollout::step_observed`).
pub type Observer<'o> = dyn FnMut(&State, &ControllerState) + 'o;

/// One closed-loop rollout in progress: everything it needs is allocated in `new`, so
/// `step` (the loop body every command and test runs) does not allocate.
#[derive(Clone)]
pub struct Rollout<'a> {
    sc: &'a Scenario,
    cp: control::ControllerParams,
    pub st: State,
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
        let mut st = initial_state(sc, x);
        let cs = if sc.initial.scone_init { scone_initial_activations(sc, &cp, &mut st) } else {
            ControllerState::new(model, &sc.controller, sim.step * sim.control_every as f64)
        };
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

    /// One integration step: evaluate, control, record, check for a fall, measure, advance.
    /// With `table`, a row is appended every `every` steps. Returns false once the rollout
    /// has ended (fell, diverged or reached its duration).
    pub fn step(&mut self, table: Option<(&mut String, u64)>) -> bool {
        self.step_observed(table, None)
    }

    /// `step`, showing `observe` the state at each step's time once it is evaluated and
    /// the controller has set the excitations (what an output row records).
    pub fn step_observed(&mut self, table: Option<(&mut String, u64)>, observe: Option<&mut Observer>) -> bool {
        let (sc, model, sim) = (self.sc, &*self.sc.model, &self.sc.simulation);
        let (st, cs, k) = (&mut self.st, &mut self.cs, self.k);
        if k > self.nsteps || self.out.fell {
            return false;
        }
        // One evaluation serves the sensors, the output row and (semi-implicit) the step.
        engine::prepare(model, st, sim.step);
        if k % sim.control_every == 0 {
            control::update(model, &sc.controller, &self.cp, cs, st);
            if !self.excitation.is_empty() {
                st.excitation.copy_from_slice(&self.excitation);
            }
        }
        if let Some((t, every)) = table
            && (k % every == 0 || k == self.nsteps) {
                row(model, st, cs, t);
            }
        if let Some(f) = observe {
            f(st, cs);
        }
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

/// Run the scenario with parameters `x`. With `table`, a trajectory row is appended every
/// `every` integration steps (rows are states at their time, forces included).
pub fn rollout(sc: &Scenario, x: &[f64], mut table: Option<(&mut String, u64)>) -> RolloutSummary {
    let mut r = Rollout::new(sc, x);
    while r.step(table.as_mut().map(|(t, e)| (&mut **t, *e))) {}
    r.summary()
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
        while r.step_observed(None, Some(&mut see)) {}
        let got = r.summary();
        assert!(!got.fell && (got.duration - 0.104).abs() < 1e-12, "{got:?}");
        let energy = expect.integral(crate::objective::CostOfTransport::KEY);
        let rel = (got.terms.metabolic_energy - energy).abs() / energy;
        assert!(rel < 1e-12, "metabolic energy {} against {energy}", got.terms.metabolic_energy);
    }
}
