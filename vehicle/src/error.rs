//! Errors of reading and validating a vehicle file.

use std::path::PathBuf;

/// Why a vehicle description was refused. Every variant names the file; a
/// rule violation also names the field, its value and the rule it breaks.
#[derive(Debug, thiserror::Error)]
pub enum VehicleError {
    /// The file could not be read.
    #[error("{file}: cannot read the vehicle file: {source}")]
    Io {
        file: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// The file is not valid TOML for the vehicle schema (syntax, a missing
    /// or unknown field, a wrong type). The message carries the field path.
    #[error("{file}: {message}")]
    Parse { file: PathBuf, message: String },
    /// A field holds a value that breaks a physical or consistency rule.
    #[error("{file}: field `{field}` = {value}: {rule}")]
    Invalid {
        file: PathBuf,
        field: String,
        value: String,
        rule: String,
    },
}
