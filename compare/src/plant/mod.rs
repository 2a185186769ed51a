//! The plants: the interface both models present to a run ([`Plant`]),
//! the signals they report, and the adapters of the symbolic model
//! ([`symbolic_plant`]) and the multibody machine ([`multibody_plant`]),
//! the multibody machine's own cruising torque ([`multibody_cruise`]),
//! the inputs of one control tick ([`controls`]) and the [`controller::Controller`]
//! trait those and a user's own controller implement.
//! May use `scenario` (the running start), `signals` (the plants' own
//! signal tables), `symbolic`, `multibody`.

pub mod controller;
pub mod controls;
pub mod multibody_cruise;
pub mod multibody_plant;
pub mod symbolic_plant;

pub use crate::observation::{Observation, WheelSignals};
use crate::scenario::distribution::Calibration;
use crate::signals::SignalInfo;
use interface::{BodyShape, Scene};
use symbolic::State;

/// The three torques a run holds over one control tick, and why a plant
/// could not advance: the plant-neutral types every model shares.
pub use interface::{Inputs, RunFailure, Status};

/// A model that a run can drive: observe the present, advance with inputs
/// held constant. Both the symbolic and the multibody model implement it.
pub trait Plant {
    /// Signals of the current instant, under the inputs of the last
    /// [`advance`](Plant::advance) (zero inputs before the first).
    fn observe(&self) -> Observation;

    /// Whether the plant can go on from its present state: an initial
    /// condition it cannot run from (past the capsize limit, or one whose
    /// equations have no finite value) fails here with its reason, before
    /// the first advance; the run also asks it why when an observation is
    /// not finite. Ok by default.
    fn check_start(&self) -> Result<(), RunFailure> {
        Ok(())
    }

    /// The drive split ξ of the vehicle the plant was built from [-]: a
    /// run's split unless its manoeuvre sets one (resolved once, in
    /// [`crate::run::run`]).
    fn front_split(&self) -> f64;

    /// Integrate over `dt` [s] with `inputs` held. On failure the plant
    /// stays at the start of the interval.
    fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure>;

    /// The symbolic model's state, for plants that have one (balances are
    /// evaluated on it); `None` otherwise.
    fn symbolic_state(&self) -> Option<State> {
        None
    }

    /// The plant's own signals beyond the common observation: name (with
    /// its unit as a suffix, e.g. `fork_travel_m`), unit and meaning.
    fn extra_columns(&self) -> Vec<SignalInfo> {
        Vec::new()
    }

    /// Values of [`extra_columns`](Plant::extra_columns) now, in that order.
    fn extra_signals(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Where the plant's parts are now, for a 3D view (`None`: it cannot say).
    fn scene(&self) -> Option<Scene> {
        None
    }

    /// What the parts look like (empty: no shapes to show).
    fn shapes(&self) -> Vec<BodyShape> {
        Vec::new()
    }

    /// Adjustments the plant made to the user's data when it was built, one
    /// sentence each with the amounts (never silent); empty by default.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }

    /// Total drive torque that holds straight running at `speed_mps` [m/s]
    /// with the drive split `front_split` [-], if the plant can find it
    /// [N m] (a plant that cannot says why in its [`warnings`](Plant::warnings)).
    fn cruise_drive_torque(&mut self, speed_mps: f64, front_split: f64) -> Option<f64> {
        let _ = (speed_mps, front_split);
        None
    }

    /// The vehicle data a rider's drive controller is calibrated with (the
    /// nominal static loads and mass-centre height of the vehicle file),
    /// for plants built from one; `None` by default.
    fn controller_calibration(&self) -> Option<Calibration> {
        None
    }
}
