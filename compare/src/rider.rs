//! The paper's rider: PI controllers on speed (→ drive torque) and yaw rate
//! (→ steering torque), after Griffin & Popov, plus an optional roll PID,
//! all discrete-time at the control rate with forward-Euler integrals.

use symbolic::sim::Observation;

use crate::manoeuvre::{RiderSpec, RollLoop, SpeedLoop, YawRateLoop};

/// Paper's P1: speed-loop proportional gain [N m per m/s].
pub const PAPER_SPEED_KP: f64 = 2.0;
/// Paper's I1: speed-loop integral gain [N m per m].
pub const PAPER_SPEED_KI: f64 = 210.0;
/// Paper's P2: yaw-rate-loop proportional gain [N m per rad/s].
pub const PAPER_YAW_RATE_KP: f64 = 50.0;
/// Paper's I2: yaw-rate-loop integral gain [N m per rad].
pub const PAPER_YAW_RATE_KI: f64 = 150.0;

/// A discrete PI controller: u_k = kp e_k + ki I_k, I_{k+1} = I_k + e_k dt
/// (forward Euler, so the output at a tick uses the errors before it).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pi {
    /// Proportional gain [output unit per error unit].
    pub kp: f64,
    /// Integral gain [output unit per (error unit × s)].
    pub ki: f64,
    /// Integral of the error so far [error unit × s].
    pub integral: f64,
}

impl Pi {
    /// A PI with the given gains and a zero integral.
    pub fn new(kp: f64, ki: f64) -> Self {
        Self {
            kp,
            ki,
            integral: 0.0,
        }
    }

    /// Output for error `error` at this tick, then integrate it over `dt` [s].
    pub fn update(&mut self, error: f64, dt: f64) -> f64 {
        let out = self.kp * error + self.ki * self.integral;
        self.integral += error * dt;
        out
    }
}

/// A discrete PID controller: a [`Pi`] plus kd times the error rate, which
/// the caller supplies (from measured rates, not by differencing noise).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pid {
    /// The proportional and integral part.
    pub pi: Pi,
    /// Derivative gain [output unit per (error unit / s)].
    pub kd: f64,
}

impl Pid {
    /// A PID with the given gains and a zero integral.
    pub fn new(kp: f64, ki: f64, kd: f64) -> Self {
        Self {
            pi: Pi::new(kp, ki),
            kd,
        }
    }

    /// Output for `error` and its rate `error_rate` [error unit/s], then
    /// integrate the error over `dt` [s].
    pub fn update(&mut self, error: f64, error_rate: f64, dt: f64) -> f64 {
        self.pi.update(error, dt) + self.kd * error_rate
    }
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
        }
    }

    /// Preload the speed loop's integral so that it alone commands
    /// `torque_nm` [N m] (when the loop asks to start cruising).
    pub fn preload_drive(&mut self, torque_nm: f64) {
        if let Some((spec, pi)) = &mut self.speed
            && spec.start_cruising
            && pi.ki != 0.0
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
        cmd
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integral_is_exact_for_constant_error() {
        // Powers of two: every partial sum is exact in binary floating point.
        let (e, dt, n) = (0.25, 1.0 / 1024.0, 4096);
        let mut pi = Pi::new(3.0, 5.0);
        for k in 0..n {
            let out = pi.update(e, dt);
            assert_eq!(out, 3.0 * e + 5.0 * e * dt * k as f64);
        }
        assert_eq!(pi.integral, e * dt * n as f64);
        assert_eq!(pi.integral, 1.0);
    }

    #[test]
    fn pi_drives_first_order_plant_to_target_without_steady_error() {
        // Plant x' = -a x + b u (forward Euler at the control period), target r.
        let (a, b, r, dt) = (1.0, 0.5, 3.0, 1.0e-3);
        let mut pi = Pi::new(PAPER_SPEED_KP, 10.0);
        let mut x = 0.0;
        for _ in 0..40_000 {
            let u = pi.update(r - x, dt);
            x += dt * (-a * x + b * u);
        }
        assert!((r - x).abs() < 1e-9, "steady error {}", r - x);
        // The integral holds the whole steady input: u = a r / b.
        assert!((pi.ki * pi.integral - a * r / b).abs() < 1e-6);
    }

    #[test]
    fn pid_adds_derivative_term() {
        let mut pid = Pid::new(1.0, 0.0, 2.0);
        assert_eq!(pid.update(0.5, -0.25, 0.01), 0.0);
    }
}
