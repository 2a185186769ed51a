//! The run's work budget (issue 24, item 1). Tires too stiff for the step,
//! or wheels too light, make the steady-slip damper c = K/|V| need steps far
//! below `dt_s` (`Machine::stiffness_substeps`, the budget's checks in
//! `machine/budget.rs`): a start that already needs
//! more than `Config::max_substeps_per_step` (default
//! [`crate::config::DEFAULT_MAX_SUBSTEPS_PER_STEP`]) per step is refused by name with the bound it
//! implies, and a run whose engine steps pass that many times its nominal
//! steps ends with the status `over_budget`: a run's work is a fixed
//! multiple of its duration.

use vehicle::WheelId;

use crate::chatter::{Component, STIFFNESS_STEP_SAFETY};

/// The smallest stable step of the tires now, and which tire and force set it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessDemand {
    /// Largest step the slip damper is stable with [s].
    pub step_s: f64,
    /// The tire that sets it.
    pub wheel: WheelId,
    /// Its force that sets it.
    pub component: Component,
    /// Its slip stiffness [N per unit slip].
    pub stiffness: f64,
    /// The contact's forward speed used, at least the slip floor [m/s].
    pub speed: f64,
    /// The mass the slip velocity acts on: I/R² longitudinally, the wheel's
    /// mass laterally [kg].
    pub mass: f64,
}

/// What the step can take of a tire's stiffness demand (issue 23, item 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepLimit {
    /// Largest slip stiffness whose stable step fits `budget` substeps of
    /// `dt_s`: budget × safety × m |vx| / dt [N].
    pub max_stiffness: f64,
    /// Largest `dt_s` that `budget` substeps of the demand's stable step fill [s].
    pub max_dt_s: f64,
    /// Explicit Euler's stability limit on the slip damper, 2 m |vx| / K [s].
    pub stability_step_s: f64,
}

impl StepLimit {
    /// The limits of demand `d` at step `dt_s` [s] with `budget` substeps per step [-].
    pub fn of(d: &StiffnessDemand, dt_s: f64, budget: f64) -> Self {
        Self {
            max_stiffness: budget * STIFFNESS_STEP_SAFETY * d.mass * d.speed / dt_s,
            max_dt_s: budget * d.step_s,
            stability_step_s: 2.0 * d.step_s / STIFFNESS_STEP_SAFETY,
        }
    }
}
