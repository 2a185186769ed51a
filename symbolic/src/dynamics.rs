//! The equations of motion as the rest of the crate uses them: M(q),
//! the Lagrangian terms and the right-hand side, by the dual-number passes
//! of [`crate::ad`] (the reference) or, in `f64` with
//! [`Evaluator::Generated`] and a model the generated code covers, by the
//! same operations recorded once and emitted as straight-line code
//! ([`crate::codegen`], [`crate::generated`]).

use std::any::Any;

use vehicle::Scalar;

use crate::codegen::{Family, RhsFamily};
use crate::coords::{DELTA, N_DOF, PHI};
use crate::forces::{self, Contact};
use crate::model::Evaluator;
use crate::{Inputs, Model, codegen, generated, pitch};

pub use crate::ad::{
    evaluate_ad, evaluate_ad_from, generalized_forces, passive_forces, rhs_from_evaluation,
    solve_spd,
};
pub use crate::types::{Evaluation, Rhs};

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
/// the generated one. For the toroidal family the f64 Newton's pitch μ0
/// ([`pitch::start`], NaN when it fails, as on the AD path) is solved
/// first and passed as the last input.
fn evaluate_generated<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
) -> Option<Evaluation<S>> {
    let q = (q as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let qd = (qd as &dyn Any).downcast_ref::<[f64; N_DOF]>()?;
    let k = m.generated_params()?;
    let mut slot: Option<Evaluation<S>> = None;
    let out = (&mut slot as &mut dyn Any).downcast_mut::<Option<Evaluation<f64>>>()?;
    let mut ev = Evaluation::default();
    match Family::of(m)? {
        Family::Thin => generated::thin::evaluate(k.try_into().ok()?, &concat([q, qd]), &mut ev),
        Family::Toroidal => generated::toroidal::evaluate(
            k.try_into().ok()?,
            &concat([q, qd, &[pitch_input(m, q)]]),
            &mut ev,
        ),
    }
    *out = Some(ev);
    slot
}

/// The toroidal families' last input: the f64 Newton's pitch μ0 at q [rad]
/// ([`pitch::start`], NaN when it fails, as on the AD path).
fn pitch_input(m: &Model, q: &[f64; N_DOF]) -> f64 {
    pitch::start(m, q[PHI], q[DELTA])
}

/// The inputs of a generated function: the blocks one after the other (their
/// lengths add up to N).
fn concat<const N: usize, const B: usize>(blocks: [&[f64]; B]) -> [f64; N] {
    let mut x = [0.0; N];
    let mut i = 0;
    for b in blocks {
        x[i..i + b.len()].copy_from_slice(b);
        i += b.len();
    }
    assert_eq!(
        i, N,
        "the input blocks fill the generated function's inputs"
    );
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

/// [`accelerations`] reduced to [`Rhs`]. With the generated evaluation, by
/// the generated right-hand side (`generated::thin_rhs`, `toroidal_rhs`
/// or `toroidal_transfer_rhs`: M, the Lagrangian terms, the tire forces and the
/// Cholesky solve in one straight line, the inputs' generalized forces
/// entering as an argument).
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
/// generated right-hand side is recorded from, there with the AD
/// evaluation).
pub fn rhs_with_input_forces<S: Scalar>(
    m: &Model,
    q: &[S; N_DOF],
    qd: &[S; N_DOF],
    qi: &[S; N_DOF],
) -> Rhs<S> {
    rhs_from_evaluation(m, q, &evaluate(m, q, qd), qi)
}

/// The generated right-hand side, if `S` is `f64` and the model's structure
/// is the generated one (μ0 as in [`evaluate_generated`]).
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
    let mut slot: Option<Rhs<S>> = None;
    let out = (&mut slot as &mut dyn Any).downcast_mut::<Option<Rhs<f64>>>()?;
    let mut r = codegen::fields::zero_rhs();
    match RhsFamily::of(m)? {
        RhsFamily::Thin => {
            generated::thin_rhs::evaluate(k.try_into().ok()?, &concat([q, qd, qi]), &mut r)
        }
        RhsFamily::Toroidal => generated::toroidal_rhs::evaluate(
            k.try_into().ok()?,
            &concat([q, qd, qi, &[pitch_input(m, q)]]),
            &mut r,
        ),
        RhsFamily::ToroidalTransfer => generated::toroidal_transfer_rhs::evaluate(
            k.try_into().ok()?,
            &concat([q, qd, qi, &[pitch_input(m, q)]]),
            &mut r,
        ),
    }
    *out = Some(r);
    slot
}

impl Model {
    /// Whether [`evaluate`] runs the generated code for `f64` (the options
    /// ask for it and the code covers this model).
    pub fn uses_generated_evaluation(&self) -> bool {
        self.options.evaluation == Evaluator::Generated
            && self.generated_params().is_some()
            && self.generated_rhs_params().is_some()
    }

    /// Parameters of the generated evaluation, `None` if it does not cover
    /// this model (recorded on the first call).
    pub(crate) fn generated_params(&self) -> Option<&[f64]> {
        self.generated
            .evaluation
            .get_or_init(|| codegen::params(self))
            .as_deref()
    }

    /// Parameters of the generated right-hand side, `None` if it does not
    /// cover this model (recorded on the first call).
    pub(crate) fn generated_rhs_params(&self) -> Option<&[f64]> {
        self.generated
            .rhs
            .get_or_init(|| codegen::rhs_params(self))
            .as_deref()
    }
}

/// State derivative (q̇, q̈) as a flat 14-vector.
pub fn state_derivative<S: Scalar>(m: &Model, x: &[S; 2 * N_DOF], u: &Inputs) -> [S; 2 * N_DOF] {
    let q: [S; N_DOF] = std::array::from_fn(|i| x[i]);
    let qd: [S; N_DOF] = std::array::from_fn(|i| x[N_DOF + i]);
    let qdd = rhs(m, &q, &qd, u).qdd;
    std::array::from_fn(|i| if i < N_DOF { qd[i] } else { qdd[i - N_DOF] })
}
