//! Model-against-model metrics on synthetic runs with known errors: the
//! numbers are dyadic, so the expected values are exact.

mod common;

use common::observation;
use compare::Sample;
use compare::analysis::comparison::{
    ComparisonError, Trace, common_time_base, compare, signal_error, wrap_angle,
};
use compare::plant::Inputs;

/// A run of `n` samples every `dt` seconds from `t0`, each built by `f(t, k)`.
fn run(n: usize, t0: f64, dt: f64, f: impl Fn(f64, usize, &mut Sample)) -> Vec<Sample> {
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * dt;
            let mut s = Sample {
                t_s: t,
                observation: observation(t, 10.0, 0.0, 0.0),
                inputs: Inputs::default(),
                state: None,
            };
            f(t, k, &mut s);
            s
        })
        .collect()
}

/// 16 samples at 0.5 s (0 … 7.5 s): roll 2, steer 1, yaw rate 0.5, x = t,
/// loads 1400 / 1000 N.
fn reference() -> Vec<Sample> {
    run(16, 0.0, 0.5, |t, _, s| {
        s.observation.roll = 2.0;
        s.observation.steer = 1.0;
        s.observation.yaw_rate = 0.5;
        s.observation.x = t;
        s.observation.rear.fz = 1400.0;
        s.observation.front.fz = 1000.0;
    })
}

#[test]
fn identical_runs_have_zero_errors() {
    let r = reference();
    let (c, points) = compare(("a", &r), ("b", &r)).unwrap();
    assert_eq!(c.points, 16);
    assert_eq!((c.t0_s, c.t1_s), (0.0, 7.5));
    for e in [c.roll, c.steer, c.yaw_rate, c.fz_rear, c.fz_front] {
        assert_eq!((e.rms, e.max_abs), (0.0, 0.0));
        assert_eq!(e.rms_normalized, Some(0.0));
    }
    assert_eq!(c.trajectory.max_distance_m, 0.0);
    assert_eq!(c.trajectory.final_heading_diff_rad, 0.0);
    assert!(
        points
            .iter()
            .all(|p| p.distance_m == 0.0 && p.roll_rad == 0.0)
    );
    assert_eq!((c.reference.as_str(), c.candidate.as_str()), ("a", "b"));
}

#[test]
fn known_errors_come_out_exactly() {
    let r = reference();
    let c = run(16, 0.0, 0.5, |t, k, s| {
        // Roll off by +0.25 everywhere.
        s.observation.roll = 2.25;
        // Steer alternately +0.5 and -0.5 off.
        s.observation.steer = if k % 2 == 0 { 1.5 } else { 0.5 };
        // Yaw rate off by 0.25 at the last instant only.
        s.observation.yaw_rate = if k == 15 { 0.75 } else { 0.5 };
        // Drifting to the right at 0.75 m/s, heading 0.5 rad off.
        s.observation.x = t;
        s.observation.y = 0.75 * t;
        s.observation.yaw = 0.5;
        // Rear load 8 N high, front 4 N low.
        s.observation.rear.fz = 1408.0;
        s.observation.front.fz = 996.0;
    });
    let (m, points) = compare(("ref", &r), ("cand", &c)).unwrap();
    assert_eq!(m.roll.rms, 0.25);
    assert_eq!(m.roll.max_abs, 0.25);
    assert_eq!(m.roll.reference_peak, 2.0);
    assert_eq!(m.roll.rms_normalized, Some(0.125));
    assert_eq!(m.roll.max_normalized, Some(0.125));
    assert_eq!(m.steer.rms, 0.5);
    assert_eq!(m.steer.max_abs, 0.5);
    assert_eq!(m.steer.max_normalized, Some(0.5));
    // sqrt(0.25² / 16) = 0.0625.
    assert_eq!(m.yaw_rate.rms, 0.0625);
    assert_eq!(m.yaw_rate.max_abs, 0.25);
    assert_eq!(m.yaw_rate.max_normalized, Some(0.5));
    assert_eq!(m.fz_rear.rms, 8.0);
    assert_eq!(m.fz_front.max_abs, 4.0);
    assert_eq!(m.fz_rear.max_normalized, Some(8.0 / 1400.0));
    assert_eq!(m.trajectory.final_distance_m, 5.625);
    assert_eq!(m.trajectory.max_distance_m, 5.625);
    assert_eq!(m.trajectory.final_heading_diff_rad, 0.5);
    assert_eq!(m.trajectory.max_heading_diff_rad, 0.5);
    assert_eq!(points[4].distance_m, 1.5);
    assert_eq!(points[1].steer_rad, -0.5);
    assert_eq!(points[15].yaw_rate_radps, 0.25);
    assert_eq!(points[0].fz_front_n, -4.0);
}

#[test]
fn a_zero_reference_has_no_normalized_error() {
    let r = run(4, 0.0, 0.5, |_, _, _| {});
    let c = run(4, 0.0, 0.5, |_, _, s| s.observation.roll = 0.5);
    let (m, _) = compare(("r", &r), ("c", &c)).unwrap();
    assert_eq!(m.roll.rms, 0.5);
    assert_eq!(m.roll.rms_normalized, None);
    assert_eq!(m.roll.max_normalized, None);
}

#[test]
fn different_rates_meet_on_the_coarser_base() {
    // Reference every 0.25 s over 0-4 s, candidate every 0.5 s over 1-6 s:
    // common base 1-4 s every 0.5 s, 7 instants.
    let r = run(17, 0.0, 0.25, |t, _, s| s.observation.roll = 0.5 * t);
    let c = run(11, 1.0, 0.5, |t, _, s| s.observation.roll = 0.5 * t + 0.125);
    let base = common_time_base(
        ("r", &r.iter().map(|s| s.t_s).collect::<Vec<_>>()),
        ("c", &c.iter().map(|s| s.t_s).collect::<Vec<_>>()),
    )
    .unwrap();
    assert_eq!(base, vec![1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0]);
    let (m, points) = compare(("r", &r), ("c", &c)).unwrap();
    assert_eq!((m.points, m.t0_s, m.t1_s), (7, 1.0, 4.0));
    assert_eq!(m.roll.rms, 0.125);
    assert_eq!(m.roll.reference_peak, 2.0);
    assert!(points.iter().all(|p| p.roll_rad == 0.125));
}

#[test]
fn resampling_interpolates_linearly() {
    let r = run(3, 0.0, 1.0, |t, _, s| s.observation.steer = 4.0 * t);
    let t = Trace::from_samples(&r).resample(&[0.25, 1.5, 9.0]);
    assert_eq!(t.steer_rad, vec![1.0, 6.0, 8.0]);
    assert_eq!(t.t_s, vec![0.25, 1.5, 9.0]);
}

#[test]
fn heading_differences_wrap() {
    use std::f64::consts::TAU;
    let r = run(2, 0.0, 1.0, |_, _, s| s.observation.yaw = 3.0);
    let c = run(2, 0.0, 1.0, |_, _, s| s.observation.yaw = -3.0);
    let (m, _) = compare(("r", &r), ("c", &c)).unwrap();
    let expected = TAU - 6.0;
    assert!((m.trajectory.final_heading_diff_rad - expected).abs() < 1e-15);
    assert_eq!(wrap_angle(7.0 * TAU + 0.25), 0.25);
}

#[test]
fn unusable_runs_are_refused_with_the_run_named() {
    let r = reference();
    let one = run(1, 0.0, 0.5, |_, _, _| {});
    let e = compare(("ref", &r), ("short", &one)).unwrap_err();
    assert_eq!(
        e,
        ComparisonError::TooShort {
            run: "short".into(),
            samples: 1
        }
    );
    assert!(e.to_string().contains("short"));
    let late = run(4, 100.0, 0.5, |_, _, _| {});
    assert!(matches!(
        compare(("ref", &r), ("late", &late)),
        Err(ComparisonError::NoOverlap { .. })
    ));
    let mut bad = reference();
    bad[3].t_s = bad[2].t_s;
    assert_eq!(
        compare(("bad", &bad), ("ref", &r)).unwrap_err(),
        ComparisonError::BadTimes {
            run: "bad".into(),
            index: 3
        }
    );
}

#[test]
fn signal_error_of_plain_vectors() {
    let e = signal_error(&[1.0, -4.0, 2.0, 0.0], &[1.0, -4.0, 2.0, 2.0]);
    assert_eq!((e.rms, e.max_abs, e.reference_peak), (1.0, 2.0, 4.0));
    assert_eq!(e.max_normalized, Some(0.5));
}
