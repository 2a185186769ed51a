//! The work budget (issue 24, item 1): a running start whose tires are too
//! stiff for the step, or wheels too light, is refused by name with the
//! bound it implies; a run whose engine steps pass the budget ends with the
//! status `over_budget` instead of running for minutes.

mod common;

use multibody::config::DEFAULT_MAX_SUBSTEPS_PER_STEP as MAX_SUBSTEPS_PER_STEP;
use multibody::{BuildError, Config, Failure, Inputs, Machine};

/// Speed of the straight start [m/s].
const SPEED: f64 = 15.0;

/// The equivalent machine at the straight start, or its refusal.
fn start(v: &vehicle::Vehicle, config: &Config) -> Result<Machine, BuildError> {
    let mut m = Machine::new(v, config)?;
    m.set_straight_running(SPEED);
    m.check_step_cost()?;
    Ok(m)
}

/// The bound on the rear spin inertia by hand: the steady-slip damper
/// c = K/V on the mass I/R² is stable for h ≤ I V / (K R²) (explicit Euler,
/// `chatter::STIFFNESS_STEP_SAFETY` = 1), with the paper law's small-slip
/// stiffness K = Bx Cx Dx (the load ratio cancels), so `budget` substeps of
/// `dt` need I ≥ dt K R² / (budget V).
fn hand_bound(v: &vehicle::Vehicle, dt: f64) -> f64 {
    let t = &v.tires.rear;
    let k = t.bx * t.cx * t.dx;
    let r = v.geometry.rear_radius;
    dt * k * r * r / (MAX_SUBSTEPS_PER_STEP * SPEED)
}

/// Reference: the stable-step bound by hand ([`hand_bound`]). Bug caught:
/// the rear spin inertia 1e-4 kg m² running a 5 s turn for minutes,
/// or refused without the field and the bound; a bound that does not
/// separate the accepted from the refused.
#[test]
fn a_wheel_too_light_for_the_step_is_refused_with_its_bound() {
    let config = Config::equivalent();
    let mut v = common::vehicle();
    let bound = hand_bound(&v, config.dt_s);
    v.wheels.rear.spin_inertia = 1e-4;
    let e = start(&v, &config).err().expect("refused");
    let msg = e.to_string();
    assert!(msg.contains("wheels.rear.spin_inertia"), "{msg}");
    assert!(msg.contains("0.0001"), "{msg}");
    let printed: f64 = msg
        .split("spin_inertia ≥ ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no bound in {msg}"));
    assert!(
        (printed / bound - 1.0).abs() < 1e-3,
        "{printed} vs {bound} by hand"
    );
    v.wheels.rear.spin_inertia = bound * 1.02;
    assert!(start(&v, &config).is_ok(), "just above the bound");
    v.wheels.rear.spin_inertia = bound * 0.98;
    assert!(start(&v, &config).is_err(), "just below the bound");
}

/// Reference: the budget's own definition (engine steps ≤ budget × nominal
/// steps). Bug caught: a run whose step cost grows as it slows (c = K/V)
/// taking ever more substeps with no end but the manoeuvre's.
#[test]
fn a_run_past_its_work_budget_ends_over_budget() {
    // The default tires at 30× their slip stiffness need about 5.3
    // substeps per 1 ms at 15 m/s and three times that at 5 m/s.
    let config = Config {
        max_substeps_per_step: 8.0,
        ..Config::equivalent()
    };
    let mut v = common::vehicle();
    for t in [&mut v.tires.rear, &mut v.tires.front] {
        t.bx *= 30.0;
    }
    let mut m = start(&v, &config).expect("the start is within the budget");
    let brake = Inputs {
        tau_rear: -250.0,
        tau_front: -250.0,
        tau_steer: 0.0,
    };
    let mut failure = None;
    for _ in 0..4000 {
        if let Err(f) = m.advance(&brake, 1e-3) {
            failure = Some(f);
            break;
        }
    }
    match failure {
        Some(Failure::OverBudget {
            substeps, budget, ..
        }) => {
            assert!(substeps > budget);
            let w = m.work();
            assert!(
                w.substeps as f64 <= 8.0 * w.steps as f64,
                "rolled back: {w:?}"
            );
            assert!(m.observe().common.speed < SPEED, "it slowed first");
        }
        other => panic!("expected over_budget, got {other:?}"),
    }
}

/// The number after `before` in `msg`, up to the next space.
fn number_after(msg: &str, before: &str) -> f64 {
    msg.split(before)
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no number after {before:?} in {msg}"))
}

/// Reference: explicit Euler on the steady-slip damper c = K/|vx| over the
/// rear wheel's spin mass m = I/R² (the benchmark's lightest, 0.12 / 0.3²
/// kg) is stable for h < 2 m |vx| / K and free of overshoot for h ≤
/// m |vx| / K (`chatter::STIFFNESS_STEP_SAFETY` = 1), so `budget` substeps
/// of `dt` take K ≤ budget m |vx| / dt and K needs dt ≤ budget m |vx| / K,
/// by hand from the file's inertia and radius, not the tire law. Bug
/// caught (issue 23, item 3): the benchmark at K = 1e8 settling for minutes
/// or chattering instead of a refusal that names the stiffness the step
/// takes and the step the stiffness needs; printed limits that do not
/// separate the accepted starts from the refused ones.
#[test]
fn a_stiffness_past_the_step_is_refused_with_the_stiffness_and_step_it_can_take() {
    const K: f64 = 1e8;
    const AT: f64 = 5.0;
    let config = Config::equivalent();
    let start = |v: &vehicle::Vehicle, c: &Config| {
        let mut m = Machine::new(v, c)?;
        m.set_straight_running(AT);
        m.check_step_cost()
    };
    let v = common::benchmark(K);
    let msg = start(&v, &config).expect_err("refused").to_string();
    assert!(msg.contains("wheels.rear.spin_inertia"), "{msg}");
    let k_max = number_after(&msg, "slip stiffness of at most ");
    let dt_max = number_after(&msg, "needs dt_s ≤ ");
    let spin_mass = v.wheels.rear.spin_inertia / v.geometry.rear_radius.powi(2);
    let hand_k = MAX_SUBSTEPS_PER_STEP * spin_mass * AT / config.dt_s;
    let hand_dt = MAX_SUBSTEPS_PER_STEP * spin_mass * AT / K;
    assert!(
        (k_max / hand_k - 1.0).abs() < 1e-3,
        "{k_max} vs {hand_k} by hand"
    );
    // The machine's stiffness is the law's central difference over ±1e-6
    // slip (`chatter::STIFFNESS_PROBE_SLIP`); at B = 1e5 that chord of
    // D sin(C atan(B λ)) lies 0.3 % below B C D, the small-slip stiffness.
    assert!(
        (dt_max / hand_dt - 1.0).abs() < 1e-2,
        "{dt_max} vs {hand_dt} by hand"
    );
    // The limits separate: a stiffness below the printed one starts, above
    // it is refused; likewise the step at K = 1e8.
    assert!(
        start(&common::benchmark(0.95 * k_max), &config).is_ok(),
        "below K max"
    );
    assert!(
        start(&common::benchmark(1.05 * k_max), &config).is_err(),
        "above K max"
    );
    let at_dt = |dt_s: f64| Config {
        dt_s,
        ..Config::equivalent()
    };
    assert!(start(&v, &at_dt(0.95 * dt_max)).is_ok(), "below dt max");
    assert!(start(&v, &at_dt(1.05 * dt_max)).is_err(), "above dt max");
}
