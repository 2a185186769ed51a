//! The roll sweep's limit (issue 19): above 25° of point-mass lean at 15 m/s
//! the full machine's closed-loop steady turn under the paper's rider is
//! lost, and the sweep says why with measurements instead of a bare status;
//! the cascaded rider (`compare::scenario::cascade`) holds it, at 40° here.
//!
//! Cost: one full-machine turn that fails near 20 s and two of 60 s, about
//! 5 s with the workspace's optimised test profile; the symbolic runs are
//! a fraction of that.

mod common;

use compare::analysis::roll_sweep::{RAMP_DURATION_S, RAMP_START_S, cascaded_turn_at, turn_at};
use compare::analysis::steady_family::{FAMILY_DURATION_S, FAMILY_WINDOW_S};
use compare::analysis::sweep_diagnosis::{GRIP_LIMIT_USE, LossCause, diagnose, trim_friction_use};
use compare::plant::multibody_plant::MultibodyPlant;
use compare::suite::config::workbench_symbolic_options;
use compare::{Manoeuvre, ModelId, run, symbolic_plant};
use symbolic::sim::SimConfig;
use symbolic::trim::{TrimTarget, solve};
use vehicle::Vehicle;

use common::fixture;

const SPEED_MPS: f64 = 15.0;

/// The toroidal model of the suite.
fn toroidal_model(v: &Vehicle) -> symbolic::Model {
    let toroidal = ModelId::SymbolicToroidal
        .symbolic_options(workbench_symbolic_options())
        .unwrap();
    symbolic::Model::new(v, toroidal)
}

/// `model`'s trim of the turn at [`SPEED_MPS`] and `yaw_rate` [rad/s].
fn trim_at(model: &symbolic::Model, yaw_rate: f64) -> symbolic::trim::Trim {
    let target = TrimTarget {
        speed: SPEED_MPS,
        yaw_rate,
        front_split: model.vehicle().drive.front_split,
    };
    solve(model, &target).unwrap()
}

fn turn(vehicle: &Vehicle, lean_deg: f64) -> (Manoeuvre, f64) {
    let steady = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let yaw = vehicle.gravity * lean_deg.to_radians().tan() / SPEED_MPS;
    let mut m = turn_at(&steady, yaw);
    m.duration_s = FAMILY_DURATION_S;
    (m, yaw)
}

/// Reference: the toroidal trim of the same turn (its balances are checked
/// in `symbolic/tests/trim.rs`) says what grip the steady turn needs, and
/// the symbolic toroidal model under the same rider is the other model.
/// At 25° the full machine holds the turn. At 30° the trim needs about half
/// of the tires' friction ellipse, yet the machine loses the turn after the
/// ramp with a roll swing that grew (the paper's yaw-rate PI, P2 = 50,
/// I2 = 150, does not hold it), and the symbolic toroidal model, with no
/// torus contact search and no multibody `tire_lost` check of its own,
/// loses it under the same rider too. Bug caught: the sweep blaming grip
/// (or nothing) for a closed-loop loss; a `tire_lost` criterion firing at a
/// steady large-camber turn (the loss would then come without a growing
/// swing, `Undetermined`); a loss that the ramp's overshoot explains (it
/// would come before the ramp's end).
#[test]
fn above_25_degrees_the_closed_loop_not_grip_loses_the_turn() {
    let v = Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    let config = ModelId::Multibody.multibody_config().unwrap();
    let run_machine = |m: &Manoeuvre| {
        let mut plant = MultibodyPlant::new(&v, &config, &m.initial).unwrap();
        run::run(&mut plant, m)
    };
    let (m25, _) = turn(&v, 25.0);
    assert_eq!(run_machine(&m25).status, run::STATUS_OK);

    let (m30, yaw30) = turn(&v, 30.0);
    let model = toroidal_model(&v);
    let use30 = trim_friction_use(&v, &trim_at(&model, yaw30));
    assert!(use30 < 0.6, "friction use {use30}");
    let r = run_machine(&m30);
    assert_ne!(r.status, run::STATUS_OK);
    let t_fail = r.failure_time_s.unwrap();
    assert!(
        t_fail > RAMP_START_S + RAMP_DURATION_S + 5.0,
        "lost at {t_fail} s, within 5 s of the ramp's end"
    );
    let d = diagnose(&r, Some(use30));
    assert_eq!(d.cause, LossCause::ClosedLoop, "{}", d.sentence());
    assert!(d.friction_use.unwrap() < GRIP_LIMIT_USE);
    eprintln!("full machine, 30°: {}", d.sentence());

    let mut plant = symbolic_plant(&model, &m30.initial, SimConfig::default());
    let s = run::run(&mut plant, &m30);
    assert_ne!(s.status, run::STATUS_OK, "symbolic_toroidal holds 30°");
    let ds = diagnose(&s, Some(use30));
    eprintln!("symbolic_toroidal, 30°: {}", ds.sentence());
    assert_eq!(ds.cause, LossCause::ClosedLoop, "{}", ds.sentence());
}

/// Largest spread of the full machine's roll over the last
/// [`FAMILY_WINDOW_S`] of a held turn [rad] (0.5°): steady, no growing swing.
const HELD_SPREAD_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Largest distance of the held turn's mean roll from the toroidal trim
/// [rad] (0.5°; measured 0.05°): the full machine and the toroidal model
/// agree to a tenth of a degree up to 45° (docs/overturning-width.md).
const HELD_ROLL_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Largest mean yaw-rate error of a held turn [rad/s]: the outer loop's
/// integral leaves none in the steady state.
const HELD_YAW_RATE_RADPS: f64 = 1e-3;

/// Reference: the toroidal trim of the same 40° turn (an exact steady
/// state of the other model) and the cascade's own promise, no steady
/// yaw-rate error. Under the cascaded rider the full machine holds the 40°
/// turn the paper's rider loses: the run is `ok` for 60 s, its roll over
/// the last 20 s steady and at the trim's, its yaw rate the target's. Bug
/// caught: the cascade's sign or feed-forward wrong (the machine falls or
/// turns the other way), the outer loop missing (a steady yaw-rate error),
/// or the designed gains not holding the full machine.
#[test]
fn the_cascaded_rider_holds_40_degrees_on_the_full_machine() {
    let v = Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    let config = ModelId::Multibody.multibody_config().unwrap();
    let steady = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let yaw = v.gravity * 40f64.to_radians().tan() / SPEED_MPS;
    let mut m = cascaded_turn_at(&steady, yaw);
    m.duration_s = FAMILY_DURATION_S;
    assert!(m.rider.yaw_rate.is_none() && m.rider.cascade.is_some());
    let mut plant = MultibodyPlant::new(&v, &config, &m.initial).unwrap();
    let r = run::run(&mut plant, &m);
    assert_eq!(r.status, run::STATUS_OK, "{:?}", r.failure);
    let last: Vec<_> = r
        .samples
        .iter()
        .filter(|s| s.t_s >= FAMILY_DURATION_S - FAMILY_WINDOW_S)
        .collect();
    let n = last.len() as f64;
    let roll: Vec<f64> = last.iter().map(|s| s.observation.roll).collect();
    let mean_roll = roll.iter().sum::<f64>() / n;
    let spread = roll.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - roll.iter().copied().fold(f64::INFINITY, f64::min);
    let yaw_err = last
        .iter()
        .map(|s| s.observation.yaw_rate - yaw)
        .sum::<f64>()
        / n;
    let trim = trim_at(&toroidal_model(&v), yaw);
    eprintln!(
        "full machine, 40°, cascaded rider: roll {:.3}° (trim {:.3}°), spread {:.3}°, yaw-rate error {yaw_err:.2e} rad/s",
        mean_roll.to_degrees(),
        trim.roll.to_degrees(),
        spread.to_degrees()
    );
    assert!(spread < HELD_SPREAD_RAD, "spread {spread}");
    assert!((mean_roll - trim.roll).abs() < HELD_ROLL_RAD);
    assert!(
        yaw_err.abs() < HELD_YAW_RATE_RADPS,
        "yaw-rate error {yaw_err}"
    );
}
