//! Traction control and lock prevention: a per-wheel slip limiter that cuts
//! a wheel's drive torque when its estimated slip passes λ* and its braking
//! torque when the slip falls below −λ*_brake (an ABS-like lock
//! prevention), from the signals a real controller has: the wheel's spin
//! rate and the vehicle's speed (`[rider.traction]` of a manoeuvre file).
//!
//! Slip estimate: λ̂ = (R̂ θ̇ − V) / max(V, V_min), with the rolling radius
//! R̂ = V₀ / θ̇₀ learned at the first control tick (every run starts
//! rolling without slip), as production systems calibrate it while
//! coasting. docs/traction-control.md explains the design.

use serde::{Deserialize, Serialize};

use crate::observation::{Observation, WheelSignals};
use crate::scenario::check::{Checker, ManoeuvreError};
use crate::scenario::ranges;

/// Default drive slip target λ* [-]: production traction controls aim a
/// little below the tire's peak, λ* ≈ 0.05–0.15 in published work
/// (docs/sources.md, slip-regime notes; e.g. Tanelli, Vecchio, Corno,
/// Savaresi, *Traction control for ride-by-wire sport motorcycles*, 2009).
pub const DEFAULT_DRIVE_SLIP_TARGET: f64 = 0.1;
/// Default brake slip target λ*_brake: lock prevention keeps λ > −0.1
/// (ABS keeps λ > ≈ −0.15; same reference) [-].
pub const DEFAULT_BRAKE_SLIP_TARGET: f64 = 0.1;
/// Default proportional gain per unit of speed: the wheel torque cut per
/// unit of slip excess is kp V [N m s/m]. Scheduled with
/// V because a wheel's slip responds to torque as R / (I_w V): the loop's
/// bandwidth, kp V R / (I_w V) = kp R / I_w ≈ 40 rad/s on the default
/// machine (R = 0.3 m, I_w ≈ 1.5 kg m² with the flywheel), then stays the
/// same at every speed; it also exceeds the unstable pole of a wheel past
/// its force peak (R² |∂X/∂λ| / (I_w V)) for a falling slope down to
/// −kp V / R ≈ −6700 N per unit slip at 10 m/s.
pub const DEFAULT_SLIP_KP: f64 = 200.0;
/// Default integral gain per unit of speed: the cap moves at ki V per unit
/// of slip excess [N]; its zero ki / kp = 10 rad/s lies a factor 4 below
/// the loop's bandwidth.
pub const DEFAULT_SLIP_KI: f64 = 2000.0;
/// Default smallest speed in the slip estimate's denominator, V_min [m/s]:
/// the usual floor of a practical slip at walking pace (0.5–1 m/s in the
/// docs/sources.md, slip-regime notes).
pub const DEFAULT_MIN_SPEED_MPS: f64 = 1.0;

/// Where the controller takes each wheel's slip from.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlipSignal {
    /// Its own estimate from the wheel's spin rate and the vehicle speed
    /// (the default: what a real controller can measure).
    #[default]
    Estimated,
    /// The plant's true practical slip λ of the observation (only when the
    /// file asks: no real controller has it).
    Plant,
}

/// Per-wheel overrides of the slip targets.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelTargets {
    /// This wheel's drive slip target λ* [-]; absent: the common one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drive_slip_target: Option<f64>,
    /// This wheel's brake slip target λ*_brake (positive: the limit is
    /// −λ*_brake) [-]; absent: the common one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub brake_slip_target: Option<f64>,
}

/// `[rider.traction]`: the per-wheel slip limiter.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TractionSpec {
    /// Drive slip target λ* of both wheels [-]; default
    /// [`DEFAULT_DRIVE_SLIP_TARGET`].
    #[serde(default = "default_drive_target")]
    pub drive_slip_target: f64,
    /// Brake slip target λ*_brake of both wheels, positive: braking torque
    /// is cut while λ < −λ*_brake [-]; default [`DEFAULT_BRAKE_SLIP_TARGET`].
    #[serde(default = "default_brake_target")]
    pub brake_slip_target: f64,
    /// Proportional gain per unit of speed [N m s/m: N m per unit slip
    /// per m/s]; default [`DEFAULT_SLIP_KP`].
    #[serde(default = "default_kp")]
    pub kp: f64,
    /// Integral gain per unit of speed [N: N m/s per unit slip per m/s];
    /// default [`DEFAULT_SLIP_KI`].
    #[serde(default = "default_ki")]
    pub ki: f64,
    /// Floor V_min of the speed in the slip estimate [m/s]; default
    /// [`DEFAULT_MIN_SPEED_MPS`].
    #[serde(default = "default_min_speed")]
    pub min_speed_mps: f64,
    /// Slip source: `"estimated"` (default) or `"plant"`.
    #[serde(default)]
    pub slip: SlipSignal,
    /// Rear wheel's own targets.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rear: Option<WheelTargets>,
    /// Front wheel's own targets.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub front: Option<WheelTargets>,
}

fn default_drive_target() -> f64 {
    DEFAULT_DRIVE_SLIP_TARGET
}
fn default_brake_target() -> f64 {
    DEFAULT_BRAKE_SLIP_TARGET
}
fn default_kp() -> f64 {
    DEFAULT_SLIP_KP
}
fn default_ki() -> f64 {
    DEFAULT_SLIP_KI
}
fn default_min_speed() -> f64 {
    DEFAULT_MIN_SPEED_MPS
}

impl Default for TractionSpec {
    fn default() -> Self {
        Self {
            drive_slip_target: DEFAULT_DRIVE_SLIP_TARGET,
            brake_slip_target: DEFAULT_BRAKE_SLIP_TARGET,
            kp: DEFAULT_SLIP_KP,
            ki: DEFAULT_SLIP_KI,
            min_speed_mps: DEFAULT_MIN_SPEED_MPS,
            slip: SlipSignal::Estimated,
            rear: None,
            front: None,
        }
    }
}

impl TractionSpec {
    /// (drive, brake) targets of the rear (`front` false) or front wheel [-].
    pub fn targets(&self, front: bool) -> (f64, f64) {
        let own = if front { self.front } else { self.rear }.unwrap_or_default();
        (
            own.drive_slip_target.unwrap_or(self.drive_slip_target),
            own.brake_slip_target.unwrap_or(self.brake_slip_target),
        )
    }

    /// Check every field against its documented range; `at` is the table's
    /// path (`rider.traction`).
    pub(crate) fn check(&self, at: &str, k: &Checker<'_>) -> Result<(), ManoeuvreError> {
        let slip = &ranges::SLIP_TARGET;
        k.within(
            &format!("{at}.drive_slip_target"),
            self.drive_slip_target,
            slip,
        )?;
        k.within(
            &format!("{at}.brake_slip_target"),
            self.brake_slip_target,
            slip,
        )?;
        for (wheel, t) in [("rear", &self.rear), ("front", &self.front)] {
            if let Some(t) = t {
                if let Some(v) = t.drive_slip_target {
                    k.within(&format!("{at}.{wheel}.drive_slip_target"), v, slip)?;
                }
                if let Some(v) = t.brake_slip_target {
                    k.within(&format!("{at}.{wheel}.brake_slip_target"), v, slip)?;
                }
            }
        }
        k.within(&format!("{at}.kp"), self.kp, &ranges::SLIP_GAIN)?;
        k.within(&format!("{at}.ki"), self.ki, &ranges::SLIP_GAIN)?;
        k.within(
            &format!("{at}.min_speed_mps"),
            self.min_speed_mps,
            &ranges::MIN_SLIP_SPEED,
        )
    }
}

/// The slip a controller sees at each wheel: its own estimate from spin
/// rates and the speed, or the plant's when asked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipEstimator {
    signal: SlipSignal,
    min_speed: f64,
    /// Rolling radii (rear, front) learned at the first tick [m]; `None`
    /// before it, or for a wheel that was not turning then.
    radii: Option<(Option<f64>, Option<f64>)>,
}

impl SlipEstimator {
    /// An estimator reading `signal`, with speed floor `min_speed` [m/s].
    pub fn new(signal: SlipSignal, min_speed: f64) -> Self {
        Self {
            signal,
            min_speed,
            radii: None,
        }
    }

    /// The slips (rear, front) [-] at this observation; the first call
    /// learns the rolling radii R̂ = V / θ̇ (the run starts rolling freely).
    /// A wheel whose spin was zero at that tick reads zero slip.
    pub fn slips(&mut self, obs: &Observation) -> (f64, f64) {
        if self.signal == SlipSignal::Plant {
            return (obs.rear.lambda, obs.front.lambda);
        }
        let learn = |w: &WheelSignals| (w.spin_rate != 0.0).then(|| obs.speed / w.spin_rate);
        let (rr, rf) = *self
            .radii
            .get_or_insert_with(|| (learn(&obs.rear), learn(&obs.front)));
        let denom = obs.speed.abs().max(self.min_speed);
        let slip = |r: Option<f64>, w: &WheelSignals| {
            r.map_or(0.0, |r| (r * w.spin_rate - obs.speed) / denom)
        };
        (slip(rr, &obs.rear), slip(rf, &obs.front))
    }
}

/// One wheel's slip limiter: a PI on the slip excess whose output caps the
/// requested torque's magnitude, min-selected with the request (the
/// integral is held within [0, |request|], so it tracks the request while
/// the slip is below target and starts cutting from it; it starts from zero
/// at every new request sign).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipLimiter {
    drive_target: f64,
    brake_target: f64,
    kp: f64,
    ki: f64,
    /// Torque magnitude the PI allows [N m].
    integral: f64,
    /// Sign of the torque the integral belongs to (0: none yet).
    sign: f64,
}

impl SlipLimiter {
    /// The limiter of one wheel with its (drive, brake) targets [-] and the
    /// gains per unit speed of `spec`.
    pub fn new(spec: &TractionSpec, targets: (f64, f64)) -> Self {
        Self {
            drive_target: targets.0,
            brake_target: targets.1,
            kp: spec.kp,
            ki: spec.ki,
            integral: 0.0,
            sign: 0.0,
        }
    }

    /// The torque to apply [N m] for the `request` [N m] at estimated slip
    /// `slip` [-] and speed `speed` [m/s] (gains scheduled with |V|),
    /// advancing the integral over `dt` [s]. Never reverses the request's
    /// sign and never exceeds it.
    pub fn limit(&mut self, request: f64, slip: f64, speed: f64, dt: f64) -> f64 {
        if request == 0.0 {
            self.sign = 0.0;
            return 0.0;
        }
        let sign = request.signum();
        let magnitude = request.abs();
        if sign != self.sign {
            // A new request starts from no torque: the integral raises the
            // cap at ki V |excess| while the slip is below target, so a step
            // request (a grabbed brake) cannot lock a light wheel before
            // the loop acts.
            self.sign = sign;
            self.integral = 0.0;
        }
        let target = if sign > 0.0 {
            self.drive_target
        } else {
            self.brake_target
        };
        // Positive when the wheel slips more than allowed in the torque's direction.
        let excess = sign * slip - target;
        let v = speed.abs();
        let cap = self.integral - self.kp * v * excess;
        let applied = cap.clamp(0.0, magnitude);
        self.integral = (self.integral - self.ki * v * excess * dt).clamp(0.0, magnitude);
        sign * applied
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: the limiter's definition (min-select of the request and a
    /// PI cap). Bug caught: a limiter that cuts torque below the target
    /// slip, reverses the sign, or lets the integral wind up past the request.
    #[test]
    fn limiter_passes_below_target_and_cuts_above() {
        let spec = TractionSpec::default();
        let mut l = SlipLimiter::new(&spec, spec.targets(false));
        // From a standing start the cap rises at ki V |excess| plus kp V |excess|.
        let rise = l.limit(500.0, 0.05, 10.0, 1e-3);
        assert_eq!(rise, DEFAULT_SLIP_KP * 10.0 * 0.05);
        for _ in 0..1000 {
            l.limit(500.0, 0.05, 10.0, 1e-3);
        }
        assert_eq!(l.limit(500.0, 0.05, 10.0, 1e-3), 500.0);
        // Above target: cut at once by kp V excess, then more by the integral.
        let first = l.limit(500.0, 0.2, 10.0, 1e-3);
        assert_eq!(first, 500.0 - DEFAULT_SLIP_KP * 10.0 * 0.1);
        let second = l.limit(500.0, 0.2, 10.0, 1e-3);
        assert!(second < first && second >= 0.0);
        // Braking: the brake side mirrors it.
        let mut b = SlipLimiter::new(&spec, spec.targets(true));
        for _ in 0..1000 {
            b.limit(-300.0, -0.05, 10.0, 1e-3);
        }
        assert_eq!(b.limit(-300.0, -0.05, 10.0, 1e-3), -300.0);
        let cut = b.limit(-300.0, -0.2, 10.0, 1e-3);
        assert!(cut > -300.0 && cut <= 0.0);
    }
}
