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
//! Two families are generated ([`Family`], [`RhsFamily`]): thin discs
//! without the pitch constraint (`generated/thin/`, `thin_rhs/`) and the
//! toroidal model of [`crate::Options::toroidal`] (`generated/toroidal/`,
//! `toroidal_rhs/`, and `toroidal_transfer_rhs/` for its right-hand side
//! with the quasi-static load transfer, the comparison suite's
//! `symbolic_toroidal`: a fixed number of load iterations, straight-line).
//! The toroidal model's pitch μ(φ, δ) comes from a Newton iteration whose
//! trip count depends on the values ([`crate::pitch::solve`]), which a
//! straight-line tape cannot hold; so the converged f64 pitch μ0 is an
//! extra input (the last one), and what the AD path does from it — the
//! [`crate::pitch::REFINE_STEPS`] Newton steps in the generic scalar
//! ([`crate::pitch::refine`], no branch on values), the implicit-function
//! partials μφ, μδ and everything downstream — is recorded through the seam
//! [`crate::ad::evaluate_ad_from`] / [`crate::kinematics::pose_from`], which
//! the AD path itself runs with μ0 from [`crate::pitch::start`]. At run
//! time [`crate::dynamics`] solves μ0 by that f64 Newton (NaN when it
//! fails, as on the AD path) and calls the generated code.
//!
//! `cargo test -p symbolic --test generated` regenerates the files and fails
//! on any difference (`AWD_REGENERATE=1` writes them).

pub mod emit;
pub mod expr;
pub mod fields;
pub mod scalar;

use crate::ad::{evaluate_ad_from, rhs_from_evaluation};
use crate::coords::N_DOF;
use crate::generated::{thin, thin_rhs, toroidal, toroidal_rhs, toroidal_transfer_rhs};
use crate::kinematics::pitch_start;
use crate::model::{FrontContact, LoadModel, Model, TireShape};
pub use emit::{File, emit};
use expr::Expr;
pub use expr::Recording;

/// The option sets a generated evaluation covers (structure permitting).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Thin discs, no pitch constraint: `generated/thin/`.
    Thin,
    /// Torus tires with the pitch constraint ([`crate::Options::toroidal`]):
    /// `generated/toroidal/`, the f64 Newton's pitch μ0 the last input.
    Toroidal,
}

impl Family {
    /// The family model `m`'s options belong to, if any.
    pub fn of(m: &Model) -> Option<Self> {
        match (m.options.tire_shape, m.options.front_contact) {
            (TireShape::Thin, FrontContact::Free) => Some(Self::Thin),
            (TireShape::Toroidal, FrontContact::Exact) => Some(Self::Toroidal),
            _ => None,
        }
    }

    /// Signature of the family's generated evaluation.
    fn signature(self) -> u64 {
        match self {
            Self::Thin => thin::SIGNATURE,
            Self::Toroidal => toroidal::SIGNATURE,
        }
    }
}

/// The option sets a generated right-hand side covers (structure
/// permitting): an evaluation [`Family`] and the tire loads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RhsFamily {
    /// [`Family::Thin`], static loads (the default options):
    /// `generated/thin_rhs/`.
    Thin,
    /// [`Family::Toroidal`], static loads ([`crate::Options::toroidal`]):
    /// `generated/toroidal_rhs/`.
    Toroidal,
    /// [`Family::Toroidal`] with the quasi-static load transfer (the
    /// comparison suite's `symbolic_toroidal`):
    /// `generated/toroidal_transfer_rhs/`.
    ToroidalTransfer,
}

impl RhsFamily {
    /// The family model `m`'s options belong to, if any.
    pub fn of(m: &Model) -> Option<Self> {
        match (Family::of(m)?, m.options.loads) {
            (Family::Thin, LoadModel::Static) => Some(Self::Thin),
            (Family::Toroidal, LoadModel::Static) => Some(Self::Toroidal),
            (Family::Toroidal, LoadModel::QuasiStaticTransfer) => Some(Self::ToroidalTransfer),
            (Family::Thin, LoadModel::QuasiStaticTransfer) => None,
        }
    }

    /// Signature of the family's generated right-hand side.
    fn signature(self) -> u64 {
        match self {
            Self::Thin => thin_rhs::SIGNATURE,
            Self::Toroidal => toroidal_rhs::SIGNATURE,
            Self::ToroidalTransfer => toroidal_transfer_rhs::SIGNATURE,
        }
    }
}

/// Record the evaluation of model `m` with the inputs q (ids 0..7), q̇
/// (ids 7..14) and, with the pitch constraint, the f64 Newton's pitch μ0
/// (id 14) from which [`crate::pitch::refine`] starts. The recording point
/// q = q̇ = 0 (μ0 the pitch there) only sets the values the nodes carry; the
/// kinematics has no branch on them (the value-dependent Newton iteration is
/// what μ0 stands for: it runs in f64 before the generated code).
pub fn record(m: &Model) -> Recording {
    expr::reset();
    let x = inputs::<{ 2 * N_DOF }>();
    let (q, qd) = (part(&x, 0), part(&x, 1));
    let mu0 = pitch_input(m, &q, 2 * N_DOF);
    let ev = evaluate_ad_from(m, &q, &qd, mu0);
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
/// q̇ and the inputs' generalized forces (ids 0..7, 7..14, 14..21) and,
/// with the pitch constraint, μ0 (id 21) as in [`record`].
pub fn record_rhs(m: &Model) -> Recording {
    expr::reset();
    let x = inputs::<{ 3 * N_DOF }>();
    let (q, qd, qi) = (part(&x, 0), part(&x, 1), part(&x, 2));
    let mu0 = pitch_input(m, &q, 3 * N_DOF);
    let r = rhs_from_evaluation(m, &q, &evaluate_ad_from(m, &q, &qd, mu0), &qi);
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

/// With the pitch constraint, input `id` standing for μ0 (its value the
/// f64 Newton's pitch at the recording point q); `None` without.
fn pitch_input(m: &Model, q: &[Expr; N_DOF], id: usize) -> Option<Expr> {
    pitch_start(m, q).map(|mu0| Expr::var(id as u32, mu0))
}

/// Whether the options are those a generated evaluation covers (structure
/// permitting): thin discs without the pitch constraint, or torus tires with
/// it (the right-hand side also needs loads [`RhsFamily`] covers).
pub fn covers(m: &Model) -> bool {
    Family::of(m).is_some()
}

/// The parameters `k` of the generated evaluation of model `m`'s family,
/// or `None` when its recording does not have the generated structure.
pub fn params(m: &Model) -> Option<Box<[f64]>> {
    let family = Family::of(m)?;
    checked(record(m), family.signature())
}

/// The parameters `k` of the generated right-hand side of model `m`'s
/// family, or `None` when its recording does not have the generated
/// structure.
pub fn rhs_params(m: &Model) -> Option<Box<[f64]>> {
    let family = RhsFamily::of(m)?;
    checked(record_rhs(m), family.signature())
}

/// The recording's parameters if its signature is `signature`.
fn checked(rec: Recording, signature: u64) -> Option<Box<[f64]>> {
    (rec.signature() == signature).then(|| rec.tape.consts.into_boxed_slice())
}
