//! The rules a vehicle description must satisfy before any model uses it.

use std::path::Path;

use crate::ranges::{self as r, Range, fmt_value};
use crate::{Inertia, TireParams, Vehicle, VehicleError};

/// Tolerance of the geometric consistency rule a = (l + t) cos ε [m].
pub const GEOMETRY_TOLERANCE_M: f64 = 1e-3;
/// Relative slack of the inertia inequalities (rounding of the user's data) [-].
const INERTIA_SLACK: f64 = 1e-12;

/// Builds the errors of one file's rules: file, field (under a prefix),
/// value, rule. Shared by every section of the vehicle file.
pub(crate) struct Checker<'a> {
    file: &'a Path,
    prefix: &'static str,
}

impl<'a> Checker<'a> {
    /// Rules of the fields of `file`, named under `prefix` (e.g. `multibody.`).
    pub(crate) fn new(file: &'a Path, prefix: &'static str) -> Self {
        Self { file, prefix }
    }

    pub(crate) fn fail(&self, field: &str, value: f64, rule: &str) -> VehicleError {
        VehicleError::Invalid {
            file: self.file.to_path_buf(),
            field: format!("{}{field}", self.prefix),
            value: fmt_value(value),
            rule: rule.to_string(),
        }
    }
    pub(crate) fn finite(&self, field: &str, v: f64) -> Result<(), VehicleError> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(self.fail(field, v, "must be a finite number"))
        }
    }
    /// The documented physical range of the field (see [`crate::ranges`]).
    pub(crate) fn within(&self, field: &str, v: f64, range: &Range) -> Result<(), VehicleError> {
        range.check(v).map_err(|rule| self.fail(field, v, &rule))
    }
    /// An inertia tensor: diagonal entries in `diagonal`, products in
    /// `products`, positive definite, triangle inequality.
    pub(crate) fn inertia(
        &self,
        field: &str,
        i: &Inertia,
        diagonal: &Range,
        products: &Range,
    ) -> Result<(), VehicleError> {
        for (name, v) in [("xx", i.xx), ("yy", i.yy), ("zz", i.zz)] {
            self.within(&format!("{field}.{name}"), v, diagonal)?;
        }
        for (name, v) in [("xy", i.xy), ("xz", i.xz), ("yz", i.yz)] {
            self.within(&format!("{field}.{name}"), v, products)?;
        }
        let m = i.matrix();
        let minor2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
        if !(m[0][0] > 0.0 && minor2 > 0.0 && det > 0.0) {
            return Err(self.fail(field, det, "inertia tensor must be positive definite (leading minors > 0; value is the determinant)"));
        }
        let p = i.principal_moments();
        let scale = p[2];
        if p[0] + p[1] < p[2] * (1.0 - INERTIA_SLACK) || p[0] + p[1] - p[2] < -INERTIA_SLACK * scale
        {
            return Err(self.fail(field, p[0] + p[1] - p[2], "principal moments must satisfy the triangle inequality I1 + I2 >= I3 (value is I1 + I2 - I3)"));
        }
        Ok(())
    }
    fn tire(&self, field: &str, t: &TireParams) -> Result<(), VehicleError> {
        let f = |name: &str| format!("{field}.{name}");
        self.within(&f("nominal_load"), t.nominal_load, &r::NOMINAL_LOAD)?;
        for (name, v, range) in [
            ("bx", t.bx, &r::MF_STIFFNESS_FACTOR),
            ("cx", t.cx, &r::MF_SHAPE),
            ("dx", t.dx, &r::MF_PEAK),
            ("ex", t.ex, &r::MF_CURVATURE),
            ("by", t.by, &r::MF_STIFFNESS_FACTOR),
            ("cy", t.cy, &r::MF_SHAPE),
            ("dy", t.dy, &r::MF_PEAK),
            ("ey", t.ey, &r::MF_CURVATURE),
            ("b_phi", t.b_phi, &r::CAMBER_FACTOR),
            ("c_phi", t.c_phi, &r::MF_SHAPE_OPTIONAL),
            ("e_phi", t.e_phi, &r::MF_CURVATURE),
            ("qsx2", t.qsx2, &r::CAMBER_COUPLING),
            ("qsx3", t.qsx3, &r::FORCE_COUPLING),
            ("ssz2", t.ssz2, &r::FORCE_COUPLING),
            ("ssz3", t.ssz3, &r::CAMBER_COUPLING),
            ("dt", t.dt, &r::PNEUMATIC_TRAIL),
            ("bt", t.bt, &r::MF_STIFFNESS_FACTOR),
            ("ct", t.ct, &r::MF_SHAPE_OPTIONAL),
            ("et", t.et, &r::MF_CURVATURE),
            ("qdz8", t.qdz8, &r::CAMBER_COUPLING),
            ("slip_limit", t.slip_limit, &r::SLIP_LIMIT),
        ] {
            // C ≥ 2 and E > 1 get their own, more telling message below.
            let shape = matches!(name, "cx" | "cy") && v >= 2.0 && v.is_finite();
            let curvature =
                matches!(name, "ex" | "ey" | "e_phi" | "et") && v > 1.0 && v.is_finite();
            if !shape && !curvature {
                self.within(&f(name), v, range)?;
            }
        }
        for (name, v) in [("ex", t.ex), ("ey", t.ey), ("e_phi", t.e_phi), ("et", t.et)] {
            if v > 1.0 {
                return Err(self.fail(
                    &f(name),
                    v,
                    "Magic Formula curvature E must be <= 1 (E > 1 folds the curve back)",
                ));
            }
        }
        if t.cx >= 2.0 || t.cy >= 2.0 {
            let (n, v) = if t.cx >= 2.0 {
                ("cx", t.cx)
            } else {
                ("cy", t.cy)
            };
            return Err(self.fail(&f(n), v, "Magic Formula shape factor C must be < 2 (the force would change sign at large slip)"));
        }
        for (name, b, c, d) in [("bx", t.bx, t.cx, t.dx), ("by", t.by, t.cy, t.dy)] {
            let stiffness = b * c * d;
            if stiffness > r::MAX_SLIP_STIFFNESS_N {
                return Err(self.fail(
                    &f(name),
                    b,
                    &format!(
                        "gives a slip stiffness B·C·D = {} N above the stiff-tire limit {} N",
                        fmt_value(stiffness),
                        fmt_value(r::MAX_SLIP_STIFFNESS_N)
                    ),
                ));
            }
        }
        Ok(())
    }
}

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
        return Err(k.fail("geometry.a", g.a, &format!("must equal (l + t) cos(caster) = {} within {} m (the front contact lies the trail behind the steering axis' ground point)", fmt_value(a_expected), fmt_value(GEOMETRY_TOLERANCE_M))));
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
                    &format!(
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
        crate::multibody_spec::validate(m, v, file)?;
    }
    Ok(())
}
