//! The immutable model: vehicle parameters plus modelling options.

use std::sync::OnceLock;

use serde::{Deserialize, Serialize};
use vehicle::{Axle, TireParams, Vehicle};

pub use crate::overturning::Overturning;

use crate::coords::{N_DOF, State, THETA_F, THETA_R, X};

/// How the tire forces and moments enter the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ForceModel {
    /// Exact virtual work of the forces and moments at the contact points.
    #[default]
    Exact,
    /// The paper's eqs. (2)–(6) as printed (small steer), with its camber
    /// φf* = φ + δ sin ε.
    Paper,
}

/// How the vertical tire loads Zi are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadModel {
    /// Constant loads from the static mass distribution (the paper's assumption).
    #[default]
    Static,
    /// Static loads plus quasi-static longitudinal transfer from the
    /// longitudinal tire forces and the drag (pitch balance of the whole machine).
    QuasiStaticTransfer,
}

/// Cross-section of the tires.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TireShape {
    /// Thin discs of radius Ri (the paper's model).
    #[default]
    Thin,
    /// Tori: centre circle of radius Ri − ρi in the wheel plane, tube radius
    /// ρi (`geometry.{rear,front}_crown_radius`); see [`crate::torus`].
    Toroidal,
}

/// How the front contact is held on the road.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrontContact {
    /// No pitch freedom (the paper): the front contact point is the lowest
    /// point of the front wheel, which may sit slightly off the road.
    #[default]
    Free,
    /// A pitch angle μ(φ, δ) of the whole machine about the rear axle puts the
    /// front wheel's lowest point exactly on the road (holonomic constraint,
    /// solved by Newton; see [`crate::pitch`]).
    Exact,
}

/// How [`crate::dynamics::evaluate`] computes M, the Lagrangian terms and
/// the kinematics in `f64`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Evaluator {
    /// The generated straight-line code ([`crate::generated`]) where it
    /// covers the model (thin discs without the pitch constraint, or
    /// [`Options::toroidal`]; a vehicle whose recording has the generated
    /// structure), the AD passes elsewhere. It
    /// agrees with `Ad` to 1e-12 (test `generated`) and is the faster.
    #[default]
    Generated,
    /// Always the dual-number passes (the reference; dual scalars always
    /// take this path).
    Ad,
}

/// Modelling options; the defaults are the exact model with the paper's loads.
///
/// The toroidal model is [`Options::toroidal`]:
/// `Options { tire_shape: TireShape::Toroidal, front_contact: FrontContact::Exact, ..Options::default() }`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Options {
    /// How the tire forces and moments enter the equations of motion.
    pub forces: ForceModel,
    /// How the vertical tire loads Zi are obtained.
    pub loads: LoadModel,
    /// Tire forces on (off: a free machine for conservation checks).
    pub tires: bool,
    /// Steering damper on.
    pub damper: bool,
    /// Aerodynamic drag on.
    pub aero: bool,
    /// Gravity on.
    pub gravity: bool,
    /// Tire cross-section (thin disc or torus).
    #[serde(default)]
    pub tire_shape: TireShape,
    /// Front contact held on the road by a pitch constraint, or not.
    #[serde(default)]
    pub front_contact: FrontContact,
    /// Generated or AD evaluation (same equations; a speed choice).
    #[serde(default)]
    pub evaluation: Evaluator,
    /// qsx2 of eq. (22) as given, or the thin disc's width stand-in ρ/R
    /// ([`crate::overturning`]).
    #[serde(default)]
    pub overturning: Overturning,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            forces: ForceModel::Exact,
            loads: LoadModel::Static,
            tires: true,
            damper: true,
            aero: true,
            gravity: true,
            tire_shape: TireShape::Thin,
            front_contact: FrontContact::Free,
            evaluation: Evaluator::Generated,
            overturning: Overturning::AsGiven,
        }
    }
}

/// Option sets the model does not implement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum OptionsError {
    /// The paper's printed generalized forces (2)–(6) are thin-disc formulas.
    #[error(
        "the paper force model (eqs. 2-6) is for thin discs; use forces = exact with toroidal tires"
    )]
    PaperForcesNeedThinTires,
    /// The crown-offset stand-in is a thin disc's width; a torus has its own.
    #[error(
        "overturning = crown_offset is the thin disc's width stand-in; with toroidal tires the width would count twice (use overturning = as_given)"
    )]
    CrownOffsetNeedsThinTires,
}

impl Options {
    /// The recommended toroidal model: torus tires, the front contact held on
    /// the road by the pitch constraint, everything else default.
    pub fn toroidal() -> Self {
        Self {
            tire_shape: TireShape::Toroidal,
            front_contact: FrontContact::Exact,
            ..Self::default()
        }
    }

    /// Refuse combinations the model does not implement:
    /// `ForceModel::Paper` with `TireShape::Toroidal` (its eqs. 2–6 place the
    /// forces on a thin disc; [`Model::new`] would silently use them anyway),
    /// and `Overturning::CrownOffset` with `TireShape::Toroidal` (the width
    /// twice).
    pub fn check(&self) -> Result<(), OptionsError> {
        if self.forces == ForceModel::Paper && self.tire_shape == TireShape::Toroidal {
            return Err(OptionsError::PaperForcesNeedThinTires);
        }
        if self.overturning == Overturning::CrownOffset && self.tire_shape == TireShape::Toroidal {
            return Err(OptionsError::CrownOffsetNeedsThinTires);
        }
        Ok(())
    }
}

/// Parameters derived once from the vehicle, in the form the dynamics uses.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub(crate) vehicle: Vehicle,
    pub(crate) options: Options,
    /// The tire data the law runs with: the vehicle's, with qsx2 per
    /// [`Options::overturning`] ([`crate::overturning::tires_for`]).
    pub(crate) tires: Axle<TireParams>,
    /// Static loads Zr, Zf [N].
    pub(crate) static_loads: Axle<f64>,
    /// Front wheel centre in Σ4 relative to the steering-axis foot H = A + a X3:
    /// (d along X4, z_c along Z4) [m].
    pub(crate) front_wheel_offset: (f64, f64),
    /// Parameters of the generated evaluation, found on first use (by
    /// [`crate::dynamics`], which records the model through [`crate::codegen`]).
    pub(crate) generated: GeneratedParams,
    /// Friction scales (rear, front) the tire data are on [-]: 1 for a
    /// model built from a vehicle ([`Model::on_friction`] sets them).
    pub(crate) friction: [f64; 2],
}

/// The generated code's parameters for a model, computed once (a recording
/// of the model, [`crate::codegen::params`]); `None` inside when the
/// generated code does not cover it. A cache: models compare equal
/// whatever its state.
#[derive(Debug, Clone, Default)]
pub(crate) struct GeneratedParams {
    pub(crate) evaluation: OnceLock<Option<Box<[f64]>>>,
    pub(crate) rhs: OnceLock<Option<Box<[f64]>>>,
}

impl PartialEq for GeneratedParams {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Model {
    /// Build the model of a validated vehicle. Options are taken as given;
    /// call [`Options::check`] first to refuse unimplemented combinations.
    pub fn new(vehicle: &Vehicle, options: Options) -> Self {
        let g = &vehicle.geometry;
        let d = vehicle.fork_offset();
        let (s, c) = g.caster.sin_cos();
        // Upright, the wheel centre H + d X3 + z_c Z3 sits at height Rf.
        let z_c = ((g.a + d) * s - g.front_radius) / c;
        Self {
            vehicle: vehicle.clone(),
            options,
            tires: crate::overturning::tires_for(vehicle, options.overturning),
            static_loads: vehicle.static_loads(),
            front_wheel_offset: (d, z_c),
            generated: GeneratedParams::default(),
            friction: [vehicle::friction::DRY; 2],
        }
    }

    /// The vehicle the model was built from.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The modelling options.
    pub fn options(&self) -> &Options {
        &self.options
    }

    /// The tire data the tire law runs with: the vehicle's, except qsx2
    /// under `Overturning::CrownOffset` ([`crate::overturning`]).
    pub fn tires(&self) -> &Axle<TireParams> {
        &self.tires
    }

    /// What the options changed in the vehicle's data, one sentence each
    /// with the amounts ([`crate::overturning::replacement_warnings`]).
    pub fn data_warnings(&self) -> Vec<String> {
        crate::overturning::replacement_warnings(&self.vehicle, self.options.overturning)
    }

    /// The same vehicle (on the same friction) with other options.
    pub fn with_options(&self, options: Options) -> Self {
        let mut m = Self::new(&self.vehicle, options);
        m.friction = self.friction;
        m
    }

    /// Straight, upright running at `speed` [m/s] along X with the wheels
    /// rolling without slip.
    pub fn straight_running(&self, speed: f64) -> State {
        let mut qd = [0.0; N_DOF];
        qd[X] = speed;
        qd[THETA_R] = -speed / self.vehicle.geometry.rear_radius;
        qd[THETA_F] = -speed / self.vehicle.geometry.front_radius;
        State {
            q: [0.0; N_DOF],
            qd,
        }
    }

    /// Crown radii (ρr, ρf) the kinematics uses [m]: the vehicle's with
    /// toroidal tires, zero with thin discs.
    pub fn crown_radii(&self) -> (f64, f64) {
        match self.options.tire_shape {
            TireShape::Thin => (0.0, 0.0),
            TireShape::Toroidal => {
                let g = &self.vehicle.geometry;
                (g.rear_crown_radius, g.front_crown_radius)
            }
        }
    }

    /// Static vertical loads (rear, front) [N].
    pub fn static_loads(&self) -> Axle<f64> {
        self.static_loads.clone()
    }
}
