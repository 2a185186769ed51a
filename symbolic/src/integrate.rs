//! Integrators: fixed-step RK4 and adaptive Dormand–Prince 5(4).

use serde::{Deserialize, Serialize};

/// Integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Integrator {
    /// Classic fixed-step Runge–Kutta 4 with step `step_s` [s].
    Rk4 { step_s: f64 },
    /// Embedded Dormand–Prince 5(4) with error control.
    DormandPrince { rtol: f64, atol: f64, max_step_s: f64 },
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::DormandPrince { rtol: 1e-8, atol: 1e-9, max_step_s: 0.01 }
    }
}
