//! The one description of the motorcycle that both models are built from.
//!
//! [`Vehicle`] is an immutable, validated parameter set in the paper's
//! notation (Bonci, Longhi, Scala, IEEE Access 2020; Sharp-style geometry),
//! read from TOML. [`tire`] holds the tire laws as pure functions, generic
//! over the scalar so that models can differentiate through them. Nothing
//! here integrates or knows about dynamics.
//!
//! Axes follow the paper: x forward, y right, z down; SI units, angles in
//! radians.

#![warn(missing_docs)]

mod axle;
mod check;
pub mod error;
pub mod field;
mod file;
pub mod friction;
pub mod friction_ellipse;
pub mod inertia;
mod multibody_rules;
pub mod multibody_spec;
pub mod pacmc;
pub mod ranges;
pub mod scalar;
pub mod slip;
pub mod spec;
pub mod tire;
mod tire_params;
mod validate;

pub use error::VehicleError;
pub use field::{FieldChecker, InvalidField};
pub use friction::{FrictionMap, FrictionPatch};
pub use inertia::Inertia;
pub use ranges::{Range, fmt_exact, fmt_value};
pub use scalar::Scalar;
pub use spec::*;
