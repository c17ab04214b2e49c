//! `gaitsim bench`: Single-threaded rollout speed of the full model.

use crate::engine::State;
use crate::error::InputError;
use crate::rollout;
use crate::scenario;
use crate::simulate::Excitation;
use crate::simulate::SimOptions;
use std::ops::ControlFlow;
use std::time::Instant;
use super::CmdResult;
use super::check_threads;
use super::integration_label;
use super::integration_overrides;
use super::model_arg;
use super::model_step;
use super::scenario_values;


#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    #[arg(long)]
    pub(crate) model: Option<String>,
    #[arg(long, default_value_t = 10.0, value_parser = super::values::duration)]
    pub(crate) duration: f64,
    #[arg(long, value_parser = super::values::step)]
    pub(crate) step: Option<f64>,
    /// Integrator override: semi_implicit_euler, rk4 or semi_explicit_euler2 (with
    /// --scenario, as `evaluate --integrator`).
    #[arg(long, value_parser = super::values::integrator)]
    pub(crate) integrator: Option<crate::model::Integrator>,
    /// semi_explicit_euler2's accuracy.
    #[arg(long, value_parser = super::values::accuracy)]
    pub(crate) accuracy: Option<f64>,
    /// Timed repetitions; the median is reported.
    #[arg(long, default_value_t = 5, value_parser = clap::builder::RangedU64ValueParser::<usize>::new().range(1..=10_000))]
    pub(crate) repeats: usize,
    /// Closed-loop mode: time rollouts of this scenario (controller, objective) instead.
    #[arg(long, conflicts_with = "model")]
    pub(crate) scenario: Option<String>,
    /// Parameters for the closed-loop rollouts (default: the scenario's means).
    #[arg(long, requires = "scenario")]
    pub(crate) par: Option<String>,
    /// Thread counts to time in closed-loop mode.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    pub(crate) threads: Vec<usize>,
}

pub(crate) fn run(a: Args) -> CmdResult {
    match a.scenario.clone() {
        Some(path) => closed_loop(path, a),
        None => open_loop(a),
    }
}

fn closed_loop(path: String, a: Args) -> CmdResult {
    let Args { par, threads, repeats, integrator, step, accuracy, .. } = a;
    // Closed-loop rollouts as the optimizer runs them: a batch of 16 identical
    // rollouts per thread count; rollouts/s is what one generation sees.
    for &t in &threads {
        check_threads(t)?;
    }
    let mut sc = scenario::load(&path)?;
    integration_overrides(&mut sc, integrator, step, accuracy)?;
    let x = scenario_values(&sc, &par)?;
    let one = rollout::rollout(&sc, &x);
    outln!("scenario: {} ({} parameters), rollout {} {:.2} s of {} s, {} integration steps{}",
        sc.name, sc.params.len(), if one.fell { "falls after" } else { "walks" }, one.duration, sc.simulation.duration, one.integration_steps,
        if one.substeps > 0 { format!(" ({} accepted substeps, {} rejected)", one.substeps, one.rejected_substeps) } else { String::new() });
    outln!("integration: {}", integration_label(&sc.model));
    for &t in &threads {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(t).build()?;
        let batch = 16 * t;
        let items: Vec<usize> = (0..batch).collect();
        let mut walls = Vec::new();
        for _ in 0..repeats.max(1) {
            let t0 = Instant::now();
            let n: u64 = crate::optim::parallel::map_each(&pool, &items, |_| rollout::rollout(&sc, &x).integration_steps).iter().sum();
            walls.push((t0.elapsed().as_secs_f64(), n));
        }
        walls.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (wall, steps) = walls[walls.len() / 2];
        let factor = |wall: f64| one.duration * batch as f64 / wall / t as f64;
        // the fastest repeat too: on a shared host contention only ever slows a run down
        outln!("threads {t}: {:.1} rollouts/s, {:.3} us/step/thread, real-time factor {:.0} per thread (median of {}; fastest {:.0})",
            batch as f64 / wall, wall * t as f64 / steps as f64 * 1e6, factor(wall), walls.len(), factor(walls[0].0));
    }
    Ok(())
}

/// How often the integration error trace compares the two runs (s).
const TRACE_INTERVAL: f64 = 0.01;

fn open_loop(a: Args) -> CmdResult {
    let Args { model, duration, step, integrator, accuracy, repeats, .. } = a;
    let mut model = model_arg(&model)?;
    if let Some(i) = integrator {
        model.integrator = i;
    }
    if let Some(acc) = accuracy {
        if model.integrator != crate::model::Integrator::SemiExplicitEuler2 {
            return Err(InputError::new("command line", None, "--accuracy", "only semi_explicit_euler2 takes an accuracy").into());
        }
        model.integration_accuracy = acc;
    }
    let step = match step { Some(h) => h, None => model_step(&model)? };
    if duration < step {
        return Err(InputError::new("command line", None, "--duration", format!("{duration} s is shorter than one step of {step} s")).into());
    }
    let exc = Excitation::Demo;
    let fresh = || scenario::start::grounded_state(&model);
    let mut walls = Vec::new();
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let mut st = fresh();
        let t0 = Instant::now();
        let s = crate::simulate::run(&model, &mut st, &exc, &SimOptions { duration, step, output_interval: duration }, None);
        walls.push(t0.elapsed().as_secs_f64());
        last = Some((s, st.se2.steps, st.se2.rejected));
    }
    walls.sort_by(|a, b| a.total_cmp(b));
    let wall = walls[walls.len() / 2];
    let (s, substeps, rejected) = last.unwrap();
    // Integration error: the same start and excitation at step/10, compared every 10 ms
    // over the first second (before the open-loop model has fallen); both runs are
    // `simulate`'s own loop, observed, so the error measured is that of the command.
    let window = duration.min(1.0);
    let trace = |h: f64| -> Vec<(State, f64)> {
        let mut out = Vec::new();
        let mut keep = |st: &State| {
            out.push((st.clone(), st.grf[0].y + st.grf[1].y));
            ControlFlow::Continue(())
        };
        crate::simulate::run(&model, &mut fresh(), &exc, &SimOptions { duration: window, step: h, output_interval: TRACE_INTERVAL }, Some(&mut keep));
        out
    };
    let coarse = trace(step);
    let fine = trace(step / 10.0);
    let (mut ang, mut lin, mut grf) = (0.0f64, 0.0f64, 0.0f64);
    for ((a, ga), (b, gb)) in coarse.iter().zip(fine.iter()) {
        for (i, c) in model.coordinates.iter().enumerate() {
            let d = (a.q[i] - b.q[i]).abs();
            if c.rotational { ang = ang.max(d.to_degrees()) } else { lin = lin.max(d * 1000.0) }
        }
        grf = grf.max((ga - gb).abs() / (model.total_mass * -model.gravity.y) * 100.0);
    }
    outln!("model: {} ({} dof, {} muscles, {} contact spheres, {} ligaments)", model.name, model.ndof(),
        model.muscles.len(), model.spheres.len(), model.ligaments.len());
    // (tools/bench_opensim.py reads "integrator: NAME, step: H s")
    outln!("integrator: {}, step: {step} s{}", model.integrator.name(), if model.integrator == crate::model::Integrator::SemiExplicitEuler2 {
        format!(" (its maximum step and the interval of each call), accuracy {}", model.integration_accuracy) } else { String::new() });
    outln!("simulated: {:.3} s in {} steps{}{} (median of {} runs)", s.simulated_time, s.steps,
        if substeps > 0 { format!(" ({substeps} accepted substeps, {rejected} rejected)") } else { String::new() },
        if s.diverged { " (diverged)" } else { "" }, walls.len());
    outln!("wall: {:.4} s, {:.3} us/step", wall, wall / s.steps.max(1) as f64 * 1e6);
    outln!("error_vs_step/10 over first {window} s: max joint angle {ang:.3} deg, max pelvis translation {lin:.3} mm, max vertical GRF {grf:.2} %BW");
    outln!("rollouts_per_second ({duration} s rollout, 1 thread): {:.2}", 1.0 / wall);
    outln!("real_time_factor: {:.1}", s.simulated_time / wall);
    // the fastest run too: on a shared host contention only ever slows a run down
    outln!("real_time_factor_fastest: {:.1}", s.simulated_time / walls[0]);
    Ok(())
}
