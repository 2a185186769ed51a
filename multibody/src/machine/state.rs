//! The machine's state: plain data that evolves while it runs (time, tire
//! states, airborne timers, inputs, chatter and work counters) and rapier's
//! sets (bodies, multibody joints and the rest of the world). Cloning it is a
//! snapshot; restoring one puts the machine back exactly (rapier's pipeline,
//! scratch space and settings only, stays with the machine).

use rapier3d_f64::math::Vector;

use crate::actuation::Inputs;
use crate::chatter::Detector;
use crate::engine::Sets;
use crate::slip::SlipState;

/// Engine steps taken and nominal steps of a run so far, against the work
/// budget (`multibody::work`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Work {
    /// Engine steps taken [-].
    pub substeps: u64,
    /// Steps of `dt_s` the same intervals would take unsplit [-].
    pub steps: u64,
}

/// Everything of a machine that changes while it runs.
#[derive(Clone)]
pub struct State {
    /// rapier's world: bodies, multibody joints (coordinates and
    /// generalized velocities), islands and the (empty) collision sets.
    pub(crate) sets: Sets,
    /// Time [s].
    pub(crate) t: f64,
    /// Relaxed slip states, rear and front.
    pub(crate) slips: [SlipState; 2],
    /// Time each tire has been off the road, rear and front [s].
    pub(crate) airborne: [f64; 2],
    /// The inputs of the last interval.
    pub(crate) inputs: Inputs,
    /// Constant external torque on the main frame, engine axes [N m].
    pub(crate) external_torque: Vector,
    /// Sign-alternation counters of the tire forces.
    pub(crate) chatter: Detector,
    /// Substeps and nominal steps taken, against the work budget.
    pub(crate) work: Work,
}

impl State {
    /// The state at rest at t = 0 in the world `sets`: no slip, no inputs,
    /// no external torque, nothing counted.
    pub(crate) fn at_start(sets: Sets) -> Self {
        Self {
            sets,
            t: 0.0,
            slips: [SlipState::default(); 2],
            airborne: [0.0; 2],
            inputs: Inputs::default(),
            external_torque: Vector::ZERO,
            chatter: Detector::default(),
            work: Work::default(),
        }
    }

    /// Time [s].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The work of the run so far.
    pub fn work(&self) -> Work {
        self.work
    }

    /// Every number of the state as one list, for bitwise comparisons: t,
    /// the slips, airborne timers, inputs and external torque, then per body
    /// its position, orientation (quaternion), velocity and angular velocity,
    /// then per multibody its joints' coordinates and generalized velocity.
    /// (The chatter and work counters are compared by [`State::same_bits`].)
    pub fn values(&self) -> Vec<f64> {
        let mut out = vec![self.t];
        for s in &self.slips {
            out.extend([s.lambda, s.tan_alpha]);
        }
        out.extend(self.airborne);
        let u = &self.inputs;
        out.extend([u.tau_rear, u.tau_front, u.tau_steer]);
        out.extend(self.external_torque.to_array());
        for (_, rb) in self.sets.bodies.iter() {
            let p = rb.position();
            out.extend(p.translation.to_array());
            out.extend(p.rotation.to_array());
            out.extend(rb.linvel().to_array());
            out.extend(rb.angvel().to_array());
        }
        for mb in self.sets.multibody_joints.multibodies() {
            for link in mb.links() {
                out.extend(link.joint().coords().iter());
            }
            out.extend(mb.generalized_velocity().iter());
        }
        out
    }

    /// Whether `other` holds the same state bit for bit (NaN payloads and
    /// the sign of zero included).
    pub fn same_bits(&self, other: &State) -> bool {
        let (a, b) = (self.values(), other.values());
        a.len() == b.len()
            && a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits())
            && self.chatter == other.chatter
            && self.work == other.work
    }
}
