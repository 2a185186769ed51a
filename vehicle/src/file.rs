//! Reading a vehicle file: parse the TOML ([`Vehicle::from_toml_str`]),
//! then apply every rule of [`crate::validate`].

use std::path::Path;

use crate::error::{VehicleError, toml_error_site};
use crate::spec::Vehicle;
use crate::validate::check;

impl Vehicle {
    /// Read, parse and validate a vehicle file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, VehicleError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| VehicleError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text, path)
    }

    /// Parse and validate TOML text; `file` names the source in errors.
    pub fn from_toml_str(text: &str, file: &Path) -> Result<Self, VehicleError> {
        let v: Vehicle = toml::from_str(text).map_err(|e| {
            let site = toml_error_site(text, &e);
            let field = site
                .field
                .map_or_else(String::new, |f| format!("field `{f}`: "));
            VehicleError::Parse {
                file: file.to_path_buf(),
                message: format!(
                    "line {}, column {}: {field}{}",
                    site.line,
                    site.column,
                    e.message()
                ),
            }
        })?;
        v.validate(file)?;
        Ok(v)
    }

    /// Check every rule; the first violation is returned.
    pub fn validate(&self, file: &Path) -> Result<(), VehicleError> {
        check(self, file)
    }
}
