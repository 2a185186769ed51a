//! Linearization and modal analysis about straight running or a trim.

use serde::{Deserialize, Serialize};

use crate::{Inputs, Model, State};

/// Name of a mode, from its eigenvector and frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    Weave,
    Wobble,
    Capsize,
    WheelSpin,
    Longitudinal,
    Other,
}

/// One eigenvalue with its mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Eigen {
    /// Real part [1/s].
    pub re: f64,
    /// Imaginary part [rad/s].
    pub im: f64,
    pub mode: Mode,
    /// Damping ratio ζ = −re/|λ| [-].
    pub damping: f64,
    /// Damped frequency im/2π [Hz].
    pub frequency_hz: f64,
}

/// Result of a linearization.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Linearization {
    /// Speed of the operating point [m/s].
    pub speed: f64,
    /// Eigenvalues, one per conjugate pair (im ≥ 0), sorted by real part descending.
    pub eigen: Vec<Eigen>,
}

/// Linearize about straight running at `speed` [m/s].
pub fn straight(model: &Model, speed: f64) -> Linearization {
    let _ = (model, speed);
    todo!()
}

/// Linearize about a given steady state and inputs.
pub fn about(model: &Model, state: &State, inputs: &Inputs) -> Linearization {
    let _ = (model, state, inputs);
    todo!()
}
