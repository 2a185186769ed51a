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

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::pacmc::CombinedSlip;
use crate::validate::Checker;
use crate::{Axle, Inertia, Vehicle, VehicleError};

/// The multibody split, suspensions and tire extras.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MultibodySpec {
    pub rider: Rider,
    pub swingarm: Swingarm,
    pub fork: Fork,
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

/// Rules of the `[multibody]` section beyond the shared ones.
trait MultibodyRules {
    fn combined(&self, field: &str, c: &CombinedSlip) -> Result<(), VehicleError>;
}

impl MultibodyRules for Checker<'_> {
    fn combined(&self, field: &str, c: &CombinedSlip) -> Result<(), VehicleError> {
        self.non_negative(&format!("{field}.rbx1"), c.rbx1)?;
        self.non_negative(&format!("{field}.rbx2"), c.rbx2)?;
        self.non_negative(&format!("{field}.rby1"), c.rby1)?;
        self.non_negative(&format!("{field}.rby2"), c.rby2)?;
        for (name, v) in [("rcx1", c.rcx1), ("rcy1", c.rcy1)] {
            self.finite(&format!("{field}.{name}"), v)?;
            if !(v > 0.0 && v <= 1.0) {
                return Err(self.fail(
                    &format!("{field}.{name}"),
                    v,
                    "weighting shape factor must lie in (0, 1] so the weight stays in (0, 1]",
                ));
            }
        }
        for (name, v) in [("rex1", c.rex1), ("rey1", c.rey1)] {
            self.finite(&format!("{field}.{name}"), v)?;
            if v > 1.0 {
                return Err(self.fail(
                    &format!("{field}.{name}"),
                    v,
                    "weighting curvature must be <= 1",
                ));
            }
        }
        Ok(())
    }
}

/// Check the `[multibody]` section against its own rules and the vehicle it
/// splits; the first violation is returned, naming the file, field, value
/// and rule.
pub fn validate(m: &MultibodySpec, v: &Vehicle, file: &Path) -> Result<(), VehicleError> {
    let k = Checker::new(file, "multibody.");
    let r = &m.rider;
    k.positive("rider.mass", r.mass)?;
    k.finite("rider.ahead_of_a", r.ahead_of_a)?;
    k.positive("rider.height", r.height)?;
    k.inertia("rider.inertia", &r.inertia)?;

    let s = &m.swingarm;
    k.positive("swingarm.mass", s.mass)?;
    k.positive("swingarm.length", s.length)?;
    k.positive("swingarm.pivot_height", s.pivot_height)?;
    k.range(
        "swingarm.mass_centre_fraction",
        s.mass_centre_fraction,
        0.0,
        1.0,
    )?;
    k.inertia("swingarm.inertia", &s.inertia)?;
    k.positive("swingarm.stiffness", s.stiffness)?;
    k.non_negative("swingarm.damping", s.damping)?;
    k.non_negative("swingarm.preload", s.preload)?;
    k.positive("swingarm.travel", s.travel)?;
    let rise = (s.pivot_height - v.geometry.rear_radius).abs();
    if rise >= s.length {
        return Err(k.fail(
            "swingarm.length",
            s.length,
            &format!("must exceed the height difference {rise} m between pivot and rear axle"),
        ));
    }
    let pivot_ahead = (s.length * s.length - rise * rise).sqrt();
    if pivot_ahead >= v.wheelbase() {
        return Err(k.fail(
            "swingarm.length",
            s.length,
            "puts the pivot ahead of the front contact",
        ));
    }

    let f = &m.fork;
    k.positive("fork.slider_mass", f.slider_mass)?;
    k.finite(
        "fork.slider_mass_centre_above_axle",
        f.slider_mass_centre_above_axle,
    )?;
    k.inertia("fork.slider_inertia", &f.slider_inertia)?;
    k.positive("fork.stiffness", f.stiffness)?;
    k.non_negative("fork.damping", f.damping)?;
    k.non_negative("fork.preload", f.preload)?;
    k.positive("fork.travel", f.travel)?;

    let rear_rest = v.rear_frame.mass - v.wheels.rear.mass - r.mass - s.mass;
    if rear_rest <= 0.0 {
        return Err(k.fail(
            "rider.mass",
            r.mass,
            &format!(
                "rider + swingarm + rear wheel must weigh less than the rear frame (main frame mass left: {rear_rest} kg)"
            ),
        ));
    }
    let front_rest = v.front_frame.mass - v.wheels.front.mass - f.slider_mass;
    if front_rest <= 0.0 {
        return Err(k.fail(
            "fork.slider_mass",
            f.slider_mass,
            &format!(
                "sliders + front wheel must weigh less than the front frame (steering head mass left: {front_rest} kg)"
            ),
        ));
    }

    for (name, t) in [("rear", &m.tires.rear), ("front", &m.tires.front)] {
        k.positive(
            &format!("tires.{name}.radial_stiffness"),
            t.radial_stiffness,
        )?;
        k.non_negative(&format!("tires.{name}.radial_damping"), t.radial_damping)?;
        k.positive(
            &format!("tires.{name}.relaxation_length_longitudinal"),
            t.relaxation_length_longitudinal,
        )?;
        k.positive(
            &format!("tires.{name}.relaxation_length_lateral"),
            t.relaxation_length_lateral,
        )?;
        k.combined(&format!("tires.{name}.combined"), &t.combined)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fixture() -> String {
        std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fixtures/vehicles/paper_awd.toml"
        ))
        .unwrap()
    }

    #[test]
    fn default_machine_has_a_valid_multibody_section() {
        let v = Vehicle::from_toml_str(&fixture(), Path::new("paper_awd.toml")).unwrap();
        let m = v.multibody.expect("[multibody] section");
        assert_eq!(m.swingarm.length, 0.55);
        assert!(!m.rider.own_body);
    }

    #[test]
    fn errors_name_file_field_value_and_rule() {
        let text = fixture().replace("stiffness = 20000.0", "stiffness = -5.0");
        let e = Vehicle::from_toml_str(&text, Path::new("bad.toml")).unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("bad.toml"), "{msg}");
        assert!(msg.contains("multibody.fork.stiffness"), "{msg}");
        assert!(msg.contains("-5"), "{msg}");
        assert!(msg.contains("must be positive"), "{msg}");

        let text = fixture().replace("rcx1 = 1.0", "rcx1 = 1.5");
        let msg = Vehicle::from_toml_str(&text, Path::new("bad.toml"))
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("combined.rcx1") && msg.contains("(0, 1]"),
            "{msg}"
        );

        let text = fixture().replace("mass = 80.0", "mass = 200.0");
        let msg = Vehicle::from_toml_str(&text, Path::new("bad.toml"))
            .unwrap_err()
            .to_string();
        assert!(msg.contains("multibody.rider.mass"), "{msg}");
    }

    #[test]
    fn unknown_fields_are_refused() {
        let text = fixture().replace("[multibody.fork]", "[multibody.fork]\nspring = 3.0");
        let msg = Vehicle::from_toml_str(&text, Path::new("bad.toml"))
            .unwrap_err()
            .to_string();
        assert!(msg.contains("spring"), "{msg}");
    }

    #[test]
    fn the_section_is_optional() {
        let text = fixture();
        let cut = text.find("[multibody").unwrap();
        let v = Vehicle::from_toml_str(&text[..cut], Path::new("rigid.toml")).unwrap();
        assert!(v.multibody.is_none());
    }
}
