//! Trim, linearization, runs and model comparison, each with the GIL
//! released. Results cross to Python as the CLI's JSON (exact: shortest
//! round-trip numbers) and, for a run's time series, as numpy arrays; the
//! `awd` package turns them into dicts and `Run` objects.

use numpy::{IntoPyArray as _, PyArray1};
use pyo3::prelude::*;
use serde::Serialize;
use symbolic::trim::{self, TrimTarget};
use symbolic::{Model, Options, linearize};

use compare::analysis::modal_report::{ModalReport, SpeedModes};
use compare::analysis::trim_report::TrimReport;

use crate::descriptions::{Manoeuvre, Vehicle, input_error};
use crate::{InputError, SolverError};

fn json<T: Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| SolverError::new_err(e.to_string()))
}

/// Refuse an argument that breaks `rule` (the CLI's message, with the
/// Python argument's name).
fn check_arg(name: &str, value: f64, ok: bool, rule: &str) -> PyResult<()> {
    if ok {
        Ok(())
    } else {
        Err(InputError::new_err(format!(
            "argument `{name}` = {value}: {rule}"
        )))
    }
}

/// Symbolic options of a tire-shape name (`thin`, `toroidal`).
fn tire_options(tire_shape: &str) -> PyResult<Options> {
    match tire_shape {
        "thin" => Ok(Options::default()),
        "toroidal" => Ok(Options::toroidal()),
        other => Err(InputError::new_err(format!(
            "argument `tire_shape` = {other}: one of thin, toroidal"
        ))),
    }
}

/// Steady-turn trim of the symbolic model (`awd trim --json`), as JSON.
#[pyfunction]
#[pyo3(signature = (vehicle, speed, yaw_rate, split = None, tire_shape = "thin"))]
pub fn trim_json(
    py: Python<'_>,
    vehicle: &Vehicle,
    speed: f64,
    yaw_rate: f64,
    split: Option<f64>,
    tire_shape: &str,
) -> PyResult<String> {
    check_arg(
        "speed",
        speed,
        speed.is_finite() && speed > 0.0,
        "must be a positive number",
    )?;
    check_arg(
        "yaw_rate",
        yaw_rate,
        yaw_rate.is_finite(),
        "must be a finite number",
    )?;
    if let Some(xi) = split {
        check_arg("split", xi, (0.0..=1.0).contains(&xi), "must lie in [0, 1]")?;
    }
    let options = tire_options(tire_shape)?;
    let v = vehicle.inner.clone();
    let solved = py.detach(move || {
        let target = TrimTarget {
            speed,
            yaw_rate,
            front_split: split.unwrap_or(v.drive.front_split),
        };
        let model = Model::new(&v, options);
        trim::solve(&model, &target).map(|t| TrimReport::new(&model, &t))
    });
    match solved {
        Ok(report) => json(&report),
        Err(e) => {
            let msg = format!("trim at {speed} m/s, {yaw_rate} rad/s: {e}");
            Err(match e {
                trim::TrimError::Invalid { .. } => InputError::new_err(msg),
                _ => SolverError::new_err(msg),
            })
        }
    }
}

/// Eigenvalues about straight running at `speeds` (`awd linearize --json`),
/// as JSON; a speed that fails carries its error.
#[pyfunction]
#[pyo3(signature = (vehicle, speeds, model = "symbolic", tire_shape = "thin"))]
pub fn linearize_json(
    py: Python<'_>,
    vehicle: &Vehicle,
    speeds: Vec<f64>,
    model: &str,
    tire_shape: &str,
) -> PyResult<String> {
    for &v in &speeds {
        check_arg(
            "speeds",
            v,
            v.is_finite() && v > 0.0,
            "every speed must be a positive number",
        )?;
    }
    if speeds.is_empty() {
        return Err(InputError::new_err(
            "argument `speeds`: give at least one speed",
        ));
    }
    let id = compare::ModelId::from_name(model)
        .map_err(|e| InputError::new_err(format!("argument `model`: {e}")))?;
    let multibody_config = id.multibody_config();
    if multibody_config.is_some() && tire_shape != "thin" {
        return Err(InputError::new_err(
            "argument `tire_shape` applies to the symbolic models only",
        ));
    }
    // A toroidal tire shape on the paper's model is the catalogue's
    // `symbolic_toroidal_static`; the other symbolic models carry their own.
    let id = match (id, tire_options(tire_shape)?.tire_shape) {
        (compare::ModelId::Symbolic, symbolic::TireShape::Toroidal) => {
            compare::ModelId::SymbolicToroidalStatic
        }
        (id, _) => id,
    };
    // What `simulate` refuses at a running start is refused here too.
    if let Some(config) = &multibody_config {
        for &s in &speeds {
            multibody::modes::check_start(&vehicle.inner, config, s).map_err(|e| {
                InputError::new_err(format!(
                    "cannot build the multibody machine at {s} m/s: {e}"
                ))
            })?;
        }
    }
    let options = id.symbolic_options(Options::default()).unwrap_or_default();
    let v = vehicle.inner.clone();
    let name = id.name().to_string();
    let report = py.detach(move || {
        let speeds = match &multibody_config {
            None => {
                let m = Model::new(&v, options);
                speeds
                    .iter()
                    .map(|&s| match linearize::straight(&m, s) {
                        Ok(l) => SpeedModes {
                            speed_mps: s,
                            ..SpeedModes::from(&l)
                        },
                        Err(e) => {
                            SpeedModes::failed(s, format!("straight running at {s} m/s: {e}"))
                        }
                    })
                    .collect()
            }
            Some(config) => speeds
                .iter()
                .map(|&s| match multibody::modes::straight(&v, config, s) {
                    Ok(l) => SpeedModes::from(&l),
                    Err(e) => {
                        SpeedModes::failed(s, format!("multibody straight running at {s} m/s: {e}"))
                    }
                })
                .collect(),
        };
        let warnings = multibody_config
            .as_ref()
            .and_then(|c| multibody::Machine::new(&v, c).ok())
            .map(|m| m.split().warnings())
            .unwrap_or_default();
        ModalReport {
            model: name,
            speeds,
            warnings,
        }
    });
    json(&report)
}

/// What `simulate_raw` hands to the `awd` package.
type RawRun<'py> = (String, String, Vec<(String, Bound<'py, PyArray1<f64>>)>);

/// Run a manoeuvre on a model: (run summary JSON as `awd simulate` prints
/// it, case JSON with the metrics as in `awd compare`, the time-series
/// columns of `timeseries.csv` as numpy arrays).
#[pyfunction]
#[pyo3(signature = (vehicle, manoeuvre, model = "symbolic"))]
pub fn simulate_raw<'py>(
    py: Python<'py>,
    vehicle: &Vehicle,
    manoeuvre: &Manoeuvre,
    model: &str,
) -> PyResult<RawRun<'py>> {
    let v = vehicle.inner.clone();
    let origin = vehicle.origin.clone();
    let m = manoeuvre.inner.clone();
    let model_name = model.to_string();
    let run = py
        .detach(move || {
            compare::single_run::simulate(&v, &origin, &m, &model_name).map(|r| {
                let cols = compare::single_run::columns(&r.result);
                (r, cols)
            })
        })
        .map_err(input_error)?;
    let (r, cols) = run;
    #[derive(Serialize)]
    struct Summary<'a> {
        model: &'a str,
        manoeuvre: &'a str,
        #[serde(flatten)]
        run: compare::RunSummary,
    }
    let summary = json(&Summary {
        model,
        manoeuvre: &manoeuvre.inner.name,
        run: r.result.summary(),
    })?;
    let case = json(&r.case)?;
    let columns = cols
        .into_iter()
        .map(|(name, values)| (name, values.into_pyarray(py)))
        .collect();
    Ok((summary, case, columns))
}

/// Every model on a manoeuvre (`awd compare`): JSON with `cases` (status
/// and metrics of each run) and `comparisons` (each candidate model
/// against its reference).
#[pyfunction]
pub fn compare_json(py: Python<'_>, vehicle: &Vehicle, manoeuvre: &Manoeuvre) -> PyResult<String> {
    let v = vehicle.inner.clone();
    let origin = vehicle.origin.clone();
    let m = manoeuvre.inner.clone();
    let (cases, comparisons) = py
        .detach(move || compare::single_run::compare_models(&v, &origin, &m))
        .map_err(input_error)?;
    /// One comparison with the names of its two models.
    #[derive(Serialize)]
    struct Named {
        candidate: &'static str,
        reference: &'static str,
        result: Result<compare::analysis::comparison::Comparison, String>,
    }
    #[derive(Serialize)]
    struct Out {
        cases: Vec<compare::suite::CaseSummary>,
        comparisons: Vec<Named>,
    }
    // Every model ran on the one case, so the comparisons come in the
    // order of `COMPARISONS`, one each.
    let comparisons = compare::suite::COMPARISONS
        .iter()
        .zip(comparisons)
        .map(|(&(candidate, reference), c)| Named {
            candidate,
            reference,
            result: c.result,
        })
        .collect();
    json(&Out { cases, comparisons })
}
