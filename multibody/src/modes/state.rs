//! The reduced state of straight running: every coordinate of the machine
//! except the cyclic ones (position X, Y, heading ψ, wheel and flywheel spin
//! angles), velocities in the heading frame. Get it from a machine, and set
//! a machine to it (X = Y = ψ = 0, spin angles as in a base snapshot).

use rapier3d_f64::math::{Rotation, Vector};
use serde::{Deserialize, Serialize};

use crate::attitude::attitude;
use crate::axes::{to_engine, to_paper};
use crate::engine::{Sets, Stepper};
use crate::machine::Machine;
use crate::slip::SlipState;

/// One component of the reduced state (paper axes and signs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Component {
    /// Height of the main frame's mass centre above z = 0 [m].
    Height,
    /// Roll φ of the main frame [rad].
    Roll,
    /// Pitch μ of the main frame (nose up > 0) [rad].
    Pitch,
    /// Steer δ [rad].
    Steer,
    /// Fork joint coordinate (compression from the sag) [m].
    Fork,
    /// Swingarm joint rotation (axle up) [rad].
    Swingarm,
    /// Forward velocity of the main frame's mass centre, heading frame [m/s].
    U,
    /// Lateral velocity (right), heading frame [m/s].
    V,
    /// Vertical velocity (down), heading frame [m/s].
    W,
    /// Main-frame angular velocity about the heading frame's x [rad/s].
    RollRate,
    /// About the heading frame's y [rad/s].
    PitchRate,
    /// About the vertical (down) [rad/s].
    YawRate,
    /// Steer rate δ̇ [rad/s].
    SteerRate,
    /// Fork rate [m/s].
    ForkRate,
    /// Swingarm rate [rad/s].
    SwingarmRate,
    /// Rear spin rate relative to the swingarm θ̇r [rad/s].
    RearSpin,
    /// Front spin rate relative to the sliders θ̇f [rad/s].
    FrontSpin,
    /// Relaxed rear longitudinal slip λ [-].
    RearLambda,
    /// Relaxed rear tan α [-].
    RearTanAlpha,
    /// Relaxed front longitudinal slip λ [-].
    FrontLambda,
    /// Relaxed front tan α [-].
    FrontTanAlpha,
}

impl Component {
    /// True for the components that change sign under the machine's
    /// left-right mirror (the lateral, out-of-plane motion).
    pub fn is_lateral(self) -> bool {
        use Component::*;
        matches!(
            self,
            Roll | Steer | V | RollRate | YawRate | SteerRate | RearTanAlpha | FrontTanAlpha
        )
    }
}

/// Which components a machine has (suspension free, relaxation on).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct StateLayout {
    /// The components, in order.
    pub components: Vec<Component>,
}

impl StateLayout {
    /// The layout of a machine's configuration.
    pub fn of(m: &Machine) -> Self {
        use Component::*;
        let free = m.desc.rig.fork_dof.is_some();
        let mut c = vec![Height, Roll, Pitch, Steer];
        if free {
            c.extend([Fork, Swingarm]);
        }
        c.extend([U, V, W, RollRate, PitchRate, YawRate, SteerRate]);
        if free {
            c.extend([ForkRate, SwingarmRate]);
        }
        c.extend([RearSpin, FrontSpin]);
        if m.desc.config.relaxation {
            c.extend([RearLambda, RearTanAlpha, FrontLambda, FrontTanAlpha]);
        }
        Self { components: c }
    }

    /// Number of components.
    pub fn len(&self) -> usize {
        self.components.len()
    }

    /// True when empty (never for a machine).
    pub fn is_empty(&self) -> bool {
        self.components.is_empty()
    }

    /// Index of a component, if present.
    pub fn index(&self, c: Component) -> Option<usize> {
        self.components.iter().position(|&k| k == c)
    }
}

/// Engine rotation of yaw ψ (paper, about z down) [rad].
fn yaw_rotation(yaw: f64) -> Rotation {
    Rotation::from_rotation_z(-yaw)
}

/// The machine's reduced state in `layout`.
pub fn get(m: &Machine, layout: &StateLayout) -> Vec<f64> {
    use Component::*;
    let main = m.body(m.desc.rig.main_frame);
    let (yaw, roll, pitch) = attitude(main.rotation);
    let back = yaw_rotation(yaw).inverse();
    let vel = to_paper(back * main.linvel);
    let ang = to_paper(back * main.angvel);
    let coord = |d: Option<crate::joints::Dof>| d.map_or(0.0, |d| m.coord(d));
    let rate = |d: Option<crate::joints::Dof>| d.map_or(0.0, |d| m.rate(d));
    layout
        .components
        .iter()
        .map(|c| match c {
            Height => main.position.z,
            Roll => roll,
            Pitch => pitch,
            Steer => m.coord(m.desc.rig.steer),
            Fork => coord(m.desc.rig.fork_dof),
            Swingarm => coord(m.desc.rig.swingarm_dof),
            U => vel[0],
            V => vel[1],
            W => vel[2],
            RollRate => ang[0],
            PitchRate => ang[1],
            YawRate => ang[2],
            SteerRate => m.rate(m.desc.rig.steer),
            ForkRate => rate(m.desc.rig.fork_dof),
            SwingarmRate => rate(m.desc.rig.swingarm_dof),
            RearSpin => m.rate(m.desc.rig.rear_spin),
            FrontSpin => m.rate(m.desc.rig.front_spin),
            RearLambda => m.state.slips[0].lambda,
            RearTanAlpha => m.state.slips[0].tan_alpha,
            FrontLambda => m.state.slips[1].lambda,
            FrontTanAlpha => m.state.slips[1].tan_alpha,
        })
        .collect()
}

/// Set the machine to the reduced state `z` (in `layout`): the world is a
/// copy of `base` (a fresh pipeline, so every evaluation starts alike) with
/// the main frame at X = Y = 0, ψ = 0, the joint coordinates and every
/// generalized velocity from `z`, the flywheel geared to the rear wheel.
pub fn set(m: &mut Machine, base: &Sets, layout: &StateLayout, z: &[f64]) {
    use Component::*;
    let get = |c: Component| layout.index(c).map_or(0.0, |i| z[i]);
    m.stepper = Stepper::new(m.desc.gravity, m.desc.config.substeps);
    m.state.sets = base.clone();
    let rig = m.desc.rig;
    m.set_coords(&[
        (Some(rig.steer), get(Steer)),
        (rig.fork_dof, get(Fork)),
        (rig.swingarm_dof, get(Swingarm)),
    ]);
    // Root pose: R = Rz(0) Rx(φ) Ry(μ) in paper axes, which is Rx(φ) Ry(−μ)
    // in the engine's (a half turn about x apart).
    let rotation = Rotation::from_rotation_x(get(Roll)) * Rotation::from_rotation_y(-get(Pitch));
    let main = rig.main_frame;
    let mut pose = *m.state.sets.bodies[main].position();
    pose.translation = Vector::new(0.0, 0.0, get(Height));
    pose.rotation = rotation;
    m.state.sets.bodies[main].set_position(pose, false);
    {
        let sets = &mut m.state.sets;
        let mb = sets
            .multibody_joints
            .get_multibody_mut(rig.multibody)
            .expect("machine multibody");
        mb.forward_kinematics(&sets.bodies, true);
        mb.update_rigid_bodies(&mut sets.bodies, true);
    }
    let lin = to_engine([get(U), get(V), get(W)]);
    let ang = to_engine([get(RollRate), get(PitchRate), get(YawRate)]);
    let ratio = m.desc.vehicle.flywheels.rear.ratio;
    let mut v = m.multibody_mut().generalized_velocity_mut();
    for k in 0..3 {
        v[k] = lin[k];
        v[3 + k] = ang[k];
    }
    v[rig.steer.index] = get(SteerRate);
    if let Some(d) = rig.fork_dof {
        v[d.index] = get(ForkRate);
    }
    if let Some(d) = rig.swingarm_dof {
        v[d.index] = get(SwingarmRate);
    }
    v[rig.rear_spin.index] = get(RearSpin);
    v[rig.front_spin.index] = get(FrontSpin);
    if let Some(d) = rig.flywheel_dof {
        v[d.index] = ratio * get(RearSpin);
    }
    {
        let sets = &mut m.state.sets;
        let mb = sets
            .multibody_joints
            .get_multibody_mut(rig.multibody)
            .expect("machine multibody");
        mb.forward_kinematics(&sets.bodies, false);
        mb.update_rigid_bodies(&mut sets.bodies, true);
    }
    if m.desc.config.relaxation {
        m.state.slips = [
            SlipState {
                lambda: get(RearLambda),
                tan_alpha: get(RearTanAlpha),
            },
            SlipState {
                lambda: get(FrontLambda),
                tan_alpha: get(FrontTanAlpha),
            },
        ];
    }
    m.state.t = 0.0;
    m.state.airborne = [0.0; 2];
}
