//! The symbolic model as a [`Plant`]: the paper's Lagrangian model
//! integrated by `symbolic::sim`, started from a manoeuvre's running start,
//! on the friction of the manoeuvre's road ([`symbolic_plant_for`]).

use crate::plant::Inputs;
use symbolic::coords::{DELTA, PHI, PSI};
use symbolic::sim::{SimConfig, Simulator};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, State};

use crate::observation::Observation;
use crate::plant::{Plant, RunFailure};
use crate::scenario::distribution::Calibration;
use crate::scenario::manoeuvre::{Initial, Manoeuvre, friction_of};
use crate::signals::{self, Part, Signal, SignalInfo, w};

/// The symbolic plant's own signals in `timeseries.csv` on a road with
/// friction patches (named as the multibody's): contact positions (paper
/// axes, inertial) and the road friction under each tire.
pub const ROAD_SIGNALS: [Signal; 6] = [
    w(
        Part::Rear,
        "rear_contact_x_m",
        "m",
        "rear contact point, inertial x",
        |o| o.rear.contact[0],
    ),
    w(
        Part::Rear,
        "rear_contact_y_m",
        "m",
        "rear contact point, inertial y",
        |o| o.rear.contact[1],
    ),
    w(
        Part::Front,
        "front_contact_x_m",
        "m",
        "front contact point, inertial x",
        |o| o.front.contact[0],
    ),
    w(
        Part::Front,
        "front_contact_y_m",
        "m",
        "front contact point, inertial y",
        |o| o.front.contact[1],
    ),
    w(
        Part::Rear,
        "rear_mu",
        "-",
        "road friction λμ under the rear tire",
        |o| o.rear.mu,
    ),
    w(
        Part::Front,
        "front_mu",
        "-",
        "road friction λμ under the front tire",
        |o| o.front.mu,
    ),
];

impl Plant for Simulator<'_> {
    fn observe(&self) -> Observation {
        Simulator::observe(self)
    }

    fn check_start(&self) -> Result<(), RunFailure> {
        Simulator::check_start(self).map_err(RunFailure::from)
    }

    fn front_split(&self) -> f64 {
        self.model().vehicle().drive.front_split
    }

    fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure> {
        Simulator::advance(self, inputs, dt).map_err(RunFailure::from)
    }

    fn scene(&self) -> Option<interface::Scene> {
        Some(Simulator::scene(self))
    }

    fn shapes(&self) -> Vec<interface::BodyShape> {
        symbolic::scene::shapes(self.model())
    }

    fn symbolic_state(&self) -> Option<State> {
        Some(*self.state())
    }

    fn controller_calibration(&self) -> Option<Calibration> {
        Some(Calibration::of_vehicle(self.model().vehicle()))
    }

    fn extra_columns(&self) -> Vec<SignalInfo> {
        if self.on_friction_map() {
            signals::infos(&ROAD_SIGNALS)
        } else {
            Vec::new()
        }
    }

    fn extra_signals(&self) -> Vec<f64> {
        if !self.on_friction_map() {
            return Vec::new();
        }
        signals::values(&ROAD_SIGNALS, &Simulator::observe(self))
    }

    fn warnings(&self) -> Vec<String> {
        self.model().data_warnings()
    }

    fn cruise_drive_torque(&mut self, speed_mps: f64, front_split: f64) -> Option<f64> {
        let target = TrimTarget {
            speed: speed_mps,
            yaw_rate: 0.0,
            front_split,
        };
        // The straight running on the road under the contacts now.
        solve(self.model_on_road(), &target)
            .ok()
            .map(|t| t.inputs.tau_rear + t.inputs.tau_front)
    }
}

/// The symbolic state of a manoeuvre's running start: straight running at
/// the initial speed, with the initial roll, steer and yaw rate set.
pub fn initial_state(model: &Model, initial: &Initial) -> State {
    let mut s = model.straight_running(initial.speed_mps);
    s.q[PHI] = initial.roll_rad;
    s.q[DELTA] = initial.steer_rad;
    s.qd[PSI] = initial.yaw_rate_radps;
    s
}

/// A symbolic simulator at a manoeuvre's running start, time zero. The
/// model's generated code is prepared here (its parameters recorded, once
/// per model), so a run's wall time and real-time factor are the
/// simulation's alone, as a model compile is not part of a run.
pub fn symbolic_plant<'m>(model: &'m Model, initial: &Initial, config: SimConfig) -> Simulator<'m> {
    model.uses_generated_evaluation();
    Simulator::new(model, initial_state(model, initial), config)
}

/// [`symbolic_plant`] at the manoeuvre's running start on the friction of
/// its `[road]` (the dry road without one). A height field is not the
/// symbolic model's: refuse it first
/// ([`crate::scenario::manoeuvre::refuse_for_symbolic`]).
pub fn symbolic_plant_for<'m>(
    model: &'m Model,
    manoeuvre: &Manoeuvre,
    config: SimConfig,
) -> Simulator<'m> {
    symbolic_plant(model, &manoeuvre.initial, config).on_road(friction_of(manoeuvre))
}

/// [`symbolic_plant_for`] owning its model: a plant that can be kept and
/// stepped on its own (the catalogue's [`crate::catalogue::build_plant`]).
pub fn owned_symbolic_plant_for(
    model: Model,
    manoeuvre: &Manoeuvre,
    config: SimConfig,
) -> Simulator<'static> {
    model.uses_generated_evaluation();
    let state = initial_state(&model, &manoeuvre.initial);
    Simulator::owning(model, state, config).on_road(friction_of(manoeuvre))
}
