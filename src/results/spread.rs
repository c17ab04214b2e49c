//! The run-to-run spread of an optimization's prediction: each run of the last set is an
//! independent search of the same problem, so its best point is rolled out once at the end
//! (the runs' bests and best.par: at most runs + 1 rollouts, in parallel), its gait analysed
//! (`analysis::analyse`, default options) and the gait measures' mean, SD and range over the
//! runs reported beside best.par's (`analysis::spread`).

use crate::analysis::spread::{measure_spread, measures_of, Spread, Stats};
use crate::optim::protocol::Progress;
use crate::scenario::Scenario;

/// Trajectory rows for the analysis: every 10 ms, as `results::resolve_result` evaluates.
const ROW_INTERVAL: f64 = 0.01;

/// The gait measures of one point's rollout, or why there are none.
fn gait_of(sc: &Scenario, x: &[f64]) -> Result<Vec<f64>, String> {
    let every = ((ROW_INTERVAL / sc.simulation.step).round() as u64).max(1);
    let (s, table) = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| crate::rollout::rollout_recorded(sc, x, every)))
        .map_err(|_| "the rollout failed".to_string())?.map_err(|e| e.to_string())?;
    if s.diverged {
        return Err(format!("diverged after {:.2} s", s.duration));
    }
    let tr = crate::analysis::Trajectory::parse("rollout", &table).map_err(|e| e.to_string())?;
    let a = crate::analysis::analyse(&tr, &sc.model, &crate::analysis::Options::default(), None).map_err(|e| match s.fell {
        true => format!("fell after {:.2} s ({})", s.duration, e.message),
        false => e.message,
    })?;
    let m = measures_of(&a);
    if m.iter().any(|v| !v.is_finite()) {
        return Err("a measure is not defined for its gait".into());
    }
    Ok(m)
}

/// Roll out best.par's point and each run's best of the current (last) set on `threads`
/// threads and report the spread. A run whose best point was not kept (a checkpoint of an
/// earlier build) is left out and named.
pub fn spread(sc: &Scenario, progress: &Progress, threads: usize) -> std::io::Result<Spread> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads.max(1)).build().map_err(|e| std::io::Error::other(e.to_string()))?;
    let mut points: Vec<&[f64]> = vec![&progress.best_x];
    // best.par is usually one run's best; that run's rollout is then not repeated
    let index: Vec<Option<usize>> = progress.run_best.iter().map(|b| b.x.as_deref().map(|x| {
        points.iter().position(|p| *p == x).unwrap_or_else(|| { points.push(x); points.len() - 1 })
    })).collect();
    let gaits = crate::optim::parallel::map_each(&pool, &points, |x| gait_of(sc, x));
    let mut left_out = Vec::new();
    let runs: Vec<Option<Vec<f64>>> = index.iter().enumerate().map(|(r, i)| match i.map(|i| &gaits[i]) {
        Some(Ok(m)) => Some(m.clone()),
        Some(Err(why)) => { left_out.push(format!("run {r}: {why}")); None }
        None => { left_out.push(format!("run {r}: its best point was not kept (a checkpoint of an earlier build)")); None }
    }).collect();
    let fs: Vec<f64> = progress.run_best.iter().filter(|b| b.x.is_some()).map(|b| b.f).collect();
    Ok(Spread {
        set: progress.set,
        runs: progress.run_best.len(),
        analysed: runs.iter().flatten().count(),
        j: Stats::of(&fs),
        measures: measure_spread(gaits[0].as_ref().ok().map(Vec::as_slice), &runs),
        left_out,
    })
}
