//! The machine in joint space: read a DOF's coordinate and rate, a body's
//! pose and velocity, the suspension compressions; move the coordinates.

use rapier3d_f64::math::Vector;
use rapier3d_f64::prelude::{Multibody, RigidBodyHandle};

use crate::engine::BodyState;
use crate::joints::Dof;
use crate::machine::Machine;

impl Machine {
    /// Move the machine from its current configuration: lift it by
    /// `lift_m` [m] and set the suspension compressions to `fork_m` and
    /// `swingarm_m` [m] (clamped to the travel; ignored when locked). For
    /// settling and energy checks.
    pub fn displace(&mut self, lift_m: f64, fork_m: f64, swingarm_m: f64) {
        let (susp, rig) = (&self.desc.susp, self.desc.rig);
        let fork = fork_m.clamp(0.0, susp.fork.travel) - susp.fork.sag;
        let swing = (swingarm_m.clamp(0.0, susp.swingarm.travel) - susp.swingarm.sag) / susp.lever;
        self.set_coords(&[(rig.fork_dof, fork), (rig.swingarm_dof, swing)]);
        let main = rig.main_frame;
        let sets = &mut self.state.sets;
        let mut pose = *sets.bodies[main].position();
        pose.translation += crate::axes::UP * lift_m;
        sets.bodies[main].set_position(pose, false);
        let mb = sets
            .multibody_joints
            .get_multibody_mut(rig.multibody)
            .expect("machine multibody");
        mb.forward_kinematics(&sets.bodies, true);
        mb.update_rigid_bodies(&mut sets.bodies, true);
    }

    /// Give the steering a rate `rate` [rad/s] (for energy checks).
    pub fn set_steer_rate(&mut self, rate: f64) {
        let i = self.desc.rig.steer.index;
        self.multibody_mut().generalized_velocity_mut()[i] = rate;
    }

    pub(crate) fn multibody(&self) -> &Multibody {
        self.state
            .sets
            .multibody_joints
            .get_multibody(self.desc.rig.multibody)
            .expect("machine multibody")
    }

    pub(crate) fn multibody_mut(&mut self) -> &mut Multibody {
        self.state
            .sets
            .multibody_joints
            .get_multibody_mut(self.desc.rig.multibody)
            .expect("machine multibody")
    }

    /// Joint coordinate of a DOF.
    pub(crate) fn coord(&self, d: Dof) -> f64 {
        self.multibody()
            .link(d.link)
            .expect("link")
            .joint()
            .coords()[d.axis]
    }

    /// Generalized velocity of a DOF.
    pub(crate) fn rate(&self, d: Dof) -> f64 {
        self.multibody().generalized_velocity()[d.index]
    }

    pub(crate) fn set_coords(&mut self, targets: &[(Option<Dof>, f64)]) {
        let n = self.multibody().ndofs();
        let mut disp = vec![0.0; n];
        for &(d, q) in targets {
            if let Some(d) = d {
                disp[d.index] = q - self.coord(d);
            }
        }
        let mb_index = self.desc.rig.multibody;
        let sets = &mut self.state.sets;
        let mb = sets
            .multibody_joints
            .get_multibody_mut(mb_index)
            .expect("machine multibody");
        mb.apply_displacements(&disp);
        mb.forward_kinematics(&sets.bodies, false);
        mb.update_rigid_bodies(&mut sets.bodies, true);
    }

    /// Pose and velocity of a body from the multibody's generalized state.
    pub(crate) fn body(&self, h: RigidBodyHandle) -> BodyState {
        let rb = &self.state.sets.bodies[h];
        let mbs = &self.state.sets.multibody_joints;
        let link = mbs.rigid_body_link(h).expect("machine link").id;
        let mb = self.multibody();
        let v = mb.body_jacobian(link) * mb.generalized_velocity();
        BodyState {
            position: rb.position().translation,
            rotation: rb.position().rotation,
            linvel: Vector::new(v[0], v[1], v[2]),
            angvel: Vector::new(v[3], v[4], v[5]),
        }
    }

    /// Fork compression x [m] and its rate [m/s] (static sag when locked).
    pub(crate) fn fork_state(&self) -> (f64, f64) {
        let susp = &self.desc.susp;
        match self.desc.rig.fork_dof {
            Some(d) => (susp.fork.sag + self.coord(d), self.rate(d)),
            None => (susp.fork.sag, 0.0),
        }
    }

    /// Swingarm compression at the wheel x [m] and its rate [m/s].
    pub(crate) fn swingarm_state(&self) -> (f64, f64) {
        let susp = &self.desc.susp;
        match self.desc.rig.swingarm_dof {
            Some(d) => (
                susp.swingarm.sag + susp.lever * self.coord(d),
                susp.lever * self.rate(d),
            ),
            None => (susp.swingarm.sag, 0.0),
        }
    }
}
