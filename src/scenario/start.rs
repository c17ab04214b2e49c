//! The state a run starts from, built here and nowhere else: state files (`initial_state.file`,
//! `simulate --init`), the default pose standing on the ground, the pelvis height that puts
//! a ground load on the feet (ours and SCONE's search), the free offsets of a parameter
//! vector, and SCONE's initialisation of the activations from the controller's first output.
//! `initial_state.rs` reads the `initial_state:` keyword this builds from.

use super::{Scenario, StateVar};
use crate::contact::hunt_crossley;
use crate::control::{self, ControllerParams, ControllerState};
use crate::engine::{self, State};
use crate::error::InputError;
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;

/// STATE.yaml: coordinate values, speeds and activations by name.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct InitFile {
    #[serde(default)]
    pub(crate) coordinates: HashMap<Spanned<String>, f64>,
    #[serde(default)]
    pub(crate) speeds: HashMap<Spanned<String>, f64>,
    #[serde(default)]
    pub(crate) activations: HashMap<Spanned<String>, f64>,
}

/// The state in a state file: STATE.yaml (`InitFile`) or an OpenSim storage file (`.sto`),
/// fibers in equilibrium.
pub(crate) fn load_init(model: &Model, path: &str) -> Result<State, InputError> {
    let text = crate::io::read_input(std::path::Path::new(path))?;
    load_init_str(model, path, &text)
}

/// `load_init` on text already read (`path` names it in errors).
pub fn load_init_str(model: &Model, path: &str, text: &str) -> Result<State, InputError> {
    if path.to_ascii_lowercase().ends_with(".sto") {
        return load_init_sto(model, path, text);
    }
    let text = text.to_string();
    let f: InitFile = serde_saphyr::from_str(&text).map_err(|e| crate::error::yaml_error(path, &text, &e))?;
    let mut st = State::new(model);
    for (section, map) in [("coordinates", &f.coordinates), ("speeds", &f.speeds)] {
        for (k, v) in map.iter() {
            let i = model.coordinate_index(&k.value).ok_or_else(|| InputError::new(path, Some(k.referenced.line()),
                format!("{section}.{}", k.value), format!("unknown coordinate `{}` in model {}", k.value, model.name)))?;
            if !v.is_finite() {
                return Err(InputError::new(path, Some(k.referenced.line()), format!("{section}.{}", k.value), "must be finite"));
            }
            if section == "coordinates" { st.q[i] = *v } else { st.u[i] = *v }
        }
    }
    for (k, v) in f.activations.iter() {
        let i = model.muscle_index(&k.value).ok_or_else(|| InputError::new(path, Some(k.referenced.line()),
            format!("activations.{}", k.value), format!("unknown muscle `{}` in model {}", k.value, model.name)))?;
        if !(0.0..=1.0).contains(v) {
            return Err(InputError::new(path, Some(k.referenced.line()), format!("activations.{}", k.value), "must be within [0, 1]"));
        }
        st.activation[i] = v.max(model.muscles[i].params.minimum_activation);
    }
    engine::equilibrate_fibers(model, &mut st);
    Ok(st)
}

/// An initial state from an OpenSim storage file (import/sto.rs): coordinates, speeds
/// (`<coordinate>_u`) and activations (`<muscle>.activation`); `time` is ignored.
fn load_init_sto(model: &Model, path: &str, text: &str) -> Result<State, InputError> {
    let s = crate::import::sto::read_first_row(text, path)?;
    let mut st = State::new(model);
    for (name, (v, line)) in &s.values {
        let deg = |i: usize| if s.in_degrees && model.coordinates[i].rotational { v.to_radians() } else { *v };
        if name == "time" {
            continue;
        } else if let Some(i) = model.coordinate_index(name) {
            st.q[i] = deg(i);
        } else if let Some(i) = name.strip_suffix("_u").and_then(|c| model.coordinate_index(c)) {
            st.u[i] = deg(i);
        } else if let Some(i) = name.strip_suffix(".activation").and_then(|m| model.muscle_index(m)) {
            st.activation[i] = v.clamp(model.muscles[i].params.minimum_activation, 1.0);
        } else {
            return Err(InputError::new(path, Some(*line), name.as_str(), format!("`{name}` is not a coordinate, speed or activation of model {}", model.name)));
        }
    }
    engine::equilibrate_fibers(model, &mut st);
    Ok(st)
}

/// The model's default state, standing on the ground (`place_on_ground`).
pub(crate) fn grounded_state(model: &Model) -> State {
    let mut st = State::new(model);
    place_on_ground(model, &mut st);
    st
}

/// Lower or raise the model (pelvis_ty) so its lowest contact sphere just touches the ground.
pub fn place_on_ground(model: &Model, st: &mut State) {
    let Some(ty) = model.coordinate_index("pelvis_ty") else { return };
    if model.spheres.is_empty() {
        return;
    }
    engine::kinematics(model, st);
    let lowest = model.spheres.iter()
        .map(|s| st.seg[s.segment].point(&s.pos).y - s.radius)
        .fold(f64::INFINITY, f64::min);
    st.q[ty] -= lowest - model.ground_height;
    engine::equilibrate_fibers(model, st);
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

/// The state and controller state a closed-loop rollout of `x` starts from: `initial_state`,
/// then, when the scenario asks for SCONE's initialisation, its activations from the
/// controller's first output (`scone_initial_activations`).
pub(crate) fn rollout_start(sc: &Scenario, cp: &ControllerParams, x: &[f64]) -> (State, ControllerState) {
    let mut st = initial_state(sc, x);
    let cs = if sc.initial.scone_init { scone_initial_activations(sc, cp, &mut st) } else {
        ControllerState::new(&sc.model, &sc.controller, control_interval(sc))
    };
    (st, cs)
}

/// Seconds between controller updates (the sensors' sample interval).
fn control_interval(sc: &Scenario) -> f64 {
    sc.simulation.step * sc.simulation.control_every as f64
}

/// SCONE's Model::initial_equilibration_activation default (scone-core Model.cpp).
const INITIAL_EQUILIBRATION_ACTIVATION: f64 = 0.05;

/// The ground load search lowers the pelvis in 5 cm steps down to 50 cm below contact
/// (far deeper than any load a stance can carry), then bisects.
const GROUND_LOAD_SEARCH_STEP: f64 = 0.05;
const GROUND_LOAD_SEARCH_DEPTH: f64 = 0.5;

/// Set pelvis_ty so the ground carries `load` x body weight (bisection; the force grows
/// monotonically as the model is lowered).
pub(crate) fn set_ground_load(model: &Model, st: &mut State, load: f64) {
    let Some(ty) = model.coordinate_index("pelvis_ty") else { return };
    place_on_ground(model, st);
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

/// Vertical ground force of a static pose (penetration only, no velocity terms).
pub fn static_ground_force(model: &Model, st: &mut State) -> f64 {
    engine::kinematics(model, st);
    model.spheres.iter().map(|s| {
        let Some((depth, _)) = engine::sphere_contact(model, st, s) else { return 0.0 };
        hunt_crossley(s.stiffness, s.material.dissipation, depth, 0.0).0
    }).sum()
}

/// SCONE's ModelOpenSim3::FixTkState for initial_load: step pelvis_ty up by 0.1 m until the
/// contact force is at most the target, down until it exceeds it, then bisect until it is
/// within 10 % (SCONE's fix_accuracy); if that fails, keep the height. The force compared is
/// `scone_total_contact_force`, as in SCONE (ModelOpenSim3.cpp FixTkState).
pub(crate) fn set_ground_load_scone(model: &Model, st: &mut State, load: f64) {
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

/// SCONE's Model::GetTotalContactForce: for each leg the length of its contact force vector
/// (the sum over its spheres of normal and friction force at the state's velocities), summed
/// over the legs (scone-core Model.cpp GetTotalContactForce, Leg.cpp GetContactForce,
/// ContactForceOpenSim3.cpp UpdateForceValues). A sliding foot adds its friction here, so
/// this is more than the vertical load whenever a foot moves along the ground.
pub(crate) fn scone_total_contact_force(model: &Model, st: &mut State) -> f64 {
    engine::ground_contact(model, st);
    st.grf.iter().map(|f| f.norm()).sum()
}

/// SCONE's InitializeController: fibers balanced at `INITIAL_EQUILIBRATION_ACTIVATION`, the
/// controller's first output computed from that state, activations set to it and the fibers
/// balanced again; the sensor histories then start afresh.
/// Returns the controller state holding that first sample: SCONE records no other at t = 0,
/// so until t > delay the delayed sensors read the state at the first equilibrium, and
/// the first control step reuses it (Model_Simbody.cpp, InitializeController and
/// SetStateValues, scone 8ea2a91c 2018).
fn scone_initial_activations(sc: &Scenario, cp: &ControllerParams, st: &mut State) -> ControllerState {
    let model: &Model = &sc.model;
    st.activation.iter_mut().for_each(|a| *a = INITIAL_EQUILIBRATION_ACTIVATION);
    engine::equilibrate_fibers(model, st);
    let mut cs = ControllerState::new(model, &sc.controller, control_interval(sc));
    engine::forward(model, st);
    control::update(model, &sc.controller, cp, &mut cs, st);
    for (a, (u, m)) in st.activation.iter_mut().zip(st.excitation.iter().zip(&model.muscles)) {
        *a = u.clamp(m.params.minimum_activation, 1.0);
    }
    engine::equilibrate_fibers(model, st);
    cs.reuse_latest_sample();
    cs
}
