//! The convergence figure of an optimization: best J so far by generation, one line per
//! run of every set, each set after the first marked where it starts. Rendered in memory
//! (PNG bytes and SVG text) so the result folder gets it through `io::write_atomic`, like
//! every other file an optimization keeps current.

use super::plot::{fonts, LAYER_COLORS};
use plotters::prelude::*;

/// One run of one set: its best J so far (y) by generation over all sets (x).
pub(crate) struct ConvergenceLine<'a> {
    pub(crate) run: usize,
    pub(crate) points: &'a [(f64, f64)],
}

const SIZE: (u32, u32) = (1100, 600);

/// PNG bytes and SVG text of the figure. `set_starts`: (x where the set starts, set number)
/// of every set after the first. Non-finite points are left out (they never come from
/// history.csv's costs, which are finite, but a figure must not draw one).
pub(crate) fn convergence_figure(title: &str, lines: &[ConvergenceLine], set_starts: &[(f64, usize)]) -> Result<(Vec<u8>, String), String> {
    fonts();
    let mut rgb = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
    draw(BitMapBackend::with_buffer(&mut rgb, SIZE).into_drawing_area(), title, lines, set_starts)?;
    let mut png = Vec::new();
    image::ImageEncoder::write_image(image::codecs::png::PngEncoder::new(&mut png), &rgb, SIZE.0, SIZE.1, image::ColorType::Rgb8)
        .map_err(|e| e.to_string())?;
    let mut svg = String::new();
    draw(SVGBackend::with_string(&mut svg, SIZE).into_drawing_area(), title, lines, set_starts)?;
    Ok((png, svg))
}

/// How J is drawn: log10 of J when every value is positive (J falls by orders of magnitude
/// from a first generation of falls to a walking gait, and a log axis keeps the late, small
/// improvements visible), else J itself. Returns the axis' range and whether it is log10.
fn y_axis(lines: &[ConvergenceLine]) -> (f64, f64, bool) {
    let ys = lines.iter().flat_map(|l| l.points.iter().map(|p| p.1)).filter(|y| y.is_finite());
    let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| (lo.min(y), hi.max(y)));
    if !lo.is_finite() {
        return (0.0, 1.0, false);
    }
    let log = lo > 0.0;
    let (lo, hi) = if log { (lo.log10(), hi.log10()) } else { (lo, hi) };
    let pad = 0.05 * (hi - lo).max(1e-3);
    (lo - pad, hi + pad, log)
}

/// An axis label of J: whole numbers from 100 up, three significant digits below.
fn j_label(v: f64) -> String {
    if v.abs() >= 100.0 { format!("{v:.0}") } else { format!("{:.*}", (2 - v.abs().log10().floor() as i64).clamp(0, 6) as usize, v) }
}

/// Generations are whole numbers; a tick between two is left blank.
fn generation_label(x: f64) -> String {
    if x.fract() == 0.0 { format!("{x:.0}") } else { String::new() }
}

type Area<DB> = DrawingArea<DB, plotters::coord::Shift>;

fn draw<DB: DrawingBackend>(root: Area<DB>, title: &str, lines: &[ConvergenceLine], set_starts: &[(f64, usize)]) -> Result<(), String>
where DB::ErrorType: 'static {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let x_max = lines.iter().flat_map(|l| l.points.iter().map(|p| p.0)).fold(1.0f64, f64::max);
    let (lo, hi, log) = y_axis(lines);
    let y = |v: f64| if log { v.log10() } else { v };
    let mut chart = ChartBuilder::on(&root).caption(title, ("sans-serif", 18)).margin(12).x_label_area_size(40).y_label_area_size(70)
        .build_cartesian_2d(0.0..x_max, lo..hi).map_err(e)?;
    let label = |v: &f64| j_label(if log { 10f64.powf(*v) } else { *v });
    chart.configure_mesh().x_desc("generation (all sets)").y_desc(if log { "best J so far (log scale)" } else { "best J so far" })
        .light_line_style(WHITE.mix(0.0)).x_label_formatter(&|x| generation_label(*x)).y_labels(12).y_label_formatter(&label)
        .label_style(("sans-serif", 12)).draw().map_err(e)?;
    for (x, set) in set_starts {
        chart.draw_series(LineSeries::new(vec![(*x, lo), (*x, hi)], BLACK.mix(0.5).stroke_width(1))).map_err(e)?;
        chart.draw_series(std::iter::once(Text::new(format!("set {set}"), (*x, hi), ("sans-serif", 13)))).map_err(e)?;
    }
    let mut labelled = std::collections::BTreeSet::new();
    for l in lines {
        let c = LAYER_COLORS[l.run % LAYER_COLORS.len()];
        let pts = l.points.iter().map(|p| (p.0, y(p.1))).filter(|p| p.0.is_finite() && p.1.is_finite());
        let drawn = chart.draw_series(LineSeries::new(pts, c.stroke_width(2))).map_err(e)?;
        if labelled.insert(l.run) {
            drawn.label(format!("run {}", l.run)).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], c.stroke_width(2)));
        }
    }
    chart.configure_series_labels().position(SeriesLabelPosition::UpperRight).background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3)).label_font(("sans-serif", 11)).draw().map_err(e)?;
    root.present().map_err(e)?;
    Ok(())
}
