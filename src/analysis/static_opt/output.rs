//! Static optimization's files: the table, per-frame forces, figures and the JSON report.

use super::{CriterionResult, FrameData, ONOFF_FRACTION, RESERVE_WEIGHT, RESERVE_WEIGHT_LINEAR, SPECIFIC_TENSION_PA};
use crate::analysis::plot::{figure, Panel, Series};
use crate::analysis::{mean_sd, normalise, num, Cycle};
use crate::io::write_atomic;
use crate::model::{side_of, Model};
use serde_json::{json, Value};
use std::path::Path;

/// Header of static_opt.csv, the printed table's columns.
pub(crate) const TABLE_COLUMNS: [&str; 7] = ["criterion", "muscle", "force_rmse_N", "force_r", "activation_r", "onoff_agreement", "max_reserve_Nm"];

/// A number for a table or CSV cell: NaN (an undefined correlation) as "nan".
fn cell(x: f64, digits: usize) -> String {
    if x.is_finite() { format!("{x:.digits$}") } else { "nan".into() }
}

/// Reserves span from 1e-6 N m (muscles suffice) to hundreds (they cannot): in e-notation.
fn cell_e(x: f64) -> String {
    if x.is_finite() { format!("{x:.2e}") } else { "nan".into() }
}

/// static_opt.csv's rows (and the printed table's): criterion, muscle and the scores.
pub(crate) fn table_rows(model: &Model, results: &[CriterionResult]) -> Vec<[String; 7]> {
    let mut rows = Vec::new();
    for r in results {
        for (m, s) in model.muscles.iter().zip(&r.scores) {
            rows.push([r.criterion.name().to_string(), m.name.clone(), cell(s.force_rmse, 2), cell(s.force_r, 4), cell(s.activation_r, 4),
                cell(s.onoff_agreement, 4), cell_e(r.reserves.max)]);
        }
    }
    rows
}

/// The forces of one criterion over time: per muscle the true and SO force, the
/// excitation and the SO activation; per coordinate the reserve.
fn forces_csv(model: &Model, frames: &[FrameData], r: &CriterionResult) -> std::io::Result<String> {
    let mut header = vec!["time".to_string()];
    for m in &model.muscles {
        header.extend(["true_force_N", "so_force_N", "excitation", "so_activation"].map(|col| format!("{}.{col}", m.name)));
    }
    for &c in frames.first().map(|f| f.problem.coordinates.as_slice()).unwrap_or(&[]) {
        header.push(format!("reserve.{}_Nm", model.coordinates[c].name));
    }
    header.push("max_reserve_Nm".into());
    crate::io::csv_rows::table(&header, |t| {
        for (f, sol) in frames.iter().zip(&r.solutions) {
            t.number(f.time)?;
            for (mf, (force, act)) in f.muscles.iter().zip(sol.force.iter().zip(&sol.activation)) {
                for v in [mf.true_force, *force, mf.excitation, *act] {
                    t.number(v)?;
                }
            }
            for v in &sol.reserve {
                t.number(*v)?;
            }
            t.number(sol.max_reserve)?;
            t.end_row()?;
        }
        Ok(())
    })
}

/// Mean over `cycles` of a signal sampled at `t`, time-normalised to 101 points.
fn cycle_mean(t: &[f64], y: &[f64], cycles: &[Cycle]) -> Vec<f64> {
    let curves: Vec<Vec<f64>> = cycles.iter().map(|c| normalise(t, y, c.strike, c.next, 101)).collect();
    mean_sd(&curves).0
}

/// True and SO force over the right leg's gait cycle (mean over cycles), a panel per
/// right-leg muscle (every muscle if none is named `_r`): `forces_<criterion>.png/.svg`.
fn force_figure(dir: &Path, model: &Model, frames: &[FrameData], r: &CriterionResult, cycles: &[Cycle]) -> Result<(), String> {
    let t: Vec<f64> = frames.iter().map(|f| f.time).collect();
    let mut chosen: Vec<usize> = (0..model.muscles.len()).filter(|&m| side_of(&model.muscles[m].name) == 1).collect();
    if chosen.is_empty() {
        chosen = (0..model.muscles.len()).collect();
    }
    let curves: Vec<(Vec<f64>, Vec<f64>)> = chosen.iter().map(|&m| {
        let truth: Vec<f64> = frames.iter().map(|f| f.muscles[m].true_force).collect();
        let so: Vec<f64> = r.solutions.iter().map(|s| s.force[m]).collect();
        (cycle_mean(&t, &truth, cycles), cycle_mean(&t, &so, cycles))
    }).collect();
    let off = cycles.iter().map(|c| 100.0 * (c.off - c.strike) / (c.next - c.strike)).sum::<f64>() / cycles.len().max(1) as f64;
    let panels: Vec<Panel> = chosen.iter().zip(&curves).map(|(&m, (truth, so))| Panel {
        title: model.muscles[m].name.clone(),
        unit: "N",
        band: None,
        series: vec![Series { label: "simulated (truth)".into(), mean: truth, sd: None },
            Series { label: format!("static optimization {}", r.criterion.name()), mean: so, sd: None }],
        foot_off: (!cycles.is_empty()).then_some(off),
    }).collect();
    // (the formula is in static_opt.json: with it the title would not fit the figure)
    let title = format!("Static optimization {}: muscle force, mean of {} right-leg cycles", r.criterion.name(), cycles.len());
    figure(dir, &format!("forces_{}", r.criterion.name()), &title, &panels)
}

/// static_opt.json: settings, the inverse-dynamics check and, per criterion, the reserves
/// and every muscle's scores.
pub(crate) fn report_json(source: &str, model: &Model, frames: &[FrameData], results: &[CriterionResult]) -> Value {
    let id_error = frames.iter().fold(0.0f64, |a, f| a.max(f.id_error));
    let residual = frames.iter().fold(0.0f64, |a, f| a.max(f.residual));
    let criteria: Vec<Value> = results.iter().map(|r| {
        let muscles: Vec<Value> = model.muscles.iter().zip(&r.scores).map(|(m, s)| json!({
            "muscle": m.name, "force_rmse_N": num(s.force_rmse), "force_r": num(s.force_r), "activation_r": num(s.activation_r),
            "true_activation_r": num(s.true_activation_r), "onoff_agreement": num(s.onoff_agreement),
        })).collect();
        let rs = &r.reserves;
        json!({
            "criterion": r.criterion.name(), "formula": r.criterion.formula(), "seconds": r.seconds,
            "max_reserve_Nm": rs.max, "max_reserve_time_s": rs.time, "max_reserve_coordinate": rs.coordinate,
            "mean_frame_max_reserve_Nm": rs.mean_of_frame_max, "frames_reserve_above_1Nm": rs.frames_above_1nm,
            "unsolved_frames": rs.unsolved_frames,
            "max_reserve_per_coordinate_Nm": rs.per_coordinate.iter().map(|(c, v)| (c.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
            "muscles": muscles,
        })
    }).collect();
    json!({
        "source": source, "model": model.name, "frames": frames.len(),
        "time_range_s": [frames.first().map(|f| f.time), frames.last().map(|f| f.time)],
        "settings": { "reserve_weight_per_Nm2": RESERVE_WEIGHT, "reserve_weight_linear_per_Nm_IV": RESERVE_WEIGHT_LINEAR,
            "specific_tension_Pa": SPECIFIC_TENSION_PA, "onoff_fraction_of_range": ONOFF_FRACTION },
        "inverse_dynamics": { "max_relative_error_vs_muscle_forces": id_error, "max_pelvis_residual": residual },
        "criteria": criteria,
    })
}

/// Write every output into `dir` (which must exist): forces_<criterion>.csv and figures,
/// static_opt.csv and static_opt.json. Returns the names written.
pub(crate) fn write_outputs(dir: &Path, source: &str, model: &Model, frames: &[FrameData], results: &[CriterionResult], right_cycles: &[Cycle])
    -> Result<Vec<String>, Box<dyn std::error::Error>> {
    let mut written = Vec::new();
    let path = |name: &str| dir.join(name);
    for r in results {
        let name = format!("forces_{}.csv", r.criterion.name());
        write_atomic(&path(&name), forces_csv(model, frames, r)?.as_bytes()).map_err(|e| crate::io::with_path(e, &path(&name)))?;
        written.push(name);
        force_figure(dir, model, frames, r, right_cycles).map_err(|e| format!("{}: figure: {e}", dir.display()))?;
        written.push(format!("forces_{}.png", r.criterion.name()));
        written.push(format!("forces_{}.svg", r.criterion.name()));
    }
    let table = crate::io::csv_rows::table(&TABLE_COLUMNS, |t| {
        for row in table_rows(model, results) {
            row.iter().try_for_each(|c| t.text(c))?;
            t.end_row()?;
        }
        Ok(())
    })?;
    write_atomic(&path("static_opt.csv"), table.as_bytes()).map_err(|e| crate::io::with_path(e, &path("static_opt.csv")))?;
    written.push("static_opt.csv".into());
    let json = serde_json::to_string_pretty(&report_json(source, model, frames, results))?;
    write_atomic(&path("static_opt.json"), json.as_bytes()).map_err(|e| crate::io::with_path(e, &path("static_opt.json")))?;
    written.push("static_opt.json".into());
    Ok(written)
}
