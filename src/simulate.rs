//! Open-loop forward simulation: excitation sources, the run, its output rows. The state it
//! starts from is built in `scenario::start`.

use crate::engine::{self, center_of_mass, State};
use crate::error::InputError;
use crate::io::csv_rows::CsvRows;
use crate::io::read_numeric_csv;
use crate::model::Model;
use std::io::Write;
use std::ops::ControlFlow;

/// Where muscle excitations come from in an open-loop run.
#[derive(Debug, Clone)]
pub(crate) enum Excitation {
    Constant(f64),
    /// Piecewise-linear in time; muscles without a column stay at minimum activation.
    Table { time: Vec<f64>, columns: Vec<(usize, Vec<f64>)> },
    /// A fixed alternating pattern that exercises every muscle (not a gait).
    Demo,
}

impl Excitation {
    pub(crate) fn from_csv(model: &Model, path: &str) -> Result<Excitation, InputError> {
        Excitation::from_table(model, path, read_numeric_csv(path)?)
    }

    /// `from_csv` of a file's text (`path` names it in errors).
    pub(crate) fn from_csv_text(model: &Model, path: &str, text: &str) -> Result<Excitation, InputError> {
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
    pub(crate) fn eval(&self, model: &Model, t: f64, out: &mut [f64]) {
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

pub(crate) struct SimOptions {
    pub(crate) duration: f64,
    pub(crate) step: f64,
    pub(crate) output_interval: f64,
}

pub(crate) struct SimSummary {
    pub(crate) steps: u64,
    pub(crate) simulated_time: f64,
    pub(crate) diverged: bool,
}

/// CSV header for `simulate` output.
pub(crate) fn header(model: &Model) -> Vec<String> {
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
    cols
}

/// One `simulate` output row.
pub(crate) fn write_row<W: Write>(model: &Model, st: &State, out: &mut CsvRows<W>) -> csv::Result<()> {
    row_fields(model, st, out)?;
    out.end_row()
}

/// The fields of one output row, in `header` order (a trajectory row begins with them).
pub(crate) fn row_fields<W: Write>(model: &Model, st: &State, out: &mut CsvRows<W>) -> csv::Result<()> {
    out.number(st.time)?;
    let n = model.ndof();
    for i in 0..n {
        out.number(st.q[i])?;
    }
    for i in 0..n {
        out.number(st.u[i])?;
    }
    for i in 0..model.muscles.len() {
        for v in [st.activation[i], st.fiber_length[i], st.fiber[i].tendon_force, st.mtu_length[i]] {
            out.number(v)?;
        }
    }
    for g in &st.grf {
        out.number(g.x)?;
        out.number(g.y)?;
    }
    let c = center_of_mass(model, st);
    out.number(c.x)?;
    out.number(c.y)
}

/// Sees the state at every output interval of an open-loop run, evaluated at its time
/// (forces included); `Break` ends the run there (a row that could not be written).
pub(crate) type Observer<'o> = dyn FnMut(&State) -> ControlFlow<()> + 'o;

/// Run open loop for `opts.duration`, showing `observe` (if given) the state every output
/// interval and at the end. Stops early at a diverged state or when `observe` breaks.
pub(crate) fn run(model: &Model, st: &mut State, exc: &Excitation, opts: &SimOptions, mut observe: Option<&mut Observer>) -> SimSummary {
    let nsteps = (opts.duration / opts.step).round() as u64;
    let every = ((opts.output_interval / opts.step).round() as u64).max(1);
    let mut exc_buf = vec![0.0; model.muscles.len()];
    let mut steps = 0;
    for k in 0..=nsteps {
        exc.eval(model, st.time, &mut exc_buf);
        st.excitation.copy_from_slice(&exc_buf);
        let observed = observe.as_deref_mut().filter(|_| k % every == 0);
        if k == nsteps {
            // the last state is evaluated for its readout, not stepped
            engine::forward(model, st);
            if let Some(f) = observed {
                let _ = f(st);
            }
            break;
        }
        match observed {
            Some(f) => {
                // The step's own evaluation describes the state at this time: show it,
                // then advance, so observing costs no second evaluation.
                engine::prepare(model, st, opts.step);
                if f(st).is_break() {
                    break;
                }
                engine::advance(model, st, opts.step);
            }
            None => engine::step(model, st, opts.step),
        }
        steps += 1;
        if st.diverged {
            break;
        }
    }
    SimSummary { steps, simulated_time: st.time, diverged: st.diverged }
}
