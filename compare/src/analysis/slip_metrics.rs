//! The slip regime's numbers of one run (issue 17, item 6), from its
//! samples alone: per tire the peak |λ|, the time past the traction
//! control's slip target, the friction use (peak, time above
//! [`FRICTION_USE_HIGH`]) and the slip energy; the speed gained and
//! the time and distance to a target speed; the deviation from the
//! intended line. The series functions are pure and tested by hand.

use serde::{Deserialize, Serialize};

use crate::analysis::awd::{MIN_CURVATURE_SPEED_MPS, slip_power_w};
use crate::observation::WheelSignals;
use crate::run::Sample;
use crate::scenario::manoeuvre::Manoeuvre;

/// Friction use above which a tire is called near its limit [-]: the
/// issue's 0.9 of the friction ellipse's peak.
pub const FRICTION_USE_HIGH: f64 = 0.9;
/// Half-width of a traction control's target band, relative to its
/// target: a wheel is within its band while −λ*_brake (1 + this) ≤ λ ≤
/// λ* (1 + this) [-]. A PI holds the slip at λ* with no steady error, so
/// a band with no width would count a wheel sitting on its target as past
/// it; 0.2 of the default λ* = 0.1 is the 0.02 acceptance band of the
/// fixture tests (`compare/tests/traction_control.rs`), which the
/// controller's ripple at the 1 kHz tick stays inside.
pub const SLIP_BAND_REL: f64 = 0.2;
/// Least μ Z for which a friction use is defined [N]: a tire off the
/// ground (or on a friction-free road) transmits nothing and counts 0.
pub const MIN_GRIP_N: f64 = 1.0;

/// One tire's slip-regime numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WheelSlipMetrics {
    /// Largest |λ| [-].
    pub peak_abs_lambda: f64,
    /// Time outside the traction control's target band, λ > λ* (1 + b) or
    /// λ < −λ*_brake (1 + b) with b = [`SLIP_BAND_REL`] [s]; null when the
    /// manoeuvre has no traction control.
    pub time_above_target_s: Option<f64>,
    /// Largest friction use, the ellipse norm of [`friction_use`] [-].
    pub friction_use_peak: f64,
    /// Time with friction use above [`FRICTION_USE_HIGH`] [s].
    pub friction_use_time_high_s: f64,
    /// Energy dissipated by the tire's slip, ∫ (X λ + Y tan α)|V| dt
    /// (`analysis::awd::slip_power_w`, ≥ 0 when the tire resists its slip) [J].
    pub slip_energy_j: f64,
}

/// How far the run left its intended line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "line", rename_all = "snake_case")]
pub enum PathDeviation {
    /// No yaw-rate loop: the intended line is the start's heading; the
    /// largest lateral offset from it [m].
    Straight {
        /// Largest |offset| from the initial line [m].
        peak_lateral_offset_m: f64,
    },
    /// A yaw-rate loop: the intended turn has curvature ψ̇*(t)/V; the
    /// largest |ψ̇/V − ψ̇*/V| after the target's last change [1/m].
    Turn {
        /// Largest |curvature error| once the target is steady [1/m].
        peak_curvature_error_1pm: f64,
        /// The intended curvature at the end, ψ̇*/V [1/m].
        final_target_curvature_1pm: f64,
    },
}

/// The slip regime's numbers of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlipMetrics {
    /// Rear tire.
    pub rear: WheelSlipMetrics,
    /// Front tire.
    pub front: WheelSlipMetrics,
    /// Speed at the end minus speed at the start [m/s].
    pub speed_gained_mps: f64,
    /// The declared target speed (`expected.target_speed_mps`) [m/s]; null
    /// when the manoeuvre states none.
    pub target_speed_mps: Option<f64>,
    /// Time from the start until the speed first reaches the target [s];
    /// null without a target or when it is never reached.
    pub time_to_target_s: Option<f64>,
    /// Distance travelled (∫ V dt) until then [m].
    pub distance_to_target_m: Option<f64>,
    /// Deviation from the intended line.
    pub path: PathDeviation,
}

/// Time during which a piecewise-linear signal `v(t)` lies above `c`
/// [s]: exact for straight lines between the samples (a crossing inside
/// an interval is found by interpolation).
pub fn time_above(t: &[f64], v: &[f64], c: f64) -> f64 {
    t.windows(2)
        .zip(v.windows(2))
        .map(|(t, v)| {
            let dt = t[1] - t[0];
            let (a, b) = (v[0] - c, v[1] - c);
            match (a > 0.0, b > 0.0) {
                (true, true) => dt,
                (false, false) => 0.0,
                (true, false) => dt * a / (a - b),
                (false, true) => dt * b / (b - a),
            }
        })
        .sum()
}

/// The first time a piecewise-linear `v(t)` reaches `c` from below, with
/// the distance ∫ s dt travelled until then (trapezoid, the last interval
/// cut at the crossing with `s` interpolated) [s, m]; `None` if never.
pub fn first_reach(t: &[f64], v: &[f64], s: &[f64], c: f64) -> Option<(f64, f64)> {
    if *v.first()? >= c {
        return Some((*t.first()?, 0.0));
    }
    let mut dist = 0.0;
    for i in 1..t.len().min(v.len()).min(s.len()) {
        let dt = t[i] - t[i - 1];
        if v[i] >= c {
            let f = (c - v[i - 1]) / (v[i] - v[i - 1]);
            let s_at = s[i - 1] + f * (s[i] - s[i - 1]);
            return Some((t[i - 1] + f * dt, dist + 0.5 * f * dt * (s[i - 1] + s_at)));
        }
        dist += 0.5 * dt * (s[i - 1] + s[i]);
    }
    None
}

/// Trapezoidal integral of a sampled signal [unit · s].
pub fn integral(t: &[f64], v: &[f64]) -> f64 {
    t.windows(2)
        .zip(v.windows(2))
        .map(|(t, v)| 0.5 * (t[1] - t[0]) * (v[0] + v[1]))
        .sum()
}

/// A tire's peak force coefficients, Dx/Zo and Dy/Zo: its friction
/// ellipse's half-axes per unit load on a road of μ = 1 [-]. Both tire
/// laws hold (X, Y) inside μ (Z/Zo)(Dx, Dy) (`vehicle::friction_ellipse`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PeakCoefficients {
    /// Dx / Zo [-].
    pub x: f64,
    /// Dy / Zo [-].
    pub y: f64,
}

impl PeakCoefficients {
    /// Of a tire's parameters.
    pub fn of(t: &vehicle::TireParams) -> Self {
        Self {
            x: t.dx / t.nominal_load,
            y: t.dy / t.nominal_load,
        }
    }

    /// Of a perfectly rough tire (Dx = Dy = Zo): friction use becomes
    /// the issue's √(X² + Y²)/(μ Z).
    pub const UNIT: Self = Self { x: 1.0, y: 1.0 };
}

/// A tire's friction use: the norm of (X, Y) in its friction ellipse,
/// √((X/(μ Z cx))² + (Y/(μ Z cy))²) with `peak` = (cx, cy) [-]; 1 on the
/// ellipse. With [`PeakCoefficients::UNIT`] it is √(X² + Y²)/(μ Z). 0 where
/// μ Z < [`MIN_GRIP_N`] (off the ground).
pub fn friction_use(w: &WheelSignals, peak: PeakCoefficients) -> f64 {
    let grip = w.mu * w.fz;
    if grip < MIN_GRIP_N {
        0.0
    } else {
        (w.fx / (grip * peak.x)).hypot(w.fy / (grip * peak.y))
    }
}

/// Offset of `(x, y)` from the line through `(x0, y0)` with heading `yaw0`,
/// positive to the right (paper axes: y to the right of x) [m].
pub fn lateral_offset(x0: f64, y0: f64, yaw0: f64, x: f64, y: f64) -> f64 {
    -(x - x0) * yaw0.sin() + (y - y0) * yaw0.cos()
}

/// One tire's numbers; `targets` are (λ*, λ*_brake) when a traction
/// control is on, `power` the tire's slip power at each sample [W].
fn wheel(
    t: &[f64],
    w: &[WheelSignals],
    power: &[f64],
    targets: Option<(f64, f64)>,
    peak: PeakCoefficients,
) -> WheelSlipMetrics {
    let lambda: Vec<f64> = w.iter().map(|w| w.lambda).collect();
    let used: Vec<f64> = w.iter().map(|w| friction_use(w, peak)).collect();
    let time_above_target_s = targets.map(|(drive, brake)| {
        let neg: Vec<f64> = lambda.iter().map(|l| -l).collect();
        let k = 1.0 + SLIP_BAND_REL;
        time_above(t, &lambda, drive * k) + time_above(t, &neg, brake * k)
    });
    WheelSlipMetrics {
        peak_abs_lambda: lambda.iter().map(|l| l.abs()).fold(0.0, f64::max),
        time_above_target_s,
        friction_use_peak: used.iter().copied().fold(0.0, f64::max),
        friction_use_time_high_s: time_above(t, &used, FRICTION_USE_HIGH),
        slip_energy_j: integral(t, power),
    }
}

/// The slip regime's numbers of a run of `m`, the tires' peak
/// coefficients (rear, front) given; `None` without samples.
pub fn slip_metrics(
    m: &Manoeuvre,
    samples: &[Sample],
    peaks: [PeakCoefficients; 2],
) -> Option<SlipMetrics> {
    let first = samples.first()?.observation;
    let last = samples.last()?.observation;
    let t: Vec<f64> = samples.iter().map(|s| s.t_s).collect();
    let obs: Vec<_> = samples.iter().map(|s| s.observation).collect();
    let power: Vec<[f64; 2]> = obs.iter().map(slip_power_w).collect();
    let traction = m.rider.traction.as_ref();
    let rear: Vec<WheelSignals> = obs.iter().map(|o| o.rear).collect();
    let front: Vec<WheelSignals> = obs.iter().map(|o| o.front).collect();
    let rear_p: Vec<f64> = power.iter().map(|p| p[0]).collect();
    let front_p: Vec<f64> = power.iter().map(|p| p[1]).collect();
    let speed: Vec<f64> = obs.iter().map(|o| o.speed).collect();
    let target_speed_mps = m.expected.as_ref().and_then(|e| e.target_speed_mps);
    let reach = target_speed_mps.and_then(|c| first_reach(&t, &speed, &speed, c));
    let path = match &m.rider.yaw_rate {
        None => PathDeviation::Straight {
            peak_lateral_offset_m: obs
                .iter()
                .map(|o| lateral_offset(first.x, first.y, first.yaw, o.x, o.y).abs())
                .fold(0.0, f64::max),
        },
        Some(y) => {
            let steady_from = y.target.last_change_s().unwrap_or(0.0);
            let curvature = |o: &crate::observation::Observation, r: f64| {
                (o.speed >= MIN_CURVATURE_SPEED_MPS).then(|| r / o.speed)
            };
            PathDeviation::Turn {
                peak_curvature_error_1pm: obs
                    .iter()
                    .filter(|o| o.t >= steady_from)
                    .filter_map(|o| {
                        Some((curvature(o, o.yaw_rate)? - curvature(o, y.target.value(o.t))?).abs())
                    })
                    .fold(0.0, f64::max),
                final_target_curvature_1pm: curvature(&last, y.target.value(last.t)).unwrap_or(0.0),
            }
        }
    };
    Some(SlipMetrics {
        rear: wheel(
            &t,
            &rear,
            &rear_p,
            traction.map(|x| x.targets(false)),
            peaks[0],
        ),
        front: wheel(
            &t,
            &front,
            &front_p,
            traction.map(|x| x.targets(true)),
            peaks[1],
        ),
        speed_gained_mps: last.speed - first.speed,
        target_speed_mps,
        time_to_target_s: reach.map(|r| r.0),
        distance_to_target_m: reach.map(|r| r.1),
        path,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: hand areas of a triangle wave 0 → 2 → 0 over 2 s
    /// (above 1 for 1 s, above 1.5 for 0.5 s) and a crossing at a third of
    /// an interval. Bug caught: a crossing counted as a whole interval, the
    /// sign of the interpolation, a threshold compared with ≥ at a vertex.
    #[test]
    fn time_above_is_exact_for_piecewise_lines() {
        let t = [0.0, 1.0, 2.0];
        let v = [0.0, 2.0, 0.0];
        assert_eq!(time_above(&t, &v, 1.0), 1.0);
        assert_eq!(time_above(&t, &v, 1.5), 0.5);
        assert_eq!(time_above(&t, &v, 2.0), 0.0);
        assert_eq!(time_above(&[0.0, 3.0], &[0.0, 3.0], 1.0), 2.0);
        assert_eq!(time_above(&[0.0, 3.0], &[3.0, 0.0], 2.0), 1.0);
    }

    /// Reference: a speed ramp 10 → 14 m/s over 0–2 s reaches 12 m/s at
    /// t = 1 s after ∫ = 11 m (trapezoid 10..12 over 1 s), computed by
    /// hand. Bug caught: the distance of the whole last interval, the
    /// crossing time of the sample after it, a start above the target not
    /// reported as reached at once.
    #[test]
    fn first_reach_interpolates_time_and_distance() {
        let t = [0.0, 0.5, 2.0];
        let v = [10.0, 11.0, 14.0];
        let (tr, d) = first_reach(&t, &v, &v, 12.0).unwrap();
        assert!((tr - 1.0).abs() < 1e-12, "{tr}");
        assert!((d - 11.0).abs() < 1e-12, "{d}");
        assert_eq!(first_reach(&t, &v, &v, 15.0), None);
        assert_eq!(first_reach(&t, &v, &v, 9.0), Some((0.0, 0.0)));
    }

    /// Reference: a 3-4-5 triangle: X = 300, Y = 400 on μ Z = 0.5 × 1000
    /// uses 500 / 500 = 1 with unit coefficients; with cx = 0.6, cy = 0.8
    /// it is √(1² + 1²); off the ground it is 0, not infinite. Bug caught:
    /// μ left out, X alone, the half-axes swapped, a division by a zero load.
    #[test]
    fn friction_use_is_the_ellipse_norm_over_mu_z() {
        let w = WheelSignals {
            fx: 300.0,
            fy: -400.0,
            fz: 1000.0,
            mu: 0.5,
            ..Default::default()
        };
        assert_eq!(friction_use(&w, PeakCoefficients::UNIT), 1.0);
        let p = PeakCoefficients { x: 0.6, y: 0.8 };
        assert!((friction_use(&w, p) - 2f64.sqrt()).abs() < 1e-12);
        let air = WheelSignals { fz: 0.0, ..w };
        assert_eq!(friction_use(&air, p), 0.0);
    }

    /// Reference: plane geometry: a point 1 m ahead and 2 m right of the
    /// start on heading 0 is 2 m right; on heading π/2 (along +y) the point
    /// (−2, 1) is 2 m right. Bug caught: sin and cos swapped, the sign.
    #[test]
    fn lateral_offset_of_the_initial_line() {
        assert!((lateral_offset(0.0, 0.0, 0.0, 1.0, 2.0) - 2.0).abs() < 1e-12);
        let h = std::f64::consts::FRAC_PI_2;
        assert!((lateral_offset(0.0, 0.0, h, -2.0, 1.0) - 2.0).abs() < 1e-12);
    }

    /// Reference: a constant slip power of 100 W over 2 s is 200 J; a
    /// trapezoid of 0 → 10 over 1 s is 5. Bug caught: a rectangle rule,
    /// a factor of the sample count.
    #[test]
    fn integral_is_the_trapezoid() {
        assert_eq!(integral(&[0.0, 1.0, 2.0], &[100.0, 100.0, 100.0]), 200.0);
        assert_eq!(integral(&[0.0, 1.0], &[0.0, 10.0]), 5.0);
    }
}
