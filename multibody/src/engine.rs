//! The rapier world the machine runs on: f64, single-threaded, no sleeping,
//! no colliders, multibody joints with rapier's default joint damping
//! removed (docs/sources.md, engine notes: it drains wheel spin and spoils
//! gyroscopics).
//!
//! Public so that the physics checks can build small rigs (a gyroscope) on
//! exactly the integration settings the machine uses.

use rapier3d_f64::math::{Matrix, Rotation, Vector};
use rapier3d_f64::prelude::{
    BroadPhaseBvh, CCDSolver, ColliderSet, GenericJoint, ImpulseJointSet, IntegrationParameters,
    IslandManager, MassProperties, MultibodyJointHandle, MultibodyJointSet, NarrowPhase,
    PhysicsPipeline, RigidBodyBuilder, RigidBodyHandle, RigidBodySet, SoftBodySet,
};

/// Sweep budget of the symmetric eigensolver behind [`principal_frame`]
/// (a 3×3 tensor converges in well under ten; nalgebra's default is unbounded).
pub const EIGEN_MAX_ITERATIONS: usize = 200;
/// Iteration budget of the rotation extraction behind [`principal_frame`].
pub const ROTATION_MAX_ITERATIONS: usize = 200;
/// Largest ‖VᵀV − I‖ accepted of the principal axes V [-]: round-off of an
/// orthonormal 3×3 basis, far above what a converged solve leaves.
pub const ORTHONORMALITY_TOLERANCE: f64 = 1e-9;

/// Why a body's principal frame could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    /// The mass or a tensor entry is NaN or infinite.
    #[error("mass or inertia is not finite (mass {mass} kg)")]
    NotFinite {
        /// Mass [kg].
        mass: f64,
    },
    /// The symmetric eigensolver ran out of its budget.
    #[error("the principal moments did not converge in {iterations} sweeps")]
    EigenBudget {
        /// The budget [-].
        iterations: usize,
    },
    /// The principal axes came out non-orthonormal (the rotation extraction
    /// would not converge).
    #[error(
        "the principal axes are not orthonormal (error {error:e}) after {iterations} iterations"
    )]
    RotationBudget {
        /// The budget [-].
        iterations: usize,
        /// ‖VᵀV − I‖ left [-].
        error: f64,
    },
}

/// Principal moments [kg m²] and the rotation from principal to engine axes
/// of `inertia` [kg m²], with every iterative step on a budget: nalgebra's
/// `SymmetricEigen::new` and `UnitQuaternion::from_matrix` loop for ever on
/// tensors of 1e30 kg m² (issue 9).
pub fn principal_frame(
    mass: f64,
    inertia: Matrix,
) -> Result<([f64; 3], nalgebra::UnitQuaternion<f64>), FrameError> {
    use nalgebra as na;
    let c = inertia.to_cols_array();
    if !mass.is_finite() || c.iter().any(|x| !x.is_finite()) {
        return Err(FrameError::NotFinite { mass });
    }
    let m = na::Matrix3::from_column_slice(&c);
    let eig = na::SymmetricEigen::try_new(m, f64::EPSILON, EIGEN_MAX_ITERATIONS).ok_or(
        FrameError::EigenBudget {
            iterations: EIGEN_MAX_ITERATIONS,
        },
    )?;
    let mut v = eig.eigenvectors;
    if v.determinant() < 0.0 {
        v.column_mut(2).neg_mut();
    }
    let error = (v.transpose() * v - na::Matrix3::identity()).norm();
    if error.is_nan() || error > ORTHONORMALITY_TOLERANCE {
        return Err(FrameError::RotationBudget {
            iterations: ROTATION_MAX_ITERATIONS,
            error,
        });
    }
    let rot = na::Rotation3::from_matrix_eps(
        &v,
        f64::EPSILON,
        ROTATION_MAX_ITERATIONS,
        na::Rotation3::from_matrix_unchecked(v),
    );
    let p = eig.eigenvalues;
    Ok((
        [p[0], p[1], p[2]],
        na::UnitQuaternion::from_rotation_matrix(&rot),
    ))
}

/// Mass properties of a body with its mass centre at its origin: the
/// principal moments and frame from nalgebra's symmetric eigensolver (glam's
/// closed form loses ~1e-3 kg m² on near-degenerate tensors), on a budget.
/// A tensor [`principal_frame`] refuses gets the identity frame with the
/// diagonal as moments ([`crate::Machine::new`] refuses such bodies first).
pub fn mass_properties(mass: f64, inertia: Matrix) -> MassProperties {
    let (p, rot) = principal_frame(mass, inertia).unwrap_or_else(|_| {
        let d = [inertia.x_axis.x, inertia.y_axis.y, inertia.z_axis.z];
        (d, nalgebra::UnitQuaternion::identity())
    });
    let q = rot.quaternion();
    let rotation = rapier3d_f64::math::Rotation::from_xyzw(q.i, q.j, q.k, q.w);
    MassProperties::with_principal_inertia_frame(
        Vector::ZERO,
        mass,
        Vector::new(p[0].max(0.0), p[1].max(0.0), p[2].max(0.0)),
        rotation,
    )
}

/// Pose and velocity of one body, engine axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BodyState {
    /// Mass-centre position [m].
    pub position: Vector,
    /// Orientation from build axes [-].
    pub rotation: Rotation,
    /// Mass-centre velocity [m/s].
    pub linvel: Vector,
    /// Angular velocity [rad/s].
    pub angvel: Vector,
}

/// Everything of the world that evolves; cloning it is a snapshot.
#[derive(Clone, Default)]
pub struct Sets {
    /// Rigid bodies.
    pub bodies: RigidBodySet,
    /// Colliders (none: the tires do not use rapier's contacts).
    pub colliders: ColliderSet,
    /// Impulse joints (none in the machine; rigs may use them).
    pub impulse_joints: ImpulseJointSet,
    /// Multibody (reduced-coordinate) joints.
    pub multibody_joints: MultibodyJointSet,
    /// Island manager.
    pub islands: IslandManager,
    /// Broad phase.
    pub broad_phase: BroadPhaseBvh,
    /// Narrow phase.
    pub narrow_phase: NarrowPhase,
    /// Continuous collision detection (disabled).
    pub ccd: CCDSolver,
    /// Soft bodies (none).
    pub soft_bodies: SoftBodySet,
}

/// A rapier world with the crate's integration settings: the sets that
/// evolve and the stepper that advances them.
pub struct Engine {
    /// The world's state.
    pub sets: Sets,
    /// The pipeline, its settings and gravity.
    pub(crate) stepper: Stepper,
}

/// What advances a world and does not belong to its state: rapier's
/// pipeline (scratch buffers), the integration settings and gravity. The
/// machine keeps it beside its state ([`crate::machine::State`]), so that
/// cloning the state (a snapshot) copies the sets and nothing else.
pub(crate) struct Stepper {
    pipeline: PhysicsPipeline,
    params: IntegrationParameters,
    /// Gravity, engine axes [m/s²].
    pub(crate) gravity: Vector,
}

impl Stepper {
    /// A fresh pipeline with gravity `gravity` (engine axes) [m/s²] and
    /// `substeps` solver substeps per step.
    pub(crate) fn new(gravity: Vector, substeps: usize) -> Self {
        let params = IntegrationParameters {
            num_solver_iterations: substeps.max(1),
            // No CCD: nothing collides.
            max_ccd_substeps: 0,
            ..IntegrationParameters::default()
        };
        Self {
            pipeline: PhysicsPipeline::new(),
            params,
            gravity,
        }
    }

    /// Advance `s` by `dt` [s] with the forces currently set on its bodies.
    pub(crate) fn step(&mut self, s: &mut Sets, dt: f64) {
        self.params.dt = dt;
        self.pipeline.step(
            self.gravity,
            &self.params,
            &mut s.islands,
            &mut s.broad_phase,
            &mut s.narrow_phase,
            &mut s.bodies,
            &mut s.colliders,
            &mut s.impulse_joints,
            &mut s.multibody_joints,
            &mut s.soft_bodies,
            &mut s.ccd,
            &(),
            &(),
        );
    }
}

impl Engine {
    /// An empty world with gravity `gravity` (engine axes) [m/s²] and
    /// `substeps` solver substeps per step.
    pub fn new(gravity: Vector, substeps: usize) -> Self {
        Self {
            sets: Sets::default(),
            stepper: Stepper::new(gravity, substeps),
        }
    }

    /// Gravity, engine axes [m/s²].
    pub fn gravity(&self) -> Vector {
        self.stepper.gravity
    }

    /// Add a free rigid body with mass `mass` [kg] and inertia `inertia`
    /// about its mass centre (engine axes) [kg m²], its origin at its mass
    /// centre `centre` [m], axes aligned with the world's.
    pub fn add_body(&mut self, mass: f64, centre: Vector, inertia: Matrix) -> RigidBodyHandle {
        let rb = RigidBodyBuilder::dynamic()
            .translation(centre)
            .additional_mass_properties(mass_properties(mass, inertia))
            .can_sleep(false)
            .gyroscopic_forces_enabled(true)
            .build();
        let h = self.sets.bodies.insert(rb);
        // Populate the mass properties now rather than at the first step.
        self.sets.bodies[h].recompute_mass_properties_from_colliders(&self.sets.colliders);
        h
    }

    /// Add a fixed body at `position` [m] (a rig's base).
    pub fn add_fixed(&mut self, position: Vector) -> RigidBodyHandle {
        let rb = RigidBodyBuilder::fixed().translation(position).build();
        self.sets.bodies.insert(rb)
    }

    /// Join `child` to `parent` with a multibody (reduced-coordinate) joint.
    pub fn attach(
        &mut self,
        parent: RigidBodyHandle,
        child: RigidBodyHandle,
        joint: impl Into<GenericJoint>,
    ) -> Option<MultibodyJointHandle> {
        self.sets
            .multibody_joints
            .insert(parent, child, joint, true)
    }

    /// Join `child` to `parent` with an impulse (constraint) joint.
    pub fn attach_impulse(
        &mut self,
        parent: RigidBodyHandle,
        child: RigidBodyHandle,
        joint: impl Into<GenericJoint>,
    ) {
        self.sets.impulse_joints.insert(parent, child, joint, true);
    }

    /// Remove rapier's default damping from every multibody degree of freedom.
    pub fn remove_joint_damping(&mut self) {
        let handles: Vec<_> = self.sets.multibody_joints.iter().map(|(h, ..)| h).collect();
        for h in handles {
            if let Some((mb, _)) = self.sets.multibody_joints.get_mut(h) {
                mb.damping_mut().fill(0.0);
            }
        }
    }

    /// Advance the world by `dt` [s] with the forces currently set on the bodies.
    pub fn step(&mut self, dt: f64) {
        self.stepper.step(&mut self.sets, dt);
    }
}
