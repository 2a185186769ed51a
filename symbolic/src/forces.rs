//! Tire contact, loads and the generalized forces Q (eqs. 2–6).

use nalgebra::Vector3;
use vehicle::Scalar;
use vehicle::tire::{self, Slip};

use crate::coords::{DELTA, N_DOF, PHI, PSI, THETA_F, THETA_R, X, Y};
use crate::kinematics::{Pose, Rates, TireFrame, down, front_tire_frame, rear_tire_frame};
use crate::model::{ForceModel, LoadModel};
use crate::{Inputs, Model};

pub use crate::types::Contact;

impl<S: Scalar> Contact<S> {
    /// Force of the road on the tire (Σ1 components): X x_T + Y y_T − Z ẑ [N].
    pub fn force(&self) -> Vector3<S> {
        (self.frame.x_t * self.forces.x + self.frame.y_t * self.forces.y) + down() * -self.load
    }
    /// Tire moment on the wheel: Mx x_T + Mz ẑ [N m].
    pub fn moment(&self) -> Vector3<S> {
        self.frame.x_t * self.forces.mx + down() * self.forces.mz
    }
}

/// Slips from the contact kinematics: λ = −Vsx/|Vx|, tan α = −Vsy/|Vx|, with
/// Vs the tread material's velocity at the contact and Vx the contact point's
/// forward speed (our reading of the missing eq. 17; docs/sources.md, paper notes). Below
/// [`vehicle::slip::MIN_SLIP_SPEED_MPS`] the denominator is held there, as
/// in the multibody machine's steady slips (branch-free: it is recorded).
pub fn slip<S: Scalar>(
    frame: &TireFrame<S>,
    v_material: Vector3<S>,
    v_point: Vector3<S>,
    camber: S,
) -> (Slip<S>, S) {
    let vx = v_point.dot(&frame.x_t);
    let inv = vehicle::slip::slip_speed(vx).recip();
    let lambda = -v_material.dot(&frame.x_t) * inv;
    let alpha = (-v_material.dot(&frame.y_t) * inv).atan();
    (
        Slip {
            lambda,
            alpha,
            camber,
        },
        vx,
    )
}

/// Both contacts at the given loads.
pub fn contacts<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    pose: &Pose<S>,
    r: &Rates<S>,
    loads: [S; 2],
) -> [Contact<S>; 2] {
    let g = &m.vehicle.geometry;
    let rear_frame = rear_tire_frame(q);
    let front_frame = front_tire_frame(pose);
    let front_camber = match m.options.forces {
        ForceModel::Exact => front_frame.camber,
        // Paper: φf* = φ + δ sin ε.
        ForceModel::Paper => q[PHI] + q[DELTA] * g.caster.sin(),
    };
    let (rs, rvx) = slip(&rear_frame, r.v_p_material, r.v_p, rear_frame.camber);
    let (fs, fvx) = slip(&front_frame, r.v_s_material, r.v_s, front_camber);
    let t = &m.tires;
    [
        Contact {
            frame: rear_frame,
            slip: rs,
            vx: rvx,
            load: loads[0],
            forces: tire::paper(&t.rear, g.rear_radius, loads[0], &rs),
        },
        Contact {
            frame: front_frame,
            slip: fs,
            vx: fvx,
            load: loads[1],
            forces: tire::paper(&t.front, g.front_radius, loads[1], &fs),
        },
    ]
}

/// Aerodynamic drag on the centre of pressure, horizontal, opposing its
/// velocity: −½ ρ Cd A |v| v [N].
pub fn drag<S: Scalar>(m: &Model, r: &Rates<S>) -> Vector3<S> {
    let a = &m.vehicle.aero;
    if !m.options.aero {
        return Vector3::new(0.0, 0.0, 0.0).map(S::from);
    }
    let v = Vector3::new(r.v_cp[0], r.v_cp[1], S::zero());
    let speed = (v[0] * v[0] + v[1] * v[1]).sqrt();
    v * (-speed * (0.5 * a.air_density * a.drag_area))
}

/// Fixed-point iterations of the quasi-static transfer: each shrinks the
/// error by the load sensitivity of X times hG/w (≈ 0.03 here), so five
/// leave it below 1e-7 of the first.
pub const LOAD_ITERATIONS: usize = 5;

/// Vertical loads: static, or static plus the quasi-static pitch balance of
/// the whole machine, ΔZf = −[(ΣX − D) hG + D z_cp] / w with ΣX the
/// longitudinal tire forces at those same loads (fixed point) and D the drag.
pub fn loads<S: Scalar>(m: &Model, q: &[S; N_DOF], pose: &Pose<S>, r: &Rates<S>) -> [S; 2] {
    let st = &m.static_loads;
    let stat = [S::from(st.rear), S::from(st.front)];
    match m.options.loads {
        LoadModel::Static => stat,
        LoadModel::QuasiStaticTransfer => {
            let v = &m.vehicle;
            let d = -drag(m, r)[0];
            let mut z = stat;
            for _ in 0..LOAD_ITERATIONS {
                let c = contacts(m, q, pose, r, z);
                let sum_x = c[0].forces.x + c[1].forces.x;
                let transfer =
                    ((sum_x - d) * v.mass_centre_height() + d * v.aero.cp_height) / v.wheelbase();
                z = [stat[0] + transfer, stat[1] - transfer];
            }
            z
        }
    }
}

/// Generalized forces of the tires and the drag (without the rider's
/// inputs), by the exact virtual work: Q_j = Σ F·∂v/∂q̇_j + M·∂ω/∂q̇_j, the
/// partial velocities being the rates at unit q̇_j (`unit`).
pub fn exact<S: Scalar>(
    m: &Model,
    unit: &[Rates<S>; N_DOF],
    c: &[Contact<S>; 2],
    drag: Vector3<S>,
) -> [S; N_DOF] {
    let (fr, mr) = (c[0].force(), c[0].moment());
    let (ff, mf) = (c[1].force(), c[1].moment());
    let mut q = [S::zero(); N_DOF];
    for (j, u) in unit.iter().enumerate() {
        let mut s = S::zero();
        if m.options.tires {
            s += fr.dot(&u.v_p_material)
                + mr.dot(&u.omega_wr)
                + ff.dot(&u.v_s_material)
                + mf.dot(&u.omega_wf);
        }
        q[j] = s + drag.dot(&u.v_cp);
    }
    q
}

/// The paper's generalized forces, eqs. (2)–(6) as printed (small steer; γ =
/// δ cos ε; Zi enters (4)–(5) as the force component along z, i.e. −load).
/// Drag acts along −X1 through A. `Qθ` carries R X only: inputs come apart.
pub fn paper<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    c: &[Contact<S>; 2],
    drag: Vector3<S>,
) -> [S; N_DOF] {
    let g = &m.vehicle.geometry;
    let (sphi, cphi) = q[PHI].sin_cos();
    let (se, ce) = g.caster.sin_cos();
    let delta = q[DELTA];
    let gamma = delta * ce;
    let (r, f) = (&c[0].forces, &c[1].forces);
    let zf = -c[1].load;
    let mut out = [S::zero(); N_DOF];
    let (mut qx1, mut qy1) = (drag[0], S::zero());
    if m.options.tires {
        qx1 += f.x + r.x; // (2)
        qy1 += f.y + r.y;
        out[PSI] = f.y * g.l - r.y * g.b + f.mz + r.mz; // (3)
        out[PHI] = -(zf * cphi - f.y * sphi) * delta * g.trail + r.mx + f.mx * gamma.cos(); // (4)
        out[DELTA] = (((f.y * sphi - zf * cphi) * se + (f.x - f.y * gamma) * ce) * delta
            - (f.y * cphi + zf * sphi))
            * g.trail
            + f.mz * ce * cphi; // (5), without τ − Kδ̇
        out[THETA_R] = r.x * g.rear_radius; // (6), without −τw
        out[THETA_F] = f.x * g.front_radius;
    }
    let (spsi, cpsi) = q[PSI].sin_cos();
    out[X] = qx1 * cpsi - qy1 * spsi;
    out[Y] = qx1 * spsi + qy1 * cpsi;
    out
}

/// The rider's and drivetrain's torques and the steering damper: Qδ gets
/// τ − K δ̇ (5), Qθi gets −τwi (6).
pub fn inputs<S: Scalar>(m: &Model, qd: &[S; N_DOF], u: &Inputs) -> [S; N_DOF] {
    let mut out = [S::zero(); N_DOF];
    let k = if m.options.damper {
        m.vehicle.steering.damper
    } else {
        0.0
    };
    out[DELTA] = S::from(u.tau_steer) - qd[DELTA] * k;
    out[THETA_R] = S::from(-u.tau_rear);
    out[THETA_F] = S::from(-u.tau_front);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the documented definition λ = −Vsx/max(|Vx|, u_min),
    /// tan α = −Vsy/max(|Vx|, u_min), u_min = 1 m/s (docs/slip-regime.md),
    /// the multibody machine's steady slips, written here with f64::max.
    /// Bug caught: infinite slips at standstill, a floor other than the
    /// shared constant, a floor that moves the slips above it.
    #[test]
    fn slips_are_finite_through_standstill_with_the_shared_floor() {
        let frame = TireFrame {
            x_t: Vector3::new(1.0, 0.0, 0.0),
            y_t: Vector3::new(0.0, 1.0, 0.0),
            camber: 0.0,
        };
        for vx in [-6.0, -1.0, 0.0, 1e-12, 0.5, 0.999, 1.0, 1.001, 5.0, 15.0] {
            for (vsx, vsy) in [(0.0, 0.0), (-2.0, 0.3), (0.7, -1.1)] {
                let material = Vector3::new(vsx, vsy, 0.0);
                let (s, v) = slip(&frame, material, Vector3::new(vx, 0.0, 0.0), 0.0);
                let u = f64::abs(vx).max(1.0);
                assert_eq!(v, vx);
                assert_eq!(
                    s.lambda.to_bits(),
                    (-vsx * u.recip()).to_bits(),
                    "{vx} {vsx}"
                );
                assert_eq!(s.alpha, (-vsy * u.recip()).atan(), "{vx} {vsy}");
            }
        }
    }
}
