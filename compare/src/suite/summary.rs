//! The suite's numbers as types: what `summary.json` holds
//! ([`SuiteSummary`]), the finished runs ([`JobRun`], [`SuiteRun`]) and the
//! wall-clock [`Timings`] kept out of it.

use std::path::Path;

use serde::{Deserialize, Serialize};
use symbolic::Options;
use symbolic::balance::BalanceDetail;

use crate::analysis::awd::SweepAnalysis;
use crate::analysis::comparison::{Comparison, ErrorPoint};
use crate::analysis::family_modes::ModelModes;
use crate::analysis::metrics::RunMetrics;
use crate::analysis::multibody_locus::ModelLocus;
use crate::analysis::roll_sweep::SweepPoint;
use crate::analysis::root_locus::RootLocusPoint;
use crate::analysis::slip_comparison::SlipErrors;
use crate::analysis::slip_metrics::{PeakCoefficients, SlipMetrics};
use crate::analysis::steady_family::FamilyRow;
use crate::run::RunResult;
use crate::scenario::expected::OutcomeCheck;
use crate::suite::config::Job;

/// One run's status and metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    /// Case label ([`SINGLE_CASE`](crate::suite::table::SINGLE_CASE) unless a sweep).
    pub case: String,
    /// Model name.
    pub model: String,
    /// Drive split used, ξ [-].
    pub front_split: f64,
    /// [`STATUS_OK`](crate::run::STATUS_OK) or the failure's status word.
    pub status: String,
    /// When the run failed [s]; null when ok.
    pub failure_time_s: Option<f64>,
    /// Why it failed; null when ok.
    pub failure_message: Option<String>,
    /// Recorded samples [-].
    pub samples: usize,
    /// The metrics; null when the run recorded no sample.
    pub metrics: Option<RunMetrics>,
    /// Adjustments the model made to the user's data, with the amounts.
    #[serde(default)]
    pub warnings: Vec<String>,
    /// The slip regime's numbers (`analysis::slip_metrics`); null when the
    /// run recorded no sample.
    #[serde(default)]
    pub slip: Option<SlipMetrics>,
    /// The run's outcome against the manoeuvre's declaration (`[expected]`;
    /// without one, every run must end `ok`).
    pub outcome: OutcomeCheck,
}

impl CaseSummary {
    /// Whether the run ended as its manoeuvre declares.
    pub fn as_expected(&self) -> bool {
        self.outcome.as_expected()
    }
}

/// A model-against-model comparison of one case; in JSON its result is
/// flattened beside `case`: `"status": "ok"` with the metrics, or
/// `"status": "failed"` with the `reason` (`docs/summary.schema.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseComparison {
    /// Case label.
    pub case: String,
    /// The metrics, or why the runs could not be compared.
    #[serde(flatten, with = "status_tagged")]
    pub result: Result<Comparison, String>,
    /// Speed and slip errors over the common span (the slip regime's
    /// comparison); null when the span holds no sample.
    #[serde(default)]
    pub slip: Option<SlipErrors>,
}

/// `Result<Comparison, String>` as JSON speaks it: an object tagged by
/// `status` (`ok` with the comparison's fields, `failed` with a `reason`),
/// not serde's `{"Ok": …}` / `{"Err": …}`.
mod status_tagged {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    use crate::analysis::comparison::Comparison;

    /// The tagged form, borrowed for writing.
    #[derive(Serialize)]
    #[serde(tag = "status", rename_all = "snake_case")]
    enum Out<'a> {
        Ok(&'a Comparison),
        Failed { reason: &'a str },
    }

    /// The tagged form, owned for reading.
    #[derive(Deserialize)]
    #[serde(tag = "status", rename_all = "snake_case")]
    enum In {
        Ok(Box<Comparison>),
        Failed { reason: String },
    }

    pub(super) fn serialize<S: Serializer>(
        r: &Result<Comparison, String>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        match r {
            Ok(c) => Out::Ok(c),
            Err(reason) => Out::Failed { reason },
        }
        .serialize(s)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Result<Comparison, String>, D::Error> {
        Ok(match In::deserialize(d)? {
            In::Ok(c) => Ok(*c),
            In::Failed { reason } => Err(reason),
        })
    }
}

/// One of the paper's numbers next to ours.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperRow {
    /// Quantity and unit, e.g. `steer δ [deg]`.
    pub quantity: String,
    /// Model name.
    pub model: String,
    /// Our value, in the quantity's unit; null when the run has none.
    pub ours: Option<f64>,
    /// The paper's value, in the quantity's unit.
    pub paper: f64,
    /// `calibration` where the representative data were chosen to approach
    /// the paper's number (operating point, loads: `docs/calibration.md`),
    /// `verification` where the number checks the model (balance residuals).
    pub kind: String,
}

/// Everything about one manoeuvre file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ManoeuvreSummary {
    /// Manoeuvre name.
    pub name: String,
    /// The file.
    pub file: String,
    /// The file's description.
    pub description: String,
    /// Duration [s].
    pub duration_s: f64,
    /// Every run.
    pub cases: Vec<CaseSummary>,
    /// Every model against the reference model, per case.
    pub comparisons: Vec<CaseComparison>,
    /// The drive-split analysis per model (sweeps only).
    pub sweeps: Vec<SweepAnalysis>,
    /// The paper's numbers next to ours.
    pub paper: Vec<PaperRow>,
    /// Figures showing this manoeuvre, relative to the output directory.
    pub figures: Vec<String>,
    /// The tires' (rear, front) peak coefficients Dx/Zo, Dy/Zo of the
    /// friction use (`analysis::slip_metrics`) [-].
    #[serde(default = "unit_peaks")]
    pub tire_peaks: [PeakCoefficients; 2],
}

fn unit_peaks() -> [PeakCoefficients; 2] {
    [PeakCoefficients::UNIT; 2]
}

/// The whole suite's numbers, as written to `summary.json` (deterministic:
/// no wall-clock time).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuiteSummary {
    /// The vehicle file.
    pub vehicle_file: String,
    /// The models run.
    pub models: Vec<String>,
    /// The reference model of the comparisons.
    pub reference_model: String,
    /// Options of the symbolic model.
    pub symbolic_options: Options,
    /// One entry per manoeuvre file.
    pub manoeuvres: Vec<ManoeuvreSummary>,
    /// Weave, wobble and capsize eigenvalues of straight running, symbolic model.
    pub root_locus: Vec<RootLocusPoint>,
    /// Speeds where straight running could not be trimmed, with why [m/s].
    pub root_locus_failures: Vec<(f64, String)>,
    /// The steady turn of the [`STEADY_TURN`](crate::suite::table::STEADY_TURN) manoeuvre on every member of
    /// the model family (`crate::analysis::steady_family`); null without that manoeuvre.
    pub steady_family: Option<SteadyFamily>,
    /// Capsize, weave and wobble of every family member at the steady
    /// turn's speed (`crate::analysis::family_modes`); empty without that manoeuvre.
    pub family_modes: Vec<ModelModes>,
    /// Weave, wobble and capsize of the multibody machines (equivalent,
    /// torus-equivalent, full), from their own step maps.
    #[serde(default)]
    pub multibody_root_locus: Vec<ModelLocus>,
    /// Weave, wobble and capsize of the toroidal symbolic model
    /// (`symbolic_toroidal`), at the symbolic locus's speeds; empty when the
    /// suite does not run that model.
    #[serde(default)]
    pub toroidal_root_locus: Vec<ModelLocus>,
    /// The roll sweep of the width stand-in (`crate::analysis::roll_sweep`);
    /// empty unless asked for.
    #[serde(default)]
    pub roll_sweep: Vec<SweepPoint>,
    /// Figures of the whole suite, relative to the output directory.
    pub figures: Vec<String>,
}

/// The steady-turn family table and its operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteadyFamily {
    /// Speed target [m/s].
    pub speed_mps: f64,
    /// Yaw-rate target [rad/s].
    pub yaw_rate_radps: f64,
    /// One row per model.
    pub rows: Vec<FamilyRow>,
}

/// Wall-clock time of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunTiming {
    /// The job's label.
    pub job: String,
    /// Wall-clock time [s].
    pub wall_time_s: f64,
    /// Simulated over wall-clock time [-].
    pub real_time_factor: Option<f64>,
}

/// Wall-clock times (not deterministic, kept out of the summary).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Timings {
    /// Running and reducing every run, in parallel [s].
    pub runs_wall_s: f64,
    /// The root locus [s].
    pub root_locus_wall_s: f64,
    /// The steady-turn family table and its modes, when asked for [s].
    #[serde(default)]
    pub family_wall_s: f64,
    /// The roll sweep of the width stand-in, in parallel [s].
    #[serde(default)]
    pub roll_sweep_wall_s: f64,
    /// Writing every output (CSV, MCAP, figures, reports) [s].
    pub outputs_wall_s: f64,
    /// Each run.
    pub runs: Vec<RunTiming>,
}

/// A finished run with what was derived from it.
#[derive(Debug, Clone)]
pub struct JobRun {
    /// The job.
    pub job: Job,
    /// The run.
    pub result: RunResult,
    /// The balances at every sample with a symbolic state.
    pub balances: Vec<Option<BalanceDetail>>,
}

/// Errors of one case on the common time base, for the MCAP logs.
#[derive(Debug, Clone)]
pub struct CaseErrors {
    /// Entry index [-].
    pub entry: usize,
    /// Case label.
    pub case: String,
    /// Reference model.
    pub reference: String,
    /// Candidate model.
    pub candidate: String,
    /// The errors.
    pub points: Vec<ErrorPoint>,
}

/// The suite after running: numbers, runs and timings.
#[derive(Debug, Clone)]
pub struct SuiteRun {
    /// Every number (what `summary.json` holds).
    pub summary: SuiteSummary,
    /// Every run, in job order.
    pub runs: Vec<JobRun>,
    /// Model-against-model errors over time.
    pub errors: Vec<CaseErrors>,
    /// Wall-clock times.
    pub timings: Timings,
}

/// `path` relative to the current directory when it lies below it, for
/// shorter, machine-independent names in the outputs.
pub fn display_path(path: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| path.strip_prefix(&cwd).ok().map(Path::to_path_buf))
        .unwrap_or_else(|| path.to_path_buf())
        .display()
        .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: docs/summary.schema.json's failed comparison
    /// (`{"case", "status": "failed", "reason", "slip"}`). Bug caught:
    /// serde's `{"result": {"Err": …}}` written again, or a summary that
    /// cannot be read back.
    #[test]
    fn a_failed_comparison_is_tagged_and_reads_back() {
        let c = CaseComparison {
            case: "-".to_string(),
            result: Err("too short".to_string()),
            slip: None,
        };
        let v = serde_json::to_value(&c).unwrap();
        assert_eq!(
            v,
            serde_json::json!({"case": "-", "status": "failed", "reason": "too short", "slip": null})
        );
        let back: CaseComparison = serde_json::from_value(v).unwrap();
        assert_eq!(back, c);
    }
}
