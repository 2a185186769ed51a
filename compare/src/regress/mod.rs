//! Regression against golden results: every number of the suite's summary
//! (flattened to `case/model/metric` names) and every run status, compared
//! with `fixtures/golden/<manoeuvre>.json` (and `root_locus.json`) under
//! per-metric tolerances; a Markdown table for the CI log and a verdict.
//!
//! Tolerances come from [`TOLERANCES`], chosen by the unit suffix of the
//! metric's name, and are written next to each golden value by [`bless`];
//! the check uses the golden file's tolerance, so one metric can be
//! loosened by editing its file. A metric passes when
//! |current − golden| ≤ abs + rel·|golden|. [`ci`] writes the verdict as
//! JUnit XML and a GitHub job summary. The suite is deterministic
//! (same inputs, bit-identical outputs on one machine); the tolerances only
//! absorb floating-point differences between machines and compilers.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::report::output::{self, OutputError};
use crate::suite::summary::{ManoeuvreSummary, SuiteSummary};
use crate::text_table::TextTable;

/// Name of the golden file of the root locus (without extension).
pub const ROOT_LOCUS_GOLDEN: &str = "root_locus";
/// Directory of the golden files, relative to the repository root.
pub const GOLDEN_DIR: &str = "fixtures/golden";
pub mod ci;
mod tolerance;
pub use tolerance::{DEFAULT_TOLERANCE, REL_TOL, SEP, TOLERANCES, Tolerance, tolerance_for};

/// Why a regression check could not be made.
#[derive(Debug, thiserror::Error)]
pub enum RegressError {
    /// A golden file could not be read.
    #[error("{path}: cannot read the golden file: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// A golden file is not valid.
    #[error("{path}: not a golden file: {source}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's error.
        #[source]
        source: serde_json::Error,
    },
    /// A golden file could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// A golden value with its tolerance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GoldenValue {
    /// The value [metric unit].
    pub value: f64,
    /// Absolute tolerance [metric unit].
    pub abs_tol: f64,
    /// Relative tolerance [-].
    pub rel_tol: f64,
}

/// The golden results of one manoeuvre (or of the root locus).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GoldenFile {
    /// Manoeuvre name (or [`ROOT_LOCUS_GOLDEN`]); the file is `<name>.json`.
    pub name: String,
    /// How the values are checked.
    pub rule: String,
    /// Status of each run, by `case/model`.
    pub statuses: BTreeMap<String, String>,
    /// Every metric, by `case/model/metric` name.
    pub metrics: BTreeMap<String, GoldenValue>,
}

/// The rule written into golden files.
const RULE: &str = "pass when |current - value| <= abs_tol + rel_tol * |value|; \
statuses must match exactly; regenerate with `awd regress --bless`";

/// Flatten a JSON value into `prefix/...` numbers (nulls and strings skipped).
fn flatten(prefix: &str, v: &Value, out: &mut BTreeMap<String, f64>) {
    match v {
        Value::Number(n) => {
            if let Some(x) = n.as_f64() {
                out.insert(prefix.to_string(), x);
            }
        }
        Value::Object(map) => {
            for (k, v) in map {
                flatten(&format!("{prefix}{SEP}{k}"), v, out);
            }
        }
        Value::Array(items) => {
            for (i, v) in items.iter().enumerate() {
                flatten(&format!("{prefix}{SEP}{i}"), v, out);
            }
        }
        Value::Null | Value::Bool(_) | Value::String(_) => {}
    }
}

/// Flatten a serializable value under `prefix`.
fn flatten_value<T: Serialize>(prefix: &str, v: &T, out: &mut BTreeMap<String, f64>) {
    if let Ok(v) = serde_json::to_value(v) {
        flatten(prefix, &v, out);
    }
}

/// With tolerances.
fn golden_values(m: BTreeMap<String, f64>) -> BTreeMap<String, GoldenValue> {
    m.into_iter()
        .map(|(k, value)| {
            let t = tolerance_for(&k);
            (
                k,
                GoldenValue {
                    value,
                    abs_tol: t.abs,
                    rel_tol: t.rel,
                },
            )
        })
        .collect()
}

/// The golden results of one manoeuvre's summary.
pub fn golden_of_manoeuvre(m: &ManoeuvreSummary) -> GoldenFile {
    let mut statuses = BTreeMap::new();
    let mut metrics = BTreeMap::new();
    for c in &m.cases {
        let key = format!("{}{SEP}{}", c.case, c.model);
        statuses.insert(key.clone(), c.status.clone());
        metrics.insert(format!("{key}{SEP}front_split"), c.front_split);
        if let Some(t) = c.failure_time_s {
            metrics.insert(format!("{key}{SEP}failure_time_s"), t);
        }
        if let Some(x) = &c.metrics {
            flatten_value(&key, x, &mut metrics);
        }
    }
    for c in &m.comparisons {
        match &c.result {
            Ok(x) => {
                let key = format!("{}{SEP}{}_vs_{}", c.case, x.candidate, x.reference);
                statuses.insert(key.clone(), "compared".to_string());
                // Units in the names: angles rad, yaw rate rad/s, loads N.
                for (name, e) in [
                    ("roll_rad", &x.roll),
                    ("steer_rad", &x.steer),
                    ("yaw_rate_radps", &x.yaw_rate),
                    ("fz_rear_n", &x.fz_rear),
                    ("fz_front_n", &x.fz_front),
                ] {
                    metrics.insert(format!("{key}{SEP}{name}{SEP}rms_{name}"), e.rms);
                    metrics.insert(format!("{key}{SEP}{name}{SEP}max_abs_{name}"), e.max_abs);
                    if let Some(n) = e.max_normalized {
                        metrics.insert(format!("{key}{SEP}{name}{SEP}max_normalized"), n);
                    }
                }
                flatten_value(&key, &x.trajectory, &mut metrics);
            }
            Err(e) => {
                statuses.insert(
                    format!("{}{SEP}comparison", c.case),
                    format!("not compared: {e}"),
                );
            }
        }
    }
    for sw in &m.sweeps {
        for p in &sw.points {
            let key = format!("{}{SEP}{}{SEP}sweep", p.label, sw.model);
            if let Some(h) = p.handling_ratio {
                metrics.insert(format!("{key}{SEP}handling_ratio"), h);
            }
            if let Some(k) = p.mean_curvature_1pm {
                metrics.insert(format!("{key}{SEP}mean_curvature_1pm"), k);
            }
            if let Some(t) = p.mean_drive_torque_nm {
                metrics.insert(format!("{key}{SEP}mean_drive_torque_nm"), t);
            }
        }
    }
    GoldenFile {
        name: m.name.clone(),
        rule: RULE.to_string(),
        statuses,
        metrics: golden_values(metrics),
    }
}

/// The golden results of the whole suite: one file per manoeuvre, plus the
/// root locus if there is one.
pub fn golden_of_suite(s: &SuiteSummary) -> Vec<GoldenFile> {
    let mut files: Vec<GoldenFile> = s.manoeuvres.iter().map(golden_of_manoeuvre).collect();
    if !s.root_locus.is_empty() || !s.root_locus_failures.is_empty() {
        let mut metrics = BTreeMap::new();
        let mut statuses = BTreeMap::new();
        let mut seen: BTreeMap<String, usize> = BTreeMap::new();
        for p in &s.root_locus {
            let mode = serde_json::to_value(p.mode)
                .ok()
                .and_then(|v| v.as_str().map(str::to_string))
                .unwrap_or_else(|| "mode".to_string());
            let base = format!("v_{:.1}{SEP}{mode}", p.speed_mps);
            let n = seen.entry(base.clone()).or_insert(0);
            let key = format!("{base}{SEP}{n}");
            *n += 1;
            metrics.insert(format!("{key}{SEP}re"), p.re);
            metrics.insert(format!("{key}{SEP}im"), p.im);
        }
        for (v, e) in &s.root_locus_failures {
            statuses.insert(format!("v_{v:.1}"), format!("no trim: {e}"));
        }
        files.push(GoldenFile {
            name: ROOT_LOCUS_GOLDEN.to_string(),
            rule: RULE.to_string(),
            statuses,
            metrics: golden_values(metrics),
        });
    }
    files
}

/// The path of a golden file in `dir`.
pub fn golden_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!("{name}.json"))
}

/// Write the golden files of `summary` into `dir` (created if missing),
/// replacing those there; returns the paths written.
pub fn bless(summary: &SuiteSummary, dir: &Path) -> Result<Vec<PathBuf>, RegressError> {
    output::prepare_dir(dir)?;
    let mut written = Vec::new();
    for g in golden_of_suite(summary) {
        let path = golden_path(dir, &g.name);
        output::write_json(&path, &g)?;
        written.push(path);
    }
    Ok(written)
}

/// Read a golden file.
pub fn read_golden(path: &Path) -> Result<GoldenFile, RegressError> {
    let text = std::fs::read_to_string(path).map_err(|source| RegressError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    serde_json::from_str(&text).map_err(|source| RegressError::Parse {
        path: path.to_path_buf(),
        source,
    })
}

/// The verdict on one metric or status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Within tolerance (or the same status).
    Pass,
    /// Outside tolerance, or a different status.
    Fail,
    /// In the golden file, not in the current run.
    Missing,
    /// In the current run, not in the golden file.
    New,
}

/// One checked metric or status.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Check {
    /// Golden file name.
    pub file: String,
    /// Metric or status name.
    pub name: String,
    /// Golden value (number or status text), if any.
    pub golden: Option<String>,
    /// Current value, if any.
    pub current: Option<String>,
    /// |current − golden| for numbers.
    pub diff: Option<f64>,
    /// Allowed difference abs + rel·|golden| for numbers.
    pub allowed: Option<f64>,
    /// The golden file's tolerance of a number (abs in the metric's unit).
    #[serde(default)]
    pub tolerance: Option<Tolerance>,
    /// The verdict.
    pub verdict: Verdict,
}

/// The result of a regression check.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegressReport {
    /// Every check, by file then name.
    pub checks: Vec<Check>,
    /// Golden files with no current counterpart, and current results with no golden file.
    pub unmatched_files: Vec<String>,
}

/// Compare one golden file with the current results of the same name.
fn check_file(golden: &GoldenFile, current: &GoldenFile, out: &mut Vec<Check>) {
    let file = golden.name.clone();
    let mut names: Vec<&String> = golden
        .statuses
        .keys()
        .chain(current.statuses.keys())
        .collect();
    names.sort();
    names.dedup();
    for n in names {
        let (g, c) = (golden.statuses.get(n), current.statuses.get(n));
        let verdict = match (g, c) {
            (Some(g), Some(c)) if g == c => Verdict::Pass,
            (Some(_), Some(_)) => Verdict::Fail,
            (Some(_), None) => Verdict::Missing,
            (None, _) => Verdict::New,
        };
        out.push(Check {
            file: file.clone(),
            name: format!("{n}{SEP}status"),
            golden: g.cloned(),
            current: c.cloned(),
            diff: None,
            allowed: None,
            tolerance: None,
            verdict,
        });
    }
    let mut names: Vec<&String> = golden
        .metrics
        .keys()
        .chain(current.metrics.keys())
        .collect();
    names.sort();
    names.dedup();
    for n in names {
        let (g, c) = (golden.metrics.get(n), current.metrics.get(n));
        let (diff, allowed, verdict) = match (g, c) {
            (Some(g), Some(c)) => {
                let diff = (c.value - g.value).abs();
                let allowed = g.abs_tol + g.rel_tol * g.value.abs();
                let same_bits = c.value.to_bits() == g.value.to_bits();
                let ok = same_bits || diff <= allowed;
                (
                    Some(diff),
                    Some(allowed),
                    if ok { Verdict::Pass } else { Verdict::Fail },
                )
            }
            (Some(_), None) => (None, None, Verdict::Missing),
            (None, _) => (None, None, Verdict::New),
        };
        out.push(Check {
            file: file.clone(),
            name: n.clone(),
            golden: g.map(|g| format!("{:?}", g.value)),
            current: c.map(|c| format!("{:?}", c.value)),
            diff,
            allowed,
            tolerance: g.map(|g| Tolerance {
                abs: g.abs_tol,
                rel: g.rel_tol,
            }),
            verdict,
        });
    }
}

/// Compare golden files with the current ones, matched by name.
pub fn compare_golden(golden: &[GoldenFile], current: &[GoldenFile]) -> RegressReport {
    let mut checks = Vec::new();
    let mut unmatched = Vec::new();
    for g in golden {
        match current.iter().find(|c| c.name == g.name) {
            Some(c) => check_file(g, c, &mut checks),
            None => unmatched.push(format!("{}: golden file has no current results", g.name)),
        }
    }
    for c in current {
        if !golden.iter().any(|g| g.name == c.name) {
            unmatched.push(format!(
                "{}: no golden file (run `awd regress --bless`)",
                c.name
            ));
        }
    }
    RegressReport {
        checks,
        unmatched_files: unmatched,
    }
}

/// Check the suite's results against the golden files in `dir`.
pub fn check(summary: &SuiteSummary, dir: &Path) -> Result<RegressReport, RegressError> {
    let current = golden_of_suite(summary);
    let mut golden = Vec::new();
    let mut missing = Vec::new();
    for c in &current {
        let path = golden_path(dir, &c.name);
        if path.exists() {
            golden.push(read_golden(&path)?);
        } else {
            missing.push(c.name.clone());
        }
    }
    let mut report = compare_golden(&golden, &current);
    report
        .unmatched_files
        .retain(|u| !missing.iter().any(|m| u.starts_with(&format!("{m}:"))));
    for m in missing {
        report.unmatched_files.push(format!(
            "{m}: no golden file {} (run `awd regress --bless`)",
            golden_path(dir, &m).display()
        ));
    }
    Ok(report)
}

impl RegressReport {
    /// Whether every check passed and every file matched: a non-zero exit otherwise.
    pub fn passed(&self) -> bool {
        self.unmatched_files.is_empty() && self.checks.iter().all(|c| c.verdict == Verdict::Pass)
    }

    /// The checks that did not pass.
    pub fn failures(&self) -> Vec<&Check> {
        self.checks
            .iter()
            .filter(|c| c.verdict != Verdict::Pass)
            .collect()
    }

    /// A Markdown report for a CI log (columns padded, so the terminal
    /// shows it aligned): one row per golden file, then one row per failing
    /// check, then the verdict.
    pub fn markdown(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(o, "## Regression against the golden results\n");
        let mut t = TextTable::new(
            &["golden file", "checks", "pass", "fail", "missing", "new"],
            &[1, 2, 3, 4, 5],
        );
        let mut files: Vec<&str> = self.checks.iter().map(|c| c.file.as_str()).collect();
        files.dedup();
        for f in files {
            let mine: Vec<&Check> = self.checks.iter().filter(|c| c.file == f).collect();
            let count = |v: Verdict| mine.iter().filter(|c| c.verdict == v).count().to_string();
            t.row(&[
                f.to_string(),
                mine.len().to_string(),
                count(Verdict::Pass),
                count(Verdict::Fail),
                count(Verdict::Missing),
                count(Verdict::New),
            ]);
        }
        o.push_str(&t.markdown());
        let failures = self.failures();
        if !failures.is_empty() {
            let mut t = TextTable::new(
                &[
                    "golden file",
                    "metric",
                    "golden",
                    "current",
                    "|diff|",
                    "allowed",
                    "verdict",
                ],
                &[2, 3, 4, 5],
            );
            let sci = |x: Option<f64>| x.map_or_else(|| "—".to_string(), |d| format!("{d:.3e}"));
            for c in failures {
                t.row(&[
                    c.file.clone(),
                    c.name.clone(),
                    c.golden.clone().unwrap_or_else(|| "—".to_string()),
                    c.current.clone().unwrap_or_else(|| "—".to_string()),
                    sci(c.diff),
                    sci(c.allowed),
                    format!("{:?}", c.verdict),
                ]);
            }
            let _ = writeln!(o);
            o.push_str(&t.markdown());
        }
        for u in &self.unmatched_files {
            let _ = writeln!(o, "\n- {u}");
        }
        let _ = writeln!(
            o,
            "\n**{}**: {} checks, {} not passing, {} unmatched files.",
            if self.passed() { "PASS" } else { "REGRESSION" },
            self.checks.len(),
            self.failures().len(),
            self.unmatched_files.len()
        );
        o
    }
}
