//! Torus-tire geometry: the rotation chain, the placement of the rear frame
//! and the front wheel's lowest point, for roll φ, steer δ and pitch μ.
//!
//! A tire is a torus: centre circle of radius R − ρ in the wheel plane about
//! the wheel centre C, tube radius ρ (ρ = 0: the paper's thin disc). On flat
//! ground its lowest point is C + (R − ρ) u + ρ ẑ, u the unit projection of ẑ
//! onto the wheel plane.
//!
//! Rotation chain (components in the yawing frame Σ1, x forward, z down):
//! R2 = Rx(φ)·Ry(μ), R3 = R2·Ry(ε), R4 = R3·Rz(δ). Placement: the rear frame
//! rolls about the line through the rear tire's cross-section centre
//! O = (−b, 0, −ρr) parallel to X1 (O is fixed in Σ1, and the rear contact
//! P = O + ρr ẑ = (−b, 0, 0) stays b behind A for every φ), then pitches by μ
//! about the rear axle (through the rear wheel centre Cr, along R2 Y), which
//! leaves the rear wheel plane, and so P, where it is. A rear-frame point
//! with upright coordinates r (from A, Σ2) is at T + R2 r with
//! T = Cr − R2 Cr⁰, Cr = O + Rx(φ) (0, 0, −(Rr − ρr)), Cr⁰ = (−b, 0, −Rr).
//! With ρr = 0 and μ = 0, T = 0 exactly (floating point included): the
//! thin-disc model of the paper.

use vehicle::Scalar;

use crate::Model;
use nalgebra::{Matrix3, Vector3};

use crate::rotation::{rot_x, rot_y, rot_z};

/// Unit vector ẑ (down), the road normal pointing into the road.
pub fn down<S: Scalar>() -> Vector3<S> {
    Vector3::new(0.0, 0.0, 1.0).map(S::from)
}

/// Orientation and placement of the rear and front frames (Σ1 components,
/// points from A) [m].
#[derive(Debug, Clone, Copy)]
pub struct Placement<S> {
    /// Σ2 (rear frame): rotation from its components to Σ1's [-].
    pub r2: Matrix3<S>,
    /// Σ3 (rear frame, z along the steering axis): rotation to Σ1 [-].
    pub r3: Matrix3<S>,
    /// Σ4 (front frame): rotation to Σ1 [-].
    pub r4: Matrix3<S>,
    /// Position of the rear-frame point that sits at A upright: T.
    pub t: Vector3<S>,
    /// Rear wheel centre Cr.
    pub cr: Vector3<S>,
    /// Rear-frame cross-section centre O of the rear tire (fixed in Σ1).
    pub o_r: Vector3<S>,
    /// Foot H of the steering axis: T + R3 (a, 0, 0).
    pub h: Vector3<S>,
    /// Front wheel centre Cf.
    pub cf: Vector3<S>,
    /// Front spin axis Y4.
    pub n_f: Vector3<S>,
    /// Unit vector from Cf to the lowest point, in the wheel plane.
    pub u_f: Vector3<S>,
    /// |ẑ − (ẑ·Y4) Y4|, the normalizer of u_f.
    pub w_f: S,
    /// Lowest point of the front torus: Cf + (Rf − ρf) u_f + ρf ẑ.
    pub s: Vector3<S>,
}

/// Rotations and points for roll φ, steer δ and (with the pitch constraint)
/// pitch μ; `mu = None` is the paper's no-pitch machine.
pub fn placement<S: Scalar>(m: &Model, phi: S, delta: S, mu: Option<S>) -> Placement<S> {
    let g = &m.vehicle.geometry;
    let (rho_r, rho_f) = m.crown_radii();
    let (sphi, cphi) = phi.sin_cos();
    let (sd, cd) = delta.sin_cos();
    let (se, ce) = g.caster.sin_cos();
    let roll = rot_x(sphi, cphi);
    let r2 = match mu {
        None => roll,
        Some(mu) => {
            let (sm, cm) = mu.sin_cos();
            roll * rot_y(sm, cm)
        }
    };
    let r3 = r2 * rot_y(S::from(se), S::from(ce));
    let r4 = r3 * rot_z(sd, cd);
    let o_r = Vector3::new(-g.b, 0.0, -rho_r).map(S::from);
    let cr = o_r + roll * Vector3::new(0.0, 0.0, -(g.rear_radius - rho_r)).map(S::from);
    let t = cr - r2 * Vector3::new(-g.b, 0.0, -g.rear_radius).map(S::from);
    let h = t + r3 * Vector3::new(g.a, 0.0, 0.0).map(S::from);
    let (d, zc) = m.front_wheel_offset;
    let cf = h + r4 * Vector3::new(d, 0.0, zc).map(S::from);
    let n_f = r4.column(1).into_owned();
    let z = down::<S>();
    let w = z - n_f * z.dot(&n_f);
    let w_f = w.dot(&w).sqrt();
    let u_f = w * w_f.recip();
    let s = (cf + u_f * S::from(g.front_radius - rho_f)) + z * S::from(rho_f);
    Placement {
        r2,
        r3,
        r4,
        t,
        cr,
        o_r,
        h,
        cf,
        n_f,
        u_f,
        w_f,
        s,
    }
}

/// Height error of the front contact: z of the front torus's lowest point
/// (z down, road at z = 0) [m]. The pitch constraint is `front_gap = 0`.
pub fn front_gap<S: Scalar>(m: &Model, phi: S, delta: S, mu: S) -> S {
    placement(m, phi, delta, Some(mu)).s[2]
}
