//! The paper's rider: PI controllers on speed (→ drive torque) and yaw rate
//! (→ steering torque), after Griffin & Popov, plus an optional roll PID or
//! the cascaded yaw-rate loop ([`crate::scenario::cascade`]), all
//! discrete-time at the control rate with forward-Euler integrals; and
//! the rider's part of a manoeuvre file ([`RiderSpec`], `[rider.*]`), whose
//! drive split and traction control live in [`crate::scenario::drive_control`].

use serde::{Deserialize, Serialize};

use crate::observation::Observation;
use crate::scenario::cascade::{Cascade, CascadeLoop};
use crate::scenario::distribution::DistributionSpec;
pub use crate::scenario::pid::{Pi, Pid};
use crate::scenario::profile::Profile;
use crate::scenario::traction::TractionSpec;

/// Paper's P1: speed-loop proportional gain [N m per m/s].
pub const PAPER_SPEED_KP: f64 = 2.0;
/// Paper's I1: speed-loop integral gain [N m per m].
pub const PAPER_SPEED_KI: f64 = 210.0;
/// Paper's P2: yaw-rate-loop proportional gain [N m per rad/s].
pub const PAPER_YAW_RATE_KP: f64 = 50.0;
/// Paper's I2: yaw-rate-loop integral gain [N m per rad].
pub const PAPER_YAW_RATE_KI: f64 = 150.0;

/// Default sign of the yaw-rate loop: counter-steering. A positive steering
/// torque first steers right, but the machine then leans left and turns
/// left, so to raise the yaw rate the loop pushes the bar the other way [-].
pub const DEFAULT_YAW_RATE_SIGN: f64 = -1.0;

/// The rider's closed loops; each absent loop is off.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RiderSpec {
    /// Speed → total drive torque (paper's P1, I1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<SpeedLoop>,
    /// Yaw rate → steering torque (paper's P2, I2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub yaw_rate: Option<YawRateLoop>,
    /// Roll → steering torque (PID; not in the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roll: Option<RollLoop>,
    /// Yaw rate → roll target → steering torque (the cascaded rider; not in
    /// the paper; [`crate::scenario::cascade`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cascade: Option<CascadeLoop>,
    /// How the total drive torque is split (absent: the fixed ξ).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distribution: Option<DistributionSpec>,
    /// Traction control and lock prevention (absent: off).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub traction: Option<TractionSpec>,
}

/// PI loop from the horizontal speed error to the total drive torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedLoop {
    /// Speed target [m/s].
    pub target: Profile,
    /// Proportional gain [N m per m/s]; default the paper's P1.
    #[serde(default = "default_speed_kp")]
    pub kp: f64,
    /// Integral gain [N m per m]; default the paper's I1.
    #[serde(default = "default_speed_ki")]
    pub ki: f64,
    /// Start cruising: preload the integral with the drive torque that holds
    /// the initial speed in straight running, as a rider already riding at
    /// that speed would (default true). Without it, the paper's gains give a
    /// speed loop damped at ζ ≈ 0.02 on the default machine, and a run rings
    /// for a minute while the integral winds up from zero.
    #[serde(default = "default_true")]
    pub start_cruising: bool,
}

fn default_true() -> bool {
    true
}

/// PI loop from the yaw-rate error to the steering torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct YawRateLoop {
    /// Yaw-rate target, positive turning right [rad/s].
    pub target: Profile,
    /// Proportional gain [N m per rad/s]; default the paper's P2.
    #[serde(default = "default_yaw_rate_kp")]
    pub kp: f64,
    /// Integral gain [N m per rad]; default the paper's I2.
    #[serde(default = "default_yaw_rate_ki")]
    pub ki: f64,
    /// +1 or −1, multiplying the PI output [-]; default −1 (counter-steering,
    /// see [`DEFAULT_YAW_RATE_SIGN`]).
    #[serde(default = "default_yaw_rate_sign")]
    pub sign: f64,
}

/// PID loop from the roll error to the steering torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollLoop {
    /// Roll target, positive leaning right [rad].
    pub target: Profile,
    /// Proportional gain [N m/rad].
    pub kp: f64,
    /// Integral gain [N m/(rad s)].
    pub ki: f64,
    /// Derivative gain [N m s/rad].
    pub kd: f64,
}

fn default_yaw_rate_sign() -> f64 {
    DEFAULT_YAW_RATE_SIGN
}

fn default_speed_kp() -> f64 {
    PAPER_SPEED_KP
}

fn default_speed_ki() -> f64 {
    PAPER_SPEED_KI
}

fn default_yaw_rate_kp() -> f64 {
    PAPER_YAW_RATE_KP
}

fn default_yaw_rate_ki() -> f64 {
    PAPER_YAW_RATE_KI
}

/// What the rider applies at one tick.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RiderCommand {
    /// Total drive torque, to be split between the wheels [N m].
    pub drive_torque_nm: f64,
    /// Steering torque, positive steering right [N m].
    pub steer_torque_nm: f64,
}

/// The rider's loops with their state. A loop absent from the manoeuvre
/// contributes nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct Rider {
    /// Speed loop spec and its PI state.
    pub speed: Option<(SpeedLoop, Pi)>,
    /// Yaw-rate loop spec and its PI state.
    pub yaw_rate: Option<(YawRateLoop, Pi)>,
    /// Roll loop spec and its PID state.
    pub roll: Option<(RollLoop, Pid)>,
    /// The cascaded yaw-rate loop and its state.
    pub cascade: Option<Cascade>,
}

impl Rider {
    /// A rider at rest (zero integrals) following `spec`.
    pub fn new(spec: &RiderSpec) -> Self {
        Self {
            speed: spec.speed.clone().map(|s| {
                let pi = Pi::new(s.kp, s.ki);
                (s, pi)
            }),
            yaw_rate: spec.yaw_rate.clone().map(|y| {
                let pi = Pi::new(y.kp, y.ki);
                (y, pi)
            }),
            roll: spec.roll.clone().map(|r| {
                let pid = Pid::new(r.kp, r.ki, r.kd);
                (r, pid)
            }),
            cascade: spec.cascade.as_ref().map(Cascade::new),
        }
    }

    /// True when the rider has a speed loop that starts cruising (one that
    /// [`Rider::preload_drive`] preloads).
    pub fn cruises(&self) -> bool {
        self.speed
            .as_ref()
            .is_some_and(|(spec, pi)| spec.start_cruising && pi.ki != 0.0)
    }

    /// Preload the speed loop's integral so that it alone commands
    /// `torque_nm` [N m] (when the loop asks to start cruising).
    pub fn preload_drive(&mut self, torque_nm: f64) {
        if self.cruises()
            && let Some((_, pi)) = &mut self.speed
        {
            pi.integral = torque_nm / pi.ki;
        }
    }

    /// The command at time `t` [s] for the observed machine, advancing the
    /// integrals over the control period `dt` [s].
    ///
    /// Speed is the horizontal speed of A; the yaw-rate output is multiplied
    /// by the loop's sign; the roll error rate is the target's backward
    /// difference over `dt` minus the measured roll rate.
    pub fn command(&mut self, t: f64, obs: &Observation, dt: f64) -> RiderCommand {
        let mut cmd = RiderCommand::default();
        if let Some((spec, pi)) = &mut self.speed {
            cmd.drive_torque_nm += pi.update(spec.target.value(t) - obs.speed, dt);
        }
        if let Some((spec, pi)) = &mut self.yaw_rate {
            let e = spec.target.value(t) - obs.yaw_rate;
            cmd.steer_torque_nm += spec.sign * pi.update(e, dt);
        }
        if let Some((spec, pid)) = &mut self.roll {
            let target = spec.target.value(t);
            let target_rate = (target - spec.target.value(t - dt)) / dt;
            let e = target - obs.roll;
            cmd.steer_torque_nm += pid.update(e, target_rate - obs.roll_rate, dt);
        }
        if let Some(c) = &mut self.cascade {
            cmd.steer_torque_nm += c.steer_torque(t, obs, dt);
        }
        cmd
    }
}
