//! The one place every loader of the scenario files checks its fields:
//! [`ManoeuvreError`], its [`Checker`] (the vehicle crate's one
//! [`FieldChecker`]: file, field, value, rule), and the TOML parse-error
//! locator.

use std::path::{Path, PathBuf};

use vehicle::{FieldChecker, InvalidField};

/// Why a manoeuvre file was refused. Every variant names the file; a rule
/// violation also names the field path, its value and the rule.
#[derive(Debug, thiserror::Error)]
pub enum ManoeuvreError {
    /// The file could not be read.
    #[error("{file}: cannot read the manoeuvre file: {source}")]
    Io {
        /// The file as given.
        file: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// Not valid TOML for the schema: syntax, a missing or unknown field
    /// (an unknown input name among them) or a wrong type.
    #[error("{file}:{line}:{column}: {}{message}", field_prefix(.field.as_deref()))]
    Parse {
        /// The file as given.
        file: PathBuf,
        /// 1-based line of the offending text [-].
        line: usize,
        /// 1-based column of the offending text [-].
        column: usize,
        /// Dotted path of the table or key where the error was found, if
        /// it could be located.
        field: Option<String>,
        /// The parser's message, naming the field or value at fault.
        message: String,
    },
    /// A field holds a value that breaks a rule.
    #[error("{file}: field `{field}` = {value}: {rule}")]
    Invalid {
        /// The file as given.
        file: PathBuf,
        /// Dotted field path, e.g. `inputs.tau_steer.width_s`.
        field: String,
        /// The offending value as written.
        value: String,
        /// The rule it breaks.
        rule: String,
    },
}

/// "field `path`: " for a located parse error, else nothing.
fn field_prefix(field: Option<&str>) -> String {
    field.map_or_else(String::new, |f| format!("field `{f}`: "))
}

/// The scenario files' field checker: the one [`FieldChecker`] of every
/// input file, with the errors as [`ManoeuvreError`].
pub(crate) type Checker<'a> = FieldChecker<'a, ManoeuvreError>;

impl From<InvalidField> for ManoeuvreError {
    fn from(e: InvalidField) -> Self {
        let InvalidField {
            file,
            field,
            value,
            rule,
        } = e;
        ManoeuvreError::Invalid {
            file,
            field,
            value,
            rule,
        }
    }
}

/// Turn a TOML error into a [`ManoeuvreError::Parse`] with the line, the
/// column and, where it can be located, the dotted field path.
pub(crate) fn parse_error(text: &str, file: &Path, e: &toml::de::Error) -> ManoeuvreError {
    let site = vehicle::error::toml_error_site(text, e);
    let start = e.span().map_or(0, |s| s.start).min(text.len());
    ManoeuvreError::Parse {
        file: file.to_path_buf(),
        line: site.line,
        column: site.column,
        field: site.field.or_else(|| {
            text.is_char_boundary(start)
                .then(|| field_path_at(text, start))
                .flatten()
        }),
        message: e.message().to_string(),
    }
}

/// Characters of a bare TOML key or dotted key.
fn is_key_text(s: &str) -> bool {
    !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | ' '))
}

/// The table header name of a `[a.b]` or `[[a.b]]` line, if it is one.
fn header_name(line: &str) -> Option<String> {
    let l = line.split('#').next().unwrap_or("").trim();
    let inner = l.strip_prefix('[')?.strip_suffix(']')?;
    let inner = inner.strip_prefix('[').unwrap_or(inner);
    let inner = inner.strip_suffix(']').unwrap_or(inner).trim();
    is_key_text(inner).then(|| {
        inner
            .split('.')
            .map(str::trim)
            .collect::<Vec<_>>()
            .join(".")
    })
}

/// Best-effort dotted path of the key or table at byte `offset`: the last
/// table header before it, plus the key of its line.
fn field_path_at(text: &str, offset: usize) -> Option<String> {
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let this_line = &text[line_start..line_end];
    if let Some(h) = header_name(this_line) {
        return Some(h);
    }
    let header = text[..line_start].lines().rev().find_map(header_name);
    let key = this_line
        .split_once('=')
        .map(|(k, _)| k.trim())
        .filter(|k| is_key_text(k))
        .map(|k| k.split('.').map(str::trim).collect::<Vec<_>>().join("."));
    match (header, key) {
        (Some(h), Some(k)) => Some(format!("{h}.{k}")),
        (Some(h), None) => Some(h),
        (None, Some(k)) => Some(k),
        (None, None) => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn field_path_of_key_inline_and_header() {
        let t = "a = 1\n[inputs]\ntau_x = { kind = 'constant' }\n[rider.speed] # c\nkp = 2\n";
        let at = |s: &str| field_path_at(t, t.find(s).unwrap());
        assert_eq!(at("a = 1").as_deref(), Some("a"));
        assert_eq!(at("tau_x").as_deref(), Some("inputs.tau_x"));
        assert_eq!(at("{ kind").as_deref(), Some("inputs.tau_x"));
        assert_eq!(at("[rider").as_deref(), Some("rider.speed"));
        assert_eq!(at("kp").as_deref(), Some("rider.speed.kp"));
    }
}
