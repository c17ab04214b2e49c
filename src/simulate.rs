//! Open-loop forward simulation: initial state, excitation sources, output table.

use crate::engine::{self, center_of_mass, State};
use crate::error::InputError;
use crate::io::{push_num, read_numeric_csv};
use crate::model::Model;
use serde::Deserialize;
use serde_saphyr::Spanned;
use std::collections::HashMap;

/// Where muscle excitations come from in an open-loop run.
#[derive(Debug, Clone)]
pub enum Excitation {
    Constant(f64),
    /// Piecewise-linear in time; muscles without a column stay at minimum activation.
    Table { time: Vec<f64>, columns: Vec<(usize, Vec<f64>)> },
    /// A fixed alternating pattern that exercises every muscle (not a gait).
    Demo,
}

impl Excitation {
    pub fn from_csv(model: &Model, path: &str) -> Result<Excitation, InputError> {
        Excitation::from_table(model, path, read_numeric_csv(path)?)
    }

    /// `from_csv` of a file's text (`path` names it in errors).
    pub fn from_csv_text(model: &Model, path: &str, text: &str) -> Result<Excitation, InputError> {
        Excitation::from_table(model, path, crate::io::parse_numeric_csv(path, text)?)
    }

    fn from_table(model: &Model, path: &str, t: crate::io::Table) -> Result<Excitation, InputError> {
        let tcol = t.columns.iter().position(|c| c == "time")
            .ok_or_else(|| InputError::new(path, Some(1), "time", "the excitation CSV needs a `time` column"))?;
        let time: Vec<f64> = t.rows.iter().map(|r| r[tcol]).collect();
        if time.is_empty() || time.windows(2).any(|w| w[1] <= w[0]) {
            return Err(InputError::new(path, Some(2), "time", "times must be present and strictly increasing"));
        }
        let mut columns = Vec::new();
        for (ci, name) in t.columns.iter().enumerate() {
            if ci == tcol {
                continue;
            }
            let mi = model.muscle_index(name).ok_or_else(|| {
                InputError::new(path, Some(1), name.clone(), format!("`{name}` is not a muscle of model {}", model.name))
            })?;
            let vals: Vec<f64> = t.rows.iter().map(|r| r[ci]).collect();
            if let Some(k) = vals.iter().position(|v| !(0.0..=1.0).contains(v)) {
                return Err(InputError::new(path, Some(k as u64 + 2), name.clone(), "excitation must be within [0, 1]"));
            }
            columns.push((mi, vals));
        }
        Ok(Excitation::Table { time, columns })
    }

    /// Fill `out` with excitations at time `t`.
    pub fn eval(&self, model: &Model, t: f64, out: &mut [f64]) {
        match self {
            Excitation::Constant(v) => out.iter_mut().for_each(|o| *o = *v),
            Excitation::Table { time, columns } => {
                for (i, m) in model.muscles.iter().enumerate() {
                    out[i] = m.params.minimum_activation;
                }
                let k = match time.iter().position(|&x| x > t) {
                    Some(0) => 0,
                    Some(k) => k - 1,
                    None => time.len() - 1,
                };
                for (mi, vals) in columns {
                    out[*mi] = if k + 1 < time.len() && t >= time[0] {
                        let w = (t - time[k]) / (time[k + 1] - time[k]);
                        vals[k] * (1.0 - w) + vals[k + 1] * w
                    } else {
                        vals[k]
                    };
                }
            }
            Excitation::Demo => {
                // sin(w t + phase) by the angle-sum rule: one sin_cos per call
                // phases 0.7 k (+ pi on the left) by repeated rotation, no trig per muscle
                let (s, c) = (2.0 * std::f64::consts::PI * t).sin_cos();
                const ROT: (f64, f64) = (0.644_217_687_237_691, 0.764_842_187_284_488_5); // sin, cos of 0.7
                for (i, m) in model.muscles.iter().enumerate() {
                    let (mut ps, mut pc) = (0.0, 1.0);
                    for _ in 0..(i % 9) {
                        (ps, pc) = (ps * ROT.1 + pc * ROT.0, pc * ROT.1 - ps * ROT.0);
                    }
                    if m.name.ends_with("_l") {
                        (ps, pc) = (-ps, -pc);
                    }
                    out[i] = 0.05 + 0.25 * (s * pc + c * ps).max(0.0);
                }
            }
        }
    }
}

/// STATE.yaml: coordinate values, speeds and activations by name.
#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct InitFile {
    #[serde(default)]
    pub coordinates: HashMap<Spanned<String>, f64>,
    #[serde(default)]
    pub speeds: HashMap<Spanned<String>, f64>,
    #[serde(default)]
    pub(crate) activations: HashMap<Spanned<String>, f64>,
}

pub fn load_init(model: &Model, path: &str) -> Result<State, InputError> {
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
pub fn grounded_state(model: &Model) -> State {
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

pub struct SimOptions {
    pub duration: f64,
    pub step: f64,
    pub(crate) output_interval: f64,
}

pub struct SimSummary {
    pub steps: u64,
    pub(crate) simulated_time: f64,
    pub diverged: bool,
}

/// CSV header for `simulate` output.
pub fn header(model: &Model) -> String {
    let mut cols: Vec<String> = vec!["time".into()];
    cols.extend(model.coordinates.iter().map(|c| c.name.clone()));
    cols.extend(model.coordinates.iter().map(|c| format!("{}_u", c.name)));
    for m in &model.muscles {
        for f in ["activation", "fiber_length", "tendon_force", "mtu_length"] {
            cols.push(format!("{}.{}", m.name, f));
        }
    }
    for s in ["r", "l"] {
        cols.push(format!("grf_{s}.x"));
        cols.push(format!("grf_{s}.y"));
    }
    cols.push("com.x".into());
    cols.push("com.y".into());
    cols.join(",")
}

fn row(model: &Model, st: &State, out: &mut String) {
    row_fields(model, st, out);
    out.push('\n');
}

/// The fields of one output row (no line end), in `header` order.
pub fn row_fields(model: &Model, st: &State, out: &mut String) {
    push_num(out, st.time);
    let n = model.ndof();
    for i in 0..n {
        out.push(',');
        push_num(out, st.q[i]);
    }
    for i in 0..n {
        out.push(',');
        push_num(out, st.u[i]);
    }
    for i in 0..model.muscles.len() {
        for v in [st.activation[i], st.fiber_length[i], st.fiber[i].tendon_force, st.mtu_length[i]] {
            out.push(',');
            push_num(out, v);
        }
    }
    for g in &st.grf {
        out.push(',');
        push_num(out, g.x);
        out.push(',');
        push_num(out, g.y);
    }
    let c = center_of_mass(model, st);
    out.push(',');
    push_num(out, c.x);
    out.push(',');
    push_num(out, c.y);
}

/// Run open loop for `opts.duration`. Rows are appended to `table` (if given) every
/// output interval; each row describes the state at its time, forces included.
/// Rows are handed to `Rows::flush` whenever this much text has gathered, so a long
/// simulation streams to its file instead of holding every row in memory.
const FLUSH_BYTES: usize = 4 << 20;

/// Where `run` writes its rows: the text so far, and what to do with it when it grows.
pub struct Rows<'a> {
    pub text: String,
    pub(crate) flush: &'a mut dyn FnMut(&str) -> std::io::Result<()>,
    /// The first failed flush (the run stops at it).
    pub error: Option<std::io::Error>,
}

impl Rows<'_> {
    fn maybe_flush(&mut self, force: bool) {
        if self.error.is_none() && !self.text.is_empty() && (force || self.text.len() >= FLUSH_BYTES) {
            if let Err(e) = (self.flush)(&self.text) {
                self.error = Some(e);
            }
            self.text.clear();
        }
    }
}

pub fn run(model: &Model, st: &mut State, exc: &Excitation, opts: &SimOptions, mut rows: Option<&mut Rows>) -> SimSummary {
    let nsteps = (opts.duration / opts.step).round() as u64;
    let every = ((opts.output_interval / opts.step).round() as u64).max(1);
    let mut exc_buf = vec![0.0; model.muscles.len()];
    let mut steps = 0;
    for k in 0..=nsteps {
        exc.eval(model, st.time, &mut exc_buf);
        st.excitation.copy_from_slice(&exc_buf);
        if k == nsteps {
            // Final row: evaluate forces at the final state without stepping.
            engine::forward(model, st);
            if let Some(r) = rows.as_deref_mut() {
                if k % every == 0 { row(model, st, &mut r.text); }
                r.maybe_flush(true);
            }
            break;
        }
        if rows.is_some() && k % every == 0 {
            // The step's own evaluation describes the state at this row's time: record it,
            // then advance, so output costs no second evaluation.
            engine::prepare(model, st, opts.step);
            if let Some(r) = rows.as_deref_mut() {
                row(model, st, &mut r.text);
                r.maybe_flush(false);
                if r.error.is_some() {
                    break;
                }
            }
            engine::advance(model, st, opts.step);
        } else {
            engine::step(model, st, opts.step);
        }
        steps += 1;
        if st.diverged {
            break;
        }
    }
    // every exit (end, divergence, a failed write) hands over the rows gathered so far
    if let Some(r) = rows {
        r.maybe_flush(true);
    }
    SimSummary { steps, simulated_time: st.time, diverged: st.diverged }
}
