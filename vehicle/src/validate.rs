//! The rules a vehicle description must satisfy before any model uses it.

use std::path::Path;

use crate::{Inertia, TireParams, Vehicle, VehicleError};

/// Tolerance of the geometric consistency rule a = (l + t) cos ε [m].
pub const GEOMETRY_TOLERANCE_M: f64 = 1e-3;
/// Physical range of the caster angle ε [rad] (0° to 45°).
pub const CASTER_RANGE_RAD: (f64, f64) = (0.0, std::f64::consts::FRAC_PI_4);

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
            value: format!("{value}"),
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
    pub(crate) fn positive(&self, field: &str, v: f64) -> Result<(), VehicleError> {
        self.finite(field, v)?;
        if v > 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, v, "must be positive"))
        }
    }
    pub(crate) fn non_negative(&self, field: &str, v: f64) -> Result<(), VehicleError> {
        self.finite(field, v)?;
        if v >= 0.0 {
            Ok(())
        } else {
            Err(self.fail(field, v, "must not be negative"))
        }
    }
    pub(crate) fn range(&self, field: &str, v: f64, lo: f64, hi: f64) -> Result<(), VehicleError> {
        self.finite(field, v)?;
        if (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(self.fail(field, v, &format!("must lie in [{lo}, {hi}]")))
        }
    }
    pub(crate) fn inertia(&self, field: &str, i: &Inertia) -> Result<(), VehicleError> {
        for (name, v) in [
            ("xx", i.xx),
            ("yy", i.yy),
            ("zz", i.zz),
            ("xy", i.xy),
            ("xz", i.xz),
            ("yz", i.yz),
        ] {
            self.finite(&format!("{field}.{name}"), v)?;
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
        if p[0] + p[1] < p[2] * (1.0 - 1e-12) || p[0] + p[1] - p[2] < -1e-12 * scale {
            return Err(self.fail(field, p[0] + p[1] - p[2], "principal moments must satisfy the triangle inequality I1 + I2 >= I3 (value is I1 + I2 - I3)"));
        }
        Ok(())
    }
    fn tire(&self, field: &str, t: &TireParams) -> Result<(), VehicleError> {
        let all = [
            ("nominal_load", t.nominal_load),
            ("bx", t.bx),
            ("cx", t.cx),
            ("dx", t.dx),
            ("ex", t.ex),
            ("by", t.by),
            ("cy", t.cy),
            ("dy", t.dy),
            ("ey", t.ey),
            ("b_phi", t.b_phi),
            ("c_phi", t.c_phi),
            ("e_phi", t.e_phi),
            ("qsx2", t.qsx2),
            ("qsx3", t.qsx3),
            ("ssz2", t.ssz2),
            ("ssz3", t.ssz3),
            ("dt", t.dt),
            ("bt", t.bt),
            ("ct", t.ct),
            ("et", t.et),
            ("qdz8", t.qdz8),
            ("slip_limit", t.slip_limit),
        ];
        for (name, v) in all {
            self.finite(&format!("{field}.{name}"), v)?;
        }
        for (name, v) in [
            ("nominal_load", t.nominal_load),
            ("bx", t.bx),
            ("cx", t.cx),
            ("dx", t.dx),
            ("by", t.by),
            ("cy", t.cy),
            ("dy", t.dy),
            ("slip_limit", t.slip_limit),
        ] {
            self.positive(&format!("{field}.{name}"), v)?;
        }
        for (name, v) in [
            ("dt", t.dt),
            ("bt", t.bt),
            ("ct", t.ct),
            ("b_phi", t.b_phi),
            ("c_phi", t.c_phi),
        ] {
            self.non_negative(&format!("{field}.{name}"), v)?;
        }
        for (name, v) in [("ex", t.ex), ("ey", t.ey), ("e_phi", t.e_phi), ("et", t.et)] {
            if v > 1.0 {
                return Err(self.fail(
                    &format!("{field}.{name}"),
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
            return Err(self.fail(&format!("{field}.{n}"), v, "Magic Formula shape factor C must be < 2 (the force would change sign at large slip)"));
        }
        Ok(())
    }
}

/// Apply every rule, returning the first violation.
pub(crate) fn check(v: &Vehicle, file: &Path) -> Result<(), VehicleError> {
    let k = Checker::new(file, "");
    k.range("gravity", v.gravity, 0.0, 100.0)?;
    k.positive("gravity", v.gravity)?;
    let g = &v.geometry;
    k.range(
        "geometry.caster",
        g.caster,
        CASTER_RANGE_RAD.0,
        CASTER_RANGE_RAD.1,
    )?;
    for (name, x) in [
        ("trail", g.trail),
        ("b", g.b),
        ("l", g.l),
        ("h", g.h),
        ("a", g.a),
        ("rear_radius", g.rear_radius),
        ("front_radius", g.front_radius),
        ("rear_crown_radius", g.rear_crown_radius),
        ("front_crown_radius", g.front_crown_radius),
    ] {
        k.positive(&format!("geometry.{name}"), x)?;
    }
    k.finite("geometry.e", g.e)?;
    k.finite("geometry.f", g.f)?;
    let a_expected = (g.l + g.trail) * g.caster.cos();
    if (g.a - a_expected).abs() > GEOMETRY_TOLERANCE_M {
        return Err(k.fail("geometry.a", g.a, &format!("must equal (l + t) cos(caster) = {a_expected:.6} within {GEOMETRY_TOLERANCE_M} m (the front contact lies the trail behind the steering axis' ground point)")));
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
    k.positive("rear_frame.mass", v.rear_frame.mass)?;
    k.positive("front_frame.mass", v.front_frame.mass)?;
    k.inertia("rear_frame.inertia", &v.rear_frame.inertia)?;
    k.inertia("front_frame.inertia", &v.front_frame.inertia)?;
    for (name, w, frame) in [
        ("rear", &v.wheels.rear, &v.rear_frame),
        ("front", &v.wheels.front, &v.front_frame),
    ] {
        k.positive(&format!("wheels.{name}.mass"), w.mass)?;
        k.positive(&format!("wheels.{name}.spin_inertia"), w.spin_inertia)?;
        k.positive(
            &format!("wheels.{name}.diametral_inertia"),
            w.diametral_inertia,
        )?;
        if w.mass >= frame.mass {
            return Err(k.fail(
                &format!("wheels.{name}.mass"),
                w.mass,
                "must be smaller than the mass of the frame that contains it",
            ));
        }
        if w.spin_inertia > 2.0 * w.diametral_inertia * (1.0 + 1e-12) {
            return Err(k.fail(&format!("wheels.{name}.spin_inertia"), w.spin_inertia, "must not exceed twice the diametral inertia (triangle inequality of an axisymmetric wheel)"));
        }
    }
    for (name, fw) in [("rear", &v.flywheels.rear), ("front", &v.flywheels.front)] {
        k.non_negative(&format!("flywheels.{name}.inertia"), fw.inertia)?;
        k.finite(&format!("flywheels.{name}.ratio"), fw.ratio)?;
    }
    k.non_negative("steering.damper", v.steering.damper)?;
    k.non_negative("aero.air_density", v.aero.air_density)?;
    k.non_negative("aero.drag_area", v.aero.drag_area)?;
    k.finite(
        "aero.cp_ahead_of_rear_contact",
        v.aero.cp_ahead_of_rear_contact,
    )?;
    k.non_negative("aero.cp_height", v.aero.cp_height)?;
    k.range("drive.front_split", v.drive.front_split, 0.0, 1.0)?;
    k.tire("tires.rear", &v.tires.rear)?;
    k.tire("tires.front", &v.tires.front)?;
    if let Some(m) = &v.multibody {
        crate::multibody_spec::validate(m, v, file)?;
    }
    Ok(())
}
