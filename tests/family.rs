//! The simple model against the richer machine (issue 7, items 3 and 4).
//!
//! - Steady turn: the Lagrangian model with toroidal tires against the
//!   multibody with the same torus but otherwise the equivalence
//!   configuration (suspension locked, paper's law, static loads): the same
//!   physics by two engines, so roll within 2 %, steer within 5 %, steering
//!   torque within 0.05 N m and of the same sign. A wrong sign or a missing
//!   lateral contact shift in either torus flips or moves the steering torque
//!   by more than that (the torus changes it by ≈ 1 N m at 7° of roll).
//! - mS: every model runs the identical open-loop steering torque to the end;
//!   symbolic toroidal against the full machine: roll RMS difference ≤ 10 %
//!   of peak, trajectory ≤ 5 % of the distance travelled; the thin paper
//!   model against the full machine is printed beside it.
//! - MS: every model runs it to the end, and it leaves the linear range.

use std::path::Path;

use compare::Manoeuvre;
use compare::analysis::comparison::compare;
use compare::analysis::steady_family::{FamilyRow, Steady, table};
use compare::run::{RunResult, STATUS_OK};
use compare::suite::{MODELS, SuiteConfig, run_model};
use vehicle::Vehicle;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn vehicle() -> Vehicle {
    Vehicle::from_file(root().join("fixtures/vehicles/paper_awd.toml")).unwrap()
}

fn manoeuvre(name: &str) -> Manoeuvre {
    Manoeuvre::from_file(root().join(format!("fixtures/manoeuvres/{name}.toml"))).unwrap()
}

fn mean(r: &FamilyRow, f: fn(&FamilyRow) -> Option<Steady>) -> f64 {
    f(r).unwrap_or_else(|| panic!("{} has no value: {}", r.model, r.status))
        .mean
}

fn row<'a>(rows: &'a [FamilyRow], model: &str) -> &'a FamilyRow {
    rows.iter().find(|r| r.model == model).unwrap()
}

/// Two members with the same physics agree on the steady turn.
fn assert_same_turn(rows: &[FamilyRow], symbolic: &str, multibody: &str) {
    let (s, m) = (row(rows, symbolic), row(rows, multibody));
    assert_eq!(s.status, STATUS_OK, "{symbolic}: {}", s.status);
    assert_eq!(m.status, STATUS_OK, "{multibody}: {}", m.status);
    let roll = (mean(m, |r| r.roll_rad) / mean(s, |r| r.roll_rad) - 1.0).abs();
    let steer = (mean(m, |r| r.steer_rad) / mean(s, |r| r.steer_rad) - 1.0).abs();
    let (ts, tm) = (
        mean(s, |r| r.steer_torque_nm),
        mean(m, |r| r.steer_torque_nm),
    );
    eprintln!(
        "{symbolic} vs {multibody}: roll {:.3} vs {:.3} deg ({:.2} %), steer {:.4} vs {:.4} deg ({:.2} %), torque {ts:.4} vs {tm:.4} N m",
        mean(s, |r| r.roll_rad).to_degrees(),
        mean(m, |r| r.roll_rad).to_degrees(),
        100.0 * roll,
        mean(s, |r| r.steer_rad).to_degrees(),
        mean(m, |r| r.steer_rad).to_degrees(),
        100.0 * steer,
    );
    assert!(roll <= 0.02, "roll differs by {:.2} %", 100.0 * roll);
    assert!(steer <= 0.05, "steer differs by {:.2} %", 100.0 * steer);
    assert!(
        (ts - tm).abs() <= 0.05 && ts.signum() == tm.signum(),
        "steering torque {ts} vs {tm} N m"
    );
}

#[test]
fn the_family_agrees_where_its_physics_is_the_same() {
    let v = vehicle();
    let thin = compare::suite::workbench_symbolic_options();
    let rows = table(&v, &manoeuvre("steady_turn"), thin)
        .expect("the steady turn has speed and yaw-rate loops");
    for r in &rows {
        assert_eq!(r.status, STATUS_OK, "{}: {}", r.model, r.status);
    }
    assert_same_turn(
        &rows,
        "symbolic_toroidal_static",
        "multibody_torus_equivalent",
    );
    assert_same_turn(&rows, "symbolic", "multibody_equivalent");
}

fn run(model: &str, m: &Manoeuvre) -> RunResult {
    let config = SuiteConfig::paper(root());
    run_model(model, &vehicle(), &config, m, &mut |_| {}).unwrap()
}

/// Largest |roll| of a run [deg].
fn peak_roll_deg(r: &RunResult) -> f64 {
    r.samples
        .iter()
        .map(|s| s.observation.roll.abs())
        .fold(0.0, f64::max)
        .to_degrees()
}

fn distance(r: &RunResult) -> f64 {
    r.samples
        .windows(2)
        .map(|w| {
            let (a, b) = (&w[0].observation, &w[1].observation);
            (b.x - a.x).hypot(b.y - a.y)
        })
        .sum()
}

#[test]
fn minor_steering_torque_completes_on_every_model_and_the_torus_model_tracks_the_machine() {
    let m = manoeuvre("minor_steer_torque");
    let runs: Vec<(&str, RunResult)> = MODELS.iter().map(|&n| (n, run(n, &m))).collect();
    for (n, r) in &runs {
        assert_eq!(r.status, STATUS_OK, "{n} on mS: {:?}", r.failure);
        let peak = peak_roll_deg(r);
        eprintln!("mS {n}: peak roll {peak:.2} deg");
    }
    let full = &runs.iter().find(|(n, _)| *n == "multibody").unwrap().1;
    let travelled = distance(full);
    for candidate in ["symbolic_toroidal", "symbolic"] {
        let c = &runs.iter().find(|(n, _)| *n == candidate).unwrap().1;
        let (cmp, _) = compare(("multibody", &full.samples), (candidate, &c.samples)).unwrap();
        let roll = cmp.roll.rms_normalized.unwrap();
        let path = cmp.trajectory.max_distance_m / travelled;
        eprintln!(
            "mS {candidate} vs multibody: roll RMS {:.2} % of peak, trajectory {:.2} % of {travelled:.0} m",
            100.0 * roll,
            100.0 * path
        );
        if candidate == "symbolic_toroidal" {
            assert!(roll <= 0.10, "roll RMS {:.2} % of peak", 100.0 * roll);
            assert!(path <= 0.05, "trajectory {:.2} %", 100.0 * path);
        }
    }
    let peak_full = peak_roll_deg(full);
    assert!(
        (3.0..=10.0).contains(&peak_full),
        "mS must stay in the linear range on the full machine: peak {peak_full:.2} deg"
    );
}

#[test]
fn major_steering_torque_completes_on_every_model_beyond_the_linear_range() {
    let m = manoeuvre("major_steer_torque");
    for &n in MODELS {
        let r = run(n, &m);
        assert_eq!(r.status, STATUS_OK, "{n} on MS: {:?}", r.failure);
        let peak = peak_roll_deg(&r);
        eprintln!("MS {n}: peak roll {peak:.2} deg");
        if n != "symbolic" && n != "multibody_equivalent" {
            assert!(peak >= 25.0, "MS on {n}: peak roll {peak:.2} deg");
        }
    }
}
