//! The exact front-contact constraint (`FrontContact::Exact`): the pitch
//! μ(φ, δ) of the whole machine about the rear axle that puts the front
//! torus's lowest point on the road, [`crate::torus::front_gap`] = 0.
//!
//! Newton in f64 from μ = 0 (bounded, failure by name), then
//! [`REFINE_STEPS`] Newton steps in the generic scalar from the converged
//! value: each step doubles the order of the correct derivative parts, so
//! first and second derivatives (nested duals of the linearization) are
//! exact. The partials μφ, μδ (for μ̇ = μφ φ̇ + μδ δ̇) come from the implicit
//! function theorem, μx = −g_x / g_μ, with g's partials by one dual pass each.

use num_dual::{Dual, Dual64};
use vehicle::Scalar;

use crate::Model;
use crate::torus::front_gap;

/// Newton iteration limit of the f64 solve.
pub const MAX_ITERATIONS: usize = 30;
/// Convergence of the f64 solve: Newton step size [rad].
pub const STEP_TOLERANCE_RAD: f64 = 1e-15;
/// Largest front-contact gap accepted after the f64 solve [m].
pub const GAP_TOLERANCE_M: f64 = 1e-12;
/// Newton steps in the generic scalar after the f64 solve (2 make the second
/// derivatives exact; one more is a margin).
pub const REFINE_STEPS: usize = 3;

/// Why the pitch was not found.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum PitchError {
    /// The f64 Newton solve of `front_gap` = 0 met a non-finite step, ran
    /// [`MAX_ITERATIONS`] iterations, or converged with a gap above
    /// [`GAP_TOLERANCE_M`].
    #[error(
        "front contact: pitch Newton did not converge in {iterations} iterations at roll {roll_rad} rad, steer {steer_rad} rad (gap {gap_m} m)"
    )]
    NoConvergence {
        /// Newton iterations done [-].
        iterations: usize,
        /// Roll φ the pitch was sought at [rad].
        roll_rad: f64,
        /// Steer δ the pitch was sought at [rad].
        steer_rad: f64,
        /// [`front_gap`] at the last iterate (z down: positive below the road) [m].
        gap_m: f64,
    },
}

/// Pitch and its partials in the generic scalar.
#[derive(Debug, Clone, Copy)]
pub struct Pitch<S> {
    /// μ [rad], positive nose up (right-handed about the axle, y to the right).
    pub mu: S,
    /// μφ = ∂μ/∂φ [-].
    pub mu_phi: S,
    /// μδ = ∂μ/∂δ [-].
    pub mu_delta: S,
}

/// Gap and its μ-derivative at f64 arguments.
fn gap_and_slope(m: &Model, phi: f64, delta: f64, mu: f64) -> (f64, f64) {
    let g = front_gap(
        m,
        Dual64::from_re(phi),
        Dual64::from_re(delta),
        Dual64::new(mu, 1.0),
    );
    (g.re, g.eps)
}

/// μ(φ, δ) in f64 by Newton from μ = 0.
pub fn solve(m: &Model, phi: f64, delta: f64) -> Result<f64, PitchError> {
    let mut mu = 0.0;
    let fail = |iterations: usize, gap: f64| PitchError::NoConvergence {
        iterations,
        roll_rad: phi,
        steer_rad: delta,
        gap_m: gap,
    };
    for it in 1..=MAX_ITERATIONS {
        let (g, slope) = gap_and_slope(m, phi, delta, mu);
        let step = g / slope;
        if !step.is_finite() {
            return Err(fail(it, g));
        }
        mu -= step;
        if step.abs() <= STEP_TOLERANCE_RAD {
            let (g, _) = gap_and_slope(m, phi, delta, mu);
            return if g.abs() <= GAP_TOLERANCE_M {
                Ok(mu)
            } else {
                Err(fail(it, g))
            };
        }
    }
    Err(fail(MAX_ITERATIONS, gap_and_slope(m, phi, delta, mu).0))
}

/// The f64 Newton's μ(φ, δ) [rad], NaN (caught downstream as a non-finite
/// state) when [`solve`] fails: the starting point of [`refine`].
pub fn start(m: &Model, phi: f64, delta: f64) -> f64 {
    solve(m, phi, delta).unwrap_or(f64::NAN)
}

/// μ and its partials in the scalar of φ, δ: [`refine`] from [`start`] at
/// their real parts.
pub fn pitch<S: Scalar>(m: &Model, phi: S, delta: S) -> Pitch<S> {
    refine(m, phi, delta, S::from(start(m, phi.re(), delta.re())))
}

/// μ and its partials in the scalar of φ, δ from the converged f64 pitch
/// `mu0` (of [`start`], lifted into the scalar): [`REFINE_STEPS`] Newton
/// steps, then the implicit-function partials. Straight-line in the scalar
/// (no branch on values), so the generator records it with `mu0` as an
/// input ([`crate::codegen`]).
pub fn refine<S: Scalar>(m: &Model, phi: S, delta: S, mu0: S) -> Pitch<S> {
    let (pd, dd) = (Dual::from_re(phi), Dual::from_re(delta));
    let mut mu = mu0;
    for _ in 0..REFINE_STEPS {
        let g = front_gap(m, pd, dd, Dual::new(mu, S::one()));
        mu -= g.re / g.eps;
    }
    let md = Dual::from_re(mu);
    let g_mu = front_gap(m, pd, dd, Dual::new(mu, S::one())).eps;
    let g_phi = front_gap(m, Dual::new(phi, S::one()), dd, md).eps;
    let g_delta = front_gap(m, pd, Dual::new(delta, S::one()), md).eps;
    Pitch {
        mu,
        mu_phi: -g_phi / g_mu,
        mu_delta: -g_delta / g_mu,
    }
}
