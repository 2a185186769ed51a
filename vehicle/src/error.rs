//! Errors of reading and validating a vehicle file.

use std::path::PathBuf;

use crate::field::InvalidField;

/// Why a vehicle description was refused. Every variant names the file; a
/// rule violation also names the field, its value and the rule it breaks.
#[derive(Debug, thiserror::Error)]
pub enum VehicleError {
    /// The file could not be read.
    #[error("{file}: cannot read the vehicle file: {source}")]
    Io {
        /// The file as given.
        file: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// The file is not valid TOML for the vehicle schema (syntax, a missing
    /// or unknown field, a wrong type). The message carries the field path.
    #[error("{file}: {message}")]
    Parse {
        /// The file as given.
        file: PathBuf,
        /// The parser's message, prefixed with the line, the column and (where
        /// known) the field.
        message: String,
    },
    /// A field holds a value that breaks a physical or consistency rule.
    #[error("{file}: field `{field}` = {value}: {rule}")]
    Invalid {
        /// The file as given.
        file: PathBuf,
        /// Dotted field path, e.g. `wheels.rear.spin_inertia`.
        field: String,
        /// The value as shown to the user (a number exactly as parsed).
        value: String,
        /// The rule it breaks.
        rule: String,
    },
}

impl From<InvalidField> for VehicleError {
    fn from(e: InvalidField) -> Self {
        let InvalidField {
            file,
            field,
            value,
            rule,
        } = e;
        VehicleError::Invalid {
            file,
            field,
            value,
            rule,
        }
    }
}

/// Where a TOML error lies and the field it is about, for messages a user
/// can act on.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TomlErrorSite {
    /// 1-based line of the offending text [-].
    pub line: usize,
    /// 1-based column of the offending text [-].
    pub column: usize,
    /// Dotted path of the field at fault: for a missing or unknown field the
    /// field itself (`initial.speed_mps`), else the value's key; `None` for a
    /// syntax error the parser could not tie to a key.
    pub field: Option<String>,
}

/// Locate `e`, an error of parsing `text`: line and column from its span,
/// the field from the key path the deserializer records plus the field a
/// "missing field `x`" or "unknown field `x`" message names.
pub fn toml_error_site(text: &str, e: &toml::de::Error) -> TomlErrorSite {
    let start = e.span().map_or(0, |s| s.start).min(text.len());
    let start = (0..=start)
        .rev()
        .find(|&i| text.is_char_boundary(i))
        .unwrap_or(0);
    let before = &text[..start];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before[line_start..].chars().count() + 1;
    // Without its input the error prints its key path as a last line
    // "in `a.b`" (the only public view of it).
    let mut bare = e.clone();
    bare.set_input(None);
    let shown = bare.to_string();
    let table = shown
        .lines()
        .last()
        .and_then(|l| l.strip_prefix("in `"))
        .and_then(|l| l.strip_suffix('`'))
        .map(str::to_string);
    let named = ["missing field `", "unknown field `"]
        .iter()
        .find_map(|p| e.message().strip_prefix(p))
        .and_then(|rest| rest.split('`').next())
        .map(str::to_string);
    let field = match (table, named) {
        (Some(t), Some(n)) => Some(format!("{t}.{n}")),
        (None, Some(n)) => Some(n),
        (Some(t), None) => Some(t),
        (None, None) => None,
    };
    TomlErrorSite {
        line,
        column,
        field,
    }
}
