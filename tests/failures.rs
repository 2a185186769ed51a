//! A run that capsizes, diverges or loses a tire stops with that status and
//! the time, and keeps what it computed until then (symbolic model, driven
//! through the comparison crate's run loop).

use std::path::Path;

use compare::Manoeuvre;
use compare::run::{STATUS_OK, run};
use compare::symbolic_plant;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn model() -> Model {
    let v = Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/fixtures/vehicles/paper_awd.toml"
    ))
    .unwrap();
    Model::new(&v, Options::default())
}

fn manoeuvre(inputs: &str, speed: f64) -> Manoeuvre {
    let text = format!(
        "name = \"t\"\ndescription = \"t\"\nduration_s = 10.0\noutput_rate_hz = 100.0\ncontrol_rate_hz = 100.0\n[initial]\nspeed_mps = {speed}\n[inputs]\n{inputs}\n"
    );
    Manoeuvre::from_toml_str(&text, Path::new("test.toml")).unwrap()
}

fn check_stop(m: &Manoeuvre, status: &str) -> f64 {
    let model = model();
    let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
    let r = run(&mut plant, m);
    assert_eq!(r.status, status, "{:?}", r.failure);
    let t = r.failure_time_s.expect("a failure time");
    assert!(t > 0.0 && t < m.duration_s);
    // Everything up to the failure is kept, nothing after it.
    let last = r.samples.last().unwrap().t_s;
    assert!(
        last <= t && t - last <= 1.0 / m.output_rate_hz + 1e-9,
        "last sample {last}, failure {t}"
    );
    assert!(r.samples.iter().all(|s| s.observation.roll.is_finite()));
    t
}

#[test]
fn a_large_steering_torque_capsizes_the_machine() {
    // Steering torque held to the right: the machine leans left and falls.
    let t = check_stop(
        &manoeuvre(
            "tau_steer = { kind = \"step\", t_s = 0.5, before = 0.0, after = 40.0 }",
            10.0,
        ),
        "capsized",
    );
    assert!(t < 5.0);
}

/// The loader refuses a 1e308 N m torque by its range (`docs/input-ranges.md`),
/// so the input is set on the loaded manoeuvre directly: the run loop must
/// still end a run whose state overflows with `diverged`, keeping what came
/// before.
#[test]
fn a_non_finite_input_diverges() {
    let mut m = manoeuvre(
        "tau_rear = { kind = \"step\", t_s = 1.0, before = 0.0, after = 10.0 }",
        15.0,
    );
    m.inputs.tau_rear = Some(compare::Profile::Step {
        t_s: 1.0,
        before: 0.0,
        after: 1e308,
    });
    check_stop(&m, "diverged");
}

#[test]
fn a_burnout_loses_the_rear_tire() {
    // 1500 N m at the rear wheel spins it up past the law's slip range.
    check_stop(
        &manoeuvre(
            "tau_rear = { kind = \"step\", t_s = 1.0, before = 0.0, after = 1500.0 }",
            15.0,
        ),
        "tire_lost",
    );
}

#[test]
fn a_quiet_run_completes() {
    let model = model();
    let m = manoeuvre(
        "tau_steer = { kind = \"pulse\", t0_s = 1.0, width_s = 0.2, amplitude = 1.0 }",
        15.0,
    );
    let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
    let r = run(&mut plant, &m);
    assert_eq!(r.status, STATUS_OK);
    assert_eq!(r.samples.len(), 1001);
}
