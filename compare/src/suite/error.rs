//! Why a suite could not be set up: a refused file, an unknown model, a
//! name used twice, nothing to run. Every error before any work.

use std::path::PathBuf;

use vehicle::VehicleError;

use crate::scenario::manoeuvre::ManoeuvreError;

/// Why a suite could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum SuiteError {
    /// The vehicle file was refused.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// A manoeuvre file was refused.
    #[error(transparent)]
    Manoeuvre(#[from] ManoeuvreError),
    /// A model name is not one of [`MODELS`](crate::suite::table::MODELS).
    #[error("unknown model `{name}`: the models are {known:?}")]
    UnknownModel {
        /// The name given.
        name: String,
        /// The known names.
        known: Vec<String>,
    },
    /// Two manoeuvre files share a name (their outputs would collide).
    #[error("{file}: manoeuvre name `{name}` is used twice in the suite")]
    DuplicateName {
        /// The second file.
        file: PathBuf,
        /// The name.
        name: String,
    },
    /// The suite has nothing to run.
    #[error("the suite has no {0}")]
    Empty(&'static str),
}
