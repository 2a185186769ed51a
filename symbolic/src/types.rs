//! The plain data one evaluation of the model produces: the pose and rates
//! of the kinematics, the tire frames and contacts, the evaluation (M, the
//! Lagrangian terms, the energies) and the simulator's right-hand side.
//!
//! A leaf: it names no module of the crate but the coordinates' count (the
//! 3-vectors and 3×3 matrices are nalgebra's `Vector3`, `Matrix3`), so the
//! generated code ([`crate::generated`]), which fills these structs,
//! depends on nothing that runs it.

use nalgebra::{Matrix3, Vector3};
use vehicle::Scalar;
use vehicle::tire::{Slip, TireForces};

use crate::coords::N_DOF;

/// Configuration-dependent geometry (components in Σ1, points from A) [m].
#[derive(Debug, Clone, Copy)]
pub struct Pose<S> {
    /// cos ψ of the yaw ψ [-].
    pub cos_psi: S,
    /// sin ψ of the yaw ψ [-].
    pub sin_psi: S,
    /// Orientation of Σ2 (rear frame) in Σ1: columns are X2, Y2, Z2.
    pub r2: Matrix3<S>,
    /// Orientation of Σ3 (rear frame, axes along the steering axis).
    pub r3: Matrix3<S>,
    /// Orientation of Σ4 (front frame).
    pub r4: Matrix3<S>,
    /// Rear-frame mass centre Gr.
    pub gr: Vector3<S>,
    /// Foot H of the steering axis: A + a X3.
    pub h: Vector3<S>,
    /// Front-frame mass centre Gf.
    pub gf: Vector3<S>,
    /// Rear wheel centre Cr.
    pub cr: Vector3<S>,
    /// Front wheel centre Cf.
    pub cf: Vector3<S>,
    /// Rear contact point P.
    pub p: Vector3<S>,
    /// Front contact point S.
    pub s: Vector3<S>,
    /// Aerodynamic centre of pressure (fixed in the rear frame).
    pub cp: Vector3<S>,
    /// Front spin axis Y4.
    pub n_f: Vector3<S>,
    /// Unit vector from the front wheel centre to S, in the wheel plane.
    pub u_f: Vector3<S>,
    /// |ẑ − (ẑ·Y4) Y4|, the normalizer of u_f.
    pub w_f: S,
    /// Rear tire cross-section centre O on the roll axis (fixed in Σ1) [m].
    pub o_r: Vector3<S>,
    /// Pitch axis Rx(φ) Y (the rear axle direction) [-].
    pub pitch_axis: Vector3<S>,
    /// Pitch μ [rad] (zero without the front-contact constraint, as are its
    /// partials).
    pub mu: S,
    /// μφ = ∂μ/∂φ [-].
    pub mu_phi: S,
    /// μδ = ∂μ/∂δ [-].
    pub mu_delta: S,
}

/// Velocity-level kinematics; linear in q̇ at a fixed pose.
#[derive(Debug, Clone, Copy)]
pub struct Rates<S> {
    /// Velocity of A [m/s].
    pub v_a: Vector3<S>,
    /// Angular velocity of the rear frame Σ2 (Σ1 components) [rad/s].
    pub omega_r: Vector3<S>,
    /// Angular velocity of the front frame Σ4 [rad/s].
    pub omega_f: Vector3<S>,
    /// ωr in Σ2 components (eq. 35) [rad/s].
    pub omega_r_body: Vector3<S>,
    /// ωf in Σ4 components (eq. 39) [rad/s].
    pub omega_f_body: Vector3<S>,
    /// Velocity of Gr (eq. 34) [m/s].
    pub v_gr: Vector3<S>,
    /// Velocity of Gf (eq. 38) [m/s].
    pub v_gf: Vector3<S>,
    /// Rear wheel spin rate θ̇r relative to the rear frame [rad/s].
    pub spin_r: S,
    /// Front wheel spin rate θ̇f relative to the front frame [rad/s].
    pub spin_f: S,
    /// Total angular velocity of the rear wheel (eq. 43) [rad/s].
    pub omega_wr: Vector3<S>,
    /// Total angular velocity of the front wheel (eq. 43) [rad/s].
    pub omega_wf: Vector3<S>,
    /// Velocity of the rear tread material at P [m/s].
    pub v_p_material: Vector3<S>,
    /// Velocity of the front tread material at S [m/s].
    pub v_s_material: Vector3<S>,
    /// Velocity of the rear contact P as a geometric point [m/s].
    pub v_p: Vector3<S>,
    /// Velocity of the front contact S as a geometric point [m/s].
    pub v_s: Vector3<S>,
    /// Velocity of the centre of pressure [m/s].
    pub v_cp: Vector3<S>,
    /// Steer rate δ̇ [rad/s].
    pub steer_rate: S,
}

/// Tire frame at a contact: heading x_T, lateral y_T (both in the road plane)
/// and the camber φ* of the wheel plane (components in Σ1).
#[derive(Debug, Clone, Copy)]
pub struct TireFrame<S> {
    /// Heading x_T: unit vector along the wheel plane's trace on the road [-].
    pub x_t: Vector3<S>,
    /// Lateral y_T = ẑ ∧ x_T: unit vector in the road plane, to the right [-].
    pub y_t: Vector3<S>,
    /// Camber φ* [rad], positive leaning right.
    pub camber: S,
}

/// One tire's contact state.
#[derive(Debug, Clone, Copy)]
pub struct Contact<S> {
    /// The tire frame at the contact.
    pub frame: TireFrame<S>,
    /// The slips λ, α and the camber φ* the tire law is given.
    pub slip: Slip<S>,
    /// Forward speed of the contact point along x_T [m/s].
    pub vx: S,
    /// Vertical load Z [N].
    pub load: S,
    /// The road's forces and moments on the tire, in the tire frame.
    pub forces: TireForces<S>,
}

/// Everything one evaluation of the dynamics computes.
#[derive(Debug, Clone)]
pub struct Evaluation<S> {
    /// The configuration-dependent geometry at q.
    pub pose: Pose<S>,
    /// Rates at the actual q̇.
    pub rates: Rates<S>,
    /// Rates at unit q̇ = ej: the partial velocities.
    pub unit: [Rates<S>; N_DOF],
    /// Mass matrix M(q) = ∂²T/∂q̇² [kg, kg m, kg m²].
    pub mass: [[S; N_DOF]; N_DOF],
    /// Lagrangian terms f = ∂T/∂q − ∂V/∂q − (∂p/∂q) q̇ (generalized forces
    /// units) [N, N m].
    pub lagrange: [S; N_DOF],
    /// Kinetic energy T (eqs. 32–43) [J].
    pub kinetic: S,
    /// Potential energy V of gravity on Gr and Gf (eq. 50) [J].
    pub potential: S,
    /// Generalized momentum p = M q̇ [kg m/s, kg m²/s].
    pub momentum: [S; N_DOF],
}

/// What the simulator's right-hand side needs at (q, q̇) under u.
#[derive(Debug, Clone, Copy)]
pub struct Rhs<S> {
    /// Accelerations q̈.
    pub qdd: [S; N_DOF],
    /// The contacts used.
    pub contacts: [Contact<S>; 2],
    /// Mass matrix M(q).
    pub mass: [[S; N_DOF]; N_DOF],
    /// Velocity of A [m/s].
    pub v_a: [S; 3],
}

impl<S: Scalar> Rates<S> {
    /// Apply `f` to every scalar (e.g. take real parts of dual numbers).
    pub fn map<T: Scalar>(&self, f: impl Fn(S) -> T) -> Rates<T> {
        Rates {
            v_a: self.v_a.map(&f),
            omega_r: self.omega_r.map(&f),
            omega_f: self.omega_f.map(&f),
            omega_r_body: self.omega_r_body.map(&f),
            omega_f_body: self.omega_f_body.map(&f),
            v_gr: self.v_gr.map(&f),
            v_gf: self.v_gf.map(&f),
            spin_r: f(self.spin_r),
            spin_f: f(self.spin_f),
            omega_wr: self.omega_wr.map(&f),
            omega_wf: self.omega_wf.map(&f),
            v_p_material: self.v_p_material.map(&f),
            v_s_material: self.v_s_material.map(&f),
            v_p: self.v_p.map(&f),
            v_s: self.v_s.map(&f),
            v_cp: self.v_cp.map(&f),
            steer_rate: f(self.steer_rate),
        }
    }
}

impl<S: Scalar> Pose<S> {
    /// Apply `f` to every scalar.
    pub fn map<T: Scalar>(&self, f: impl Fn(S) -> T) -> Pose<T> {
        Pose {
            cos_psi: f(self.cos_psi),
            sin_psi: f(self.sin_psi),
            r2: self.r2.map(&f),
            r3: self.r3.map(&f),
            r4: self.r4.map(&f),
            gr: self.gr.map(&f),
            h: self.h.map(&f),
            gf: self.gf.map(&f),
            cr: self.cr.map(&f),
            cf: self.cf.map(&f),
            p: self.p.map(&f),
            s: self.s.map(&f),
            cp: self.cp.map(&f),
            n_f: self.n_f.map(&f),
            u_f: self.u_f.map(&f),
            w_f: f(self.w_f),
            o_r: self.o_r.map(&f),
            pitch_axis: self.pitch_axis.map(&f),
            mu: f(self.mu),
            mu_phi: f(self.mu_phi),
            mu_delta: f(self.mu_delta),
        }
    }
}

// By hand: nalgebra's zero matrices need `S: Scalar`, which a derive would
// not ask of `S`.
impl<S: Scalar> Default for Pose<S> {
    fn default() -> Self {
        let (z, v, m) = (S::zero(), Vector3::zeros(), Matrix3::zeros());
        Pose {
            cos_psi: z,
            sin_psi: z,
            r2: m,
            r3: m,
            r4: m,
            gr: v,
            h: v,
            gf: v,
            cr: v,
            cf: v,
            p: v,
            s: v,
            cp: v,
            n_f: v,
            u_f: v,
            w_f: z,
            o_r: v,
            pitch_axis: v,
            mu: z,
            mu_phi: z,
            mu_delta: z,
        }
    }
}

impl<S: Scalar> Default for Rates<S> {
    fn default() -> Self {
        let (z, v) = (S::zero(), Vector3::zeros());
        Rates {
            v_a: v,
            omega_r: v,
            omega_f: v,
            omega_r_body: v,
            omega_f_body: v,
            v_gr: v,
            v_gf: v,
            spin_r: z,
            spin_f: z,
            omega_wr: v,
            omega_wf: v,
            v_p_material: v,
            v_s_material: v,
            v_p: v,
            v_s: v,
            v_cp: v,
            steer_rate: z,
        }
    }
}

impl<S: Scalar> Default for Evaluation<S> {
    fn default() -> Self {
        let z = S::zero();
        Evaluation {
            pose: Pose::default(),
            rates: Rates::default(),
            unit: [Rates::default(); N_DOF],
            mass: [[z; N_DOF]; N_DOF],
            lagrange: [z; N_DOF],
            kinetic: z,
            potential: z,
            momentum: [z; N_DOF],
        }
    }
}
