//! The low-grip scenarios' figure (issue 17, item 6): per scenario, every
//! model's slip λ and friction use of both tires against time, the speed
//! and the path seen from above.

use crate::analysis::slip_metrics::{FRICTION_USE_HIGH, PeakCoefficients, friction_use};
use crate::report::figures::paper::{path_series, time_series};
use crate::report::figures::{Figure, Panel, Series};
use crate::run::Sample;

/// File-stem suffix of a low-grip scenario's slip figure.
pub const LOW_GRIP_FIGURE_SUFFIX: &str = "_slip";

/// One run to draw: its label, colour index and samples.
pub struct LowGripRun<'a> {
    /// Legend text (the model).
    pub label: String,
    /// Palette index [-].
    pub color: usize,
    /// The run's samples.
    pub samples: &'a [Sample],
}

/// A time panel of `f` for every run.
fn panel(
    title: &str,
    y_label: &str,
    runs: &[LowGripRun<'_>],
    f: impl Fn(&Sample) -> f64 + Copy,
) -> Panel {
    Panel {
        title: title.to_string(),
        x_label: "time t [s]".to_string(),
        y_label: y_label.to_string(),
        series: runs
            .iter()
            .map(|r| time_series(r.label.clone(), r.color, r.samples, |s| Some(f(s))))
            .collect(),
        ..Default::default()
    }
}

/// The figure of one low-grip scenario: slips, friction use (with the
/// [`FRICTION_USE_HIGH`] line), speed and path; `peaks` are the tires'
/// (rear, front) peak coefficients.
pub fn low_grip_figure(
    name: &str,
    runs: &[LowGripRun<'_>],
    peaks: [PeakCoefficients; 2],
) -> Figure {
    let [pr, pf] = peaks;
    let use_panel = |title: &str, front: bool| {
        let mut p = panel(title, "friction use [-]", runs, move |s| {
            if front {
                friction_use(&s.observation.front, pf)
            } else {
                friction_use(&s.observation.rear, pr)
            }
        });
        let t1 = runs
            .iter()
            .filter_map(|r| r.samples.last().map(|s| s.t_s))
            .fold(0.0, f64::max);
        p.series.push(Series::line(
            format!("{FRICTION_USE_HIGH}"),
            runs.len(),
            vec![(0.0, FRICTION_USE_HIGH), (t1, FRICTION_USE_HIGH)],
        ));
        p
    };
    let path = Panel {
        title: "path (top view)".to_string(),
        x_label: "lateral position y (right) [m]".to_string(),
        y_label: "longitudinal position x (forward) [m]".to_string(),
        series: runs
            .iter()
            .map(|r| path_series(r.label.clone(), r.color, r.samples))
            .collect(),
        ..Default::default()
    };
    Figure::grid(
        format!("{name} — slip, friction use, speed, path"),
        3,
        2,
        vec![
            panel("rear slip λr", "λr [-]", runs, |s| {
                s.observation.rear.lambda
            }),
            panel("front slip λf", "λf [-]", runs, |s| {
                s.observation.front.lambda
            }),
            use_panel("rear friction use", false),
            use_panel("front friction use", true),
            panel("speed V", "V [m/s]", runs, |s| s.observation.speed),
            path,
        ],
    )
}
