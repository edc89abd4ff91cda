//! Line charts written as PNG and SVG with an embedded font (no system font
//! libraries needed).

use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::Once;

static FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");
static REGISTER: Once = Once::new();

fn register_font() {
    REGISTER.call_once(|| {
        // The bytes are a valid TrueType font shipped with the crate.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// Solid line.
    Line,
    /// Dashed line.
    Dashed,
    /// Markers only.
    Points,
    /// A thick horizontal band (a state held over time), broken at NaN.
    Band,
}

/// One series (an empty label keeps it out of the legend).
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Drawing style.
    pub style: Style,
    /// Palette index.
    pub color: usize,
}

/// A chart.
#[derive(Debug, Clone)]
pub struct Chart {
    /// Title.
    pub title: String,
    /// X-axis label.
    pub x_label: String,
    /// Y-axis label.
    pub y_label: String,
    /// Series.
    pub series: Vec<Series>,
    /// Draw the y axis growing downwards (depth plots).
    pub y_down: bool,
    /// Keep x and y scales equal (plan views).
    pub equal_axes: bool,
}

/// Palette index of black (for limits and reference lines).
pub const BLACK_INDEX: usize = 8;
/// Palette index of dark grey.
pub const GREY_INDEX: usize = 9;

impl Series {
    /// A solid line through `rows`, x from `x` and y from `y` of each row.
    pub fn line<T>(rows: &[T], x: impl Fn(&T) -> f64, y: impl Fn(&T) -> f64, label: &str, color: usize) -> Series {
        Series { label: label.into(), points: rows.iter().map(|r| (x(r), y(r))).collect(), style: Style::Line, color }
    }
}

impl Chart {
    /// A time-history panel: `series` against time in seconds.
    pub fn time(title: &str, y_label: String, series: Vec<Series>) -> Chart {
        Chart { title: title.into(), x_label: "time, s".into(), y_label, series, y_down: false, equal_axes: false }
    }

    /// A chart of values against depth (y growing downwards).
    pub fn depth(title: String, x_label: String, y_label: String, series: Vec<Series>) -> Chart {
        Chart { title, x_label, y_label, series, y_down: true, equal_axes: false }
    }
}

const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
    RGBColor(188, 189, 34),
    RGBColor(0, 0, 0),
    RGBColor(110, 110, 110),
];

fn bounds(chart: &Chart) -> ((f64, f64), (f64, f64)) {
    let pts = chart.series.iter().flat_map(|s| s.points.iter()).filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    if !x0.is_finite() {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let pad = |a: f64, b: f64| {
        let d = if b - a > 0.0 { (b - a) * 0.04 } else { a.abs().max(1.0) * 0.05 };
        (a - d, b + d)
    };
    let (mut xr, mut yr) = (pad(x0, x1), pad(y0, y1));
    if chart.equal_axes {
        let span = (xr.1 - xr.0).max(yr.1 - yr.0);
        let (cx, cy) = (0.5 * (xr.0 + xr.1), 0.5 * (yr.0 + yr.1));
        xr = (cx - span / 2.0, cx + span / 2.0);
        yr = (cy - span / 2.0, cy + span / 2.0);
    }
    (xr, yr)
}

/// Most points drawn per line: a line of more points is thinned first.
const MAX_LINE_POINTS: usize = 4000;

/// Thins a line to about `max` points, keeping in each run of consecutive
/// points the one with the smallest and the one with the largest x (so that
/// spikes of a depth chart survive), and the two ends.
fn thin(pts: Vec<(f64, f64)>, max: usize) -> Vec<(f64, f64)> {
    if pts.len() <= max {
        return pts;
    }
    let per_bin = pts.len().div_ceil(max / 2);
    let mut out = Vec::with_capacity(max + 2);
    out.push(pts[0]);
    for bin in pts.chunks(per_bin) {
        let lo = bin.iter().enumerate().min_by(|a, b| a.1 .0.total_cmp(&b.1 .0)).map_or(0, |m| m.0);
        let hi = bin.iter().enumerate().max_by(|a, b| a.1 .0.total_cmp(&b.1 .0)).map_or(0, |m| m.0);
        let (first, second) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push(bin[first]);
        if second != first {
            out.push(bin[second]);
        }
    }
    out.push(pts[pts.len() - 1]);
    out
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, plotters::coord::Shift>, chart: &Chart) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let ((x0, x1), (y0, y1)) = bounds(chart);
    let (ya, yb) = if chart.y_down { (y1, y0) } else { (y0, y1) };
    let mut ctx = ChartBuilder::on(&root)
        .caption(&chart.title, ("sans-serif", 24))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, ya..yb)
        .map_err(e)?;
    ctx.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(e)?;
    for s in &chart.series {
        let color = PALETTE[s.color % PALETTE.len()];
        let finite = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite();
        let legend_style = color.stroke_width(2);
        match s.style {
            Style::Line | Style::Dashed | Style::Band => {
                // A line breaks where a value does not apply (NaN): one
                // segment per run of finite points, thinned together.
                let total = s.points.iter().filter(|p| finite(p)).count().max(1);
                let mut labelled = s.label.is_empty();
                for run in s.points.split(|p| !finite(p)).filter(|r| !r.is_empty()) {
                    let max = (MAX_LINE_POINTS * run.len()).div_ceil(total).max(4);
                    let pts = thin(run.to_vec(), max);
                    // Dense noisy lines are drawn 1 px wide: plotters' bitmap
                    // backend throws wide strokes of steep, closely spaced
                    // segments out of the chart (plotters issue #549).
                    let width = match s.style {
                        Style::Band => 10,
                        _ if total > 500 => 1,
                        _ => 2,
                    };
                    let a = if s.style != Style::Dashed {
                        ctx.draw_series(LineSeries::new(pts, color.stroke_width(width))).map_err(e)?
                    } else {
                        ctx.draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(width))).map_err(e)?
                    };
                    if !labelled {
                        a.label(s.label.as_str()).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], legend_style));
                        labelled = true;
                    }
                }
            }
            Style::Points => {
                let pts: Vec<(f64, f64)> = s.points.iter().copied().filter(finite).collect();
                let a = ctx.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled()))).map_err(e)?;
                if !s.label.is_empty() {
                    a.label(s.label.as_str()).legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
                }
            }
        }
    }
    if chart.series.iter().filter(|s| !s.label.is_empty()).count() > 1 {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// Draws `charts` stacked top to bottom on `root`.
fn draw_stack<DB: DrawingBackend>(root: DrawingArea<DB, plotters::coord::Shift>, charts: &[Chart]) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    for (area, chart) in root.split_evenly((charts.len().max(1), 1)).into_iter().zip(charts) {
        draw(area, chart)?;
    }
    Ok(())
}

/// Writes `<base>.png` and `<base>.svg`: `charts` stacked, each
/// `panel_height` pixels high.
fn write_stack(base: &Path, charts: &[Chart], panel_height: u32) -> Result<(), String> {
    register_font();
    let png = base.with_extension("png");
    let svg = base.with_extension("svg");
    let size = (1100, panel_height * charts.len().max(1) as u32);
    draw_stack(BitMapBackend::new(&png, size).into_drawing_area(), charts).map_err(|m| format!("{}: {m}", png.display()))?;
    draw_stack(SVGBackend::new(&svg, size).into_drawing_area(), charts).map_err(|m| format!("{}: {m}", svg.display()))?;
    Ok(())
}

/// Writes `<base>.png` and `<base>.svg`.
pub fn write(base: &Path, chart: &Chart) -> Result<(), String> {
    write_stack(base, std::slice::from_ref(chart), 800)
}

/// Writes `<base>.png` and `<base>.svg` with `charts` stacked top to bottom
/// (time-history panels).
pub fn write_panels(base: &Path, charts: &[Chart]) -> Result<(), String> {
    write_stack(base, charts, 420)
}

/// A grid of coloured cells, each with a label (a stability map): cell
/// (i, j) at `x[i]`, `y[j]`.
#[derive(Debug, Clone, PartialEq)]
pub struct HeatMap {
    /// Title.
    pub title: String,
    /// X-axis label.
    pub x_label: String,
    /// Y-axis label.
    pub y_label: String,
    /// Column values, ascending.
    pub x: Vec<f64>,
    /// Row values, ascending.
    pub y: Vec<f64>,
    /// Per row, per column: the colour (an index into [`HEAT`]) and the label.
    pub cells: Vec<Vec<(usize, String)>>,
    /// The colours' meanings, for the legend.
    pub legend: Vec<String>,
}

/// Cell colours: green, amber, red.
pub const HEAT: [RGBColor; 3] = [RGBColor(120, 200, 120), RGBColor(245, 200, 90), RGBColor(225, 100, 90)];

fn draw_heat_map<DB: DrawingBackend>(root: DrawingArea<DB, plotters::coord::Shift>, map: &HeatMap) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (nx, ny) = (map.x.len().max(1), map.y.len().max(1));
    let mut ctx = ChartBuilder::on(&root)
        .caption(&map.title, ("sans-serif", 24))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(-0.5..nx as f64 - 0.5, -0.5..ny as f64 - 0.5)
        .map_err(e)?;
    let label = |values: &[f64], v: f64| {
        let i = v.round();
        if (v - i).abs() < 1e-6 && i >= 0.0 {
            values.get(i as usize).map_or(String::new(), |x| format!("{x}"))
        } else {
            String::new()
        }
    };
    ctx.configure_mesh()
        .disable_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&|v| label(&map.x, *v))
        .y_label_formatter(&|v| label(&map.y, *v))
        .x_desc(map.x_label.as_str())
        .y_desc(map.y_label.as_str())
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(e)?;
    for (j, row) in map.cells.iter().enumerate() {
        for (i, (colour, text)) in row.iter().enumerate() {
            let (x, y) = (i as f64, j as f64);
            let fill = HEAT[colour % HEAT.len()];
            ctx.draw_series(std::iter::once(Rectangle::new([(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)], fill.filled()))).map_err(e)?;
            ctx.draw_series(std::iter::once(Rectangle::new([(x - 0.5, y - 0.5), (x + 0.5, y + 0.5)], WHITE.stroke_width(1)))).map_err(e)?;
            let style = ("sans-serif", 13)
                .into_font()
                .color(&BLACK)
                .pos(plotters::style::text_anchor::Pos::new(plotters::style::text_anchor::HPos::Center, plotters::style::text_anchor::VPos::Center));
            ctx.draw_series(std::iter::once(Text::new(text.clone(), (x, y), style))).map_err(e)?;
        }
    }
    for (k, name) in map.legend.iter().enumerate() {
        let colour = HEAT[k % HEAT.len()];
        ctx.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(e)?
            .label(name.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 16, y + 6)], colour.filled()));
    }
    if !map.legend.is_empty() {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}

/// Writes `<base>.png` and `<base>.svg` of a heat map.
pub fn write_heat_map(base: &Path, map: &HeatMap) -> Result<(), String> {
    register_font();
    let png = base.with_extension("png");
    let svg = base.with_extension("svg");
    let size = (1100, 800);
    draw_heat_map(BitMapBackend::new(&png, size).into_drawing_area(), map).map_err(|m| format!("{}: {m}", png.display()))?;
    draw_heat_map(SVGBackend::new(&svg, size).into_drawing_area(), map).map_err(|m| format!("{}: {m}", svg.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_ends_and_spikes() {
        let mut pts: Vec<(f64, f64)> = (0..100_000).map(|k| (0.0, k as f64)).collect();
        pts[54_321].0 = 9.0;
        let t = thin(pts, 1000);
        assert!(t.len() <= 1002 && t.first() == Some(&(0.0, 0.0)) && t.last() == Some(&(0.0, 99_999.0)));
        assert!(t.contains(&(9.0, 54_321.0)), "the spike survives");
        assert!(t.windows(2).all(|w| w[0].1 <= w[1].1), "order kept");
    }
}
