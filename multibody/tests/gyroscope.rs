//! The gyroscope check, and the measurement behind choosing multibody
//! (reduced-coordinate) joints over impulse joints for the machine.
//!
//! Rig: a disc (2 kg, spin inertia 0.09 kg m², diametral 0.045 kg m²)
//! spinning at 200 rad/s on an axle pivoted 0.2 m from its centre by a
//! spherical joint on a fixed base, axle horizontal. Started in steady
//! precession, it precesses at Ω = m g d / (I ω) exactly (horizontal axle:
//! the gravity couple m g d equals Ω I ω).

use multibody::engine::Engine;
use rapier3d_f64::math::{Matrix, Vector};
use rapier3d_f64::prelude::{RigidBodyHandle, SphericalJointBuilder};

const MASS: f64 = 2.0;
const SPIN_INERTIA: f64 = 0.09;
const DIAMETRAL_INERTIA: f64 = 0.045;
const SPIN: f64 = 200.0;
const ARM: f64 = 0.2;
const G: f64 = 9.81;
const STEP: f64 = 1e-3;
const DURATION: f64 = 5.0;

fn expected() -> f64 {
    MASS * G * ARM / (SPIN_INERTIA * SPIN)
}

fn inertia() -> Matrix {
    Matrix::from_diagonal(Vector::new(
        SPIN_INERTIA,
        DIAMETRAL_INERTIA,
        DIAMETRAL_INERTIA,
    ))
}

/// Build the rig; returns the engine and the disc.
fn rig(multibody: bool) -> (Engine, RigidBodyHandle) {
    let mut e = Engine::new(Vector::new(0.0, 0.0, -G), 1);
    let base = e.add_fixed(Vector::ZERO);
    let disc = e.add_body(MASS, Vector::new(ARM, 0.0, 0.0), inertia());
    let joint = SphericalJointBuilder::new()
        .local_anchor1(Vector::ZERO)
        .local_anchor2(Vector::new(-ARM, 0.0, 0.0));
    let omega = Vector::new(SPIN, 0.0, expected());
    if multibody {
        e.attach(base, disc, joint).expect("multibody joint");
        e.remove_joint_damping();
        let link = *e.sets.multibody_joints.rigid_body_link(disc).unwrap();
        let mb = e
            .sets
            .multibody_joints
            .get_multibody_mut(link.multibody)
            .unwrap();
        let i = mb.link(link.id).unwrap().assembly_id();
        let mut v = mb.generalized_velocity_mut();
        v[i] = omega.x;
        v[i + 1] = omega.y;
        v[i + 2] = omega.z;
    } else {
        e.attach_impulse(base, disc, joint);
        let rb = &mut e.sets.bodies[disc];
        rb.set_angvel(omega, true);
        rb.set_linvel(omega.cross(Vector::new(ARM, 0.0, 0.0)), true);
    }
    (e, disc)
}

/// Mean precession rate [rad/s] and largest axle tilt [rad] over the run.
fn precess(multibody: bool) -> (f64, f64) {
    let (mut e, disc) = rig(multibody);
    let steps = (DURATION / STEP).round() as usize;
    let (mut azimuth, mut prev) = (0.0, 0.0);
    let mut tilt: f64 = 0.0;
    for _ in 0..steps {
        e.step(STEP);
        let c = e.sets.bodies[disc].position().translation;
        let a = c.y.atan2(c.x);
        let mut d = a - prev;
        if d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        azimuth += d;
        prev = a;
        tilt = tilt.max((c.z / ARM).asin().abs());
    }
    (azimuth / DURATION, tilt)
}

#[test]
fn spinning_wheel_precesses_at_mgd_over_i_omega() {
    let want = expected();
    let (mb, mb_tilt) = precess(true);
    let (imp, imp_tilt) = precess(false);
    let err = (mb / want - 1.0).abs();
    println!(
        "expected {want:.6} rad/s; multibody {mb:.6} ({:.3e} rel, tilt {mb_tilt:.2e} rad); \
         impulse {imp:.6} ({:.3e} rel, tilt {imp_tilt:.2e} rad)",
        err,
        (imp / want - 1.0).abs()
    );
    assert!(err < 5e-3, "multibody precession off by {err:.3e}");
}

/// Free chassis (5 kg box) carrying a wheel (2 kg, 0.09 kg m² spin) on a
/// revolute axle, spinning at 200 rad/s, gravity off, 1 N m couple on the
/// chassis for 2 s: ΔL = τ t. Relative to |L|, per joint kind.
fn free_chassis(multibody: bool) -> (f64, f64) {
    use rapier3d_f64::prelude::RevoluteJointBuilder;
    let mut e = Engine::new(Vector::ZERO, 1);
    let chassis = e.add_body(
        5.0,
        Vector::ZERO,
        Matrix::from_diagonal(Vector::new(0.2, 0.3, 0.4)),
    );
    let wheel = e.add_body(MASS, Vector::new(0.0, 0.3, 0.0), inertia());
    let joint = RevoluteJointBuilder::new(Vector::X)
        .local_anchor1(Vector::new(0.0, 0.3, 0.0))
        .local_anchor2(Vector::ZERO);
    if multibody {
        e.attach(chassis, wheel, joint).unwrap();
        e.remove_joint_damping();
        let link = *e.sets.multibody_joints.rigid_body_link(wheel).unwrap();
        let mb = e
            .sets
            .multibody_joints
            .get_multibody_mut(link.multibody)
            .unwrap();
        let i = mb.link(link.id).unwrap().assembly_id();
        mb.generalized_velocity_mut()[i] = SPIN;
    } else {
        e.attach_impulse(chassis, wheel, joint);
        e.sets.bodies[wheel].set_angvel(Vector::new(SPIN, 0.0, 0.0), true);
    }
    let torque = Vector::new(0.3, 1.0, -0.5).normalize();
    let momentum = |e: &Engine| {
        let mut l = Vector::ZERO;
        let (mut m, mut c) = (0.0, Vector::ZERO);
        for h in [chassis, wheel] {
            let rb = &e.sets.bodies[h];
            m += rb.mass();
            c += rb.center_of_mass() * rb.mass();
        }
        c /= m;
        for h in [chassis, wheel] {
            let rb = &e.sets.bodies[h];
            let r = Matrix::from_quat(rb.position().rotation);
            let local = rb
                .mass_properties()
                .local_mprops
                .reconstruct_inertia_matrix();
            l += r * local * r.transpose() * rb.angvel()
                + (rb.center_of_mass() - c).cross(rb.linvel() * rb.mass());
        }
        l
    };
    // One step with no torque so that every body's velocity is settled.
    e.step(STEP);
    let l0 = momentum(&e);
    let steps = (2.0 / STEP).round() as usize;
    for _ in 0..steps {
        e.sets.bodies[chassis].reset_torques(false);
        e.sets.bodies[chassis].add_torque(torque, true);
        e.step(STEP);
    }
    let l1 = momentum(&e);
    let err = (l1 - l0 - torque * (steps as f64 * STEP)).length() / l0.length();
    let spin = e.sets.bodies[wheel].angvel() - e.sets.bodies[chassis].angvel();
    (err, spin.length() / SPIN)
}

#[test]
fn joint_kind_measurement() {
    let (mb_err, mb_spin) = free_chassis(true);
    let (imp_err, imp_spin) = free_chassis(false);
    println!(
        "free chassis + wheel, 1 N m for 2 s: multibody |ΔL−τt|/|L| = {mb_err:.3e} (relative spin kept {mb_spin:.6}); \
         impulse {imp_err:.3e} (spin kept {imp_spin:.6})"
    );
    // The choice: reduced coordinates keep the momentum far better.
    assert!(mb_err * 10.0 < imp_err, "{mb_err:.3e} vs {imp_err:.3e}");
}
