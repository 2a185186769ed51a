//! `awd fmu`: a catalogue model of a vehicle as an FMI 3.0 co-simulation
//! FMU (docs/fmu.md), its start and fixed step from a manoeuvre file or
//! the flags. The binary is the `awd-fmu` cdylib cargo built beside `awd`.

use std::path::PathBuf;

use anyhow::{Context as _, Result, bail};
use clap::Args;
use serde::Serialize;

use compare::scenario::manoeuvre::{DEFAULT_CONTROL_RATE_HZ, Initial};
use compare::{Manoeuvre, ModelId};

use super::model_arg::ModelArg;
use super::{DEFAULT_VEHICLE, Outcome, print_json};

/// Start speed without `--manoeuvre` or `--speed`: the paper's manoeuvres' [m/s].
const DEFAULT_SPEED_MPS: f64 = 15.0;
/// Default experiment's stop time without `--manoeuvre`: the paper's runs' [s].
const DEFAULT_STOP_TIME_S: f64 = 30.0;

#[derive(Debug, Args)]
pub(crate) struct FmuArgs {
    /// Model the FMU steps: any model of the catalogue (a start value;
    /// the importer may set the `model` parameter to another).
    #[arg(long, value_enum, default_value_t = ModelArg(ModelId::Symbolic))]
    pub(crate) model: ModelArg,
    /// Vehicle file (TOML), shipped as the FMU's resources/vehicle.toml.
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    pub(crate) vehicle: PathBuf,
    /// The FMU file to write.
    #[arg(long)]
    pub(crate) out: PathBuf,
    /// Take the start, the step (the control period) and the stop time
    /// from this manoeuvre file; its inputs are the importer's to give.
    #[arg(long)]
    pub(crate) manoeuvre: Option<PathBuf>,
    /// Start speed [m/s] (default: the manoeuvre's, else 15).
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) speed: Option<f64>,
    /// Fixed communication step [s] (default: the manoeuvre's control
    /// period, else 1/100).
    #[arg(long, allow_hyphen_values = true)]
    pub(crate) step: Option<f64>,
}

/// What `awd fmu` prints.
#[derive(Debug, Serialize)]
struct FmuSummary {
    fmu_file: String,
    size_bytes: u64,
    model: &'static str,
    vehicle_file: String,
    communication_step_s: f64,
    initial: Initial,
    binary: String,
    platforms: Vec<&'static str>,
    warnings: Vec<String>,
}

pub(crate) fn cmd_fmu(a: &FmuArgs) -> Result<Outcome> {
    let (mut initial, mut step_s, stop_time_s) = match &a.manoeuvre {
        Some(path) => {
            let m = Manoeuvre::from_file(path)?;
            if m.road.is_some() || m.tire_shape.is_some() || m.load_model.is_some() {
                bail!(
                    "{}: the FMU runs on the flat, dry road with the model's own tires and \
                     loads; a manoeuvre with road, tire_shape or load_model cannot set it up \
                     (choose the model with --model)",
                    path.display()
                );
            }
            (m.initial, m.control_period_s(), m.duration_s)
        }
        None => (
            Initial {
                speed_mps: DEFAULT_SPEED_MPS,
                roll_rad: 0.0,
                steer_rad: 0.0,
                yaw_rate_radps: 0.0,
            },
            1.0 / DEFAULT_CONTROL_RATE_HZ,
            DEFAULT_STOP_TIME_S,
        ),
    };
    if let Some(v) = a.speed {
        initial.speed_mps = v;
    }
    if let Some(s) = a.step {
        step_s = s;
    }
    let exe = std::env::current_exe().context("locating the awd executable")?;
    let binary = awd_fmu::binary_beside(&exe)?;
    let spec = awd_fmu::FmuSpec {
        vehicle_file: &a.vehicle,
        model: a.model.0,
        initial,
        step_s,
        stop_time_s,
    };
    let tmp = a.out.with_extension("fmu.partial");
    let warnings = match awd_fmu::write_fmu(&spec, &binary, &tmp) {
        Ok(w) => w,
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            return Err(e.into());
        }
    };
    std::fs::rename(&tmp, &a.out)
        .with_context(|| format!("renaming {} to {}", tmp.display(), a.out.display()))?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }
    let size_bytes = std::fs::metadata(&a.out)
        .with_context(|| a.out.display().to_string())?
        .len();
    print_json(
        &FmuSummary {
            fmu_file: a.out.display().to_string(),
            size_bytes,
            model: a.model.0.name(),
            vehicle_file: a.vehicle.display().to_string(),
            communication_step_s: step_s,
            initial,
            binary: binary.display().to_string(),
            platforms: awd_fmu::description::PLATFORMS.to_vec(),
            warnings,
        },
        false,
    )?;
    Ok(Outcome::Ok)
}
