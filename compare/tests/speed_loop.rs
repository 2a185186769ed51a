//! Fig. 7's speed loop and symbolic loads (issue 7, item 5).
//!
//! The acceleration-in-turn manoeuvre must show the load transfer, not the
//! rider's speed PI ringing: its gains are checked against the closed-loop
//! damping of the longitudinal dynamics computed here from the vehicle data
//! (docs/calibration.md §6), and its symbolic run must move the loads
//! (quasi-static transfer) smoothly.

use std::path::Path;

use compare::Manoeuvre;
use compare::run::{STATUS_OK, run};
use compare::scenario::rider::{PAPER_SPEED_KI, PAPER_SPEED_KP};
use compare::symbolic_plant;
use symbolic::sim::SimConfig;
use symbolic::{LoadModel, Model, Options};
use vehicle::Vehicle;

/// Damping the issue asks of the acceleration-in-turn speed loop [-].
const MIN_DAMPING: f64 = 0.7;
/// The paper's printed gains must come out this lightly damped (they ring).
const PAPER_DAMPING_BELOW: f64 = 0.05;

fn fixture(p: &str) -> String {
    format!("{}/../fixtures/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn vehicle() -> Vehicle {
    Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap()
}

/// Translational inertia of the machine with its spinning parts rolling
/// without slip: m + (iry + ify + n² I_fly,r + n² I_fly,f) / R² [kg]
/// (both radii equal on the default machine; the rear one drives).
fn translational_inertia(v: &Vehicle) -> f64 {
    let r = v.geometry.rear_radius;
    let rf = v.geometry.front_radius;
    let spin = v.wheels.rear.spin_inertia / (r * r)
        + v.wheels.front.spin_inertia / (rf * rf)
        + v.flywheels.rear.inertia * v.flywheels.rear.ratio.powi(2) / (r * r)
        + v.flywheels.front.inertia * v.flywheels.front.ratio.powi(2) / (rf * rf);
    v.total_mass() + spin
}

/// Closed-loop damping ratio of M dV/dt = τ/R − D(V) under τ = kp e + ki ∫e,
/// linearized at `speed`: M s² + (c + kp/R) s + ki/R = 0, c = ρ CdA V.
fn damping(v: &Vehicle, kp: f64, ki: f64, speed: f64) -> f64 {
    let m = translational_inertia(v);
    let r = v.geometry.rear_radius;
    let c = v.aero.air_density * v.aero.drag_area * speed;
    (c + kp / r) / (2.0 * (ki * m / r).sqrt())
}

/// Reference: the second-order closed loop above, from the vehicle file.
/// Catches gains that ring (the printed P1 = 2, I1 = 210, ζ ≈ 0.02) or a
/// vehicle recalibration that leaves the manoeuvre's gains under-damped;
/// the check on the printed gains catches a wrong inertia or drag slope in
/// this very formula (the paper's loop is known to ring with a ~4 s period).
#[test]
fn accel_in_turn_speed_loop_is_well_damped_from_15_to_20_mps() {
    let v = vehicle();
    let m = Manoeuvre::from_file(fixture("manoeuvres/accel_in_turn.toml")).unwrap();
    let s = m
        .rider
        .speed
        .as_ref()
        .expect("accel_in_turn has a speed loop");
    for speed in [15.0, 20.0] {
        let z = damping(&v, s.kp, s.ki, speed);
        assert!(z >= MIN_DAMPING, "zeta {z} at {speed} m/s");
        let paper = damping(&v, PAPER_SPEED_KP, PAPER_SPEED_KI, speed);
        assert!(paper < PAPER_DAMPING_BELOW, "printed gains: zeta {paper}");
    }
    let period = 2.0 * std::f64::consts::PI
        / (PAPER_SPEED_KI / (v.geometry.rear_radius * translational_inertia(&v))).sqrt();
    assert!(
        (3.5..4.5).contains(&period),
        "printed-gain period {period} s"
    );
}

/// Reference: the file format contract (`load_model` overrides the suite's
/// symbolic loads, absent keeps them, an unknown value is refused). Catches
/// the key being dropped or ignored, which would leave Fig. 7's symbolic
/// line at constant loads.
#[test]
fn load_model_key_selects_the_symbolic_loads() {
    let m = Manoeuvre::from_file(fixture("manoeuvres/accel_in_turn.toml")).unwrap();
    assert_eq!(m.load_model, Some(LoadModel::QuasiStaticTransfer));
    let o = m.symbolic_options(Options::default());
    assert_eq!(o.loads, LoadModel::QuasiStaticTransfer);
    assert_eq!(
        Options {
            loads: LoadModel::Static,
            ..o
        },
        Options::default()
    );
    let plain = Manoeuvre::from_file(fixture("manoeuvres/minor_steer_torque.toml")).unwrap();
    assert_eq!(plain.load_model, None);
    assert_eq!(
        plain.symbolic_options(Options::default()),
        Options::default()
    );
    let text = std::fs::read_to_string(fixture("manoeuvres/accel_in_turn.toml")).unwrap();
    let bad = text.replace("\"quasi_static_transfer\"", "\"dynamic\"");
    assert!(Manoeuvre::from_toml_str(&bad, Path::new("bad.toml")).is_err());
}

/// Samples between the load checks (0.5 s at the file's 100 Hz): an eighth
/// of the printed gains' 4 s period, over which their ±40 N ring moves the
/// load by tens of newtons [-].
const SPACING: usize = 50;

/// Reference: the quasi-static pitch balance ΔZf = −[(ΣX − D) hG + D z_cp]/w
/// moves load from the front to the rear as the drive force and the drag
/// grow, so over the speed ramp (11–25 s) the front load must fall
/// monotonically (checked every 0.5 s, to 0.5 N) by at least a tenth of
/// the drag growth's own share. Catches a ringing speed loop (the printed
/// gains swing the load up and down with a 4 s period) and constant loads.
#[test]
fn accel_in_turn_symbolic_front_load_falls_smoothly() {
    let v = vehicle();
    let m = Manoeuvre::from_file(fixture("manoeuvres/accel_in_turn.toml")).unwrap();
    let model = Model::new(&v, m.symbolic_options(Options::default()));
    let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
    let r = run(&mut plant, &m);
    assert_eq!(r.status, STATUS_OK);
    let front: Vec<(f64, f64)> = r
        .samples
        .iter()
        .filter(|s| (11.0..=25.0).contains(&s.t_s))
        .step_by(SPACING)
        .map(|s| (s.t_s, s.observation.front.fz))
        .collect();
    let tolerance_n = 0.5;
    for w in front.windows(2) {
        assert!(
            w[1].1 <= w[0].1 + tolerance_n,
            "front load rises {} -> {} N at {} s",
            w[0].1,
            w[1].1,
            w[1].0
        );
    }
    // Drag growth alone from 15 to 20 m/s, through the cp height: a floor.
    let a = &v.aero;
    let drag = |u: f64| 0.5 * a.air_density * a.drag_area * u * u;
    let floor = 0.1 * (drag(20.0) - drag(15.0)) * a.cp_height / v.wheelbase();
    let fall = front[0].1 - front[front.len() - 1].1;
    assert!(fall > floor, "front load falls {fall} N, floor {floor} N");
}
