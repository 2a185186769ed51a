//! The machine: an immutable [`Description`] (shared, fixed after build) and
//! a plain-data [`State`] (cloned for a snapshot), stepped by rapier's pipeline.
//!
//! Files by topic: `description` and `state` the two halves, `coords` the
//! joint-space reads and writes, `tires` one tire's contact and law,
//! `forces` the applied wrench, `implicit` the slip damper stepped
//! implicitly, `step` the interval and its checks,
//! `budget` the work budget, `probe` the test probes and kicks, `view` the
//! observation and energies, `scene` the parts for a 3D view.

mod budget;
mod coords;
mod description;
mod forces;
mod implicit;
mod probe;
mod scene;
mod state;
mod step;
mod tires;
mod view;

use std::sync::Arc;

use vehicle::Vehicle;

pub use description::Description;
pub use state::{State, Work};

use crate::axes::to_engine;
use crate::bodies::Split;
use crate::config::Config;
use crate::engine::{Sets, Stepper};
use crate::error::BuildError;
use crate::layout::Layout;
use crate::suspension::Suspensions;

/// Largest body speed before a run counts as diverged [m/s].
pub const DIVERGENCE_SPEED_MPS: f64 = 300.0;
/// Largest body angular rate before a run counts as diverged [rad/s].
pub const DIVERGENCE_RATE_RADPS: f64 = 2000.0;
/// Compression within this of the travel counts as bottomed [m].
pub const BOTTOMING_MARGIN_M: f64 = 1e-4;

/// Why a state cannot be restored into a machine.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the state has {state_bodies} bodies and {state_dofs} joint DOFs, the machine {bodies} and {dofs}: a state restores only into a machine of its own description"
)]
pub struct RestoreError {
    /// Bodies of the state's world [-].
    pub state_bodies: usize,
    /// Generalized DOFs of the state's multibody [-].
    pub state_dofs: usize,
    /// Bodies of the machine [-].
    pub bodies: usize,
    /// Generalized DOFs of the machine [-].
    pub dofs: usize,
}

/// The multibody motorcycle: its description, its state, and the pipeline
/// that steps the state.
pub struct Machine {
    /// What the machine is; shared by every machine built from it.
    pub(crate) desc: Arc<Description>,
    /// What changes as it runs.
    pub(crate) state: State,
    /// rapier's pipeline and settings: not state (it carries scratch space
    /// only), rebuilt with every fresh world.
    pub(crate) stepper: Stepper,
}

impl Machine {
    /// Build the machine of a validated vehicle (with a `[multibody]`
    /// section) for a configuration, standing still in its static
    /// configuration at t = 0.
    pub fn new(vehicle: &Vehicle, config: &Config) -> Result<Self, BuildError> {
        Ok(Self::from_description(Arc::new(Description::new(
            vehicle, config,
        )?)))
    }

    /// A machine of `desc` (shared, not copied), standing still in its static
    /// configuration at t = 0.
    pub fn from_description(desc: Arc<Description>) -> Self {
        // An empty world until `set_straight_running` builds the machine's.
        let mut m = Self {
            state: State::at_start(Sets::default()),
            stepper: Stepper::new(desc.gravity, desc.config.substeps),
            desc,
        };
        m.set_straight_running(0.0);
        m
    }

    /// The description the machine was built from.
    pub fn description(&self) -> &Arc<Description> {
        &self.desc
    }

    /// The state now (clone it for a snapshot).
    pub fn state(&self) -> &State {
        &self.state
    }

    /// Put the machine back in `state`, taken from this machine or one of the
    /// same description; a state of another world is refused.
    pub fn restore(&mut self, state: State) -> Result<(), RestoreError> {
        let dofs = |s: &State| {
            s.sets
                .multibody_joints
                .multibodies()
                .map(|mb| mb.ndofs())
                .sum::<usize>()
        };
        let e = RestoreError {
            state_bodies: state.sets.bodies.len(),
            state_dofs: dofs(&state),
            bodies: self.state.sets.bodies.len(),
            dofs: dofs(&self.state),
        };
        if (e.state_bodies, e.state_dofs) != (e.bodies, e.dofs) {
            return Err(e);
        }
        self.state = state;
        Ok(())
    }

    /// The configuration in force (after the equivalence overrides).
    pub fn config(&self) -> &Config {
        &self.desc.config
    }

    /// The mass split the machine was built from (paper axes).
    pub fn split(&self) -> &Split {
        &self.desc.split
    }

    /// The static layout (paper axes, relative to A).
    pub fn layout(&self) -> &Layout {
        &self.desc.layout
    }

    /// The suspension laws and their static sags.
    pub fn suspensions(&self) -> &Suspensions {
        &self.desc.susp
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.state.t
    }

    /// Restart at t = 0: upright, straight, at `speed` [m/s] along the
    /// paper's x, wheels rolling without slip (θ̇ = −speed / R), suspension
    /// at its static sag (within its travel), tire states relaxed to zero,
    /// in a fresh world (and a fresh pipeline).
    pub fn set_straight_running(&mut self, speed: f64) {
        let (engine, rig) = self.desc.world();
        debug_assert_eq!(
            rig, self.desc.rig,
            "a fresh world has the description's handles"
        );
        let external_torque = self.state.external_torque;
        self.state = State::at_start(engine.sets);
        self.state.external_torque = external_torque;
        self.stepper = engine.stepper;
        let (susp, rig) = (&self.desc.susp, self.desc.rig);
        let fork = susp.fork.start() - susp.fork.sag;
        let swing = (susp.swingarm.start() - susp.swingarm.sag) / susp.lever;
        self.set_coords(&[(rig.fork_dof, fork), (rig.swingarm_dof, swing)]);
        let rear = -speed / self.desc.tires[0].radius;
        let front = -speed / self.desc.tires[1].radius;
        let ratio = self.desc.vehicle.flywheels.rear.ratio;
        let (r, f) = (rig.rear_spin.index, rig.front_spin.index);
        let fly = rig.flywheel_dof.map(|d| d.index);
        let mut v = self.multibody_mut().generalized_velocity_mut();
        v.fill(0.0);
        // The free root's first generalized velocity is its mass centre's
        // velocity along the engine's x (the paper's x).
        v[0] = speed;
        v[r] = rear;
        v[f] = front;
        if let Some(i) = fly {
            v[i] = ratio * rear;
        }
    }

    /// Apply a constant external torque to the main frame, paper axes [N m]
    /// (for conservation checks; zero by default).
    pub fn set_external_torque(&mut self, torque: [f64; 3]) {
        self.state.external_torque = to_engine(torque);
    }
}
