//! The vehicle file format: one typed, validated parameter set.
//!
//! Field names follow the paper's notation (Sharp-style geometry, Fig. 1;
//! tire coefficients of eqs. 18–25). The default machine lives in
//! `fixtures/vehicles/paper_awd.toml`; its values are representative, not the
//! paper's (its Tables 4–5 are missing from the seed).

use crate::scalar::Scalar;
use serde::{Deserialize, Serialize};

pub use crate::axle::{Axle, WheelId};
use crate::inertia::Inertia;
pub use crate::tire_params::TireParams;

/// A complete motorcycle: geometry, masses, inertias, wheels, drivetrain,
/// steering damper, aerodynamics and tires.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Vehicle {
    /// Free-text name of the machine.
    pub name: String,
    /// Where the numbers come from (e.g. "representative, not the paper's").
    pub source: String,
    /// Gravitational acceleration g [m/s²].
    pub gravity: f64,
    /// Sharp-style geometry (Fig. 1): caster, trail, mass-centre positions,
    /// wheel and crown radii.
    pub geometry: Geometry,
    /// Rear frame: main frame, rider and rear wheel as one rigid body.
    pub rear_frame: Frame,
    /// Front frame: fork, handlebar and front wheel as one rigid body.
    pub front_frame: Frame,
    /// The wheels' masses and spin and diametral inertias (`[wheels.rear]`,
    /// `[wheels.front]`).
    pub wheels: Axle<Wheel>,
    /// The flywheel geared to each wheel (eq. 42, Tfly).
    pub flywheels: Axle<Flywheel>,
    /// The steering damper (eq. 5).
    pub steering: Steering,
    /// Aerodynamic drag and where it acts.
    pub aero: Aero,
    /// Each tire's law coefficients (eqs. 18–25).
    pub tires: Axle<TireParams>,
    /// How the drive torque is shared between the wheels (ξ).
    pub drive: Drive,
    /// Multibody split, suspensions and tire extras (optional; only the
    /// multibody model reads it).
    #[serde(default)]
    pub multibody: Option<crate::multibody_spec::MultibodySpec>,
}

/// Sharp-style geometry in the paper's notation (Fig. 1, docs/sources.md, paper notes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Caster ε: steering axis from the vertical [rad].
    pub caster: f64,
    /// Trail t: front contact S behind the steering axis' ground point [m].
    pub trail: f64,
    /// b: rear contact P behind A (A = ground point below Gr) [m].
    pub b: f64,
    /// l: front contact S ahead of A [m].
    pub l: f64,
    /// h: height of the rear-frame mass centre Gr [m].
    pub h: f64,
    /// a: from A along X3 (normal to the steering axis) to the steering axis [m].
    pub a: f64,
    /// e: front-frame mass centre Gf ahead of the steering axis [m].
    pub e: f64,
    /// f: Gf along the steering axis, upwards from the foot of a [m].
    pub f: f64,
    /// Rr: rear wheel radius (to the tire crown centre line) [m].
    pub rear_radius: f64,
    /// Rf: front wheel radius [m].
    pub front_radius: f64,
    /// ρr: rear tire crown (cross-section) radius [m].
    pub rear_crown_radius: f64,
    /// ρf: front tire crown (cross-section) radius [m].
    pub front_crown_radius: f64,
}

/// Mass and inertia of one frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Frame {
    /// Mass [kg].
    pub mass: f64,
    /// Inertia tensor about the frame's mass centre in its body axes (rear:
    /// parallel to Σ2; front: Σ4, z along the steering axis) [kg m²].
    pub inertia: Inertia,
}

/// A wheel's own inertia. Its mass and rigid inertia are already part of
/// its frame; these describe the spinning wheel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wheel {
    /// Wheel mass (for the multibody split; included in the frame mass) [kg].
    pub mass: f64,
    /// Spin (polar) inertia iry / ify about the axle [kg m²].
    pub spin_inertia: f64,
    /// Diametral inertia about a diameter through the wheel centre [kg m²].
    pub diametral_inertia: f64,
}

/// An engine or motor flywheel geared to a wheel (eq. 42, Tfly).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Flywheel {
    /// Spin inertia about its transverse axis [kg m²].
    pub inertia: f64,
    /// Flywheel speed over wheel speed relative to the frame; positive when it
    /// spins with the wheel's sense [-].
    pub ratio: f64,
}

/// Steering axis properties.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Steering {
    /// Steering damper K [N m s/rad] (eq. 5).
    pub damper: f64,
}

/// Aerodynamic drag (drag only, as in the paper's Sec. VII).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aero {
    /// Air density ρ [kg/m³].
    pub air_density: f64,
    /// Drag coefficient times frontal area Cd·A [m²].
    pub drag_area: f64,
    /// Centre of pressure ahead of the rear contact P [m].
    pub cp_ahead_of_rear_contact: f64,
    /// Centre of pressure height above the ground [m].
    pub cp_height: f64,
}

/// Drivetrain: how the total drive torque is shared.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Drive {
    /// Front share ξ of the total wheel drive torque: τwf = ξ τ, τwr = (1 − ξ) τ [-].
    pub front_split: f64,
}

/// Rear and front shares of a total wheel drive torque `total` [N m] under
/// the front split `xi` [-]: (τwr, τwf) = ((1 − ξ) τ, ξ τ) [N m]. The one
/// place the split is written; generic so the trim differentiates through it.
pub fn split_drive<S: Scalar>(total: S, xi: f64) -> (S, S) {
    (total * (1.0 - xi), total * xi)
}

impl Vehicle {
    /// Total mass Mr + Mf [kg].
    pub fn total_mass(&self) -> f64 {
        self.rear_frame.mass + self.front_frame.mass
    }

    /// Wheelbase w = b + l [m].
    pub fn wheelbase(&self) -> f64 {
        self.geometry.b + self.geometry.l
    }

    /// Wheel radius R of one wheel [m].
    pub fn radius(&self, w: WheelId) -> f64 {
        match w {
            WheelId::Rear => self.geometry.rear_radius,
            WheelId::Front => self.geometry.front_radius,
        }
    }

    /// Fork offset d = Rf sin ε − t cos ε: the front wheel centre's distance
    /// ahead of the steering axis, normal to it [m].
    pub fn fork_offset(&self) -> f64 {
        let g = &self.geometry;
        g.front_radius * g.caster.sin() - g.trail * g.caster.cos()
    }

    /// Position of Gf with the machine upright and straight, relative to A:
    /// (ahead [m], height [m]).
    pub fn front_mass_centre_upright(&self) -> (f64, f64) {
        let g = &self.geometry;
        let (s, c) = g.caster.sin_cos();
        ((g.a + g.e) * c - g.f * s, (g.a + g.e) * s + g.f * c)
    }

    /// Static vertical loads (rear, front) on flat ground [N]: the paper's
    /// constant Zi.
    pub fn static_loads(&self) -> Axle<f64> {
        let (xf, _) = self.front_mass_centre_upright();
        let g = &self.geometry;
        let w = self.wheelbase();
        let grav = self.gravity;
        let front = grav * (self.rear_frame.mass * g.b + self.front_frame.mass * (g.b + xf)) / w;
        Axle {
            rear: grav * self.total_mass() - front,
            front,
        }
    }

    /// Height of the whole machine's mass centre above the ground, upright [m].
    pub fn mass_centre_height(&self) -> f64 {
        let (_, zf) = self.front_mass_centre_upright();
        (self.rear_frame.mass * self.geometry.h + self.front_frame.mass * zf) / self.total_mass()
    }
}
