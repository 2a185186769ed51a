//! The roll sweep's limit (issue 19): above 25° of point-mass lean at 15 m/s
//! the full machine's closed-loop steady turn is lost, and the sweep says
//! why with measurements instead of a bare status.
//!
//! Cost: one full-machine turn that fails near 20 s and one of 60 s, about
//! 3 s with the workspace's optimised test profile; the symbolic runs are
//! a fraction of that.

mod common;

use compare::analysis::roll_sweep::{RAMP_DURATION_S, RAMP_START_S, turn_at};
use compare::analysis::steady_family::FAMILY_DURATION_S;
use compare::analysis::sweep_diagnosis::{GRIP_LIMIT_USE, LossCause, diagnose, trim_friction_use};
use compare::plant::multibody_plant::MultibodyPlant;
use compare::suite::config::workbench_symbolic_options;
use compare::{Manoeuvre, ModelId, run, symbolic_plant};
use symbolic::sim::SimConfig;
use symbolic::trim::{TrimTarget, solve};
use vehicle::Vehicle;

use common::fixture;

const SPEED_MPS: f64 = 15.0;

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
    let toroidal = ModelId::SymbolicToroidal
        .symbolic_options(workbench_symbolic_options())
        .unwrap();
    let model = symbolic::Model::new(&v, toroidal);
    let target = TrimTarget {
        speed: SPEED_MPS,
        yaw_rate: yaw30,
        front_split: v.drive.front_split,
    };
    let use30 = trim_friction_use(&v, &solve(&model, &target).unwrap());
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
