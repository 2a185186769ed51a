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
//!
//! [`evaluate`] runs either these passes ([`evaluate_ad`], the reference) or,
//! in `f64` with [`Evaluator::Generated`] and a model the generated code
//! covers, the same operations recorded once and emitted as straight-line
//! code ([`crate::codegen`], [`crate::generated`]).

use std::any::Any;

use num_dual::Dual;
use vehicle::Scalar;

use crate::coords::{DELTA, N_DOF, PHI, PSI};
use crate::energy::{kinetic, kinetic_form, potential};
use crate::forces::{self, Contact};
use crate::generated;
use crate::kinematics::{Pose, Rates, pose, rates};
use crate::model::{Evaluator, ForceModel};
use crate::{Inputs, Model};

/// Seeded coordinates: ψ, φ, δ.
const SEEDED: [usize; 3] = [PSI, PHI, DELTA];

/// Everything one evaluation of the dynamics computes.
#[derive(Debug, Clone, Default)]
pub struct Evaluation<S> {
    pub pose: Pose<S>,
    /// Rates at the actual q̇.
    pub rates: Rates<S>,
    /// Rates at unit q̇ = ej: the partial velocities.
    pub unit: [Rates<S>; N_DOF],
    /// Mass matrix M(q) = ∂²T/∂q̇² [kg, kg m, kg m²].
    pub mass: [[S; N_DOF]; N_DOF],
    /// Lagrangian terms f = ∂T/∂q − ∂V/∂q − (∂p/∂q) q̇ (generalized forces units).
    pub lagrange: [S; N_DOF],
    /// Kinetic and potential energy [J].
    pub kinetic: S,
    pub potential: S,
    /// Generalized momentum p = M q̇.
    pub momentum: [S; N_DOF],
}

/// Evaluate M, the Lagrangian terms and the kinematics at (q, q̇): by the
/// generated code when the options ask for it, the scalar is `f64` and the
/// model is one the code covers; by [`evaluate_ad`] otherwise.
pub fn evaluate<S: Scalar>(m: &Model, q: &[S; N_DOF], qd: &[S; N_DOF]) -> Evaluation<S> {
    if m.options.evaluation == Evaluator::Generated
        && let Some(ev) = evaluate_generated(m, q, qd)
    {
        return ev;
    }
    evaluate_ad(m, q, qd)
}

/// The generated evaluation, if `S` is `f64` and the model's structure is
/// the generated one.
fn evaluate_generated<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
) -> Option<Evaluation<S>> {
    let q = (q as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let qd = (qd as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let k = m.generated_params()?;
    let x: [f64; 2 * N_DOF] = std::array::from_fn(|i| if i < N_DOF { q[i] } else { qd[i - N_DOF] });
    let mut slot: Option<Evaluation<S>> = None;
    let out = (&mut slot as &mut dyn Any).downcast_mut::<Option<Evaluation<f64>>>()?;
    let mut ev = Evaluation::default();
    generated::thin::evaluate(k, &x, &mut ev);
    *out = Some(ev);
    slot
}

/// [`evaluate`] by dual-number passes over the scalar-generic T and V.
pub fn evaluate_ad<S: Scalar>(m: &Model, q: &[S; N_DOF], qd: &[S; N_DOF]) -> Evaluation<S> {
    // ∂T/∂q and ∂V/∂q: one dual pass per seeded coordinate.
    let mut lagrange = [S::zero(); N_DOF];
    let qd_const = qd.map(Dual::from_re);
    for &i in SEEDED.iter() {
        let mut qs: [Dual<S>; N_DOF] = q.map(Dual::from_re);
        qs[i] = Dual::new(q[i], S::one());
        let pd = pose(m, &qs);
        let rd = rates(m, &pd, &qd_const);
        lagrange[i] = kinetic(m, &rd).eps - potential(m, &pd).eps;
    }
    // p = B(q̇, ei) along the motion q + ε q̇: the ε part is (∂p/∂q) q̇.
    let qt: [Dual<S>; N_DOF] = std::array::from_fn(|i| Dual::new(q[i], qd[i]));
    let pt = pose(m, &qt);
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

/// Accelerations q̈ and the contacts at (q, q̇) under inputs u.
pub fn accelerations<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
    u: &Inputs,
) -> ([S; N_DOF], [Contact<S>; 2], Evaluation<S>) {
    let ev = evaluate(m, q, qd);
    let (mut rhs, c) = generalized_forces(m, q, qd, &ev, u);
    for (r, l) in rhs.iter_mut().zip(ev.lagrange) {
        *r += l;
    }
    (solve_spd(&ev.mass, &rhs), c, ev)
}

/// What the simulator's right-hand side needs at (q, q̇) under u.
#[derive(Debug, Clone, Copy)]
pub struct Rhs<S> {
    /// Accelerations q̈.
    pub qdd: [S; N_DOF],
    /// The contacts used.
    pub contacts: [Contact<S>; 2],
    /// Mass matrix M(q).
    pub mass: [[S; N_DOF]; N_DOF],
    /// Velocity of A [m/s].
    pub v_a: [S; 3],
}

/// [`accelerations`] reduced to [`Rhs`]. With the generated evaluation, by
/// the generated right-hand side (`generated::thin_rhs`: M, the Lagrangian
/// terms, the tire forces and the Cholesky solve in one straight line, the
/// inputs' generalized forces entering as an argument).
pub fn rhs<S: Scalar>(m: &Model, q: &[S; N_DOF], qd: &[S; N_DOF], u: &Inputs) -> Rhs<S> {
    let qi = forces::inputs(m, qd, u);
    if m.options.evaluation == Evaluator::Generated
        && let Some(r) = rhs_generated(m, q, qd, &qi)
    {
        return r;
    }
    rhs_with_input_forces(m, q, qd, &qi)
}

/// [`Rhs`] with the inputs' generalized forces `qi` given (the function the
/// generated right-hand side is recorded from).
pub fn rhs_with_input_forces<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
    qi: &[S; N_DOF],
) -> Rhs<S> {
    let ev = evaluate(m, q, qd);
    let (mut f, contacts) = passive_forces(m, q, &ev);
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
        v_a: ev.rates.v_a,
    }
}

/// The generated right-hand side, if `S` is `f64` and the model's structure
/// is the generated one.
fn rhs_generated<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
    qi: &[S; N_DOF],
) -> Option<Rhs<S>> {
    let q = (q as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let qd = (qd as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let qi = (qi as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let k = m.generated_rhs_params()?;
    let x: [f64; 3 * N_DOF] = std::array::from_fn(|i| match i / N_DOF {
        0 => q[i],
        1 => qd[i - N_DOF],
        _ => qi[i - 2 * N_DOF],
    });
    let mut slot: Option<Rhs<S>> = None;
    let out = (&mut slot as &mut dyn Any).downcast_mut::<Option<Rhs<f64>>>()?;
    let mut r = crate::codegen::fields::zero_rhs();
    generated::thin_rhs::evaluate(k, &x, &mut r);
    *out = Some(r);
    slot
}

/// State derivative (q̇, q̈) as a flat 14-vector.
pub fn state_derivative<S: Scalar>(m: &Model, x: &[S; 2 * N_DOF], u: &Inputs) -> [S; 2 * N_DOF] {
    let q: [S; N_DOF] = std::array::from_fn(|i| x[i]);
    let qd: [S; N_DOF] = std::array::from_fn(|i| x[N_DOF + i]);
    let qdd = rhs(m, &q, &qd, u).qdd;
    std::array::from_fn(|i| if i < N_DOF { qd[i] } else { qdd[i - N_DOF] })
}
