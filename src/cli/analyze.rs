//! `gaitsim analyze`: Gait analysis of a result against normative data (Schwartz et al. 2008).

use crate::io::write_atomic;
use crate::results::resolve_result;
use std::path::PathBuf;
use super::CmdResult;
use super::prepare_out;
use crate::analysis::induced_cycles::{induced_cycles, InducedCycles};

#[derive(clap::Args)]
// negative numbers parse as values, so `--duration -1` is refused by name
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// An evaluate folder (trajectory.csv, summary.yaml) or an optimize folder (best.par, inputs/).
    #[arg(required_unless_present = "compare")]
    pub(crate) result: Option<String>,
    /// Overlay several results in the same plots, with a table of differences.
    #[arg(long, num_args = 2.., conflicts_with = "result")]
    pub(crate) compare: Vec<String>,
    /// Normative group (VerySlow, Slow, Free, Fast, VeryFast); default: nearest in dimensionless speed.
    #[arg(long)]
    pub(crate) reference: Option<String>,
    /// Output folder (default: RESULT/analysis, or compare/ for --compare).
    #[arg(long)]
    pub(crate) out: Option<PathBuf>,
    /// Vertical ground reaction threshold for contact, in body weights.
    #[arg(long, default_value_t = 0.02, value_parser = super::values::body_weights)]
    pub(crate) grf_threshold: f64,
    /// Degrees added to hip flexion (Ong et al. 2019 used 11.6 for the pelvis definition).
    #[arg(long, default_value_t = 0.0, value_parser = super::values::hip_offset)]
    pub(crate) hip_offset: f64,
    /// Steps skipped at the start.
    #[arg(long, default_value_t = 2)]
    pub(crate) skip_steps: usize,
    /// Replace an existing analysis folder.
    #[arg(long)]
    pub(crate) force: bool,
}

pub(crate) fn run(a: Args) -> CmdResult {
    let Args { result, compare, reference, out, grf_threshold, hip_offset, skip_steps, force } = a;
    let opts = crate::analysis::Options { grf_threshold, hip_offset_deg: hip_offset, skip_steps, reference };
    if let Some(r) = result {
        let out = out.unwrap_or_else(|| PathBuf::from(&r).join("analysis"));
        prepare_out(&out, force)?;
        let (tr, sc, cot) = resolve_result(&r, &out.join("evaluate"), &|l| eprintln!("{l}"))?;
        let mut a = crate::analysis::analyse(&tr, &sc.model, &opts, cot)?;
        a.induced = induced_of(&r, &opts);
        // an optimize folder's summary.yaml holds the spread of its runs (none: an evaluation, or an older result)
        a.spread = crate::results::Summary::read(&PathBuf::from(&r).join("summary.yaml")).ok().and_then(|s| s.spread);
        let files = crate::analysis::output::write_all(&out, &a, &sc.model, &tr)?;
        outln!("reference: {}, dimensionless speed {:.3}", a.reference.as_ref().map(|g| g.name.as_str()).unwrap_or("-"), a.dimensionless_speed);
        for (k, v, u) in &a.spatiotemporal {
            outln!("{k}: {v:.3} {u}");
        }
        outln!("{:<28} {:>8} {:>6}", "curve", "RMSE/SD", "NCC");
        for (k, r, c) in &a.comparison {
            outln!("{k:<28} {r:>8.2} {c:>6.2}");
        }
        outln!("{:<34} {:>9} {:>9} {:>9} {:>8}", "side measure", "right", "left", "R - L", "SI (%)");
        for m in &a.sides {
            let v = |x: Option<f64>| x.map(|x| format!("{x:.3}")).unwrap_or("-".into());
            outln!("{:<34} {:>9} {:>9} {:>9} {:>8}", format!("{} ({})", m.measure, m.unit), v(m.right.as_ref().map(|s| s.mean)),
                v(m.left.as_ref().map(|s| s.mean)), v(m.difference), m.symmetry_index.map(|x| format!("{x:.1}")).unwrap_or("-".into()));
        }
        outln!("wrote {} files to {}", files.len(), out.display());
    } else {
        let out = out.unwrap_or_else(|| PathBuf::from("compare"));
        prepare_out(&out, force)?;
        let mut items = Vec::new();
        for (i, r) in compare.iter().enumerate() {
            let (tr, sc, cot) = resolve_result(r, &out.join(format!("evaluate{}", i + 1)), &|l| eprintln!("{l}"))?;
            let a = crate::analysis::analyse(&tr, &sc.model, &opts, cot)?;
            items.push((r.clone(), a));
        }
        std::fs::create_dir_all(&out)?;
        let list: Vec<(&str, &crate::analysis::Analysis)> = items.iter().map(|(l, a)| (l.as_str(), a)).collect();
        crate::analysis::output::figures(&out, &list)?;
        let html = crate::analysis::output::report_html(&out, "Gait comparison", &list, None)?;
        write_atomic(&out.join("report.html"), html.as_bytes())?;
        let json = serde_json::json!({ "results": items.iter().map(|(l, a)| serde_json::json!({"result": l, "analysis": a.to_json()})).collect::<Vec<_>>() });
        write_atomic(&out.join("compare.json"), serde_json::to_string_pretty(&json)?.as_bytes())?;
        outln!("{:<34} {}", "measure", compare.join("  "));
        for (i, (k, _, u)) in items[0].1.discrete.iter().enumerate() {
            let vals: Vec<String> = items.iter().map(|(_, a)| format!("{:.3}", a.discrete[i].1)).collect();
            outln!("{:<34} {}", format!("{k} ({u})"), vals.join("  "));
        }
        outln!("wrote {}", out.display());
    }
    Ok(())
}

/// Induced accelerations of a result under both foot constraints (docs/analysis.md), or
/// None with the reason on stderr: the gait analysis stands without them.
fn induced_of(result: &str, opts: &crate::analysis::Options) -> Option<(InducedCycles, InducedCycles)> {
    use crate::analysis::induced::Constraint;
    let run = || -> Result<(InducedCycles, InducedCycles), Box<dyn std::error::Error>> {
        let (sc, x) = crate::results::load_result(result)?;
        let replay = crate::analysis::frames::replay(&sc, &x, opts.grf_threshold, opts.skip_steps);
        let at = |c| induced_cycles(&sc.model, &replay, c, crate::analysis::induced::DEFAULT_THRESHOLD_N);
        Ok((at(Constraint::Rolling)?, at(Constraint::Point)?))
    };
    run().map_err(|e| eprintln!("no induced accelerations: {e}")).ok()
}
