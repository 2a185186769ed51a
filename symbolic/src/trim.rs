//! Steady turning: the trim for a speed, a yaw rate and a drive split.

use serde::{Deserialize, Serialize};

use crate::balance::Balance;
use crate::sim::WheelSignals;
use crate::{Inputs, Model, State};

/// What the steady turn must achieve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrimTarget {
    /// Horizontal speed of A [m/s].
    pub speed: f64,
    /// Yaw rate ψ̇ [rad/s], positive turning right.
    pub yaw_rate: f64,
    /// Front share ξ of the total drive torque [-].
    pub front_split: f64,
}

/// A solved steady turn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trim {
    pub target: TrimTarget,
    /// The steady state (X = Y = ψ = θ = 0).
    pub state: State,
    /// The inputs holding it.
    pub inputs: Inputs,
    /// Roll φ [rad].
    pub roll: f64,
    /// Steer δ [rad].
    pub steer: f64,
    /// Sideslip of A, atan(v/u) [rad].
    pub sideslip: f64,
    /// Turn radius of A, speed / yaw rate [m].
    pub radius: f64,
    pub rear: WheelSignals,
    pub front: WheelSignals,
    /// Power of the drive torques [W].
    pub drive_power: f64,
    /// Newton–Euler balances at the trim (eqs. 29–31).
    pub balance: Balance,
    /// Newton iterations used.
    pub iterations: usize,
    /// Final residual norm of the equations of motion.
    pub residual: f64,
}

/// Why a trim was not found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrimError {
    #[error("trim target {field} = {value} is invalid: {rule}")]
    Invalid { field: &'static str, value: f64, rule: &'static str },
    #[error("Newton did not converge in {iterations} iterations (residual {residual})")]
    NoConvergence { iterations: usize, residual: f64 },
}

/// Solve the steady turn by Newton with exact (AD) Jacobians.
pub fn solve(model: &Model, target: &TrimTarget) -> Result<Trim, TrimError> {
    let _ = (model, target);
    todo!()
}
