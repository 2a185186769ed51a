//! Bounded work in `Machine::new` (issue 9, item 2): tensors of 1e30 kg m²
//! made nalgebra's eigen decomposition and rotation extraction loop for
//! ever before t = 0; now they finish within their budgets, and a body
//! without a principal frame is refused by name.

mod common;

use std::sync::mpsc;
use std::time::Duration;

use multibody::engine::{FrameError, principal_frame};
use multibody::{Config, Machine};
use rapier3d_f64::math::{Matrix, Vector};

/// Longest a build may take here [s]: a normal build takes milliseconds.
const BUILD_LIMIT_S: u64 = 20;

/// Build on a thread and wait at most [`BUILD_LIMIT_S`]; the build's
/// outcome as text (Ok or the error message).
fn build_within_limit(v: vehicle::Vehicle, config: Config) -> Result<(), String> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let r = Machine::new(&v, &config)
            .map(|_| ())
            .map_err(|e| e.to_string());
        let _ = tx.send(r);
    });
    rx.recv_timeout(Duration::from_secs(BUILD_LIMIT_S))
        .expect("Machine::new did not return within its budget")
}

/// Reference: the hanging inputs. Bug caught: an unbounded
/// iteration (the build never returns), or a panic instead of a named error.
#[test]
fn extreme_vehicles_build_or_are_refused_within_the_budget() {
    type Edit = fn(&mut vehicle::Vehicle);
    let edits: [(&str, Edit); 5] = [
        ("geometry.e = 1e30", |v| v.geometry.e = 1e30),
        ("geometry.f = 1e30", |v| v.geometry.f = 1e30),
        ("rear_frame.mass = 1e30", |v| v.rear_frame.mass = 1e30),
        ("front_frame.mass = 1e30", |v| v.front_frame.mass = 1e30),
        ("radial_stiffness = 1e-30", |v| {
            let mb = v.multibody.as_mut().unwrap();
            mb.tires.rear.radial_stiffness = 1e-30;
            mb.tires.front.radial_stiffness = 1e-30;
        }),
    ];
    for (name, edit) in edits {
        for config in [Config::default(), Config::equivalent()] {
            let mut v = common::vehicle();
            edit(&mut v);
            let r = build_within_limit(v, config);
            println!("{name}: {r:?}");
            // Each of these leaves a non-finite tensor: refused by name.
            let err = r.expect_err(name);
            assert!(err.contains("principal frame"), "{name}: {err}");
        }
    }
}

/// Reference: a diagonal tensor is its own principal frame; a NaN entry
/// has none. Bug caught: a budgeted solver that changes the ordinary answer,
/// or non-finite tensors passed on to rapier.
#[test]
fn the_budgeted_principal_frame_keeps_ordinary_tensors_and_refuses_nan() {
    let d = Matrix::from_diagonal(Vector::new(0.2, 0.5, 0.4));
    let (p, _) = principal_frame(10.0, d).unwrap();
    let mut sorted = p;
    sorted.sort_by(f64::total_cmp);
    for (a, b) in sorted.iter().zip([0.2, 0.4, 0.5]) {
        assert!((a - b).abs() < 1e-15, "{p:?}");
    }
    let huge = Matrix::from_diagonal(Vector::new(1e30, 1.0, 1e-30));
    assert!(principal_frame(1e30, huge).is_ok());
    let nan = Matrix::from_diagonal(Vector::new(f64::NAN, 1.0, 1.0));
    assert!(matches!(
        principal_frame(1.0, nan),
        Err(FrameError::NotFinite { .. })
    ));
}
