//! Figures: line and marker charts in a grid of panels, rendered with
//! plotters to SVG or PNG (by the file's extension), written atomically.
//!
//! [`Figure`] is plain data: panels of labelled series with axis labels
//! carrying their units. [`render`] draws it; [`paper`] builds the
//! equivalents of the paper's figures from runs. Text uses the DejaVu Sans
//! font shipped by the `dejavu` crate (no system font), so the same data
//! always give the same bytes.

mod legend;
pub mod low_grip;
pub mod paper;
mod ticks;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};

use crate::report::output::{self, OutputError};

/// Family name the shipped font is registered under.
const FONT_FAMILY: &str = "sans-serif";
/// Font size of the figure title [px].
const TITLE_FONT_PX: u32 = 24;
/// Font size of the panel titles [px].
const PANEL_TITLE_FONT_PX: u32 = 18;
/// Font size of the axis labels and tick labels [px].
const AXIS_FONT_PX: u32 = 14;
/// Font size of the legend [px].
const LEGEND_FONT_PX: u32 = 13;
/// Space between a panel's edge and its chart [px].
const PANEL_MARGIN_PX: u32 = 10;
/// Height of the x label area (ticks and axis label) [px].
const X_LABEL_AREA_PX: u32 = 45;
/// Width of the y label area (ticks and axis label) [px].
const Y_LABEL_AREA_PX: u32 = 70;
/// Height of a panel's title [px].
const PANEL_TITLE_PX: u32 = 28;
/// Stroke width of the lines [px].
const LINE_WIDTH_PX: u32 = 2;
/// Radius of the markers [px].
const MARKER_RADIUS_PX: u32 = 3;
/// Length of the line sample in the legend [px].
const LEGEND_LINE_PX: i32 = 20;
/// Relative padding of an automatic axis range [-].
const RANGE_PADDING: f64 = 0.05;
/// Half-width of the axis range of a constant signal, relative to its
/// value (or absolute when the value is zero) [-].
const FLAT_RANGE: f64 = 0.1;
/// Most points drawn per series; longer series are decimated [-].
pub const MAX_PLOT_POINTS: usize = 800;
/// Default width of a panel [px].
pub const PANEL_WIDTH_PX: u32 = 640;
/// Default height of a panel [px].
pub const PANEL_HEIGHT_PX: u32 = 360;
/// Height of the figure title band [px].
const FIGURE_TITLE_PX: u32 = 40;
/// Number of tick labels per axis [-].
const TICKS: usize = 8;
/// The colours of the series, by [`Series::color`] index (cycled).
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Why a figure could not be drawn or written.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The output path has no `.svg` or `.png` extension.
    #[error("{path}: figure files must end in .svg or .png")]
    UnknownFormat {
        /// The path given.
        path: PathBuf,
    },
    /// The shipped font could not be registered.
    #[error("cannot register the shipped DejaVu font: {0}")]
    Font(String),
    /// The figure has no panel or more panels than its grid holds.
    #[error(
        "figure `{title}`: {panels} panels do not fit a {rows} x {cols} grid (or there are none)"
    )]
    Layout {
        /// The figure's title.
        title: String,
        /// Panels given [-].
        panels: usize,
        /// Grid rows [-].
        rows: usize,
        /// Grid columns [-].
        cols: usize,
    },
    /// Drawing failed.
    #[error("{path}: cannot draw the figure: {message}")]
    Draw {
        /// The file being drawn.
        path: PathBuf,
        /// The plotting library's message.
        message: String,
    },
    /// The PNG could not be encoded.
    #[error("{path}: cannot encode PNG: {message}")]
    Png {
        /// The file being written.
        path: PathBuf,
        /// The encoder's message.
        message: String,
    },
    /// The file could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mark {
    /// A polyline through the points.
    #[default]
    Line,
    /// A marker at each point.
    Markers,
}

/// One labelled curve of a panel.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend text, e.g. `symbolic` or `symbolic, rear`.
    pub label: String,
    /// Points (x, y) in the panel's axis units; non-finite ones are skipped.
    pub points: Vec<(f64, f64)>,
    /// Palette index of the colour [-].
    pub color: usize,
    /// Line or markers.
    pub mark: Mark,
}

impl Series {
    /// A line series.
    pub fn line(label: impl Into<String>, color: usize, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            color,
            mark: Mark::Line,
        }
    }

    /// A marker series.
    pub fn markers(label: impl Into<String>, color: usize, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.into(),
            points,
            color,
            mark: Mark::Markers,
        }
    }
}

/// One chart of a figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// Title above the chart.
    pub title: String,
    /// Horizontal axis label, with its unit, e.g. `time t [s]`.
    pub x_label: String,
    /// Vertical axis label, with its unit, e.g. `roll φ [deg]`.
    pub y_label: String,
    /// The curves, every model on the same axes.
    pub series: Vec<Series>,
    /// Fixed horizontal range; default from the data.
    pub x_range: Option<(f64, f64)>,
    /// Fixed vertical range; default from the data.
    pub y_range: Option<(f64, f64)>,
    /// Same scale on both axes (maps).
    pub equal_aspect: bool,
}

/// A titled grid of panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Title across the top.
    pub title: String,
    /// Grid rows [-].
    pub rows: usize,
    /// Grid columns [-].
    pub cols: usize,
    /// Panels, row by row.
    pub panels: Vec<Panel>,
    /// Width of one panel [px].
    pub panel_width_px: u32,
    /// Height of one panel [px].
    pub panel_height_px: u32,
}

impl Figure {
    /// A figure of `rows` × `cols` default-sized panels.
    pub fn grid(title: impl Into<String>, rows: usize, cols: usize, panels: Vec<Panel>) -> Self {
        Self {
            title: title.into(),
            rows,
            cols,
            panels,
            panel_width_px: PANEL_WIDTH_PX,
            panel_height_px: PANEL_HEIGHT_PX,
        }
    }

    /// Total size in pixels (width, height).
    pub fn size_px(&self) -> (u32, u32) {
        let cols = u32::try_from(self.cols).unwrap_or(1);
        let rows = u32::try_from(self.rows).unwrap_or(1);
        (
            self.panel_width_px.saturating_mul(cols),
            self.panel_height_px
                .saturating_mul(rows)
                .saturating_add(FIGURE_TITLE_PX),
        )
    }
}

/// Register the shipped font once per process.
fn ensure_font() -> Result<(), FigureError> {
    static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            for (style, bytes) in [
                (FontStyle::Normal, dejavu::sans::regular()),
                (FontStyle::Bold, dejavu::sans::bold()),
            ] {
                register_font(FONT_FAMILY, style, bytes)
                    .map_err(|_| format!("DejaVu Sans ({})", style.as_str()))?;
            }
            Ok(())
        })
        .clone()
        .map_err(FigureError::Font)
}

/// A series' points with the non-finite ones removed and at most
/// [`MAX_PLOT_POINTS`] kept (evenly, the last one always).
pub fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let finite: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    if finite.len() <= MAX_PLOT_POINTS {
        return finite;
    }
    let step = finite.len().div_ceil(MAX_PLOT_POINTS);
    let mut out: Vec<(f64, f64)> = finite.iter().step_by(step).copied().collect();
    if let Some(last) = finite.last()
        && out.last() != Some(last)
    {
        out.push(*last);
    }
    out
}

/// Range of `values` with padding; a flat or empty range is widened.
fn auto_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * lo.abs().max(hi.abs()).max(f64::MIN_POSITIVE) {
        let half = if lo == 0.0 {
            FLAT_RANGE
        } else {
            FLAT_RANGE * lo.abs()
        };
        return (lo - half, hi + half);
    }
    let pad = RANGE_PADDING * (hi - lo);
    (lo - pad, hi + pad)
}

/// Widen the shorter range so that one unit spans the same pixels on both
/// axes of a plotting area `w` × `h` [px].
fn equalize(x: (f64, f64), y: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let (sx, sy) = ((x.1 - x.0) / w, (y.1 - y.0) / h);
    if sx > sy {
        let half = 0.5 * sx * h;
        let c = 0.5 * (y.0 + y.1);
        (x, (c - half, c + half))
    } else {
        let half = 0.5 * sy * w;
        let c = 0.5 * (x.0 + x.1);
        ((c - half, c + half), y)
    }
}

/// The plot area inside a panel `area` (less its labels, title and
/// margins) [px].
fn plot_px<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> (f64, f64) {
    let (w, h) = area.dim_in_pixel();
    let pw = w.saturating_sub(Y_LABEL_AREA_PX + 2 * PANEL_MARGIN_PX);
    let ph = h.saturating_sub(X_LABEL_AREA_PX + PANEL_TITLE_PX + 2 * PANEL_MARGIN_PX);
    (f64::from(pw.max(1)), f64::from(ph.max(1)))
}

/// Draw one panel into `area`.
///
/// With `segments`, lines are drawn segment by segment: the bitmap
/// backend joins thick polylines with unbounded miters, which spike far out
/// of the chart on noisy signals.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
    segments: bool,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let series: Vec<(&Series, Vec<(f64, f64)>)> = panel
        .series
        .iter()
        .map(|s| (s, decimate(&s.points)))
        .collect();
    let mut x = panel
        .x_range
        .unwrap_or_else(|| auto_range(series.iter().flat_map(|(_, p)| p.iter().map(|q| q.0))));
    let mut y = panel
        .y_range
        .unwrap_or_else(|| auto_range(series.iter().flat_map(|(_, p)| p.iter().map(|q| q.1))));
    if panel.equal_aspect {
        let (pw, ph) = plot_px(area);
        (x, y) = equalize(x, y, pw, ph);
    }
    // The legend's corner, where it hides the least of the data.
    let legend_at = {
        let shapes: Vec<(&[(f64, f64)], bool)> = series
            .iter()
            .map(|(s, p)| (p.as_slice(), s.mark == Mark::Line))
            .collect();
        let labels: Vec<&str> = series
            .iter()
            .map(|(s, _)| s.label.as_str())
            .filter(|l| !l.is_empty())
            .collect();
        let size = legend::LegendBox::of(
            &labels,
            f64::from(LEGEND_FONT_PX),
            f64::from(LEGEND_LINE_PX),
        );
        legend::corner(&shapes, x, y, plot_px(area), size)
    };
    let x_tick = move |v: &f64| ticks::tick(*v, x.1 - x.0);
    let y_tick = move |v: &f64| ticks::tick(*v, y.1 - y.0);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FONT_FAMILY, PANEL_TITLE_FONT_PX))
        .margin(PANEL_MARGIN_PX)
        .x_label_area_size(X_LABEL_AREA_PX)
        .y_label_area_size(Y_LABEL_AREA_PX)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .x_labels(TICKS)
        .y_labels(TICKS)
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .label_style((FONT_FAMILY, AXIS_FONT_PX))
        .axis_desc_style((FONT_FAMILY, AXIS_FONT_PX))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.12))
        .draw()?;
    let mut labelled = false;
    for (s, pts) in series {
        let color = PALETTE[s.color % PALETTE.len()];
        let anno = match s.mark {
            Mark::Line if segments => chart
                .draw_series(pts.windows(2).map(|w| {
                    PathElement::new(vec![w[0], w[1]], color.stroke_width(LINE_WIDTH_PX))
                }))?,
            Mark::Line => {
                chart.draw_series(LineSeries::new(pts, color.stroke_width(LINE_WIDTH_PX)))?
            }
            Mark::Markers => chart.draw_series(
                pts.into_iter()
                    .map(move |p| Circle::new(p, MARKER_RADIUS_PX, color.filled())),
            )?,
        };
        if !s.label.is_empty() {
            labelled = true;
            let mark = s.mark;
            anno.label(s.label.as_str())
                .legend(move |(lx, ly)| match mark {
                    Mark::Line => PathElement::new(
                        vec![(lx, ly), (lx + LEGEND_LINE_PX, ly)],
                        color.stroke_width(LINE_WIDTH_PX),
                    )
                    .into_dyn(),
                    Mark::Markers => Circle::new(
                        (lx + LEGEND_LINE_PX / 2, ly),
                        MARKER_RADIUS_PX,
                        color.filled(),
                    )
                    .into_dyn(),
                });
        }
    }
    if labelled {
        chart
            .configure_series_labels()
            .position(legend_at)
            .label_font((FONT_FAMILY, LEGEND_FONT_PX))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .draw()?;
    }
    Ok(())
}

/// Draw the whole figure onto a backend's root area.
fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    fig: &Figure,
    segments: bool,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let root = root.titled(
        &fig.title,
        (FONT_FAMILY, TITLE_FONT_PX)
            .into_font()
            .style(FontStyle::Bold),
    )?;
    let areas = root.split_evenly((fig.rows, fig.cols));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        draw_panel(area, panel, segments)?;
    }
    root.present()
}

/// The figure as SVG text.
pub fn svg(fig: &Figure, path_for_errors: &Path) -> Result<String, FigureError> {
    ensure_font()?;
    check_layout(fig)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, fig.size_px()).into_drawing_area();
        draw(root, fig, false).map_err(|e| FigureError::Draw {
            path: path_for_errors.to_path_buf(),
            message: e.to_string(),
        })?;
    }
    Ok(text)
}

/// The figure as PNG bytes (8-bit RGB).
pub fn png(fig: &Figure, path_for_errors: &Path) -> Result<Vec<u8>, FigureError> {
    ensure_font()?;
    check_layout(fig)?;
    let (w, h) = fig.size_px();
    let draw_err = |message: String| FigureError::Draw {
        path: path_for_errors.to_path_buf(),
        message,
    };
    let len = usize::try_from(u64::from(w) * u64::from(h) * 3)
        .map_err(|_| draw_err("figure too large".to_string()))?;
    let mut rgb = vec![0u8; len];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw(root, fig, true).map_err(|e| draw_err(e.to_string()))?;
    }
    let png_err = |e: png::EncodingError| FigureError::Png {
        path: path_for_errors.to_path_buf(),
        message: e.to_string(),
    };
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(png_err)?;
        writer.write_image_data(&rgb).map_err(png_err)?;
        writer.finish().map_err(png_err)?;
    }
    Ok(bytes)
}

/// Refuse a figure whose panels do not fit its grid.
fn check_layout(fig: &Figure) -> Result<(), FigureError> {
    if fig.panels.is_empty()
        || fig.rows == 0
        || fig.cols == 0
        || fig.panels.len() > fig.rows * fig.cols
    {
        return Err(FigureError::Layout {
            title: fig.title.clone(),
            panels: fig.panels.len(),
            rows: fig.rows,
            cols: fig.cols,
        });
    }
    Ok(())
}

/// Render `fig` to `path`, SVG or PNG by its extension, atomically.
pub fn render(fig: &Figure, path: &Path) -> Result<(), FigureError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let bytes = match ext.as_deref() {
        Some("svg") => svg(fig, path)?.into_bytes(),
        Some("png") => png(fig, path)?,
        _ => {
            return Err(FigureError::UnknownFormat {
                path: path.to_path_buf(),
            });
        }
    };
    output::write_atomic(path, &bytes)?;
    Ok(())
}

/// Render `fig` to `STEM.svg` and `STEM.png` in `dir`; returns both paths.
pub fn render_both(fig: &Figure, dir: &Path, stem: &str) -> Result<[PathBuf; 2], FigureError> {
    let svg_path = dir.join(format!("{stem}.svg"));
    let png_path = dir.join(format!("{stem}.png"));
    render(fig, &svg_path)?;
    render(fig, &png_path)?;
    Ok([svg_path, png_path])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_pad_and_widen() {
        assert_eq!(auto_range([0.0, 10.0].into_iter()), (-0.5, 10.5));
        assert_eq!(auto_range([2.0, 2.0].into_iter()), (1.8, 2.2));
        assert_eq!(auto_range(std::iter::empty()), (0.0, 1.0));
        let (x, y) = equalize((0.0, 10.0), (0.0, 1.0), 100.0, 100.0);
        assert_eq!((x, y), ((0.0, 10.0), (-4.5, 5.5)));
    }

    #[test]
    fn decimation_keeps_the_last_point() {
        let pts: Vec<(f64, f64)> = (0..2001).map(|i| (i as f64, 0.0)).collect();
        let d = decimate(&pts);
        assert!(d.len() <= MAX_PLOT_POINTS + 1);
        assert_eq!(d.last(), Some(&(2000.0, 0.0)));
        assert_eq!(decimate(&[(f64::NAN, 1.0), (1.0, 1.0)]), vec![(1.0, 1.0)]);
    }
}
