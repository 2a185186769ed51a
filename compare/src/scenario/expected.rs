//! A manoeuvre's declared outcome (`[expected]`): the run statuses it
//! accepts and optional bounds on its slip metrics. An uncontrolled run
//! on a low-grip road may well spin its wheel out (`tire_lost`) or fall
//! (`capsized`): declared, that is a result, and the suite's exit code is
//! non-zero only where a run's outcome differs from its declaration.
//!
//! ```toml
//! [expected]
//! status = ["tire_lost"]        # accepted statuses; default ["ok"]
//! rear_peak_slip_min = 0.15     # optional: rear peak |λ| at least this [-]
//! target_speed_mps = 15.0       # optional: the metrics' time and distance to it
//!
//! [expected.models]             # optional: one model's own accepted statuses
//! symbolic = ["tire_lost"]
//! ```

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use interface::Status;

use crate::scenario::check::{Checker, ManoeuvreError};
use crate::scenario::ranges;

/// The status words a manoeuvre may declare ([`Status::OUTCOMES`]): a
/// completed run and every failure of the two models and the run loop. A run
/// that could not start (`not_started`) is never an expected outcome.
pub fn outcome_words() -> Vec<&'static str> {
    Status::OUTCOMES.iter().map(|s| s.word()).collect()
}

/// `[expected]`: what a manoeuvre declares its runs end with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expected {
    /// The accepted statuses, any of [`outcome_words`]; default `["ok"]`.
    #[serde(default = "default_status")]
    pub status: Vec<String>,
    /// Least peak |λ| of the rear wheel over the run [-]; absent: no bound.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rear_peak_slip_min: Option<f64>,
    /// A speed whose time and distance from the start the slip metrics
    /// report (`analysis::slip_metrics`) [m/s]; absent: none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target_speed_mps: Option<f64>,
    /// Accepted statuses of named models, in place of `status` for them
    /// (a model name the suite does not know is reported as a violation).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub models: BTreeMap<String, Vec<String>>,
}

fn default_status() -> Vec<String> {
    vec![Status::Ok.word().to_string()]
}

impl Default for Expected {
    fn default() -> Self {
        Self {
            status: default_status(),
            rear_peak_slip_min: None,
            target_speed_mps: None,
            models: BTreeMap::new(),
        }
    }
}

/// How a run compares with its declaration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OutcomeCheck {
    /// The accepted statuses.
    pub expected_status: Vec<String>,
    /// Whether the run's status is one of them.
    pub status_as_expected: bool,
    /// Every declared bound the run broke, with the amounts; empty when none.
    pub violations: Vec<String>,
}

impl OutcomeCheck {
    /// Whether the run ended as declared: an accepted status, every bound held.
    pub fn as_expected(&self) -> bool {
        self.status_as_expected && self.violations.is_empty()
    }
}

impl Expected {
    /// Check every field; `at` is the table's path (`expected`).
    pub(crate) fn check(&self, at: &str, k: &Checker<'_>) -> Result<(), ManoeuvreError> {
        let lists = std::iter::once((format!("{at}.status"), &self.status)).chain(
            self.models
                .iter()
                .map(|(m, l)| (format!("{at}.models.{m}"), l)),
        );
        for (field, list) in lists {
            if list.is_empty() {
                return Err(k.fail_text(&field, "[]", "must list at least one status"));
            }
            for (i, s) in list.iter().enumerate() {
                if !Status::from_word(s).is_some_and(|st| Status::OUTCOMES.contains(&st)) {
                    return Err(k.fail_text(
                        &format!("{field}[{i}]"),
                        format!("\"{s}\""),
                        format!("must be one of {}", outcome_words().join(", ")),
                    ));
                }
            }
        }
        if let Some(v) = self.rear_peak_slip_min {
            k.within(
                &format!("{at}.rear_peak_slip_min"),
                v,
                &ranges::EXPECTED_PEAK_SLIP,
            )?;
        }
        if let Some(v) = self.target_speed_mps {
            k.within(&format!("{at}.target_speed_mps"), v, &ranges::SPEED_TARGET)?;
        }
        Ok(())
    }

    /// The accepted statuses of `model`: its own list, else `status`.
    pub fn statuses_of(&self, model: &str) -> &[String] {
        self.models.get(model).unwrap_or(&self.status)
    }

    /// Compare the run of `model` (one of `known_models`), its `status` and
    /// its rear peak |λ| (`None` without samples) with this declaration.
    pub fn judge(
        &self,
        model: &str,
        known_models: &[&str],
        status: &str,
        rear_peak_slip: Option<f64>,
    ) -> OutcomeCheck {
        let mut violations: Vec<String> = self
            .models
            .keys()
            .filter(|m| !known_models.contains(&m.as_str()))
            .map(|m| {
                format!(
                    "expected.models names `{m}`, not a model of the suite ({})",
                    known_models.join(", ")
                )
            })
            .collect();
        if let Some(min) = self.rear_peak_slip_min {
            match rear_peak_slip {
                Some(p) if p >= min => {}
                Some(p) => violations.push(format!(
                    "rear peak |λ| = {} below the declared rear_peak_slip_min = {}",
                    vehicle::fmt_value(p),
                    vehicle::fmt_value(min)
                )),
                None => violations.push(format!(
                    "no sample to check rear_peak_slip_min = {}",
                    vehicle::fmt_value(min)
                )),
            }
        }
        let accepted = self.statuses_of(model);
        OutcomeCheck {
            expected_status: accepted.to_vec(),
            status_as_expected: accepted.iter().any(|s| s == status),
            violations,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the declaration's own rule (status among the accepted,
    /// a model's own list in place of the common one, every bound held).
    /// Bug caught: a bound compared the wrong way, a missing sample counted
    /// as a pass, the default not `["ok"]`, a per-model list ignored or a
    /// misspelt model name silently falling back to the common list.
    #[test]
    fn judge_compares_status_and_bound() {
        let known = ["symbolic", "multibody"];
        let e = Expected::default();
        assert!(e.judge("multibody", &known, "ok", None).as_expected());
        assert!(
            !e.judge("multibody", &known, "tire_lost", Some(1.0))
                .as_expected()
        );
        let e = Expected {
            status: vec!["tire_lost".into(), "capsized".into()],
            rear_peak_slip_min: Some(0.15),
            target_speed_mps: None,
            models: BTreeMap::from([("symbolic".to_string(), vec!["ok".to_string()])]),
        };
        let j = |m: &str, s: &str, p: Option<f64>| e.judge(m, &known, s, p);
        assert!(j("multibody", "capsized", Some(0.15)).as_expected());
        let low = j("multibody", "tire_lost", Some(0.149));
        assert!(low.status_as_expected && !low.as_expected(), "{low:?}");
        assert!(low.violations[0].contains("0.149"), "{low:?}");
        assert!(!j("multibody", "tire_lost", None).as_expected());
        assert!(!j("multibody", "ok", Some(0.9)).as_expected());
        // The model's own list replaces the common one.
        assert!(j("symbolic", "ok", Some(0.2)).as_expected());
        assert!(!j("symbolic", "tire_lost", Some(0.2)).as_expected());
        // A model name the suite does not know is a violation, not ignored.
        let typo = e.judge("multibody", &["multibody"], "capsized", Some(0.2));
        assert!(!typo.as_expected() && typo.violations[0].contains("`symbolic`"));
    }
}
