//! The equations of motion M(q) q̈ = Q(q, q̇, u) + f(q, q̇), from T and V by
//! forward automatic differentiation (Lagrange, eq. 1, in inertial X, Y).
//!
//! With T = ½ q̇ᵀ M(q) q̇ = ½ B(q̇, q̇) (scleronomic: T is a quadratic form,
//! B its polar form, [`crate::energy::kinetic_form`]):
//! - M = ∂²T/∂q̇² exactly: Mij = B(ei, ej);
//! - p = ∂T/∂q̇ exactly: pi = B(q̇, ei);
//! - one dual-number pass per coordinate ψ, φ, δ (the only ones T and V
//!   depend on) gives ∂T/∂q and ∂V/∂q;
//! - a dual-number pass along the motion, q + ε q̇, gives (∂p/∂q) q̇, so
//!   d/dt p = M q̈ + (∂p/∂q) q̇.
//!
//! So f = −(∂p/∂q) q̇ + ∂T/∂q − ∂V/∂q; no term of the EOMs is typed by hand.
//! This module is what the generator records ([`crate::codegen`]); it knows
//! nothing of the generated code, which [`crate::dynamics`] dispatches to.

use num_dual::Dual;
use vehicle::Scalar;

use crate::coords::{DELTA, N_DOF, PHI, PSI};
use crate::energy::{kinetic, kinetic_form, potential};
use crate::forces::{self, Contact};
use crate::kinematics::{pitch_start, pose_from, rates};
use crate::model::ForceModel;
use crate::types::{Evaluation, Rates, Rhs};
use crate::{Inputs, Model};

/// Seeded coordinates: ψ, φ, δ.
const SEEDED: [usize; 3] = [PSI, PHI, DELTA];

/// M, the Lagrangian terms and the kinematics at (q, q̇) by dual-number
/// passes over the scalar-generic T and V (the reference evaluation).
pub fn evaluate_ad<S: Scalar>(m: &Model, q: &[S; N_DOF], qd: &[S; N_DOF]) -> Evaluation<S> {
    evaluate_ad_from(m, q, qd, pitch_start(m, q).map(S::from))
}

/// [`evaluate_ad`] with the converged f64 pitch μ0 of the pitch constraint
/// given (`None` without the constraint; see [`pose_from`]). Every pose pass
/// starts its pitch refinement from it: the dual passes share the real
/// parts of φ and δ, so this is the μ0 each would have solved for.
pub fn evaluate_ad_from<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
    mu0: Option<S>,
) -> Evaluation<S> {
    let mu0 = mu0.map(Dual::from_re);
    // ∂T/∂q and ∂V/∂q: one dual pass per seeded coordinate.
    let mut lagrange = [S::zero(); N_DOF];
    let qd_const = qd.map(Dual::from_re);
    for &i in SEEDED.iter() {
        let mut qs: [Dual<S>; N_DOF] = q.map(Dual::from_re);
        qs[i] = Dual::new(q[i], S::one());
        let pd = pose_from(m, &qs, mu0);
        let rd = rates(m, &pd, &qd_const);
        lagrange[i] = kinetic(m, &rd).eps - potential(m, &pd).eps;
    }
    // p = B(q̇, ei) along the motion q + ε q̇: the ε part is (∂p/∂q) q̇.
    let qt: [Dual<S>; N_DOF] = std::array::from_fn(|i| Dual::new(q[i], qd[i]));
    let pt = pose_from(m, &qt, mu0);
    let rt = rates(m, &pt, &qd.map(Dual::from_re));
    let ut: [Rates<Dual<S>>; N_DOF] = std::array::from_fn(|j| {
        let mut e = [Dual::from_re(S::zero()); N_DOF];
        e[j] = Dual::from_re(S::one());
        rates(m, &pt, &e)
    });
    let p: [Dual<S>; N_DOF] = std::array::from_fn(|i| kinetic_form(m, &rt, &ut[i]));
    for i in 0..N_DOF {
        lagrange[i] -= p[i].eps;
    }

    let re = |x: Dual<S>| x.re;
    let rates_re = rt.map(re);
    let unit: [Rates<S>; N_DOF] = std::array::from_fn(|j| ut[j].map(re));
    let mut mass = [[S::zero(); N_DOF]; N_DOF];
    for i in 0..N_DOF {
        for j in 0..=i {
            let mij = kinetic_form(m, &unit[i], &unit[j]);
            mass[i][j] = mij;
            mass[j][i] = mij;
        }
    }
    let kin = kinetic(m, &rates_re);
    Evaluation {
        pose: pt.map(re),
        rates: rates_re,
        unit,
        mass,
        lagrange,
        kinetic: kin,
        potential: potential(m, &pt).re,
        momentum: p.map(re),
    }
}

/// Generalized forces of tires, drag and inputs, with the contacts used.
pub fn generalized_forces<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
    ev: &Evaluation<S>,
    u: &Inputs,
) -> ([S; N_DOF], [Contact<S>; 2]) {
    let (mut qf, c) = passive_forces(m, q, ev);
    let qi = forces::inputs(m, qd, u);
    for (a, b) in qf.iter_mut().zip(qi) {
        *a += b;
    }
    (qf, c)
}

/// Generalized forces of the tires and the drag, with the contacts used.
pub fn passive_forces<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    ev: &Evaluation<S>,
) -> ([S; N_DOF], [Contact<S>; 2]) {
    let loads = forces::loads(m, q, &ev.pose, &ev.rates);
    let c = forces::contacts(m, q, &ev.pose, &ev.rates, loads);
    let drag = forces::drag(m, &ev.rates);
    let qf = match m.options.forces {
        ForceModel::Exact => forces::exact(m, &ev.unit, &c, drag),
        ForceModel::Paper => forces::paper(m, q, &c, drag),
    };
    (qf, c)
}

/// Solve M x = b for symmetric positive definite M, by the square-root-free
/// Cholesky factorization M = L D Lᵀ (L unit lower triangular, D diagonal
/// and positive): one reciprocal per pivot and no square root, so the
/// triangular solves only multiply.
pub fn solve_spd<S: Scalar>(mass: &[[S; N_DOF]; N_DOF], b: &[S; N_DOF]) -> [S; N_DOF] {
    // l[i][j] = L_ij and ld[i][j] = L_ij D_jj below the diagonal; inv_d[j] = 1/D_jj.
    let mut l = [[S::zero(); N_DOF]; N_DOF];
    let mut ld = [[S::zero(); N_DOF]; N_DOF];
    let mut inv_d = [S::zero(); N_DOF];
    for i in 0..N_DOF {
        for j in 0..i {
            ld[i][j] = mass[i][j] - (0..j).fold(S::zero(), |acc, k| acc + ld[i][k] * l[j][k]);
            l[i][j] = ld[i][j] * inv_d[j];
        }
        let d = mass[i][i] - (0..i).fold(S::zero(), |acc, k| acc + ld[i][k] * l[i][k]);
        inv_d[i] = d.recip();
    }
    // L y = b, then Lᵀ x = D⁻¹ y.
    let mut y = [S::zero(); N_DOF];
    for i in 0..N_DOF {
        y[i] = b[i] - (0..i).fold(S::zero(), |acc, k| acc + l[i][k] * y[k]);
    }
    let mut x = [S::zero(); N_DOF];
    for i in (0..N_DOF).rev() {
        x[i] = y[i] * inv_d[i] - (i + 1..N_DOF).fold(S::zero(), |acc, k| acc + l[k][i] * x[k]);
    }
    x
}

/// [`Rhs`] from an evaluation `ev` at (q, ·), with the inputs' generalized
/// forces `qi` given: tire and drag forces, then the Cholesky solve of
/// M q̈ = f.
pub fn rhs_from_evaluation<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    ev: &Evaluation<S>,
    qi: &[S; N_DOF],
) -> Rhs<S> {
    let (mut f, contacts) = passive_forces(m, q, ev);
    for (a, b) in f.iter_mut().zip(qi) {
        *a += *b;
    }
    for (r, l) in f.iter_mut().zip(ev.lagrange) {
        *r += l;
    }
    Rhs {
        qdd: solve_spd(&ev.mass, &f),
        contacts,
        mass: ev.mass,
        v_a: ev.rates.v_a.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Componentwise backward error allowed of the solve, relative to
    /// (|M| |x| + |b|)_i: a few tens of machine epsilons for n = 7 [-].
    const RESIDUAL_TOL: f64 = 1e-14;
    /// Matrices of the test [-].
    const MATRICES: usize = 200;
    /// Spread of the diagonal scales, as powers of ten: M's entries range
    /// from rotor inertias to the total mass [-].
    const DECADES: f64 = 4.0;

    /// A small deterministic generator in [0, 1).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// M x = b to rounding for SPD M = S (Bᵀ B + I) S, S a diagonal of
    /// scales over several decades, and random b.
    #[test]
    fn solve_spd_solves_badly_scaled_spd_systems() {
        let mut rng = Lcg(7);
        for _ in 0..MATRICES {
            let b_mat: [[f64; N_DOF]; N_DOF] =
                std::array::from_fn(|_| std::array::from_fn(|_| rng.next() - 0.5));
            let scale: [f64; N_DOF] =
                std::array::from_fn(|_| 10f64.powf(DECADES * (rng.next() - 0.5)));
            let m: [[f64; N_DOF]; N_DOF] = std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    let btb: f64 = (0..N_DOF).map(|k| b_mat[k][i] * b_mat[k][j]).sum();
                    scale[i] * (btb + if i == j { 1.0 } else { 0.0 }) * scale[j]
                })
            });
            let b: [f64; N_DOF] = std::array::from_fn(|_| rng.next() - 0.5);
            let x = solve_spd(&m, &b);
            // Componentwise (Oettli–Prager) backward error: scale-invariant.
            for i in 0..N_DOF {
                let r: f64 = (0..N_DOF).map(|j| m[i][j] * x[j]).sum::<f64>() - b[i];
                let size: f64 =
                    (0..N_DOF).map(|j| (m[i][j] * x[j]).abs()).sum::<f64>() + b[i].abs();
                assert!(
                    r.abs() <= RESIDUAL_TOL * size,
                    "row {i}: residual {r:e}, scale {size:e}"
                );
            }
        }
    }
}
