//! The symbolic model as a [`Plant`]: initial condition, failures, and the
//! steady-turn verification. Tests that integrate need the model.

mod common;

use common::fixture;
use compare::analysis::steady_turn;
use compare::plant::Status;
use compare::run::{self, STATUS_OK};
use compare::scenario::manoeuvre::Initial;
use compare::{Manoeuvre, Plant, RunFailure};
use compare::{initial_state, symbolic_plant};
use symbolic::coords::{DELTA, PHI, PSI, THETA_R, X};
use symbolic::sim::{Failure, SimConfig, StepLimit};
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn model() -> Model {
    Model::new(
        &Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap(),
        Options::default(),
    )
}

#[test]
fn initial_state_is_straight_running_with_the_given_perturbations() {
    let m = model();
    let init = Initial {
        speed_mps: 12.0,
        roll_rad: 0.05,
        steer_rad: -0.01,
        yaw_rate_radps: 0.02,
    };
    let s = initial_state(&m, &init);
    let straight = m.straight_running(12.0);
    assert_eq!(s.q[PHI], 0.05);
    assert_eq!(s.q[DELTA], -0.01);
    assert_eq!(s.qd[PSI], 0.02);
    assert_eq!(s.qd[X], 12.0);
    assert_eq!(s.qd[THETA_R], straight.qd[THETA_R]);
    assert!(s.qd[THETA_R] < 0.0, "rolling forward spins θ̇ < 0");
    let plain = initial_state(
        &m,
        &Initial {
            speed_mps: 12.0,
            roll_rad: 0.0,
            steer_rad: 0.0,
            yaw_rate_radps: 0.0,
        },
    );
    assert_eq!(plain, straight);
}

#[test]
fn failures_convert_with_status_time_and_message() {
    let f = RunFailure::from(Failure::Capsized {
        t_s: 3.5,
        roll_rad: 1.3,
    });
    assert_eq!(f.status, Status::Capsized);
    assert_eq!(f.t_s, 3.5);
    assert!(f.message.contains("1.3"));
    let f = RunFailure::from(Failure::TireLost {
        t_s: 2.0,
        wheel: "front".into(),
        sigma: 0.7,
    });
    assert_eq!((f.status, f.t_s), (Status::TireLost, 2.0));
    let d = RunFailure::from(Failure::Diverged {
        t_s: 1.0,
        what: "the state's roll not finite".into(),
    });
    assert_eq!(d.status, Status::Diverged);
    assert!(d.message.contains("roll not finite"), "{}", d.message);
    assert_eq!(
        RunFailure::from(Failure::StepFailure {
            t_s: 1.0,
            reason: StepLimit::TooManySteps { steps: 10 },
        })
        .status,
        Status::StepFailure
    );
    assert!(f.to_string().starts_with("tire_lost at t = 2 s: "));
}

#[test]
fn symbolic_plant_observes_its_initial_condition_and_exposes_its_state() {
    let m = model();
    let man = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let plant = symbolic_plant(&m, &man.initial, SimConfig::default());
    let o = Plant::observe(&plant);
    assert_eq!(o.t, 0.0);
    assert!((o.speed - 15.0).abs() < 1e-12);
    assert_eq!(o.roll, 0.0);
    assert_eq!(
        plant.symbolic_state(),
        Some(initial_state(&m, &man.initial))
    );
}

#[test]
fn positive_steering_torque_pulse_leans_and_turns_left() {
    // The counter-steering premise of the yaw-rate loop's default sign.
    let text = r#"
name = "steer_pulse"
description = "a small positive steering-torque pulse at 15 m/s"
duration_s = 2.0
output_rate_hz = 100.0
[initial]
speed_mps = 15.0
[inputs]
tau_steer = { kind = "pulse", t0_s = 0.1, width_s = 0.2, amplitude = 2.0 }
"#;
    let man = Manoeuvre::from_toml_str(text, std::path::Path::new("pulse.toml")).unwrap();
    let m = model();
    let mut plant = symbolic_plant(&m, &man.initial, SimConfig::default());
    let r = run::run(&mut plant, &man);
    assert_eq!(r.status, STATUS_OK);
    let at = |t: f64| r.samples.iter().find(|s| s.t_s >= t).unwrap().observation;
    assert!(at(0.15).steer > 0.0, "the bar first turns right");
    let later = at(1.0);
    assert!(
        later.roll < 0.0,
        "then the machine leans left: {}",
        later.roll
    );
    assert!(later.yaw_rate < 0.0, "and turns left: {}", later.yaw_rate);
}

/// Relative size of a balance residual allowed against the model's own scale [-].
const BALANCE_REL: f64 = 1e-9;

/// Reference: the trim's 200 m radius, and the balances (29)–(31), which hold
/// identically for the exact equations: bounded by 1e-9 of the weight m g,
/// m g h and m g V, so a missing force or power term of 1e-5 N or W fails
/// (the paper's 0.4 N / 0.3 N m / 0.32 W would excuse it).
#[test]
fn steady_turn_run_reaches_the_turn_with_balances_at_round_off() {
    let m = model();
    let man = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let v = steady_turn::verify(&m, &man, SimConfig::default(), |_| {}).unwrap();
    assert_eq!(v.run.status, STATUS_OK);
    assert_eq!(v.run.samples.len(), 3001);
    assert_eq!(v.balances.len(), 3001);
    assert!(v.balances.iter().all(Option::is_some));
    let w = &v.window;
    assert_eq!(w.samples, 1001);
    assert!((w.yaw_rate_radps.unwrap().mean - 0.075).abs() < 0.005);
    assert!((w.speed_mps.unwrap().mean - 15.0).abs() < 0.05);
    assert!(w.roll_deg.unwrap().mean > 0.0, "a right turn leans right");
    // Bounded by the model's own scale, not the paper's 0.4 N / 0.3 N m / 0.32 W.
    let veh = m.vehicle();
    let weight = veh.total_mass() * veh.gravity;
    let (f, mo, p) = (
        w.force_n.unwrap().max,
        w.moment_nm.unwrap().max,
        w.abs_power_w.unwrap().max,
    );
    println!("balances max: |ΔF| {f:.2e} N, |ΔM| {mo:.2e} N m, |ΔP| {p:.2e} W");
    assert!(f < BALANCE_REL * weight, "|ΔF| {f}");
    assert!(
        mo < BALANCE_REL * weight * veh.mass_centre_height(),
        "|ΔM| {mo}"
    );
    assert!(p < BALANCE_REL * weight * man.initial.speed_mps, "|ΔP| {p}");
    assert!((v.trim.radius_m - 200.0).abs() < 1e-6);
    let summary = v.summary("v.toml", "m.toml", &man);
    let md = steady_turn::report_markdown(&summary);
    assert!(md.contains("| traction power [W] |"));
    assert!(steady_turn::summary_table(&summary).contains("run status: ok"));
}
