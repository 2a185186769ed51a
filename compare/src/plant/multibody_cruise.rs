//! The multibody machine's own straight-running drive torque, found on the
//! machine itself: a fresh machine of the same vehicle and configuration,
//! upright and straight at the speed on a flat road (a fresh state of the
//! run's own machine description), is held at the speed by the machine's
//! settling loop (`multibody::settle`, its cruise gains: a PI loop on the
//! total drive torque, split as the run splits it) until the torque stops
//! moving. Uses only `multibody` and `vehicle`: the reference machine owes
//! nothing to the model it checks.
//!
//! In steady straight running every tire force acts at its undeformed
//! lowest point, R below the axle, and nothing else resists the motion but
//! the drag D = ½ ρ CdA V², so the torque found is D / ((1 − ξ)/Rr + ξ/Rf)
//! (`compare/tests/multibody_cruise.rs` checks it against that, and against
//! the 7-DOF model's straight-running trim).

use std::sync::Arc;

use multibody::settle::SpeedLoop;
use multibody::{Config, Description, Machine, Road};
use vehicle::Vehicle;

/// The settling loop's gains and tolerances, named once in `multibody`.
pub use multibody::settle::{
    CRUISE_BUDGET_S, CRUISE_CONTROL_PERIOD_S, CRUISE_INTEGRAL_TIME_S, CRUISE_SPEED_TIME_CONSTANT_S,
    CRUISE_SPEED_TOLERANCE_MPS, CRUISE_TORQUE_FLOOR_NM, CRUISE_TORQUE_TOLERANCE, CRUISE_WINDOW_S,
};

/// Why the machine's straight-running drive torque could not be found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CruiseError {
    /// The settling machine could not be built.
    #[error("cannot build the settling machine: {0}")]
    Build(#[from] multibody::BuildError),
    /// The machine failed while settling.
    #[error("the machine failed while settling in straight running at {speed_mps} m/s: {failure}")]
    Failed {
        /// The speed asked for [m/s].
        speed_mps: f64,
        /// The machine's failure.
        failure: multibody::Failure,
    },
    /// The torque was still moving when the budget ran out.
    #[error(
        "no straight-running drive torque at {speed_mps} m/s within {budget_s} s: the torque last spread over {torque_change_nm} N m in {window_s} s, the speed error is {speed_error_mps} m/s"
    )]
    NotSettled {
        /// The speed asked for [m/s].
        speed_mps: f64,
        /// The budget [s].
        budget_s: f64,
        /// The window [s].
        window_s: f64,
        /// The torque's spread over the last window [N m].
        torque_change_nm: f64,
        /// |V − speed| at the end [m/s].
        speed_error_mps: f64,
    },
}

/// The torque found and how it was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cruise {
    /// Total drive torque that holds the speed: the loop's integral action
    /// at the end, its proportional part having vanished with the speed
    /// error [N m].
    pub torque_nm: f64,
    /// Simulated time the loop needed [s].
    pub settled_after_s: f64,
    /// The torque's spread (max − min) over the last window [N m].
    pub torque_change_nm: f64,
    /// |V − speed| at the end [m/s].
    pub speed_error_mps: f64,
}

/// The total drive torque [N m] that holds the machine of `vehicle` under
/// `config` (its road replaced by a flat one) in straight running at
/// `speed_mps` [m/s] with the drive split `front_split` [-], settled within
/// [`CRUISE_BUDGET_S`].
pub fn cruise_torque(
    vehicle: &Vehicle,
    config: &Config,
    speed_mps: f64,
    front_split: f64,
) -> Result<Cruise, CruiseError> {
    cruise_torque_within(vehicle, config, speed_mps, front_split, CRUISE_BUDGET_S)
}

/// [`cruise_torque`] with a budget of `budget_s` [s] of simulated time.
pub fn cruise_torque_within(
    vehicle: &Vehicle,
    config: &Config,
    speed_mps: f64,
    front_split: f64,
    budget_s: f64,
) -> Result<Cruise, CruiseError> {
    let desc = Arc::new(Description::new(vehicle, config)?);
    cruise_torque_of(&desc, speed_mps, front_split, budget_s)
}

/// [`cruise_torque_within`] on a fresh state of the machine described by
/// `desc` (shared when its road is already flat, else a copy on a flat road).
pub fn cruise_torque_of(
    desc: &Arc<Description>,
    speed_mps: f64,
    front_split: f64,
    budget_s: f64,
) -> Result<Cruise, CruiseError> {
    let flat = Road::default();
    let desc = if desc.config().road == flat {
        Arc::clone(desc)
    } else {
        Arc::new(desc.on_road(&flat)?)
    };
    let mut m = Machine::from_description(desc);
    m.set_straight_running(speed_mps);
    let speed_loop = SpeedLoop::cruise(&m, front_split);
    let run = speed_loop
        .run(&mut m, speed_mps, SpeedLoop::cruise_until(budget_s))
        .map_err(|failure| CruiseError::Failed { speed_mps, failure })?;
    if run.settled {
        Ok(Cruise {
            torque_nm: run.integral_nm,
            settled_after_s: run.elapsed_s,
            torque_change_nm: run.torque_spread_nm,
            speed_error_mps: run.speed_error_mps,
        })
    } else {
        Err(CruiseError::NotSettled {
            speed_mps,
            budget_s,
            window_s: CRUISE_WINDOW_S,
            torque_change_nm: run.torque_spread_nm,
            speed_error_mps: run.speed_error_mps,
        })
    }
}
