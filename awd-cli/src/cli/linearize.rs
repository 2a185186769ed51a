//! `awd linearize`: eigenvalues about straight running, of the symbolic
//! model (exact Jacobian) or of a multibody machine (its own step map).

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use symbolic::{Model, Options, linearize};
use vehicle::Vehicle;

use compare::ModelId;
use compare::analysis::modal_report::{ModalReport, SpeedModes};

use super::model_arg::{ModelArg, multibody_alias, tire_shape_alias};
use super::{DEFAULT_VEHICLE, Outcome, TireShapeArg, check_arg, load_vehicle, print_json};

#[derive(Debug, Args)]
pub(crate) struct LinearizeArgs {
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    pub(crate) vehicle: PathBuf,
    /// Speeds of straight running, comma separated [m/s]; a speed that
    /// fails is reported and the others still run (exit code 3).
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        num_args = 1,
        allow_hyphen_values = true
    )]
    pub(crate) speeds: Vec<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
    /// With `--model symbolic`: tire cross-section (toroidal: `--model
    /// symbolic_toroidal_static`).
    #[arg(long, value_enum)]
    pub(crate) tire_shape: Option<TireShapeArg>,
    /// Which catalogue model to linearize (the symbolic ones by their exact
    /// Jacobian, the multibody ones numerically, from their step map).
    #[arg(long, value_enum, default_value_t = ModelArg(ModelId::Symbolic))]
    pub(crate) model: ModelArg,
    /// With `--model multibody`: `--model multibody_equivalent`.
    #[arg(long, conflicts_with = "torus_equivalent")]
    pub(crate) equivalent: bool,
    /// With `--model multibody`: `--model multibody_torus_equivalent`.
    #[arg(long)]
    pub(crate) torus_equivalent: bool,
    /// With a multibody model whose slips are steady (the equivalent
    /// ones): step the tires' slip damper implicitly, so that stiff tires
    /// (the Whipple limit, K = 1e7 and up) need no substeps
    /// (`multibody::Config::implicit_slip`).
    #[arg(long)]
    pub(crate) implicit_slip: bool,
    /// With a multibody model: its integration step instead of the model's
    /// own [s] (the step map's error is first order in it).
    #[arg(long)]
    pub(crate) dt_s: Option<f64>,
}

pub(crate) fn cmd_linearize(a: &LinearizeArgs) -> Result<Outcome> {
    for &v in &a.speeds {
        check_arg(
            "--speeds",
            v,
            v.is_finite() && v > 0.0,
            "every speed must be a positive number",
        )?;
    }
    let id = multibody_alias(a.model.0, a.equivalent, a.torus_equivalent)?;
    let id = tire_shape_alias(id, a.tire_shape.map(Into::into))?;
    let vehicle = load_vehicle(&a.vehicle)?;
    let Some(options) = id.symbolic_options(Options::default()) else {
        return linearize_multibody(a, id, &vehicle);
    };
    if a.implicit_slip || a.dt_s.is_some() {
        anyhow::bail!(
            "--implicit-slip and --dt-s apply to a multibody model; {} is linearized exactly",
            id.name()
        );
    }
    let model = Model::new(&vehicle, options);
    report_speeds(a, id, Vec::new(), |v| {
        // The requested speed, exactly (the trim reproduces it to round-off).
        linearize::straight(&model, v)
            .map(|l| SpeedModes {
                speed_mps: v,
                ..SpeedModes::from(&l)
            })
            .map_err(|e| format!("straight running at {v} m/s: {e}"))
    })
}

/// `awd linearize` of a multibody model: the rapier machine's own modes.
pub(crate) fn linearize_multibody(
    a: &LinearizeArgs,
    id: ModelId,
    vehicle: &Vehicle,
) -> Result<Outcome> {
    let mut config = id.multibody_config().unwrap_or_default();
    config.implicit_slip = a.implicit_slip;
    if let Some(dt) = a.dt_s {
        check_arg(
            "--dt-s",
            dt,
            dt.is_finite() && dt > 0.0,
            "the step must be a positive number of seconds",
        )?;
        config.dt_s = dt;
    }
    // The split's adjustments, once: every speed's machine has the same.
    let warnings = multibody::Machine::new(vehicle, &config)
        .map(|m| m.split().warnings())
        .unwrap_or_default();
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    // What `simulate` refuses at a running start is refused here too (exit 1).
    for &v in &a.speeds {
        multibody::modes::check_start(vehicle, &config, v)
            .map_err(|e| anyhow::anyhow!("cannot build the multibody machine at {v} m/s: {e}"))?;
    }
    report_speeds(a, id, warnings, |v| {
        multibody::modes::straight(vehicle, &config, v)
            .map(|l| SpeedModes::from(&l))
            .map_err(|e| format!("multibody straight running at {v} m/s: {e}"))
    })
}

/// Linearize at every requested speed with `at`, print the report (JSON or
/// a table); a speed that fails is reported and makes the outcome a failure.
fn report_speeds(
    a: &LinearizeArgs,
    id: ModelId,
    warnings: Vec<String>,
    at: impl Fn(f64) -> std::result::Result<SpeedModes, String>,
) -> Result<Outcome> {
    let mut speeds = Vec::with_capacity(a.speeds.len());
    let mut outcome = Outcome::Ok;
    for &v in &a.speeds {
        match at(v) {
            Ok(m) => speeds.push(m),
            Err(error) => {
                eprintln!("error: {error}");
                outcome = Outcome::RunFailed;
                speeds.push(SpeedModes::failed(v, error));
            }
        }
    }
    let report = ModalReport {
        model: id.name().to_string(),
        speeds,
        warnings,
    };
    if a.json {
        print_json(&report, true)?;
    } else {
        print!("{}", report.table());
    }
    Ok(outcome)
}
