//! `awd trim`: solve a steady turn of the symbolic model and print it.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use symbolic::trim::TrimTarget;
use symbolic::{Model, trim};

use compare::analysis::trim_report::TrimReport;

use super::{
    DEFAULT_VEHICLE, Outcome, RunFailedError, TireShapeArg, check_arg, load_vehicle, print_json,
};

#[derive(Debug, Args)]
pub(crate) struct TrimArgs {
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    pub(crate) vehicle: PathBuf,
    /// Horizontal speed [m/s].
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) speed: f64,
    /// Yaw rate, positive turning right [rad/s].
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) yaw_rate: f64,
    /// Front share ξ of the drive torque [-]; default the vehicle's.
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) split: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    pub(crate) json: bool,
    /// Tire cross-section of the symbolic model.
    #[arg(long, value_enum, default_value_t = TireShapeArg::Thin)]
    pub(crate) tire_shape: TireShapeArg,
}

pub(crate) fn cmd_trim(a: &TrimArgs) -> Result<Outcome> {
    check_arg(
        "--speed",
        a.speed,
        a.speed.is_finite() && a.speed > 0.0,
        "must be a positive number",
    )?;
    check_arg(
        "--yaw-rate",
        a.yaw_rate,
        a.yaw_rate.is_finite(),
        "must be a finite number",
    )?;
    if let Some(xi) = a.split {
        check_arg(
            "--split",
            xi,
            (0.0..=1.0).contains(&xi),
            "must lie in [0, 1]",
        )?;
    }
    let vehicle = load_vehicle(&a.vehicle)?;
    let target = TrimTarget {
        speed: a.speed,
        yaw_rate: a.yaw_rate,
        front_split: a.split.unwrap_or(vehicle.drive.front_split),
    };
    let id =
        super::model_arg::tire_shape_alias(compare::ModelId::Symbolic, Some(a.tire_shape.into()))?;
    let options = id
        .symbolic_options(symbolic::Options::default())
        .ok_or_else(|| anyhow::anyhow!("{id} is not a symbolic model"))?;
    let model = Model::new(&vehicle, options);
    let t = trim::solve(&model, &target).map_err(|e| {
        let msg = format!("trim at {} m/s, {} rad/s: {e}", a.speed, a.yaw_rate);
        match e {
            trim::TrimError::Invalid { .. } => anyhow::anyhow!(msg),
            _ => RunFailedError(msg).into(),
        }
    })?;
    let report = TrimReport::new(&model, &t);
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    if a.json {
        print_json(&report, true)?;
    } else {
        print!("{}", report.table());
    }
    Ok(Outcome::Ok)
}
