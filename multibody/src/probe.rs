//! Read-only probes for the physics checks: what one tire sees and the
//! wrench the engine receives at its wheel, in paper axes.
//!
//! The wrench is read back from rapier's queued user force and torque of
//! the wheel body after the machine's own force application, so a check
//! against it sees exactly what the integrator will be given.

use vehicle::WheelId;
use vehicle::tire::TireForces;

use crate::actuation::Inputs;
use crate::axes::{to_engine, to_paper};
use crate::machine::Machine;

/// One tire at the current state, paper axes (x forward, y right, z down).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TireProbe {
    /// Wheel centre (its mass centre) [m].
    pub centre: [f64; 3],
    /// Unit spin axis of the wheel, to its right [-].
    pub spin_axis: [f64; 3],
    /// Undeformed tire's lowest point P, where the forces act [m].
    pub point: [f64; 3],
    /// Road normal, up [-].
    pub road_normal_up: [f64; 3],
    /// Camber of the wheel from the road normal [rad].
    pub camber: f64,
    /// Load given to the tire law [N].
    pub load: f64,
    /// Radial spring-damper force [N].
    pub radial_force: f64,
    /// Slips the tire law was given: λ [-] and tan α [-].
    pub lambda: f64,
    /// Tangent of the slip angle given to the tire law [-].
    pub tan_alpha: f64,
    /// Steady (unrelaxed) slips of the contact kinematics: λ [-].
    pub steady_lambda: f64,
    /// Steady tan α of the contact kinematics [-].
    pub steady_tan_alpha: f64,
    /// Forward speed of the contact point Vx [m/s].
    pub vx: f64,
    /// Friction scale at the contact [-].
    pub mu: f64,
    /// The tire law's output at this state.
    pub forces: TireForces<f64>,
    /// Force the engine receives on the wheel body [N].
    pub applied_force: [f64; 3],
    /// Torque the engine receives on the wheel body about its centre [N m].
    pub applied_torque: [f64; 3],
}

impl Machine {
    /// Probe the tire `w` at the current state, with `inputs` as the rider's
    /// torques (they add to the wheel's torque: pass zero drive torques to
    /// see the tire alone). Queues the forces of this state on the bodies;
    /// the next step replaces them, so the motion is unchanged.
    pub fn probe_tire(&mut self, w: WheelId, inputs: &Inputs) -> TireProbe {
        let wheels = WheelId::BOTH.map(|k| self.wheel(k));
        self.apply_forces(inputs, &wheels);
        let e = wheels[w as usize];
        let h = match w {
            WheelId::Rear => self.rig.rear_wheel,
            WheelId::Front => self.rig.front_wheel,
        };
        let b = self.body(h);
        let rb = &self.engine.sets.bodies[h];
        let steady = crate::slip::steady(&e.kinematics);
        TireProbe {
            centre: to_paper(b.position),
            spin_axis: to_paper(b.rotation * to_engine([0.0, 1.0, 0.0])),
            point: to_paper(e.contact.point),
            road_normal_up: to_paper(e.contact.normal),
            camber: e.contact.camber,
            load: e.load,
            radial_force: e.radial_force,
            lambda: e.slip.lambda,
            tan_alpha: e.slip.tan_alpha,
            steady_lambda: steady.lambda,
            steady_tan_alpha: steady.tan_alpha,
            vx: e.kinematics.vx,
            mu: e.mu,
            forces: e.forces,
            applied_force: to_paper(rb.user_force()),
            applied_torque: to_paper(rb.user_torque()),
        }
    }
}

impl Machine {
    /// Test rig: add `dv` [m/s] to the whole machine's velocity along the
    /// paper's y (a sideslip step: every contact's lateral slip velocity
    /// jumps by `dv`; tire states are left as they are).
    pub fn kick_lateral_velocity(&mut self, dv: f64) {
        // The free root's second generalized velocity is its mass centre's
        // velocity along the engine's y (the paper's −y).
        self.multibody_mut().generalized_velocity_mut()[1] -= dv;
    }

    /// Test rig: add `d_rate` [rad/s] to the front wheel's spin rate θ̇
    /// (a longitudinal slip step; the front wheel carries no flywheel).
    pub fn kick_front_spin(&mut self, d_rate: f64) {
        let i = self.rig.front_spin.index;
        self.multibody_mut().generalized_velocity_mut()[i] += d_rate;
    }

    /// Test rig: add `d_rate` [rad/s] to the whole machine's yaw rate about
    /// the paper's z (down), about the main frame's mass centre.
    pub fn kick_yaw_rate(&mut self, d_rate: f64) {
        // The free root's sixth generalized velocity is its angular velocity
        // about the engine's z (the paper's −z).
        self.multibody_mut().generalized_velocity_mut()[5] -= d_rate;
    }
}
