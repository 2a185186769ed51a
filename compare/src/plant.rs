//! The interface both models present to a run, and the symbolic model's
//! implementation of it.

use serde::{Deserialize, Serialize};
use symbolic::coords::{DELTA, PHI, PSI};
use symbolic::sim::{Failure, Observation, SimConfig, Simulator};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Inputs, Model, State};

use crate::manoeuvre::Initial;

/// Why a plant could not advance: its status word, when, and why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, thiserror::Error)]
#[error("{status} at t = {} s: {message}", vehicle::fmt_value(*.t_s))]
pub struct RunFailure {
    /// Short status word, e.g. `capsized`, `diverged`, `tire_lost`.
    pub status: String,
    /// Time of the failure [s].
    pub t_s: f64,
    /// Human-readable explanation.
    pub message: String,
}

impl From<Failure> for RunFailure {
    fn from(f: Failure) -> Self {
        let t_s = match &f {
            Failure::Diverged { t_s }
            | Failure::Capsized { t_s, .. }
            | Failure::TireLost { t_s, .. }
            | Failure::StepFailure { t_s, .. } => *t_s,
        };
        Self {
            status: f.status().to_string(),
            t_s,
            message: f.to_string(),
        }
    }
}

/// A model that a run can drive: observe the present, advance with inputs
/// held constant. Both the symbolic and the multibody model implement it.
pub trait Plant {
    /// Signals of the current instant, under the inputs of the last
    /// [`advance`](Plant::advance) (zero inputs before the first).
    fn observe(&self) -> Observation;

    /// Integrate over `dt` [s] with `inputs` held. On failure the plant
    /// stays at the start of the interval.
    fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure>;

    /// The symbolic model's state, for plants that have one (balances are
    /// evaluated on it); `None` otherwise.
    fn symbolic_state(&self) -> Option<State> {
        None
    }

    /// Names of the plant's own signals beyond the common observation
    /// (with units in the name, e.g. `fork_travel_m`).
    fn extra_columns(&self) -> Vec<&'static str> {
        Vec::new()
    }

    /// Values of [`extra_columns`](Plant::extra_columns) now, in that order.
    fn extra_signals(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Adjustments the plant made to the user's data when it was built, one
    /// sentence each with the amounts (never silent); empty by default.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// Total drive torque that holds straight running at `speed_mps` [m/s]
    /// with the drive split `front_split` [-], if the plant knows it [N m].
    fn cruise_drive_torque(&self, speed_mps: f64, front_split: f64) -> Option<f64> {
        let _ = (speed_mps, front_split);
        None
    }
}

impl Plant for Simulator<'_> {
    fn observe(&self) -> Observation {
        Simulator::observe(self)
    }

    fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure> {
        Simulator::advance(self, inputs, dt).map_err(RunFailure::from)
    }

    fn symbolic_state(&self) -> Option<State> {
        Some(*self.state())
    }

    fn cruise_drive_torque(&self, speed_mps: f64, front_split: f64) -> Option<f64> {
        let target = TrimTarget {
            speed: speed_mps,
            yaw_rate: 0.0,
            front_split,
        };
        solve(self.model(), &target)
            .ok()
            .map(|t| t.inputs.tau_rear + t.inputs.tau_front)
    }
}

/// The symbolic state of a manoeuvre's running start: straight running at
/// the initial speed, with the initial roll, steer and yaw rate set.
pub fn initial_state(model: &Model, initial: &Initial) -> State {
    let mut s = model.straight_running(initial.speed_mps);
    s.q[PHI] = initial.roll_rad;
    s.q[DELTA] = initial.steer_rad;
    s.qd[PSI] = initial.yaw_rate_radps;
    s
}

/// A symbolic simulator at a manoeuvre's running start, time zero.
pub fn symbolic_plant<'m>(model: &'m Model, initial: &Initial, config: SimConfig) -> Simulator<'m> {
    Simulator::new(model, initial_state(model, initial), config)
}
