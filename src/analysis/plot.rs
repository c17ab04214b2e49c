//! Figures (PNG and SVG, no system libraries): one figure per group of curves, each panel
//! with the normative mean ± 2 SD band and one line per analysed gait.

use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

pub(crate) fn fonts() {
    REGISTER.call_once(|| {
        // DejaVu Sans is built in, so text renders the same on every machine.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// One curve to draw: label, 101-point mean (0..100 %) and optional SD.
pub(crate) struct Series<'a> {
    pub(crate) label: String,
    pub(crate) mean: &'a [f64],
    pub(crate) sd: Option<&'a [f64]>,
}

pub(crate) struct Panel<'a> {
    pub(crate) title: String,
    pub(crate) unit: &'static str,
    /// Normative 51-point mean and SD.
    pub(crate) band: Option<(&'a [f64], &'a [f64])>,
    pub(crate) series: Vec<Series<'a>>,
    /// Vertical line at foot off (% cycle) of the first series.
    pub(crate) foot_off: Option<f64>,
}

const COLORS: [RGBColor; 6] = [RGBColor(200, 30, 30), RGBColor(30, 90, 200), RGBColor(20, 140, 60), RGBColor(150, 60, 170),
    RGBColor(220, 130, 0), RGBColor(60, 60, 60)];

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, plotters::coord::Shift>, title: &str, panels: &[Panel]) -> Result<(), String>
where DB::ErrorType: 'static {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (top, body) = root.split_vertically(36);
    top.titled(title, ("sans-serif", 22)).map_err(e)?;
    let cols = if panels.len() > 2 { 2 } else { panels.len() };
    let rows = panels.len().div_ceil(cols);
    let areas = body.split_evenly((rows, cols));
    for (p, area) in panels.iter().zip(areas) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        let mut see = |v: f64| if v.is_finite() { lo = lo.min(v); hi = hi.max(v); };
        if let Some((m, s)) = p.band {
            for i in 0..m.len() { see(m[i] - 2.0 * s[i]); see(m[i] + 2.0 * s[i]); }
        }
        for s in &p.series {
            s.mean.iter().for_each(|v| see(*v));
        }
        if !lo.is_finite() { lo = -1.0; hi = 1.0; }
        let pad = 0.05 * (hi - lo).max(1e-6);
        let mut chart = ChartBuilder::on(&area)
            .caption(format!("{} ({})", p.title, p.unit), ("sans-serif", 16))
            .margin(8).x_label_area_size(28).y_label_area_size(48)
            .build_cartesian_2d(0.0..100.0, (lo - pad)..(hi + pad)).map_err(e)?;
        chart.configure_mesh().x_desc("% gait cycle").light_line_style(WHITE.mix(0.0)).label_style(("sans-serif", 12)).draw().map_err(e)?;
        if let Some((m, s)) = p.band {
            let pct: Vec<f64> = (0..m.len()).map(|i| i as f64 * 100.0 / (m.len() - 1) as f64).collect();
            let mut poly: Vec<(f64, f64)> = pct.iter().zip(m.iter().zip(s)).map(|(x, (m, s))| (*x, m + 2.0 * s)).collect();
            poly.extend(pct.iter().zip(m.iter().zip(s)).rev().map(|(x, (m, s))| (*x, m - 2.0 * s)));
            chart.draw_series(std::iter::once(Polygon::new(poly, RGBColor(170, 170, 170).mix(0.35).filled()))).map_err(e)?
                .label("normative mean ± 2 SD").legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], RGBColor(170, 170, 170).mix(0.5).filled()));
            chart.draw_series(LineSeries::new(pct.iter().zip(m).map(|(x, y)| (*x, *y)), BLACK.stroke_width(1))).map_err(e)?;
        }
        for (k, s) in p.series.iter().enumerate() {
            let c = COLORS[k % COLORS.len()];
            let n = s.mean.len();
            let pts = (0..n).map(|i| (i as f64 * 100.0 / (n - 1) as f64, s.mean[i])).filter(|p| p.1.is_finite());
            chart.draw_series(LineSeries::new(pts, c.stroke_width(2))).map_err(e)?
                .label(s.label.clone()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(2)));
            if let Some(sd) = s.sd {
                let up = (0..n).map(|i| (i as f64 * 100.0 / (n - 1) as f64, s.mean[i] + sd[i])).filter(|p| p.1.is_finite());
                let dn = (0..n).map(|i| (i as f64 * 100.0 / (n - 1) as f64, s.mean[i] - sd[i])).filter(|p| p.1.is_finite());
                chart.draw_series(LineSeries::new(up, c.mix(0.5).stroke_width(1))).map_err(e)?;
                chart.draw_series(LineSeries::new(dn, c.mix(0.5).stroke_width(1))).map_err(e)?;
            }
        }
        if let Some(fo) = p.foot_off {
            chart.draw_series(LineSeries::new(vec![(fo, lo - pad), (fo, hi + pad)], BLACK.mix(0.4).stroke_width(1))).map_err(e)?;
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK.mix(0.3))
            .label_font(("sans-serif", 11)).position(SeriesLabelPosition::UpperRight).draw().map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// Write `<stem>.png` and `<stem>.svg`.
pub(crate) fn figure(dir: &Path, stem: &str, title: &str, panels: &[Panel]) -> Result<(), String> {
    fonts();
    let rows = panels.len().div_ceil(if panels.len() > 2 { 2 } else { panels.len().max(1) });
    let size = (1100, 60 + 330 * rows as u32);
    png_and_svg(dir, stem, size, |a| draw(a, title, panels), |a| draw(a, title, panels))
}

type Area<DB> = DrawingArea<DB, plotters::coord::Shift>;

/// Render a figure as `<stem>.png` and `<stem>.svg`, each under a temporary name first and
/// then renamed, so results are never half written.
fn png_and_svg(dir: &Path, stem: &str, size: (u32, u32), png: impl FnOnce(Area<BitMapBackend>) -> Result<(), String>,
    svg: impl FnOnce(Area<SVGBackend>) -> Result<(), String>) -> Result<(), String> {
    let tmp_png = dir.join(format!(".{stem}.tmp.png"));
    let tmp_svg = dir.join(format!(".{stem}.tmp.svg"));
    png(BitMapBackend::new(&tmp_png, size).into_drawing_area())?;
    svg(SVGBackend::new(&tmp_svg, size).into_drawing_area())?;
    std::fs::rename(&tmp_png, dir.join(format!("{stem}.png"))).map_err(|e| e.to_string())?;
    std::fs::rename(&tmp_svg, dir.join(format!("{stem}.svg"))).map_err(|e| e.to_string())?;
    Ok(())
}

/// Ong 2019 Fig. 5 style: Z-score of each measure (x) per case (one colour per case), with
/// the +-2 SD lines. Writes `<stem>.png` and `<stem>.svg`.
pub(crate) fn z_figure(dir: &Path, stem: &str, title: &str, measures: &[String], cases: &[(String, Vec<(String, f64)>)]) -> Result<(), String> {
    fonts();
    fn draw_z<DB: DrawingBackend>(root: Area<DB>, title: &str, measures: &[String], cases: &[(String, Vec<(String, f64)>)]) -> Result<(), String>
    where DB::ErrorType: 'static {
        let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
        root.fill(&WHITE).map_err(e)?;
        let zmax = cases.iter().flat_map(|c| c.1.iter().map(|v| v.1.abs())).filter(|v| v.is_finite()).fold(3.0f64, f64::max).min(30.0);
        let n = measures.len() as f64;
        // the legend gets its own column instead of covering the last measure
        let legend_room = 1.6;
        let mut chart = ChartBuilder::on(&root).caption(title, ("sans-serif", 18)).margin(12).x_label_area_size(40).y_label_area_size(50)
            .build_cartesian_2d(-0.5..(n - 0.5 + legend_room), -zmax * 1.05..zmax * 1.05).map_err(e)?;
        let short = |m: &str| -> String {
            match m {
                "peak_ankle_plantarflexion_moment" => "peak PF moment".into(),
                "peak_propulsive_grf" => "peak propulsion".into(),
                "ankle_dorsiflexion_at_contact" => "DF at contact".into(),
                "mean_ankle_dorsiflexion_stance" => "mean DF stance".into(),
                "peak_knee_flexion_stance" => "knee flex stance".into(),
                "peak_hip_flexion_stance" => "hip flex stance".into(),
                other => other.replace('_', " "),
            }
        };
        let labels: Vec<String> = measures.iter().map(|m| short(m)).collect();
        chart.configure_mesh().y_desc("Z-score").x_labels(measures.len() + 2).x_label_formatter(&|x| {
            let i = x.round() as i64;
            if (x - i as f64).abs() < 0.01 && i >= 0 && (i as usize) < labels.len() { labels[i as usize].clone() } else { String::new() }
        }).x_label_style(("sans-serif", 12)).label_style(("sans-serif", 12)).draw().map_err(e)?;
        for z in [-2.0, 2.0] {
            chart.draw_series(LineSeries::new(vec![(-0.5, z), (n - 0.5, z)], BLACK.mix(0.4).stroke_width(1))).map_err(e)?;
        }
        let k = cases.len().max(1) as f64;
        for (ci, (name, vals)) in cases.iter().enumerate() {
            // colours repeat after COLORS.len() cases, so each repeat gets its own marker
            let c = COLORS[ci % COLORS.len()];
            let off = (ci as f64 - (k - 1.0) / 2.0) * 0.6 / k;
            let pts: Vec<(f64, f64)> = vals.iter().enumerate().filter(|(_, v)| v.1.is_finite()).map(|(i, v)| (i as f64 + off, v.1.clamp(-zmax, zmax))).collect();
            let style = c.filled();
            match (ci / COLORS.len()) % 3 {
                0 => chart.draw_series(pts.iter().map(|p| Circle::new(*p, 5, style))).map_err(e)?
                    .label(name.clone()).legend(move |(x, y)| Circle::new((x + 8, y), 5, style)),
                1 => chart.draw_series(pts.iter().map(|p| TriangleMarker::new(*p, 7, style))).map_err(e)?
                    .label(name.clone()).legend(move |(x, y)| TriangleMarker::new((x + 8, y), 7, style)),
                _ => chart.draw_series(pts.iter().map(|p| Cross::new(*p, 5, c.stroke_width(3)))).map_err(e)?
                    .label(name.clone()).legend(move |(x, y)| Cross::new((x + 8, y), 5, c.stroke_width(3))),
            };
        }
        chart.configure_series_labels().position(SeriesLabelPosition::UpperRight).background_style(WHITE.mix(0.8))
            .border_style(BLACK.mix(0.3)).label_font(("sans-serif", 11)).draw().map_err(e)?;
        root.present().map_err(e)?;
        Ok(())
    }
    png_and_svg(dir, stem, (1100, 650), |a| draw_z(a, title, measures, cases), |a| draw_z(a, title, measures, cases))
}

/// One panel of stacked contributions over the cycle: each layer's positive part stacked
/// up from zero and its negative part down, and the net (the sum of the layers) as a line.
pub(crate) struct StackedPanel<'a> {
    pub(crate) title: String,
    pub(crate) unit: &'static str,
    pub(crate) layers: Vec<(String, &'a [f64])>,
    /// Percent of the cycle drawn (0 to this), e.g. the mean foot off for stance.
    pub(crate) x_max: f64,
}

pub(crate) const LAYER_COLORS: [RGBColor; 14] = [RGBColor(31, 119, 180), RGBColor(255, 127, 14), RGBColor(44, 160, 44), RGBColor(214, 39, 40),
    RGBColor(148, 103, 189), RGBColor(140, 86, 75), RGBColor(227, 119, 194), RGBColor(188, 189, 34), RGBColor(23, 190, 207),
    RGBColor(127, 127, 127), RGBColor(174, 199, 232), RGBColor(255, 187, 120), RGBColor(152, 223, 138), RGBColor(255, 152, 150)];

fn draw_stacked<DB: DrawingBackend>(root: Area<DB>, title: &str, panels: &[StackedPanel]) -> Result<(), String>
where DB::ErrorType: 'static {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (top, body) = root.split_vertically(36);
    top.titled(title, ("sans-serif", 22)).map_err(e)?;
    for (p, area) in panels.iter().zip(body.split_evenly((panels.len(), 1))) {
        let n = p.layers.first().map(|l| l.1.len()).unwrap_or(0);
        let pct = |i: usize| i as f64 * 100.0 / (n.max(2) - 1) as f64;
        let shown: Vec<usize> = (0..n).filter(|&i| pct(i) <= p.x_max + 1e-9).collect();
        let (mut up, mut down) = (vec![0.0; n], vec![0.0; n]);
        let mut bands = Vec::new();
        for (_, y) in &p.layers {
            let (lo_up, lo_dn) = (up.clone(), down.clone());
            for i in 0..n {
                let v = if y[i].is_finite() { y[i] } else { 0.0 };
                if v >= 0.0 { up[i] += v } else { down[i] += v }
            }
            bands.push((lo_up, up.clone(), lo_dn, down.clone()));
        }
        let hi = shown.iter().map(|&i| up[i]).fold(1e-9, f64::max);
        let lo = shown.iter().map(|&i| down[i]).fold(-1e-9, f64::min);
        let pad = 0.05 * (hi - lo);
        let mut chart = ChartBuilder::on(&area).caption(format!("{} ({})", p.title, p.unit), ("sans-serif", 16))
            .margin(8).x_label_area_size(28).y_label_area_size(56)
            .build_cartesian_2d(0.0..p.x_max, (lo - pad)..(hi + pad)).map_err(e)?;
        chart.configure_mesh().x_desc("% gait cycle").light_line_style(WHITE.mix(0.0)).label_style(("sans-serif", 12)).draw().map_err(e)?;
        for (k, ((label, _), (a0, a1, b0, b1))) in p.layers.iter().zip(&bands).enumerate() {
            let c = LAYER_COLORS[k % LAYER_COLORS.len()];
            for (lo_edge, hi_edge) in [(a0, a1), (b0, b1)] {
                let mut poly: Vec<(f64, f64)> = shown.iter().map(|&i| (pct(i), hi_edge[i])).collect();
                poly.extend(shown.iter().rev().map(|&i| (pct(i), lo_edge[i])));
                chart.draw_series(std::iter::once(Polygon::new(poly, c.mix(0.85).filled()))).map_err(e)?;
            }
            chart.draw_series(std::iter::once(Rectangle::new([(0.0, 0.0), (0.0, 0.0)], c.filled()))).map_err(e)?
                .label(label.clone()).legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], c.filled()));
        }
        let net = shown.iter().map(|&i| (pct(i), up[i] + down[i]));
        chart.draw_series(LineSeries::new(net, BLACK.stroke_width(2))).map_err(e)?
            .label("net").legend(|(x, y)| PathElement::new(vec![(x, y), (x + 14, y)], BLACK.stroke_width(2)));
        chart.configure_series_labels().background_style(WHITE.mix(0.85)).border_style(BLACK.mix(0.3))
            .label_font(("sans-serif", 10)).position(SeriesLabelPosition::UpperRight).draw().map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// Write `<stem>.png` and `<stem>.svg` of stacked panels, one above the other.
pub(crate) fn stacked_figure(dir: &Path, stem: &str, title: &str, panels: &[StackedPanel]) -> Result<(), String> {
    fonts();
    let size = (1100, 60 + 360 * panels.len() as u32);
    png_and_svg(dir, stem, size, |a| draw_stacked(a, title, panels), |a| draw_stacked(a, title, panels))
}
