//! Changing a few fields of a vehicle or manoeuvre by dotted key
//! (`geometry.trail`, `initial.speed_mps`), validated exactly as a file.
//!
//! The description is serialized to its TOML table, each key is set in it,
//! and the text is read back through the same loader as a file
//! ([`Vehicle::from_toml_str`], [`Manoeuvre::from_toml_str`]): a value that
//! breaks a rule gets the message a file with that value would get, and an
//! unknown key gets the parser's "unknown field" message. Used by parameter
//! sweeps (`crate::sweep_plan`) and the Python package.

use std::path::Path;

use vehicle::{Vehicle, VehicleError};

use crate::scenario::manoeuvre::{Manoeuvre, ManoeuvreError};

/// Why a set of changes was refused.
#[derive(Debug, thiserror::Error)]
pub enum OverrideError {
    /// The key cannot be set: empty, or a part of it holds a value that is
    /// not a table.
    #[error("key `{key}`: {reason}")]
    Key {
        /// The dotted key as given.
        key: String,
        /// Why it cannot be set.
        reason: String,
    },
    /// The changed vehicle breaks a rule (the message of a file with the
    /// same values).
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// The changed manoeuvre breaks a rule (likewise).
    #[error(transparent)]
    Manoeuvre(#[from] ManoeuvreError),
    /// The description could not be written as TOML (e.g. a non-table root).
    #[error("cannot write the description as TOML: {0}")]
    Serialize(String),
}

/// Set `key` (dotted, e.g. `drive.front_split`) to `value` in `table`,
/// creating missing tables on the way; an existing non-table part is an error.
pub fn set_dotted(
    table: &mut toml::Table,
    key: &str,
    value: toml::Value,
) -> Result<(), OverrideError> {
    let bad = |reason: String| OverrideError::Key {
        key: key.to_string(),
        reason,
    };
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(bad("every part of a dotted key must be non-empty".into()));
    }
    let (last, parents) = parts
        .split_last()
        .ok_or_else(|| bad("the key is empty".into()))?;
    let mut here = table;
    for (i, p) in parents.iter().enumerate() {
        let entry = here
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        here = match entry {
            toml::Value::Table(t) => t,
            other => {
                return Err(bad(format!(
                    "`{}` holds a {}, not a table",
                    parts[..=i].join("."),
                    other.type_str()
                )));
            }
        };
    }
    here.insert(last.to_string(), value);
    Ok(())
}

/// The TOML text of `value` with every change applied.
fn changed_text<T: serde::Serialize>(
    value: &T,
    changes: &[(String, toml::Value)],
) -> Result<String, OverrideError> {
    let mut table =
        toml::Table::try_from(value).map_err(|e| OverrideError::Serialize(e.to_string()))?;
    for (k, v) in changes {
        set_dotted(&mut table, k, v.clone())?;
    }
    toml::to_string(&table).map_err(|e| OverrideError::Serialize(e.to_string()))
}

/// The TOML text of a vehicle, as a file would hold it.
pub fn vehicle_toml(v: &Vehicle) -> Result<String, OverrideError> {
    changed_text(v, &[])
}

/// The TOML text of a manoeuvre, as a file would hold it.
pub fn manoeuvre_toml(m: &Manoeuvre) -> Result<String, OverrideError> {
    changed_text(m, &[])
}

/// `v` with `changes` applied, read back as the file `file` would be.
pub fn vehicle_with(
    v: &Vehicle,
    file: &Path,
    changes: &[(String, toml::Value)],
) -> Result<Vehicle, OverrideError> {
    let text = changed_text(v, changes)?;
    Ok(Vehicle::from_toml_str(&text, file)?)
}

/// `m` with `changes` applied, read back as the file `file` would be
/// (a road file is found relative to `file`, as for the original).
pub fn manoeuvre_with(
    m: &Manoeuvre,
    file: &Path,
    changes: &[(String, toml::Value)],
) -> Result<Manoeuvre, OverrideError> {
    let text = changed_text(m, changes)?;
    Ok(Manoeuvre::from_toml_str(&text, file)?)
}
