//! Generated straight-line equations (see [`crate::codegen`]); the files
//! here are written by the generator and checked by a test, never edited.

// The generated folders' own `pub mod sizes;` has no doc comment and these
// files may not be edited by hand: each folder is generated from the energies
// and documented at its generator (`crate::codegen::emit`), so missing_docs is
// allowed inside them. A generator that emits the doc (and a regeneration)
// would lift this.

/// Thin-disc tires, no pitch constraint: M(q), the Lagrangian terms, T, V,
/// p and the contact kinematics of `dynamics::evaluate_ad` at x = (q, q̇)
/// ([`crate::codegen::Family::Thin`]).
#[allow(missing_docs)]
pub mod thin;
/// Thin-disc tires, no pitch constraint, default options: the right-hand
/// side (q̈, the contacts, M, v_A) at x = (q, q̇, Q_inputs)
/// ([`crate::codegen::RhsFamily::Thin`]).
#[allow(missing_docs)]
pub mod thin_rhs;
/// Torus tires with the pitch constraint ([`crate::Options::toroidal`]):
/// the evaluation at x = (q, q̇, μ0), μ0 the f64 Newton's pitch
/// ([`crate::codegen::Family::Toroidal`]).
#[allow(missing_docs)]
pub mod toroidal;
/// Torus tires with the pitch constraint, static loads: the right-hand side
/// at x = (q, q̇, Q_inputs, μ0) ([`crate::codegen::RhsFamily::Toroidal`]).
#[allow(missing_docs)]
pub mod toroidal_rhs;
/// Torus tires with the pitch constraint and the quasi-static load transfer
/// (the comparison suite's `symbolic_toroidal`): the right-hand side at
/// x = (q, q̇, Q_inputs, μ0) ([`crate::codegen::RhsFamily::ToroidalTransfer`]).
#[allow(missing_docs)]
pub mod toroidal_transfer_rhs;
