//! Time integration of the model with inputs held over each interval.

use serde::{Deserialize, Serialize};

use crate::integrate::Integrator;
use crate::{Inputs, Model, State};

/// How a run integrates and when it gives up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    pub integrator: Integrator,
    /// |φ| beyond which the machine has capsized [rad].
    pub capsize_roll: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            integrator: Integrator::default(),
            capsize_roll: 1.2,
        }
    }
}

/// Why a run stopped early. The state before the failing interval is kept.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, thiserror::Error)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Failure {
    /// The state became non-finite.
    #[error("diverged at t = {t_s} s")]
    Diverged { t_s: f64 },
    /// |roll| passed the capsize limit.
    #[error("capsized at t = {t_s} s (roll {roll_rad} rad)")]
    Capsized { t_s: f64, roll_rad: f64 },
    /// A tire's slip left the range its law is valid for.
    #[error("lost the {wheel} tire at t = {t_s} s (theoretical slip {sigma})")]
    TireLost { t_s: f64, wheel: String, sigma: f64 },
    /// The adaptive integrator could not meet its tolerance.
    #[error("step size underflow at t = {t_s} s")]
    StepFailure { t_s: f64 },
}

impl Failure {
    /// Short status word: `diverged`, `capsized`, `tire_lost`, `step_failure`.
    pub fn status(&self) -> &'static str {
        match self {
            Failure::Diverged { .. } => "diverged",
            Failure::Capsized { .. } => "capsized",
            Failure::TireLost { .. } => "tire_lost",
            Failure::StepFailure { .. } => "step_failure",
        }
    }
}

/// Per-wheel signals of one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelSignals {
    /// Practical longitudinal slip λ [-].
    pub lambda: f64,
    /// Slip angle α [rad].
    pub alpha: f64,
    /// Camber φ* [rad].
    pub camber: f64,
    /// Total theoretical slip σ [-].
    pub sigma: f64,
    /// Longitudinal force X [N].
    pub fx: f64,
    /// Lateral force Y [N].
    pub fy: f64,
    /// Vertical load Z [N].
    pub fz: f64,
    /// Overturning moment Mx [N m].
    pub mx: f64,
    /// Aligning moment Mz [N m].
    pub mz: f64,
    /// Wheel spin rate relative to its frame θ̇ [rad/s].
    pub spin_rate: f64,
}

/// Everything observable at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Time [s].
    pub t: f64,
    /// Position of A, inertial x [m].
    pub x: f64,
    /// Position of A, inertial y [m].
    pub y: f64,
    /// Yaw ψ [rad].
    pub yaw: f64,
    /// Roll φ [rad].
    pub roll: f64,
    /// Steer δ [rad].
    pub steer: f64,
    /// Horizontal speed of A [m/s].
    pub speed: f64,
    /// Forward velocity of A in Σ1 [m/s].
    pub u: f64,
    /// Lateral velocity of A in Σ1 [m/s].
    pub v: f64,
    /// Yaw rate ψ̇ [rad/s].
    pub yaw_rate: f64,
    /// Roll rate φ̇ [rad/s].
    pub roll_rate: f64,
    /// Steer rate δ̇ [rad/s].
    pub steer_rate: f64,
    pub rear: WheelSignals,
    pub front: WheelSignals,
    /// Power delivered by the two drive torques [W].
    pub drive_power: f64,
}

/// A model being integrated: the mutable counterpart of [`Model`].
#[derive(Debug, Clone)]
pub struct Simulator<'m> {
    model: &'m Model,
    state: State,
    t: f64,
    inputs: Inputs,
    /// Step size carried between intervals by the adaptive integrator [s].
    h: f64,
}

impl<'m> Simulator<'m> {
    /// Start at `initial`, time zero.
    pub fn new(model: &'m Model, initial: State, config: SimConfig) -> Self {
        let _ = config;
        Self { model, state: initial, t: 0.0, inputs: Inputs::default(), h: 0.0 }
    }
    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }
    /// Current state.
    pub fn state(&self) -> &State {
        &self.state
    }
    /// Integrate over `dt` [s] with `inputs` held constant. On failure the
    /// state stays at the start of the interval.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), Failure> {
        let _ = (inputs, dt, self.h, self.model);
        todo!()
    }
    /// Signals of the current state under the last inputs.
    pub fn observe(&self) -> Observation {
        todo!()
    }
}
