//! The wrench the machine applies to its bodies for one step: tire forces
//! and moments at the contacts, the rider's torques, the steering damper,
//! the suspension springs and dampers, the drag, an optional external torque.

use rapier3d_f64::math::Vector;

use crate::actuation::{Inputs, drag, force_pair, torque_pair};
use crate::axes::to_engine;
use crate::config::ForcePoint;
use crate::machine::Machine;
use crate::wheel::WheelEval;

impl Machine {
    /// Replace the forces queued on every body by those of the current
    /// state under `inputs`, with the tires `wheels` (rear, front).
    pub(crate) fn apply_forces(&mut self, inputs: &Inputs, wheels: &[WheelEval; 2]) {
        let main = self.body(self.desc.rig.main_frame);
        let head = self.body(self.desc.rig.steering_head);
        let sliders = self.body(self.desc.rig.front_carrier());
        let swingarm = self.body(self.desc.rig.rear_carrier());
        let fork = self.fork_state();
        let swing = self.swingarm_state();
        let steer_rate = self.rate(self.desc.rig.steer);
        let damped = self.desc.config.dampers;
        let force_point = self.desc.config.force_point;
        let d = &*self.desc;
        let rig = d.rig;
        let bodies = &mut self.state.sets.bodies;
        for h in [
            Some(rig.main_frame),
            rig.rider,
            rig.swingarm,
            Some(rig.rear_wheel),
            rig.flywheel,
            Some(rig.steering_head),
            rig.sliders,
            Some(rig.front_wheel),
        ]
        .into_iter()
        .flatten()
        {
            bodies[h].reset_forces(false);
            bodies[h].reset_torques(false);
        }
        // Tires: forces at the configured point, moments about the tire axes.
        for (w, e) in [rig.rear_wheel, rig.front_wheel].into_iter().zip(wheels) {
            let c = &e.contact;
            let (f, m) = (e.force(), e.moment());
            let at = match force_point {
                ForcePoint::UndeformedBottom => c.point,
                ForcePoint::Road => c.road_point,
            };
            bodies[w].add_force_at_point(f, at, false);
            bodies[w].add_torque(m, false);
        }
        // Rider torques: drive pairs about the axles, steering pair about the axis.
        let right_sw = swingarm.rotation * to_engine([0.0, 1.0, 0.0]);
        let right_sl = sliders.rotation * to_engine([0.0, 1.0, 0.0]);
        let axis = main.rotation * to_engine(d.layout.steer_axis_down);
        torque_pair(
            bodies,
            rig.rear_wheel,
            rig.rear_carrier(),
            -right_sw * inputs.tau_rear,
        );
        torque_pair(
            bodies,
            rig.front_wheel,
            rig.front_carrier(),
            -right_sl * inputs.tau_front,
        );
        let damper = if damped {
            d.vehicle.steering.damper * steer_rate
        } else {
            0.0
        };
        torque_pair(
            bodies,
            rig.steering_head,
            rig.main_frame,
            axis * (inputs.tau_steer - damper),
        );
        // Suspensions.
        if let (Some(_), Some(sl)) = (rig.fork_dof, rig.sliders) {
            let up = head.rotation * to_engine(d.layout.steer_axis_down) * -1.0;
            let f = d.susp.fork.force(fork.0, fork.1, damped);
            force_pair(bodies, sl, rig.steering_head, -up * f, sliders.position);
        }
        if let (Some(_), Some(sw)) = (rig.swingarm_dof, rig.swingarm) {
            let left = main.rotation * to_engine([0.0, -1.0, 0.0]);
            let t = d.susp.swingarm.force(swing.0, swing.1, damped) * d.susp.lever;
            torque_pair(bodies, sw, rig.main_frame, -left * t);
        }
        // Drag at the centre of pressure (a point of the main frame).
        if d.config.aero {
            let a = &d.vehicle.aero;
            let cp = main.position
                + main.rotation
                    * (to_engine(d.layout.centre_of_pressure)
                        - to_engine(d.split.main_frame.centre));
            let v = main.linvel + main.angvel.cross(cp - main.position);
            let f = drag(a.air_density, a.drag_area, v);
            let at = if d.config.drag_at_ground {
                d.ground.probe(cp).point
            } else {
                cp
            };
            bodies[rig.main_frame].add_force_at_point(f, at, false);
        }
        if self.state.external_torque != Vector::ZERO {
            bodies[rig.main_frame].add_torque(self.state.external_torque, false);
        }
    }
}
