//! The bodies and joints of the machine as one rapier multibody.
//!
//! Tree (reduced coordinates, root free: 6 DOF):
//! main frame ─ swingarm pivot (revolute) ─ swingarm ─ rear axle (revolute) ─ rear wheel
//!            ─ engine flywheel (revolute, geared to the rear wheel by a DOF coupling)
//!            ─ rider (fixed, when a body of its own)
//!            ─ steering axis (revolute) ─ steering head ─ fork (prismatic along
//!              the steering axis) ─ sliders ─ front axle (revolute) ─ front wheel.
//!
//! Multibody rather than impulse joints, by measurement (`tests/gyroscope.rs`):
//! gyroscope precession error 0.27 % against 0.68 % for impulse joints, and
//! angular momentum of a free chassis with a spinning wheel under a couple
//! kept 80× better; joints are exact (no constraint drift) and the flywheel
//! gear is a multibody DOF coupling. Every joint coordinate is zero in the static configuration
//! and follows the paper's signs: steer δ about the steering axis pointing
//! down, wheel spin θ about the axle pointing right (θ̇ < 0 rolling forward),
//! suspensions positive in compression. With the suspension locked the pivot
//! and the fork are fixed joints at the static sag; in the equivalence
//! configuration the swingarm and the sliders are no links at all: the
//! split welds them into the main frame and the steering head
//! ([`crate::bodies::split_welded`]), whose bodies then carry the axles (5
//! links for 9 DOF instead of 7).

use rapier3d_f64::math::Vector;
use rapier3d_f64::prelude::{
    FixedJointBuilder, MultibodyDofCoupling, MultibodyIndex, PrismaticJointBuilder,
    RevoluteJointBuilder, RigidBodyHandle,
};

use crate::axes::V3;
use crate::axes::{tensor_to_engine, to_engine};
use crate::bodies::{Part, Split};
use crate::engine::Engine;
use crate::layout::Layout;
use crate::suspension::Suspensions;

/// Spatial index of a joint's free rotation (revolute: about the joint axis).
const ANGULAR_X: usize = 3;
/// Spatial index of a joint's free translation (prismatic: along the axis).
const LINEAR_X: usize = 0;

/// One joint degree of freedom: its link, spatial axis and place in the
/// generalized vectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dof {
    /// Multibody link id of the child body.
    pub link: usize,
    /// Spatial axis of the coordinate in the joint's coords.
    pub axis: usize,
    /// Index in the multibody's generalized velocity vector.
    pub index: usize,
}

/// Handles of the machine's bodies and its joint DOFs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rig {
    /// Main frame (the multibody's free root).
    pub main_frame: RigidBodyHandle,
    /// Rider, when a body of its own.
    pub rider: Option<RigidBodyHandle>,
    /// Swingarm (None when welded into the main frame).
    pub swingarm: Option<RigidBodyHandle>,
    /// Rear wheel.
    pub rear_wheel: RigidBodyHandle,
    /// Engine flywheel rotor, when the vehicle has one.
    pub flywheel: Option<RigidBodyHandle>,
    /// Steering head with stanchions.
    pub steering_head: RigidBodyHandle,
    /// Fork sliders (None when welded into the steering head).
    pub sliders: Option<RigidBodyHandle>,
    /// Front wheel.
    pub front_wheel: RigidBodyHandle,
    /// The multibody holding them all.
    pub multibody: MultibodyIndex,
    /// Swingarm rotation, axle up [rad] (None when locked).
    pub swingarm_dof: Option<Dof>,
    /// Rear wheel spin relative to the swingarm [rad].
    pub rear_spin: Dof,
    /// Flywheel rotation relative to the main frame [rad].
    pub flywheel_dof: Option<Dof>,
    /// Steer δ [rad].
    pub steer: Dof,
    /// Fork compression offset from the sag [m] (None when locked).
    pub fork_dof: Option<Dof>,
    /// Front wheel spin relative to the sliders [rad].
    pub front_spin: Dof,
}

impl Rig {
    /// The name of body `h` in messages (`main frame`, `rear wheel`, ...).
    pub fn body_name(&self, h: RigidBodyHandle) -> &'static str {
        let named = [
            (Some(self.main_frame), "main frame"),
            (self.rider, "rider"),
            (self.swingarm, "swingarm"),
            (Some(self.rear_wheel), "rear wheel"),
            (self.flywheel, "flywheel"),
            (Some(self.steering_head), "steering head"),
            (self.sliders, "fork sliders"),
            (Some(self.front_wheel), "front wheel"),
        ];
        named
            .into_iter()
            .find(|(b, _)| *b == Some(h))
            .map_or("body", |(_, n)| n)
    }

    /// The body the rear axle turns in: the swingarm, or the main frame it
    /// is welded into.
    pub fn rear_carrier(&self) -> RigidBodyHandle {
        self.swingarm.unwrap_or(self.main_frame)
    }

    /// The body the front axle turns in: the sliders, or the steering head
    /// they are welded into.
    pub fn front_carrier(&self) -> RigidBodyHandle {
        self.sliders.unwrap_or(self.steering_head)
    }
}

fn add(engine: &mut Engine, p: &Part) -> RigidBodyHandle {
    engine.add_body(p.mass, to_engine(p.centre), tensor_to_engine(p.inertia))
}

fn rel(point: V3, centre: V3) -> Vector {
    to_engine(point) - to_engine(centre)
}

/// Build the machine in its static configuration; with `split.welded`
/// (`Config::weld_locked_parts`) without swingarm and slider links, else
/// with `locked` the pivot and the fork fixed joints at the static sag.
/// `ratio` is the rear flywheel's gear ratio [-].
pub fn build(
    engine: &mut Engine,
    split: &Split,
    layout: &Layout,
    susp: &Suspensions,
    locked: bool,
    ratio: f64,
) -> Rig {
    let right = to_engine([0.0, 1.0, 0.0]);
    let down_axis = to_engine(layout.steer_axis_down);
    let main = add(engine, &split.main_frame);
    let m_c = split.main_frame.centre;

    // Rear: swingarm, wheel, flywheel, rider.
    let lever = susp.lever;
    let sw = &susp.swingarm;
    let swingarm = (!split.welded).then(|| {
        let swingarm = add(engine, &split.swingarm);
        let s_c = split.swingarm.centre;
        if locked {
            let j = FixedJointBuilder::new()
                .local_anchor1(rel(layout.pivot, m_c))
                .local_anchor2(rel(layout.pivot, s_c));
            engine.attach(main, swingarm, j);
        } else {
            // Axle up is a positive rotation about the paper's left (−y) axis.
            let j = RevoluteJointBuilder::new(-right)
                .local_anchor1(rel(layout.pivot, m_c))
                .local_anchor2(rel(layout.pivot, s_c))
                .limits([-sw.sag / lever, (sw.travel - sw.sag) / lever]);
            engine.attach(main, swingarm, j);
        }
        swingarm
    });
    let (rear_carrier, rc_c) = match swingarm {
        Some(h) => (h, split.swingarm.centre),
        None => (main, m_c),
    };
    let rear_wheel = add(engine, &split.rear_wheel);
    let j = RevoluteJointBuilder::new(right)
        .local_anchor1(rel(layout.rear_axle, rc_c))
        .local_anchor2(Vector::ZERO);
    engine.attach(rear_carrier, rear_wheel, j);
    let flywheel = split.flywheel.map(|f| {
        let h = add(engine, &f);
        let j = RevoluteJointBuilder::new(right)
            .local_anchor1(rel(f.centre, m_c))
            .local_anchor2(Vector::ZERO);
        engine.attach(main, h, j);
        h
    });
    let rider = split.rider.map(|r| {
        let h = add(engine, &r);
        let j = FixedJointBuilder::new()
            .local_anchor1(rel(r.centre, m_c))
            .local_anchor2(Vector::ZERO);
        engine.attach(main, h, j);
        h
    });

    // Front: steering head, fork sliders, wheel.
    let head = add(engine, &split.steering_head);
    let h_c = split.steering_head.centre;
    let j = RevoluteJointBuilder::new(down_axis)
        .local_anchor1(rel(layout.steer_point, m_c))
        .local_anchor2(rel(layout.steer_point, h_c));
    engine.attach(main, head, j);
    let fk = &susp.fork;
    let sliders = (!split.welded).then(|| {
        let sliders = add(engine, &split.sliders);
        let sl_c = split.sliders.centre;
        if locked {
            let j = FixedJointBuilder::new()
                .local_anchor1(rel(sl_c, h_c))
                .local_anchor2(Vector::ZERO);
            engine.attach(head, sliders, j);
        } else {
            let j = PrismaticJointBuilder::new(-down_axis)
                .local_anchor1(rel(sl_c, h_c))
                .local_anchor2(Vector::ZERO)
                .limits([-fk.sag, fk.travel - fk.sag]);
            engine.attach(head, sliders, j);
        }
        sliders
    });
    let (front_carrier, fc_c) = match sliders {
        Some(h) => (h, split.sliders.centre),
        None => (head, h_c),
    };
    let front_wheel = add(engine, &split.front_wheel);
    let j = RevoluteJointBuilder::new(right)
        .local_anchor1(rel(layout.front_axle, fc_c))
        .local_anchor2(Vector::ZERO);
    engine.attach(front_carrier, front_wheel, j);

    engine.remove_joint_damping();
    let mbs = &mut engine.sets.multibody_joints;
    let multibody = mbs.rigid_body_link(main).expect("root link").multibody;
    let dof = |mbs: &rapier3d_f64::prelude::MultibodyJointSet, h: RigidBodyHandle, axis: usize| {
        let id = mbs.rigid_body_link(h).expect("machine link").id;
        let mb = mbs.get_multibody(multibody).expect("machine multibody");
        Dof {
            link: id,
            axis,
            index: mb.link(id).expect("link").assembly_id(),
        }
    };
    let rear_spin = dof(mbs, rear_wheel, ANGULAR_X);
    let flywheel_dof = flywheel.map(|h| dof(mbs, h, ANGULAR_X));
    let rig = Rig {
        main_frame: main,
        rider,
        swingarm,
        rear_wheel,
        flywheel,
        steering_head: head,
        sliders,
        front_wheel,
        multibody,
        swingarm_dof: swingarm.filter(|_| !locked).map(|h| dof(mbs, h, ANGULAR_X)),
        rear_spin,
        flywheel_dof,
        steer: dof(mbs, head, ANGULAR_X),
        fork_dof: sliders.filter(|_| !locked).map(|h| dof(mbs, h, LINEAR_X)),
        front_spin: dof(mbs, front_wheel, ANGULAR_X),
    };
    if let Some(fd) = flywheel_dof {
        let mb = mbs.get_multibody_mut(multibody).expect("machine multibody");
        mb.add_dof_coupling(MultibodyDofCoupling {
            link1: rear_spin.link,
            dof1: 0,
            axis1: rear_spin.axis,
            link2: fd.link,
            dof2: 0,
            axis2: fd.axis,
            coeff: ratio,
            offset: 0.0,
        });
    }
    // The free root starts at the identity pose: take the main frame's.
    let sets = &mut engine.sets;
    let mb = sets
        .multibody_joints
        .get_multibody_mut(multibody)
        .expect("machine multibody");
    mb.forward_kinematics(&sets.bodies, true);
    mb.update_rigid_bodies(&mut sets.bodies, true);
    rig
}
