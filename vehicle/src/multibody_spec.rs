//! The `[multibody]` section of a vehicle file: what the multibody model needs
//! beyond the two rigid frames of the symbolic one.
//!
//! The frames' totals stay those of [`crate::Vehicle`]: this section only says
//! how they split into bodies (rider, swingarm, fork sliders; the wheels'
//! masses and inertias are in `[wheels]`; the main frame and the steering head
//! take the remainders), and adds the suspensions and the tire extras
//! (radial stiffness and damping, relaxation lengths, PAC-MC combined-slip
//! coefficients). Positions are in the paper's axes at the static upright
//! configuration (x forward, z down; heights are given positive upwards where
//! a name says so). SI units.

use serde::{Deserialize, Serialize};

use crate::axle::Axle;
use crate::inertia::Inertia;
use crate::pacmc::CombinedSlip;

/// The multibody split, suspensions and tire extras.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultibodySpec {
    /// The rider's share of the rear frame (`[multibody.rider]`).
    pub rider: Rider,
    /// The rear swingarm and its shock (`[multibody.swingarm]`).
    pub swingarm: Swingarm,
    /// The fork sliders and the fork's spring and damper (`[multibody.fork]`).
    pub fork: Fork,
    /// Tire properties beyond the paper's (`[multibody.tires.rear]`,
    /// `[multibody.tires.front]`).
    pub tires: Axle<TireExtras>,
}

/// The rider, rigidly attached to the main frame (part of the rear frame).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rider {
    /// Mass [kg].
    pub mass: f64,
    /// Mass centre ahead of A (the ground point below Gr) [m].
    pub ahead_of_a: f64,
    /// Mass centre height above the ground [m].
    pub height: f64,
    /// Inertia about the rider's mass centre, axes parallel to Σ2 [kg m²].
    pub inertia: Inertia,
    /// Model the rider as a body of its own, welded to the main frame
    /// (false: merged into the main frame; the dynamics are the same).
    #[serde(default)]
    pub own_body: bool,
}

/// The rear swingarm: a revolute joint at the pivot, a shock acting at the wheel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Swingarm {
    /// Mass [kg].
    pub mass: f64,
    /// Pivot to rear axle distance [m].
    pub length: f64,
    /// Pivot height above the ground in the static configuration [m].
    pub pivot_height: f64,
    /// Mass centre position along the arm from the pivot, as a fraction of
    /// `length` (0 at the pivot, 1 at the axle) [-].
    pub mass_centre_fraction: f64,
    /// Inertia about the swingarm's mass centre, axes parallel to Σ2 [kg m²].
    pub inertia: Inertia,
    /// Shock stiffness expressed at the wheel: vertical force at the axle per
    /// metre of vertical wheel travel [N/m].
    pub stiffness: f64,
    /// Shock damping at the wheel [N s/m].
    pub damping: f64,
    /// Spring preload at the wheel: vertical force at full extension [N].
    pub preload: f64,
    /// Vertical wheel travel from full extension to bottoming [m].
    pub travel: f64,
}

/// The telescopic fork: a prismatic joint along the steering axis between the
/// steering head (stanchions) and the sliders (unsprung, carrying the axle).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fork {
    /// Mass of the sliders (unsprung, without the wheel) [kg].
    pub slider_mass: f64,
    /// Slider mass centre above the front axle, along the steering axis [m].
    pub slider_mass_centre_above_axle: f64,
    /// Slider inertia about its mass centre, axes Σ4 (z along the steering axis) [kg m²].
    pub slider_inertia: Inertia,
    /// Spring stiffness along the fork (both legs) [N/m].
    pub stiffness: f64,
    /// Damping along the fork (both legs) [N s/m].
    pub damping: f64,
    /// Spring preload: force along the fork at full extension [N].
    pub preload: f64,
    /// Travel along the fork from full extension to bottoming [m].
    pub travel: f64,
}

/// Tire properties the rigid-wheel symbolic model does not use.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireExtras {
    /// Radial (vertical) stiffness [N/m].
    pub radial_stiffness: f64,
    /// Radial damping [N s/m].
    pub radial_damping: f64,
    /// Longitudinal relaxation length [m].
    pub relaxation_length_longitudinal: f64,
    /// Lateral relaxation length [m].
    pub relaxation_length_lateral: f64,
    /// PAC-MC combined-slip weighting coefficients.
    pub combined: CombinedSlip,
}
