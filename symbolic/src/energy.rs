//! Kinetic energy T (eqs. 32–43) and potential energy V, written once.
//!
//! T = Tr + Tf + Tω (32), Ti = ½ Mi |vi|² + ½ ωiᵀ Ii ωi (33) with the full
//! inertia tensors of the vehicle file (the paper's Crxz of (36) and diagonal
//! If of (40) are special cases), and Tω (42) the extra energy of the wheels
//! and flywheels spinning relative to their frames: the frames' inertias
//! already hold the wheels as rigid parts, so a wheel adds
//! ½ i [(ωy + θ̇)² − ωy²] with ωy the frame's rate about the axle (43), a
//! flywheel geared at ratio n adds ½ i_fly [(ωy + n θ̇)² − ωy²].

use nalgebra::{Matrix3, Vector3};
use vehicle::Scalar;

use crate::Model;
use crate::kinematics::{Pose, Rates};

/// Bilinear form aᵀ I b of a constant symmetric matrix `i` (rows).
fn bilinear<S: Scalar>(i: &[[f64; 3]; 3], a: Vector3<S>, b: Vector3<S>) -> S {
    a.dot(&(Matrix3::from_fn(|r, c| S::from(i[r][c])) * b))
}

/// Kinetic energy T [J] of the rates: T = ½ B(r, r).
pub fn kinetic<S: Scalar>(m: &Model, r: &Rates<S>) -> S {
    kinetic_form(m, r, r) * S::from(0.5)
}

/// The symmetric bilinear form B of T (T(q̇) = ½ B(q̇, q̇)), evaluated on two
/// rate sets. Written once, it gives T, the momenta pi = B(q̇, ei) and the
/// mass matrix Mij = B(ei, ej), all mirror-exact in floating point.
pub fn kinetic_form<S: Scalar>(m: &Model, a: &Rates<S>, b: &Rates<S>) -> S {
    let v = &m.vehicle;
    let rear = a.v_gr.dot(&b.v_gr) * v.rear_frame.mass
        + bilinear(
            &v.rear_frame.inertia.matrix(),
            a.omega_r_body,
            b.omega_r_body,
        );
    let front = a.v_gf.dot(&b.v_gf) * v.front_frame.mass
        + bilinear(
            &v.front_frame.inertia.matrix(),
            a.omega_f_body,
            b.omega_f_body,
        );
    // ½ i [(ωy + n θ̇)² − ωy²] = ½ i (2 n ωy θ̇ + n² θ̇²), polarized.
    let spin = |inertia: f64, n: f64, wa: S, ta: S, wb: S, tb: S| -> S {
        ((wa * tb + wb * ta) * n + ta * tb * (n * n)) * inertia
    };
    let (wra, wrb) = (a.omega_r_body[1], b.omega_r_body[1]);
    let (wfa, wfb) = (a.omega_f_body[1], b.omega_f_body[1]);
    let spins = spin(
        v.wheels.rear.spin_inertia,
        1.0,
        wra,
        a.spin_r,
        wrb,
        b.spin_r,
    ) + spin(
        v.wheels.front.spin_inertia,
        1.0,
        wfa,
        a.spin_f,
        wfb,
        b.spin_f,
    ) + spin(
        v.flywheels.rear.inertia,
        v.flywheels.rear.ratio,
        wra,
        a.spin_r,
        wrb,
        b.spin_r,
    ) + spin(
        v.flywheels.front.inertia,
        v.flywheels.front.ratio,
        wfa,
        a.spin_f,
        wfb,
        b.spin_f,
    );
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
