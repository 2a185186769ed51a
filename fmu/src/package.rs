//! The FMU file: a zip of `modelDescription.xml`, the binary
//! `binaries/x86_64-linux/awd_fmu.so` (this crate's cdylib, as cargo built
//! it) and `resources/` (the vehicle file as given, the settings). The
//! model is built once here, so a start the model refuses is refused when
//! the FMU is made, not in the user's tool.

use std::io::Write as _;
use std::path::{Path, PathBuf};

use compare::ModelId;
use compare::StepPlant;
use compare::catalogue::{Setup, start_manoeuvre};
use compare::scenario::manoeuvre::Initial;
use vehicle::Vehicle;
use zip::write::SimpleFileOptions;

use crate::description::{MODEL_IDENTIFIER, PLATFORMS, UnknownUnit, model_description};
use crate::settings::{FmuSettings, SETTINGS_FILE, VEHICLE_FILE, check_step};

/// The file name cargo gives this crate's cdylib on linux.
pub const CDYLIB_FILE: &str = "libawd_fmu.so";

/// Why an FMU could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// The vehicle file could not be read or is invalid.
    #[error(transparent)]
    Vehicle(#[from] vehicle::VehicleError),
    /// The step is out of range.
    #[error(transparent)]
    Step(#[from] crate::settings::StepRangeError),
    /// The model cannot start so.
    #[error("model {model}: {source}")]
    Start {
        /// The model.
        model: &'static str,
        /// Why.
        source: compare::StartError,
    },
    /// The binary is missing.
    #[error(
        "the FMU binary {} (or deps/{CDYLIB_FILE} beside it) is missing: build it \
         with `cargo build -p awd-fmu` (the same profile as this awd, so it lands next to it)",
        path.display()
    )]
    MissingBinary {
        /// Where it was looked for.
        path: PathBuf,
    },
    /// A unit has no definition.
    #[error(transparent)]
    Unit(#[from] UnknownUnit),
    /// Reading or writing a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The zip could not be written.
    #[error("{}: {source}", path.display())]
    Zip {
        /// The file.
        path: PathBuf,
        /// The error.
        source: zip::result::ZipError,
    },
}

/// What an FMU is made of.
#[derive(Debug, Clone)]
pub struct FmuSpec<'a> {
    /// The vehicle file.
    pub vehicle_file: &'a Path,
    /// The model.
    pub model: ModelId,
    /// The start.
    pub initial: Initial,
    /// The fixed communication step [s].
    pub step_s: f64,
    /// The default experiment's stop time [s].
    pub stop_time_s: f64,
}

/// The cdylib cargo built beside the executable `exe`: in its directory
/// (target/<profile>/, where `cargo build` puts it) or its `deps/` (where
/// `cargo test` leaves it, not copying it up); the newer if both.
pub fn binary_beside(exe: &Path) -> Result<PathBuf, PackageError> {
    let dir = exe.parent().unwrap_or(Path::new("."));
    let candidates = [dir.join(CDYLIB_FILE), dir.join("deps").join(CDYLIB_FILE)];
    let modified = |p: &PathBuf| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    candidates
        .iter()
        .filter(|p| p.is_file())
        .max_by_key(|p| modified(p))
        .cloned()
        .ok_or_else(|| PackageError::MissingBinary {
            path: candidates[0].clone(),
        })
}

fn read(path: &Path) -> Result<Vec<u8>, PackageError> {
    std::fs::read(path).map_err(|source| PackageError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Write the FMU of `spec` with the binary at `binary` to `out`; the model
/// is built once first (its warnings returned).
pub fn write_fmu(spec: &FmuSpec, binary: &Path, out: &Path) -> Result<Vec<String>, PackageError> {
    let vehicle_bytes = read(spec.vehicle_file)?;
    let vehicle_text = String::from_utf8_lossy(&vehicle_bytes).into_owned();
    let vehicle = Vehicle::from_toml_str(&vehicle_text, spec.vehicle_file)?;
    check_step("--step", spec.step_s)?;
    let start = start_manoeuvre(spec.initial, None);
    let plant =
        StepPlant::new(spec.model, &vehicle, Setup::default(), start).map_err(|source| {
            PackageError::Start {
                model: spec.model.name(),
                source,
            }
        })?;
    let warnings = plant.warnings();
    let settings = FmuSettings::new(spec.model, spec.initial, spec.step_s, &vehicle_text);
    let xml = model_description(&settings, &vehicle.name, spec.stop_time_s)?;
    let so = read(binary)?;
    let settings_text = settings.to_toml();
    let zip_err = |source| PackageError::Zip {
        path: out.to_path_buf(),
        source,
    };
    let io_err = |source| PackageError::Io {
        path: out.to_path_buf(),
        source,
    };
    let file = std::fs::File::create(out).map_err(io_err)?;
    let mut z = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let entries: [(String, &[u8]); 4] = [
        ("modelDescription.xml".to_string(), xml.as_bytes()),
        (
            format!("binaries/{}/{MODEL_IDENTIFIER}.so", PLATFORMS[0]),
            &so,
        ),
        (format!("resources/{VEHICLE_FILE}"), &vehicle_bytes),
        (
            format!("resources/{SETTINGS_FILE}"),
            settings_text.as_bytes(),
        ),
    ];
    for (name, bytes) in entries {
        z.start_file(name, opts).map_err(zip_err)?;
        z.write_all(bytes).map_err(io_err)?;
    }
    z.finish().map_err(zip_err)?;
    Ok(warnings)
}
