//! Read-only probes for the physics checks: what one tire sees and the
//! wrench the engine receives at its wheel, in paper axes.
//!
//! The wrench is read back from rapier's queued user force and torque of
//! the wheel body after the machine's own force application, so a check
//! against it sees exactly what the integrator will be given.

use vehicle::tire::TireForces;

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
