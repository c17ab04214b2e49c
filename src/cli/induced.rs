//! `gaitsim induced`: induced acceleration analysis of a result over its gait cycles.

use std::path::PathBuf;
use super::CmdResult;
use super::prepare_out;
use crate::analysis::induced::Constraint;
use crate::analysis::induced_cycles::{induced_cycles, InducedCycles};

#[derive(clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// An optimize folder (best.par, inputs/) or an evaluate folder (summary.yaml).
    #[arg(required_unless_present = "compare")]
    pub(crate) result: Option<String>,
    /// Overlay two or more results (for example the healthy gait and a deficit).
    #[arg(long, num_args = 2.., conflicts_with = "result")]
    pub(crate) compare: Vec<String>,
    /// How a loaded foot is held: `rolling` (one rolling constraint at the centre of
    /// pressure) or `point` (every loaded contact sphere held in place).
    #[arg(long, default_value = "rolling", value_parser = constraint)]
    pub(crate) constraint: Constraint,
    /// A foot (for `point`, a sphere) is constrained while its vertical force exceeds this (N).
    #[arg(long, default_value_t = crate::analysis::induced::DEFAULT_THRESHOLD_N, value_parser = super::values::force)]
    pub(crate) threshold: f64,
    /// Output folder (default: RESULT/induced, or induced_compare/ for --compare).
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    /// Vertical ground reaction threshold for gait events, in body weights (as `analyze`).
    #[arg(long, default_value_t = 0.02, value_parser = super::values::body_weights)]
    pub(crate) grf_threshold: f64,
    /// Steps skipped at the start (as `analyze`).
    #[arg(long, default_value_t = 2)]
    pub(crate) skip_steps: usize,
    /// Replace an existing analysis in the output folder.
    #[arg(long)]
    pub(crate) force: bool,
}

fn constraint(s: &str) -> Result<Constraint, String> {
    match s {
        "rolling" => Ok(Constraint::Rolling),
        "point" => Ok(Constraint::Point),
        _ => Err(format!("`{s}`: expected rolling or point")),
    }
}

/// The analysis of one result under `c`, and under the other constraint for comparison.
fn analyse(dir: &str, c: Constraint, a: &Args) -> Result<(InducedCycles, InducedCycles), Box<dyn std::error::Error>> {
    let (sc, x) = crate::results::load_result(dir)?;
    let replay = crate::analysis::frames::replay(&sc, &x, a.grf_threshold, a.skip_steps);
    let main = induced_cycles(&sc.model, &replay, c, a.threshold).map_err(|e| format!("{dir}: {e}"))?;
    let other = if c == Constraint::Rolling { Constraint::Point } else { Constraint::Rolling };
    let alt = induced_cycles(&sc.model, &replay, other, a.threshold).map_err(|e| format!("{dir}: {e}"))?;
    Ok((main, alt))
}

pub(crate) fn run(a: Args) -> CmdResult {
    let c = a.constraint;
    if let Some(r) = &a.result {
        let out = a.out.clone().unwrap_or_else(|| PathBuf::from(r).join("induced"));
        prepare_out(&out, a.force)?;
        let (main, alt) = analyse(r, c, &a)?;
        let files = crate::analysis::induced_output::write_induced(&out, r, &main, Some(&alt))?;
        print_table(&[(r.as_str(), &main)]);
        outln!("wrote {} files to {}", files.len(), out.display());
    } else {
        let out = a.out.clone().unwrap_or_else(|| PathBuf::from("induced_compare"));
        prepare_out(&out, a.force)?;
        let mut items = Vec::new();
        for r in &a.compare {
            items.push((r.clone(), analyse(r, c, &a)?.0));
        }
        let list: Vec<(&str, &InducedCycles)> = items.iter().map(|(l, r)| (l.as_str(), r)).collect();
        let files = crate::analysis::induced_output::write_compare(&out, &list)?;
        print_table(&list);
        outln!("wrote {} files to {}", files.len(), out.display());
    }
    Ok(())
}

/// Single-limb-stance support (vertical mass-centre acceleration) and knee acceleration of
/// the key muscles, gravity and velocity, per result.
fn print_table(list: &[(&str, &InducedCycles)]) {
    outln!("single-limb stance, mean over cycles: vertical mass-centre acceleration (m/s^2) / knee flexion acceleration (rad/s^2)");
    let names: Vec<&str> = crate::analysis::induced_output::KEY_MUSCLES.iter().copied().chain(["gravity", "velocity"]).collect();
    for (label, r) in list {
        outln!("{label} ({} constraint, {} cycles):", r.constraint.name(), r.cycles);
        for n in &names {
            if let Some(s) = r.sources.iter().find(|s| s.label == *n) {
                outln!("  {n:<10} {:>8.3} {:>8.2}", s.single_limb[1].0, s.single_limb[3].0);
            }
        }
        outln!("  {:<10} {:>8.3} {:>8.2}", "sum", r.sum.single_limb[1].0, r.sum.single_limb[3].0);
        outln!("  {:<10} {:>8.3} {:>8.2}", "actual", r.actual.single_limb[1].0, r.actual.single_limb[3].0);
    }
}
