//! The drive-split sweep file: a manoeuvre run at several front shares ξ of
//! the drive torque.
//!
//! A sweep file is a manoeuvre file with one more table, `[sweep]`:
//!
//! ```toml
//! [sweep]
//! front_split = [0.0, 0.1, 0.2]   # ξ of each run, in [0, 1], increasing, 0 included
//! labels = ["d1", "d2", "d3"]     # optional names of the runs (default xi_0.10 …)
//! window_t0_s = 20.0              # optional curvature window (default the last 10 s)
//! window_t1_s = 30.0
//! ```
//!
//! The manoeuvre part must not set `front_split` itself.

use std::path::Path;

use serde::{Deserialize, Serialize};
use vehicle::fmt_value;

use crate::scenario::check::{ManoeuvreError, parse_error};
use crate::scenario::manoeuvre::Manoeuvre;

/// Name of the sweep table in a sweep file.
pub const SWEEP_TABLE: &str = "sweep";
/// Length of the default curvature window, ending at the end of the run [s].
pub const DEFAULT_WINDOW_S: f64 = 10.0;

/// The sweep table of a sweep file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// Front shares ξ of the drive torque, one run each: in [0, 1],
    /// strictly increasing, 0 (the RWD reference) included [-].
    pub front_split: Vec<f64>,
    /// Names of the runs, as many as splits; default `xi_0.30` style.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub labels: Option<Vec<String>>,
    /// Start of the curvature window [s]; default the last 10 s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window_t0_s: Option<f64>,
    /// End of the curvature window [s]; default the end of the run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window_t1_s: Option<f64>,
}

/// A manoeuvre run at several drive splits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepManoeuvre {
    /// The manoeuvre, without a `front_split` of its own.
    pub manoeuvre: Manoeuvre,
    /// The splits and the window.
    pub sweep: SweepSpec,
}

/// Only the sweep table of a file; every other key is the manoeuvre's.
#[derive(Deserialize)]
struct SweepOnly {
    sweep: SweepSpec,
}

/// An error naming the file, field, value and rule.
fn invalid(
    file: &Path,
    field: &str,
    value: impl ToString,
    rule: impl Into<String>,
) -> ManoeuvreError {
    ManoeuvreError::Invalid {
        file: file.to_path_buf(),
        field: field.to_string(),
        value: value.to_string(),
        rule: rule.into(),
    }
}

/// Whether a manoeuvre file holds a `[sweep]` table, by a real TOML parse
/// (a `[sweep]` line inside a multi-line string is text, not a table).
pub fn is_sweep_text(text: &str) -> bool {
    toml::de::DeTable::parse(text).is_ok_and(|doc| doc.get_ref().contains_key(SWEEP_TABLE))
}

impl SweepManoeuvre {
    /// Read, parse and validate a sweep file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, ManoeuvreError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| ManoeuvreError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text, path)
    }

    /// Parse and validate the TOML text of a sweep file; `file` names it in errors.
    pub fn from_toml_str(text: &str, file: &Path) -> Result<Self, ManoeuvreError> {
        // Parse the TOML once, take the sweep table out and read the rest as
        // the manoeuvre: spans (lines, columns, field paths) stay those of
        // the original text.
        let mut doc = toml::de::DeTable::parse(text).map_err(|e| parse_error(text, file, &e))?;
        if doc.get_mut().remove(SWEEP_TABLE).is_none() {
            return Err(invalid(
                file,
                SWEEP_TABLE,
                "(absent)",
                "a sweep file needs a [sweep] table",
            ));
        }
        let manoeuvre = Manoeuvre::deserialize(toml::de::Deserializer::from(doc))
            .map_err(|e| parse_error(text, file, &e))?;
        manoeuvre.validate(file)?;
        let only: SweepOnly = toml::from_str(text).map_err(|e| ManoeuvreError::Parse {
            file: file.to_path_buf(),
            line: e
                .span()
                .map_or(0, |s| text[..s.start.min(text.len())].matches('\n').count())
                + 1,
            column: 1,
            field: Some(SWEEP_TABLE.to_string()),
            message: e.message().to_string(),
        })?;
        let s = Self {
            manoeuvre,
            sweep: only.sweep,
        };
        s.validate(file)?;
        Ok(s)
    }

    /// Check the sweep's rules; the first violation is returned.
    pub fn validate(&self, file: &Path) -> Result<(), ManoeuvreError> {
        let m = &self.manoeuvre;
        if let Some(xi) = m.front_split {
            return Err(invalid(
                file,
                "front_split",
                xi,
                "must be absent in a sweep file: [sweep] front_split sets it for each run",
            ));
        }
        let xs = &self.sweep.front_split;
        if xs.is_empty() {
            return Err(invalid(
                file,
                "sweep.front_split",
                "[]",
                "must hold at least one split",
            ));
        }
        for (i, xi) in xs.iter().enumerate() {
            let field = format!("sweep.front_split[{i}]");
            if !xi.is_finite() || !(0.0..=1.0).contains(xi) {
                return Err(invalid(file, &field, fmt_value(*xi), "must lie in [0, 1]"));
            }
            if i > 0 && *xi <= xs[i - 1] {
                return Err(invalid(
                    file,
                    &field,
                    fmt_value(*xi),
                    format!(
                        "must be above front_split[{}] = {} (strictly increasing)",
                        i - 1,
                        fmt_value(xs[i - 1])
                    ),
                ));
            }
        }
        if !xs.contains(&0.0) {
            return Err(invalid(
                file,
                "sweep.front_split",
                format!(
                    "[{}]",
                    xs.iter()
                        .map(|x| fmt_value(*x))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                "must include 0 (the rear-wheel-drive reference of the handling ratio)",
            ));
        }
        if let Some(labels) = &self.sweep.labels {
            if labels.len() != xs.len() {
                return Err(invalid(
                    file,
                    "sweep.labels",
                    format!("{} entries", labels.len()),
                    format!("must have as many entries as front_split ({})", xs.len()),
                ));
            }
            for (i, l) in labels.iter().enumerate() {
                let ok = !l.is_empty()
                    && l.chars()
                        .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
                if !ok {
                    return Err(invalid(
                        file,
                        &format!("sweep.labels[{i}]"),
                        format!("{l:?}"),
                        "must be a non-empty name of letters, digits, '_', '-', '.' (it names a directory)",
                    ));
                }
                if labels[..i].contains(l) {
                    return Err(invalid(
                        file,
                        &format!("sweep.labels[{i}]"),
                        l,
                        "must be unique",
                    ));
                }
            }
        }
        let (t0, t1) = self.window();
        for (field, v) in [
            ("sweep.window_t0_s", self.sweep.window_t0_s),
            ("sweep.window_t1_s", self.sweep.window_t1_s),
        ] {
            if let Some(v) = v
                && (!v.is_finite() || v < 0.0 || v > m.duration_s)
            {
                return Err(invalid(
                    file,
                    field,
                    fmt_value(v),
                    format!("must lie in [0, duration_s = {}]", fmt_value(m.duration_s)),
                ));
            }
        }
        if t1 <= t0 {
            return Err(invalid(
                file,
                "sweep.window_t1_s",
                fmt_value(t1),
                format!("must be after window_t0_s = {}", fmt_value(t0)),
            ));
        }
        Ok(())
    }

    /// The curvature window [s]: the given one, else the last
    /// [`DEFAULT_WINDOW_S`] of the run (the whole run if shorter).
    pub fn window(&self) -> (f64, f64) {
        let d = self.manoeuvre.duration_s;
        let t1 = self.sweep.window_t1_s.unwrap_or(d);
        let t0 = self
            .sweep
            .window_t0_s
            .unwrap_or_else(|| (t1 - DEFAULT_WINDOW_S).max(0.0));
        (t0, t1)
    }

    /// Label of run `i`: the given one, else `xi_0.30` style.
    pub fn label(&self, i: usize) -> String {
        match &self.sweep.labels {
            Some(l) if i < l.len() => l[i].clone(),
            _ => split_label(self.sweep.front_split.get(i).copied().unwrap_or(0.0)),
        }
    }

    /// The manoeuvre of run `i`, with its split set and `@label` appended to
    /// its name; `None` past the end.
    pub fn point(&self, i: usize) -> Option<Manoeuvre> {
        let xi = *self.sweep.front_split.get(i)?;
        let mut m = self.manoeuvre.clone();
        m.front_split = Some(xi);
        m.name = format!("{}@{}", m.name, self.label(i));
        Some(m)
    }
}

/// Default label of a split, `xi_0.30` [-].
pub fn split_label(xi: f64) -> String {
    format!("xi_{xi:.2}")
}
