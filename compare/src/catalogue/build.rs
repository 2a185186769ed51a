//! The one way to build and run a catalogue model on a manoeuvre: the suite,
//! `awd simulate`, single runs and Python all come through here.

use symbolic::sim::SimConfig;
use symbolic::{Model, Options, TireShape};
use vehicle::Vehicle;

use crate::catalogue::model_id::{ModelId, toroidal_static_options};
use crate::plant::Plant;
use crate::plant::multibody_plant::{MultibodyPlant, MultibodyPlantError};
use crate::plant::symbolic_plant::owned_symbolic_plant_for;
use crate::run::{self, RunResult};
use crate::scenario::manoeuvre::{Manoeuvre, refuse_for_symbolic};

/// What a model is built with besides the vehicle and the manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setup {
    /// Options of the paper's model, from which every symbolic model's
    /// options derive ([`ModelId::engine`]).
    pub thin: Options,
    /// Integrator and capsize limit of the symbolic models.
    pub sim: SimConfig,
}

impl Default for Setup {
    /// The paper's model (constant static loads) and the default integrator.
    fn default() -> Self {
        Self {
            thin: Options::default(),
            sim: SimConfig::default(),
        }
    }
}

/// Why a model could not be built for a manoeuvre.
#[derive(Debug, thiserror::Error)]
pub enum PlantBuildError {
    /// The manoeuvre asks for what the model does not have (e.g. a road
    /// height field on a symbolic model).
    #[error("{0}")]
    Refused(String),
    /// The multibody machine could not be built.
    #[error(transparent)]
    Multibody(#[from] MultibodyPlantError),
}

/// The options symbolic model `id` runs `manoeuvre` with: `thin` with the
/// manoeuvre's `tire_shape` (toroidal: [`toroidal_static_options`]) and
/// `load_model`, then the model's own derivation; `None` for a multibody model.
pub fn symbolic_options_for(id: ModelId, thin: Options, manoeuvre: &Manoeuvre) -> Option<Options> {
    let base = match manoeuvre.tire_shape {
        Some(TireShape::Toroidal) => toroidal_static_options(thin),
        _ => thin,
    };
    id.symbolic_options(manoeuvre.symbolic_options(base))
}

/// A plant of any model, owned and sendable to another thread.
pub type BoxedPlant = Box<dyn Plant + Send>;

/// Build model `id` of `vehicle` at `manoeuvre`'s start (its initial
/// condition, on its road): **the one way a catalogue model is built**.
pub fn build_plant(
    id: ModelId,
    vehicle: &Vehicle,
    setup: &Setup,
    manoeuvre: &Manoeuvre,
) -> Result<BoxedPlant, PlantBuildError> {
    match symbolic_options_for(id, setup.thin, manoeuvre) {
        Some(options) => {
            refuse_for_symbolic(manoeuvre).map_err(PlantBuildError::Refused)?;
            let model = Model::new(vehicle, options);
            Ok(Box::new(owned_symbolic_plant_for(
                model, manoeuvre, setup.sim,
            )))
        }
        None => {
            let config = id.multibody_config().unwrap_or_default();
            Ok(Box::new(MultibodyPlant::for_manoeuvre(
                vehicle, &config, manoeuvre,
            )?))
        }
    }
}

/// [`build_plant`], handing the plant to `f`.
pub fn with_plant<R>(
    id: ModelId,
    vehicle: &Vehicle,
    setup: &Setup,
    manoeuvre: &Manoeuvre,
    f: impl FnOnce(&mut dyn Plant) -> R,
) -> Result<R, PlantBuildError> {
    let mut plant = build_plant(id, vehicle, setup, manoeuvre)?;
    Ok(f(&mut *plant))
}

/// Run `manoeuvre` on model `id` with the drive split of `vehicle` unless the
/// manoeuvre sets one; `progress` gets the simulated time [s].
pub fn run(
    id: ModelId,
    vehicle: &Vehicle,
    setup: &Setup,
    manoeuvre: &Manoeuvre,
    progress: &mut dyn FnMut(f64),
) -> Result<RunResult, PlantBuildError> {
    run_observed(id, vehicle, setup, manoeuvre, &mut &mut *progress)
}

/// [`run`] telling `observer` of the start and of every sample with the
/// plant's scene ([`run::Observer`]: a live view).
pub fn run_observed(
    id: ModelId,
    vehicle: &Vehicle,
    setup: &Setup,
    manoeuvre: &Manoeuvre,
    observer: &mut dyn run::Observer,
) -> Result<RunResult, PlantBuildError> {
    with_plant(id, vehicle, setup, manoeuvre, |plant| {
        run::run_observed(plant, manoeuvre, observer)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixture(rel: &str) -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../fixtures")
            .join(rel)
    }

    /// Reference: issue 18's promise that adding a model is one arm. The
    /// unit-test-only `ModelId::Throwaway` is its variant, its `ALL` entry and
    /// its `spec` arm, nothing else; it is found by name, built and run by the
    /// one path every command takes, and its arm's physics is what runs (the
    /// load transfer moves its roll off the paper model's). Bug caught: a
    /// list of models written outside the catalogue, or a build path that
    /// ignores a model's own set-up.
    #[test]
    fn a_throwaway_model_needs_nothing_but_its_arm() {
        let v = Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
        let m = Manoeuvre::from_file(fixture("manoeuvres/lean_right_3s.toml")).unwrap();
        let id = ModelId::from_name("throwaway").unwrap();
        assert_eq!(id, ModelId::Throwaway);
        assert!(ModelId::names().contains(&"throwaway"));
        let mine = run(id, &v, &Setup::default(), &m, &mut |_| {}).unwrap();
        let paper = run(ModelId::Symbolic, &v, &Setup::default(), &m, &mut |_| {}).unwrap();
        assert!(mine.is_ok() && paper.is_ok(), "{:?}", mine.failure);
        assert_eq!(mine.samples.len(), paper.samples.len());
        let last = |r: &RunResult| r.samples.last().unwrap().observation.roll;
        assert!(
            (last(&mine) - last(&paper)).abs() > 1e-6,
            "the throwaway's own options did not reach the run"
        );
    }
}
