//! `gaitsim static-opt`: static optimization of a result's gait, scored against the
//! simulation's own muscle forces and excitations (docs/static_optimization.md).

use crate::error::InputError;
use crate::model::Model;
use std::path::PathBuf;
use std::time::Instant;
use super::CmdResult;
use crate::analysis::static_opt::{self as so, Criterion};

#[derive(clap::Args)]
pub struct Args {
    /// An optimize folder (best.par, inputs/) or an evaluate folder (summary.yaml).
    pub(crate) result: String,
    /// Recruitment criterion: I, II, III, IV, physiological, opensim, or all (several: comma-separated).
    #[arg(long)]
    pub(crate) criterion: String,
    /// Output folder (default: RESULT/static_opt).
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    /// Replace the files of an existing output folder.
    #[arg(long)]
    pub(crate) force: bool,
}

/// `--criterion`: a name, a comma-separated list, or `all`; in the order given, each once.
fn criteria(arg: &str) -> Result<Vec<Criterion>, InputError> {
    if arg.trim().eq_ignore_ascii_case("all") {
        return Ok(Criterion::ALL.to_vec());
    }
    let mut out = Vec::new();
    for name in arg.split(',') {
        let c = Criterion::from_name(name).ok_or_else(|| InputError::new("command line", None, "--criterion",
            format!("unknown criterion `{}` (use {})", name.trim(), Criterion::NAMES)))?;
        if !out.contains(&c) {
            out.push(c);
        }
    }
    Ok(out)
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { result, criterion, out, force } = a;
    let list = criteria(&criterion)?;
    let out = out.unwrap_or_else(|| PathBuf::from(&result).join("static_opt"));
    crate::io::guard_overwrite(&out, crate::io::Replacing::Contents { what: "files" }, force, "--out")?;
    let t0 = Instant::now();
    let (sc, x) = crate::results::load_result(&result)?;
    let model = &*sc.model;
    let replay = crate::analysis::frames::replay(&sc, &x, 0.02, 2);
    let right = replay.events[0].cycles.clone();
    if replay.events.iter().all(|l| l.cycles.is_empty()) {
        return Err(InputError::new(&result, None, "RESULT", format!(
            "no full gait cycle after the first 2 steps in {:.2} s of simulation (fell or too short)", replay.frames.last().map(|f| f.time).unwrap_or(0.0))).into());
    }
    let frames = so::analysed_frames(model, &replay);
    eprintln!("{result}: {} frames in {} + {} gait cycles (replayed and evaluated in {:.1} s)", frames.len(),
        replay.events[0].cycles.len(), replay.events[1].cycles.len(), t0.elapsed().as_secs_f64());
    let mut results = Vec::new();
    for c in list {
        let r = so::run_criterion(model, &frames, c, replay.step);
        eprintln!("criterion {}: {:.1} s, largest reserve {:.2e} N m ({} at {:.3} s), {} frames unsolved", c.name(), r.seconds,
            r.reserves.max, r.reserves.coordinate, r.reserves.time, r.reserves.unsolved_frames);
        results.push(r);
    }
    std::fs::create_dir_all(&out).map_err(|e| crate::io::with_path(e, &out))?;
    let files = so::write_outputs(&out, &result, model, &frames, &results, &right)?;
    print_table(model, &results);
    let id = frames.iter().fold(0.0f64, |a, f| a.max(f.id_error));
    outln!("inverse dynamics vs muscle generalized forces: largest relative difference {id:.2e}");
    if results.iter().any(|r| r.criterion == Criterion::III) && results.iter().any(|r| r.criterion == Criterion::II) {
        outln!("note: with one specific tension for all muscles, criterion III has the same minimiser as II");
    }
    outln!("wrote {} files to {} in {:.1} s", files.len(), out.display(), t0.elapsed().as_secs_f64());
    Ok(())
}

fn print_table(model: &Model, results: &[so::CriterionResult]) {
    let c = so::TABLE_COLUMNS;
    outln!("{:<13} {:<13} {:>12} {:>8} {:>12} {:>15} {:>14}", c[0], c[1], c[2], c[3], c[4], c[5], c[6]);
    for r in so::table_rows(model, results) {
        outln!("{:<13} {:<13} {:>12} {:>8} {:>12} {:>15} {:>14}", r[0], r[1], r[2], r[3], r[4], r[5], r[6]);
    }
}
