//! Files of an induced acceleration analysis: a CSV per target (each source's mean and SD
//! over the cycle), the single-limb-stance table, analysis.json, stacked figures over stance
//! and report.html; and the overlay of two results (`--compare`).

use super::induced::{TARGETS, TARGET_UNITS};
use super::induced_cycles::{InducedCycles, SourceStats};
use super::num;
use super::output::{esc, f as cell};
use super::plot::{figure, stacked_figure, Panel, Series, StackedPanel};
use crate::io::{csv_rows, write_atomic};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;

/// Muscles whose contributions the note and the figures single out (Arnold et al. 2005,
/// Steele et al. 2010), by their names without side in the Ong et al. 2019 model.
pub(crate) const KEY_MUSCLES: [&str; 5] = ["soleus", "gastroc", "vasti", "glut_max", "rect_fem"];

/// Targets drawn in the stacked figure: support, progression, knee.
const STACKED_TARGETS: [usize; 3] = [1, 0, 3];

/// `<target>.csv`-style table: percent, then mean and SD of every series.
fn curves_csv(series: &[&SourceStats], k: usize) -> std::io::Result<String> {
    let mut header = vec!["percent".to_string()];
    header.extend(series.iter().flat_map(|src| [format!("{}.mean", src.label), format!("{}.sd", src.label)]));
    csv_rows::table(&header, |t| {
        for i in 0..101 {
            t.number(i as f64)?;
            for src in series {
                let (m, sd) = &src.curves[k];
                t.number(m[i])?;
                t.number(sd[i])?;
            }
            t.end_row()?;
        }
        Ok(())
    })
}

/// Single-limb-stance mean and SD of every source and target.
fn single_limb_csv(list: &[SourceStats]) -> std::io::Result<String> {
    let mut header = vec!["source".to_string()];
    header.extend(TARGETS.iter().flat_map(|t| [format!("{t}.mean"), format!("{t}.sd")]));
    csv_rows::table(&header, |t| {
        for src in list {
            t.text(&src.label)?;
            for (m, sd) in &src.single_limb {
                t.number(*m)?;
                t.number(*sd)?;
            }
            t.end_row()?;
        }
        Ok(())
    })
}

/// analysis.json's `induced` object: settings, the check, single-limb-stance averages.
pub(crate) fn to_json(r: &InducedCycles, other: Option<&InducedCycles>) -> Value {
    let table = |list: &[SourceStats]| -> Value {
        let mut o = serde_json::Map::new();
        for src in list {
            let mut t = serde_json::Map::new();
            for (k, name) in TARGETS.iter().enumerate() {
                let (m, sd) = src.single_limb[k];
                t.insert(name.to_string(), json!({"mean": num(m), "sd": num(sd)}));
            }
            o.insert(src.label.clone(), Value::Object(t));
        }
        Value::Object(o)
    };
    let check: Vec<Value> = TARGETS.iter().zip(&r.check).map(|(t, (d, a))| json!({"target": t, "rms_sum_minus_actual": num(*d), "rms_actual": num(*a)})).collect();
    let mut v = json!({
        "constraint": r.constraint.name(), "threshold_N": r.threshold_n, "cycles": r.cycles, "single_limb_cycles": r.single_limb_cycles,
        "foot_off_percent": num(r.foot_off), "units": TARGETS.iter().zip(TARGET_UNITS).map(|(t, u)| json!({"target": t, "unit": u})).collect::<Vec<_>>(),
        "single_limb_stance": table(&r.sources), "single_limb_stance_per_newton": table(&r.per_newton),
        "actual_single_limb_stance": table(std::slice::from_ref(&r.actual)), "check": check,
    });
    if let Some(o) = other {
        v[format!("single_limb_stance_{}", o.constraint.name())] = table(&o.sources);
    }
    v
}

/// Stacked layers for one target: each muscle of the cycle's leg, the other leg's muscles
/// together, gravity, velocity, and ligaments with the rest.
fn layers(r: &InducedCycles, k: usize) -> Vec<(String, Vec<f64>)> {
    let mut out: Vec<(String, Vec<f64>)> = Vec::new();
    let mut contra = vec![0.0; 101];
    let mut rest = vec![0.0; 101];
    for s in &r.sources {
        let m = &s.curves[k].0;
        if s.label.ends_with("_contra") {
            contra.iter_mut().zip(m).for_each(|(a, b)| *a += b);
        } else if s.label == "ligaments" || s.label == "other" {
            rest.iter_mut().zip(m).for_each(|(a, b)| *a += b);
        } else {
            out.push((s.label.clone(), m.clone()));
        }
    }
    out.push(("other leg's muscles".into(), contra));
    out.push(("ligaments and rest".into(), rest));
    out
}

/// Write every file of one analysis into `dir`; returns their names.
pub(crate) fn write_induced(dir: &Path, source: &str, r: &InducedCycles, other: Option<&InducedCycles>) -> Result<Vec<String>, Box<dyn std::error::Error>> {
    std::fs::create_dir_all(dir)?;
    let mut files = Vec::new();
    for (k, t) in TARGETS.iter().enumerate() {
        let mut all: Vec<&SourceStats> = r.sources.iter().collect();
        all.push(&r.sum);
        all.push(&r.actual);
        write_atomic(&dir.join(format!("induced_{t}.csv")), curves_csv(&all, k)?.as_bytes())?;
        let per_n: Vec<&SourceStats> = r.per_newton.iter().collect();
        write_atomic(&dir.join(format!("per_newton_{t}.csv")), curves_csv(&per_n, k)?.as_bytes())?;
        files.extend([format!("induced_{t}.csv"), format!("per_newton_{t}.csv")]);
    }
    write_atomic(&dir.join("single_limb_stance.csv"), single_limb_csv(&r.sources)?.as_bytes())?;
    write_atomic(&dir.join("single_limb_stance_per_newton.csv"), single_limb_csv(&r.per_newton)?.as_bytes())?;
    let json = json!({"result": source, "induced": to_json(r, other)});
    write_atomic(&dir.join("analysis.json"), serde_json::to_string_pretty(&json)?.as_bytes())?;
    let data: Vec<Vec<(String, Vec<f64>)>> = STACKED_TARGETS.iter().map(|&k| layers(r, k)).collect();
    let panels: Vec<StackedPanel> = STACKED_TARGETS.iter().zip(&data).map(|(&k, l)| StackedPanel {
        title: format!("{} induced by each source", TARGETS[k].replace('_', " ")), unit: TARGET_UNITS[k],
        layers: l.iter().map(|(n, v)| (n.clone(), v.as_slice())).collect(), x_max: r.foot_off.clamp(1.0, 100.0),
    }).collect();
    stacked_figure(dir, "induced_stance", &format!("Induced accelerations over stance ({} constraint)", r.constraint.name()), &panels)?;
    write_atomic(&dir.join("report.html"), report_html(dir, &[(source, r)], other)?.as_bytes())?;
    files.extend(["single_limb_stance.csv", "single_limb_stance_per_newton.csv", "analysis.json", "induced_stance.png", "induced_stance.svg", "report.html"].map(String::from));
    Ok(files)
}

/// Overlay of several results: a panel per key muscle (vertical mass-centre acceleration)
/// with one line per result, and the single-limb-stance table side by side.
pub(crate) fn write_compare(dir: &Path, list: &[(&str, &InducedCycles)]) -> Result<Vec<String>, Box<dyn std::error::Error>> {
    std::fs::create_dir_all(dir)?;
    let mut panels = Vec::new();
    for (k, unit) in [(1usize, "m/s^2"), (3, "rad/s^2")] {
        for m in KEY_MUSCLES {
            let series: Vec<Series> = list.iter().filter_map(|(label, r)| r.sources.iter().find(|s| s.label == m)
                .map(|s| Series { label: label.to_string(), mean: &s.curves[k].0, sd: Some(&s.curves[k].1) })).collect();
            panels.push(Panel { title: format!("{m}: {}", TARGETS[k].replace('_', " ")), unit, band: None, series, foot_off: Some(list[0].1.foot_off) });
        }
    }
    figure(dir, "induced_compare", "Induced accelerations: comparison", &panels)?;
    let json = json!({"results": list.iter().map(|(l, r)| json!({"result": l, "induced": to_json(r, None)})).collect::<Vec<_>>()});
    write_atomic(&dir.join("compare.json"), serde_json::to_string_pretty(&json)?.as_bytes())?;
    write_atomic(&dir.join("report.html"), report_html(dir, list, None)?.as_bytes())?;
    Ok(["induced_compare.png", "induced_compare.svg", "compare.json", "report.html"].map(String::from).to_vec())
}

/// The induced-acceleration section of a report: settings, the single-limb-stance table of
/// every source (per result), the check against the simulation, and the figures in `dir`.
pub(crate) fn report_section(dir: &Path, list: &[(&str, &InducedCycles)], other: Option<&InducedCycles>) -> String {
    let mut h = String::from("<h2>Induced accelerations</h2>\n");
    for (label, r) in list {
        let _ = writeln!(h, "<p><b>{}</b>: {} constraint at feet loaded above {} N; {} cycles ({} with single-limb stance); foot off at {:.0} % of the cycle.</p>",
            esc(label), r.constraint.name(), r.threshold_n, r.cycles, r.single_limb_cycles, r.foot_off);
    }
    h.push_str("<h3>Single-limb stance averages (mean over cycles)</h3><table><tr><th>source</th>");
    for (label, _) in list {
        for k in [1usize, 0, 3] {
            let _ = write!(h, "<th>{} {} ({})</th>", esc(label), TARGETS[k].replace('_', " "), TARGET_UNITS[k]);
        }
    }
    if let Some(o) = other {
        let _ = write!(h, "<th>{} constraint: com vertical</th>", o.constraint.name());
    }
    h.push_str("</tr>\n");
    let of = |r: &InducedCycles, label: &str, k: usize| r.sources.iter().find(|s| s.label == label).map(|s| s.single_limb[k].0).unwrap_or(f64::NAN);
    for s in &list[0].1.sources {
        let _ = write!(h, "<tr><td>{}</td>", esc(&s.label));
        for (_, r) in list {
            for k in [1usize, 0, 3] {
                let _ = write!(h, "<td>{}</td>", cell(of(r, &s.label, k), 3));
            }
        }
        if let Some(o) = other {
            let _ = write!(h, "<td>{}</td>", cell(of(o, &s.label, 1), 3));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n<h3>Contributions against the simulation (RMS over the analysed frames)</h3><table><tr><th>target</th><th>unit</th><th>sum - actual</th><th>actual</th></tr>\n");
    for (k, (d, a)) in list[0].1.check.iter().enumerate() {
        let _ = writeln!(h, "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>", TARGETS[k], TARGET_UNITS[k], cell(*d, 3), cell(*a, 3));
    }
    h.push_str("</table>\n");
    for stem in ["induced_stance", "induced_compare"] {
        if let Ok(svg) = std::fs::read_to_string(dir.join(format!("{stem}.svg"))) {
            let body = svg.find("<svg").map(|i| &svg[i..]).unwrap_or(&svg);
            let _ = writeln!(h, "<div class=\"fig\">{body}</div>");
        }
    }
    h.push_str("<p>Sources are named for the cycle's leg: a muscle of that leg by its name without side, the other leg's with <code>_contra</code>; <code>velocity</code> holds the Coriolis and centripetal terms, <code>other</code> the contact of feet not held by a constraint. Targets: mass-centre accelerations forward and up, joint angular accelerations toward hip flexion, knee flexion and ankle dorsiflexion, and the ground reaction of the cycle's foot (docs/analysis.md).</p>\n");
    h
}

fn report_html(dir: &Path, list: &[(&str, &InducedCycles)], other: Option<&InducedCycles>) -> Result<String, String> {
    let mut h = String::from("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Induced accelerations</title>\n<style>body{font-family:sans-serif;margin:24px;max-width:1150px}table{border-collapse:collapse;margin:8px 0 20px}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}th{background:#eee}td:first-child{text-align:left}.fig svg{max-width:100%;height:auto}</style></head><body>\n");
    h.push_str(&report_section(dir, list, other));
    h.push_str("</body></html>\n");
    Ok(h)
}
