//! The engine flywheel's gyroscopic moment in the symbolic model, and the
//! roll it adds to a steady turn (issue 8, item 4).
//!
//! The flywheel spins at n θ̇r relative to the rear frame (geared n:1 to the
//! rear wheel), its spin momentum J n θ̇r along the frame's lateral axis.
//! A frame turning at Ω about an axis normal to that one needs the moment
//! J n θ̇r Ω; in the roll equation, with ψ̇ the yaw rate and φ the roll, the
//! Lagrangian term changes by J n θ̇r ψ̇ cos φ, and in the yaw equation by
//! −J n θ̇r φ̇ cos φ (from T_fly = ½ J [(ψ̇ sin φ + n θ̇r)² − (ψ̇ sin φ)²]).

mod common;

use symbolic::coords::{N_DOF, PHI, PSI, THETA_R, X};
use symbolic::dynamics::evaluate;
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};

const TURN: TrimTarget = TrimTarget {
    speed: 15.0,
    yaw_rate: 0.075,
    front_split: 0.0,
};

fn without_flywheel() -> vehicle::Vehicle {
    let mut v = common::vehicle();
    v.flywheels.rear.inertia = 0.0;
    v
}

/// Reference: J n θ̇r ψ̇ cos φ (roll) and −J n θ̇r φ̇ cos φ (yaw), the
/// gyroscopic terms of a spin momentum J n θ̇r on a turning frame, from the
/// file's J and n; compared with the change of the model's Lagrangian terms
/// with the flywheel on and off, gravity and tires off, to 1e-9.
/// Catches: the flywheel dropped, geared n² instead of n (a factor 3), the
/// wrong sign of its spin or its axis, the moment on the wrong equation.
#[test]
fn flywheel_adds_j_n_omega_big_omega_to_the_roll_and_yaw_equations() {
    let opts = Options {
        tires: false,
        gravity: false,
        aero: false,
        damper: false,
        ..Options::default()
    };
    let v = common::vehicle();
    let on = Model::new(&v, opts);
    let off = Model::new(&without_flywheel(), opts);
    let (j, n) = (v.flywheels.rear.inertia, v.flywheels.rear.ratio);
    assert!(j > 0.0 && n != 0.0, "the file must carry a flywheel");
    for (phi, yaw_rate, roll_rate) in [(0.0, 0.4, 0.0), (0.3, -0.25, 0.5), (-0.2, 0.1, -0.3)] {
        let mut q = [0.0; N_DOF];
        q[PHI] = phi;
        let mut qd = [0.0; N_DOF];
        qd[X] = 15.0;
        qd[THETA_R] = -15.0 / v.geometry.rear_radius;
        qd[PSI] = yaw_rate;
        qd[PHI] = roll_rate;
        let d = |k: usize| evaluate(&on, &q, &qd).lagrange[k] - evaluate(&off, &q, &qd).lagrange[k];
        let spin = j * n * qd[THETA_R];
        let roll_want = spin * yaw_rate * phi.cos();
        let yaw_want = -spin * roll_rate * phi.cos();
        let scale = (spin * 0.5).abs();
        let (er, ey) = ((d(PHI) - roll_want).abs(), (d(PSI) - yaw_want).abs());
        println!(
            "φ {phi}, ψ̇ {yaw_rate}, φ̇ {roll_rate}: roll term {:.6} vs {roll_want:.6}, yaw {:.6} vs {yaw_want:.6}",
            d(PHI),
            d(PSI)
        );
        assert!(er < 1e-9 * scale, "roll term off by {er:.3e}");
        assert!(ey < 1e-9 * scale, "yaw term off by {ey:.3e}");
    }
}

/// Roll of the moment balance about the ground line (as in `trim.rs`),
/// M g hG sin φ = M ay hG cos φ − ΣMx − ψ̇ Hs cos φ, with the trim's own
/// ay, Mx and spin rates and Hs the spin momenta (flywheel J n θ̇r).
fn balance_roll(m: &Model, t: &symbolic::trim::Trim) -> f64 {
    let v = m.vehicle();
    let (mass, hg, g) = (v.total_mass(), v.mass_centre_height(), v.gravity);
    let ay = TURN.yaw_rate * t.state.qd[X];
    let hs = (v.wheels.rear.spin_inertia + v.flywheels.rear.inertia * v.flywheels.rear.ratio)
        * t.rear.spin_rate
        + (v.wheels.front.spin_inertia + v.flywheels.front.inertia * v.flywheels.front.ratio)
            * t.front.spin_rate;
    let mx = t.rear.mx + t.front.mx;
    let mut phi: f64 = (ay / g).atan();
    for _ in 0..60 {
        let rhs = mass * ay * hg * phi.cos() - mx - TURN.yaw_rate * hs * phi.cos();
        phi = (rhs / (mass * g * hg)).asin();
    }
    phi
}

/// Reference: the roll the ground-line moment balance gives with the
/// flywheel's momentum J n θ̇r in Hs, minus the same without it, each with
/// its own trim's ay, Mx and spins (so the balance's common
/// approximations cancel); compared with the trims' roll difference to
/// 5 % of that shift (≈ 0.02°: the tolerance is ≈ 0.001°, far below the
/// 0.05° of `trim.rs`).
/// Catches: the flywheel ignored by the trim, geared n² or of the wrong
/// sign (the shift then has the wrong size or direction).
#[test]
fn flywheel_shifts_the_trim_roll_by_the_moment_balance() {
    let on = Model::new(&common::vehicle(), Options::default());
    let off = Model::new(&without_flywheel(), Options::default());
    let (t_on, t_off) = (solve(&on, &TURN).unwrap(), solve(&off, &TURN).unwrap());
    let shift = t_on.roll - t_off.roll;
    let want = balance_roll(&on, &t_on) - balance_roll(&off, &t_off);
    let err = (shift / want - 1.0).abs();
    println!(
        "flywheel roll shift: trim {:.5}°, balance {:.5}°, relative error {err:.2e}",
        shift.to_degrees(),
        want.to_degrees()
    );
    assert!(want > 0.0, "the flywheel must add lean in the turn");
    assert!(err < 0.05, "roll shift off by {err:.3e}");
}
