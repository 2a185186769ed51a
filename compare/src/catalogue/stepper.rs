//! A catalogue model stepped by its caller ([`StepPlant`]): any model of the
//! suite built by name from a vehicle at a running start (and road), then
//! `observe`, `advance(inputs, dt)`, `reset`, with the failure statuses of a
//! run. What a controller of one's own (Rust, Python, Gymnasium) drives.

use std::path::Path;

use vehicle::Vehicle;

use crate::catalogue::build::{BoxedPlant, PlantBuildError, Setup, build_plant};
use crate::catalogue::model_id::ModelId;
use crate::observation::Observation;
use crate::plant::{Inputs, RunFailure, Status};
use crate::run::non_finite_failure;
use crate::scenario::check::{Checker, ManoeuvreError};
use crate::scenario::manoeuvre::{Initial, Manoeuvre, OpenLoop, RiderSpec};
use crate::scenario::ranges;
use crate::scenario::road_file::RoadSection;

/// The source named in the errors of a start or a step given in code.
pub const STEP_SOURCE: &str = "<plant>";

/// Why a step was refused or failed.
#[derive(Debug, thiserror::Error)]
pub enum StepError {
    /// A torque or the interval is out of its range (the plant is unchanged).
    #[error(transparent)]
    Input(#[from] ManoeuvreError),
    /// The plant failed (its status: `capsized`, `diverged`, ...); it stays
    /// at the start of the interval, and every later step gives the same.
    #[error(transparent)]
    Failed(RunFailure),
}

/// Why a plant could not be built or reset.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    /// The start is out of range (speed, roll, ...).
    #[error(transparent)]
    Input(#[from] ManoeuvreError),
    /// The model cannot start so (e.g. a multibody model leaning).
    #[error(transparent)]
    Build(#[from] PlantBuildError),
}

/// The start of a step-by-step plant as a manoeuvre of no inputs: the one
/// form the catalogue builds a model at. Its timing is unused.
pub fn start_manoeuvre(initial: Initial, road: Option<RoadSection>) -> Manoeuvre {
    Manoeuvre {
        name: "plant".to_string(),
        description: "the start of a step-by-step plant".to_string(),
        duration_s: 1.0,
        output_rate_hz: crate::scenario::manoeuvre::DEFAULT_CONTROL_RATE_HZ,
        control_rate_hz: crate::scenario::manoeuvre::DEFAULT_CONTROL_RATE_HZ,
        initial,
        front_split: None,
        inputs: OpenLoop::default(),
        rider: RiderSpec::default(),
        tire_shape: None,
        load_model: None,
        road,
        expected: None,
    }
}

/// A model of the catalogue, stepped by its caller.
pub struct StepPlant {
    id: ModelId,
    vehicle: Vehicle,
    setup: Setup,
    start: Manoeuvre,
    plant: BoxedPlant,
    /// The start was checked (before the first advance, as a run does).
    checked: bool,
    failure: Option<RunFailure>,
}

impl StepPlant {
    /// Model `id` of `vehicle` at `start`'s initial condition, on its road,
    /// with its tire shape and load model (a manoeuvre file's, or
    /// [`start_manoeuvre`]); the start is validated first.
    pub fn new(
        id: ModelId,
        vehicle: &Vehicle,
        setup: Setup,
        start: Manoeuvre,
    ) -> Result<Self, StartError> {
        start.validate(Path::new(STEP_SOURCE))?;
        let plant = build_plant(id, vehicle, &setup, &start)?;
        Ok(Self {
            id,
            vehicle: vehicle.clone(),
            setup,
            start,
            plant,
            checked: false,
            failure: None,
        })
    }

    /// Model `id` of `vehicle` running straight and upright at `speed_mps`
    /// [m/s] on the flat, dry road, with the suite's set-up.
    pub fn at_speed(id: ModelId, vehicle: &Vehicle, speed_mps: f64) -> Result<Self, StartError> {
        let initial = Initial {
            speed_mps,
            roll_rad: 0.0,
            steer_rad: 0.0,
            yaw_rate_radps: 0.0,
        };
        Self::new(
            id,
            vehicle,
            Setup::default(),
            start_manoeuvre(initial, None),
        )
    }

    /// The start the plant was built (or last reset) at.
    pub fn start(&self) -> &Manoeuvre {
        &self.start
    }

    /// The model.
    pub fn model(&self) -> ModelId {
        self.id
    }

    /// The signals now, under the inputs of the last interval.
    pub fn observe(&self) -> Observation {
        self.plant.observe()
    }

    /// Time since the start [s].
    pub fn time_s(&self) -> f64 {
        self.plant.observe().t
    }

    /// [`Status::Ok`], or the status of the failure that stopped the plant.
    pub fn status(&self) -> Status {
        self.failure.as_ref().map_or(Status::Ok, |f| f.status)
    }

    /// The failure that stopped the plant, if one did.
    pub fn failure(&self) -> Option<&RunFailure> {
        self.failure.as_ref()
    }

    /// The symbolic model's state (q, q̇), for the symbolic models; `None`
    /// for the multibody machine, whose state is its bodies'.
    pub fn state(&self) -> Option<symbolic::State> {
        self.plant.symbolic_state()
    }

    /// The plant's own signals beyond the observation: names (with units)
    /// and values now.
    pub fn extras(&self) -> (Vec<crate::signals::SignalInfo>, Vec<f64>) {
        (self.plant.extra_columns(), self.plant.extra_signals())
    }

    /// Adjustments the model made to the user's data when built.
    pub fn warnings(&self) -> Vec<String> {
        self.plant.warnings()
    }

    /// Integrate over `dt` [s] with `inputs` held, exactly as a run's
    /// control tick does (the start checked before the first interval, a
    /// non-finite observation a `diverged` failure). A refused input leaves
    /// the plant as it was; after a failure every step gives it again.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), StepError> {
        check_step(inputs, dt)?;
        if let Some(f) = &self.failure {
            return Err(StepError::Failed(f.clone()));
        }
        let result = self.try_advance(inputs, dt);
        if let Err(f) = &result {
            self.failure = Some(f.clone());
        }
        result.map_err(StepError::Failed)
    }

    fn try_advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure> {
        if !self.checked {
            let obs = self.plant.observe();
            if !obs.is_finite() {
                return Err(non_finite_failure(&*self.plant, obs.t));
            }
            self.plant.check_start()?;
            self.checked = true;
        }
        self.plant.advance(inputs, dt)?;
        let obs = self.plant.observe();
        if obs.is_finite() {
            Ok(())
        } else {
            Err(non_finite_failure(&*self.plant, obs.t))
        }
    }

    /// Back to the start the plant was built at (rebuilt the same way, so a
    /// second episode repeats the first bit for bit).
    pub fn reset(&mut self) -> Result<(), StartError> {
        self.plant = build_plant(self.id, &self.vehicle, &self.setup, &self.start)?;
        self.checked = false;
        self.failure = None;
        Ok(())
    }

    /// Back to time zero at another initial condition, on the same road.
    pub fn reset_to(&mut self, initial: Initial) -> Result<(), StartError> {
        let start = Manoeuvre {
            initial,
            ..self.start.clone()
        };
        start.validate(Path::new(STEP_SOURCE))?;
        self.plant = build_plant(self.id, &self.vehicle, &self.setup, &start)?;
        self.start = start;
        self.checked = false;
        self.failure = None;
        Ok(())
    }
}

/// The three torques within the documented range, the interval a control
/// period of the documented rates.
fn check_step(inputs: &Inputs, dt: f64) -> Result<(), ManoeuvreError> {
    let k = Checker::new(Path::new(STEP_SOURCE), "");
    k.within("tau_rear", inputs.tau_rear, &ranges::TORQUE_NM)?;
    k.within("tau_front", inputs.tau_front, &ranges::TORQUE_NM)?;
    k.within("tau_steer", inputs.tau_steer, &ranges::TORQUE_NM)?;
    k.positive("dt", dt)?;
    k.within("1/dt", 1.0 / dt, &ranges::CONTROL_RATE_HZ)
}
