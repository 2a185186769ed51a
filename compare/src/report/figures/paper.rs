//! The equivalents of the paper's figures, each built from plain data
//! (series already in figure units: degrees for angles, N, N m, W, m) and
//! rendered to a path by [`render`](super::render). Every `*_figure`
//! function builds the [`Figure`]; the function without the suffix renders
//! it to a path (SVG or PNG by extension).

use std::path::Path;

use super::{Figure, FigureError, Panel, Series, render};
pub use crate::analysis::root_locus::{LOCUS_MODES, RootLocusPoint};
use crate::run::Sample;

/// Axis label of time.
pub const TIME_LABEL: &str = "time t [s]";

/// A time panel with the given title, y label and series.
fn time_panel(title: &str, y_label: &str, series: &[Series]) -> Panel {
    Panel {
        title: title.to_string(),
        x_label: TIME_LABEL.to_string(),
        y_label: y_label.to_string(),
        series: series.to_vec(),
        ..Panel::default()
    }
}

/// A series of `f(sample)` against time over `samples`, skipping samples
/// where `f` gives `None`.
pub fn time_series(
    label: impl Into<String>,
    color: usize,
    samples: &[Sample],
    f: impl Fn(&Sample) -> Option<f64>,
) -> Series {
    Series::line(
        label,
        color,
        samples
            .iter()
            .filter_map(|s| f(s).map(|v| (s.t_s, v)))
            .collect(),
    )
}

/// The path of A seen from above: horizontal y (right) [m], vertical x
/// (forward at the start) [m], so the run starts heading up the page.
pub fn path_series(label: impl Into<String>, color: usize, samples: &[Sample]) -> Series {
    Series::line(
        label,
        color,
        samples
            .iter()
            .map(|s| (s.observation.y, s.observation.x))
            .collect(),
    )
}

/// A top-view trajectory panel with equal scales.
fn path_panel(title: &str, series: &[Series]) -> Panel {
    Panel {
        title: title.to_string(),
        x_label: "lateral position y (right) [m]".to_string(),
        y_label: "longitudinal position x (forward) [m]".to_string(),
        series: series.to_vec(),
        equal_aspect: true,
        ..Panel::default()
    }
}

/// The same panel restricted to the time window `zoom` [s].
fn zoomed(panel: &Panel, zoom: (f64, f64)) -> Panel {
    let series = panel
        .series
        .iter()
        .map(|s| Series {
            points: s
                .points
                .iter()
                .copied()
                .filter(|(t, _)| *t >= zoom.0 && *t <= zoom.1)
                .collect(),
            ..s.clone()
        })
        .collect();
    Panel {
        title: format!("{}, {}–{} s", panel.title, zoom.0, zoom.1),
        series,
        x_range: Some(zoom),
        ..panel.clone()
    }
}

/// Fig. 5: the balance residuals |ΔF| [N], |ΔM| [N m], ΔP [W] over time,
/// with a zoom on the window `zoom` [s] beside each.
pub fn fig5_balances_figure(
    force: &[Series],
    moment: &[Series],
    power: &[Series],
    zoom: (f64, f64),
) -> Figure {
    let f = time_panel("force balance |ΔF|", "|ΔF| [N]", force);
    let m = time_panel("moment balance |ΔM|", "|ΔM| [N m]", moment);
    let p = time_panel("power balance ΔP", "ΔP [W]", power);
    let panels = vec![
        f.clone(),
        zoomed(&f, zoom),
        m.clone(),
        zoomed(&m, zoom),
        p.clone(),
        zoomed(&p, zoom),
    ];
    Figure::grid(
        "Fig. 5 — Newton–Euler balances in the steady turn",
        3,
        2,
        panels,
    )
}

/// Fig. 5, rendered to `path`.
pub fn fig5_balances(
    force: &[Series],
    moment: &[Series],
    power: &[Series],
    zoom: (f64, f64),
    path: &Path,
) -> Result<(), FigureError> {
    render(&fig5_balances_figure(force, moment, power, zoom), path)
}

/// Fig. 6: the wheel drive torques τwr, τwf [N m] of the steady turn and
/// the minor and major steering torques τmS, τMS [N m].
pub fn fig6_torques_figure(wheel: &[Series], steer: &[Series]) -> Figure {
    Figure::grid(
        "Fig. 6 — wheel torques and steering torques",
        1,
        2,
        vec![
            time_panel("drive torques (steady turn)", "torque τw [N m]", wheel),
            time_panel(
                "steering torques τmS, τMS",
                "steering torque τ [N m]",
                steer,
            ),
        ],
    )
}

/// Fig. 6, rendered to `path`.
pub fn fig6_torques(wheel: &[Series], steer: &[Series], path: &Path) -> Result<(), FigureError> {
    render(&fig6_torques_figure(wheel, steer), path)
}

/// Fig. 7: rear and front vertical loads Fzr, Fzf [N] while accelerating in the turn.
pub fn fig7_loads_figure(rear: &[Series], front: &[Series]) -> Figure {
    Figure::grid(
        "Fig. 7 — vertical loads under moderate acceleration in a turn",
        1,
        2,
        vec![
            time_panel("rear vertical load Fzr", "Fzr [N]", rear),
            time_panel("front vertical load Fzf", "Fzf [N]", front),
        ],
    )
}

/// Fig. 7, rendered to `path`.
pub fn fig7_loads(rear: &[Series], front: &[Series], path: &Path) -> Result<(), FigureError> {
    render(&fig7_loads_figure(rear, front), path)
}

/// Roll and steer of one manoeuvre, every model overlaid [deg].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RollSteer {
    /// Name of the manoeuvre, e.g. `mS`.
    pub title: String,
    /// Roll φ series [deg].
    pub roll_deg: Vec<Series>,
    /// Steer δ series [deg].
    pub steer_deg: Vec<Series>,
}

/// Fig. 8: roll and steer [deg], one row per manoeuvre.
pub fn fig8_roll_steer_figure(cases: &[RollSteer]) -> Figure {
    let panels = cases
        .iter()
        .flat_map(|c| {
            [
                time_panel(&format!("{}: roll", c.title), "roll φ [deg]", &c.roll_deg),
                time_panel(
                    &format!("{}: steer", c.title),
                    "steer δ [deg]",
                    &c.steer_deg,
                ),
            ]
        })
        .collect();
    Figure::grid("Fig. 8 — roll and steer", cases.len().max(1), 2, panels)
}

/// Fig. 8, rendered to `path`.
pub fn fig8_roll_steer(cases: &[RollSteer], path: &Path) -> Result<(), FigureError> {
    render(&fig8_roll_steer_figure(cases), path)
}

/// Fig. 9: trajectories seen from above [m], one panel per (title, series).
pub fn fig9_trajectories_figure(cases: &[(String, Vec<Series>)]) -> Figure {
    let panels = cases.iter().map(|(t, s)| path_panel(t, s)).collect();
    Figure::grid("Fig. 9 — trajectories", 1, cases.len().max(1), panels)
}

/// Fig. 9, rendered to `path`.
pub fn fig9_trajectories(cases: &[(String, Vec<Series>)], path: &Path) -> Result<(), FigureError> {
    render(&fig9_trajectories_figure(cases), path)
}

/// Fig. 10: steering torque and drive torques [N m] in scenarios d1, d2,
/// and their trajectories [m].
pub fn fig10_awd_figure(steer: &[Series], drive: &[Series], paths: &[Series]) -> Figure {
    Figure::grid(
        "Fig. 10 — RWD (d1) against AWD (d2)",
        1,
        3,
        vec![
            time_panel("steering torque τs", "steering torque τ [N m]", steer),
            time_panel("drive torques τd1, τd2", "drive torque [N m]", drive),
            path_panel("trajectories", paths),
        ],
    )
}

/// Fig. 10, rendered to `path`.
pub fn fig10_awd(
    steer: &[Series],
    drive: &[Series],
    paths: &[Series],
    path: &Path,
) -> Result<(), FigureError> {
    render(&fig10_awd_figure(steer, drive, paths), path)
}

/// Root locus of straight running: eigenvalues in the complex plane and
/// their real parts against speed, weave, wobble and capsize.
pub fn root_locus_figure(points: &[RootLocusPoint], model: &str) -> Figure {
    let by_mode = |f: &dyn Fn(&RootLocusPoint) -> (f64, f64)| -> Vec<Series> {
        LOCUS_MODES
            .iter()
            .enumerate()
            .map(|(i, (mode, name))| {
                Series::markers(
                    format!("{model}, {name}"),
                    i,
                    points.iter().filter(|p| p.mode == *mode).map(f).collect(),
                )
            })
            .collect()
    };
    let plane = Panel {
        title: "eigenvalues over the speed range".to_string(),
        x_label: "real part [1/s]".to_string(),
        y_label: "imaginary part [rad/s]".to_string(),
        series: by_mode(&|p| (p.re, p.im)),
        ..Panel::default()
    };
    let growth = Panel {
        title: "real part against speed (> 0 unstable)".to_string(),
        x_label: "speed V [m/s]".to_string(),
        y_label: "real part [1/s]".to_string(),
        series: by_mode(&|p| (p.speed_mps, p.re)),
        ..Panel::default()
    };
    let freq = Panel {
        title: "frequency against speed".to_string(),
        x_label: "speed V [m/s]".to_string(),
        y_label: "frequency [Hz]".to_string(),
        series: by_mode(&|p| (p.speed_mps, p.im / std::f64::consts::TAU)),
        ..Panel::default()
    };
    Figure::grid(
        "Root locus of straight running",
        1,
        3,
        vec![plane, growth, freq],
    )
}

/// Root locus, rendered to `path`.
pub fn root_locus(points: &[RootLocusPoint], model: &str, path: &Path) -> Result<(), FigureError> {
    render(&root_locus_figure(points, model), path)
}

/// The drive-split sweep: handling ratio [-], slip energy [J] and peak rear
/// slip [-] against the front share ξ [-].
pub fn awd_sweep_figure(
    title: &str,
    handling: &[Series],
    energy: &[Series],
    peak_slip: &[Series],
) -> Figure {
    let panel = |t: &str, y: &str, s: &[Series]| Panel {
        title: t.to_string(),
        x_label: "front drive share ξ [-]".to_string(),
        y_label: y.to_string(),
        series: s.to_vec(),
        ..Panel::default()
    };
    Figure::grid(
        title,
        1,
        3,
        vec![
            panel(
                "handling ratio (> 1 tighter)",
                "handling ratio [-]",
                handling,
            ),
            panel("slip energy", "dissipated energy [J]", energy),
            panel("peak rear slip", "peak |λr| [-]", peak_slip),
        ],
    )
}

/// The sweep figure, rendered to `path`.
pub fn awd_sweep(
    title: &str,
    handling: &[Series],
    energy: &[Series],
    peak_slip: &[Series],
    path: &Path,
) -> Result<(), FigureError> {
    render(&awd_sweep_figure(title, handling, energy, peak_slip), path)
}

/// The signals of one manoeuvre, every run overlaid: roll, steer [deg], yaw
/// rate [rad/s], speed [m/s], steering and drive torques [N m], vertical loads [N].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Overview {
    /// Roll [deg].
    pub roll_deg: Vec<Series>,
    /// Steer [deg].
    pub steer_deg: Vec<Series>,
    /// Yaw rate [rad/s].
    pub yaw_rate_radps: Vec<Series>,
    /// Speed [m/s].
    pub speed_mps: Vec<Series>,
    /// Steering torque [N m].
    pub steer_torque_nm: Vec<Series>,
    /// Wheel drive torques [N m].
    pub drive_torque_nm: Vec<Series>,
    /// Rear vertical load [N].
    pub fz_rear_n: Vec<Series>,
    /// Front vertical load [N].
    pub fz_front_n: Vec<Series>,
    /// Paths seen from above [m].
    pub paths: Vec<Series>,
}

/// One manoeuvre at a glance: nine panels.
pub fn overview_figure(title: &str, o: &Overview) -> Figure {
    let panels = vec![
        time_panel("roll", "roll φ [deg]", &o.roll_deg),
        time_panel("steer", "steer δ [deg]", &o.steer_deg),
        time_panel("yaw rate", "yaw rate ψ̇ [rad/s]", &o.yaw_rate_radps),
        time_panel("speed", "speed V [m/s]", &o.speed_mps),
        time_panel(
            "steering torque",
            "steering torque τ [N m]",
            &o.steer_torque_nm,
        ),
        time_panel(
            "wheel drive torques",
            "drive torque τw [N m]",
            &o.drive_torque_nm,
        ),
        time_panel("rear vertical load", "Fzr [N]", &o.fz_rear_n),
        time_panel("front vertical load", "Fzf [N]", &o.fz_front_n),
        path_panel("trajectory", &o.paths),
    ];
    Figure::grid(title, 3, 3, panels)
}

/// The overview, rendered to `path`.
pub fn overview(title: &str, o: &Overview, path: &Path) -> Result<(), FigureError> {
    render(&overview_figure(title, o), path)
}

/// Root locus of every model side by side: one row per model (complex
/// plane, real part and frequency against speed), the same axes' meaning.
pub fn family_figure(models: &[(String, Vec<RootLocusPoint>)]) -> Figure {
    let mut panels = Vec::new();
    for (model, points) in models {
        let by_mode = |f: &dyn Fn(&RootLocusPoint) -> (f64, f64)| -> Vec<Series> {
            LOCUS_MODES
                .iter()
                .enumerate()
                .map(|(i, (mode, name))| {
                    Series::markers(
                        format!("{model}, {name}"),
                        i,
                        points.iter().filter(|p| p.mode == *mode).map(f).collect(),
                    )
                })
                .collect()
        };
        panels.push(Panel {
            title: format!("{model}: eigenvalues"),
            x_label: "real part [1/s]".to_string(),
            y_label: "imaginary part [rad/s]".to_string(),
            series: by_mode(&|p| (p.re, p.im)),
            ..Panel::default()
        });
        panels.push(Panel {
            title: format!("{model}: real part (> 0 unstable)"),
            x_label: "speed V [m/s]".to_string(),
            y_label: "real part [1/s]".to_string(),
            series: by_mode(&|p| (p.speed_mps, p.re)),
            ..Panel::default()
        });
        panels.push(Panel {
            title: format!("{model}: frequency"),
            x_label: "speed V [m/s]".to_string(),
            y_label: "frequency [Hz]".to_string(),
            series: by_mode(&|p| (p.speed_mps, p.im / std::f64::consts::TAU)),
            ..Panel::default()
        });
    }
    Figure::grid(
        "Root locus of straight running, every model",
        models.len(),
        3,
        panels,
    )
}
