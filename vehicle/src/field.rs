//! The one field checker of every input file (vehicle, manoeuvre, road, a
//! stepping plant's arguments): [`InvalidField`] names the file, the field,
//! its value and the rule; [`FieldChecker`] builds it for one file and hands
//! it to that file's own error type, so each loader keeps its error enum.

use std::fmt::Display;
use std::marker::PhantomData;
use std::path::{Path, PathBuf};

use crate::ranges::{Range, fmt_exact, fmt_value};

/// A field of a file whose value breaks a rule.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: field `{field}` = {value}: {rule}", file.display())]
pub struct InvalidField {
    /// The file as given.
    pub file: PathBuf,
    /// Dotted field path, e.g. `wheels.rear.spin_inertia`.
    pub field: String,
    /// The value as shown to the user (a number exactly as parsed).
    pub value: String,
    /// The rule it breaks.
    pub rule: String,
}

/// Builds the [`InvalidField`] errors of one file, fields named under a
/// prefix (e.g. `multibody.`), as the file's own error type `E`.
pub struct FieldChecker<'a, E> {
    file: &'a Path,
    prefix: &'static str,
    error: PhantomData<fn() -> E>,
}

impl<'a, E: From<InvalidField>> FieldChecker<'a, E> {
    /// Rules of the fields of `file`, named under `prefix` ("" for none).
    pub fn new(file: &'a Path, prefix: &'static str) -> Self {
        Self {
            file,
            prefix,
            error: PhantomData,
        }
    }

    /// The file the errors name.
    pub fn file(&self) -> &Path {
        self.file
    }

    /// A field whose value, shown as `shown` (a list, a string, a count),
    /// breaks `rule`.
    pub fn fail_text(&self, field: &str, shown: impl Display, rule: impl Into<String>) -> E {
        E::from(InvalidField {
            file: self.file.to_path_buf(),
            field: format!("{}{field}", self.prefix),
            value: shown.to_string(),
            rule: rule.into(),
        })
    }

    /// A field whose number `v` breaks `rule`; `v` is shown exactly as
    /// parsed ([`fmt_exact`]), so a value just past a bound never prints as
    /// the bound.
    pub fn fail(&self, field: &str, v: f64, rule: impl Into<String>) -> E {
        self.fail_text(field, fmt_exact(v), rule)
    }

    /// [`FieldChecker::fail`] for a value computed from the field (a
    /// determinant, a sum of moments), not the user's: shown with
    /// [`fmt_value`]'s six significant digits.
    pub fn fail_derived(&self, field: &str, v: f64, rule: impl Into<String>) -> E {
        self.fail_text(field, fmt_value(v), rule)
    }

    /// A finite number.
    pub fn finite(&self, field: &str, v: f64) -> Result<(), E> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(self.fail(field, v, "must be a finite number"))
        }
    }

    /// A finite number above zero.
    pub fn positive(&self, field: &str, v: f64) -> Result<(), E> {
        self.finite(field, v)?;
        if v > 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, v, "must be positive"))
        }
    }

    /// The documented physical range of the field ([`crate::ranges`], or a
    /// loader's own table), checked by [`Range::check`].
    pub fn within(&self, field: &str, v: f64, range: &Range) -> Result<(), E> {
        range.check(v).map_err(|rule| self.fail(field, v, rule))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the message format the docs show (docs/input-ranges.md).
    /// Bug caught: a prefix dropped, a value rounded, a rule lost.
    #[test]
    fn an_invalid_field_names_file_prefixed_field_exact_value_and_rule() {
        let k: FieldChecker<'_, InvalidField> =
            FieldChecker::new(Path::new("v.toml"), "multibody.");
        let e = k
            .within(
                "tires.rear.radial_stiffness",
                1.000000001e8,
                &Range::new(100.0, 1e8, "N/m", "why"),
            )
            .unwrap_err();
        assert_eq!(e.field, "multibody.tires.rear.radial_stiffness");
        assert_eq!(e.value, "1.000000001e8");
        assert_eq!(
            e.to_string(),
            "v.toml: field `multibody.tires.rear.radial_stiffness` = 1.000000001e8: must lie in [100, 1e8] N/m (why)"
        );
        assert_eq!(k.positive("x", 0.0).unwrap_err().rule, "must be positive");
        assert_eq!(k.finite("x", f64::NAN).unwrap_err().value, "NaN");
        assert_eq!(k.fail_derived("x", 1.0 / 3.0, "r").value, "0.333333");
        assert_eq!(k.fail_text("x", "[]", "r").value, "[]");
    }
}
