//! Every model through wheel spin and lock (docs/slip-regime.md): the
//! symbolic model and the multibody machine (full, with relaxation and the
//! PAC-MC law; full with the paper's law; equivalent, steady slips) driven
//! straight from 10 m/s with a rear torque that spins the rear wheel past
//! λ = 1, and braked through lock (λ = −1) and back.

mod common;

use std::path::Path;

use common::fixture;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{self, STATUS_OK};
use compare::{Manoeuvre, RunResult, WheelSignals, symbolic_plant};
use multibody::config::TireLaw;
use symbolic::sim::SimConfig;
use symbolic::{LoadModel, Model, Options};
use vehicle::{TireParams, Vehicle};

/// The fixture vehicle with its `slip_limit` at the largest value a file
/// may give (1e4): a lock has σ ≥ 1000, past the fixture's 0.5; the limit
/// is the user's stop, and these tests are about what the laws and models
/// do without it.
fn vehicle() -> Vehicle {
    let mut v = Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    v.tires.rear.slip_limit = vehicle::ranges::SLIP_LIMIT.max;
    v.tires.front.slip_limit = vehicle::ranges::SLIP_LIMIT.max;
    v
}

/// A straight run from 10 m/s with the rear torque profile `tau_rear` (a
/// TOML table profile) and the rider's roll loop holding the machine
/// upright.
fn manoeuvre(name: &str, tau_rear: &str) -> Manoeuvre {
    Manoeuvre::from_toml_str(&text(name, tau_rear), Path::new("large_slip.toml")).unwrap()
}

/// [`manoeuvre`] on a road of uniform friction scale `mu` (one patch over
/// the whole plane; the multibody machine only).
fn manoeuvre_on(name: &str, tau_rear: &str, mu: f64) -> Manoeuvre {
    let road = format!(
        "[road]\nfriction = [{{ x_min = -inf, x_max = inf, y_min = -inf, y_max = inf, scale = {mu:?} }}]\n"
    );
    let text = text(name, tau_rear) + &road;
    Manoeuvre::from_toml_str(&text, Path::new("large_slip.toml")).unwrap()
}

/// The manoeuvre file of [`manoeuvre`].
fn text(name: &str, tau_rear: &str) -> String {
    format!(
        r#"
name = "{name}"
description = "straight, rear wheel torque pulse"
duration_s = 2.0
output_rate_hz = 500.0
control_rate_hz = 500.0
[initial]
speed_mps = 10.0
[inputs]
tau_rear = {tau_rear}
[rider.roll]
target = {{ kind = "constant", value = 0.0 }}
kp = 30.0
ki = 0.0
kd = 5.0
"#
    )
}

/// Drive torque 900 N m on the rear wheel over 0.2–0.45 s: well above the
/// rear's peak R X̂ ≈ 570 N m at its static load, so the symbolic model's
/// rear wheel (static loads, no pitch) spins up past λ = 1.
const SPIN: &str =
    r#"{ kind = "table", t_s = [0.2, 0.25, 0.4, 0.45], value = [0.0, 900.0, 900.0, 0.0] }"#;
/// The multibody machine cannot spin its rear wheel on μ = 1 without a
/// wheelie: front load × w = m g l_r − τ − X (h − R) ≈ 1414 N m − τ − 0.31 m
/// X reaches zero before τ passes R X̂ with the load transfer (900 N m held
/// lifts the front wheel at 0.27 s: `wheel_left_road`, a result, not a
/// failure of the slip treatment). On μ = 0.3 (R X̂ ≈ 200 N m) 500 N m spins
/// it with the front on the road.
const SPIN_LOW_GRIP: &str =
    r#"{ kind = "table", t_s = [0.2, 0.25, 0.45, 0.5], value = [0.0, 500.0, 500.0, 0.0] }"#;
/// Friction scale of the multibody spin run's road [-].
const LOW_GRIP: f64 = 0.3;
/// Brake torque 800 N m on the rear wheel over 0.2–0.45 s: above the
/// rear's peak R X̂ ≈ 570 N m at its static load, so the wheel locks and
/// turns backwards until the torque ends, then spins back up through lock.
const LOCK: &str =
    r#"{ kind = "table", t_s = [0.2, 0.25, 0.4, 0.45], value = [0.0, -800.0, -800.0, 0.0] }"#;

fn symbolic(v: &Vehicle, m: &Manoeuvre, options: Options) -> RunResult {
    let model = Model::new(v, options);
    let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
    run::run(&mut plant, m)
}

fn multibody(v: &Vehicle, m: &Manoeuvre, config: multibody::Config) -> RunResult {
    let mut plant = MultibodyPlant::for_manoeuvre(v, &config, m).unwrap();
    run::run(&mut plant, m)
}

/// The ellipse norm of one tire's sample against the law's own peaks at
/// its load and friction scale μ, μ (Z/Zo) Dx and μ (Z/Zo) Dy [-].
fn ellipse(p: &TireParams, w: &WheelSignals, mu: f64) -> f64 {
    let ratio = mu * w.fz / p.nominal_load;
    vehicle::friction_ellipse::norm(w.fx, w.fy, ratio * p.dx, ratio * p.dy)
}

/// Checks of one run: status ok, every sample finite, the friction ellipse
/// (hence the circle) held at every sample on both tires; returns the rear
/// wheel's (min λ, max λ).
fn check(label: &str, v: &Vehicle, r: &RunResult, mu: f64) -> (f64, f64) {
    assert_eq!(r.status, STATUS_OK, "{label}: {:?}", r.failure);
    assert!(
        (r.sim_time_s - 2.0).abs() < 1e-9,
        "{label} ended at {}",
        r.sim_time_s
    );
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in &r.samples {
        let o = &s.observation;
        for (p, w) in [(&v.tires.rear, &o.rear), (&v.tires.front, &o.front)] {
            let all = [w.lambda, w.alpha, w.sigma, w.fx, w.fy, w.fz, w.mx, w.mz];
            assert!(
                all.iter().all(|x| x.is_finite()),
                "{label} at {}: {w:?}",
                s.t_s
            );
            if w.fz > 0.0 {
                let e = ellipse(p, w, mu);
                assert!(e <= 1.0 + 1e-9, "{label} at {}: ellipse norm {e}", s.t_s);
                let peak = mu * w.fz / p.nominal_load * p.dx.max(p.dy);
                assert!(w.fx.hypot(w.fy) <= peak * (1.0 + 1e-9));
            }
        }
        lo = lo.min(o.rear.lambda);
        hi = hi.max(o.rear.lambda);
    }
    println!("{label}: rear λ in [{lo:.4}, {hi:.4}]");
    (lo, hi)
}

/// One model of the comparison suite.
enum Which {
    Symbolic(Options),
    Multibody(multibody::Config),
}

/// The suite's symbolic models (thin; toroidal with the load transfer,
/// `symbolic_toroidal`), the toroidal one with static loads, and the
/// multibody machine (full with either law; equivalent).
fn models() -> [(&'static str, Which); 6] {
    [
        ("symbolic", Which::Symbolic(Options::default())),
        ("symbolic toroidal", Which::Symbolic(Options::toroidal())),
        (
            "symbolic toroidal, load transfer",
            Which::Symbolic(transfer()),
        ),
        (
            "multibody (PAC-MC)",
            Which::Multibody(multibody::Config::default()),
        ),
        (
            "multibody (paper)",
            Which::Multibody(multibody::Config {
                tire_law: TireLaw::Paper,
                ..multibody::Config::default()
            }),
        ),
        (
            "multibody equivalent",
            Which::Multibody(multibody::Config::equivalent()),
        ),
    ]
}

/// The suite's `symbolic_toroidal` options: toroidal tires, quasi-static
/// load transfer.
fn transfer() -> Options {
    Options {
        loads: LoadModel::QuasiStaticTransfer,
        ..Options::toroidal()
    }
}

fn drive(v: &Vehicle, m: &Manoeuvre, which: &Which) -> RunResult {
    match which {
        Which::Symbolic(o) => symbolic(v, m, *o),
        Which::Multibody(c) => multibody(v, m, c.clone()),
    }
}

/// Reference: the wheel's spin balance, I ω̇ = τ − R X with |X| ≤ μ (Z/Zo) Dx:
/// 900 N m against at most ≈ 570 N m (symbolic, μ = 1), 500 N m against
/// ≈ 200 N m (multibody, μ = 0.3) must spin the rear wheel up, and after
/// the pulse the tire force brings it back to rolling. Bug caught: a model
/// that fails (tire_lost at λ ≥ 1, chatter, divergence, a step failure) or
/// lets the force pass the friction ellipse in spin.
#[test]
fn every_model_spins_the_rear_wheel_past_unit_slip() {
    let v = vehicle();
    for (label, config) in models() {
        if matches!(&config, Which::Symbolic(o) if *o == transfer()) {
            // With the load transfer on μ = 1 the rear's peak grows with
            // the drive (X̂ = μ (Z/Zo) Dx, Z = Z0 + X h/w) faster than a
            // torque can pass it before the front load goes to zero: a
            // wheelie the model cannot represent, not a slip case. Its spin
            // waits for friction scaling on the symbolic models (issue 17
            // item 1); its lock is tested below.
            continue;
        }
        let (m, mu) = match config {
            Which::Symbolic(_) => (manoeuvre("rear_spin", SPIN), 1.0),
            Which::Multibody(_) => (manoeuvre_on("rear_spin", SPIN_LOW_GRIP, LOW_GRIP), LOW_GRIP),
        };
        let r = drive(&v, &m, &config);
        let (_, hi) = check(label, &v, &r, mu);
        assert!(hi >= 1.0, "{label}: peak rear slip {hi}");
        let last = r.samples.last().unwrap().observation.rear.lambda;
        assert!(
            last.abs() < 0.05,
            "{label}: the wheel rolls again, λ = {last}"
        );
    }
}

/// Reference: the same spin balance under braking: 800 N m against at most
/// ≈ 570 N m (less as the load moves forward) locks the wheel (λ = −1) and turns it
/// backwards; released, it comes back through lock to rolling. Bug caught:
/// a singular theoretical slip at lock (NaN), a force that changes sign
/// past it, the symbolic simulator's old stop at λ ≤ −1.
#[test]
fn every_model_brakes_the_rear_wheel_through_lock_and_back() {
    let v = vehicle();
    let m = manoeuvre("rear_lock", LOCK);
    for (label, config) in models() {
        let r = drive(&v, &m, &config);
        let (lo, _) = check(label, &v, &r, 1.0);
        assert!(lo <= -1.0, "{label}: lowest rear slip {lo}");
        let last = r.samples.last().unwrap().observation.rear.lambda;
        assert!(
            last.abs() < 0.05,
            "{label}: the wheel rolls again, λ = {last}"
        );
    }
}

/// Reference: the friction ellipse, in combined slip where it binds: on
/// μ = 0.3 the rider's roll loop snaps the machine into a 0.15 rad lean
/// (the turn-in already asks the rear for more than its ellipse near
/// 1.2 s) and a rear drive pulse at 1.5 s spins the wheel. Every sample up
/// to the end of the run (the rear slides out: `capsized` is a result
/// here) keeps each tire inside its ellipse, and some rear sample lies on
/// it with both X and Y non-zero. Bug caught: a combined-slip limit missing
/// from either law in the machine (planted: with `paper_unlimited` or
/// `pacmc_unlimited` the norm reaches 1.00002 / 1.00009 at 1.23 s), or one
/// that limits X and Y separately.
#[test]
fn the_ellipse_holds_where_it_binds_in_a_turn() {
    let v = vehicle();
    let tau =
        r#"{ kind = "table", t_s = [1.5, 1.55, 1.8, 1.85], value = [0.0, 500.0, 500.0, 0.0] }"#;
    let text = text("turn_spin", tau)
        .replace("value = 0.0 }\nkp = 30.0", "value = 0.15 }\nkp = 30.0")
        + "[road]\nfriction = [{ x_min = -inf, x_max = inf, y_min = -inf, y_max = inf, scale = 0.3 }]\n";
    let m = Manoeuvre::from_toml_str(&text, Path::new("turn_spin.toml")).unwrap();
    for (label, config) in models() {
        let Which::Multibody(c) = config else {
            continue;
        };
        let r = multibody(&v, &m, c);
        let mut on_limit = 0;
        for s in &r.samples {
            let o = &s.observation;
            for (p, w) in [(&v.tires.rear, &o.rear), (&v.tires.front, &o.front)] {
                if w.fz > 0.0 {
                    let e = ellipse(p, w, LOW_GRIP);
                    assert!(e <= 1.0 + 1e-9, "{label} at {}: ellipse norm {e}", s.t_s);
                }
            }
            let e = ellipse(&v.tires.rear, &o.rear, LOW_GRIP);
            if e > 1.0 - 1e-9 && o.rear.fx.abs() > 1.0 && o.rear.fy.abs() > 1.0 {
                on_limit += 1;
            }
        }
        println!(
            "{label}: status {}, {on_limit} rear samples on the ellipse",
            r.status
        );
        assert!(
            r.status == STATUS_OK || r.status == "capsized",
            "{label}: {:?}",
            r.failure
        );
        assert!(on_limit > 0, "{label}: the limit never bound");
    }
}
