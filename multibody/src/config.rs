//! How a run is set up: step, which physics are on, which tire law, the road.

use serde::{Deserialize, Serialize};

use crate::road::Road;

/// Default integration step [s].
pub const DEFAULT_STEP_S: f64 = 1e-3;
/// Default number of rapier solver substeps per step [-]. Each substep
/// re-evaluates the multibody dynamics, but the tire, suspension and damper
/// forces are held over the whole step: with more than one substep those
/// forces are no longer symplectic (measured: 100× the energy error of the
/// same internal step taken as `dt_s`). Shorten `dt_s` instead.
pub const DEFAULT_SUBSTEPS: usize = 1;
/// Default |roll| beyond which the machine has capsized [rad] (as symbolic).
pub const DEFAULT_CAPSIZE_ROLL_RAD: f64 = 1.2;
/// Default time a wheel may stay off the road before the run stops [s].
pub const DEFAULT_AIRBORNE_LIMIT_S: f64 = 0.05;
/// Equivalence configuration: radial tire stiffness over the vehicle file's [-].
pub const EQUIVALENT_RADIAL_STIFFNESS_SCALE: f64 = 20.0;
/// Equivalence configuration: radial damping as a fraction of the critical
/// damping of the static load's mass on the stiffened tire [-].
pub const EQUIVALENT_RADIAL_DAMPING_RATIO: f64 = 0.5;

/// Suspension joints free (springs, dampers, travel limits) or locked at
/// their static sag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Suspension {
    /// Springs, dampers and travel limits act.
    #[default]
    Free,
    /// Pivot and fork are fixed joints at the static sag.
    Locked,
}

/// Which tire law turns slips into forces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TireLaw {
    /// The paper's law, `vehicle::tire::paper` (eqs. 18–25).
    Paper,
    /// The PAC-MC-style Magic Formula with combined-slip weighting,
    /// `vehicle::pacmc::pacmc` (the Adams approach).
    #[default]
    PacMc,
}

/// Which vertical load the tire law is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TireLoads {
    /// The radial spring-damper force at the contact (load transfer included).
    #[default]
    Dynamic,
    /// The constant static loads `vehicle.static_loads()`, as the symbolic
    /// model assumes; the radial spring still carries the machine.
    Static,
}

/// Where the tire's road reaction (X, Y, Z) is applied to the wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ForcePoint {
    /// The undeformed tire's lowest point P, δ below the road: the wheel's
    /// moment arms are the rigid-wheel ones of the symbolic model (its wheel
    /// centre R above the road), the radial spring only carrying the load.
    #[default]
    UndeformedBottom,
    /// The contact on the road, P + δ n (Pacejka's contact point C): the
    /// compliant tire's arms; against `UndeformedBottom` the traction's pitch
    /// moment about the mass centre is smaller by X δ (≈ 9 N m at 740 N).
    Road,
}

/// Run configuration. Plain data: serialise it beside results.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    /// Integration step, at most this long [s].
    pub dt_s: f64,
    /// rapier solver substeps per step [-].
    pub substeps: usize,
    /// Suspension free or locked.
    pub suspension: Suspension,
    /// First-order tire relaxation (lengths from the vehicle file).
    pub relaxation: bool,
    /// Tire law of this run.
    pub tire_law: TireLaw,
    /// Tire forces on (off: a free machine, for conservation checks).
    pub tires_enabled: bool,
    /// Gravity on.
    pub gravity: bool,
    /// Aerodynamic drag on.
    pub aero: bool,
    /// Steering damper, suspension dampers and radial tire damping on.
    pub dampers: bool,
    /// The road surface and its friction.
    pub road: Road,
    /// The equivalence configuration with the symbolic model. When true it
    /// forces: suspension locked, radial stiffness × [`EQUIVALENT_RADIAL_STIFFNESS_SCALE`]
    /// with [`EQUIVALENT_RADIAL_DAMPING_RATIO`] of critical damping,
    /// relaxation off, the paper's tire law. `tire_loads` and
    /// `drag_at_ground` stay as set ([`Config::equivalent`] sets both).
    pub equivalent: bool,
    /// Thin tires: crown radius 0 in the contact geometry (the paper's
    /// knife-edge disc) instead of the vehicle file's toroidal crown radii.
    /// [`Config::equivalent`] sets it; [`Config::equivalent_torus`] does not.
    #[serde(default)]
    pub thin_tires: bool,
    /// Which vertical load the tire law is given.
    pub tire_loads: TireLoads,
    /// Apply the drag at the ground point below the centre of pressure (on
    /// the main frame): same force and yaw moment, no pitch moment, so no
    /// load transfer (the symbolic model's constant loads ignore it).
    pub drag_at_ground: bool,
    /// |roll| beyond which a run with tires stops as capsized [rad].
    pub capsize_roll_rad: f64,
    /// Time a wheel may stay off the road before a run stops [s].
    pub airborne_limit_s: f64,
    /// Where the tire forces act on the wheel.
    #[serde(default)]
    pub force_point: ForcePoint,
    /// Sub-step a step whose tires are too stiff for it (the stable-step
    /// rule of `multibody::chatter`); off only to show the chatter it prevents.
    #[serde(default = "stiffness_substeps_default")]
    pub stiffness_substeps: bool,
    /// Tire overturning moment Mx [N m] of the tire law applied to the
    /// wheels (and reported); off, Mx is zero and only the forces and the
    /// aligning moment act. Exists so a check can switch Mx off and measure
    /// its share of a steady turn's roll balance (`tests/tire_moments.rs`).
    #[serde(default = "overturning_moment_default")]
    pub overturning_moment: bool,
    /// Work budget: most engine steps per `dt_s` step, both for the running
    /// start (refused past it) and on average over a run (`over_budget`
    /// past it) [-] (`multibody::work`).
    #[serde(default = "max_substeps_per_step_default")]
    pub max_substeps_per_step: f64,
    /// Step the tires' slip damper implicitly (steady slips only, so
    /// relaxation off): each step's Fx, Fy are the law's at the step's end
    /// slip velocities to first order (`machine/implicit.rs`), stable at any
    /// slip stiffness, so no stiffness substeps are taken. It costs a trial
    /// step per step; off, the explicit step is sub-stepped to stability.
    #[serde(default)]
    pub implicit_slip: bool,
    /// With the suspension locked, build the swingarm into the main frame
    /// and the fork sliders into the steering head, one rapier body each with
    /// the combined inertia (`bodies::split_welded`: 5 links, not 7; 0.80×
    /// the equivalent machine's instructions per step). Off by default: in
    /// rapier 0.36 the linearization of a spinning child's Coriolis term
    /// grows with the axle's offset from its parent's mass centre, which the
    /// weld moves away, so at one step the welded machine is less exact
    /// (3.3× the momentum error, 1.6× the benchmark weave's step error;
    /// docs/multibody-performance.md).
    #[serde(default)]
    pub weld_locked_parts: bool,
}

/// Default work budget: most engine steps per `dt_s` step [-] (a run
/// costs at most 64 times its nominal work; the stable-step rule alone may
/// split a step into `chatter::MAX_STIFFNESS_SUBSTEPS`; `multibody::work`).
pub const DEFAULT_MAX_SUBSTEPS_PER_STEP: f64 = 64.0;

/// Serde default of [`Config::max_substeps_per_step`].
fn max_substeps_per_step_default() -> f64 {
    DEFAULT_MAX_SUBSTEPS_PER_STEP
}

/// Serde default of [`Config::overturning_moment`]: on.
fn overturning_moment_default() -> bool {
    true
}

/// Serde default of [`Config::stiffness_substeps`]: on.
fn stiffness_substeps_default() -> bool {
    true
}

impl Default for Config {
    fn default() -> Self {
        Self {
            dt_s: DEFAULT_STEP_S,
            substeps: DEFAULT_SUBSTEPS,
            suspension: Suspension::Free,
            relaxation: true,
            tire_law: TireLaw::PacMc,
            tires_enabled: true,
            gravity: true,
            aero: true,
            dampers: true,
            road: Road::default(),
            equivalent: false,
            thin_tires: false,
            tire_loads: TireLoads::Dynamic,
            drag_at_ground: false,
            capsize_roll_rad: DEFAULT_CAPSIZE_ROLL_RAD,
            airborne_limit_s: DEFAULT_AIRBORNE_LIMIT_S,
            force_point: ForcePoint::UndeformedBottom,
            stiffness_substeps: true,
            overturning_moment: true,
            max_substeps_per_step: DEFAULT_MAX_SUBSTEPS_PER_STEP,
            implicit_slip: false,
            weld_locked_parts: false,
        }
    }
}

impl Config {
    /// The equivalence configuration: what the symbolic 7-DOF model assumes
    /// (see the `equivalent` field), thin tires, with constant static loads
    /// in the tire law and the drag applied at the ground.
    pub fn equivalent() -> Self {
        Self {
            thin_tires: true,
            drag_at_ground: true,
            ..Self::equivalent_torus()
        }
    }

    /// [`Config::equivalent`] with the vehicle file's toroidal crown radii
    /// kept in the contact geometry: the machine the toroidal-tire symbolic
    /// model with the exact front contact is compared with (suspension
    /// locked, the paper's law, stiff radial tires, constant loads in the
    /// tire law, no relaxation). The drag acts at its centre of pressure: the
    /// symbolic model's exact front contact carries the drag's pitch moment
    /// as a shift of the road's reactions (≈ 54 N off the front at 15 m/s),
    /// which moves the steering torque a lean needs; the thin model, with
    /// no pitch constraint, does not, hence `drag_at_ground` in
    /// [`Config::equivalent`].
    pub fn equivalent_torus() -> Self {
        Self {
            equivalent: true,
            suspension: Suspension::Locked,
            relaxation: false,
            tire_law: TireLaw::Paper,
            tire_loads: TireLoads::Static,
            drag_at_ground: false,
            ..Self::default()
        }
    }

    /// A free machine: tires, gravity, drag and dampers off.
    pub fn free_flight() -> Self {
        Self {
            tires_enabled: false,
            gravity: false,
            aero: false,
            dampers: false,
            ..Self::default()
        }
    }
}
