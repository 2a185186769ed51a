//! The rules a vehicle description must satisfy before any model uses it.

use std::path::Path;

use crate::check::{Checker, INERTIA_SLACK};
use crate::error::VehicleError;
use crate::ranges::{self as r, fmt_value};
use crate::spec::Vehicle;

/// Tolerance of the geometric consistency rule a = (l + t) cos ε [m].
pub const GEOMETRY_TOLERANCE_M: f64 = 1e-3;
/// Apply every rule, returning the first violation: each field in its
/// documented range ([`crate::ranges`]), then the consistency rules.
pub(crate) fn check(v: &Vehicle, file: &Path) -> Result<(), VehicleError> {
    let k = Checker::new(file, "");
    k.within("gravity", v.gravity, &r::GRAVITY)?;
    let g = &v.geometry;
    for (name, x, range) in [
        ("caster", g.caster, &r::CASTER),
        ("trail", g.trail, &r::TRAIL),
        ("b", g.b, &r::LONGITUDINAL),
        ("l", g.l, &r::LONGITUDINAL),
        ("h", g.h, &r::MASS_CENTRE_HEIGHT),
        ("a", g.a, &r::LONGITUDINAL),
        ("e", g.e, &r::FRONT_OFFSET),
        ("f", g.f, &r::FRONT_OFFSET),
        ("rear_radius", g.rear_radius, &r::WHEEL_RADIUS),
        ("front_radius", g.front_radius, &r::WHEEL_RADIUS),
        ("rear_crown_radius", g.rear_crown_radius, &r::CROWN_RADIUS),
        ("front_crown_radius", g.front_crown_radius, &r::CROWN_RADIUS),
    ] {
        k.within(&format!("geometry.{name}"), x, range)?;
    }
    let a_expected = (g.l + g.trail) * g.caster.cos();
    if (g.a - a_expected).abs() > GEOMETRY_TOLERANCE_M {
        return Err(k.fail("geometry.a", g.a, format!("must equal (l + t) cos(caster) = {} within {} m (the front contact lies the trail behind the steering axis' ground point)", fmt_value(a_expected), fmt_value(GEOMETRY_TOLERANCE_M))));
    }
    if g.rear_crown_radius >= g.rear_radius {
        return Err(k.fail(
            "geometry.rear_crown_radius",
            g.rear_crown_radius,
            "must be smaller than rear_radius",
        ));
    }
    if g.front_crown_radius >= g.front_radius {
        return Err(k.fail(
            "geometry.front_crown_radius",
            g.front_crown_radius,
            "must be smaller than front_radius",
        ));
    }
    if v.fork_offset() <= -g.front_radius {
        return Err(k.fail(
            "geometry.trail",
            g.trail,
            "implies a fork offset d = Rf sin(caster) - t cos(caster) beyond the wheel radius",
        ));
    }
    let (_, gf_height) = v.front_mass_centre_upright();
    if gf_height <= 0.0 {
        return Err(k.fail(
            "geometry.f",
            g.f,
            "puts the front-frame mass centre below the ground",
        ));
    }
    k.within("rear_frame.mass", v.rear_frame.mass, &r::REAR_FRAME_MASS)?;
    k.within("front_frame.mass", v.front_frame.mass, &r::FRONT_FRAME_MASS)?;
    for (name, frame) in [
        ("rear_frame", &v.rear_frame),
        ("front_frame", &v.front_frame),
    ] {
        k.inertia(
            &format!("{name}.inertia"),
            &frame.inertia,
            &r::FRAME_INERTIA,
            &r::FRAME_PRODUCT,
        )?;
    }
    for (name, w, frame, outer) in [
        (
            "rear",
            &v.wheels.rear,
            &v.rear_frame,
            g.rear_radius + g.rear_crown_radius,
        ),
        (
            "front",
            &v.wheels.front,
            &v.front_frame,
            g.front_radius + g.front_crown_radius,
        ),
    ] {
        let f = |n: &str| format!("wheels.{name}.{n}");
        k.within(&f("mass"), w.mass, &r::WHEEL_MASS)?;
        k.within(&f("spin_inertia"), w.spin_inertia, &r::WHEEL_INERTIA)?;
        k.within(
            &f("diametral_inertia"),
            w.diametral_inertia,
            &r::WHEEL_INERTIA,
        )?;
        if w.mass >= frame.mass {
            return Err(k.fail(
                &f("mass"),
                w.mass,
                "must be smaller than the mass of the frame that contains it",
            ));
        }
        if w.spin_inertia > 2.0 * w.diametral_inertia * (1.0 + INERTIA_SLACK) {
            return Err(k.fail(&f("spin_inertia"), w.spin_inertia, "must not exceed twice the diametral inertia (triangle inequality of an axisymmetric wheel)"));
        }
        // All of the wheel's mass lies within its outer radius R + ρ, so no
        // moment about an axis through its centre can exceed m (R + ρ)².
        let bound = w.mass * outer * outer;
        for (n, i) in [
            ("spin_inertia", w.spin_inertia),
            ("diametral_inertia", w.diametral_inertia),
        ] {
            if i > bound * (1.0 + INERTIA_SLACK) {
                return Err(k.fail(
                    &f(n),
                    i,
                    format!(
                        "must not exceed mass × (radius + crown radius)² = {} kg m² (no wheel of that mass and size has it)",
                        fmt_value(bound)
                    ),
                ));
            }
        }
    }
    for (name, fw) in [("rear", &v.flywheels.rear), ("front", &v.flywheels.front)] {
        k.within(
            &format!("flywheels.{name}.inertia"),
            fw.inertia,
            &r::FLYWHEEL_INERTIA,
        )?;
        k.within(
            &format!("flywheels.{name}.ratio"),
            fw.ratio,
            &r::FLYWHEEL_RATIO,
        )?;
    }
    k.within("steering.damper", v.steering.damper, &r::STEERING_DAMPER)?;
    k.within("aero.air_density", v.aero.air_density, &r::AIR_DENSITY)?;
    k.within("aero.drag_area", v.aero.drag_area, &r::DRAG_AREA)?;
    k.within(
        "aero.cp_ahead_of_rear_contact",
        v.aero.cp_ahead_of_rear_contact,
        &r::CP_AHEAD,
    )?;
    k.within("aero.cp_height", v.aero.cp_height, &r::CP_HEIGHT)?;
    k.within("drive.front_split", v.drive.front_split, &r::FRONT_SPLIT)?;
    k.tire("tires.rear", &v.tires.rear)?;
    k.tire("tires.front", &v.tires.front)?;
    if let Some(m) = &v.multibody {
        crate::multibody_rules::validate(m, v, file)?;
    }
    Ok(())
}
