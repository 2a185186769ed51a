//! The run loop, the controls and the rider on a toy plant: timing, held
//! inputs, drive split, failures, closed loops. No symbolic model needed.

mod common;

use std::path::Path;

use common::{ToyPlant, fixture, observation};
use compare::plant::controls::{Controls, split_drive};
use compare::run::{self, STATUS_OK};
use compare::{Manoeuvre, Rider};

fn manoeuvre(text: &str) -> Manoeuvre {
    Manoeuvre::from_toml_str(text, Path::new("test.toml")).unwrap()
}

const OPEN_LOOP: &str = r#"
name = "open"
description = "open-loop ramp of the steering torque and a step of the drive"
duration_s = 1.0
output_rate_hz = 100.0
control_rate_hz = 1000.0
front_split = 0.25
[initial]
speed_mps = 10.0
[inputs]
tau_steer = { kind = "ramp", t0_s = 0.0, t1_s = 1.0, from = 0.0, to = 1.0 }
tau_drive = { kind = "step", t_s = 0.5, before = 8.0, after = 16.0 }
tau_rear = { kind = "constant", value = 1.0 }
"#;

#[test]
fn samples_at_output_rate_with_exact_times() {
    let m = manoeuvre(OPEN_LOOP);
    let mut plant = ToyPlant::new(10.0);
    let r = run::run(&mut plant, &m);
    assert_eq!(r.status, STATUS_OK);
    assert!(r.is_ok() && r.failure.is_none() && r.failure_time_s.is_none());
    assert_eq!(plant.advances, 1000);
    assert_eq!(r.samples.len(), 101);
    for (k, s) in r.samples.iter().enumerate() {
        assert_eq!(s.t_s, k as f64 / 100.0);
        assert!(s.state.is_none(), "the toy plant has no symbolic state");
    }
    assert_eq!(r.sim_time_s, 1.0);
    assert!(r.wall_time_s >= 0.0);
    assert_eq!(r.front_split, 0.25);
    let sum = r.summary();
    assert_eq!(sum.samples, 101);
    assert_eq!(sum.status, "ok");
    assert_eq!(sum.failure_time_s, None);
}

#[test]
fn samples_hold_the_inputs_of_the_interval_before_them() {
    let m = manoeuvre(OPEN_LOOP);
    let r = run::run(&mut ToyPlant::new(10.0), &m);
    // t = 0: nothing applied yet.
    assert_eq!(r.samples[0].inputs, compare::plant::Inputs::default());
    // Sample at 0.5 s: inputs computed at the tick 0.499 s.
    let s = &r.samples[50];
    let t_prev = 499.0 / 1000.0;
    assert_eq!(s.inputs.tau_steer, t_prev);
    // Drive 8 N m before the step, split 0.25 to the front; +1 open-loop rear.
    assert_eq!(s.inputs.tau_front, 0.25 * 8.0);
    assert_eq!(s.inputs.tau_rear, 1.0 + 0.75 * 8.0);
    let s = &r.samples[51];
    assert_eq!(s.inputs.tau_front, 0.25 * 16.0);
    assert_eq!(s.inputs.tau_rear, 1.0 + 0.75 * 16.0);
    // The observation is under the same inputs.
    assert_eq!(
        s.observation.drive_power,
        (s.inputs.tau_rear + s.inputs.tau_front) * s.observation.speed
    );
}

#[test]
fn vehicle_split_applies_without_override() {
    let text = OPEN_LOOP.replace("front_split = 0.25\n", "");
    let m = manoeuvre(&text);
    let r = run::run(&mut ToyPlant::new(10.0).with_front_split(0.5), &m);
    assert_eq!(r.front_split, 0.5);
    assert_eq!(r.samples[10].inputs.tau_front, 4.0);
    assert_eq!(r.samples[10].inputs.tau_rear, 5.0);
    assert_eq!(split_drive(10.0, 0.3), (0.7 * 10.0, 3.0));
}

#[test]
fn failure_stops_the_run_and_keeps_samples() {
    let m = manoeuvre(OPEN_LOOP);
    let mut plant = ToyPlant::new(10.0);
    plant.fail_at_s = Some(0.2555);
    let r = run::run(&mut plant, &m);
    assert_eq!(r.status, "capsized");
    assert!(!r.is_ok());
    let f = r.failure.as_ref().unwrap();
    assert_eq!(f.message, "toy capsize");
    assert_eq!(r.failure_time_s, Some(f.t_s));
    assert_eq!(r.sim_time_s, 0.255);
    // Samples 0 .. 0.25 s.
    assert_eq!(r.samples.len(), 26);
    assert_eq!(r.samples.last().unwrap().t_s, 0.25);
    let sum = r.summary();
    assert_eq!(sum.status, "capsized");
    assert_eq!(sum.failure_message.as_deref(), Some("toy capsize"));
    let json = serde_json::to_value(&sum).unwrap();
    assert_eq!(json["status"], "capsized");
    assert!(json["failure_time_s"].is_number());
}

#[test]
fn progress_is_called_once_per_sample() {
    let m = manoeuvre(OPEN_LOOP);
    let mut times = Vec::new();
    run::run_with_progress(&mut ToyPlant::new(10.0), &m, |t| times.push(t));
    assert_eq!(times.len(), 101);
    assert_eq!(times[100], 1.0);
}

#[test]
fn steady_turn_loops_reach_their_targets_on_the_toy_plant() {
    // The real fixture, on a plant with counter-steering signs: the default
    // sign -1 must drive the yaw rate up to the target.
    let m = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let r = run::run(&mut ToyPlant::new(15.0), &m);
    assert_eq!(r.status, STATUS_OK);
    assert_eq!(r.samples.len(), 3001);
    let last = r.samples.last().unwrap();
    assert!(
        (last.observation.speed - 15.0).abs() < 1e-6,
        "speed {}",
        last.observation.speed
    );
    assert!(
        (last.observation.yaw_rate - 0.075).abs() < 1e-6,
        "yaw rate {}",
        last.observation.yaw_rate
    );
    // Holding the turn needs a negative steering torque on this plant.
    assert!(last.inputs.tau_steer < 0.0);
    let mean =
        run::window_mean(&r.samples, 15.0, 25.0, |_, s| Some(s.observation.yaw_rate)).unwrap();
    assert!((mean - 0.075).abs() < 1e-5);
    assert_eq!(
        run::window_mean(&r.samples, 40.0, 50.0, |_, s| Some(s.t_s)),
        None
    );
}

#[test]
fn rider_outputs_add_to_open_loop_profiles() {
    let text = r#"
name = "both"
description = "open loop plus rider on the same inputs"
duration_s = 1.0
output_rate_hz = 100.0
[initial]
speed_mps = 10.0
[inputs]
tau_steer = { kind = "constant", value = 2.0 }
tau_drive = { kind = "constant", value = 3.0 }
[rider.speed]
target = { kind = "constant", value = 11.0 }
kp = 4.0
ki = 0.0
[rider.yaw_rate]
target = { kind = "constant", value = 0.5 }
kp = 10.0
ki = 0.0
"#;
    let m = manoeuvre(text);
    let mut c = Controls::new(&m, 0.0);
    let i = c.inputs(0.0, &observation(0.0, 10.0, 0.25, 0.0));
    assert_eq!(i.tau_rear, 3.0 + 4.0 * 1.0);
    assert_eq!(i.tau_front, 0.0);
    assert_eq!(i.tau_steer, 2.0 - 10.0 * 0.25);
}

#[test]
fn rider_loops_integrate_at_the_control_period() {
    let text = r#"
name = "rider"
description = "integral gains only"
duration_s = 1.0
output_rate_hz = 100.0
control_rate_hz = 1024.0
[initial]
speed_mps = 10.0
[rider.speed]
target = { kind = "constant", value = 10.5 }
kp = 0.0
ki = 2.0
[rider.yaw_rate]
target = { kind = "constant", value = 0.25 }
kp = 0.0
ki = 4.0
sign = 1.0
[rider.roll]
target = { kind = "ramp", t0_s = 0.0, t1_s = 1.0, from = 0.0, to = 1.0 }
kp = 8.0
ki = 0.0
kd = 1.0
"#;
    // 1024 Hz does not divide 100 Hz: refused; use 1000/100 for timing but
    // test the rider directly at dt = 1/1024 (exact in binary).
    assert!(Manoeuvre::from_toml_str(text, Path::new("r.toml")).is_err());
    let m = manoeuvre(&text.replace("1024.0", "1000.0"));
    let mut rider = Rider::new(&m.rider);
    let dt = 1.0 / 1024.0;
    let obs = observation(0.0, 10.0, 0.0, 0.0);
    let first = rider.command(0.5, &obs, dt);
    // Integrals start at zero: only the roll PD acts. Roll target 0.5 at
    // t = 0.5, its rate 1 rad/s, measured rate 0.
    assert_eq!(first.drive_torque_nm, 0.0);
    assert_eq!(
        first.steer_torque_nm,
        8.0 * 0.5 + 1.0 * ((0.5 - (0.5 - dt)) / dt)
    );
    let second = rider.command(0.5, &obs, dt);
    assert_eq!(second.drive_torque_nm, 2.0 * 0.5 * dt);
    let (_, pi) = rider.speed.as_ref().unwrap();
    assert_eq!(pi.integral, 2.0 * 0.5 * dt);
    let (_, pi) = rider.yaw_rate.as_ref().unwrap();
    assert_eq!(pi.integral, 2.0 * 0.25 * dt);
}

/// Reference: the manoeuvre's own duration. Bug caught: a duration that is
/// not a whole number of output periods ending the time series at the last
/// output tick (2.8 s) while `sim_time_s` says 2.825 s (issue 24).
#[test]
fn the_last_tick_is_recorded_off_the_output_grid() {
    let m = manoeuvre(&OPEN_LOOP.replace("duration_s = 1.0", "duration_s = 2.825"));
    let r = run::run(&mut ToyPlant::new(10.0), &m);
    assert_eq!(r.status, STATUS_OK);
    let last = r.samples.last().unwrap();
    assert_eq!(last.t_s, 2.825);
    assert_eq!(r.sim_time_s, last.t_s);
    // Every other sample stays on the 100 Hz grid: 0 .. 2.82 and the end.
    assert_eq!(r.samples.len(), 284);
    assert_eq!(r.samples[282].t_s, 2.82);
}

/// A toy plant whose observation turns non-finite at `nan_at_s`.
struct NanPlant {
    inner: ToyPlant,
    nan_at_s: f64,
}

impl compare::plant::Plant for NanPlant {
    fn front_split(&self) -> f64 {
        self.inner.front_split()
    }
    fn observe(&self) -> compare::Observation {
        let mut o = self.inner.observe();
        if self.inner.t >= self.nan_at_s - 1e-12 {
            o.rear.fx = f64::NAN;
        }
        o
    }
    fn advance(
        &mut self,
        inputs: &compare::plant::Inputs,
        dt: f64,
    ) -> Result<(), compare::plant::RunFailure> {
        self.inner.advance(inputs, dt)
    }
}

/// Reference: the CSV's promise of numbers only. Bug caught: a failed run
/// writing NaN into its time series (the toroidal start at roll 1.56 rad
/// wrote NaN in 15 tire columns, issue 24).
#[test]
fn a_non_finite_observation_ends_the_run_unrecorded() {
    let m = manoeuvre(OPEN_LOOP);
    let mut plant = NanPlant {
        inner: ToyPlant::new(10.0),
        nan_at_s: 0.5,
    };
    let r = run::run(&mut plant, &m);
    assert_eq!(r.status, "diverged");
    assert_eq!(r.failure_time_s, Some(0.5));
    assert!(
        r.failure.as_ref().unwrap().message.contains("not finite"),
        "{:?}",
        r.failure
    );
    assert_eq!(r.samples.last().unwrap().t_s, 0.49);
    let csv = compare::report::output::timeseries_csv(&r.samples, None);
    assert!(!csv.contains("NaN"), "no NaN in the CSV");
}
