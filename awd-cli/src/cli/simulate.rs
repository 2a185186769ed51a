//! `awd simulate`: one manoeuvre on one model, written as
//! DIR/timeseries.csv and DIR/summary.json; `--live` serves it to Foxglove
//! as it runs ([`super::live`]).

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use serde::Serialize;

use compare::Sample;
use compare::catalogue::{self, ModelId, Setup};
use compare::report::output::{self, SUMMARY_FILE};
use compare::report::staging::Staging;
use compare::run::{Observer, RunSummary};
use compare::scenario::{budget, manoeuvre};
use compare::signals::SignalInfo;
use compare::{Manoeuvre, RunResult};
use indicatif::ProgressBar;
use interface::{BodyShape, Scene};
use vehicle::Vehicle;

use super::live::{LIVE_HOST, LiveView, MAX_WAIT_S, Pace};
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
    /// Serve the run as it goes to Foxglove over its WebSocket protocol on
    /// 127.0.0.1 at PORT (0 or none: a free port, printed on stderr): the
    /// 3D scene and the plots of `run.mcap`; the server ends with the run.
    #[arg(long, value_name = "PORT", num_args = 0..=1, default_missing_value = "0")]
    pub(crate) live: Option<u16>,
    /// With `--live`: pace the run at real time, or as fast as it goes.
    #[arg(long, value_enum, default_value_t = Pace::Realtime)]
    pub(crate) live_pace: Pace,
    /// With `--live`: wait up to this long for a first viewer before the
    /// run starts (at most 600 s) [s].
    #[arg(long, default_value_t = 0.0)]
    pub(crate) live_wait_s: f64,
}

/// The progress bar, and the live view when there is one.
struct Watch<'a> {
    bar: &'a ProgressBar,
    live: Option<&'a mut LiveView>,
}

impl Observer for Watch<'_> {
    fn start(&mut self, shapes: &[BodyShape], extra_columns: &[SignalInfo]) {
        if let Some(l) = self.live.as_deref_mut() {
            l.start(shapes, extra_columns);
        }
    }

    fn sample(&mut self, sample: &Sample, scene: Option<&Scene>, extras: &[f64]) {
        self.bar.inc(1);
        if let Some(l) = self.live.as_deref_mut() {
            l.sample(sample, scene, extras);
        }
    }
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

/// Run `manoeuvre` on catalogue model `id` with a progress bar, served live
/// by `live` if given.
fn run_with_bar(
    id: ModelId,
    vehicle: &Vehicle,
    manoeuvre: &Manoeuvre,
    hide_progress: bool,
    live: Option<&mut LiveView>,
) -> Result<RunResult> {
    let bar = progress_bar(manoeuvre, hide_progress);
    let mut watch = Watch { bar: &bar, live };
    let result = catalogue::run_observed(id, vehicle, &Setup::default(), manoeuvre, &mut watch);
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
    if !(0.0..=MAX_WAIT_S).contains(&a.live_wait_s) {
        anyhow::bail!(
            "--live-wait-s = {}: must lie in [0, {MAX_WAIT_S}] s",
            vehicle::fmt_exact(a.live_wait_s)
        );
    }
    let stage = Staging::begin(&a.out)?;
    let mut live = match a.live {
        Some(port) => Some(LiveView::start(id.name(), port, a.live_pace)?),
        None => None,
    };
    if let Some(l) = &live {
        l.wait_for_viewer(a.live_wait_s);
    }
    let result = run_with_bar(id, &vehicle, &manoeuvre, a.json, live.as_mut())?;
    if let Some(mut l) = live {
        l.stop();
        eprintln!("live view: {LIVE_HOST} closed with the run");
    }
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
