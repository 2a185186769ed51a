//! What an FMU is built with besides the vehicle: the model, the start and
//! the communication step, kept as `resources/fmu.toml` beside
//! `resources/vehicle.toml`. `awd fmu` writes it and the model description's
//! start values from the same [`FmuSettings`]; the binary reads it back.

use compare::ModelId;
use compare::scenario::manoeuvre::Initial;
use compare::scenario::ranges;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The settings file inside the FMU's resources.
pub const SETTINGS_FILE: &str = "fmu.toml";
/// The vehicle file inside the FMU's resources.
pub const VEHICLE_FILE: &str = "vehicle.toml";

/// The FMU's model, start and step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuSettings {
    /// The model description's instantiation token (checked at instantiation).
    pub instantiation_token: String,
    /// The catalogue model's name (`compare::ModelId::name`).
    pub model: String,
    /// The fixed communication step [s].
    pub communication_step_s: f64,
    /// The start (default of the initial-condition parameters).
    pub initial: Initial,
}

/// Why settings are refused.
#[derive(Debug, thiserror::Error)]
pub enum SettingsError {
    /// The step is out of its range.
    #[error(transparent)]
    Step(#[from] StepRangeError),
    /// The model name is not in the catalogue.
    #[error(transparent)]
    Model(#[from] compare::catalogue::UnknownModel),
    /// The settings file does not parse.
    #[error("{file}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
}

impl FmuSettings {
    /// Settings of `model` from `initial`, stepping by `step_s` [s], with the
    /// token derived from them and the vehicle file's text.
    pub fn new(model: ModelId, initial: Initial, step_s: f64, vehicle_text: &str) -> Self {
        let mut s = Self {
            instantiation_token: String::new(),
            model: model.name().to_string(),
            communication_step_s: step_s,
            initial,
        };
        s.instantiation_token = token(&s, vehicle_text);
        s
    }

    /// The settings in `text` (of file `file`), checked.
    pub fn parse(text: &str, file: &str) -> Result<Self, SettingsError> {
        let s: Self = toml::from_str(text).map_err(|e| SettingsError::Parse {
            file: file.to_string(),
            message: e.to_string(),
        })?;
        s.model_id()?;
        check_step(file, s.communication_step_s)?;
        Ok(s)
    }

    /// The catalogue model.
    pub fn model_id(&self) -> Result<ModelId, compare::catalogue::UnknownModel> {
        ModelId::from_name(&self.model)
    }

    /// As TOML text.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }
}

/// A communication step out of its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{origin}: communication_step_s = {value} s: 1/step {rule}")]
pub struct StepRangeError {
    /// Where the step came from (a file, a flag).
    pub origin: String,
    /// The step [s].
    pub value: f64,
    /// The rule it breaks.
    pub rule: String,
}

/// The step's rate within the documented control rates
/// (`ranges::CONTROL_RATE_HZ`, the rates a manoeuvre file may have).
pub fn check_step(source: &str, step_s: f64) -> Result<(), StepRangeError> {
    ranges::CONTROL_RATE_HZ
        .check(1.0 / step_s)
        .map_err(|rule| StepRangeError {
            origin: source.to_string(),
            value: step_s,
            rule,
        })
}

/// `{awd-` and the first 16 bytes of SHA-256 over the settings and the
/// vehicle text, in hex, `}`: a new build of other content gets a new token.
fn token(s: &FmuSettings, vehicle_text: &str) -> String {
    let mut h = Sha256::new();
    h.update(s.to_toml().as_bytes());
    h.update(vehicle_text.as_bytes());
    let hex: String = h.finalize()[..16]
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    format!("{{awd-{hex}}}")
}
