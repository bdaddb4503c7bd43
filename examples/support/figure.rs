//! Line charts as SVG (plotters), shared by the examples: one or more stacked panels, each with
//! the legend of its own curves in a column at its right (never over the data), and notes under
//! the panels (the parameters of the figure and any clip limits).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

const FONT: &str = "DejaVu Sans, sans-serif";

/// How a curve is stroked.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Line {
    Solid,
    /// A reference: closed form, marker.
    Dashed,
    /// A second kind of reference in the same figure.
    Dotted,
}

impl Line {
    /// Dash and gap lengths in drawn pixels; `None` for a solid line.
    pub fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Line::Solid => None,
            Line::Dashed => Some((8 * S, 6 * S)),
            Line::Dotted => Some((2 * S, 4 * S)),
        }
    }
}

/// One named curve.
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub line: Line,
    /// Palette slot; by default the position of the label among the figure's distinct labels.
    pub color: Option<usize>,
}

impl Series {
    pub fn new(label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Series { label: label.into(), points, line: Line::Solid, color: None }
    }

    #[allow(dead_code, reason = "each example uses the styles it needs")]
    pub fn dashed(mut self) -> Self {
        self.line = Line::Dashed;
        self
    }

    #[allow(dead_code, reason = "each example uses the styles it needs")]
    pub fn dotted(mut self) -> Self {
        self.line = Line::Dotted;
        self
    }

    #[allow(dead_code, reason = "each example uses the styles it needs")]
    pub fn color(mut self, slot: usize) -> Self {
        self.color = Some(slot);
        self
    }
}

/// How the y axis is scaled.
#[allow(dead_code, reason = "each example uses the scales it needs")]
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    Linear,
    Log,
}

/// One chart of a figure.
pub struct Panel {
    pub x_label: String,
    pub y_label: String,
    pub scale: Scale,
    pub series: Vec<Series>,
    /// The drawn y range; the curves are clipped at its edges (say so in the figure's notes).
    /// `None`: fitted to the data (whole decades on a log axis).
    pub y_range: Option<(f64, f64)>,
    /// The drawn x range; `None`: fitted to the data.
    pub x_range: Option<(f64, f64)>,
    /// Curves drawn thickest first, so that curves lying on top of each other stay visible.
    pub nested: bool,
}

#[allow(dead_code, reason = "each example uses the options it needs")]
impl Panel {
    pub fn new(x_label: &str, y_label: &str, scale: Scale, series: Vec<Series>) -> Self {
        Panel {
            x_label: x_label.into(),
            y_label: y_label.into(),
            scale,
            series,
            y_range: None,
            x_range: None,
            nested: false,
        }
    }

    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    pub fn nested(mut self) -> Self {
        self.nested = true;
        self
    }
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(0, 0, 0),
];

/// Pixels per layout unit: plotters writes whole-pixel SVG coordinates, so the figures are drawn
/// at eight times their nominal size (1200 units wide) and displayed at a quarter of that (the
/// SVG's `viewBox` keeps the drawing): curves are placed to an eighth of a displayed pixel and
/// draw without visible steps.
const S: u32 = 8;
/// The displayed size is the drawn size over this.
const DISPLAY_DIVISOR: u32 = 4;
const WIDTH: u32 = 1200 * S;
const PANEL_HEIGHT: u32 = 460 * S;
const LEGEND_WIDTH: u32 = 300 * S;
const NOTE_LINE: u32 = 21 * S;
const NOTE_CHARS: usize = 150;

type Res = Result<(), Box<dyn std::error::Error>>;
/// The visible pieces of a clipped polyline.
type Pieces = Vec<Vec<(f64, f64)>>;

/// A single-panel figure.
#[allow(dead_code, reason = "each example uses the forms it needs")]
pub fn line_chart(
    path: &Path,
    title: &str,
    notes: &[String],
    x_label: &str,
    y_label: &str,
    y_scale: Scale,
    series: Vec<Series>,
) -> Res {
    figure(path, title, notes, vec![Panel::new(x_label, y_label, y_scale, series)])
}

/// Draws `panels` stacked into an SVG file at `path`, with a title, beside each panel the legend
/// of its distinct series labels, and the `notes` (wrapped) under the panels. A label has one
/// colour in every panel.
pub fn figure(path: &Path, title: &str, notes: &[String], panels: Vec<Panel>) -> Res {
    let lines: Vec<String> = notes.iter().flat_map(|n| wrap(n, NOTE_CHARS)).collect();
    let notes_height = 12 * S + NOTE_LINE * lines.len() as u32;
    let height = 50 * S + PANEL_HEIGHT * panels.len() as u32 + notes_height;
    let root = SVGBackend::new(path, (WIDTH, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let body = root.titled(title, (FONT, 22 * S))?;
    let (charts, bottom) = body.split_vertically(body.dim_in_pixel().1 - notes_height);
    let (charts, legend) = charts.split_horizontally(WIDTH - LEGEND_WIDTH);

    // Colours by label, shared by all panels.
    let mut colors: Vec<(String, usize)> = Vec::new();
    for s in panels.iter().flat_map(|p| p.series.iter()) {
        if !colors.iter().any(|(l, _)| *l == s.label) {
            let slot = s.color.unwrap_or(colors.len());
            colors.push((s.label.clone(), slot));
        }
    }
    let color_of = |s: &Series| colors.iter().find(|(l, _)| *l == s.label).map_or(0, |(_, c)| *c);

    let rows = (panels.len(), 1);
    for ((panel, area), legend) in panels.iter().zip(charts.split_evenly(rows)).zip(legend.split_evenly(rows))
    {
        draw_panel(&area, panel, &color_of)?;
        // The panel's own labels, each once, in the order of its curves.
        let mut own: Vec<&Series> = Vec::new();
        for s in &panel.series {
            if !own.iter().any(|o| o.label == s.label) {
                own.push(s);
            }
        }
        for (k, s) in own.iter().enumerate() {
            draw_legend_entry(&legend, k, s, PALETTE[color_of(s) % PALETTE.len()])?;
        }
    }

    let style = TextStyle::from((FONT, 15 * S).into_font()).pos(Pos::new(HPos::Left, VPos::Top));
    for (k, line) in lines.iter().enumerate() {
        let at = (20 * S as i32, (6 * S + NOTE_LINE * k as u32) as i32);
        bottom.draw(&Text::new(line.clone(), at, style.clone()))?;
    }
    root.present()?;
    drop(root);
    display_smaller(path, height)
}

/// Entry `k` of a panel's legend: a sample of the curve's line and its label.
fn draw_legend_entry(legend: &DrawingArea<SVGBackend, Shift>, k: usize, s: &Series, color: RGBColor) -> Res {
    let style = TextStyle::from((FONT, 15 * S).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    let (u, y) = (S as i32, (40 + 24 * k as i32) * S as i32);
    let (from, to) = (8 * u, 38 * u);
    match s.line.pattern() {
        None => legend.draw(&PathElement::new(vec![(from, y), (to, y)], color.stroke_width(3 * S)))?,
        Some((dash, gap)) => {
            let (dash, gap) = (dash as i32, gap as i32);
            let mut x = from;
            while x < to {
                let end = (x + dash).min(to);
                legend.draw(&PathElement::new(vec![(x, y), (end, y)], color.stroke_width(2 * S)))?;
                x = end + gap;
            }
        }
    }
    legend.draw(&Text::new(s.label.clone(), (46 * u, y), style))?;
    Ok(())
}

/// Rewrites the SVG's displayed `width`/`height` to [`DISPLAY_DIVISOR`] times less than its
/// drawing (its `viewBox`, which plotters writes equal to the drawing's size, stays).
fn display_smaller(path: &Path, height: u32) -> Res {
    let svg = std::fs::read_to_string(path)?;
    let drawn = format!("<svg width=\"{WIDTH}\" height=\"{height}\"");
    let shown = format!("<svg width=\"{}\" height=\"{}\"", WIDTH / DISPLAY_DIVISOR, height / DISPLAY_DIVISOR);
    if !svg.starts_with(&drawn) {
        return Err(format!("unexpected SVG header in {}", path.display()).into());
    }
    std::fs::write(path, svg.replacen(&drawn, &shown, 1))?;
    Ok(())
}

fn draw_panel(
    area: &DrawingArea<SVGBackend, Shift>,
    panel: &Panel,
    color_of: &dyn Fn(&Series) -> usize,
) -> Res {
    let log = panel.scale == Scale::Log;
    let valid = |&(x, y): &(f64, f64)| x.is_finite() && y.is_finite() && (!log || y > 0.0);
    let all = || panel.series.iter().flat_map(|s| s.points.iter().copied()).filter(valid);
    let (x0, x1) = panel.x_range.unwrap_or_else(|| {
        all().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (x, _)| (a.min(x), b.max(x)))
    });
    // Invalid points stay: they break the line.
    let in_x = |&(x, _): &(f64, f64)| !x.is_finite() || (x >= x0 && x <= x1);
    let (y0, y1) = panel.y_range.unwrap_or_else(|| {
        let (lo, hi) = all()
            .filter(in_x)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (_, y)| (a.min(y), b.max(y)));
        if log {
            (10f64.powf(lo.log10().floor()), 10f64.powf(hi.log10().ceil()))
        } else {
            let pad = 0.05 * (hi - lo).max(1e-12 * hi.abs().max(1.0));
            (lo - pad, hi + pad)
        }
    });
    let mut builder = ChartBuilder::on(area);
    builder.margin(12 * S).margin_right(20 * S).x_label_area_size(55 * S).y_label_area_size(95 * S);
    let mut curves: Vec<(usize, usize, Pieces, Line)> = Vec::new();
    for (k, s) in panel.series.iter().enumerate() {
        let inside: Vec<(f64, f64)> = s.points.iter().copied().filter(in_x).collect();
        curves.push((k, color_of(s), clip(&inside, y0, y1, log), s.line));
    }
    let n = curves.len();
    let width = |k: usize| S * if panel.nested { 2 + (n - 1 - k) as u32 } else { 2 };
    macro_rules! finish {
        ($chart:expr, $y_fmt:expr, $y_labels:expr) => {{
            let mut chart = $chart;
            chart
                .configure_mesh()
                .x_desc(panel.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .label_style((FONT, 15 * S))
                .axis_desc_style((FONT, 17 * S))
                .light_line_style(RGBColor(235, 235, 235))
                .bold_line_style(RGBColor(200, 200, 200))
                .x_labels(10)
                .y_labels($y_labels)
                .x_label_formatter(&|x| tick(*x))
                .y_label_formatter($y_fmt)
                .draw()?;
            for (k, color, pieces, line) in &curves {
                let color = PALETTE[color % PALETTE.len()];
                let style = color.stroke_width(width(*k));
                for piece in pieces {
                    if let Some((dash, gap)) = line.pattern() {
                        chart.draw_series(DashedLineSeries::new(piece.iter().copied(), dash, gap, style))?;
                    } else {
                        chart.draw_series(LineSeries::new(piece.iter().copied(), style))?;
                    }
                }
            }
        }};
    }
    if log {
        let decades = (y1 / y0).log10().round().max(1.0) as usize;
        // Widened by a hair so that the decades at the ends get their ticks.
        let (lo, hi) = (y0 * (1.0 - 1e-9), y1 * (1.0 + 1e-9));
        finish!(
            builder.build_cartesian_2d(x0..x1, (lo..hi).log_scale())?,
            &|y| power_of_ten(*y),
            decades + 1
        );
    } else {
        finish!(builder.build_cartesian_2d(x0..x1, y0..y1)?, &|y| tick(*y), 10);
    }
    Ok(())
}

/// The polyline cut into the pieces that lie within `[lo, hi]` (interpolated in `log10 y` on a log
/// axis), breaking at invalid points.
fn clip(points: &[(f64, f64)], lo: f64, hi: f64, log: bool) -> Pieces {
    let t = |y: f64| if log { y.log10() } else { y };
    let back = |t: f64| if log { 10f64.powf(t) } else { t };
    let (tlo, thi) = (t(lo), t(hi));
    let valid = |&(x, y): &(f64, f64)| x.is_finite() && y.is_finite() && (!log || y > 0.0);
    let mut out = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let flush = |cur: &mut Vec<(f64, f64)>, out: &mut Pieces| {
        if cur.len() > 1 {
            out.push(std::mem::take(cur));
        } else {
            cur.clear();
        }
    };
    for pair in points.windows(2) {
        let (p, q) = (pair[0], pair[1]);
        if !valid(&p) || !valid(&q) {
            flush(&mut cur, &mut out);
            continue;
        }
        let (ta, tb) = (t(p.1), t(q.1));
        let d = tb - ta;
        let (s0, s1) = if d == 0.0 {
            if ta < tlo || ta > thi { (1.0, 0.0) } else { (0.0, 1.0) }
        } else {
            let (a, b) = ((tlo - ta) / d, (thi - ta) / d);
            (a.min(b).max(0.0), a.max(b).min(1.0))
        };
        if s0 > s1 {
            flush(&mut cur, &mut out);
            continue;
        }
        let at = |s: f64| (p.0 + s * (q.0 - p.0), back((ta + s * d).clamp(tlo, thi)));
        if s0 > 0.0 || cur.is_empty() {
            flush(&mut cur, &mut out);
            cur.push(at(s0));
        }
        cur.push(at(s1));
        if s1 < 1.0 {
            flush(&mut cur, &mut out);
        }
    }
    flush(&mut cur, &mut out);
    out
}

/// An axis tick without spurious decimals or a negative zero: `5000`, `0.25`, `−0.5`, `0`.
fn tick(x: f64) -> String {
    let r = if x.abs() >= 100.0 { x.round() } else { (x * 1e6).round() / 1e6 };
    if r == 0.0 {
        return "0".into();
    }
    let s = if x.abs() >= 100.0 { format!("{r:.0}") } else { format!("{r}") };
    s.replace('-', "\u{2212}")
}

/// `10⁻⁸` at a power of ten, nothing elsewhere.
fn power_of_ten(y: f64) -> String {
    let e = y.log10();
    if (e - e.round()).abs() > 1e-6 {
        return String::new();
    }
    let e = e.round() as i32;
    let digits: String = e
        .to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d.to_digit(10).unwrap_or(0) as usize],
        })
        .collect();
    format!("10{digits}")
}

/// Word-wraps `text` to lines of at most `width` characters.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    lines.push(line);
    lines
}
