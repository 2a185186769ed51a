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

/// Solve M x = b for symmetric positive definite M (Cholesky).
pub fn solve_spd<S: Scalar>(mass: &[[S; N_DOF]; N_DOF], b: &[S; N_DOF]) -> [S; N_DOF] {
    let mut l = [[S::zero(); N_DOF]; N_DOF];
    for i in 0..N_DOF {
        for j in 0..=i {
            let s = mass[i][j] - (0..j).fold(S::zero(), |acc, k| acc + l[i][k] * l[j][k]);
            l[i][j] = if i == j { s.sqrt() } else { s / l[j][j] };
        }
    }
    let mut y = [S::zero(); N_DOF];
    for i in 0..N_DOF {
        let s = b[i] - (0..i).fold(S::zero(), |acc, k| acc + l[i][k] * y[k]);
        y[i] = s / l[i][i];
    }
    let mut x = [S::zero(); N_DOF];
    for i in (0..N_DOF).rev() {
        let s = y[i] - (i + 1..N_DOF).fold(S::zero(), |acc, k| acc + l[k][i] * x[k]);
        x[i] = s / l[i][i];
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
