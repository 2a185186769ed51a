//! The tire properties of one tire in the paper's form ([`TireParams`]),
//! read from the vehicle file and used by the tire laws.

use serde::{Deserialize, Serialize};

/// One tire property set in the paper's form (eqs. 18–25 and the residual
/// aligning moment chosen in docs/sources.md, paper notes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireParams {
    /// Nominal load Zo [N] (eq. 19).
    pub nominal_load: f64,
    /// Longitudinal Magic Formula Bx [-] (eq. 20).
    pub bx: f64,
    /// Longitudinal shape factor Cx [-].
    pub cx: f64,
    /// Longitudinal peak Dx at Zo [N].
    pub dx: f64,
    /// Longitudinal curvature Ex [-].
    pub ex: f64,
    /// Lateral stiffness factor By [-] (eq. 21).
    pub by: f64,
    /// Lateral shape factor Cy [-].
    pub cy: f64,
    /// Lateral peak Dy at Zo [N].
    pub dy: f64,
    /// Lateral curvature Ey [-].
    pub ey: f64,
    /// Camber stiffness factor Bφ [1/rad].
    pub b_phi: f64,
    /// Camber shape factor Cφ [-].
    pub c_phi: f64,
    /// Camber curvature Eφ [-].
    pub e_phi: f64,
    /// Overturning coefficient qsx2 (camber) [1/rad] (eq. 22).
    pub qsx2: f64,
    /// Overturning coefficient qsx3 (lateral force) [-].
    pub qsx3: f64,
    /// Aligning coupling ssz2 (lateral force) [-] (eq. 23).
    pub ssz2: f64,
    /// Aligning coupling ssz3 (camber) [1/rad].
    pub ssz3: f64,
    /// Pneumatic trail peak Dt at Zo [m] (eq. 25).
    pub dt: f64,
    /// Pneumatic trail stiffness factor Bt [-].
    pub bt: f64,
    /// Pneumatic trail shape factor Ct [-].
    pub ct: f64,
    /// Pneumatic trail curvature Et [-].
    pub et: f64,
    /// Residual (camber twisting) aligning moment coefficient qdz8 [1/rad].
    pub qdz8: f64,
    /// Largest total theoretical slip σ the law is trusted for; beyond it a
    /// run stops with a lost-tire status [-]. The laws themselves are defined
    /// at every slip (docs/slip-regime.md): a spin passes σ = 0.5 at λ = 1 and
    /// a lock has σ ≥ 1/`slip::LOCK_ROLLING_SHARE` = 1000, so a run meant to
    /// spin or lock a wheel needs a limit above those (the range allows 1e4).
    pub slip_limit: f64,
}
