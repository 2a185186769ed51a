//! Closed-form equations of motion, generated: the scalar-generic
//! [`crate::ad::evaluate_ad`] (T, V, their dual-number derivatives, M,
//! the Lagrangian terms and the contact kinematics) is run once with the
//! expression scalar [`expr::Expr`], which records it as a hash-consed
//! graph (common subexpressions merged as they appear), and the graph is
//! emitted as straight-line Rust ([`emit`]) into a folder of
//! `src/generated/`, split into parts of at most [`emit::PART_LINES`]
//! statements (no generated file is long).
//!
//! The derivatives are the forward-mode dual numbers of the AD path run on
//! the tape, so the generated code performs the AD path's own floating-point
//! operations, minus the ones folded away (x·0, x·1, x + 0, repeated
//! subexpressions). The vehicle's numbers are not baked in: every constant
//! other than 0 and 1 is a parameter `k[i]`, and [`params`] records the
//! model at hand and hands out its constants when its structure (the tape's
//! signature) is the one the file was generated from; otherwise the AD path
//! runs.
//!
//! The right-hand side the simulator integrates is recorded whole the same
//! way ([`record_rhs`]: with the tire law, the drag and the Cholesky solve
//! of M q̈ = f) into `generated/thin_rhs/`.
//!
//! `cargo test -p symbolic --test generated` regenerates the files and fails
//! on any difference (`AWD_REGENERATE=1` writes them).

pub mod emit;
pub mod expr;
pub mod fields;
pub mod scalar;

use crate::ad::{evaluate_ad, rhs_from_evaluation};
use crate::coords::N_DOF;
use crate::generated::{thin, thin_rhs};
use crate::model::{FrontContact, Model, TireShape};
pub use emit::{File, emit};
use expr::Expr;
pub use expr::Recording;

/// Record the evaluation of model `m` with the inputs q (ids 0..7) and q̇
/// (ids 7..14). The recording point q = q̇ = 0 only sets the values the
/// nodes carry; the thin-disc kinematics has no branch on them.
pub fn record(m: &Model) -> Recording {
    expr::reset();
    let x = inputs::<{ 2 * N_DOF }>();
    let (q, qd) = (part(&x, 0), part(&x, 1));
    let ev = evaluate_ad(m, &q, &qd);
    let mut outputs = Vec::new();
    fields::visit(&ev, &mut |name, e: Expr| outputs.push((name, e.id)));
    Recording {
        tape: expr::take(),
        outputs,
    }
}

/// Record the right-hand side [`crate::dynamics::rhs_with_input_forces`]
/// of model `m`
/// (evaluation, tire and drag forces, Cholesky solve) with the inputs q,
/// q̇ and the inputs' generalized forces (ids 0..7, 7..14, 14..21).
pub fn record_rhs(m: &Model) -> Recording {
    expr::reset();
    let x = inputs::<{ 3 * N_DOF }>();
    let (q, qd, qi) = (part(&x, 0), part(&x, 1), part(&x, 2));
    let r = rhs_from_evaluation(m, &q, &evaluate_ad(m, &q, &qd), &qi);
    let mut outputs = Vec::new();
    fields::visit_rhs(&r, &mut |name, e: Expr| outputs.push((name, e.id)));
    Recording {
        tape: expr::take(),
        outputs,
    }
}

/// N recording inputs `x[i]`.
fn inputs<const N: usize>() -> [Expr; N] {
    std::array::from_fn(|i| Expr::var(i as u32, 0.0))
}

/// The `j`-th block of N_DOF inputs.
fn part<const N: usize>(x: &[Expr; N], j: usize) -> [Expr; N_DOF] {
    std::array::from_fn(|i| x[j * N_DOF + i])
}

/// Whether the options are those the generated thin-disc file covers
/// (structure permitting): thin discs without the pitch constraint.
pub fn covers(m: &Model) -> bool {
    m.options.tire_shape == TireShape::Thin && m.options.front_contact == FrontContact::Free
}

/// The parameters `k` of the generated thin-disc evaluation for model `m`,
/// or `None` when its recording does not have the generated structure.
pub fn params(m: &Model) -> Option<Box<[f64; thin::N_PARAMS]>> {
    checked(covers(m).then(|| record(m))?, thin::SIGNATURE)
}

/// The parameters `k` of the generated thin-disc right-hand side for model
/// `m`, or `None` when its recording does not have the generated structure.
pub fn rhs_params(m: &Model) -> Option<Box<[f64; thin_rhs::N_PARAMS]>> {
    checked(covers(m).then(|| record_rhs(m))?, thin_rhs::SIGNATURE)
}

/// The recording's parameters if its signature is `signature`.
fn checked<const N: usize>(rec: Recording, signature: u64) -> Option<Box<[f64; N]>> {
    if rec.signature() != signature {
        return None;
    }
    let k: Box<[f64]> = rec.tape.consts.into_boxed_slice();
    k.try_into().ok()
}
