//! Exact kinematics in q: body poses, mass-centre and contact velocities.
//!
//! Frames (docs/sources.md, paper notes): R1 = Rz(ψ), R2 = R1·Rx(φ), R3 = R2·Ry(ε),
//! R4 = R3·Rz(δ); x forward, y right, z down. Every vector here is given by
//! its components in the yawing frame Σ1 (so ψ enters only through the
//! velocity of A), points relative to A = (X, Y, 0). Velocities are inertial
//! time derivatives, written with the rigid-body rule v_Q = v_O + ω ∧ (Q − O)
//! exactly as the paper writes (34) and (38); a test checks them against the
//! derivatives of the positions.
//!
//! The wheels are thin discs (the paper's model) or tori ([`crate::torus`]):
//! the rear contact P is the tire's lowest point, b behind A; the front
//! contact S is the lowest point of the front tire, which for δ ≠ 0 is not
//! exactly l ahead of A nor, without the pitch constraint, exactly on the
//! ground (no pitch freedom, as in the paper). With `FrontContact::Exact` the
//! pitch μ(φ, δ) of [`crate::pitch`] holds S on the road and adds μ̇ about
//! the rear axle to the rear frame's angular velocity.

use nalgebra::Vector3;
use vehicle::Scalar;

use crate::Model;
use crate::coords::{DELTA, N_DOF, PHI, PSI, THETA_F, THETA_R, X, Y};
use crate::model::FrontContact;
use crate::{pitch, torus};

pub use crate::types::{Pose, Rates, TireFrame};

pub use crate::torus::down;

/// Geometry of configuration q; only ψ, φ, δ enter (X, Y and the wheel
/// spins are cyclic by construction). Torus tires and the pitch constraint
/// per the options ([`crate::torus`], [`crate::pitch`]).
pub fn pose<S: Scalar>(m: &Model, q: &[S; N_DOF]) -> Pose<S> {
    pose_from(m, q, pitch_start(m, q).map(S::from))
}

/// The f64 Newton's pitch μ0 at the real parts of q [rad]
/// ([`pitch::start`]) with the pitch constraint, `None` without.
pub fn pitch_start<S: Scalar>(m: &Model, q: &[S; N_DOF]) -> Option<f64> {
    match m.options.front_contact {
        FrontContact::Free => None,
        FrontContact::Exact => Some(pitch::start(m, q[PHI].re(), q[DELTA].re())),
    }
}

/// [`pose`] with the converged f64 pitch `mu0` given (in the scalar):
/// `Some` holds the front contact on the road by [`pitch::refine`] from it,
/// `None` is the no-pitch machine. The seam the generator records the
/// toroidal model through, `mu0` an input ([`crate::codegen`]).
pub fn pose_from<S: Scalar>(m: &Model, q: &[S; N_DOF], mu0: Option<S>) -> Pose<S> {
    let g = &m.vehicle.geometry;
    let (sp, cp_) = q[PSI].sin_cos();
    let pitch = mu0.map(|mu0| pitch::refine(m, q[PHI], q[DELTA], mu0));
    let pl = torus::placement(m, q[PHI], q[DELTA], pitch.map(|p| p.mu));
    let (r2, r3, r4, t) = (pl.r2, pl.r3, pl.r4, pl.t);
    let gr = t + r2 * Vector3::new(0.0, 0.0, -g.h).map(S::from);
    let h = pl.h;
    let gf = h
        + (r3 * Vector3::new(0.0, 0.0, -g.f).map(S::from)
            + r4 * Vector3::new(g.e, 0.0, 0.0).map(S::from));
    // P = O + ρr ẑ: b behind A on the road, whatever φ and μ.
    let (rho_r, _) = m.crown_radii();
    let p = pl.o_r + down() * S::from(rho_r);
    let ar = &m.vehicle.aero;
    let cp =
        t + r2 * Vector3::new(-g.b + ar.cp_ahead_of_rear_contact, 0.0, -ar.cp_height).map(S::from);
    let (sphi, cphi) = q[PHI].sin_cos();
    let z = S::zero();
    let (mu, mu_phi, mu_delta) = pitch.map_or((z, z, z), |p| (p.mu, p.mu_phi, p.mu_delta));
    Pose {
        cos_psi: cp_,
        sin_psi: sp,
        r2,
        r3,
        r4,
        gr,
        h,
        gf,
        cr: pl.cr,
        cf: pl.cf,
        p,
        s: pl.s,
        cp,
        n_f: pl.n_f,
        u_f: pl.u_f,
        w_f: pl.w_f,
        o_r: pl.o_r,
        pitch_axis: Vector3::new(z, cphi, sphi),
        mu,
        mu_phi,
        mu_delta,
    }
}

/// Rates of the pose at generalized velocities q̇.
pub fn rates<S: Scalar>(m: &Model, pose: &Pose<S>, qd: &[S; N_DOF]) -> Rates<S> {
    let (c, s) = (pose.cos_psi, pose.sin_psi);
    let z = S::zero();
    let v_a = Vector3::new(c * qd[X] + s * qd[Y], -s * qd[X] + c * qd[Y], z);
    let omega_yaw = Vector3::new(z, z, qd[PSI]);
    // Roll about the O line, pitch μ̇ = μφ φ̇ + μδ δ̇ about the rear axle.
    let mu_dot = pose.mu_phi * qd[PHI] + pose.mu_delta * qd[DELTA];
    let omega_r = Vector3::new(qd[PHI], z, qd[PSI]) + pose.pitch_axis * mu_dot;
    let omega_f = omega_r + pose.r3.column(2).into_owned() * qd[DELTA];
    let omega_r_body = pose.r2.tr_mul(&omega_r);
    let omega_f_body = pose.r4.tr_mul(&omega_f);
    // Velocity of the rear-frame point at A: Cr moves with the rolled frame
    // (v_A + ω_roll ∧ Cr − φ̇ X1 ∧ O), the rear frame turns about Cr at ωr.
    let x1 = Vector3::new(1.0, 0.0, 0.0).map(S::from);
    let v_o = (v_a - x1.cross(&pose.o_r) * qd[PHI]) - pose.pitch_axis.cross(&pose.cr) * mu_dot;
    let v_gr = v_o + omega_r.cross(&pose.gr);
    let v_h = v_o + omega_r.cross(&pose.h);
    let v_gf = v_h + omega_f.cross(&(pose.gf - pose.h));
    let v_cr = v_o + omega_r.cross(&pose.cr);
    let v_cf = v_h + omega_f.cross(&(pose.cf - pose.h));
    let omega_wr = omega_r + pose.r2.column(1).into_owned() * qd[THETA_R];
    let omega_wf = omega_f + pose.n_f * qd[THETA_F];
    let v_p_material = v_cr + omega_wr.cross(&(pose.p - pose.cr));
    let v_s_material = v_cf + omega_wf.cross(&(pose.s - pose.cf));
    let v_p = v_a + omega_yaw.cross(&pose.p);
    // S = Cf + (Rf − ρf) u + ρf ẑ, u = w/|w|, w = ẑ − (ẑ·n) n, ṅ = ωf ∧ n.
    let zh = down::<S>();
    let n = pose.n_f;
    let n_dot = omega_f.cross(&n);
    let w_dot = n * -zh.dot(&n_dot) - n_dot * zh.dot(&n);
    let u_dot = (w_dot - pose.u_f * pose.u_f.dot(&w_dot)) * pose.w_f.recip();
    let (_, rho_f) = m.crown_radii();
    let v_s = v_cf + u_dot * S::from(m.vehicle.geometry.front_radius - rho_f);
    let v_cp = v_o + omega_r.cross(&pose.cp);
    Rates {
        v_a,
        omega_r,
        omega_f,
        omega_r_body,
        omega_f_body,
        v_gr,
        v_gf,
        spin_r: qd[THETA_R],
        spin_f: qd[THETA_F],
        omega_wr,
        omega_wf,
        v_p_material,
        v_s_material,
        v_p,
        v_s,
        v_cp,
        steer_rate: qd[DELTA],
    }
}

/// Rear tire frame: heading X1, camber φ (exact for the thin disc).
pub fn rear_tire_frame<S: Scalar>(q: &[S; N_DOF]) -> TireFrame<S> {
    TireFrame {
        x_t: Vector3::new(1.0, 0.0, 0.0).map(S::from),
        y_t: Vector3::new(0.0, 1.0, 0.0).map(S::from),
        camber: q[PHI],
    }
}

/// Front tire frame: heading along Y4 ∧ ẑ, camber asin(Y4·ẑ).
pub fn front_tire_frame<S: Scalar>(pose: &Pose<S>) -> TireFrame<S> {
    let z = down::<S>();
    let x = pose.n_f.cross(&z);
    let x_t = x * x.dot(&x).sqrt().recip();
    let y_t = z.cross(&x_t);
    TireFrame {
        x_t,
        y_t,
        camber: pose.n_f.dot(&z).asin(),
    }
}
