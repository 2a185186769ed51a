//! The inputs of one control tick: open-loop profiles plus the rider, with
//! the total drive torque split between the wheels.

use crate::observation::Observation;
use crate::plant::Inputs;

use crate::scenario::manoeuvre::{Manoeuvre, OpenLoop};
use crate::scenario::profile::Profile;
use crate::scenario::rider::Rider;

/// Rear and front shares of a total drive torque `total` [N m] under the
/// front split `xi` [-]: ((1 − ξ) τ, ξ τ) [N m].
pub fn split_drive(total: f64, xi: f64) -> (f64, f64) {
    ((1.0 - xi) * total, xi * total)
}

/// Turns time and observations into inputs for one manoeuvre.
#[derive(Debug, Clone, PartialEq)]
pub struct Controls {
    open_loop: OpenLoop,
    rider: Rider,
    front_split: f64,
    dt: f64,
}

impl Controls {
    /// Controls of `manoeuvre`, with `vehicle_split` [-] used unless the
    /// manoeuvre overrides the drive split.
    pub fn new(manoeuvre: &Manoeuvre, vehicle_split: f64) -> Self {
        Self {
            open_loop: manoeuvre.inputs.clone(),
            rider: Rider::new(&manoeuvre.rider),
            front_split: manoeuvre.front_split_or(vehicle_split),
            dt: manoeuvre.control_period_s(),
        }
    }

    /// Start the rider cruising: its speed loop alone holds `cruise_nm`
    /// [N m] of total drive torque at t = 0, less any open-loop drive torque.
    pub fn start_cruising(&mut self, cruise_nm: f64) {
        let open = self
            .open_loop
            .tau_drive
            .as_ref()
            .map_or(0.0, |p| p.value(0.0));
        self.rider.preload_drive(cruise_nm - open);
    }

    /// The drive split in force, ξ [-].
    pub fn front_split(&self) -> f64 {
        self.front_split
    }

    /// The rider and its loop states.
    pub fn rider(&self) -> &Rider {
        &self.rider
    }

    /// The inputs to hold from time `t` [s] for one control period, given
    /// the machine as observed at `t`. Advances the rider's integrals.
    pub fn inputs(&mut self, t: f64, obs: &Observation) -> Inputs {
        let at = |p: &Option<Profile>| p.as_ref().map_or(0.0, |p| p.value(t));
        let cmd = self.rider.command(t, obs, self.dt);
        let drive = at(&self.open_loop.tau_drive) + cmd.drive_torque_nm;
        let (rear, front) = split_drive(drive, self.front_split);
        Inputs {
            tau_rear: at(&self.open_loop.tau_rear) + rear,
            tau_front: at(&self.open_loop.tau_front) + front,
            tau_steer: at(&self.open_loop.tau_steer) + cmd.steer_torque_nm,
        }
    }
}
