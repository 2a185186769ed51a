//! AWD metrics: handling ratio, slip energy, peak slip, the sweep format
//! and its validation, the findings' words.

mod common;

use std::path::Path;

use common::{fixture, observation};
use compare::analysis::awd::{
    PeakSlip, SlipEnergy, SweepPoint, findings, handling_ratio, mean_curvature, peak_rear_slip,
    slip_energy, slip_power_w,
};
use compare::plant::Inputs;
use compare::scenario::sweep::SweepManoeuvre;
use compare::suite::Entry;
use compare::{ManoeuvreError, Sample};

/// A run at `speed` [m/s] and `yaw_rate` [rad/s], every 0.5 s over 0-4 s,
/// each sample adjusted by `f`.
fn run(speed: f64, yaw_rate: f64, f: impl Fn(&mut Sample)) -> Vec<Sample> {
    (0..=8)
        .map(|k| {
            let t = 0.5 * k as f64;
            let mut s = Sample {
                t_s: t,
                observation: observation(t, speed, yaw_rate, 0.0),
                inputs: Inputs::default(),
                state: None,
            };
            f(&mut s);
            s
        })
        .collect()
}

#[test]
fn handling_ratio_of_identical_runs_is_exactly_one() {
    let r = run(15.0, 0.075, |_| {});
    assert_eq!(handling_ratio(&r, &r, 0.0, 4.0), Some(1.0));
    let odd = run(13.7, 0.0831, |s| s.observation.yaw_rate += 1e-3 * s.t_s);
    assert_eq!(handling_ratio(&odd, &odd, 1.0, 3.0), Some(1.0));
}

#[test]
fn handling_ratio_signs() {
    let rwd = run(16.0, 0.08, |_| {});
    let tighter = run(16.0, 0.16, |_| {});
    let wider = run(16.0, 0.04, |_| {});
    assert_eq!(mean_curvature(&rwd, 0.0, 4.0), Some(0.005));
    assert_eq!(handling_ratio(&rwd, &tighter, 0.0, 4.0), Some(2.0));
    assert_eq!(handling_ratio(&rwd, &wider, 0.0, 4.0), Some(0.5));
    // A left turn has negative curvature; the ratio of two left turns is positive.
    let left = run(16.0, -0.08, |_| {});
    assert_eq!(mean_curvature(&left, 0.0, 4.0), Some(-0.005));
    assert_eq!(handling_ratio(&left, &left, 0.0, 4.0), Some(1.0));
    // Straight RWD reference: no ratio; window with no sample: no ratio.
    let straight = run(16.0, 0.0, |_| {});
    assert_eq!(handling_ratio(&straight, &tighter, 0.0, 4.0), None);
    assert_eq!(handling_ratio(&rwd, &tighter, 10.0, 20.0), None);
}

#[test]
fn pure_rolling_dissipates_nothing() {
    let r = run(15.0, 0.075, |s| {
        s.observation.rear.fx = 120.0;
        s.observation.rear.fy = 300.0;
        s.observation.front.fy = 200.0;
        s.observation.rear.fz = 1400.0;
    });
    let e = slip_energy(&r, None);
    assert_eq!(
        e,
        SlipEnergy {
            rear_j: 0.0,
            front_j: 0.0,
            total_j: 0.0,
            exact_total_j: None
        }
    );
}

#[test]
fn slip_energy_signs_and_size() {
    // Rear driving: X = 100 N at λ = 0.01 and V = 10 m/s dissipates 10 W;
    // over 4 s, 40 J. Front braking: X = -50 N at λ = -0.02: 10 W, 40 J.
    let r = run(10.0, 0.0, |s| {
        s.observation.rear.fx = 100.0;
        s.observation.rear.lambda = 0.01;
        s.observation.front.fx = -50.0;
        s.observation.front.lambda = -0.02;
    });
    assert_eq!(slip_power_w(&r[0].observation), [10.0, 10.0]);
    let e = slip_energy(&r, None);
    assert_eq!((e.rear_j, e.front_j, e.total_j), (40.0, 40.0, 80.0));
    // Lateral: Y = 200 N on α = atan(0.02) at 10 m/s dissipates 40 W.
    let lat = run(10.0, 0.0, |s| {
        s.observation.rear.fy = 200.0;
        s.observation.rear.alpha = 0.02_f64.atan();
    });
    let e = slip_energy(&lat, None);
    assert!((e.rear_j - 160.0).abs() < 1e-9, "{}", e.rear_j);
    // A force pushing along its slip (negative slip energy) is reported as is.
    let pushing = run(10.0, 0.0, |s| {
        s.observation.front.fy = 100.0;
        s.observation.front.alpha = -0.01_f64.atan();
    });
    assert!(slip_energy(&pushing, None).front_j < 0.0);
    // The exact slip powers (Σ F·v_slip ≤ 0) integrate to a positive energy.
    let exact = vec![-10.0; r.len()];
    assert_eq!(slip_energy(&r, Some(&exact)).exact_total_j, Some(40.0));
    // Mismatched lengths are ignored rather than misread.
    assert_eq!(slip_energy(&r, Some(&exact[1..])).exact_total_j, None);
}

#[test]
fn peak_rear_slip_takes_magnitudes() {
    let r = run(10.0, 0.0, |s| {
        s.observation.rear.lambda = if s.t_s == 1.0 { -0.03 } else { 0.01 };
        s.observation.rear.alpha = 0.002 * s.t_s;
        s.observation.rear.sigma = 0.01;
    });
    assert_eq!(
        peak_rear_slip(&r),
        PeakSlip {
            lambda: 0.03,
            alpha_rad: 0.008,
            sigma: 0.01
        }
    );
}

#[test]
fn the_sweep_fixtures_parse() {
    let s = SweepManoeuvre::from_file(fixture("manoeuvres/torque_split_sweep.toml")).unwrap();
    assert_eq!(
        s.sweep.front_split,
        vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]
    );
    assert_eq!(s.window(), (20.0, 30.0));
    assert_eq!(s.label(3), "xi_0.30");
    let p = s.point(3).unwrap();
    assert_eq!(p.front_split, Some(0.3));
    assert_eq!(p.name, "torque_split_sweep@xi_0.30");
    assert!(s.point(8).is_none());
    let d = SweepManoeuvre::from_file(fixture("manoeuvres/awd_vs_rwd.toml")).unwrap();
    assert_eq!(d.sweep.front_split, vec![0.0, 0.5]);
    assert_eq!(
        (d.label(0), d.label(1)),
        ("d1".to_string(), "d2".to_string())
    );
    // Default window: the last 10 s.
    assert_eq!(d.window(), (20.0, 30.0));
}

#[test]
fn every_new_manoeuvre_fixture_loads() {
    for f in [
        "minor_steer_torque.toml",
        "major_steer_torque.toml",
        "accel_in_turn.toml",
        "awd_vs_rwd.toml",
        "torque_split_sweep.toml",
    ] {
        let e = Entry::from_file(&fixture(&format!("manoeuvres/{f}")))
            .unwrap_or_else(|e| panic!("{f}: {e}"));
        assert_eq!(format!("{}.toml", e.manoeuvre().name), f);
        assert!(!e.cases().is_empty());
    }
}

/// A sweep file's text: a valid manoeuvre plus `extra`.
fn sweep_text(head: &str, sweep: &str) -> String {
    format!(
        "name = \"s\"\ndescription = \"d\"\n{head}output_rate_hz = 100.0\n[initial]\nspeed_mps = 15.0\n[sweep]\n{sweep}"
    )
}

/// The error of a sweep file's text, as printed.
fn error_of(text: &str) -> String {
    let e = SweepManoeuvre::from_toml_str(text, Path::new("sweep.toml")).unwrap_err();
    e.to_string()
}

#[test]
fn sweep_errors_name_file_field_value_and_rule() {
    let d = "duration_s = 30.0\n";
    let cases = [
        (
            sweep_text(d, "front_split = []\n"),
            "sweep.toml: field `sweep.front_split` = []: must hold at least one split",
        ),
        (
            sweep_text("duration_s = -1.0\n", "front_split = [0.0]\n"),
            "sweep.toml: field `duration_s` = -1: must be positive",
        ),
        (
            sweep_text(d, "front_split = [0.0, 1.5]\n"),
            "sweep.toml: field `sweep.front_split[1]` = 1.5: must lie in [0, 1]",
        ),
        (
            sweep_text(d, "front_split = [0.0, 0.5, 0.5]\n"),
            "sweep.toml: field `sweep.front_split[2]` = 0.5: must be above front_split[1] = 0.5",
        ),
        (
            sweep_text(d, "front_split = [0.2, 0.5]\n"),
            "sweep.toml: field `sweep.front_split` = [0.2, 0.5]: must include 0",
        ),
        (
            sweep_text(
                "duration_s = 30.0\nfront_split = 0.3\n",
                "front_split = [0.0]\n",
            ),
            "sweep.toml: field `front_split` = 0.3: must be absent in a sweep file",
        ),
        (
            sweep_text(d, "front_split = [0.0, 0.5]\nlabels = [\"a\"]\n"),
            "sweep.toml: field `sweep.labels` = 1 entries: must have as many entries as front_split (2)",
        ),
        (
            sweep_text(d, "front_split = [0.0, 0.5]\nlabels = [\"a\", \"a\"]\n"),
            "sweep.toml: field `sweep.labels[1]` = a: must be unique",
        ),
        (
            sweep_text(d, "front_split = [0.0]\nlabels = [\"a/b\"]\n"),
            "sweep.toml: field `sweep.labels[0]` = \"a/b\": must be a non-empty name",
        ),
        (
            sweep_text(d, "front_split = [0.0]\nwindow_t1_s = 40.0\n"),
            "sweep.toml: field `sweep.window_t1_s` = 40: must lie in [0, duration_s = 30]",
        ),
        (
            sweep_text(
                d,
                "front_split = [0.0]\nwindow_t0_s = 25.0\nwindow_t1_s = 20.0\n",
            ),
            "sweep.toml: field `sweep.window_t1_s` = 20: must be after window_t0_s = 25",
        ),
    ];
    for (text, expected) in cases {
        let msg = error_of(&text);
        assert!(msg.starts_with(expected), "got: {msg}\nwanted: {expected}");
    }
    // An unknown key in the sweep table is refused, naming it.
    let msg = error_of(&sweep_text(d, "front_split = [0.0]\nsplits = 3\n"));
    assert!(
        msg.contains("sweep.toml") && msg.contains("splits"),
        "{msg}"
    );
    // A manoeuvre file without a sweep table is not a sweep file.
    let plain = "name = \"s\"\ndescription = \"d\"\nduration_s = 1.0\noutput_rate_hz = 100.0\n[initial]\nspeed_mps = 15.0\n";
    assert!(matches!(
        SweepManoeuvre::from_toml_str(plain, Path::new("p.toml")),
        Err(ManoeuvreError::Invalid { .. })
    ));
}

#[test]
fn manoeuvre_errors_keep_their_line_numbers_in_a_sweep_file() {
    let text = "[sweep]\nfront_split = [0.0]\n\nname = 1\n";
    // `name = 1` after [sweep] belongs to the sweep table: an unknown key there.
    assert!(error_of(text).contains("name"));
    let text = "name = \"s\"\ndescription = \"d\"\nduration_s = 30.0\noutput_rate_hz = 100.0\nbogus = 1\n[initial]\nspeed_mps = 15.0\n[sweep]\nfront_split = [0.0]\n";
    let msg = error_of(text);
    assert!(msg.starts_with("sweep.toml:5:"), "{msg}");
}

/// A completed sweep point.
fn point(xi: f64, hr: f64, rear_j: f64, front_j: f64, lambda: f64) -> SweepPoint {
    SweepPoint {
        label: format!("xi_{xi:.2}"),
        front_split: xi,
        status: "ok".into(),
        failure_time_s: None,
        mean_curvature_1pm: Some(0.003 * hr),
        handling_ratio: Some(hr),
        slip_energy: SlipEnergy {
            rear_j,
            front_j,
            total_j: rear_j + front_j,
            exact_total_j: None,
        },
        peak_rear_slip: PeakSlip {
            lambda,
            ..PeakSlip::default()
        },
        mean_drive_torque_nm: Some(60.0),
        mean_roll_rad: Some(0.09),
        final_speed_mps: Some(19.5),
    }
}

#[test]
fn findings_state_sign_and_size() {
    let wider = findings(&[
        point(0.0, 1.0, 400.0, 10.0, 0.006),
        point(0.5, 0.75, 100.0, 100.0, 0.003),
    ]);
    let text = wider.join("\n");
    assert!(
        text.contains("runs wider: the path curvature is 25.0 % smaller"),
        "{text}"
    );
    assert!(text.contains("handling ratio 0.7500"), "{text}");
    assert!(
        text.contains("at the rear it falls from 400.0 J to 100.0 J (-75.0 %)"),
        "{text}"
    );
    assert!(
        text.contains("at the front it rises from 10.0 J to 100.0 J (+900.0 %)"),
        "{text}"
    );
    assert!(
        text.contains("|λr| falls from 0.00600 to 0.00300 (-50.0 %)"),
        "{text}"
    );
    let tighter = findings(&[
        point(0.0, 1.0, 400.0, 10.0, 0.006),
        point(0.3, 1.1, 300.0, 50.0, 0.005),
    ])
    .join("\n");
    assert!(
        tighter.contains("turns tighter: the path curvature is 10.0 % larger"),
        "{tighter}"
    );
    let mut failed = point(0.7, 0.5, 1.0, 1.0, 0.001);
    failed.status = "capsized".into();
    failed.failure_time_s = Some(12.5);
    let text = findings(&[point(0.0, 1.0, 1.0, 1.0, 0.001), failed]).join("\n");
    assert!(
        text.contains("ξ = 0.70 did not complete: capsized at t = 12.50 s"),
        "{text}"
    );
    assert!(
        text.contains("Only the rear-wheel-drive run completed"),
        "{text}"
    );
    assert!(
        findings(&[])
            .join("")
            .contains("No completed rear-wheel-drive run")
    );
}
