//! The rider's discrete controllers: a PI and a PID at the control rate
//! with forward-Euler integrals (the paper's rider loops, Griffin & Popov).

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

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's P1 [N m per m/s] (`rider::PAPER_SPEED_KP`).
    const KP: f64 = 2.0;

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
        let mut pi = Pi::new(KP, 10.0);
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
