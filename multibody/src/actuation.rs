//! The rider's torques, the steering damper, the suspension forces and the
//! drag, applied to the bodies as forces and equal-and-opposite pairs.

use rapier3d_f64::math::Vector;
use rapier3d_f64::prelude::{RigidBodyHandle, RigidBodySet};
use serde::{Deserialize, Serialize};

/// The rider's inputs, held over an interval [N m].
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Rear wheel drive torque τwr (> 0 drives forward), between the rear
    /// wheel and the swingarm [N m].
    pub tau_rear: f64,
    /// Front wheel drive torque τwf (hub motor), between the front wheel and
    /// the fork sliders [N m].
    pub tau_front: f64,
    /// Steering torque τ (> 0 turns right), between the steering head and
    /// the main frame [N m].
    pub tau_steer: f64,
}

/// Apply torque `torque` [N m] to `on` and its reaction to `reaction`.
pub fn torque_pair(
    bodies: &mut RigidBodySet,
    on: RigidBodyHandle,
    reaction: RigidBodyHandle,
    torque: Vector,
) {
    bodies[on].add_torque(torque, false);
    bodies[reaction].add_torque(-torque, false);
}

/// Apply force `force` [N] at world point `point` [m] to `on`, and its
/// reaction at the same point to `reaction`.
pub fn force_pair(
    bodies: &mut RigidBodySet,
    on: RigidBodyHandle,
    reaction: RigidBodyHandle,
    force: Vector,
    point: Vector,
) {
    bodies[on].add_force_at_point(force, point, false);
    bodies[reaction].add_force_at_point(-force, point, false);
}

/// Aerodynamic drag −½ ρ CdA |v| v on the horizontal part of the velocity
/// `velocity` [m/s] of the centre of pressure, for air density `density`
/// [kg/m³] and drag area `area` [m²]; the engine's z is up [N].
pub fn drag(density: f64, area: f64, velocity: Vector) -> Vector {
    let v = Vector::new(velocity.x, velocity.y, 0.0);
    -v * (0.5 * density * area * v.length())
}

impl Inputs {
    /// The drive torque `total` [N m] split by the front share `front_split`
    /// ξ [-]: ((1 − ξ) τ, ξ τ) on the rear and front wheels, no steering torque.
    pub fn drive(total: f64, front_split: f64) -> Self {
        let (tau_rear, tau_front) = vehicle::split_drive(total, front_split);
        Self {
            tau_rear,
            tau_front,
            tau_steer: 0.0,
        }
    }
}
