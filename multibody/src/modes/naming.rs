//! Names of the modes from their eigenvectors: the lateral (mirror-odd)
//! modes as the symbolic model names them (wobble, weave, capsize), the
//! in-plane ones by the motion that dominates (bounce, pitch, wheel hop,
//! suspension, wheel spin, longitudinal), tire-lag modes as relaxation.

use rapier3d_f64::na::{Complex, DMatrix, DVector};

use crate::modes::mode::Mode;
use crate::modes::state::{Component, StateLayout};

/// Oscillatory lateral modes above this frequency with steer dominating
/// are wobble [Hz] (as the symbolic model).
pub const WOBBLE_MIN_HZ: f64 = 4.0;
/// Real modes faster than this are wheel-spin or other fast modes [1/s]
/// (as the symbolic model).
pub const FAST_REAL: f64 = 20.0;
/// A mode is tire lag when its relaxed slips exceed this many times the
/// mechanical motion of the same plane (the slips a mechanical mode drives
/// are of the order of its angles) [-].
pub const LAG_DOMINANCE: f64 = 3.0;
/// Imaginary parts below this count as a real eigenvalue [rad/s].
pub const REAL_TOLERANCE: f64 = 1e-6;

/// What a mode moves, made comparable across units.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Participation {
    /// Roll angle [rad].
    pub roll: f64,
    /// Steer angle [rad].
    pub steer: f64,
    /// Lateral and yaw motion (v / V, yaw angle) [-].
    pub sideslip: f64,
    /// Lateral tire lag (relaxed tan α) [-].
    pub lateral_lag: f64,
    /// Height of the main frame over the reference length [-].
    pub bounce: f64,
    /// Pitch angle [rad].
    pub pitch: f64,
    /// Suspension travel over the reference length [-].
    pub suspension: f64,
    /// Forward speed over the speed [-].
    pub longitudinal: f64,
    /// Wheel spin rates as slips (R θ̇ / V) [-].
    pub spin: f64,
    /// Longitudinal tire lag (relaxed λ) [-].
    pub longitudinal_lag: f64,
}

impl Participation {
    fn lateral(&self) -> f64 {
        self.roll
            .max(self.steer)
            .max(self.sideslip)
            .max(self.lateral_lag)
    }
    fn in_plane(&self) -> f64 {
        self.bounce
            .max(self.pitch)
            .max(self.suspension)
            .max(self.longitudinal)
            .max(self.spin)
            .max(self.longitudinal_lag)
    }
}

/// Reference lengths and speed of the weighting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights {
    /// Speed of the operating point [m/s].
    pub speed: f64,
    /// Length that turns heights and travels into angles (half the wheelbase) [m].
    pub length: f64,
    /// Rear wheel radius [m].
    pub radius: f64,
    /// Swingarm lever: wheel travel per swingarm radian [m].
    pub swingarm_length: f64,
}

/// Eigenvector of the step-map Jacobian `phi` at its eigenvalue `mu`, by
/// inverse iteration.
pub fn eigenvector(phi: &DMatrix<f64>, mu: Complex<f64>) -> DVector<Complex<f64>> {
    let n = phi.nrows();
    let shift = mu + Complex::new(1e-10 * (1.0 + mu.norm()), 0.0);
    let m = phi.map(|x| Complex::new(x, 0.0)) - DMatrix::<Complex<f64>>::identity(n, n) * shift;
    let lu = m.lu();
    let mut x = DVector::from_element(n, Complex::new(1.0, 0.0));
    for _ in 0..3 {
        if let Some(y) = lu.solve(&x) {
            let norm = y.norm();
            if norm > 0.0 && norm.is_finite() {
                x = y / Complex::new(norm, 0.0);
            }
        }
    }
    x
}

/// Participation of an eigenvector `x` of continuous eigenvalue `lambda`.
pub fn participation(
    layout: &StateLayout,
    x: &DVector<Complex<f64>>,
    lambda: Complex<f64>,
    w: &Weights,
) -> Participation {
    use Component::*;
    let ln = lambda.norm().max(1e-9);
    let v = w.speed.max(1e-9);
    let mut p = Participation::default();
    for (c, xi) in layout.components.iter().zip(x.iter()) {
        let a = xi.norm();
        let (slot, value) = match c {
            Roll => (&mut p.roll, a),
            RollRate => (&mut p.roll, a / ln),
            Steer => (&mut p.steer, a),
            SteerRate => (&mut p.steer, a / ln),
            V => (&mut p.sideslip, a / v),
            YawRate => (&mut p.sideslip, a / ln),
            RearTanAlpha | FrontTanAlpha => (&mut p.lateral_lag, a),
            Height => (&mut p.bounce, a / w.length),
            W => (&mut p.bounce, a / ln / w.length),
            Pitch => (&mut p.pitch, a),
            PitchRate => (&mut p.pitch, a / ln),
            Fork => (&mut p.suspension, a / w.length),
            ForkRate => (&mut p.suspension, a / ln / w.length),
            Swingarm => (&mut p.suspension, a * w.swingarm_length / w.length),
            SwingarmRate => (&mut p.suspension, a * w.swingarm_length / ln / w.length),
            U => (&mut p.longitudinal, a / v),
            RearSpin | FrontSpin => (&mut p.spin, a * w.radius / v),
            RearLambda | FrontLambda => (&mut p.longitudinal_lag, a),
        };
        *slot = slot.max(value);
    }
    p
}

/// Name every eigenvalue (one per conjugate pair, im ≥ 0).
pub fn name_modes(raw: &[(Complex<f64>, Participation)]) -> Vec<Mode> {
    let mut modes = vec![Mode::Other; raw.len()];
    let hz = |l: &Complex<f64>| l.im / (2.0 * std::f64::consts::PI);
    let oscillatory = |l: &Complex<f64>| l.im > REAL_TOLERANCE;
    let lateral = |p: &Participation| p.lateral() >= p.in_plane();
    let lag_led = |p: &Participation| {
        let lateral = p.roll.max(p.steer).max(p.sideslip);
        let in_plane = p
            .bounce
            .max(p.pitch)
            .max(p.suspension)
            .max(p.spin)
            .max(p.longitudinal);
        p.lateral_lag > LAG_DOMINANCE * lateral || p.longitudinal_lag > LAG_DOMINANCE * in_plane
    };
    // Tire lag first: a mode the relaxed slips dominate.
    for (i, (_, p)) in raw.iter().enumerate() {
        if lag_led(p) {
            modes[i] = Mode::Relaxation;
        }
    }
    let free = |i: usize, modes: &[Mode]| modes[i] == Mode::Other;
    // Lateral: wobble the fastest steer-led oscillation above WOBBLE_MIN_HZ,
    // weave the slowest other oscillation, capsize the slow roll-led real mode.
    let wobble = raw
        .iter()
        .enumerate()
        .filter(|(i, (l, p))| {
            free(*i, &modes) && lateral(p) && oscillatory(l) && hz(l) >= WOBBLE_MIN_HZ
        })
        .filter(|(_, (_, p))| p.steer > p.roll)
        .max_by(|a, b| a.1.0.im.total_cmp(&b.1.0.im))
        .map(|(i, _)| i);
    if let Some(i) = wobble {
        modes[i] = Mode::Wobble;
    }
    let weave = raw
        .iter()
        .enumerate()
        .filter(|(i, (l, p))| free(*i, &modes) && lateral(p) && oscillatory(l))
        .min_by(|a, b| a.1.0.im.total_cmp(&b.1.0.im))
        .map(|(i, _)| i);
    if let Some(i) = weave {
        modes[i] = Mode::Weave;
    }
    let capsize = raw
        .iter()
        .enumerate()
        .filter(|(i, (l, p))| {
            free(*i, &modes)
                && lateral(p)
                && !oscillatory(l)
                && l.re.abs() < FAST_REAL
                && p.roll >= p.steer
        })
        .max_by(|a, b| a.1.1.roll.total_cmp(&b.1.1.roll))
        .map(|(i, _)| i);
    if let Some(i) = capsize {
        modes[i] = Mode::Capsize;
    }
    // In-plane: by the dominant motion.
    for (i, (l, p)) in raw.iter().enumerate() {
        if !free(i, &modes) || lateral(p) {
            continue;
        }
        let body = p.bounce.max(p.pitch);
        modes[i] = if p.spin >= body.max(p.suspension).max(p.longitudinal) {
            if l.re.abs() >= FAST_REAL {
                Mode::WheelSpin
            } else {
                Mode::Longitudinal
            }
        } else if p.longitudinal >= body.max(p.suspension) {
            Mode::Longitudinal
        } else if p.suspension > body {
            if oscillatory(l) {
                Mode::WheelHop
            } else {
                Mode::Suspension
            }
        } else if p.bounce >= p.pitch {
            Mode::Bounce
        } else {
            Mode::Pitch
        };
    }
    modes
}
