//! Where everything sits in the static upright configuration, in the paper's
//! axes relative to A (the ground point below the rear-frame mass centre).
//!
//! The vehicle file's geometry (caster, trail, b, l, h, a, e, f) is taken to
//! hold in the static configuration: suspensions at their sag and tires
//! compressed by their static loads. So the wheel centres sit at the loaded
//! height R − Z/k above their contacts, the contacts lie at −b and l, and the
//! steering axis meets the ground a / cos ε ahead of A.

use vehicle::Vehicle;
use vehicle::multibody_spec::MultibodySpec;

use nalgebra::Vector3;

use crate::axes::V3;

/// Static positions [m] (paper axes, relative to A) and directions [-].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// Caster ε [rad].
    pub caster: f64,
    /// Rear-frame mass centre Gr.
    pub gr: V3,
    /// Front-frame mass centre Gf.
    pub gf: V3,
    /// Rear contact P.
    pub rear_contact: V3,
    /// Front contact S.
    pub front_contact: V3,
    /// Rear wheel centre.
    pub rear_axle: V3,
    /// Front wheel centre.
    pub front_axle: V3,
    /// Foot of a on the steering axis: A + a X3.
    pub steer_point: V3,
    /// Unit vector along the steering axis, pointing down (Z3).
    pub steer_axis_down: V3,
    /// Swingarm pivot.
    pub pivot: V3,
    /// Horizontal distance from the pivot back to the rear axle [m].
    pub swingarm_lever: f64,
    /// Swingarm mass centre.
    pub swingarm_centre: V3,
    /// Fork slider mass centre.
    pub slider_centre: V3,
    /// Rider mass centre.
    pub rider_centre: V3,
    /// Aerodynamic centre of pressure.
    pub centre_of_pressure: V3,
    /// Static radial tire deflections (rear, front) [m].
    pub deflection: [f64; 2],
}

impl Layout {
    /// The static layout for radial stiffnesses `radial` (rear, front) [N/m].
    pub fn new(v: &Vehicle, spec: &MultibodySpec, radial: [f64; 2]) -> Self {
        let g = &v.geometry;
        let (s, c) = g.caster.sin_cos();
        let loads = v.static_loads();
        let deflection = [loads.rear / radial[0], loads.front / radial[1]];
        let rear_contact = [-g.b, 0.0, 0.0];
        let front_contact = [g.l, 0.0, 0.0];
        let rear_axle = [-g.b, 0.0, -(g.rear_radius - deflection[0])];
        let front_axle = [g.l, 0.0, -(g.front_radius - deflection[1])];
        let (xf, zf) = v.front_mass_centre_upright();
        let steer_axis_down = [s, 0.0, c];
        let steer_point = [g.a * c, 0.0, -g.a * s];
        let sw = &spec.swingarm;
        let rise = sw.pivot_height - (g.rear_radius - deflection[0]);
        let lever = (sw.length * sw.length - rise * rise).sqrt();
        let pivot = [-g.b + lever, 0.0, -sw.pivot_height];
        let n = Vector3::from;
        let swingarm_centre: V3 =
            (n(pivot) + (n(rear_axle) - n(pivot)) * sw.mass_centre_fraction).into();
        let slider_centre: V3 =
            (n(front_axle) - n(steer_axis_down) * spec.fork.slider_mass_centre_above_axle).into();
        Self {
            caster: g.caster,
            gr: [0.0, 0.0, -g.h],
            gf: [xf, 0.0, -zf],
            rear_contact,
            front_contact,
            rear_axle,
            front_axle,
            steer_point,
            steer_axis_down,
            pivot,
            swingarm_lever: lever,
            swingarm_centre,
            slider_centre,
            rider_centre: [spec.rider.ahead_of_a, 0.0, -spec.rider.height],
            centre_of_pressure: [
                -g.b + v.aero.cp_ahead_of_rear_contact,
                0.0,
                -v.aero.cp_height,
            ],
            deflection,
        }
    }
}
