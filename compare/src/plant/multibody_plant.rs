//! The multibody model as a [`Plant`]: its common signals as they are, its
//! own beside them as extra columns, its failures as run failures.

use crate::observation::Observation;
use crate::signals::{self, Part, Signal, SignalInfo, s, w};
use vehicle::Vehicle;

use crate::plant::multibody_cruise::{CRUISE_BUDGET_S, cruise_torque_of};
use crate::plant::{Inputs, Plant, RunFailure};
use crate::scenario::distribution::Calibration;
use crate::scenario::manoeuvre::{Initial, Manoeuvre, road_of};

/// The multibody's own signals in `timeseries.csv`, after the common columns:
/// pitch, heave, suspension travel, dynamic radial loads, tire deflections,
/// contact positions (paper axes, inertial) and the road friction under each
/// tire. Names, units, meanings and accessors in one table.
pub const EXTRA_SIGNALS: [Signal<multibody::Observation>; 17] = [
    s(
        "pitch_rad",
        "rad",
        "pitch μ of the main frame, nose up",
        |o| o.pitch,
    ),
    s("pitch_rate_radps", "rad/s", "pitch rate μ̇", |o| {
        o.pitch_rate
    }),
    s(
        "height_m",
        "m",
        "height of Gr above the ground plane",
        |o| o.height,
    ),
    s(
        "fork_travel_m",
        "m",
        "fork compression from full extension",
        |o| o.fork_travel,
    ),
    s(
        "swingarm_travel_m",
        "m",
        "swingarm compression at the wheel from full extension",
        |o| o.swingarm_travel,
    ),
    w(
        Part::Rear,
        "rear_fz_radial_n",
        "N",
        "rear radial spring-damper force",
        |o| o.rear.fz_radial,
    ),
    w(
        Part::Front,
        "front_fz_radial_n",
        "N",
        "front radial spring-damper force",
        |o| o.front.fz_radial,
    ),
    w(
        Part::Rear,
        "rear_deflection_m",
        "m",
        "rear radial tire deflection",
        |o| o.rear.deflection,
    ),
    w(
        Part::Front,
        "front_deflection_m",
        "m",
        "front radial tire deflection",
        |o| o.front.deflection,
    ),
    w(
        Part::Rear,
        "rear_contact_x_m",
        "m",
        "rear contact point, inertial x",
        |o| o.common.rear.contact[0],
    ),
    w(
        Part::Rear,
        "rear_contact_y_m",
        "m",
        "rear contact point, inertial y",
        |o| o.common.rear.contact[1],
    ),
    w(
        Part::Rear,
        "rear_contact_z_m",
        "m",
        "rear contact point, inertial z (down)",
        |o| o.rear.contact_z,
    ),
    w(
        Part::Front,
        "front_contact_x_m",
        "m",
        "front contact point, inertial x",
        |o| o.common.front.contact[0],
    ),
    w(
        Part::Front,
        "front_contact_y_m",
        "m",
        "front contact point, inertial y",
        |o| o.common.front.contact[1],
    ),
    w(
        Part::Front,
        "front_contact_z_m",
        "m",
        "front contact point, inertial z (down)",
        |o| o.front.contact_z,
    ),
    w(
        Part::Rear,
        "rear_mu",
        "-",
        "road friction λμ under the rear tire",
        |o| o.common.rear.mu,
    ),
    w(
        Part::Front,
        "front_mu",
        "-",
        "road friction λμ under the front tire",
        |o| o.common.front.mu,
    ),
];

/// Why a multibody plant could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum MultibodyPlantError {
    /// The machine could not be built from the vehicle file.
    #[error("cannot build the multibody machine: {0}")]
    Build(#[from] multibody::BuildError),
    /// The manoeuvre starts in a way the multibody set-up cannot reproduce.
    #[error(
        "manoeuvre field `initial.{field}` = {value_}: the multibody model starts straight and upright only",
        value_ = vehicle::fmt_exact(*.value)
    )]
    Initial {
        /// The field of `[initial]`.
        field: &'static str,
        /// Its value [rad or rad/s].
        value: f64,
    },
}

/// A multibody machine driven by a run; it finds the drive torque a
/// cruising rider holds at the start on a fresh state of its own
/// machine's description ([`cruise_torque_of`]).
pub struct MultibodyPlant {
    machine: multibody::Machine,
    vehicle: Vehicle,
    /// Why the cruising torque could not be found, if it could not.
    cruise_warning: Option<String>,
}

impl MultibodyPlant {
    /// Build the machine for `vehicle` under `config` at the manoeuvre's
    /// running start. The cruising torque is the machine's own: its
    /// straight-running equilibrium at the initial speed
    /// ([`cruise_torque_of`]), found when a run asks for it.
    pub fn new(
        vehicle: &Vehicle,
        config: &multibody::Config,
        initial: &Initial,
    ) -> Result<Self, MultibodyPlantError> {
        for (field, value) in [
            ("roll_rad", initial.roll_rad),
            ("steer_rad", initial.steer_rad),
            ("yaw_rate_radps", initial.yaw_rate_radps),
        ] {
            if value != 0.0 {
                return Err(MultibodyPlantError::Initial { field, value });
            }
        }
        let mut machine = multibody::Machine::new(vehicle, config)?;
        machine.set_straight_running(initial.speed_mps);
        machine.check_step_cost()?;
        Ok(Self {
            machine,
            vehicle: vehicle.clone(),
            cruise_warning: None,
        })
    }

    /// [`MultibodyPlant::new`] on the road of the manoeuvre's `[road]`
    /// section (flat without one), whatever road `config` names.
    pub fn for_manoeuvre(
        vehicle: &Vehicle,
        config: &multibody::Config,
        manoeuvre: &Manoeuvre,
    ) -> Result<Self, MultibodyPlantError> {
        let config = multibody::Config {
            road: road_of(manoeuvre),
            ..config.clone()
        };
        Self::new(vehicle, &config, &manoeuvre.initial)
    }

    /// The machine, for its extra signals.
    pub fn machine(&self) -> &multibody::Machine {
        &self.machine
    }
}

impl Plant for MultibodyPlant {
    fn observe(&self) -> Observation {
        self.machine.observe().common
    }

    fn scene(&self) -> Option<interface::Scene> {
        Some(self.machine.scene())
    }

    fn shapes(&self) -> Vec<interface::BodyShape> {
        self.machine.shapes()
    }

    fn warnings(&self) -> Vec<String> {
        let mut w = self.machine.split().warnings();
        w.extend(self.cruise_warning.clone());
        w
    }

    fn front_split(&self) -> f64 {
        self.vehicle.drive.front_split
    }

    fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure> {
        self.machine.advance(inputs, dt).map_err(RunFailure::from)
    }

    fn extra_columns(&self) -> Vec<SignalInfo> {
        signals::infos(&EXTRA_SIGNALS)
    }

    fn extra_signals(&self) -> Vec<f64> {
        signals::values(&EXTRA_SIGNALS, &self.machine.observe())
    }

    fn controller_calibration(&self) -> Option<Calibration> {
        Some(Calibration::of_vehicle(&self.vehicle))
    }

    fn cruise_drive_torque(&mut self, speed_mps: f64, front_split: f64) -> Option<f64> {
        match cruise_torque_of(
            self.machine.description(),
            speed_mps,
            front_split,
            CRUISE_BUDGET_S,
        ) {
            Ok(c) => Some(c.torque_nm),
            Err(e) => {
                self.cruise_warning =
                    Some(format!("the rider starts without a cruising torque: {e}"));
                None
            }
        }
    }
}
