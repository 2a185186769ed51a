//! Numerical chatter of the tire forces (issue 9, item 3), detected and
//! prevented.
//!
//! Detection: an explicit step on a tire too stiff for it makes the force
//! overshoot every step, so its increment changes sign from one step to the
//! next. Physical modes (weave, wobble, a few Hz) cannot do that at a 1 kHz
//! step: an increment alternating for [`CHATTER_MIN_ALTERNATIONS`]
//! consecutive steps with a size above [`CHATTER_FORCE_FRACTION`] of the
//! tire's load is chatter, and the run stops with a `chatter` status.
//!
//! Prevention: the slip law acts as a viscous damper on the contact's slip
//! velocity, c = K / |Vx| (K = ∂F/∂λ the slip stiffness), on the effective
//! mass m of that slip velocity. The explicit step is stable for
//! c h / m < 2; [`stable_step`] returns the step that keeps c h / m below
//! [`STIFFNESS_STEP_SAFETY`], and the machine sub-steps to it.

/// Consecutive sign alternations of a force increment that make chatter [-].
pub const CHATTER_MIN_ALTERNATIONS: usize = 8;
/// Smallest force increment counted, as a fraction of the tire's load [-]
/// (the chatter flips a 1.2 kN-loaded rear Fx by ±500 N: 0.4).
pub const CHATTER_FORCE_FRACTION: f64 = 0.02;
/// Largest c h / m a step may have [-] (explicit Euler on a damper is
/// stable below 2 and free of overshoot below 1).
pub const STIFFNESS_STEP_SAFETY: f64 = 1.0;
/// Most sub-steps one step may be split into for stiffness [-]: with it a
/// 1 ms step carries 1000× the default slip stiffness at walking pace.
pub const MAX_STIFFNESS_SUBSTEPS: usize = 4096;
/// Slip increment of the finite difference giving the slip stiffness [-].
pub const STIFFNESS_PROBE_SLIP: f64 = 1e-6;

/// Which force of a tire chattered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// Longitudinal force Fx.
    Longitudinal,
    /// Lateral force Fy.
    Lateral,
}

impl Component {
    /// `fx` or `fy`.
    pub fn name(self) -> &'static str {
        match self {
            Component::Longitudinal => "fx",
            Component::Lateral => "fy",
        }
    }
}

/// The sign-alternation counter of one force.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Track {
    last: Option<f64>,
    last_increment: f64,
    alternations: usize,
}

impl Track {
    /// Record `force` [N] under load `load` [N]; true when chatter is found.
    fn push(&mut self, force: f64, load: f64) -> bool {
        let Some(last) = self.last.replace(force) else {
            return false;
        };
        let d = force - last;
        let big = d.abs() > CHATTER_FORCE_FRACTION * load.abs();
        if big && d * self.last_increment < 0.0 {
            self.alternations += 1;
        } else if !big {
            self.alternations = 0;
        }
        self.last_increment = d;
        self.alternations >= CHATTER_MIN_ALTERNATIONS
    }
}

/// Chatter detector of both tires, (Fx, Fy) each.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Detector {
    tracks: [[Track; 2]; 2],
}

impl Detector {
    /// Record tire `wheel` (0 rear, 1 front): forces (Fx, Fy) [N] under
    /// `load` [N]. Returns the chattering component, if any.
    pub fn push(&mut self, wheel: usize, fx: f64, fy: f64, load: f64) -> Option<Component> {
        let t = &mut self.tracks[wheel];
        let x = t[0].push(fx, load);
        let y = t[1].push(fy, load);
        if x {
            Some(Component::Longitudinal)
        } else if y {
            Some(Component::Lateral)
        } else {
            None
        }
    }
}

/// The largest stable step [s] for a slip stiffness `k` [N per unit slip]
/// at contact speed `vx_abs` [m/s] (already floored as the slip law does)
/// on an effective mass `m` [kg]; infinite when the tire is not stiff.
pub fn stable_step(k: f64, vx_abs: f64, m: f64) -> f64 {
    let c = k.abs() / vx_abs;
    if c > 0.0 && c.is_finite() && m > 0.0 {
        STIFFNESS_STEP_SAFETY * m / c
    } else {
        f64::INFINITY
    }
}

/// Slip stiffnesses (∂Fx/∂λ [N], ∂Fy/∂tan α [N]) of a tire at its current
/// slips, by central differences of the tire law in force.
pub(crate) fn slip_stiffness(
    law: crate::config::TireLaw,
    ts: &crate::wheel::TireSetup,
    e: &crate::wheel::WheelEval,
) -> (f64, f64) {
    let at = |dl: f64, dt: f64| {
        let slip = vehicle::tire::Slip {
            lambda: e.slip.lambda + dl,
            alpha: (e.slip.tan_alpha + dt).atan(),
            camber: e.contact.camber,
        };
        crate::tire::evaluate(
            law,
            &ts.params,
            &ts.combined,
            ts.radius,
            e.load,
            &slip,
            e.mu,
        )
    };
    let d = STIFFNESS_PROBE_SLIP;
    let kx = (at(d, 0.0).x - at(-d, 0.0).x) / (2.0 * d);
    let ky = (at(0.0, d).y - at(0.0, -d).y) / (2.0 * d);
    (kx, ky)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: explicit Euler on ẋ = −(c/m) x is stable iff c h / m < 2.
    /// Bug caught: a stable-step rule above the stability limit.
    #[test]
    fn the_stable_step_keeps_explicit_euler_on_a_damper_monotone() {
        let (k, v, m) = (3.0e7, 5.0, 8.0);
        let h = stable_step(k, v, m);
        // One explicit Euler step multiplies x by 1 − c h / m: at the stable
        // step that factor is 1 − STIFFNESS_STEP_SAFETY, in [0, 1): no
        // overshoot, no growth.
        let factor = 1.0 - h * k / v / m;
        assert!(
            (factor - (1.0 - STIFFNESS_STEP_SAFETY)).abs() < 1e-12,
            "factor {factor}"
        );
        assert!((-1e-12..1.0).contains(&factor), "no overshoot: {factor}");
        // Three times the stable step is past the limit 2 and grows.
        let mut y = 1.0f64;
        for _ in 0..10 {
            y -= 3.0 * h * k / v / m * y;
        }
        assert!(y.abs() > 1.0);
    }

    /// Reference: a force flipping every step is chatter, a 5 Hz swing of
    /// the same amplitude sampled at 1 kHz is not.
    #[test]
    fn alternation_is_chatter_a_slow_oscillation_is_not() {
        let load = 1200.0;
        let mut d = Detector::default();
        let flips: Vec<_> = (0..20)
            .map(|i| d.push(0, if i % 2 == 0 { 500.0 } else { -500.0 }, 0.0, load))
            .collect();
        assert_eq!(flips.iter().position(Option::is_some), Some(9));
        let mut d = Detector::default();
        for i in 0..2000 {
            let t = i as f64 * 1e-3;
            let f = 500.0 * (2.0 * std::f64::consts::PI * 5.0 * t).sin();
            assert_eq!(d.push(1, 0.0, f, load), None);
        }
    }
}
