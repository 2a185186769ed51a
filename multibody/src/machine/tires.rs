//! One tire of the machine at the current state: its contact with the
//! ground before the tire law, and its evaluation with the slips it carries.

use vehicle::WheelId;

use crate::machine::Machine;
use crate::slip::steady;
use crate::wheel::{Touch, WheelEval, evaluate, touch};

impl Machine {
    /// The contact of tire `w` at the current state, before the tire law.
    pub(crate) fn touch(&self, w: WheelId) -> Touch {
        let rig = &self.desc.rig;
        let (wheel, spin_dof) = match w {
            WheelId::Rear => (rig.rear_wheel, rig.rear_spin),
            WheelId::Front => (rig.front_wheel, rig.front_spin),
        };
        let b = self.body(wheel);
        let d = &self.desc;
        touch(
            &d.ground,
            &d.config,
            &d.tires[w as usize],
            &b,
            self.rate(spin_dof),
        )
    }

    /// Evaluate one tire at the current state, with the relaxed slips it
    /// carries (or, without relaxation, the steady slips of its kinematics).
    pub(crate) fn wheel(&self, w: WheelId) -> WheelEval {
        let i = w as usize;
        let t = self.touch(w);
        let slip = if self.desc.config.relaxation {
            self.state.slips[i]
        } else {
            steady(&t.kinematics)
        };
        evaluate(&self.desc.config, &self.desc.tires[i], &t, slip)
    }
}
