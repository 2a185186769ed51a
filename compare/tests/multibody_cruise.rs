//! The multibody machine's own cruising torque (issue 11: the reference
//! machine depends on nothing of the model it checks).
//!
//! References, both independent of the settling loop:
//! - the analytic equilibrium of straight running: the tire forces act R
//!   below the axles and only the drag D = ½ ρ CdA V² resists, so the total
//!   torque is τ = D / ((1 − ξ)/Rr + ξ/Rf);
//! - the 7-DOF symbolic model's straight-running trim (`symbolic::trim`),
//!   which a test may use: the models share the drag law and the wheel
//!   radii, so they must agree within the loop's convergence.
//!
//! Measured: relative error ≈ 1e-7 against both, for the full and the
//! equivalent machine at 5 and 15 m/s, split 0 and 0.5; the tolerance
//! [`TOLERANCE`] is 1e-5. Catches a torque taken from elsewhere than the
//! machine's own equilibrium (a guess, the feed-forward, the wrong split or
//! radius), a loop that stops before it settles (an end-to-end change taken
//! across an overshoot stopped at 3.4e-4 off at 5 m/s), a sign error in the
//! drive, a result that is not bit-identical run to run, and a budget that
//! is not enforced.

use std::path::Path;

use compare::plant::multibody_cruise::{
    CRUISE_BUDGET_S, CruiseError, cruise_torque, cruise_torque_within,
};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};
use vehicle::{Vehicle, WheelId};

/// Largest relative error of the cruising torque against a reference [-].
const TOLERANCE: f64 = 1e-5;
/// A budget too short for the loop to settle (its ωn ≈ 7 rad/s) [s].
const SHORT_BUDGET_S: f64 = 1.0;

fn paper() -> Vehicle {
    Vehicle::from_file(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/vehicles/paper_awd.toml"),
    )
    .unwrap()
}

/// τ = ½ ρ CdA V² / ((1 − ξ)/Rr + ξ/Rf) [N m].
fn analytic(v: &Vehicle, speed: f64, xi: f64) -> f64 {
    let a = &v.aero;
    let drag = 0.5 * a.air_density * a.drag_area * speed * speed;
    drag / ((1.0 - xi) / v.radius(WheelId::Rear) + xi / v.radius(WheelId::Front))
}

/// The symbolic model's straight-running trim torque [N m].
fn trim(v: &Vehicle, speed: f64, xi: f64) -> f64 {
    let m = Model::new(v, Options::default());
    let target = TrimTarget {
        speed,
        yaw_rate: 0.0,
        front_split: xi,
    };
    let t = solve(&m, &target).unwrap();
    t.inputs.tau_rear + t.inputs.tau_front
}

#[test]
fn cruising_torque_is_the_machines_straight_running_equilibrium() {
    let v = paper();
    for (name, config) in [
        ("full", multibody::Config::default()),
        ("equivalent", multibody::Config::equivalent()),
    ] {
        for speed in [5.0, 15.0] {
            for xi in [0.0, 0.5] {
                let c = cruise_torque(&v, &config, speed, xi).unwrap();
                assert!(c.settled_after_s <= CRUISE_BUDGET_S);
                for (reference, value) in [
                    ("analytic", analytic(&v, speed, xi)),
                    ("trim", trim(&v, speed, xi)),
                ] {
                    let rel = c.torque_nm / value - 1.0;
                    assert!(
                        rel.abs() < TOLERANCE,
                        "{name} at {speed} m/s, xi {xi}: {} N m vs {reference} {value} N m ({rel:e})",
                        c.torque_nm
                    );
                }
            }
        }
    }
}

#[test]
fn cruising_torque_is_bit_identical_run_to_run() {
    let v = paper();
    let config = multibody::Config::default();
    let a = cruise_torque(&v, &config, 15.0, 0.3).unwrap();
    let b = cruise_torque(&v, &config, 15.0, 0.3).unwrap();
    assert_eq!(a.torque_nm.to_bits(), b.torque_nm.to_bits());
    assert_eq!(a, b);
}

#[test]
fn a_budget_too_short_is_a_named_error() {
    let v = paper();
    let e = cruise_torque_within(&v, &multibody::Config::default(), 15.0, 0.0, SHORT_BUDGET_S)
        .unwrap_err();
    match &e {
        CruiseError::NotSettled {
            budget_s,
            torque_change_nm,
            ..
        } => {
            assert_eq!(*budget_s, SHORT_BUDGET_S);
            assert!(*torque_change_nm > 0.0);
        }
        other => panic!("expected NotSettled, got {other:?}"),
    }
    assert!(e.to_string().contains("no straight-running drive torque"));
}
