//! One manoeuvre on one model, in memory: the run of `awd simulate` with the
//! metrics of `awd compare`, for callers that hold a [`Vehicle`] and a
//! [`Manoeuvre`] rather than files (parameter sweeps, the Python package).
//!
//! The run goes through [`Suite::run`] with a one-entry suite (no suite-level
//! analyses), so its samples, status and metrics are those the CLI reports
//! for the same inputs; the model is built by the catalogue
//! ([`crate::catalogue`]) as in `awd simulate`.

use std::path::Path;

use vehicle::Vehicle;

use crate::catalogue::{ModelId, UnknownModel};
use crate::run::RunResult;
use crate::scenario::budget::{self, BudgetError};
use crate::scenario::manoeuvre::Manoeuvre;
use crate::suite::{self as suite, CaseComparison, CaseSummary, Entry, Suite, SuiteConfig};

/// Why a run could not start.
#[derive(Debug, thiserror::Error)]
pub enum SingleRunError {
    /// The model name is not in the catalogue.
    #[error(transparent)]
    UnknownModel(#[from] UnknownModel),
    /// The run would exceed a run-size budget.
    #[error(transparent)]
    Budget(#[from] BudgetError),
    /// The manoeuvre cannot run on this model (e.g. a road on the symbolic model).
    #[error("{0}")]
    Refused(String),
}

/// A finished run: the samples and the summary with the metrics.
#[derive(Debug, Clone)]
pub struct SingleRun {
    /// The run (samples, status, failure, timings).
    pub result: RunResult,
    /// Status and metrics as in `awd compare`'s `summary.json`.
    pub case: CaseSummary,
}

/// The suite configuration of `models` on `vehicle_file`: the workbench's
/// options of the paper's model, no root locus, no family table.
fn config(vehicle_file: &Path, m: &Manoeuvre, models: &[&str]) -> SuiteConfig {
    SuiteConfig {
        models: models.iter().map(|s| s.to_string()).collect(),
        ..SuiteConfig::single(vehicle_file, Path::new(&m.name))
    }
}

/// Refuse what `awd simulate` refuses before running `m` on `model`.
fn check(m: &Manoeuvre, model: &str) -> Result<(), SingleRunError> {
    let id = ModelId::from_name(model)?;
    if !id.is_multibody() {
        crate::scenario::manoeuvre::refuse_for_symbolic(m).map_err(SingleRunError::Refused)?;
    }
    budget::check(m, id.multibody_config().map(|c| c.dt_s))?;
    Ok(())
}

/// A one-entry suite of `m` on `models`.
fn suite(vehicle: &Vehicle, vehicle_file: &Path, m: &Manoeuvre, models: &[&str]) -> Suite {
    let config = config(vehicle_file, m, models);
    let file = config.manoeuvre_files[0].clone();
    Suite {
        config,
        vehicle: vehicle.clone(),
        entries: vec![(file, Entry::Single(m.clone()))],
    }
}

/// Run `m` on the catalogue model named `model` ([`ModelId`]);
/// `vehicle_file` names the vehicle in the outputs. A run that fails
/// (capsized, diverged, …) is a result with that status, not an error.
pub fn simulate(
    vehicle: &Vehicle,
    vehicle_file: &Path,
    m: &Manoeuvre,
    model: &str,
) -> Result<SingleRun, SingleRunError> {
    check(m, model)?;
    let mut run = suite(vehicle, vehicle_file, m, &[model]).run(&|_, _| {});
    let case = run
        .summary
        .manoeuvres
        .pop()
        .and_then(|mut s| s.cases.pop())
        .ok_or_else(|| SingleRunError::Refused("the suite produced no case".into()))?;
    let result = run
        .runs
        .pop()
        .map(|r| r.result)
        .ok_or_else(|| SingleRunError::Refused("the suite produced no run".into()))?;
    Ok(SingleRun { result, case })
}

/// Every model on `m` (the runs of `awd compare`): each run's status and
/// metrics, and the model-against-model errors.
pub fn compare_models(
    vehicle: &Vehicle,
    vehicle_file: &Path,
    m: &Manoeuvre,
) -> Result<(Vec<CaseSummary>, Vec<CaseComparison>), SingleRunError> {
    for model in suite::MODELS {
        check(m, model)?;
    }
    let mut run = suite(vehicle, vehicle_file, m, suite::MODELS).run(&|_, _| {});
    let s = run
        .summary
        .manoeuvres
        .pop()
        .ok_or_else(|| SingleRunError::Refused("the suite produced no manoeuvre".into()))?;
    Ok((s.cases, s.comparisons))
}

/// The time series of a run as named columns, the names and values of
/// `timeseries.csv` ([`crate::report::timeseries::columns`]; an empty cell
/// is NaN).
pub fn columns(result: &RunResult) -> Vec<(String, Vec<f64>)> {
    crate::report::timeseries::columns(&result.samples, None, &result.extra_columns, &result.extras)
        .into_iter()
        .map(|c| {
            let values = c.cells.iter().map(|x| x.unwrap_or(f64::NAN)).collect();
            (c.info.name.to_string(), values)
        })
        .collect()
}
