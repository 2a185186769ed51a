//! Manoeuvres, the rider, runs and their outputs: the comparison workbench
//! shared by the symbolic model and (later) the multibody model.
//!
//! A [`Manoeuvre`] (TOML, [`manoeuvre`]) says what the inputs and the rider
//! do over time; [`run::run`] drives any [`Plant`] through it at the control
//! rate and records samples at the output rate; [`output`] writes them as CSV
//! and JSON, atomically. [`steady_turn`] is the paper's Sec. VII
//! verification that `awd reproduce` runs.
//!
//! SI units and radians throughout; degrees appear only in reports, in fields
//! named `_deg`.

#![warn(missing_docs)]

pub mod awd;
pub mod budget;
pub mod comparison;
pub mod controls;
pub mod family_modes;
pub mod family_report;
pub mod figures;
pub mod manoeuvre;
pub mod mcap_log;
pub mod modal_report;
pub mod multibody_locus;
pub mod multibody_plant;
pub mod output;
pub mod overrides;
pub mod plant;
pub mod profile;
pub mod ranges;
pub mod regress;
pub mod report;
pub mod rider;
pub mod road_file;
pub mod run;
pub mod sha256;
pub mod signals;
pub mod single_run;
pub mod staging;
pub mod steady_family;
pub mod steady_turn;
pub mod sweep_plan;
pub mod trim_report;

pub use controls::Controls;
pub use manoeuvre::{Manoeuvre, ManoeuvreError};
pub use output::OutputError;
pub use plant::{Plant, RunFailure};
pub use profile::Profile;
pub use rider::{Pi, Pid, Rider};
pub use run::{RunResult, RunSummary, Sample};
