//! The weave, wobble and capsize eigenvalues of every member of the model
//! family at one speed (issue 7, item 4): the symbolic models from their
//! exact linearization, the multibody machines from the engine's own step
//! map (`multibody::modes`). These are what the report explains the
//! model-against-model differences with.

use serde::{Deserialize, Serialize};
use symbolic::{Model, Options};
use vehicle::Vehicle;

use crate::analysis::steady_family::MEMBERS;
use crate::catalogue::Engine;

/// The modes the report compares across models.
pub const COMPARED_MODES: [&str; 3] = ["capsize", "weave", "wobble"];

/// One named eigenvalue of one model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModeValue {
    /// Mode name (`capsize`, `weave`, `wobble`).
    pub mode: String,
    /// Real part [1/s].
    pub re: f64,
    /// Imaginary part [rad/s].
    pub im: f64,
}

/// The compared modes of one model at one speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelModes {
    /// Model name.
    pub model: String,
    /// Speed of straight running [m/s].
    pub speed_mps: f64,
    /// The least-damped eigenvalue of each compared mode the model has.
    pub modes: Vec<ModeValue>,
    /// `ok`, or why the model could not be linearized.
    pub status: String,
}

fn name_of<M: Serialize>(mode: &M) -> String {
    serde_json::to_value(mode)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// The least-damped (largest real part) eigenvalue of each compared mode.
fn pick(eigen: impl Iterator<Item = (String, f64, f64)>) -> Vec<ModeValue> {
    let all: Vec<(String, f64, f64)> = eigen.collect();
    COMPARED_MODES
        .iter()
        .filter_map(|&m| {
            all.iter()
                .filter(|(n, _, _)| n == m)
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(n, re, im)| ModeValue {
                    mode: n.clone(),
                    re: *re,
                    im: *im,
                })
        })
        .collect()
}

fn symbolic_modes(
    vehicle: &Vehicle,
    options: Options,
    speed: f64,
) -> Result<Vec<ModeValue>, String> {
    let model = Model::new(vehicle, options);
    let l = symbolic::linearize::straight(&model, speed).map_err(|e| e.to_string())?;
    Ok(pick(l.eigen.iter().map(|e| (name_of(&e.mode), e.re, e.im))))
}

fn multibody_modes(
    vehicle: &Vehicle,
    config: &multibody::Config,
    speed: f64,
) -> Result<Vec<ModeValue>, String> {
    let l = multibody::modes::straight(vehicle, config, speed).map_err(|e| e.to_string())?;
    Ok(pick(l.eigen.iter().map(|e| (name_of(&e.mode), e.re, e.im))))
}

/// The compared modes of every family member at `speed` [m/s], in
/// [`MEMBERS`] order, computed in parallel.
pub fn family_modes(vehicle: &Vehicle, thin: Options, speed: f64) -> Vec<ModelModes> {
    use rayon::prelude::*;
    MEMBERS
        .par_iter()
        .map(|&member| {
            let result = match member.engine(thin) {
                Engine::Symbolic(options) => symbolic_modes(vehicle, options, speed),
                Engine::Multibody(config) => multibody_modes(vehicle, &config, speed),
            };
            let (modes, status) = match result {
                Ok(m) => (m, crate::run::STATUS_OK.to_string()),
                Err(e) => (Vec::new(), e),
            };
            ModelModes {
                model: member.name().to_string(),
                speed_mps: speed,
                modes,
                status,
            }
        })
        .collect()
}

/// The eigenvalue of `mode` of the model named `model`, if it has one.
pub fn find<'a>(all: &'a [ModelModes], model: &str, mode: &str) -> Option<&'a ModeValue> {
    all.iter()
        .find(|m| m.model == model)?
        .modes
        .iter()
        .find(|v| v.mode == mode)
}
