//! The stepping core of `gaitsim.gym.GaitEnv` and `GaitVecEnv`: closed-loop rollouts
//! (`rollout::Rollout`) whose excitations come from the caller at every control step
//! (`Rollout::set_excitation`), observations written into the caller's arrays, and the
//! reward of docs/python.md from the library's own metabolic power and speed band.

use crate::{check_x, guarded, input_err, summary_json, PyScenario};
use gaitsim::control::ControllerState;
use gaitsim::engine::{center_of_mass, State};
use gaitsim::error::InputError;
use gaitsim::objective::{out_of_range, MIN_COT_SPEED};
use gaitsim::rollout::Rollout;
use gaitsim::scenario::Scenario;
use numpy::prelude::*;
use numpy::{PyReadonlyArray1, PyReadonlyArray2, PyReadwriteArray1, PyReadwriteArray2};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use std::sync::Arc;

/// One episode: a rollout borrowing the scenario that `sc` keeps alive.
struct Episode {
    // `r` and `fresh` are declared before `sc`, so they are dropped first.
    r: Option<Rollout<'static>>,
    /// The rollout as `Rollout::new` made it for the vector the last time: a reset with the
    /// same vector (no init noise) clones it instead of finding the initial state again
    /// (SCONE's ground-load search and fiber equilibrium, about 0.5 ms, a hundred steps).
    fresh: Option<(Vec<f64>, Rollout<'static>)>,
    sc: Arc<Scenario>,
    /// Parameter vector of the next reset.
    x: Vec<f64>,
    reward_scale: f64,
    /// The rollout has ended (fell or reached its duration).
    done: bool,
}

impl Episode {
    fn new(sc: Arc<Scenario>, reward_scale: f64) -> Episode {
        let x = sc.params.means();
        Episode { r: None, sc, x, fresh: None, reward_scale, done: false }
    }

    fn reset(&mut self) {
        self.r = None;
        let same = |(x, _): &(Vec<f64>, Rollout<'static>)| x.len() == self.x.len() && x.iter().zip(&self.x).all(|(a, b)| a.to_bits() == b.to_bits());
        if !self.fresh.as_ref().is_some_and(same) {
            // SAFETY: the scenario lives on the heap behind `self.sc`, which is never
            // replaced while a rollout exists and outlives `self.r` and `self.fresh` (field
            // order); the reference never leaves this struct.
            let sc: &'static Scenario = unsafe { &*Arc::as_ptr(&self.sc) };
            self.fresh = Some((self.x.clone(), Rollout::new(sc, &self.x)));
        }
        self.r = self.fresh.as_ref().map(|(_, r)| r.clone());
        self.done = false;
    }

    /// One control step under excitations `u`: (reward, terminated, truncated).
    fn step(&mut self, u: &[f64]) -> Option<(f64, bool, bool)> {
        let r = self.r.as_mut().filter(|_| !self.done)?;
        let sc = r.scenario();
        let (model, obj, sim) = (&*sc.model, &sc.objective, &sc.simulation);
        r.set_excitation(u);
        let (x0, t0) = (center_of_mass(model, &r.st).x, r.st.time);
        let mut power: Option<f64> = None;
        let mut alive = true;
        for _ in 0..sim.control_every() {
            let mut see = |st: &State, _: &ControllerState| {
                if power.is_none() {
                    power = Some(obj.cost_of_transport().metabolic_power(model, st));
                }
            };
            alive = r.step_observed(&mut see);
            if !alive {
                break;
            }
        }
        let fell = r.fell();
        let dt = r.st.time - t0;
        let reward = if dt > 0.0 && !fell {
            let v = (center_of_mass(model, &r.st).x - x0) / dt;
            let (w_cot, speed) = (obj.cost_of_transport().weight, obj.speed());
            let cot = power.unwrap_or(0.0) / (model.total_mass * v.max(MIN_COT_SPEED));
            let band = (1.0 - out_of_range(v, speed.min, speed.max)).max(0.0);
            self.reward_scale * dt / sim.duration * (speed.weight * band - w_cot * cot)
        } else {
            0.0
        };
        self.done = !alive;
        Some((if reward.is_finite() { reward } else { 0.0 }, fell, !alive && !fell))
    }

    /// coordinates, speeds, activations, fiber lengths, ground reaction right x y, left x y.
    fn observe(&self, out: &mut [f64]) {
        let Some(r) = &self.r else { return };
        let (st, n) = (&r.st, self.sc.model.ndof());
        let parts = [&st.q.as_slice()[..n], &st.u.as_slice()[..n], &st.activation[..], &st.fiber_length[..]];
        let mut i = 0;
        for p in parts {
            out[i..i + p.len()].copy_from_slice(p);
            i += p.len();
        }
        out[i..i + 4].copy_from_slice(&[st.grf[0].x, st.grf[0].y, st.grf[1].x, st.grf[1].y]);
    }
}

fn obs_dim(sc: &Scenario) -> usize {
    2 * sc.model.ndof() + 2 * sc.model.muscles.len() + 4
}

fn obs_names(sc: &Scenario) -> Vec<String> {
    let m = &sc.model;
    let mut v: Vec<String> = m.coordinates.iter().map(|c| c.name.clone()).collect();
    v.extend(m.coordinates.iter().map(|c| format!("{}_u", c.name)));
    v.extend(m.muscles.iter().map(|c| format!("{}.activation", c.name)));
    v.extend(m.muscles.iter().map(|c| format!("{}.fiber_length", c.name)));
    v.extend(["grf_r.x", "grf_r.y", "grf_l.x", "grf_l.y"].map(str::to_string));
    v
}

fn check_action(u: &[f64], n: usize, what: &str) -> Result<(), InputError> {
    if u.len() != n {
        return Err(InputError::new(what, None, "shape", format!("{} excitations given; the model has {n} muscles", u.len())));
    }
    if let Some((i, v)) = u.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(InputError::new(what, None, format!("[{i}]"), format!("excitation {v} is not a finite number")));
    }
    Ok(())
}

fn slice_mut<'a>(a: &'a mut PyReadwriteArray1<'_, f64>, n: usize, what: &str) -> PyResult<&'a mut [f64]> {
    let s = a.as_slice_mut().map_err(|_| PyValueError::new_err(format!("{what}: the array must be contiguous")))?;
    if s.len() != n {
        return Err(PyValueError::new_err(format!("{what}: {} values; expected {n}", s.len())));
    }
    Ok(s)
}

fn ended() -> PyErr {
    PyRuntimeError::new_err("the episode has ended (or was never started); call reset()")
}

/// One environment's rollout (`gaitsim.gym.GaitEnv`).
#[pyclass(module = "gaitsim._gaitsim")]
pub struct EnvCore {
    ep: Episode,
}

#[pymethods]
impl EnvCore {
    #[new]
    #[pyo3(signature = (scenario, reward_scale = 1.0))]
    fn new(scenario: &PyScenario, reward_scale: f64) -> EnvCore {
        EnvCore { ep: Episode::new(scenario.shared(), reward_scale) }
    }
    #[getter]
    fn obs_dim(&self) -> usize {
        obs_dim(&self.ep.sc)
    }
    #[getter]
    fn obs_names(&self) -> Vec<String> {
        obs_names(&self.ep.sc)
    }
    /// Start an episode from parameter vector `x` (None: the one of the last reset), the
    /// first observation written into `obs`.
    #[pyo3(signature = (obs, x = None))]
    fn reset(&mut self, mut obs: PyReadwriteArray1<'_, f64>, x: Option<PyReadonlyArray1<'_, f64>>) -> PyResult<()> {
        let n = obs_dim(&self.ep.sc);
        let out = slice_mut(&mut obs, n, "obs")?;
        if let Some(x) = x {
            let x = x.as_slice().map_err(|_| PyValueError::new_err("x: the array must be contiguous"))?;
            check_x(&self.ep.sc, x, "x").map_err(input_err)?;
            self.ep.x = x.to_vec();
        }
        guarded(|| {
            self.ep.reset();
            self.ep.observe(out);
        })
    }
    /// One control step under `action` (one excitation per muscle), the observation written
    /// into `obs`: (reward, terminated, truncated).
    fn step(&mut self, action: PyReadonlyArray1<'_, f64>, mut obs: PyReadwriteArray1<'_, f64>) -> PyResult<(f64, bool, bool)> {
        let n = obs_dim(&self.ep.sc);
        let u = action.as_slice().map_err(|_| PyValueError::new_err("action: the array must be contiguous"))?;
        check_action(u, self.ep.sc.model.muscles.len(), "action").map_err(input_err)?;
        let out = slice_mut(&mut obs, n, "obs")?;
        let res = guarded(|| {
            let r = self.ep.step(u);
            self.ep.observe(out);
            r
        })?;
        res.ok_or_else(ended)
    }
    /// The episode so far as summary.yaml reports a rollout (JSON text): J, its terms, fell, ...
    fn summary(&self) -> PyResult<String> {
        let r = self.ep.r.as_ref().ok_or_else(ended)?;
        // a copy of the rollout's accounts, so the episode itself is left as it is
        let s = guarded(|| r.summary_so_far())?;
        summary_json(&self.ep.sc, &s, None)
    }
}

/// `n` environments stepped in one call (`gaitsim.gym.GaitVecEnv`), on `threads` workers
/// with the GIL released. An environment that ended is reset at the next step (Gymnasium's
/// next-step autoreset): that step returns its first observation, reward 0.
#[pyclass(module = "gaitsim._gaitsim")]
pub struct VecEnvCore {
    eps: Vec<Episode>,
    pending: Vec<bool>,
    pool: Option<rayon::ThreadPool>,
    /// Scratch for the threaded path: actions in, observations and results out.
    act: Vec<f64>,
    obs: Vec<f64>,
    res: Vec<StepResult>,
}

impl VecEnvCore {
    /// Step (or autoreset) each environment of `eps` with its row of `act`, its
    /// observation into its row of `obs`, (reward, terminated, truncated, reset) into `res`.
    fn run(eps: &mut [Episode], pending: &mut [bool], act: &[f64], obs: &mut [f64], res: &mut [StepResult], nm: usize, d: usize) {
        for (i, ep) in eps.iter_mut().enumerate() {
            if pending[i] || ep.r.is_none() {
                ep.reset();
                pending[i] = false;
                res[i] = (0.0, false, false, true);
            } else {
                let (rew, term, trunc) = ep.step(&act[i * nm..(i + 1) * nm]).unwrap_or((0.0, false, true));
                pending[i] = term || trunc;
                res[i] = (rew, term, trunc, false);
            }
            ep.observe(&mut obs[i * d..(i + 1) * d]);
        }
    }
}

/// reward, terminated, truncated, reset (the step was an autoreset).
type StepResult = (f64, bool, bool, bool);

#[pymethods]
impl VecEnvCore {
    #[new]
    #[pyo3(signature = (scenario, num_envs, threads = 1, reward_scale = 1.0))]
    fn new(scenario: &PyScenario, num_envs: usize, threads: usize, reward_scale: f64) -> PyResult<VecEnvCore> {
        if num_envs == 0 || num_envs > 100_000 {
            return Err(PyValueError::new_err(format!("num_envs must be within [1, 100000], not {num_envs}")));
        }
        let pool = if threads == 1 { gaitsim::cli::check_threads(1).map_err(input_err)?; None } else { Some(crate::pool(Some(threads))?) };
        let sc = scenario.shared();
        Ok(VecEnvCore { eps: (0..num_envs).map(|_| Episode::new(Arc::clone(&sc), reward_scale)).collect(), pending: vec![false; num_envs],
            pool, act: Vec::new(), obs: Vec::new(), res: vec![(0.0, false, false, false); num_envs] })
    }
    #[getter]
    fn obs_dim(&self) -> usize {
        obs_dim(&self.eps[0].sc)
    }
    #[getter]
    fn num_envs(&self) -> usize {
        self.eps.len()
    }
    /// Set environment `i`'s parameter vector for its next reset.
    fn set_x(&mut self, i: usize, x: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let ep = self.eps.get_mut(i).ok_or_else(|| PyValueError::new_err(format!("no environment {i}")))?;
        let x = x.as_slice().map_err(|_| PyValueError::new_err("x: the array must be contiguous"))?;
        check_x(&ep.sc, x, &format!("x[{i}]")).map_err(input_err)?;
        ep.x = x.to_vec();
        Ok(())
    }
    /// Reset every environment, the observations written into `obs` (n x obs_dim).
    fn reset(&mut self, py: Python<'_>, mut obs: PyReadwriteArray2<'_, f64>) -> PyResult<()> {
        let d = obs_dim(&self.eps[0].sc);
        let n = self.eps.len();
        if obs.shape() != [n, d] {
            return Err(PyValueError::new_err(format!("obs: shape {:?}; expected ({n}, {d})", obs.shape())));
        }
        let out = obs.as_slice_mut().map_err(|_| PyValueError::new_err("obs: the array must be C-contiguous"))?;
        self.pending.iter_mut().for_each(|p| *p = true);
        self.obs.resize(n * d, 0.0);
        let (eps, buf, pool) = (&mut self.eps, &mut self.obs, &self.pool);
        py.detach(|| guarded(|| {
            let go = || eps.par_iter_mut().zip(buf.par_chunks_mut(d)).for_each(|(ep, o)| { ep.reset(); ep.observe(o); });
            match pool { Some(p) => p.install(go), None => eps.iter_mut().zip(buf.chunks_mut(d)).for_each(|(ep, o)| { ep.reset(); ep.observe(o); }) }
        }))?;
        self.pending.iter_mut().for_each(|p| *p = false);
        out.copy_from_slice(&self.obs);
        Ok(())
    }
    /// One control step of every environment under `actions` (n x muscles); observations,
    /// rewards, terminated, truncated and reset (this step was an autoreset) written out.
    #[allow(clippy::too_many_arguments)]
    fn step(&mut self, py: Python<'_>, actions: PyReadonlyArray2<'_, f64>, mut obs: PyReadwriteArray2<'_, f64>, mut rewards: PyReadwriteArray1<'_, f64>,
        mut terminated: PyReadwriteArray1<'_, bool>, mut truncated: PyReadwriteArray1<'_, bool>, mut reset: PyReadwriteArray1<'_, bool>) -> PyResult<()> {
        let sc = Arc::clone(&self.eps[0].sc);
        let (n, d, nm) = (self.eps.len(), obs_dim(&sc), sc.model.muscles.len());
        let (u, rows) = crate::matrix(&actions, "actions", nm)?;
        if rows != n {
            return Err(input_err(InputError::new("actions", None, "shape", format!("{rows} rows given; there are {n} environments"))));
        }
        for (i, row) in u.chunks(nm).enumerate() {
            check_action(row, nm, &format!("actions[{i}]")).map_err(input_err)?;
        }
        if obs.shape() != [n, d] {
            return Err(PyValueError::new_err(format!("obs: shape {:?}; expected ({n}, {d})", obs.shape())));
        }
        let out = obs.as_slice_mut().map_err(|_| PyValueError::new_err("obs: the array must be C-contiguous"))?;
        let (rw, tm, tr, rs) = (slice_mut(&mut rewards, n, "rewards")?, terminated.as_slice_mut(), truncated.as_slice_mut(), reset.as_slice_mut());
        let (Ok(tm), Ok(tr), Ok(rs)) = (tm, tr, rs) else { return Err(PyValueError::new_err("terminated, truncated, reset: contiguous bool arrays")) };
        if tm.len() != n || tr.len() != n || rs.len() != n {
            return Err(PyValueError::new_err(format!("terminated, truncated, reset: {n} values each")));
        }
        match &self.pool {
            None => guarded(|| Self::run(&mut self.eps, &mut self.pending, u, out, &mut self.res, nm, d))?,
            Some(pool) => {
                self.act.clear();
                self.act.extend_from_slice(u);
                self.obs.resize(n * d, 0.0);
                let (eps, pending, act, buf, res) = (&mut self.eps, &mut self.pending, &self.act, &mut self.obs, &mut self.res);
                // one environment per task: an autoreset costs far more than a step, and
                // work stealing then spreads the others around it
                let chunk = 1;
                py.detach(|| guarded(|| pool.install(|| {
                    eps.par_chunks_mut(chunk).zip(pending.par_chunks_mut(chunk)).zip(act.par_chunks(chunk * nm)).zip(buf.par_chunks_mut(chunk * d))
                        .zip(res.par_chunks_mut(chunk)).for_each(|((((e, p), a), o), r)| Self::run(e, p, a, o, r, nm, d));
                })))?;
                out.copy_from_slice(&self.obs);
            }
        }
        for (i, r) in self.res.iter().enumerate() {
            (rw[i], tm[i], tr[i], rs[i]) = *r;
        }
        Ok(())
    }
    /// Environment `i`'s episode so far, as `EnvCore.summary`.
    fn summary(&self, i: usize) -> PyResult<String> {
        let ep = self.eps.get(i).ok_or_else(|| PyValueError::new_err(format!("no environment {i}")))?;
        let r = ep.r.as_ref().ok_or_else(ended)?;
        let s = guarded(|| r.summary_so_far())?;
        summary_json(&ep.sc, &s, None)
    }
}
