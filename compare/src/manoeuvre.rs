//! The manoeuvre file format: what the open-loop inputs and the rider do
//! over a run, one format for the symbolic and the multibody models.
//!
//! ```toml
//! name = "steer_pulse"
//! description = "A 1 s steering-torque pulse while the rider holds 15 m/s"
//! duration_s = 10.0
//! output_rate_hz = 100.0
//! control_rate_hz = 1000.0     # inputs and rider updated here, held between
//! # front_split = 0.5          # overrides the vehicle's drive split ξ
//!
//! [initial]                    # straight, upright running start
//! speed_mps = 15.0
//!
//! [inputs]                     # open loop: tau_rear, tau_front, tau_steer, tau_drive
//! tau_steer = { kind = "pulse", t0_s = 1.0, width_s = 1.0, amplitude = 2.0 }
//!
//! [rider.speed]                # speed error -> total drive torque, split by ξ
//! target = { kind = "constant", value = 15.0 }
//! kp = 2.0
//! ki = 210.0
//! ```
//!
//! Rider outputs add to the open-loop profile of the same input. Every
//! violation is reported with the file, the field path, its value and the
//! rule; unknown fields are refused.

use std::fmt::Display;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use vehicle::{Range, fmt_value};

use crate::profile::Profile;
use crate::ranges;
use crate::rider::{PAPER_SPEED_KI, PAPER_SPEED_KP, PAPER_YAW_RATE_KI, PAPER_YAW_RATE_KP};

/// Default rate at which inputs and the rider are updated [Hz].
pub const DEFAULT_CONTROL_RATE_HZ: f64 = 100.0;
/// Default sign of the yaw-rate loop: counter-steering. A positive steering
/// torque first steers right, but the machine then leans left and turns
/// left, so to raise the yaw rate the loop pushes the bar the other way [-].
pub const DEFAULT_YAW_RATE_SIGN: f64 = -1.0;
/// Largest |initial roll| and |initial steer| accepted [rad] (exclusive):
/// beyond a right angle the machine lies on the ground.
pub const MAX_INITIAL_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_2;
/// Largest number of control steps in one run [-]: keeps a typo in the
/// duration or the rate from running for days or exhausting memory.
pub const MAX_CONTROL_STEPS: f64 = 1.0e9;
/// Relative tolerance of the whole-number timing rules [-].
pub const TIMING_TOLERANCE: f64 = 1.0e-9;

/// Why a manoeuvre file was refused. Every variant names the file; a rule
/// violation also names the field path, its value and the rule.
#[derive(Debug, thiserror::Error)]
pub enum ManoeuvreError {
    /// The file could not be read.
    #[error("{file}: cannot read the manoeuvre file: {source}")]
    Io {
        /// The file as given.
        file: PathBuf,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// Not valid TOML for the schema: syntax, a missing or unknown field
    /// (an unknown input name among them) or a wrong type.
    #[error("{file}:{line}:{column}: {}{message}", field_prefix(.field.as_deref()))]
    Parse {
        /// The file as given.
        file: PathBuf,
        /// 1-based line of the offending text [-].
        line: usize,
        /// 1-based column of the offending text [-].
        column: usize,
        /// Dotted path of the table or key where the error was found, if
        /// it could be located.
        field: Option<String>,
        /// The parser's message, naming the field or value at fault.
        message: String,
    },
    /// A field holds a value that breaks a rule.
    #[error("{file}: field `{field}` = {value}: {rule}")]
    Invalid {
        /// The file as given.
        file: PathBuf,
        /// Dotted field path, e.g. `inputs.tau_steer.width_s`.
        field: String,
        /// The offending value as written.
        value: String,
        /// The rule it breaks.
        rule: String,
    },
}

/// A complete manoeuvre: timing, initial condition, open-loop inputs and
/// rider loops.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manoeuvre {
    /// Short name, used in outputs.
    pub name: String,
    /// What the manoeuvre does and why it is built that way.
    pub description: String,
    /// Length of the run [s].
    pub duration_s: f64,
    /// Rate of the recorded samples [Hz]; the control rate must be a whole
    /// multiple of it.
    pub output_rate_hz: f64,
    /// Rate at which inputs and the rider are updated, held between [Hz].
    #[serde(default = "default_control_rate")]
    pub control_rate_hz: f64,
    /// The running start.
    pub initial: Initial,
    /// Front share ξ of the total drive torque, overriding the vehicle's:
    /// τwf = ξ τ, τwr = (1 − ξ) τ [-].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub front_split: Option<f64>,
    /// Open-loop input profiles.
    #[serde(default)]
    pub inputs: OpenLoop,
    /// Closed-loop rider.
    #[serde(default)]
    pub rider: RiderSpec,
    /// Tire shape of the symbolic model (`"thin"` or `"toroidal"`; absent:
    /// thin, the paper's). `--tire-shape` on the command line overrides it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tire_shape: Option<symbolic::TireShape>,
    /// Vertical loads of the symbolic model in this manoeuvre
    /// (`"static"` or `"quasi_static_transfer"`); absent: the suite's
    /// choice (the paper's constant loads). The multibody has its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_model: Option<symbolic::LoadModel>,
    /// The road (multibody models; the symbolic model refuses a non-flat one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub road: Option<crate::road_file::RoadSection>,
}

fn default_control_rate() -> f64 {
    DEFAULT_CONTROL_RATE_HZ
}

fn default_yaw_rate_sign() -> f64 {
    DEFAULT_YAW_RATE_SIGN
}

fn default_speed_kp() -> f64 {
    PAPER_SPEED_KP
}

fn default_speed_ki() -> f64 {
    PAPER_SPEED_KI
}

fn default_yaw_rate_kp() -> f64 {
    PAPER_YAW_RATE_KP
}

fn default_yaw_rate_ki() -> f64 {
    PAPER_YAW_RATE_KI
}

/// Straight, upright running start, optionally perturbed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Initial {
    /// Forward speed, wheels rolling without slip [m/s].
    pub speed_mps: f64,
    /// Initial roll φ, positive leaning right [rad]; default 0.
    #[serde(default)]
    pub roll_rad: f64,
    /// Initial steer δ, positive turning right [rad]; default 0.
    #[serde(default)]
    pub steer_rad: f64,
    /// Initial yaw rate ψ̇, positive turning right [rad/s]; default 0.
    #[serde(default)]
    pub yaw_rate_radps: f64,
}

/// Open-loop profiles, one per input; an absent one is zero.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OpenLoop {
    /// Rear wheel drive torque τwr, positive driving forward [N m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_rear: Option<Profile>,
    /// Front wheel drive torque τwf, positive driving forward [N m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_front: Option<Profile>,
    /// Steering torque τ, positive steering right [N m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_steer: Option<Profile>,
    /// Total drive torque τ, split by ξ between the wheels [N m].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_drive: Option<Profile>,
}

/// The rider's closed loops; each absent loop is off.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RiderSpec {
    /// Speed → total drive torque (paper's P1, I1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<SpeedLoop>,
    /// Yaw rate → steering torque (paper's P2, I2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_rate: Option<YawRateLoop>,
    /// Roll → steering torque (PID; not in the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roll: Option<RollLoop>,
}

/// PI loop from the horizontal speed error to the total drive torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedLoop {
    /// Speed target [m/s].
    pub target: Profile,
    /// Proportional gain [N m per m/s]; default the paper's P1.
    #[serde(default = "default_speed_kp")]
    pub kp: f64,
    /// Integral gain [N m per m]; default the paper's I1.
    #[serde(default = "default_speed_ki")]
    pub ki: f64,
    /// Start cruising: preload the integral with the drive torque that holds
    /// the initial speed in straight running, as a rider already riding at
    /// that speed would (default true). Without it, the paper's gains give a
    /// speed loop damped at ζ ≈ 0.02 on the default machine, and a run rings
    /// for a minute while the integral winds up from zero.
    #[serde(default = "default_true")]
    pub start_cruising: bool,
}

fn default_true() -> bool {
    true
}

/// PI loop from the yaw-rate error to the steering torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct YawRateLoop {
    /// Yaw-rate target, positive turning right [rad/s].
    pub target: Profile,
    /// Proportional gain [N m per rad/s]; default the paper's P2.
    #[serde(default = "default_yaw_rate_kp")]
    pub kp: f64,
    /// Integral gain [N m per rad]; default the paper's I2.
    #[serde(default = "default_yaw_rate_ki")]
    pub ki: f64,
    /// +1 or −1, multiplying the PI output [-]; default −1 (counter-steering,
    /// see [`DEFAULT_YAW_RATE_SIGN`]).
    #[serde(default = "default_yaw_rate_sign")]
    pub sign: f64,
}

/// PID loop from the roll error to the steering torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollLoop {
    /// Roll target, positive leaning right [rad].
    pub target: Profile,
    /// Proportional gain [N m/rad].
    pub kp: f64,
    /// Integral gain [N m/(rad s)].
    pub ki: f64,
    /// Derivative gain [N m s/rad].
    pub kd: f64,
}

/// Validation helper: builds errors naming the file, field, value and rule.
pub(crate) struct Checker<'a> {
    file: &'a Path,
}

impl<'a> Checker<'a> {
    /// A checker naming `file` in its errors.
    pub(crate) fn new(file: &'a Path) -> Self {
        Checker { file }
    }
}

impl Checker<'_> {
    pub(crate) fn fail(
        &self,
        field: &str,
        value: impl Display,
        rule: impl Into<String>,
    ) -> ManoeuvreError {
        ManoeuvreError::Invalid {
            file: self.file.to_path_buf(),
            field: field.to_string(),
            value: value.to_string(),
            rule: rule.into(),
        }
    }
    pub(crate) fn finite(&self, field: &str, v: f64) -> Result<(), ManoeuvreError> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(self.fail(field, fmt_value(v), "must be a finite number"))
        }
    }
    pub(crate) fn positive(&self, field: &str, v: f64) -> Result<(), ManoeuvreError> {
        self.finite(field, v)?;
        if v > 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, fmt_value(v), "must be positive"))
        }
    }
    /// The documented physical range of the field (see [`crate::ranges`]),
    /// checked by the vehicle crate's one range helper.
    pub(crate) fn within(&self, field: &str, v: f64, range: &Range) -> Result<(), ManoeuvreError> {
        range
            .check(v)
            .map_err(|rule| self.fail(field, fmt_value(v), rule))
    }
    fn angle(&self, field: &str, v: f64) -> Result<(), ManoeuvreError> {
        self.finite(field, v)?;
        if v.abs() < MAX_INITIAL_ANGLE_RAD {
            Ok(())
        } else {
            Err(self.fail(
                field,
                fmt_value(v),
                format!(
                    "must lie strictly within ±{} rad (±90°)",
                    fmt_value(MAX_INITIAL_ANGLE_RAD)
                ),
            ))
        }
    }
}

/// Whether `x` is a whole number within [`TIMING_TOLERANCE`].
fn is_whole(x: f64) -> bool {
    (x - x.round()).abs() <= TIMING_TOLERANCE * x.abs().max(1.0)
}

impl Manoeuvre {
    /// The symbolic model's options for this manoeuvre: `base` with the
    /// manoeuvre's `load_model`, if it sets one.
    pub fn symbolic_options(&self, base: symbolic::Options) -> symbolic::Options {
        symbolic::Options {
            loads: self.load_model.unwrap_or(base.loads),
            ..base
        }
    }

    /// Read, parse and validate a manoeuvre file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, ManoeuvreError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|source| ManoeuvreError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text, path)
    }

    /// Parse and validate TOML text; `file` names the source in errors.
    pub fn from_toml_str(text: &str, file: &Path) -> Result<Self, ManoeuvreError> {
        let mut m: Manoeuvre = toml::from_str(text).map_err(|e| parse_error(text, file, &e))?;
        if let Some(road) = &mut m.road {
            road.load(file)?;
        }
        m.validate(file)?;
        Ok(m)
    }

    /// Check every rule; the first violation is returned.
    pub fn validate(&self, file: &Path) -> Result<(), ManoeuvreError> {
        let k = Checker { file };
        // Sign first (the common mistake, and its plain message), then range.
        k.positive("duration_s", self.duration_s)?;
        k.positive("output_rate_hz", self.output_rate_hz)?;
        k.positive("control_rate_hz", self.control_rate_hz)?;
        k.within("duration_s", self.duration_s, &ranges::DURATION_S)?;
        k.within(
            "output_rate_hz",
            self.output_rate_hz,
            &ranges::OUTPUT_RATE_HZ,
        )?;
        k.within(
            "control_rate_hz",
            self.control_rate_hz,
            &ranges::CONTROL_RATE_HZ,
        )?;
        if self.output_rate_hz > self.control_rate_hz {
            return Err(k.fail(
                "output_rate_hz",
                fmt_value(self.output_rate_hz),
                format!(
                    "must not exceed control_rate_hz = {} (samples are taken at control ticks)",
                    fmt_value(self.control_rate_hz)
                ),
            ));
        }
        let ratio = self.control_rate_hz / self.output_rate_hz;
        if !is_whole(ratio) {
            return Err(k.fail(
                "control_rate_hz",
                fmt_value(self.control_rate_hz),
                format!(
                    "must be a whole multiple of output_rate_hz = {} (ratio {})",
                    fmt_value(self.output_rate_hz),
                    fmt_value(ratio)
                ),
            ));
        }
        let steps = self.duration_s * self.control_rate_hz;
        if steps > MAX_CONTROL_STEPS {
            return Err(k.fail(
                "duration_s",
                fmt_value(self.duration_s),
                format!(
                    "gives {} control steps at control_rate_hz = {}: at most {}",
                    fmt_value(steps),
                    fmt_value(self.control_rate_hz),
                    fmt_value(MAX_CONTROL_STEPS)
                ),
            ));
        }
        if !is_whole(steps) {
            return Err(k.fail(
                "duration_s",
                fmt_value(self.duration_s),
                format!(
                    "must be a whole number of control periods 1/control_rate_hz = {} s ({} periods)",
                    fmt_value(1.0 / self.control_rate_hz),
                    fmt_value(steps)
                ),
            ));
        }
        k.within(
            "initial.speed_mps",
            self.initial.speed_mps,
            &ranges::INITIAL_SPEED,
        )?;
        k.angle("initial.roll_rad", self.initial.roll_rad)?;
        k.angle("initial.steer_rad", self.initial.steer_rad)?;
        k.within(
            "initial.yaw_rate_radps",
            self.initial.yaw_rate_radps,
            &ranges::YAW_RATE,
        )?;
        if let Some(xi) = self.front_split {
            k.within("front_split", xi, &vehicle::ranges::FRONT_SPLIT)?;
        }
        for (name, p) in [
            ("tau_rear", &self.inputs.tau_rear),
            ("tau_front", &self.inputs.tau_front),
            ("tau_steer", &self.inputs.tau_steer),
            ("tau_drive", &self.inputs.tau_drive),
        ] {
            if let Some(p) = p {
                p.check(&format!("inputs.{name}"), &k, &ranges::TORQUE_NM)?;
            }
        }
        let gain = &ranges::GAIN;
        if let Some(s) = &self.rider.speed {
            s.target
                .check("rider.speed.target", &k, &ranges::SPEED_TARGET)?;
            k.within("rider.speed.kp", s.kp, gain)?;
            k.within("rider.speed.ki", s.ki, gain)?;
        }
        if let Some(y) = &self.rider.yaw_rate {
            y.target
                .check("rider.yaw_rate.target", &k, &ranges::YAW_RATE)?;
            k.within("rider.yaw_rate.kp", y.kp, gain)?;
            k.within("rider.yaw_rate.ki", y.ki, gain)?;
            if y.sign != 1.0 && y.sign != -1.0 {
                return Err(k.fail("rider.yaw_rate.sign", fmt_value(y.sign), "must be +1 or -1"));
            }
        }
        if let Some(road) = &self.road {
            road.check(file)?;
        }
        if let Some(r) = &self.rider.roll {
            r.target
                .check("rider.roll.target", &k, &ranges::ROLL_TARGET)?;
            k.within("rider.roll.kp", r.kp, gain)?;
            k.within("rider.roll.ki", r.ki, gain)?;
            k.within("rider.roll.kd", r.kd, gain)?;
        }
        Ok(())
    }

    /// Control period 1/control_rate_hz [s].
    pub fn control_period_s(&self) -> f64 {
        1.0 / self.control_rate_hz
    }

    /// Number of control steps in the run, duration × control rate [-].
    pub fn control_steps(&self) -> u64 {
        // Validated: a whole number no larger than MAX_CONTROL_STEPS.
        (self.duration_s * self.control_rate_hz).round() as u64
    }

    /// Control steps between two recorded samples, control / output rate [-].
    pub fn output_every(&self) -> u64 {
        ((self.control_rate_hz / self.output_rate_hz).round() as u64).max(1)
    }

    /// Time of control tick `k`, k / control rate (not accumulated) [s].
    pub fn tick_time_s(&self, k: u64) -> f64 {
        k as f64 / self.control_rate_hz
    }

    /// The drive split in force: the manoeuvre's, else `vehicle_split` [-].
    pub fn front_split_or(&self, vehicle_split: f64) -> f64 {
        self.front_split.unwrap_or(vehicle_split)
    }
}

/// Turn a TOML error into a [`ManoeuvreError::Parse`] with the line, the
/// column and, where it can be located, the dotted field path.
pub(crate) fn parse_error(text: &str, file: &Path, e: &toml::de::Error) -> ManoeuvreError {
    let site = vehicle::error::toml_error_site(text, e);
    let start = e.span().map_or(0, |s| s.start).min(text.len());
    ManoeuvreError::Parse {
        file: file.to_path_buf(),
        line: site.line,
        column: site.column,
        field: site.field.or_else(|| {
            text.is_char_boundary(start)
                .then(|| field_path_at(text, start))
                .flatten()
        }),
        message: e.message().to_string(),
    }
}

/// "field `path`: " for a located parse error, else nothing.
fn field_prefix(field: Option<&str>) -> String {
    field.map_or_else(String::new, |f| format!("field `{f}`: "))
}

/// Characters of a bare TOML key or dotted key.
fn is_key_text(s: &str) -> bool {
    !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | ' '))
}

/// The table header name of a `[a.b]` or `[[a.b]]` line, if it is one.
fn header_name(line: &str) -> Option<String> {
    let l = line.split('#').next().unwrap_or("").trim();
    let inner = l.strip_prefix('[')?.strip_suffix(']')?;
    let inner = inner.strip_prefix('[').unwrap_or(inner);
    let inner = inner.strip_suffix(']').unwrap_or(inner).trim();
    is_key_text(inner).then(|| {
        inner
            .split('.')
            .map(str::trim)
            .collect::<Vec<_>>()
            .join(".")
    })
}

/// Best-effort dotted path of the key or table at byte `offset`: the last
/// table header before it, plus the key of its line.
fn field_path_at(text: &str, offset: usize) -> Option<String> {
    let before = &text[..offset];
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let this_line = &text[line_start..line_end];
    if let Some(h) = header_name(this_line) {
        return Some(h);
    }
    let header = text[..line_start].lines().rev().find_map(header_name);
    let key = this_line
        .split_once('=')
        .map(|(k, _)| k.trim())
        .filter(|k| is_key_text(k))
        .map(|k| k.split('.').map(str::trim).collect::<Vec<_>>().join("."));
    match (header, key) {
        (Some(h), Some(k)) => Some(format!("{h}.{k}")),
        (Some(h), None) => Some(h),
        (None, Some(k)) => Some(k),
        (None, None) => None,
    }
}

#[cfg(test)]
mod tests;
