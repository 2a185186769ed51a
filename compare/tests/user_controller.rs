//! A controller of one's own on every model of the catalogue: the
//! step-by-step plant ([`compare::StepPlant`]) and [`run::run_controller`]
//! against the built-in run of a manoeuvre file, and a user-written speed
//! hold doing its job on every model (issue 20, item 1).

use std::path::Path;

use compare::catalogue::{self, Setup, StepError, StepPlant, start_manoeuvre};
use compare::plant::controller::Controller;
use compare::run::{self, RunResult, STATUS_OK};
use compare::{Inputs, Manoeuvre, ModelId, Observation};
use vehicle::Vehicle;

fn vehicle() -> Vehicle {
    Vehicle::from_file(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/vehicles/paper_awd.toml"),
    )
    .unwrap()
}

/// Open-loop steering pulse and a drive-torque step on the rear wheel, at
/// a control rate of 100 Hz: values the Rust controller below repeats.
const OPEN_LOOP: &str = r#"
name = "open"
description = "a steering pulse and a rear drive step"
duration_s = 1.0
output_rate_hz = 100.0
control_rate_hz = 100.0
[initial]
speed_mps = 12.0
[inputs]
tau_steer = { kind = "step", t_s = 0.2, before = 0.0, after = 1.5 }
tau_rear = { kind = "step", t_s = 0.5, before = 20.0, after = 60.0 }
"#;

/// [`OPEN_LOOP`] as a user would write it in code.
fn open_loop(t: f64) -> Inputs {
    Inputs {
        tau_rear: if t < 0.5 { 20.0 } else { 60.0 },
        tau_front: 0.0,
        tau_steer: if t < 0.2 { 0.0 } else { 1.5 },
    }
}

fn assert_same_samples(a: &RunResult, b: &RunResult, what: &str) {
    assert_eq!(a.status, b.status, "{what}");
    assert_eq!(a.samples.len(), b.samples.len(), "{what}");
    for (x, y) in a.samples.iter().zip(&b.samples) {
        assert_eq!(x.observation, y.observation, "{what} at t = {}", x.t_s);
        assert_eq!(x.inputs, y.inputs, "{what} at t = {}", x.t_s);
    }
}

/// Reference: the built-in run of a manoeuvre file (`catalogue::run`, what
/// `awd simulate` does). Bug caught: `run_controller` or the step-by-step
/// plant driving a model otherwise than the built-in loop (another start,
/// a skipped start check, inputs applied a tick late), on any model.
#[test]
fn a_user_controller_and_the_step_plant_repeat_the_built_in_run_on_every_model() {
    let v = vehicle();
    let m = Manoeuvre::from_toml_str(OPEN_LOOP, Path::new("open.toml")).unwrap();
    for &id in ModelId::ALL {
        let built_in = catalogue::run(id, &v, &Setup::default(), &m, &mut |_| {}).unwrap();
        assert_eq!(built_in.status, STATUS_OK, "{id}");
        let mut user = open_loop;
        let mine = catalogue::with_plant(id, &v, &Setup::default(), &m, |p| {
            run::run_controller(p, &m, &mut user, |_| {})
        })
        .unwrap();
        assert_same_samples(&built_in, &mine, &format!("run_controller on {id}"));

        let mut plant = StepPlant::new(id, &v, Setup::default(), m.clone()).unwrap();
        let dt = m.control_period_s();
        for k in 0..m.control_steps() {
            let s = &built_in.samples[k as usize];
            assert_eq!(plant.observe(), s.observation, "{id} step {k}");
            plant.advance(&open_loop(m.tick_time_s(k)), dt).unwrap();
        }
        assert_eq!(
            plant.observe(),
            built_in.samples.last().unwrap().observation
        );
        // A reset repeats the episode from its first observation.
        plant.reset().unwrap();
        assert_eq!(
            plant.observe(),
            built_in.samples[0].observation,
            "{id} reset"
        );
    }
}

/// A user's speed hold: a P controller on the speed error, the drive split
/// evenly; the rider's hands off the bar.
struct SpeedHold {
    target_mps: f64,
    kp: f64,
}

impl Controller for SpeedHold {
    fn inputs(&mut self, _t: f64, obs: &Observation) -> Inputs {
        let drive = self.kp * (self.target_mps - obs.speed);
        Inputs {
            tau_rear: 0.5 * drive,
            tau_front: 0.5 * drive,
            tau_steer: 0.0,
        }
    }
}

/// Reference: the speed's own balance. With no drive the aerodynamic drag
/// and rolling resistance slow the machine; a speed hold with gain kp
/// (N m per m/s) acting through the wheel radius must keep it nearer the
/// target. Bug caught: the controller's torques not reaching the model
/// (sign, wheel swapped, dropped), on any model.
#[test]
fn a_user_speed_hold_keeps_the_speed_on_every_model() {
    let v = vehicle();
    let target = 15.0;
    let duration = 2.0;
    let m = Manoeuvre {
        duration_s: duration,
        ..start_manoeuvre(
            compare::scenario::manoeuvre::Initial {
                speed_mps: target,
                roll_rad: 0.0,
                steer_rad: 0.0,
                yaw_rate_radps: 0.0,
            },
            None,
        )
    };
    for &id in ModelId::ALL {
        let speed_after = |c: &mut dyn Controller| {
            let r = catalogue::with_plant(id, &v, &Setup::default(), &m, |p| {
                run::run_controller(p, &m, c, |_| {})
            })
            .unwrap();
            assert_eq!(r.status, STATUS_OK, "{id}");
            r.samples.last().unwrap().observation.speed
        };
        let coasting = speed_after(&mut |_t: f64| Inputs::default());
        let held = speed_after(&mut SpeedHold {
            target_mps: target,
            kp: 200.0,
        });
        assert!(
            coasting < target,
            "{id}: coasting did not slow ({coasting} m/s)"
        );
        assert!(
            (held - target).abs() < 0.25 * (target - coasting),
            "{id}: held {held} m/s, coasting {coasting} m/s"
        );
    }
}

/// Reference: the documented torque range (docs/input-ranges.md) and the
/// control rates. Bug caught: a non-finite or absurd torque or interval
/// reaching the integrator (a panic or a silent NaN) instead of an error
/// naming the field and value.
#[test]
fn a_bad_step_is_refused_by_name_and_leaves_the_plant() {
    let v = vehicle();
    let mut plant = StepPlant::at_speed(ModelId::Symbolic, &v, 10.0).unwrap();
    let before = plant.observe();
    let bad = Inputs {
        tau_rear: f64::NAN,
        ..Inputs::default()
    };
    let e = plant.advance(&bad, 0.01).unwrap_err();
    assert!(matches!(e, StepError::Input(_)));
    assert!(e.to_string().contains("tau_rear"), "{e}");
    let e = plant.advance(&Inputs::default(), -0.01).unwrap_err();
    assert!(e.to_string().contains("dt"), "{e}");
    assert_eq!(plant.observe(), before);
    assert_eq!(plant.status().word(), STATUS_OK);
    assert!(
        StepPlant::at_speed(ModelId::Symbolic, &v, -3.0)
            .err()
            .is_some_and(|e| e.to_string().contains("initial.speed_mps"))
    );
}

#[allow(dead_code)]
#[path = "../examples/my_controller.rs"]
mod my_controller;

/// Reference: the targets the example's controller tracks (a speed and a
/// steady yaw rate, which a steady turn holds at any lean). Bug caught: the
/// example (the README's) not building or not controlling a symbolic and a
/// multibody model alike through the public API.
#[test]
fn the_example_controller_tracks_its_targets_on_a_symbolic_and_a_multibody_model() {
    for model in ["symbolic", "multibody"] {
        let o = my_controller::ride(model, 15.0).unwrap();
        assert!(
            (o.speed - my_controller::SPEED_MPS).abs() < 0.2,
            "{model}: speed {} m/s",
            o.speed
        );
        let target = my_controller::YAW_RATE_TARGET_RADPS;
        assert!(
            (o.yaw_rate - target).abs() < 0.2 * target,
            "{model}: yaw rate {} rad/s",
            o.yaw_rate
        );
    }
}
