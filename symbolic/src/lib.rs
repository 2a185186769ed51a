//! The paper's 7-DOF Lagrangian model of an all-wheel-drive motorcycle.
//!
//! Generalized coordinates q = (X, Y, ψ, φ, δ, θr, θf): inertial position of
//! A, yaw, roll, steer, rear and front wheel spin (paper Sec. III, with the
//! inertial X, Y on eq. 1 of docs/sources.md, paper notes). Kinetic energy T
//! (eqs. 32–43) and potential V are written once, generic over the scalar;
//! the equations of motion M(q) q̈ = f(q, q̇, u) come from them by automatic
//! differentiation.
//!
//! [`Model`] is immutable (built from a [`vehicle::Vehicle`]); [`State`] and
//! [`Inputs`] are plain data.

#![warn(missing_docs)]

pub mod ad;
pub mod balance;
pub mod codegen;
pub mod coords;
mod divergence;
pub mod dynamics;
pub mod energy;
pub mod exponential;
pub mod failure;
pub mod forces;
pub mod generated;
pub mod integrate;
pub mod kinematics;
pub mod linearize;
pub mod model;
pub mod multistep;
pub mod overturning;
pub mod phi;
pub mod pitch;
pub mod plausibility;
pub mod road_friction;
pub mod rotation;
pub mod scene;
pub mod signals;
pub mod sim;
pub mod torus;
pub mod trim;
pub mod types;

pub use coords::{Inputs, N_DOF, State};
pub use model::{
    Evaluator, ForceModel, FrontContact, LoadModel, Model, Options, OptionsError, Overturning,
    TireShape,
};
