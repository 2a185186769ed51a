//! `awd simulate`: one manoeuvre on one model, written as
//! DIR/timeseries.csv and DIR/summary.json.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use serde::Serialize;

use compare::catalogue::{self, ModelId, Setup};
use compare::report::output::{self, SUMMARY_FILE};
use compare::report::staging::Staging;
use compare::run::RunSummary;
use compare::scenario::{budget, manoeuvre};
use compare::{Manoeuvre, RunResult};
use vehicle::Vehicle;

use super::model_arg::{ModelArg, multibody_alias, tire_shape_alias};
use super::{
    DEFAULT_VEHICLE, Outcome, TireShapeArg, load_vehicle, outcome_of, print_json, progress_bar,
};

#[derive(Debug, Args)]
pub(crate) struct SimulateArgs {
    /// Model to run: any model of the catalogue.
    #[arg(long, value_enum, default_value_t = ModelArg(ModelId::Symbolic))]
    pub(crate) model: ModelArg,
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    pub(crate) vehicle: PathBuf,
    /// Manoeuvre file (TOML).
    #[arg(long)]
    pub(crate) manoeuvre: PathBuf,
    /// Output directory, created if missing.
    #[arg(long)]
    pub(crate) out: PathBuf,
    /// Print the summary as one compact JSON line and show no progress bar.
    #[arg(long)]
    pub(crate) json: bool,
    /// With `--model multibody`: the equivalence configuration, i.e.
    /// `--model multibody_equivalent`.
    #[arg(long)]
    pub(crate) equivalent: bool,
    /// With `--model symbolic`: tire cross-section, overriding the manoeuvre
    /// file's `tire_shape` (toroidal: `--model symbolic_toroidal_static`).
    #[arg(long, value_enum)]
    pub(crate) tire_shape: Option<TireShapeArg>,
}

/// What `awd simulate` prints and writes to DIR/summary.json.
#[derive(Debug, Serialize)]
struct SimulateSummary {
    /// Catalogue name of the model that ran.
    model: &'static str,
    /// Vehicle file as given.
    vehicle_file: String,
    /// Manoeuvre file as given.
    manoeuvre_file: String,
    /// Manoeuvre name.
    manoeuvre: String,
    /// Time-series file written.
    timeseries_file: String,
    #[serde(flatten)]
    run: RunSummary,
}

/// Run `manoeuvre` on catalogue model `id` with a progress bar.
fn run_with_bar(
    id: ModelId,
    vehicle: &Vehicle,
    manoeuvre: &Manoeuvre,
    hide_progress: bool,
) -> Result<RunResult> {
    let bar = progress_bar(manoeuvre, hide_progress);
    let result = catalogue::run(id, vehicle, &Setup::default(), manoeuvre, &mut |_| {
        bar.inc(1)
    });
    bar.finish_and_clear();
    Ok(result?)
}

/// The catalogue model the arguments name, and the manoeuvre as it runs on
/// it: `--tire-shape`, or the file's `tire_shape` on `--model symbolic`,
/// chooses the symbolic model and is then taken out of the manoeuvre.
pub(crate) fn resolve_model(
    a: &SimulateArgs,
    mut manoeuvre: Manoeuvre,
) -> Result<(ModelId, Manoeuvre)> {
    let id = multibody_alias(a.model.0, a.equivalent, false)?;
    let flag = a.tire_shape.map(Into::into);
    if flag.is_none() && id != ModelId::Symbolic {
        return Ok((id, manoeuvre));
    }
    let id = tire_shape_alias(id, flag.or(manoeuvre.tire_shape))?;
    manoeuvre.tire_shape = None;
    Ok((id, manoeuvre))
}

pub(crate) fn cmd_simulate(a: &SimulateArgs) -> Result<Outcome> {
    let vehicle = load_vehicle(&a.vehicle)?;
    let (id, manoeuvre) = resolve_model(a, Manoeuvre::from_file(&a.manoeuvre)?)?;
    if !id.is_multibody() {
        manoeuvre::refuse_for_symbolic(&manoeuvre).map_err(anyhow::Error::msg)?;
    }
    budget::check(&manoeuvre, id.multibody_config().map(|c| c.dt_s))?;
    let stage = Staging::begin(&a.out)?;
    let result = run_with_bar(id, &vehicle, &manoeuvre, a.json)?;
    for w in &result.warnings {
        eprintln!("warning: {w}");
    }
    output::write_run_timeseries(stage.path(), &result, None)?;
    let summary = SimulateSummary {
        model: id.name(),
        vehicle_file: a.vehicle.display().to_string(),
        manoeuvre_file: a.manoeuvre.display().to_string(),
        manoeuvre: manoeuvre.name.clone(),
        timeseries_file: a.out.join(output::TIMESERIES_FILE).display().to_string(),
        run: result.summary(),
    };
    output::write_json(&stage.path().join(SUMMARY_FILE), &summary)?;
    stage.commit()?;
    print_json(&summary, a.json)?;
    Ok(outcome_of([summary.run.status.as_str()]))
}
