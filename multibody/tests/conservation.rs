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

/// |ΔL − τt| [N m s] and |L0| [N m s] of the momentum check above at step
/// `dt` [s], rolling at `speed` [m/s], with the locked parts welded
/// (`Config::weld_locked_parts`, 5 links: swingarm and sliders merged into
/// their frames) or without.
fn momentum_error(welded: bool, speed: f64, dt: f64) -> (f64, f64) {
    let torque = [2.0, -1.5, 1.0];
    let duration = 2.0;
    let config = Config {
        dt_s: dt,
        suspension: Suspension::Locked,
        weld_locked_parts: welded,
        ..Config::free_flight()
    };
    let mut m = common::machine(&config);
    m.set_straight_running(speed);
    m.set_steer_rate(STEER_RATE);
    m.set_external_torque(torque);
    let l0 = m.angular_momentum();
    m.advance(&Inputs::default(), duration)
        .expect("free flight");
    let l1 = m.angular_momentum();
    let expected = torque.map(|x| x * duration);
    let change = [l1[0] - l0[0], l1[1] - l0[1], l1[2] - l0[2]];
    (common::dist(change, expected), common::norm(l0))
}

/// The weld's momentum cost is the wheels' spin, as `tests/composite_momentum.rs`
/// measures on a bare body: rapier linearizes a spinning child's J̇ term
/// with the child's angular velocity crossed with the axle's offset from
/// its parent's mass centre, and the weld moves that centre away from the
/// axles (rear 0.275 → 0.618 m, front 0.150 → 0.498 m normal to the spin
/// axis). Reference: the same check with the wheels still (the weld changes
/// no physics, so the two machines must agree) and the first order of
/// rapier's step. Bug caught: a weld whose merged inertia or wheel anchors
/// are wrong (an error at rest, or one that does not fall with dt); a bound
/// that silently grows (measured: 1.49e-3 of |L0| at 1 ms, 7.8e-4 at 0.5 ms,
/// 3.3× the 7 links' 4.5e-4 and 2.3e-4; with rapier's term patched both
/// machines give 1.4e-5, docs/multibody-performance.md).
#[test]
fn the_welds_extra_momentum_error_is_the_wheels_spin() {
    let half = multibody::config::DEFAULT_STEP_S / 2.0;
    let (still_welded, _) = momentum_error(true, 0.0, multibody::config::DEFAULT_STEP_S);
    let (still_links, _) = momentum_error(false, 0.0, multibody::config::DEFAULT_STEP_S);
    let (coarse, l0) = momentum_error(true, 15.0, multibody::config::DEFAULT_STEP_S);
    let (fine, _) = momentum_error(true, 15.0, half);
    let (links, _) = momentum_error(false, 15.0, multibody::config::DEFAULT_STEP_S);
    println!(
        "wheels still: |ΔL − τt| welded {still_welded:.4e}, 7 links {still_links:.4e} N m s; \
         15 m/s (|L0| {l0:.2} N m s): welded {:.3e} at 1 ms, {:.3e} at 0.5 ms, 7 links {:.3e} at 1 ms (of |L0|)",
        coarse / l0,
        fine / l0,
        links / l0
    );
    assert!(
        (still_welded / still_links - 1.0).abs() < 0.1,
        "{still_welded:e} vs {still_links:e}"
    );
    assert!((coarse / fine - 2.0).abs() < 0.2, "order {}", coarse / fine);
    assert!(
        coarse / l0 < 1.6e-3,
        "welded {:.3e} of |L0| at 1 ms",
        coarse / l0
    );
    assert!(
        coarse > 2.0 * links,
        "the spin's share did not grow with the offsets"
    );
}
