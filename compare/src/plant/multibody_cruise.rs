//! The multibody machine's own straight-running drive torque, found on the
//! machine itself: a fresh machine of the same vehicle and configuration,
//! upright and straight at the speed on a flat road, is held at the speed
//! by a PI loop on the total drive torque (split as the run splits it) until
//! the torque stops moving. Uses only `multibody` and `vehicle`: the
//! reference machine owes nothing to the model it checks.
//!
//! In steady straight running every tire force acts at its undeformed
//! lowest point, R below the axle, and nothing else resists the motion but
//! the drag D = ½ ρ CdA V², so the torque found is D / ((1 − ξ)/Rr + ξ/Rf)
//! (`compare/tests/multibody_cruise.rs` checks it against that, and against
//! the 7-DOF model's straight-running trim).

use multibody::{Config, Inputs, Machine, Road};
use vehicle::{Vehicle, WheelId};

use crate::plant::controls::split_drive;

/// Time constant τ of the settling loop's proportional action [s]: the
/// proportional gain is kp = m Reff / τ [N m per m/s].
pub const CRUISE_SPEED_TIME_CONSTANT_S: f64 = 0.1;
/// Integral time Ti of the settling loop [s]: ki = kp / Ti. With τ the
/// closed loop is s² + s/τ + 1/(τ Ti) = 0, ωn ≈ 7 rad/s and ζ ≈ 0.71,
/// well below the pitch and heave of the suspension and the wheel slip.
pub const CRUISE_INTEGRAL_TIME_S: f64 = 0.2;
/// Control period of the settling loop, inputs held between ticks [s].
pub const CRUISE_CONTROL_PERIOD_S: f64 = 0.01;
/// Budget: the longest settling run before giving up [s].
pub const CRUISE_BUDGET_S: f64 = 6.0;
/// Window over which the torque must hold still to count as settled [s].
pub const CRUISE_WINDOW_S: f64 = 0.5;
/// Largest spread (max − min) of the torque over [`CRUISE_WINDOW_S`] when
/// settled, as a fraction of the torque [-]. A spread, not an end-to-end
/// change: the latter also vanishes across the extremum of an overshoot.
pub const CRUISE_TORQUE_TOLERANCE: f64 = 1e-6;
/// Floor of the spread tolerance, for a torque near zero (no drag) [N m].
pub const CRUISE_TORQUE_FLOOR_NM: f64 = 1e-6;
/// Largest speed error at the end of the window when settled [m/s].
pub const CRUISE_SPEED_TOLERANCE_MPS: f64 = 1e-5;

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
    let config = Config {
        road: Road::default(),
        ..config.clone()
    };
    let mut m = Machine::new(vehicle, &config)?;
    m.set_straight_running(speed_mps);
    // Wheel forces per unit of total torque: (1 − ξ)/Rr + ξ/Rf [1/m].
    let per_nm = (1.0 - front_split) / vehicle.radius(WheelId::Rear)
        + front_split / vehicle.radius(WheelId::Front);
    let kp = vehicle.total_mass() / per_nm / CRUISE_SPEED_TIME_CONSTANT_S;
    let ki = kp / CRUISE_INTEGRAL_TIME_S;
    let dt = CRUISE_CONTROL_PERIOD_S;
    let ticks = |s: f64| (s / dt).round() as usize;
    let (budget, window) = (ticks(budget_s), ticks(CRUISE_WINDOW_S).max(1));
    let mut integral = 0.0;
    let mut history = Vec::with_capacity(budget + 1);
    let mut error = speed_mps - m.observe().speed;
    for k in 0..budget {
        integral += error * dt;
        let torque = kp * error + ki * integral;
        history.push(ki * integral);
        let (tau_rear, tau_front) = split_drive(torque, front_split);
        let inputs = Inputs {
            tau_rear,
            tau_front,
            tau_steer: 0.0,
        };
        m.advance(&inputs, dt)
            .map_err(|failure| CruiseError::Failed { speed_mps, failure })?;
        error = speed_mps - m.observe().speed;
        if k >= window {
            let change = spread(&history[k - window..]);
            let tolerance =
                (CRUISE_TORQUE_TOLERANCE * history[k].abs()).max(CRUISE_TORQUE_FLOOR_NM);
            if change < tolerance && error.abs() < CRUISE_SPEED_TOLERANCE_MPS {
                return Ok(Cruise {
                    torque_nm: history[k],
                    settled_after_s: (k + 1) as f64 * dt,
                    torque_change_nm: change,
                    speed_error_mps: error.abs(),
                });
            }
        }
    }
    let n = history.len();
    Err(CruiseError::NotSettled {
        speed_mps,
        budget_s,
        window_s: CRUISE_WINDOW_S,
        torque_change_nm: spread(&history[n.saturating_sub(window + 1)..]),
        speed_error_mps: error.abs(),
    })
}

/// max − min of `xs` (0 for none) [their unit].
fn spread(xs: &[f64]) -> f64 {
    let (lo, hi) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    (hi - lo).max(0.0)
}
