//! Conservation checks on the free machine (tires off): angular momentum
//! under a constant external torque, and energy in free fall with the
//! joints moving.
//!
//! rapier's multibody integrator is first order (semi-implicit Euler in
//! reduced coordinates): both errors shrink in proportion to the step.

mod common;

use multibody::{Config, Inputs, Suspension};

/// Step of the momentum check [s]: an eighth of the default (rapier's
/// first-order integrator meets 1e-4 there; at 1 ms it is ≈ 8e-4).
const MOMENTUM_STEP_S: f64 = 0.125e-3;
/// Initial steering rate of the momentum check [rad/s].
const STEER_RATE: f64 = 0.3;
/// Suspension displacement from the spring rest of the energy check [m].
const OSCILLATION_M: f64 = 0.01;

/// The free machine, gravity off, under a constant external couple τ on the
/// main frame: dL/dt = τ about the mass centre, so L(t) − L(0) = τ t. The
/// wheels spin (rolling speed 15 m/s, |L| ≈ 94 N m s) and the steering swings
/// while the couple tumbles the machine. Suspension locked: free, both
/// suspensions rest on their top-out stops (preload), an inelastic contact.
#[test]
fn angular_momentum_changes_by_torque_times_time() {
    let torque = [2.0, -1.5, 1.0];
    let duration = 2.0;
    let run = |dt: f64| {
        let config = Config {
            dt_s: dt,
            suspension: Suspension::Locked,
            ..Config::free_flight()
        };
        let mut m = common::machine(&config);
        m.set_straight_running(15.0);
        m.set_steer_rate(STEER_RATE);
        m.set_external_torque(torque);
        let l0 = m.angular_momentum();
        m.advance(&Inputs::default(), duration)
            .expect("free flight");
        let l1 = m.angular_momentum();
        let expected = torque.map(|x| x * duration);
        let change = [l1[0] - l0[0], l1[1] - l0[1], l1[2] - l0[2]];
        (
            common::dist(change, expected) / common::norm(l0),
            common::norm(l0),
        )
    };
    let (coarse, l0) = run(multibody::config::DEFAULT_STEP_S);
    let (fine, _) = run(MOMENTUM_STEP_S);
    println!(
        "|L0| = {l0:.3} N m s; |ΔL − τt| / |L0| = {coarse:.3e} at 1 ms, {fine:.3e} at 0.125 ms"
    );
    assert!(fine < 1e-4, "relative error {fine:.3e}");
    // First order: the error scales with the step.
    let ratio = multibody::config::DEFAULT_STEP_S / MOMENTUM_STEP_S;
    assert!(
        (coarse / fine - ratio).abs() < 0.15 * ratio,
        "order {}",
        coarse / fine
    );
}

/// Free fall with gravity on, tires, drag and dampers off: wheels spinning
/// (15 m/s), steering swinging, both suspensions oscillating. In uniform
/// gravity the motion about the mass centre is that of a free machine, so
/// the energy about the mass centre (kinetic relative to it plus springs)
/// is conserved, and the mass centre falls on the exact parabola. The spring
/// rest positions are moved to mid-travel (negative preload) so that the
/// oscillation stays clear of the travel stops, which are inelastic.
#[test]
fn free_fall_conserves_energy_with_joints_moving() {
    let mut v = common::vehicle();
    let s = v.multibody.as_mut().expect("multibody");
    s.fork.preload = -s.fork.stiffness * s.fork.travel / 2.0;
    s.swingarm.preload = -s.swingarm.stiffness * s.swingarm.travel / 2.0;
    let config = Config {
        gravity: true,
        ..Config::free_flight()
    };
    let mut m = multibody::Machine::new(&v, &config).expect("machine");
    m.set_straight_running(15.0);
    m.set_steer_rate(1.0);
    m.displace(0.0, 0.06 + OSCILLATION_M, 0.06 - OSCILLATION_M);
    let e0 = m.energy();
    let z0 = m.observe().height;
    let mut worst: f64 = 0.0;
    for _ in 0..500 {
        m.advance(&Inputs::default(), 0.01).expect("free fall");
        worst = worst.max((m.energy().internal() - e0.internal()).abs());
    }
    let rel = worst / e0.internal();
    let o = m.observe();
    // The mass centre falls on the parabola (semi-implicit Euler adds ½ g h t).
    let t = m.time();
    let g = v.gravity;
    let fall = 0.5 * g * t * t + 0.5 * g * config.dt_s * t;
    let fall_err = (z0 - o.height - fall).abs();
    println!(
        "internal energy {:.3} J: max drift {:.3e} J = {rel:.3e} relative over 5 s; \
         fell {:.4} m, parabola {fall:.4} m",
        e0.internal(),
        worst,
        z0 - o.height
    );
    assert!(rel < 1e-4, "relative energy drift {rel:.3e}");
    assert!(fall_err < 0.05, "fall {fall_err}");
    // The suspensions oscillated inside their travel.
    assert!(o.fork_travel > 0.0 && o.fork_travel < 0.12);
}
