//! What the machine shows: signals named like the symbolic model's
//! `Observation` (paper axes and signs), plus the multibody's extras;
//! energy and angular momentum for the conservation checks.

use rapier3d_f64::math::{Rotation, Vector};
use serde::{Deserialize, Serialize};
use vehicle::WheelId;

use crate::axes::{UP, to_engine, to_paper};
use crate::machine::{Machine, WheelEval};

/// Per-wheel signals of one instant (paper axes and signs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelSignals {
    /// Practical longitudinal slip λ (relaxed when relaxation is on) [-].
    pub lambda: f64,
    /// Slip angle α (relaxed when relaxation is on) [rad].
    pub alpha: f64,
    /// Camber φ* of the wheel plane from the road normal, positive leaning right [rad].
    pub camber: f64,
    /// Total theoretical slip σ [-].
    pub sigma: f64,
    /// Longitudinal force X, tire frame (> 0 driving) [N].
    pub fx: f64,
    /// Lateral force Y, tire frame (> 0 pushing right) [N].
    pub fy: f64,
    /// Vertical load Z given to the tire law [N].
    pub fz: f64,
    /// Overturning moment Mx about the tire x axis [N m].
    pub mx: f64,
    /// Aligning moment Mz about the tire z axis (down) [N m].
    pub mz: f64,
    /// Wheel spin rate relative to its carrier (swingarm, sliders) θ̇, < 0 rolling forward [rad/s].
    pub spin_rate: f64,
    /// Dynamic vertical load: the radial spring-damper force [N].
    pub fz_radial: f64,
    /// Radial tire deflection δ (negative: off the road) [m].
    pub deflection: f64,
    /// Contact centre on the road, paper axes [m].
    pub contact: [f64; 3],
    /// Friction scale of the road at the contact [-].
    pub mu: f64,
    /// Slip power X Vsx + Y Vsy (≤ 0: dissipated) [W].
    pub slip_power: f64,
}

/// Everything observable at one instant (paper axes and signs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Time [s].
    pub t: f64,
    /// Position of A (the rear-frame point h below Gr along the main frame's
    /// z axis, on the ground at rest), inertial x [m].
    pub x: f64,
    /// Position of A, inertial y [m].
    pub y: f64,
    /// Yaw ψ of the main frame [rad].
    pub yaw: f64,
    /// Roll φ of the main frame [rad].
    pub roll: f64,
    /// Steer δ [rad].
    pub steer: f64,
    /// Horizontal speed of A [m/s].
    pub speed: f64,
    /// Forward velocity of A in Σ1 [m/s].
    pub u: f64,
    /// Lateral velocity of A in Σ1 [m/s].
    pub v: f64,
    /// Yaw rate ψ̇ [rad/s].
    pub yaw_rate: f64,
    /// Roll rate φ̇ [rad/s].
    pub roll_rate: f64,
    /// Steer rate δ̇ [rad/s].
    pub steer_rate: f64,
    /// Rear wheel signals.
    pub rear: WheelSignals,
    /// Front wheel signals.
    pub front: WheelSignals,
    /// Power delivered by the two drive torques [W].
    pub drive_power: f64,
    /// Pitch μ of the main frame (nose up > 0) [rad].
    pub pitch: f64,
    /// Pitch rate μ̇ [rad/s].
    pub pitch_rate: f64,
    /// Height of the rear-frame mass centre Gr above z = 0 [m].
    pub height: f64,
    /// Fork compression from full extension [m].
    pub fork_travel: f64,
    /// Swingarm compression at the wheel from full extension [m].
    pub swingarm_travel: f64,
    /// Power of the aerodynamic drag (≤ 0) [W].
    pub drag_power: f64,
    /// Engine flywheel speed relative to the main frame, geared to the rear
    /// wheel's (ratio × its θ̇; 0 without a flywheel) [rad/s].
    pub flywheel_rate: f64,
}

/// Mechanical energy of the machine [J].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Energy {
    /// Kinetic energy of all bodies [J].
    pub kinetic: f64,
    /// Kinetic energy of the whole mass moving with the mass centre [J].
    pub kinetic_of_mass_centre: f64,
    /// Gravity potential, zero at z = 0 (zero with gravity off) [J].
    pub gravity: f64,
    /// Suspension spring energy from full extension [J].
    pub springs: f64,
    /// Radial tire spring energy [J].
    pub tires: f64,
}

impl Energy {
    /// Kinetic plus potential [J].
    pub fn total(&self) -> f64 {
        self.kinetic + self.gravity + self.springs + self.tires
    }
    /// Energy relative to the mass centre: kinetic energy about it plus the
    /// spring energies; gravity and the mass centre's motion excluded [J].
    pub fn internal(&self) -> f64 {
        self.kinetic - self.kinetic_of_mass_centre + self.springs + self.tires
    }
}

/// Paper rotation matrix (columns: body axes in paper world axes) of an
/// engine rotation whose body axes coincide with the world's at build.
fn paper_matrix(r: Rotation) -> [[f64; 3]; 3] {
    let cols = [
        to_paper(r * to_engine([1.0, 0.0, 0.0])),
        to_paper(r * to_engine([0.0, 1.0, 0.0])),
        to_paper(r * to_engine([0.0, 0.0, 1.0])),
    ];
    let mut m = [[0.0; 3]; 3];
    for (j, c) in cols.iter().enumerate() {
        for i in 0..3 {
            m[i][j] = c[i];
        }
    }
    m
}

/// Yaw ψ, roll φ, pitch μ of R = Rz(ψ) Rx(φ) Ry(μ) (paper axes) [rad].
pub(crate) fn attitude(r: Rotation) -> (f64, f64, f64) {
    let m = paper_matrix(r);
    let roll = m[2][1].clamp(-1.0, 1.0).asin();
    let yaw = (-m[0][1]).atan2(m[1][1]);
    let pitch = (-m[2][0]).atan2(m[2][2]);
    (yaw, roll, pitch)
}

/// Roll φ of a main-frame rotation [rad].
pub(crate) fn roll_of(r: Rotation) -> f64 {
    attitude(r).1
}

/// (ψ̇, φ̇, μ̇) from the angular velocity ω (paper axes) = ψ̇ z + φ̇ x1 + μ̇ y2.
fn attitude_rates(yaw: f64, roll: f64, w: [f64; 3]) -> (f64, f64, f64) {
    let (sy, cy) = yaw.sin_cos();
    let (sr, cr) = roll.sin_cos();
    let cols = [[0.0, 0.0, 1.0], [cy, sy, 0.0], [-sy * cr, cy * cr, sr]];
    let det = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
            + c[0] * (a[1] * b[2] - a[2] * b[1])
    };
    let d = det(cols[0], cols[1], cols[2]);
    (
        det(w, cols[1], cols[2]) / d,
        det(cols[0], w, cols[2]) / d,
        det(cols[0], cols[1], w) / d,
    )
}

fn signals(e: &WheelEval) -> WheelSignals {
    let f = &e.forces;
    WheelSignals {
        lambda: e.slip.lambda,
        alpha: e.slip.tan_alpha.atan(),
        camber: e.contact.camber,
        sigma: f.sigma,
        fx: f.x,
        fy: f.y,
        fz: e.load,
        mx: f.mx,
        mz: f.mz,
        spin_rate: e.spin_rate,
        fz_radial: e.radial_force,
        deflection: e.contact.penetration,
        contact: to_paper(e.contact.road_point),
        mu: e.mu,
        slip_power: f.x * e.kinematics.vsx + f.y * e.kinematics.vsy,
    }
}

impl Machine {
    /// Mass [kg], mass centre [m] and its velocity [m/s] of the rear frame's
    /// bodies (engine axes).
    fn rear_frame_centre(&self) -> (f64, Vector, Vector) {
        let mut hs = vec![self.rig.main_frame, self.rig.swingarm, self.rig.rear_wheel];
        hs.extend(self.rig.rider);
        hs.extend(self.rig.flywheel);
        let (mut m, mut c, mut v) = (0.0, Vector::ZERO, Vector::ZERO);
        for h in hs {
            let mass = self.mass_of(h);
            let b = self.body(h);
            m += mass;
            c += b.position * mass;
            v += b.linvel * mass;
        }
        (m, c / m, v / m)
    }

    fn mass_of(&self, h: rapier3d_f64::prelude::RigidBodyHandle) -> f64 {
        self.inertias
            .iter()
            .find(|(k, ..)| *k == h)
            .map_or(0.0, |&(_, m, _)| m)
    }

    /// Everything observable now, under the last inputs.
    pub fn observe(&self) -> Observation {
        let main = self.body(self.rig.main_frame);
        let (yaw, roll, pitch) = attitude(main.rotation);
        let w = to_paper(main.angvel);
        let (yaw_rate, roll_rate, pitch_rate) = attitude_rates(yaw, roll, w);
        let (_, gr, v_gr) = self.rear_frame_centre();
        let down = main.rotation * (-UP);
        let a = gr + down * self.vehicle.geometry.h;
        let v_a = v_gr + main.angvel.cross(a - gr);
        let pa = to_paper(a);
        let pv = to_paper(v_a);
        let (sy, cy) = yaw.sin_cos();
        let u = pv[0] * cy + pv[1] * sy;
        let v = -pv[0] * sy + pv[1] * cy;
        let rear = self.wheel(WheelId::Rear);
        let front = self.wheel(WheelId::Front);
        let drive_power =
            -self.inputs.tau_rear * rear.spin_rate - self.inputs.tau_front * front.spin_rate;
        let drag_power = if self.config.aero {
            let ad = &self.vehicle.aero;
            let cp = main.position
                + main.rotation
                    * (to_engine(self.layout.centre_of_pressure)
                        - to_engine(self.split.main_frame.centre));
            let vcp = main.linvel + main.angvel.cross(cp - main.position);
            crate::actuation::drag(ad.air_density, ad.drag_area, vcp).dot(vcp)
        } else {
            0.0
        };
        Observation {
            t: self.t,
            x: pa[0],
            y: pa[1],
            yaw,
            roll,
            steer: self.coord(self.rig.steer),
            speed: pv[0].hypot(pv[1]),
            u,
            v,
            yaw_rate,
            roll_rate,
            steer_rate: self.rate(self.rig.steer),
            rear: signals(&rear),
            front: signals(&front),
            drive_power,
            pitch,
            pitch_rate,
            height: gr.z,
            fork_travel: self.fork_state().0,
            swingarm_travel: self.swingarm_state().0,
            drag_power,
            flywheel_rate: self.rig.flywheel_dof.map_or(0.0, |d| self.rate(d)),
        }
    }

    /// Mechanical energy now [J].
    pub fn energy(&self) -> Energy {
        let g = -self.engine.gravity.z;
        let (mut kinetic, mut gravity, mut mass) = (0.0, 0.0, 0.0);
        let mut momentum = Vector::ZERO;
        for &(h, m, local) in &self.inertias {
            let b = self.body(h);
            let r = rapier3d_f64::math::Matrix::from_quat(b.rotation);
            let world = r * local * r.transpose();
            kinetic += 0.5 * m * b.linvel.length_squared() + 0.5 * b.angvel.dot(world * b.angvel);
            gravity += m * g * b.position.z;
            mass += m;
            momentum += b.linvel * m;
        }
        let fork = self.fork_state().0;
        let swing = self.swingarm_state().0;
        let springs = if self.config.suspension == crate::Suspension::Free {
            self.susp.fork.energy(fork) + self.susp.swingarm.energy(swing)
        } else {
            0.0
        };
        let tires = if self.config.tires_enabled {
            WheelId::BOTH
                .iter()
                .enumerate()
                .map(|(i, &w)| {
                    let d = self.wheel(w).contact.penetration.max(0.0);
                    0.5 * self.tires[i].radial_stiffness * d * d
                })
                .sum()
        } else {
            0.0
        };
        Energy {
            kinetic,
            kinetic_of_mass_centre: 0.5 * momentum.length_squared() / mass,
            gravity,
            springs,
            tires,
        }
    }

    /// Mass centre of the whole machine (every body), paper axes [m].
    pub fn mass_centre(&self) -> [f64; 3] {
        let (mut mass, mut c) = (0.0, Vector::ZERO);
        for &(h, m, _) in &self.inertias {
            mass += m;
            c += self.body(h).position * m;
        }
        to_paper(c / mass)
    }

    /// Total angular momentum about the machine's mass centre, paper axes [N m s].
    pub fn angular_momentum(&self) -> [f64; 3] {
        let (mut mass, mut c, mut p) = (0.0, Vector::ZERO, Vector::ZERO);
        for &(h, m, _) in &self.inertias {
            let b = self.body(h);
            mass += m;
            c += b.position * m;
            p += b.linvel * m;
        }
        let c = c / mass;
        let vc = p / mass;
        let mut l = Vector::ZERO;
        for &(h, m, local) in &self.inertias {
            let b = self.body(h);
            let r = rapier3d_f64::math::Matrix::from_quat(b.rotation);
            let world = r * local * r.transpose();
            l += world * b.angvel + (b.position - c).cross((b.linvel - vc) * m);
        }
        to_paper(l)
    }
}
