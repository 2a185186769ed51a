//! Figures render to SVG and PNG with the shipped font, atomically,
//! deterministically, with their axis labels and legends.

mod common;

use std::path::Path;

use common::Scratch;
use compare::report::figures::paper::{self, RollSteer, RootLocusPoint};
use compare::report::figures::{Figure, FigureError, Panel, Series, render, render_both};
use symbolic::linearize::Mode;

/// Two sine-like series over 0-30 s.
fn series() -> Vec<Series> {
    let pts = |a: f64| {
        (0..=300)
            .map(|k| (0.1 * k as f64, a * (0.1 * k as f64).sin()))
            .collect()
    };
    vec![
        Series::line("symbolic", 0, pts(5.0)),
        Series::line("multibody", 1, pts(4.0)),
    ]
}

/// A two-panel test figure.
fn figure() -> Figure {
    Figure::grid(
        "Test figure",
        1,
        2,
        vec![
            Panel {
                title: "roll".into(),
                x_label: "time t [s]".into(),
                y_label: "roll φ [deg]".into(),
                series: series(),
                ..Panel::default()
            },
            Panel {
                title: "map".into(),
                x_label: "lateral position y [m]".into(),
                y_label: "longitudinal position x [m]".into(),
                series: vec![Series::markers("points", 2, vec![(0.0, 0.0), (10.0, 50.0)])],
                equal_aspect: true,
                ..Panel::default()
            },
        ],
    )
}

/// Decode a PNG, returning (width, height).
fn png_size(path: &Path) -> (u32, u32) {
    let file = std::fs::File::open(path).unwrap();
    let decoder = png::Decoder::new(std::io::BufReader::new(file));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    // Not a blank image: some pixels are not white.
    assert!(buf[..info.buffer_size()].iter().any(|&b| b < 200));
    (info.width, info.height)
}

#[test]
fn svg_and_png_render_with_labels_and_legend() {
    let dir = Scratch::new("figures");
    let fig = figure();
    let [svg, png] = render_both(&fig, dir.path(), "test").unwrap();
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in [
        "time t [s]",
        "roll φ [deg]",
        "lateral position y [m]",
        "symbolic",
        "multibody",
        "Test figure",
    ] {
        assert!(text.contains(label), "SVG lacks {label:?}");
    }
    assert!(
        text.len() > 10_000,
        "SVG suspiciously small: {} bytes",
        text.len()
    );
    assert_eq!(png_size(&png), fig.size_px());
    // No temporary file is left behind.
    assert_eq!(Scratch::entries(dir.path()), vec!["test.png", "test.svg"]);
}

#[test]
fn rendering_is_deterministic() {
    let dir = Scratch::new("figures-det");
    let fig = figure();
    for ext in ["svg", "png"] {
        let a = dir.path().join(format!("a.{ext}"));
        let b = dir.path().join(format!("b.{ext}"));
        render(&fig, &a).unwrap();
        render(&fig, &b).unwrap();
        assert_eq!(
            std::fs::read(&a).unwrap(),
            std::fs::read(&b).unwrap(),
            "{ext}"
        );
    }
}

#[test]
fn bad_paths_and_layouts_are_refused() {
    let dir = Scratch::new("figures-bad");
    assert!(matches!(
        render(&figure(), &dir.path().join("x.jpg")),
        Err(FigureError::UnknownFormat { .. })
    ));
    let empty = Figure::grid("empty", 1, 1, Vec::new());
    assert!(matches!(
        render(&empty, &dir.path().join("e.svg")),
        Err(FigureError::Layout { .. })
    ));
    let e = render(&figure(), &dir.path().join("missing_dir").join("f.svg")).unwrap_err();
    assert!(e.to_string().contains("missing_dir"), "{e}");
}

#[test]
fn empty_and_flat_series_still_render() {
    let dir = Scratch::new("figures-flat");
    let fig = Figure::grid(
        "flat",
        1,
        2,
        vec![
            Panel {
                title: "no data".into(),
                x_label: "x [m]".into(),
                y_label: "y [m]".into(),
                ..Panel::default()
            },
            Panel {
                title: "flat".into(),
                x_label: "time t [s]".into(),
                y_label: "load [N]".into(),
                series: vec![Series::line(
                    "constant",
                    0,
                    vec![(0.0, 1400.0), (1.0, 1400.0), (2.0, f64::NAN)],
                )],
                ..Panel::default()
            },
        ],
    );
    render(&fig, &dir.path().join("flat.png")).unwrap();
    render(&fig, &dir.path().join("flat.svg")).unwrap();
}

#[test]
fn the_paper_figures_render() {
    let dir = Scratch::new("figures-paper");
    let d = dir.path();
    let s = series();
    paper::fig5_balances(&s, &s, &s, (15.0, 30.0), &d.join("fig5.svg")).unwrap();
    paper::fig6_torques(&s, &s, &d.join("fig6.svg")).unwrap();
    paper::fig7_loads(&s, &s, &d.join("fig7.svg")).unwrap();
    let rs = RollSteer {
        title: "mS".into(),
        roll_deg: s.clone(),
        steer_deg: s.clone(),
    };
    paper::fig8_roll_steer(&[rs.clone(), rs], &d.join("fig8.svg")).unwrap();
    paper::fig9_trajectories(
        &[("mS".into(), s.clone()), ("MS".into(), s.clone())],
        &d.join("fig9.svg"),
    )
    .unwrap();
    paper::fig10_awd(&s, &s, &s, &d.join("fig10.png")).unwrap();
    let locus: Vec<RootLocusPoint> = (2..=40)
        .flat_map(|v| {
            let v = f64::from(v);
            [
                RootLocusPoint {
                    speed_mps: v,
                    mode: Mode::Weave,
                    re: 1.0 - 0.3 * v,
                    im: 2.0 + 0.5 * v,
                },
                RootLocusPoint {
                    speed_mps: v,
                    mode: Mode::Capsize,
                    re: -0.01 * v,
                    im: 0.0,
                },
            ]
        })
        .collect();
    paper::root_locus(&locus, "symbolic", &d.join("locus.svg")).unwrap();
    paper::awd_sweep("sweep", &s, &s, &s, &d.join("sweep.svg")).unwrap();
    let text = std::fs::read_to_string(d.join("fig5.svg")).unwrap();
    assert!(
        text.contains("|ΔF| [N]") && text.contains("15–30 s"),
        "zoom panel missing"
    );
    let text = std::fs::read_to_string(d.join("locus.svg")).unwrap();
    assert!(text.contains("real part [1/s]") && text.contains("symbolic, weave"));
    let text = std::fs::read_to_string(d.join("fig9.svg")).unwrap();
    assert!(text.contains("longitudinal position x (forward) [m]"));
}
