//! One steady turn across the model family (issue 7, item 3): roll, steer,
//! steering torque and drive power of the paper's Sec. VII turn on every
//! model, from the thin paper model to the full multibody machine.
//!
//! The symbolic rows are exact trims (`symbolic::trim::solve`); the multibody
//! rows are the steady state of the closed-loop steady-turn manoeuvre run
//! longer than the file asks ([`FAMILY_DURATION_S`]), averaged over the last
//! [`FAMILY_WINDOW_S`] seconds; the spread over that window is kept beside
//! each mean so a row that is not steady shows it.

use serde::{Deserialize, Serialize};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};
use vehicle::Vehicle;

use crate::catalogue::{Engine, ModelId};
use crate::plant::multibody_plant::MultibodyPlant;
use crate::run::{RunResult, Sample, run};
use crate::scenario::manoeuvre::Manoeuvre;

/// Duration of the multibody steady-turn runs [s]: long enough for the
/// rider's yaw-rate and speed loops to settle.
pub const FAMILY_DURATION_S: f64 = 60.0;
/// Averaging window at the end of the multibody runs [s].
pub const FAMILY_WINDOW_S: f64 = 20.0;

/// The family in table order: every model of the catalogue.
pub const MEMBERS: &[ModelId] = ModelId::ALL;

/// A mean over the averaging window with its spread.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Steady {
    /// Mean (the trim value for symbolic rows).
    pub mean: f64,
    /// Largest minus smallest over the window (0 for a trim).
    pub spread: f64,
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FamilyRow {
    /// Model name.
    pub model: String,
    /// Its physics in words.
    pub physics: String,
    /// How the row was obtained: `trim` or `closed_loop_run`.
    pub method: String,
    /// Roll φ [rad].
    pub roll_rad: Option<Steady>,
    /// Steer δ [rad].
    pub steer_rad: Option<Steady>,
    /// Rider's steering torque τ [N m].
    pub steer_torque_nm: Option<Steady>,
    /// Drive power of the wheel torques [W].
    pub drive_power_w: Option<Steady>,
    /// Yaw rate reached [rad/s].
    pub yaw_rate_radps: Option<Steady>,
    /// Speed reached [m/s].
    pub speed_mps: Option<Steady>,
    /// `ok`, or why the row has no numbers.
    pub status: String,
}

/// The operating point of a closed-loop steady-turn manoeuvre: its speed and
/// yaw-rate targets at the end, `None` if it lacks either loop.
pub fn operating_point(m: &Manoeuvre) -> Option<(f64, f64)> {
    let speed = m.rider.speed.as_ref()?.target.value(m.duration_s);
    let yaw = m.rider.yaw_rate.as_ref()?.target.value(m.duration_s);
    Some((speed, yaw))
}

fn exact(x: f64) -> Option<Steady> {
    Some(Steady {
        mean: x,
        spread: 0.0,
    })
}

pub(crate) fn symbolic_row(
    vehicle: &Vehicle,
    member: ModelId,
    options: Options,
    point: (f64, f64),
) -> FamilyRow {
    let model = Model::new(vehicle, options);
    let target = TrimTarget {
        speed: point.0,
        yaw_rate: point.1,
        front_split: vehicle.drive.front_split,
    };
    let mut row = empty_row(member, "trim");
    match solve(&model, &target) {
        Ok(t) => {
            row.roll_rad = exact(t.roll);
            row.steer_rad = exact(t.steer);
            row.steer_torque_nm = exact(t.inputs.tau_steer);
            row.drive_power_w = exact(t.drive_power);
            row.yaw_rate_radps = exact(point.1);
            row.speed_mps = exact(point.0);
            row.status = crate::run::STATUS_OK.to_string();
        }
        Err(e) => row.status = format!("trim failed: {e}"),
    }
    row
}

fn empty_row(member: ModelId, method: &str) -> FamilyRow {
    FamilyRow {
        model: member.name().to_string(),
        physics: member.physics().to_string(),
        method: method.to_string(),
        roll_rad: None,
        steer_rad: None,
        steer_torque_nm: None,
        drive_power_w: None,
        yaw_rate_radps: None,
        speed_mps: None,
        status: String::new(),
    }
}

/// Mean and spread of `f` over the samples at t ≥ `from_s`.
fn steady(samples: &[Sample], from_s: f64, f: impl Fn(&Sample) -> f64) -> Option<Steady> {
    let xs: Vec<f64> = samples.iter().filter(|s| s.t_s >= from_s).map(f).collect();
    if xs.is_empty() || xs.iter().any(|x| !x.is_finite()) {
        return None;
    }
    let mean = xs.iter().sum::<f64>() / xs.len() as f64;
    let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some(Steady {
        mean,
        spread: hi - lo,
    })
}

pub(crate) fn multibody_row(
    vehicle: &Vehicle,
    member: ModelId,
    config: &multibody::Config,
    manoeuvre: &Manoeuvre,
) -> FamilyRow {
    multibody_run(vehicle, member, config, manoeuvre).0
}

/// [`multibody_row`] with the run it was taken from (`None` when the
/// machine could not be built).
pub(crate) fn multibody_run(
    vehicle: &Vehicle,
    member: ModelId,
    config: &multibody::Config,
    manoeuvre: &Manoeuvre,
) -> (FamilyRow, Option<RunResult>) {
    let mut row = empty_row(member, "closed_loop_run");
    let mut m = manoeuvre.clone();
    m.duration_s = m.duration_s.max(FAMILY_DURATION_S);
    let mut plant = match MultibodyPlant::new(vehicle, config, &m.initial) {
        Ok(p) => p,
        Err(e) => {
            row.status = format!("not started: {e}");
            return (row, None);
        }
    };
    let result: RunResult = run(&mut plant, &m);
    if !result.is_ok() {
        row.status = result.status.clone();
        return (row, Some(result));
    }
    let from = m.duration_s - FAMILY_WINDOW_S;
    let s = &result.samples;
    row.roll_rad = steady(s, from, |x| x.observation.roll);
    row.steer_rad = steady(s, from, |x| x.observation.steer);
    row.steer_torque_nm = steady(s, from, |x| x.inputs.tau_steer);
    row.drive_power_w = steady(s, from, |x| x.observation.drive_power);
    row.yaw_rate_radps = steady(s, from, |x| x.observation.yaw_rate);
    row.speed_mps = steady(s, from, |x| x.observation.speed);
    row.status = crate::run::STATUS_OK.to_string();
    (row, Some(result))
}

/// The family table for `vehicle` at the operating point of the closed-loop
/// steady-turn manoeuvre `steady_turn` (its speed and final yaw-rate
/// targets); `thin` are the suite's options of the paper's model, from which
/// the toroidal rows are derived. Rows in [`MEMBERS`] order, computed in
/// parallel; `None` if the manoeuvre has no speed or yaw-rate loop.
pub fn table(vehicle: &Vehicle, steady_turn: &Manoeuvre, thin: Options) -> Option<Vec<FamilyRow>> {
    use rayon::prelude::*;
    let point = operating_point(steady_turn)?;
    Some(
        MEMBERS
            .par_iter()
            .map(|&member| match member.engine(thin) {
                Engine::Symbolic(options) => symbolic_row(vehicle, member, options, point),
                Engine::Multibody(config) => multibody_row(vehicle, member, &config, steady_turn),
            })
            .collect(),
    )
}
