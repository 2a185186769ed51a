//! Newton–Euler force, moment and power balances (eqs. 29–31).

use serde::{Deserialize, Serialize};

/// Residual norms of the balances.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Balance {
    /// |ΔF| [N] (eq. 29).
    pub force_n: f64,
    /// |ΔM| about A [N m] (eq. 30).
    pub moment_nm: f64,
    /// ΔP [W] (eq. 31).
    pub power_w: f64,
}

use crate::{Inputs, Model, State};

/// Balances of a state under inputs, with the accelerations the model gives
/// (eqs. 29–31 generalized to transients: inertial terms use the actual
/// accelerations, which reduce to ω ∧ v in a steady turn).
pub fn evaluate(model: &Model, state: &State, inputs: &Inputs) -> Balance {
    let _ = (model, state, inputs);
    todo!()
}
