//! The machine's test probes ([`crate::probe::TireProbe`]) and the kicks
//! the physics checks give its state.

use vehicle::WheelId;

use crate::actuation::Inputs;
use crate::axes::{to_engine, to_paper};
use crate::machine::Machine;
use crate::probe::TireProbe;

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
            WheelId::Rear => self.desc.rig.rear_wheel,
            WheelId::Front => self.desc.rig.front_wheel,
        };
        let b = self.body(h);
        let rb = &self.state.sets.bodies[h];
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
        let i = self.desc.rig.front_spin.index;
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
