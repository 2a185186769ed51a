//! Kinetic energy T (eqs. 32–43) and potential energy V, written once.
//!
//! T = Tr + Tf + Tω (32), Ti = ½ Mi |vi|² + ½ ωiᵀ Ii ωi (33) with the full
//! inertia tensors of the vehicle file (the paper's Crxz of (36) and diagonal
//! If of (40) are special cases), and Tω (42) the extra energy of the wheels
//! and flywheels spinning relative to their frames: the frames' inertias
//! already hold the wheels as rigid parts, so a wheel adds
//! ½ i [(ωy + θ̇)² − ωy²] with ωy the frame's rate about the axle (43), a
//! flywheel geared at ratio n adds ½ i_fly [(ωy + n θ̇)² − ωy²].

use vehicle::Scalar;

use crate::Model;
use crate::kinematics::{Pose, Rates};
use crate::vec3::{dot, quad};

/// Kinetic energy T [J] of the rates (a quadratic form in q̇).
pub fn kinetic<S: Scalar>(m: &Model, r: &Rates<S>) -> S {
    let v = &m.vehicle;
    let half = S::from(0.5);
    let rear = (dot(r.v_gr, r.v_gr) * v.rear_frame.mass + quad(&v.rear_frame.inertia.matrix(), r.omega_r_body)) * half;
    let front = (dot(r.v_gf, r.v_gf) * v.front_frame.mass + quad(&v.front_frame.inertia.matrix(), r.omega_f_body)) * half;
    let spin = |inertia: f64, ratio: f64, wy: S, spin: S| -> S {
        let rel = spin * ratio;
        (wy * rel * 2.0 + rel * rel) * half * inertia
    };
    let wr = r.omega_r_body[1];
    let wf = r.omega_f_body[1];
    let spins = spin(v.wheels.rear.spin_inertia, 1.0, wr, r.spin_r)
        + spin(v.wheels.front.spin_inertia, 1.0, wf, r.spin_f)
        + spin(v.flywheels.rear.inertia, v.flywheels.rear.ratio, wr, r.spin_r)
        + spin(v.flywheels.front.inertia, v.flywheels.front.ratio, wf, r.spin_f);
    rear + front + spins
}

/// Potential energy V [J]: gravity on Gr and Gf, zero with A on the ground
/// (z down, so the height is −z).
pub fn potential<S: Scalar>(m: &Model, p: &Pose<S>) -> S {
    if !m.options.gravity {
        return S::zero();
    }
    let v = &m.vehicle;
    -(p.gr[2] * v.rear_frame.mass + p.gf[2] * v.front_frame.mass) * v.gravity
}
