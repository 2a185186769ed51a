//! Why a symbolic run stopped early ([`Failure`], with the integrator's
//! [`StepLimit`]), and its plant-neutral form ([`interface::RunFailure`]).

use interface::Status;
use serde::{Deserialize, Serialize};

/// Which limit of the integrator's budget a run hit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "reason", rename_all = "snake_case")]
pub enum StepLimit {
    /// The step the controller asked for fell below the minimum [s].
    StepTooSmall {
        /// The step asked for [s].
        step_s: f64,
        /// The budget's smallest step ([`crate::integrate::StepBudget::min_step_s`]) [s].
        min_step_s: f64,
    },
    /// The step attempts reached the maximum [-].
    TooManySteps {
        /// Step attempts spent, accepted or rejected [-].
        steps: u64,
    },
}

impl std::fmt::Display for StepLimit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepLimit::StepTooSmall { step_s, min_step_s } => write!(
                f,
                "the step size fell to {step_s:.4e} s, below the minimum {min_step_s:.4e} s \
                 (the equations are too stiff for the explicit integrator)"
            ),
            StepLimit::TooManySteps { steps } => {
                write!(f, "the step budget of {steps} steps was spent")
            }
        }
    }
}

/// Why a run stopped early. The state before the failing interval is kept.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, thiserror::Error)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Failure {
    /// The state or its derivative became non-finite; `what` names which
    /// quantities and why, where known (e.g. the toroidal pitch has no solution).
    #[error("diverged at t = {t_s_} s: {what}", t_s_ = vehicle::fmt_value(*.t_s))]
    Diverged {
        /// Time at which the non-finite value was found [s].
        t_s: f64,
        /// Which quantities are non-finite and why, where known.
        what: String,
    },
    /// |roll| passed the capsize limit.
    #[error("capsized at t = {t_s_} s (roll {roll_rad_} rad)", t_s_ = vehicle::fmt_value(*.t_s), roll_rad_ = vehicle::fmt_value(*.roll_rad))]
    Capsized {
        /// Time at which |φ| was found past the limit [s].
        t_s: f64,
        /// Roll φ there [rad].
        roll_rad: f64,
    },
    /// A tire's slip left the range its law is valid for.
    #[error("lost the {wheel} tire at t = {t_s_} s (theoretical slip {sigma_})", t_s_ = vehicle::fmt_value(*.t_s), sigma_ = vehicle::fmt_value(*.sigma))]
    TireLost {
        /// Time at which the slip was found past the limit [s].
        t_s: f64,
        /// Which tire: `rear` or `front`.
        wheel: String,
        /// Its total theoretical slip σ, above the tire's `slip_limit` [-].
        sigma: f64,
    },
    /// The adaptive integrator could not meet its tolerance within its budget.
    #[error("step failure at t = {t_s_} s: {reason}", t_s_ = vehicle::fmt_value(*.t_s))]
    StepFailure {
        /// Time the integrator had reached when the limit was hit [s].
        t_s: f64,
        /// Which limit of the budget.
        reason: StepLimit,
    },
}

impl Failure {
    /// The status: diverged, capsized, tire lost or step failure.
    pub fn status(&self) -> Status {
        match self {
            Failure::Diverged { .. } => Status::Diverged,
            Failure::Capsized { .. } => Status::Capsized,
            Failure::TireLost { .. } => Status::TireLost,
            Failure::StepFailure { .. } => Status::StepFailure,
        }
    }

    /// Time of the failing interval's start [s].
    pub fn time(&self) -> f64 {
        match *self {
            Failure::Diverged { t_s, .. }
            | Failure::Capsized { t_s, .. }
            | Failure::TireLost { t_s, .. }
            | Failure::StepFailure { t_s, .. } => t_s,
        }
    }
}

impl From<Failure> for interface::RunFailure {
    /// The plant-neutral failure of a run: the status, its time, the message.
    fn from(f: Failure) -> Self {
        Self::of(f.status(), f.time(), &f)
    }
}
