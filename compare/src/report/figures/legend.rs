//! Where a panel's legend goes: the corner of the plot whose legend-sized
//! box covers the fewest of the drawn lines and markers, so that the
//! legend hides as little data as the panel allows (upper right on a tie).

use plotters::prelude::SeriesLabelPosition;

/// Points sampled along each drawn segment when counting what a corner
/// box covers (a sparse series' lines cross corners between its points) [-].
const SAMPLES_PER_SEGMENT: usize = 8;

/// Mean advance of a DejaVu Sans glyph, in ems (a legend's width estimate) [-].
const GLYPH_WIDTH_EM: f64 = 0.6;
/// Height of a legend row, in ems of its font [-].
const ROW_HEIGHT_EM: f64 = 1.5;
/// Padding around the legend's rows and between sample and text [px].
const PADDING_PX: f64 = 12.0;

/// The legend box, in pixels of the plot area.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LegendBox {
    /// Width [px].
    pub width_px: f64,
    /// Height [px].
    pub height_px: f64,
}

impl LegendBox {
    /// The box of a legend listing `labels` in a font of `font_px` with a
    /// line sample of `sample_px` before each [px] (an estimate: the text
    /// is not measured).
    pub(crate) fn of(labels: &[&str], font_px: f64, sample_px: f64) -> Self {
        let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0);
        Self {
            width_px: longest as f64 * GLYPH_WIDTH_EM * font_px + sample_px + 2.0 * PADDING_PX,
            height_px: labels.len() as f64 * ROW_HEIGHT_EM * font_px + PADDING_PX,
        }
    }
}

/// The corner for a legend of size `legend` on a plot of `plot_px`
/// (width, height) [px] showing the axis ranges `x`, `y` and the series
/// `series` (each a polyline, or markers when `lines` is false for it).
pub(crate) fn corner(
    series: &[(&[(f64, f64)], bool)],
    x: (f64, f64),
    y: (f64, f64),
    plot_px: (f64, f64),
    legend: LegendBox,
) -> SeriesLabelPosition {
    let fw = (legend.width_px / plot_px.0.max(1.0)).clamp(0.0, 1.0);
    let fh = (legend.height_px / plot_px.1.max(1.0)).clamp(0.0, 1.0);
    // Corners as fractions of the plot (x from, y from; y up): upper
    // right, upper left, lower right, lower left.
    let corners = [
        (1.0 - fw, 1.0 - fh),
        (0.0, 1.0 - fh),
        (1.0 - fw, 0.0),
        (0.0, 0.0),
    ];
    let (sx, sy) = (x.1 - x.0, y.1 - y.0);
    let fraction = |p: (f64, f64)| ((p.0 - x.0) / sx, (p.1 - y.0) / sy);
    let mut counts = [0usize; 4];
    let mut count = |p: (f64, f64)| {
        let (u, v) = fraction(p);
        for (n, (u0, v0)) in counts.iter_mut().zip(&corners) {
            if (*u0..=u0 + fw).contains(&u) && (*v0..=v0 + fh).contains(&v) {
                *n += 1;
            }
        }
    };
    for (points, lines) in series {
        let finite = points.iter().filter(|p| p.0.is_finite() && p.1.is_finite());
        if *lines {
            let pts: Vec<(f64, f64)> = finite.copied().collect();
            for w in pts.windows(2) {
                for k in 0..SAMPLES_PER_SEGMENT {
                    let t = k as f64 / SAMPLES_PER_SEGMENT as f64;
                    count((
                        w[0].0 + t * (w[1].0 - w[0].0),
                        w[0].1 + t * (w[1].1 - w[0].1),
                    ));
                }
            }
            if let Some(&last) = pts.last() {
                count(last);
            }
        } else {
            finite.for_each(|&p| count(p));
        }
    }
    // The first corner with the fewest: upper right wins a tie.
    let mut best = 0;
    for i in 1..4 {
        if counts[i] < counts[best] {
            best = i;
        }
    }
    match best {
        0 => SeriesLabelPosition::UpperRight,
        1 => SeriesLabelPosition::UpperLeft,
        2 => SeriesLabelPosition::LowerRight,
        _ => SeriesLabelPosition::LowerLeft,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const LEGEND: LegendBox = LegendBox {
        width_px: 200.0,
        height_px: 60.0,
    };

    /// The corner for `series` on a 600 × 300 px plot of 0..10 × 0..10.
    fn on_plot(series: &[(&[(f64, f64)], bool)]) -> SeriesLabelPosition {
        corner(series, (0.0, 10.0), (0.0, 10.0), (600.0, 300.0), LEGEND)
    }

    /// Reference: the geometry of a rising line, which runs from the lower
    /// left to the upper right and leaves the other two corners empty.
    /// Bug caught: the legend drawn over the data (the roll sweep's upper
    /// right legend hid its curves from 35° up).
    #[test]
    fn a_rising_line_puts_the_legend_in_an_empty_corner() {
        let line = [(0.0, 0.0), (10.0, 10.0)];
        let c = on_plot(&[(&line, true)]);
        assert!(
            matches!(
                c,
                SeriesLabelPosition::UpperLeft | SeriesLabelPosition::LowerRight
            ),
            "{c:?}"
        );
        // A falling line the other way round; an empty plot keeps the default.
        let line = [(0.0, 10.0), (10.0, 0.0)];
        let c = on_plot(&[(&line, true)]);
        assert!(matches!(c, SeriesLabelPosition::UpperRight), "{c:?}");
        let c = on_plot(&[]);
        assert!(matches!(c, SeriesLabelPosition::UpperRight), "{c:?}");
    }

    /// Reference: two points of a line, far apart, whose segment crosses
    /// the upper right corner. Bug caught: counting only the points, which
    /// puts the legend on a sparse series' line.
    #[test]
    fn a_segment_between_two_points_counts_where_it_passes() {
        let line = [(0.0, 9.5), (10.0, 9.5)];
        let marks = [(0.0, 0.0), (10.0, 0.0), (0.0, 10.0)];
        let c = on_plot(&[(&line, true), (&marks, false)]);
        assert!(
            matches!(
                c,
                SeriesLabelPosition::LowerLeft | SeriesLabelPosition::LowerRight
            ),
            "{c:?}"
        );
    }
}
