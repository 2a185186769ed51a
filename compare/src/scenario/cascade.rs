//! The cascaded rider (not in the paper; issue 19): a yaw-rate target held
//! through the lean. An inner roll loop (roll error and roll rate → steering
//! torque) follows a roll target that is the point-mass lean of the yaw-rate
//! target, atan(V ψ̇_ref / g), fed forward, plus a slow outer PI on the
//! yaw-rate error that trims it, so a steady turn still has no yaw-rate
//! error. The paper's yaw-rate PI (P2, I2) loses the steady turn above 25°
//! of lean at 15 m/s for a closed-loop reason; this rider holds it to 45°.
//!
//! The default gains are designed on the linearized toroidal model, not
//! tuned by trial: `compare::analysis::closed_loop` closes the loop on it
//! at every lean of the roll sweep and docs/cascaded-rider.md gives the
//! derivation and the eigenvalues.

use serde::{Deserialize, Serialize};

use crate::observation::Observation;
use crate::scenario::check::{Checker, ManoeuvreError};
use crate::scenario::pid::{Pi, Pid};
use crate::scenario::profile::Profile;
use crate::scenario::ranges;

/// Gravity of the feed-forward lean atan(V ψ̇ / g) [m/s²]: the standard
/// value. The rider does not read the vehicle's g; a mismatch only moves
/// the roll target's feed-forward, which the outer integral trims away.
pub const FEED_FORWARD_GRAVITY_MPS2: f64 = 9.81;

/// Inner loop: roll error → steering torque [N m/rad] (before the sign).
/// Designed in docs/cascaded-rider.md: the roll loop's closed-loop poles
/// at the 15 m/s sweep's leans.
pub const CASCADE_ROLL_KP: f64 = 100.0;
/// Inner loop: integral of the roll error → steering torque [N m/(rad s)].
pub const CASCADE_ROLL_KI: f64 = 0.0;
/// Inner loop: roll-rate error → steering torque [N m s/rad].
pub const CASCADE_ROLL_KD: f64 = 0.0;
/// Outer loop: yaw-rate error → roll-target trim [rad per rad/s].
pub const CASCADE_YAW_RATE_KP: f64 = 0.0;
/// Outer loop: integral of the yaw-rate error → roll-target trim [rad per
/// rad]: slow, its pole several times slower than the inner loop's.
pub const CASCADE_YAW_RATE_KI: f64 = 1.0;

/// The inner roll loop's gains (a PID on the roll error, the derivative on
/// the roll-rate error).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CascadeRollGains {
    /// Proportional gain [N m/rad]; default [`CASCADE_ROLL_KP`].
    pub kp: f64,
    /// Integral gain [N m/(rad s)]; default [`CASCADE_ROLL_KI`].
    pub ki: f64,
    /// Derivative gain [N m s/rad]; default [`CASCADE_ROLL_KD`].
    pub kd: f64,
}

impl Default for CascadeRollGains {
    fn default() -> Self {
        Self {
            kp: CASCADE_ROLL_KP,
            ki: CASCADE_ROLL_KI,
            kd: CASCADE_ROLL_KD,
        }
    }
}

/// The outer yaw-rate loop's gains (a PI trimming the roll target).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CascadeYawRateGains {
    /// Proportional gain [rad per rad/s]; default [`CASCADE_YAW_RATE_KP`].
    pub kp: f64,
    /// Integral gain [rad per rad]; default [`CASCADE_YAW_RATE_KI`].
    pub ki: f64,
}

impl Default for CascadeYawRateGains {
    fn default() -> Self {
        Self {
            kp: CASCADE_YAW_RATE_KP,
            ki: CASCADE_YAW_RATE_KI,
        }
    }
}

/// `[rider.cascade]`: the yaw-rate target held through the lean.
///
/// ```toml
/// [rider.cascade]
/// target = { kind = "ramp", t0_s = 1.0, t1_s = 11.0, from = 0.0, to = 0.5 }
/// roll = { kp = 100.0, ki = 0.0, kd = 0.0 }   # optional: the designed gains
/// yaw_rate = { kp = 0.0, ki = 1.0 }            # optional
/// sign = -1.0                                  # optional: counter-steering
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CascadeLoop {
    /// Yaw-rate target, positive turning right [rad/s].
    pub target: Profile,
    /// Inner roll loop [N m/rad, N m/(rad s), N m s/rad].
    #[serde(default)]
    pub roll: CascadeRollGains,
    /// Outer yaw-rate loop [rad per rad/s, rad per rad].
    #[serde(default)]
    pub yaw_rate: CascadeYawRateGains,
    /// +1 or −1, multiplying the inner loop's output [-]; default −1
    /// (counter-steering: to lean further right, steer left first).
    #[serde(default = "default_sign")]
    pub sign: f64,
}

/// Default sign of the cascade: counter-steering, as the paper's yaw-rate
/// loop's (`rider::DEFAULT_YAW_RATE_SIGN`): a positive steering torque first
/// steers right and the machine leans left, so to lean further right the
/// rider pushes the bar the other way [-].
pub const DEFAULT_CASCADE_SIGN: f64 = -1.0;

fn default_sign() -> f64 {
    DEFAULT_CASCADE_SIGN
}

impl CascadeLoop {
    /// A cascade with the designed gains following `target` [rad/s].
    pub fn designed(target: Profile) -> Self {
        Self {
            target,
            roll: CascadeRollGains::default(),
            yaw_rate: CascadeYawRateGains::default(),
            sign: DEFAULT_CASCADE_SIGN,
        }
    }

    /// Check the fields under `path` (e.g. `rider.cascade`); `other_steer`
    /// says whether the rider also has a yaw-rate or roll loop, which the
    /// cascade refuses: two loops would both command the steering torque
    /// from their own targets.
    pub(crate) fn check(
        &self,
        path: &str,
        k: &Checker,
        other_steer: bool,
    ) -> Result<(), ManoeuvreError> {
        if other_steer {
            return Err(k.fail(
                &format!("{path}.target"),
                self.target.value(0.0),
                "the cascade holds the yaw rate through the lean: remove rider.yaw_rate and \
                 rider.roll (each would command the steering torque too)",
            ));
        }
        self.target
            .check(&format!("{path}.target"), k, &ranges::YAW_RATE)?;
        for (name, x) in [
            ("roll.kp", self.roll.kp),
            ("roll.ki", self.roll.ki),
            ("roll.kd", self.roll.kd),
        ] {
            k.within(&format!("{path}.{name}"), x, &ranges::GAIN)?;
        }
        for (name, x) in [
            ("yaw_rate.kp", self.yaw_rate.kp),
            ("yaw_rate.ki", self.yaw_rate.ki),
        ] {
            k.within(&format!("{path}.{name}"), x, &ranges::ROLL_TRIM_GAIN)?;
        }
        if self.sign != 1.0 && self.sign != -1.0 {
            return Err(k.fail(&format!("{path}.sign"), self.sign, "must be +1 or -1"));
        }
        Ok(())
    }
}

/// The point-mass lean of a turn at speed `speed` [m/s] and yaw rate
/// `yaw_rate` [rad/s], atan(V ψ̇ / g) [rad].
pub fn point_mass_lean(speed: f64, yaw_rate: f64) -> f64 {
    (speed * yaw_rate / FEED_FORWARD_GRAVITY_MPS2).atan()
}

/// The cascade's state: the outer PI and the inner PID.
#[derive(Debug, Clone, PartialEq)]
pub struct Cascade {
    /// The loop as specified.
    pub spec: CascadeLoop,
    /// Outer loop: yaw-rate error → roll-target trim.
    pub outer: Pi,
    /// Inner loop: roll error → steering torque.
    pub inner: Pid,
}

impl Cascade {
    /// The cascade at rest (zero integrals).
    pub fn new(spec: &CascadeLoop) -> Self {
        Self {
            outer: Pi::new(spec.yaw_rate.kp, spec.yaw_rate.ki),
            inner: Pid::new(spec.roll.kp, spec.roll.ki, spec.roll.kd),
            spec: spec.clone(),
        }
    }

    /// The steering torque at time `t` [s] for the observed machine,
    /// advancing the integrals over `dt` [s] [N m]. The roll target is
    /// atan(V ψ̇_ref / g) at the measured speed plus the outer PI's trim; the
    /// roll-rate target is the feed-forward's backward difference over `dt`.
    pub fn steer_torque(&mut self, t: f64, obs: &Observation, dt: f64) -> f64 {
        let r = self.spec.target.value(t);
        let ff = point_mass_lean(obs.speed, r);
        let ff_prev = point_mass_lean(obs.speed, self.spec.target.value(t - dt));
        let trim = self.outer.update(r - obs.yaw_rate, dt);
        let e = ff + trim - obs.roll;
        let e_rate = (ff - ff_prev) / dt - obs.roll_rate;
        self.spec.sign * self.inner.update(e, e_rate, dt)
    }
}
