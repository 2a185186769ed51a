//! Newton–Euler force, moment and power balances (eqs. 29–31), computed from
//! the kinematics and the applied forces, independently of the Lagrangian.
//!
//! The accelerations come from differentiating the kinematics along the
//! motion (q̈ from the model under test). Forces and moments are in Σ1,
//! moments about A. The model's coordinates span translation in the road
//! plane, roll about X1 and yaw about Z1 through A: those are the balance
//! components. The vertical force and the pitch moment are carried by the
//! ground constraint (no heave or pitch freedom, as in the paper); they are
//! reported as constraint reactions, not residuals. With the front-contact
//! constraint (`FrontContact::Exact`) the reaction is the ideal one of the
//! road, vertical forces at the true contacts P and S (workless on every
//! motion the coordinates allow); it is solved from the vertical force and
//! pitch moment and removed from the roll, yaw and in-plane components.

use nalgebra::{Matrix3, Vector3};
use num_dual::Dual64;
use serde::{Deserialize, Serialize};

use crate::coords::N_DOF;
use crate::dynamics::accelerations;
use crate::energy::kinetic;
use crate::forces::drag;
use crate::kinematics::{Rates, down, pose, rates};
use crate::model::FrontContact;
use crate::{Inputs, Model, State};

/// Residual norms of the balances.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Balance {
    /// |ΔF| in the road plane [N] (eq. 29).
    pub force_n: f64,
    /// |ΔM| about A, roll and yaw components [N m] (eq. 30).
    pub moment_nm: f64,
    /// ΔP [W] (eq. 31).
    pub power_w: f64,
}

/// The balances term by term.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct BalanceDetail {
    /// The residual norms |ΔF|, |ΔM| and ΔP (eqs. 29–31).
    pub balance: Balance,
    /// ΔF in Σ1 (x, y) [N].
    pub force_residual_n: [f64; 2],
    /// ΔM about A in Σ1 (roll x, yaw z) [N m].
    pub moment_residual_nm: [f64; 2],
    /// Vertical force the ground must add to the assumed loads [N].
    pub constraint_vertical_n: f64,
    /// Pitch moment about A the ground must add to the assumed loads [N m].
    pub constraint_pitch_nm: f64,
    /// Power of the drive torques Σ −τwi θ̇i [W].
    pub drive_power_w: f64,
    /// Power of the tire forces on the sliding tread, Σ F·v_slip (≤ 0) [W].
    pub slip_power_w: f64,
    /// Power of the tire moments on the wheels, Σ M·ωw [W].
    pub tire_moment_power_w: f64,
    /// Power of the drag [W].
    pub aero_power_w: f64,
    /// Power of the rider's steering torque and the damper [W].
    pub steer_power_w: f64,
    /// d(T + V)/dt [W].
    pub energy_rate_w: f64,
}

/// Inertial acceleration (Σ1 components) from the time derivative of Σ1
/// components: a = d/dt(v) + ω1 ∧ v.
fn inertial(v: Vector3<Dual64>, yaw_rate: f64) -> Vector3<f64> {
    let val = v.map(|x| x.re);
    let d = v.map(|x| x.eps);
    d + Vector3::new(0.0, 0.0, yaw_rate).cross(&val)
}

/// Balances of a state under inputs, with the accelerations the model gives.
pub fn evaluate(model: &Model, state: &State, inputs: &Inputs) -> Balance {
    detail(model, state, inputs).balance
}

/// Balances with every term.
pub fn detail(model: &Model, state: &State, inputs: &Inputs) -> BalanceDetail {
    let (q, qd) = (&state.q, &state.qd);
    let (qdd, c, ev) = accelerations(model, q, qd, inputs);
    let v = model.vehicle();
    let yaw_rate = qd[crate::coords::PSI];
    // Kinematics differentiated along the motion.
    let qt: [Dual64; N_DOF] = std::array::from_fn(|i| Dual64::new(q[i], qd[i]));
    let qdt: [Dual64; N_DOF] = std::array::from_fn(|i| Dual64::new(qd[i], qdd[i]));
    let pt = pose(model, &qt);
    let rt: Rates<Dual64> = rates(model, &pt, &qdt);
    let (p, r) = (&ev.pose, &ev.rates);
    let a_gr = inertial(rt.v_gr, yaw_rate);
    let a_gf = inertial(rt.v_gf, yaw_rate);
    let g = if model.options().gravity {
        v.gravity
    } else {
        0.0
    };
    let weight = |mass: f64| Vector3::new(0.0, 0.0, 1.0) * (mass * g);

    // Rate of angular momentum about each frame's mass centre (Σ1 comps).
    let h_dot = |inertia: [[f64; 3]; 3],
                 w: Vector3<Dual64>,
                 spin: Dual64,
                 k_spin: f64,
                 rot: &Matrix3<f64>|
     -> Vector3<f64> {
        let inertia = Matrix3::from_fn(|r, c| inertia[r][c]);
        let wb = w.map(|x| x.re);
        let wdot = w.map(|x| x.eps);
        let iw = inertia * wb;
        let h_spin = Vector3::new(0.0, k_spin * spin.re, 0.0);
        let h_spin_dot = Vector3::new(0.0, k_spin * spin.eps, 0.0);
        let body = (inertia * wdot + wb.cross(&(iw + h_spin))) + h_spin_dot;
        rot * body
    };
    let kr = v.wheels.rear.spin_inertia + v.flywheels.rear.inertia * v.flywheels.rear.ratio;
    let kf = v.wheels.front.spin_inertia + v.flywheels.front.inertia * v.flywheels.front.ratio;
    let hr = h_dot(
        v.rear_frame.inertia.matrix(),
        rt.omega_r_body,
        rt.spin_r,
        kr,
        &p.r2,
    );
    let hf = h_dot(
        v.front_frame.inertia.matrix(),
        rt.omega_f_body,
        rt.spin_f,
        kf,
        &p.r4,
    );

    let fd = drag(model, r);
    let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
    if model.options().tires {
        for (k, at) in [(0, p.p), (1, p.s)] {
            let f = c[k].force();
            force += f;
            moment += at.cross(&f) + c[k].moment();
        }
    }
    force += fd;
    moment += p.cp.cross(&fd);
    for (mass, at, a) in [
        (v.rear_frame.mass, p.gr, a_gr),
        (v.front_frame.mass, p.gf, a_gf),
    ] {
        let net = weight(mass) - a * mass;
        force += net;
        moment += at.cross(&net);
    }
    moment -= hr + hf;
    let (reaction_vertical, reaction_pitch) = (-force[2], -moment[1]);
    if model.options().front_contact == FrontContact::Exact {
        // Vertical reactions Nr at P, Nf at S (force −N ẑ) cancelling the
        // vertical force and pitch moment: −(Nr + Nf) = −Fz,
        // Nr Px + Nf Sx = −My (moment of −N ẑ about A: y part x N).
        let (px, sx) = (p.p[0], p.s[0]);
        let (fz, my) = (force[2], moment[1]);
        let nf = (-my - px * fz) / (sx - px);
        let nr = fz - nf;
        for (n, at) in [(nr, p.p), (nf, p.s)] {
            let f = down() * -n;
            force += f;
            moment += at.cross(&f);
        }
    }

    // Power: external and internal sources against the rate of T + V.
    let drive = -inputs.tau_rear * qd[crate::coords::THETA_R]
        - inputs.tau_front * qd[crate::coords::THETA_F];
    let (mut slip, mut tire_m) = (0.0, 0.0);
    if model.options().tires {
        slip = c[0].force().dot(&r.v_p_material) + c[1].force().dot(&r.v_s_material);
        tire_m = c[0].moment().dot(&r.omega_wr) + c[1].moment().dot(&r.omega_wf);
    }
    let aero = fd.dot(&r.v_cp);
    let k = if model.options().damper {
        v.steering.damper
    } else {
        0.0
    };
    let dd = qd[crate::coords::DELTA];
    let steer = inputs.tau_steer * dd - k * dd * dd;
    let t_rate = kinetic(model, &rt).eps;
    let v_rate = -g
        * (v.rear_frame.mass * rt.v_gr.map(|x| x.re).dot(&down())
            + v.front_frame.mass * r.v_gf.dot(&down()));
    let energy_rate = t_rate + v_rate;
    let power = drive + slip + tire_m + aero + steer - energy_rate;

    BalanceDetail {
        balance: Balance {
            force_n: force[0].hypot(force[1]),
            moment_nm: moment[0].hypot(moment[2]),
            power_w: power,
        },
        force_residual_n: [force[0], force[1]],
        moment_residual_nm: [moment[0], moment[2]],
        constraint_vertical_n: reaction_vertical,
        constraint_pitch_nm: reaction_pitch,
        drive_power_w: drive,
        slip_power_w: slip,
        tire_moment_power_w: tire_m,
        aero_power_w: aero,
        steer_power_w: steer,
        energy_rate_w: energy_rate,
    }
}
