//! Files of an analysis: curves.csv, analysis.json, figures, report.html, the stick-figure
//! animation (animated SVG) and an OpenSim motion file.

use super::plot::{figure, Panel, Series};
use super::{curve_unit, Analysis, Trajectory, CURVE_NAMES};
use crate::engine::{body_point, kinematics, State};
use crate::io::write_atomic;
use crate::model::Model;
use nalgebra::Vector2;
use std::fmt::Write as _;
use std::path::Path;

pub(crate) fn curves_csv(a: &Analysis, n: usize) -> std::io::Result<String> {
    let store = if n == 101 { &a.curves } else { &a.curves51 };
    let mut header = vec!["percent_cycle".to_string()];
    for name in CURVE_NAMES {
        for leg in ["r", "l", "both"] {
            header.extend([format!("{name}_{leg}_mean"), format!("{name}_{leg}_sd")]);
        }
    }
    crate::io::csv_rows::table(&header, |t| {
        for i in 0..n {
            t.number(100.0 * i as f64 / (n - 1) as f64)?;
            for name in CURVE_NAMES {
                for (m, sd) in &store[name] {
                    t.number(m[i])?;
                    t.number(sd[i])?;
                }
            }
            t.end_row()?;
        }
        Ok(())
    })
}

const GROUPS: [(&str, &str, &[&str]); 3] = [
    ("angles", "Joint angles", &["hip_flexion", "knee_flexion", "ankle_dorsiflexion", "pelvic_tilt"]),
    ("moments", "Internal joint moments", &["hip_extension_moment", "knee_extension_moment", "ankle_plantarflexion_moment"]),
    ("grf", "Ground reaction", &["grf_horizontal", "grf_vertical"]),
];

fn pretty(name: &str) -> String {
    name.replace('_', " ")
}

/// Figures for one or more analyses (overlaid); the normative band is the first analysis's
/// reference group.
pub(crate) fn figures(dir: &Path, list: &[(&str, &Analysis)]) -> Result<Vec<String>, String> {
    let mut written = Vec::new();
    let first = list[0].1;
    for (stem, title, names) in GROUPS {
        let panels: Vec<Panel> = names.iter().map(|n| Panel {
            title: pretty(n),
            unit: curve_unit(n),
            band: first.reference.as_ref().and_then(|g| g.curves.get(*n)).map(|(m, s)| (m.as_slice(), s.as_slice())),
            series: series_of(list, n),
            foot_off: first.spatiotemporal.iter().find(|s| s.0 == "stance").map(|s| s.1),
        }).collect();
        let who = if list.len() == 1 { "right and left legs (mean over cycles)" } else { "simulations (both legs' mean)" };
        let t = match &first.reference {
            Some(g) => format!("{title}: {who} and Schwartz 2008 {} (mean ± 2 SD)", g.name),
            None => title.to_string(),
        };
        figure(dir, stem, &t, &panels)?;
        written.push(stem.to_string());
    }
    Ok(written)
}

/// The lines of one panel: one analysis shows its right and left legs, several show each
/// one's mean over both legs.
fn series_of<'a>(list: &[(&str, &'a Analysis)], curve: &str) -> Vec<Series<'a>> {
    match list {
        [(_, a)] => ["right", "left"].iter().enumerate().map(|(side, label)| Series { label: label.to_string(), mean: &a.curves[curve][side].0,
            sd: None }).collect(),
        _ => list.iter().map(|(label, a)| Series { label: label.to_string(), mean: &a.curves[curve][2].0, sd: None }).collect(),
    }
}

pub(crate) fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A table cell with `d` decimals, `-` where the number is undefined.
pub(crate) fn f(v: f64, d: usize) -> String {
    if v.is_finite() { format!("{v:.d$}") } else { "-".into() }
}

/// Self-contained HTML: tables, the SVG figures and the animation inline.
pub(crate) fn report_html(dir: &Path, title: &str, list: &[(&str, &Analysis)], animation: Option<&str>) -> Result<String, String> {
    let mut h = String::new();
    let _ = write!(h, "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{}</title>\n<style>body{{font-family:sans-serif;margin:24px;max-width:1150px}}table{{border-collapse:collapse;margin:8px 0 20px}}td,th{{border:1px solid #bbb;padding:3px 8px;text-align:right}}th{{background:#eee}}td:first-child{{text-align:left}}.fig svg{{max-width:100%;height:auto}}</style></head><body>\n", esc(title));
    let _ = writeln!(h, "<h1>{}</h1>", esc(title));
    for (label, a) in list {
        let _ = writeln!(h, "<p><b>{}</b>: {} (model {}, leg length {:.3} m, dimensionless speed {:.3}; reference: {})</p>", esc(label), esc(&a.source),
            esc(&a.model), a.leg_length, a.dimensionless_speed, a.reference.as_ref().map(|g| format!("Schwartz et al. 2008, {}", g.name)).unwrap_or("none".into()));
    }
    // spatio-temporal
    h.push_str("<h2>Spatio-temporal</h2><table><tr><th>measure</th><th>unit</th>");
    for (label, _) in list { let _ = write!(h, "<th>{}</th>", esc(label)); }
    if list.len() == 2 { h.push_str("<th>difference</th>"); }
    h.push_str("<th>Ong et al. 2019, self-selected</th></tr>\n");
    for (i, (name, _, unit)) in list[0].1.spatiotemporal.iter().enumerate() {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td>", pretty(name), unit);
        let vals: Vec<f64> = list.iter().map(|(_, a)| a.spatiotemporal.get(i).map(|s| s.1).unwrap_or(f64::NAN)).collect();
        // counts are whole numbers
        let digits = if *unit == "count" { 0 } else { 3 };
        for v in &vals { let _ = write!(h, "<td>{}</td>", f(*v, digits)); }
        if list.len() == 2 { let _ = write!(h, "<td>{}</td>", f(vals[1] - vals[0], digits)); }
        match super::paper::self_selected(name) {
            Some((v, source)) => { let _ = write!(h, "<td title=\"{}\">{} <small>({})</small></td>", esc(&source), f(v, 2), esc(&source)); }
            None => h.push_str("<td>-</td>"),
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n<h2>Discrete measures (Ong et al. 2019, Fig. 5)</h2><table><tr><th>measure</th><th>unit</th>");
    for (label, _) in list { let _ = write!(h, "<th>{}</th><th>Z</th>", esc(label)); }
    h.push_str("<th>normative mean</th><th>normative SD</th></tr>\n");
    for (i, (name, _, unit)) in list[0].1.discrete.iter().enumerate() {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td>", pretty(name), unit);
        for (_, a) in list {
            let v = a.discrete.get(i).map(|d| d.1).unwrap_or(f64::NAN);
            let z = a.discrete_z.get(name).map(|z| z.2).unwrap_or(f64::NAN);
            let _ = write!(h, "<td>{}</td><td>{}</td>", f(v, 3), f(z, 2));
        }
        let (m, s) = list[0].1.discrete_z.get(name).map(|z| (z.0, z.1)).unwrap_or((f64::NAN, f64::NAN));
        let _ = writeln!(h, "<td>{}</td><td>{}</td></tr>", f(m, 3), f(s, 3));
    }
    h.push_str("</table>\n");
    // beside the best run's measures: how far the optimization's runs scatter
    if let (1, Some(sp)) = (list.len(), &list[0].1.spread) {
        h.push_str(&super::spread::spread_html(sp));
    }
    if let [(_, a)] = list {
        h.push_str(&super::asymmetry::sides_html(&a.sides));
    }
    table1_section(&mut h, list);
    for (stem, title, _) in GROUPS {
        let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).map_err(|e| e.to_string())?;
        let body = svg.find("<svg").map(|i| &svg[i..]).unwrap_or(&svg);
        let _ = writeln!(h, "<h2>{title}</h2><div class=\"fig\">{body}</div>");
    }
    if let (1, Some((main, other))) = (list.len(), &list[0].1.induced) {
        h.push_str(&super::induced_output::report_section(&dir.join("induced"), &[(list[0].0, main)], Some(other)));
    }
    if let Some(anim) = animation {
        let body = anim.find("<svg").map(|i| &anim[i..]).unwrap_or(anim);
        let _ = writeln!(h, "<h2>Motion</h2><div class=\"fig\">{body}</div>");
    }
    h.push_str("<p>Conventions: angles in degrees with flexion, dorsiflexion and anterior pelvic tilt positive; internal moments (sum of muscle and ligament torques at the joint) in N m/kg with hip and knee extensor and ankle plantarflexor positive; ground reaction in body weights, forward and upward positive. Cycles start at foot strike (vertical ground reaction rising through the threshold); the first steps are skipped.</p>\n</body></html>\n");
    Ok(h)
}

/// Table 1 of Ong et al. 2019: each result's RMSE, NCC and whether the paper's criterion
/// holds, beside the paper's own values and where they stand in the article.
fn table1_section(h: &mut String, list: &[(&str, &Analysis)]) {
    h.push_str("<h2>Curves against the normative group (Ong et al. 2019, Table 1)</h2><table><tr><th>curve</th><th>unit</th>");
    for (label, _) in list { let _ = write!(h, "<th>{0} RMSE (SD)</th><th>{0} NCC</th><th>{0} criterion</th>", esc(label)); }
    h.push_str("<th>Ong et al. 2019 RMSE (SD)</th><th>Ong et al. 2019 NCC</th><th>source</th></tr>\n");
    for name in CURVE_NAMES {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td>", pretty(name), curve_unit(name));
        for (_, a) in list {
            let c = a.comparison.iter().find(|c| c.0 == name);
            let (rmse, ncc) = (c.map(|c| c.1).unwrap_or(f64::NAN), c.map(|c| c.2).unwrap_or(f64::NAN));
            let met = match super::paper::criterion_met(name, rmse, ncc) { Some(true) => "met", Some(false) => "not met", None => "-" };
            let _ = write!(h, "<td>{}</td><td>{}</td><td>{met}</td>", f(rmse, 2), f(ncc, 2));
        }
        match super::paper::table1(name) {
            Some(r) => { let _ = writeln!(h, "<td>{}</td><td>{}</td><td>{}</td></tr>", f(r.rmse, 2), f(r.ncc, 2), esc(&r.source)); }
            None => h.push_str("<td>-</td><td>-</td><td>not in Table 1</td></tr>\n"),
        }
    }
    let _ = writeln!(h, "</table>\n<p>Criterion (the paper's abstract): RMSE below {} SD, and NCC above {} for every curve but the knee moment. The paper's columns are their self-selected gait (data/reference/ong2019/table1.csv); the ground reaction rows cover stance only, in the paper and here (docs/analysis.md).</p>",
        super::paper::RMSE_BOUND, super::paper::NCC_BOUND);
}

/// Stick figure of the walk as an animated SVG (SMIL), camera following the pelvis.
pub(crate) fn animation_svg(model: &Model, tr: &Trajectory, max_seconds: f64) -> Result<String, crate::error::InputError> {
    let t = tr.col("time")?;
    if t.is_empty() {
        return Err(crate::error::InputError::new(&tr.file, None, "time", "the trajectory has no rows"));
    }
    let fps = 25.0;
    let t_end = t.last().copied().unwrap_or(0.0).min(t[0] + max_seconds);
    let frames: Vec<f64> = (0..).map(|k| t[0] + k as f64 / fps).take_while(|x| *x <= t_end).collect();
    let coords: Vec<Option<&[f64]>> = model.coordinates.iter().map(|c| tr.col(&c.name).ok()).collect();
    let (lines, sphere_lines) = stick_lines(model);
    let mut st = State::new(model);
    let scale = 300.0; // px per m
    let (w, h, ground_y) = (700.0, 520.0, 470.0);
    let mut xs: Vec<Vec<[f64; 4]>> = vec![Vec::new(); lines.len() + sphere_lines.len()];
    let mut ticks = Vec::new();
    for &ft in &frames {
        for (ci, c) in coords.iter().enumerate() {
            if let Some(v) = c { st.q[ci] = super::interp(t, v, ft); }
        }
        kinematics(model, &mut st);
        let cam = model.coordinate_index("pelvis_tx").map(|i| st.q[i]).unwrap_or(0.0);
        let px = |p: Vector2<f64>| [w / 2.0 + (p.x - cam) * scale, ground_y - (p.y - model.ground_height) * scale];
        for (k, (a, la, b, lb)) in lines.iter().enumerate() {
            let pa = px(body_point(model, &st, *a, *la));
            let pb = px(body_point(model, &st, *b, *lb));
            xs[k].push([pa[0], pa[1], pb[0], pb[1]]);
        }
        for (k, (sa, pa, sb, pb, _)) in sphere_lines.iter().enumerate() {
            let a = px(st.seg[*sa].point(pa));
            let b = px(st.seg[*sb].point(pb));
            xs[lines.len() + k].push([a[0], a[1], b[0], b[1]]);
        }
        ticks.push(-(cam * scale).rem_euclid(0.5 * scale));
    }
    let dur = frames.len() as f64 / fps;
    let mut s = svg_ground(w, h, ground_y, scale, &ticks, dur);
    for (k, series) in xs.iter().enumerate() {
        let color = if k >= lines.len() {
            if sphere_lines[k - lines.len()].4 == 1 { "#c81e1e" } else { "#1e5ac8" }
        } else {
            let b = &model.bodies[lines[k].2];
            if b.name.ends_with("_r") { "#c81e1e" } else if b.name.ends_with("_l") { "#1e5ac8" } else { "#222" }
        };
        let first = series[0];
        let _ = write!(s, "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{color}\" stroke-width=\"5\" stroke-linecap=\"round\">", first[0], first[1], first[2], first[3]);
        for (ai, attr) in ["x1", "y1", "x2", "y2"].iter().enumerate() {
            let vals: Vec<String> = series.iter().map(|v| format!("{:.1}", v[ai])).collect();
            let _ = write!(s, "<animate attributeName=\"{attr}\" values=\"{}\" dur=\"{dur:.2}s\" repeatCount=\"indefinite\" calcMode=\"discrete\"/>", vals.join(";"));
        }
        s.push_str("</line>\n");
    }
    let _ = write!(s, "<text x=\"10\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">{} s of simulated walking, right leg red, left leg blue</text>\n</svg>\n", f(dur, 1));
    Ok(s)
}

/// A stick-figure line between two body points, and one along a sole (segment points, side).
type BodyLine = (usize, Vector2<f64>, usize, Vector2<f64>);
type SoleLine = (usize, Vector2<f64>, usize, Vector2<f64>, i8);

/// Lines to draw: every body to its parent body, the torso to the head point, the soles
/// through the contact spheres.
fn stick_lines(model: &Model) -> (Vec<BodyLine>, Vec<SoleLine>) {
    let mut lines: Vec<BodyLine> = Vec::new();
    for (bi, b) in model.bodies.iter().enumerate() {
        if let Some(p) = b.parent {
            lines.push((p, Vector2::zeros(), bi, Vector2::zeros()));
        }
    }
    if let (Some((hseg, hp)), Some(torso)) = (&model.head_point, model.body_index("torso")) {
        // head point is in segment coordinates; express through the torso body frame
        let tb = &model.bodies[torso];
        if tb.segment == *hseg {
            let (s, c) = tb.angle.sin_cos();
            let d = hp - tb.origin;
            lines.push((torso, Vector2::zeros(), torso, Vector2::new(c * d.x + s * d.y, -s * d.x + c * d.y)));
        }
    }
    let mut soles = Vec::new();
    for side in [1i8, -1] {
        let sp: Vec<_> = model.spheres.iter().filter(|s| s.side == side).collect();
        for w in sp.windows(2) {
            soles.push((w[0].segment, w[0].pos, w[1].segment, w[1].pos, side));
        }
    }
    (lines, soles)
}

/// The SVG header with the ground line and its tick marks, which scroll with the camera.
fn svg_ground(w: f64, h: f64, ground_y: f64, scale: f64, ticks: &[f64], dur: f64) -> String {
    let mut s = String::new();
    let _ = write!(s, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n");
    let _ = write!(s, "<line x1=\"0\" y1=\"{ground_y}\" x2=\"{w}\" y2=\"{ground_y}\" stroke=\"#444\" stroke-width=\"2\"/>\n<g>");
    let mut x = -0.5 * scale;
    while x < w + scale {
        let _ = write!(s, "<line x1=\"{x:.1}\" y1=\"{ground_y}\" x2=\"{:.1}\" y2=\"{}\" stroke=\"#888\"/>", x - 10.0, ground_y + 12.0);
        x += 0.5 * scale;
    }
    let tv: Vec<String> = ticks.iter().map(|v| format!("{v:.1} 0")).collect();
    let _ = writeln!(s, "<animateTransform attributeName=\"transform\" type=\"translate\" values=\"{}\" dur=\"{dur:.2}s\" repeatCount=\"indefinite\" calcMode=\"discrete\"/></g>", tv.join(";"));
    s
}

/// OpenSim motion file (.mot): time and every coordinate (angles in degrees), plus the
/// locked lumbar angle when the model welds the torso.
pub(crate) fn motion_mot(model: &Model, tr: &Trajectory) -> Result<String, crate::error::InputError> {
    let t = tr.col("time")?;
    let mut names: Vec<String> = vec!["time".into()];
    let mut cols: Vec<Vec<f64>> = vec![t.to_vec()];
    for c in &model.coordinates {
        let v = tr.col(&c.name)?;
        names.push(c.name.clone());
        cols.push(if c.rotational { v.iter().map(|x| x.to_degrees()).collect() } else { v.to_vec() });
    }
    if model.coordinate_index("lumbar_extension").is_none()
        && let (Some(torso), Some(pelvis)) = (model.body_index("torso"), model.body_index("pelvis")) {
            let (tb, pb) = (&model.bodies[torso], &model.bodies[pelvis]);
            if tb.segment == pb.segment {
                names.push("lumbar_extension".into());
                cols.push(vec![(tb.angle - pb.angle).to_degrees(); t.len()]);
            }
        }
    let mut s = format!("gaitsim\nversion=1\nnRows={}\nnColumns={}\ninDegrees=yes\nendheader\n{}\n", t.len(), names.len(), names.join("\t"));
    for i in 0..t.len() {
        let row: Vec<String> = cols.iter().map(|c| format!("{:.6}", c[i])).collect();
        s.push_str(&row.join("\t"));
        s.push('\n');
    }
    Ok(s)
}

/// Write every output of a single analysis into `dir`.
pub(crate) fn write_all(dir: &Path, a: &Analysis, model: &Model, tr: &Trajectory) -> Result<Vec<String>, Box<dyn std::error::Error>> {
    std::fs::create_dir_all(dir)?;
    write_atomic(&dir.join("analysis.json"), serde_json::to_string_pretty(&a.to_json())?.as_bytes())?;
    write_atomic(&dir.join("curves.csv"), curves_csv(a, 101)?.as_bytes())?;
    write_atomic(&dir.join("curves_51.csv"), curves_csv(a, 51)?.as_bytes())?;
    figures(dir, &[("simulation", a)])?;
    let anim = animation_svg(model, tr, 6.0)?;
    write_atomic(&dir.join("animation.svg"), anim.as_bytes())?;
    write_atomic(&dir.join("motion.mot"), motion_mot(model, tr)?.as_bytes())?;
    let mut files: Vec<String> = ["analysis.json", "curves.csv", "curves_51.csv", "angles.png", "angles.svg", "moments.png", "moments.svg",
        "grf.png", "grf.svg", "animation.svg", "motion.mot", "report.html"].iter().map(|s| s.to_string()).collect();
    if let Some((main, other)) = &a.induced {
        let written = super::induced_output::write_induced(&dir.join("induced"), &a.source, main, Some(other))?;
        files.extend(written.into_iter().map(|f| format!("induced/{f}")));
    }
    let html = report_html(dir, &format!("Gait analysis: {}", a.source), &[("simulation", a)], Some(&anim))?;
    write_atomic(&dir.join("report.html"), html.as_bytes())?;
    Ok(files)
}
