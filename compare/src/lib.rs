//! Manoeuvres, the rider, runs and their outputs: the comparison workbench
//! shared by the symbolic model and the multibody machine.
//!
//! The crate is in rooms, each a folder whose `mod.rs` says its job and what
//! it may use (`docs/architecture.md` draws the data flow):
//!
//! | room | holds |
//! |---|---|
//! | [`catalogue`] | every model by name ([`ModelId`]) and the one way to build and run it |
//! | [`scenario`] | what is asked: the [`Manoeuvre`] file, [`Profile`]s, the [`Rider`], the road, sweeps, ranges, budgets |
//! | [`observation`] | the signals every plant reports |
//! | [`signals`] | the observation as one table of named signals (the CSV's and the observation vector's) |
//! | [`plant`] | the [`Plant`] trait, the symbolic and multibody adapters, the control tick |
//! | [`run`] | the loop: [`run::run`] drives a plant through a manoeuvre |
//! | [`analysis`] | what the runs mean: errors, metrics, steady turn, family, AWD, loci |
//! | [`suite`] | which manoeuvres on which models (a table), the parallel runner, the summary |
//! | [`report`] | everything written: figures, Markdown, `summary.json`, CSV, MCAP |
//! | [`regress`] | the golden-file gate |
//!
//! SI units and radians throughout; degrees appear only in reports, in fields
//! named `_deg`.

#![warn(missing_docs)]

pub mod analysis;
pub mod catalogue;
pub mod observation;
pub mod overrides;
pub mod parallel;
pub mod plant;
pub mod regress;
pub mod report;
pub mod run;
pub mod scenario;
pub mod signals;
pub mod single_run;
pub mod suite;
pub mod sweep_plan;
pub mod text_table;

pub use catalogue::ModelId;
pub use catalogue::{PlantBuildError, Setup, StartError, StepError, StepPlant};
pub use observation::{Observation, WheelSignals};
pub use plant::controller::Controller;
pub use plant::controls::Controls;
pub use plant::multibody_plant::MultibodyPlant;
pub use plant::symbolic_plant::{initial_state, symbolic_plant, symbolic_plant_for};
pub use plant::{Inputs, Plant, RunFailure};
pub use report::OutputError;
pub use run::{RunResult, RunSummary, Sample};
pub use scenario::manoeuvre::{Manoeuvre, ManoeuvreError};
pub use scenario::profile::Profile;
pub use scenario::rider::{Pi, Pid, Rider};
pub use suite::{Suite, SuiteConfig};
