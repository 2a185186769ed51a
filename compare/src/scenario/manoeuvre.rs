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

use std::path::Path;

use multibody::road::Road;
use serde::{Deserialize, Serialize};

use vehicle::fmt_value;
use vehicle::friction::FrictionMap;

pub use crate::scenario::check::ManoeuvreError;
use crate::scenario::check::{Checker, parse_error};
pub use crate::scenario::expected::Expected;
use crate::scenario::profile::Profile;
use crate::scenario::ranges;
pub use crate::scenario::rider::{RiderSpec, RollLoop, SpeedLoop, YawRateLoop};
use crate::scenario::road_file::RoadSection;

/// Default rate at which inputs and the rider are updated [Hz].
pub const DEFAULT_CONTROL_RATE_HZ: f64 = 100.0;
/// Largest |initial roll| and |initial steer| accepted [rad] (exclusive):
/// beyond a right angle the machine lies on the ground.
pub const MAX_INITIAL_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_2;
/// Most control steps (duration × control rate) one run may take [-]:
/// 1000 s at 2 kHz; the rider, the inputs and the plant advance once each.
/// A file asking for more is refused at load, naming `duration_s`, so a typo
/// in the duration or the rate never runs for hours.
pub const MAX_CONTROL_STEPS: f64 = 2.0e6;
/// Relative tolerance of the whole-number timing rules [-].
pub const TIMING_TOLERANCE: f64 = 1.0e-9;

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
    /// The road: friction for every model, a height field for the multibody
    /// models only (the symbolic models refuse one by name).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub road: Option<RoadSection>,
    /// The declared outcome: accepted statuses and slip bounds; absent:
    /// every run must end `ok`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expected: Option<Expected>,
}

fn default_control_rate() -> f64 {
    DEFAULT_CONTROL_RATE_HZ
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

/// An initial angle: finite and strictly within a right angle.
fn check_angle(k: &Checker<'_>, field: &str, v: f64) -> Result<(), ManoeuvreError> {
    k.finite(field, v)?;
    if v.abs() < MAX_INITIAL_ANGLE_RAD {
        Ok(())
    } else {
        Err(k.fail(
            field,
            v,
            format!(
                "must lie strictly within ±{} rad (±90°)",
                vehicle::fmt_exact(MAX_INITIAL_ANGLE_RAD)
            ),
        ))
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
        let k = Checker::new(file, "");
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
                self.output_rate_hz,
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
                self.control_rate_hz,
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
                self.duration_s,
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
                self.duration_s,
                format!(
                    "must be a whole number of control periods 1/control_rate_hz = {} s ({} periods)",
                    fmt_value(1.0 / self.control_rate_hz),
                    fmt_value(steps)
                )));
        }
        k.within(
            "initial.speed_mps",
            self.initial.speed_mps,
            &ranges::INITIAL_SPEED,
        )?;
        check_angle(&k, "initial.roll_rad", self.initial.roll_rad)?;
        check_angle(&k, "initial.steer_rad", self.initial.steer_rad)?;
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
                return Err(k.fail("rider.yaw_rate.sign", y.sign, "must be +1 or -1"));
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
        if let Some(c) = &self.rider.cascade {
            c.check(
                "rider.cascade",
                &k,
                self.rider.yaw_rate.is_some() || self.rider.roll.is_some(),
            )?;
        }
        if let Some(t) = &self.rider.traction {
            t.check("rider.traction", &k)?;
        }
        if let Some(d) = &self.rider.distribution {
            d.check("rider.distribution", &k)?;
        }
        if let Some(e) = &self.expected {
            e.check("expected", &k)?;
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

    /// The declared outcome (the default, every run `ok`, when absent).
    pub fn expected_or_default(&self) -> Expected {
        self.expected.clone().unwrap_or_default()
    }

    /// The drive split in force: the manoeuvre's, else `vehicle_split` [-].
    pub fn front_split_or(&self, vehicle_split: f64) -> f64 {
        self.front_split.unwrap_or(vehicle_split)
    }
}

/// Refuse a manoeuvre whose road has a height field for the symbolic
/// models: they run on the flat road (with the road's friction), so a height
/// field is refused by name rather than silently flattened.
pub fn refuse_for_symbolic(m: &Manoeuvre) -> Result<(), String> {
    match &m.road {
        Some(r) if r.height_field.is_some() => Err(format!(
            "manoeuvre `{}` has a road height field (road.height_field): the symbolic models \
             run on the flat road only (friction patches and a μ-split are fine); run it with \
             a multibody model",
            m.name
        )),
        _ => Ok(()),
    }
}

/// The road friction map of a manoeuvre (dry everywhere without a `[road]`).
pub fn friction_of(m: &Manoeuvre) -> FrictionMap {
    m.road
        .as_ref()
        .map(RoadSection::friction_map)
        .unwrap_or_default()
}

/// The multibody road of a manoeuvre (flat when it has no `[road]`).
pub fn road_of(m: &Manoeuvre) -> Road {
    m.road.as_ref().map(RoadSection::road).unwrap_or_default()
}

#[cfg(test)]
mod tests;
