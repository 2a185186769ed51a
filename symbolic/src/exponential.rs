//! Exponential Adams–Bashforth across zero-order-hold control updates
//! ([`crate::sim::Stepping::ExponentialAdams`], opt-in): one right-hand side
//! per control interval, the linear part integrated exactly, a local error
//! estimate held to the integrator's tolerance.
//!
//! With x' = f(x, u) = A x + N(x, u), A the Jacobian ∂f/∂x frozen at a recent
//! state, the variation-of-constants formula over one interval h with N
//! replaced by its quadratic through the last three points is (exponential
//! Adams methods: Hochbruck & Ostermann, "Exponential integrators", Acta
//! Numerica 19, 2010)
//!
//!   x₊ = x + h φ1(hA) f + h φ2(hA) ∇N + h (φ3 + ½ φ2)(hA) ∇²N,
//!
//! ∇ the backward differences over the history (∇N = ∇f − A ∇x, so only
//! differences of x enter). With A = 0 it is the AB3 of [`crate::multistep`].
//! The wheel-spin slip modes (−130 and −267 1/s at 15 m/s) and every other
//! linear mode move with e^{hA} exactly; only N is extrapolated. The history
//! is f under the *current* inputs, corrected exactly for each input change
//! as in [`crate::multistep`]. The next term, h (φ4 + φ3 + ⅓ φ2)(hA) ∇³N,
//! estimates the local error; a step whose estimate exceeds the tolerance
//! (the Dormand–Prince norm) is not taken and the interval runs
//! Dormand–Prince. A is renewed every [`JACOBIAN_PERIOD_S`] by a dual-number
//! pass of the whole right-hand side (exact, deterministic).
//!
//! Measured (test `integration_speed`, 30 s turn at 1 kHz, against a 10⁴
//! times tighter reference): 554 integrator tolerances, against 6.6e4 for
//! AB3 and 0.07 for the default. What is left is the kink of each tick:
//! the past states lie on the trajectory of the *old* inputs, off the new
//! one by e ≈ h M⁻¹E Δũ, and the history is exact only to (J(x) − A) e.
//! The error grows with the age of A (1.0e2 tolerances renewing every
//! 50 ms, 5.5 every tick) and the estimate, made from the same history,
//! does not see it. Renewing costs ≈ 250 µs (the dual pass and the φ
//! matrices), so the period trades accuracy for speed.

use nalgebra::{SMatrix, SVector};
use num_dual::DualSVec64;

use crate::coords::N_DOF;
use crate::dynamics::state_derivative;
use crate::integrate::error_norm;
use crate::multistep::{Entry, MAX_INTERVAL_S, input_vector};
use crate::phi::phi_functions;
use crate::{Inputs, Model};

/// Length of the state x = (q, q̇) [-].
const NX: usize = 2 * N_DOF;
/// Order of the method [-].
pub const ORDER: usize = 3;
/// Entries kept: the method's, and one more for the error estimate [-].
const HISTORY: usize = ORDER + 1;
/// Longest time the frozen Jacobian A is used before it is renewed [s].
/// Error of the 30 s turn at 1 kHz (test `integration_speed`) in integrator
/// tolerances for a period of 0.05 / 0.1 / 0.25 / 0.5 / 1 s: 104 / 201 /
/// 404 / 554 / 1100; at 0.5 s the renewals cost ≈ 20 % of the run.
pub const JACOBIAN_PERIOD_S: f64 = 0.5;

/// The frozen linear part and the φ matrices of one step size.
#[derive(Debug, Clone)]
struct Linear {
    /// Rows of A for q̈ (the rows for q are [0 I] exactly, and N has no q part).
    a: SMatrix<f64, N_DOF, NX>,
    /// h φ1(hA).
    p1: SMatrix<f64, NX, NX>,
    /// h φ2(hA), h (φ3 + ½φ2)(hA), h (φ4 + φ3 + ⅓φ2)(hA): the columns acting on q̈.
    p2: SMatrix<f64, NX, N_DOF>,
    p3: SMatrix<f64, NX, N_DOF>,
    p4: SMatrix<f64, NX, N_DOF>,
    /// Step size the matrices are for [s].
    h: f64,
    /// Time A was taken at [s].
    t: f64,
}

/// Past states and derivatives, newest first, one interval apart, and the
/// frozen linear part.
#[derive(Debug, Clone, Default)]
pub struct ExponentialAdams {
    entries: Vec<(SVector<f64, NX>, Entry)>,
    /// Interval between consecutive entries [s].
    h: f64,
    linear: Option<Linear>,
}

/// Integrator tolerances the error estimate is held to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Relative tolerance [-].
    pub rtol: f64,
    /// Absolute tolerance [state units].
    pub atol: f64,
}

impl ExponentialAdams {
    /// Forget the history (the Jacobian is kept until it is due).
    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// Record the state `x` an interval of `dt` [s] ended on at time `t`
    /// [s], with f = `derivative` evaluated under `inputs` and mass matrix
    /// `mass`; renew A there when it is due. Intervals longer than
    /// [`MAX_INTERVAL_S`] are not recorded (they run Dormand–Prince).
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        model: &Model,
        x: &[f64; NX],
        derivative: &[f64; NX],
        mass: &[[f64; N_DOF]; N_DOF],
        inputs: &Inputs,
        dt: f64,
        t: f64,
    ) {
        if dt.to_bits() != self.h.to_bits() || dt > MAX_INTERVAL_S {
            self.entries.clear();
            self.h = dt;
        }
        if dt > MAX_INTERVAL_S {
            return;
        }
        let due = match &self.linear {
            None => true,
            Some(l) => l.h.to_bits() != dt.to_bits() || t - l.t >= JACOBIAN_PERIOD_S,
        };
        if due {
            self.linear = linear_part(model, x, inputs, dt, t);
        }
        self.entries
            .insert(0, (SVector::from(*x), Entry::new(derivative, mass, inputs)));
        self.entries.truncate(HISTORY);
    }

    /// One step of `dt` [s] from `x` (the state of the newest entry) under
    /// `inputs`, if the history is full, `dt` is its interval and the error
    /// estimate is within `tol`; `None` otherwise (the caller integrates
    /// the interval another way).
    pub fn step(
        &self,
        x: &[f64; NX],
        inputs: &Inputs,
        dt: f64,
        tol: Tolerance,
    ) -> Option<[f64; NX]> {
        let l = self.linear.as_ref()?;
        if self.entries.len() < HISTORY || dt.to_bits() != self.h.to_bits() {
            return None;
        }
        let u = input_vector(inputs);
        let f: [SVector<f64, NX>; HISTORY] =
            std::array::from_fn(|j| SVector::from(self.entries[j].1.under(&u)));
        let xs: [&SVector<f64, NX>; HISTORY] = std::array::from_fn(|j| &self.entries[j].0);
        // Backward differences ∇¹..∇³ of N on the q̈ rows: ∇f − A ∇x.
        let dn = |c: &[f64; HISTORY]| -> SVector<f64, N_DOF> {
            let mut df = SVector::<f64, N_DOF>::zeros();
            let mut dx = SVector::<f64, NX>::zeros();
            for j in 0..HISTORY {
                if c[j] != 0.0 {
                    df += f[j].fixed_rows::<N_DOF>(N_DOF) * c[j];
                    dx += xs[j] * c[j];
                }
            }
            df - l.a * dx
        };
        let d1 = dn(&[1.0, -1.0, 0.0, 0.0]);
        let d2 = dn(&[1.0, -2.0, 1.0, 0.0]);
        let d3 = dn(&[1.0, -3.0, 3.0, -1.0]);
        let x0 = SVector::from(*x);
        let x1 = x0 + l.p1 * f[0] + l.p2 * d1 + l.p3 * d2;
        let e = l.p4 * d3;
        let err = error_norm(|i| e[i], x0.as_slice(), x1.as_slice(), tol.rtol, tol.atol);
        if !(err <= 1.0 && x1.iter().all(|v| v.is_finite())) {
            return None;
        }
        Some(x1.into())
    }
}

/// A at (`x`, `inputs`) by one dual-number pass, and the φ matrices of step
/// `h` [s]; `None` if either is not finite.
fn linear_part(model: &Model, x: &[f64; NX], inputs: &Inputs, h: f64, t: f64) -> Option<Linear> {
    let xd: [DualSVec64<NX>; NX] = std::array::from_fn(|i| DualSVec64::from_re(x[i]).derivative(i));
    let fd = state_derivative(model, &xd, inputs);
    let a = SMatrix::<f64, NX, NX>::from_fn(|i, j| fd[i].eps.0.map_or(0.0, |e| e[j]));
    let phi = phi_functions(&(a * h))?;
    let [p1, p2, p3, p4] = phi.phi;
    let cols = |m: SMatrix<f64, NX, NX>| m.fixed_columns::<N_DOF>(N_DOF).into_owned();
    Some(Linear {
        a: a.fixed_rows::<N_DOF>(N_DOF).into_owned(),
        p1: p1 * h,
        p2: cols(p2 * h),
        p3: cols((p3 + p2 * 0.5) * h),
        p4: cols((p4 + p3 + p2 / 3.0) * h),
        h,
        t,
    })
}
