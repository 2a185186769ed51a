//! Why a full-machine turn of the roll sweep failed (issue 19), measured so
//! that the report names a reason instead of a bare status: the friction the
//! steady turn needs (the toroidal trim's tire forces against each tire's
//! friction ellipse) and whether the roll oscillated with a growing swing
//! before the failure (the closed loop not holding the turn).

use serde::{Deserialize, Serialize};
use symbolic::trim::Trim;
use vehicle::{TireParams, Vehicle};

use crate::run::{RunResult, Sample};

/// Length of the two roll windows compared [s]: a few periods of the
/// ≈ 1.5 Hz oscillation the paper's rider excites at large lean.
pub const WINDOW_S: f64 = 2.0;
/// Gap between the end of the earlier window and the start of the last
/// window, the last ending at the failure [s].
pub const WINDOW_GAP_S: f64 = 2.0;
/// Growth of the detrended roll swing, last window over the earlier one,
/// from which the oscillation counts as growing [-].
pub const GROWING_RATIO: f64 = 2.0;
/// Smallest detrended roll swing of the last window that counts as an
/// oscillation [rad] (0.5°).
pub const MIN_SWING_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Friction use of the steady turn from which grip counts as the limit [-]:
/// the turn needs nine tenths of a tire's friction ellipse or more.
pub const GRIP_LIMIT_USE: f64 = 0.9;

/// What the measurements say.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LossCause {
    /// The steady turn needs [`GRIP_LIMIT_USE`] of a tire's grip or more.
    Grip,
    /// Grip suffices, and the roll oscillated with a growing swing up to
    /// the failure: the rider's closed loop does not hold the turn.
    ClosedLoop,
    /// Neither measurement decides.
    Undetermined,
}

/// The measurements behind a failed full-machine row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LossDiagnosis {
    /// The run's status word (e.g. `tire_lost`).
    pub status: String,
    /// When it failed [s].
    pub failure_t_s: Option<f64>,
    /// Largest friction use of the two tires at the toroidal trim of the
    /// same turn, √((X/Xp)² + (Y/Yp)²) with the peaks Xp = (Z/Zo) Dx,
    /// Yp = (Z/Zo) Dy; `None` without the trim [-].
    pub friction_use: Option<f64>,
    /// Roll swing (peak to peak about the window's linear trend) of the
    /// earlier window [rad].
    pub swing_before_rad: Option<f64>,
    /// The same in the window ending at the failure [rad].
    pub swing_last_rad: Option<f64>,
    /// Frequency of the roll oscillation in the last window, from the
    /// crossings of its trend (0 without two) [Hz].
    pub frequency_hz: Option<f64>,
    /// The verdict.
    pub cause: LossCause,
}

/// A tire's friction use √((X/Xp)² + (Y/Yp)²) at load Z [-].
fn use_of(p: &TireParams, fx: f64, fy: f64, fz: f64) -> f64 {
    let ratio = fz / p.nominal_load;
    (fx / (ratio * p.dx)).hypot(fy / (ratio * p.dy))
}

/// The larger friction use of the two tires at `trim` [-].
pub fn trim_friction_use(vehicle: &Vehicle, trim: &Trim) -> f64 {
    let t = &vehicle.tires;
    let r = use_of(&t.rear, trim.rear.fx, trim.rear.fy, trim.rear.fz);
    let f = use_of(&t.front, trim.front.fx, trim.front.fy, trim.front.fz);
    r.max(f)
}

/// Swing about the linear trend and oscillation frequency of the roll
/// over samples in [t0, t1]; `None` with fewer than three samples.
fn detrended(samples: &[Sample], t0: f64, t1: f64) -> Option<(f64, f64)> {
    let pts: Vec<(f64, f64)> = samples
        .iter()
        .filter(|s| s.t_s >= t0 && s.t_s <= t1)
        .map(|s| (s.t_s, s.observation.roll))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (mt, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), (t, y)| (a + t / n, b + y / n));
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| {
        (a + (t - mt) * (y - my), b + (t - mt) * (t - mt))
    });
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let rest: Vec<f64> = pts.iter().map(|(t, y)| y - my - slope * (t - mt)).collect();
    let lo = rest.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = rest.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    // Trend crossings, linearly interpolated: k + 1 of them span k half periods.
    let crossings: Vec<f64> = (1..rest.len())
        .filter(|&i| (rest[i - 1] < 0.0) != (rest[i] < 0.0))
        .map(|i| {
            let (t0, t1) = (pts[i - 1].0, pts[i].0);
            t0 + (t1 - t0) * rest[i - 1] / (rest[i - 1] - rest[i])
        })
        .collect();
    let frequency = match (crossings.first(), crossings.last()) {
        (Some(a), Some(b)) if b > a => (crossings.len() - 1) as f64 / (2.0 * (b - a)),
        _ => 0.0,
    };
    Some((hi - lo, frequency))
}

/// The diagnosis of a failed run `result`; `friction_use` is the steady
/// turn's ([`trim_friction_use`]), `None` when the trim failed too.
pub fn diagnose(result: &RunResult, friction_use: Option<f64>) -> LossDiagnosis {
    diagnose_samples(
        &result.samples,
        &result.status,
        result.failure_time_s,
        result.failure_time_s.unwrap_or(result.sim_time_s),
        friction_use,
    )
}

/// [`diagnose`] on the samples of a run with status `status` that ended at
/// `end_s` [s] (failed at `failure_t_s`).
fn diagnose_samples(
    samples: &[Sample],
    status: &str,
    failure_t_s: Option<f64>,
    end_s: f64,
    friction_use: Option<f64>,
) -> LossDiagnosis {
    let last = detrended(samples, end_s - WINDOW_S, end_s);
    let before_end = end_s - WINDOW_S - WINDOW_GAP_S;
    let before = detrended(samples, before_end - WINDOW_S, before_end);
    let growing = match (before, last) {
        (Some((b, _)), Some((l, _))) => l >= MIN_SWING_RAD && l >= GROWING_RATIO * b,
        _ => false,
    };
    let cause = match friction_use {
        Some(u) if u >= GRIP_LIMIT_USE => LossCause::Grip,
        Some(_) if growing => LossCause::ClosedLoop,
        _ => LossCause::Undetermined,
    };
    LossDiagnosis {
        status: status.to_string(),
        failure_t_s,
        friction_use,
        swing_before_rad: before.map(|b| b.0),
        swing_last_rad: last.map(|l| l.0),
        frequency_hz: last.map(|l| l.1),
        cause,
    }
}

impl LossDiagnosis {
    /// One sentence for the report, e.g. "tire_lost at 20.10 s: the roll
    /// swing grew from 0.41° to 9.7° at 1.5 Hz, the steady turn needs 0.52
    /// of the friction ellipse: the rider's closed loop does not hold it".
    pub fn sentence(&self) -> String {
        let at = self
            .failure_t_s
            .map_or(String::new(), |t| format!(" at {t:.2} s"));
        let deg =
            |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{:.2}°", v.to_degrees()));
        let swing = format!(
            "the roll swing went from {} to {} at {}",
            deg(self.swing_before_rad),
            deg(self.swing_last_rad),
            self.frequency_hz
                .map_or("—".to_string(), |f| format!("{f:.1} Hz"))
        );
        let grip = self
            .friction_use
            .map_or("no trim gives the friction it needs".to_string(), |u| {
                format!("the steady turn needs {u:.2} of the friction ellipse")
            });
        let verdict = match self.cause {
            LossCause::Grip => "grip is the limit",
            LossCause::ClosedLoop => {
                "grip is not the limit: the rider's closed loop does not hold this turn"
            }
            LossCause::Undetermined => "the cause is undetermined",
        };
        format!("{}{at}: {swing}; {grip}; {verdict}", self.status)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observation::Observation;

    fn samples(roll: impl Fn(f64) -> f64, t_end: f64) -> Vec<Sample> {
        (0..=(t_end * 100.0) as usize)
            .map(|k| {
                let t = k as f64 / 100.0;
                Sample {
                    t_s: t,
                    observation: Observation {
                        t,
                        x: 0.0,
                        y: 0.0,
                        yaw: 0.0,
                        roll: roll(t),
                        steer: 0.0,
                        speed: 0.0,
                        u: 0.0,
                        v: 0.0,
                        yaw_rate: 0.0,
                        roll_rate: 0.0,
                        steer_rate: 0.0,
                        rear: Default::default(),
                        front: Default::default(),
                        drive_power: 0.0,
                    },
                    inputs: Default::default(),
                    state: None,
                }
            })
            .collect()
    }

    fn run_of(roll: impl Fn(f64) -> f64, t_end: f64, friction_use: f64) -> LossDiagnosis {
        let s = samples(roll, t_end);
        diagnose_samples(&s, "tire_lost", Some(t_end), t_end, Some(friction_use))
    }

    /// Reference: a roll ramp with a growing 1.5 Hz oscillation, e^{0.5 t}
    /// (as the full machine at 30°), is a growing swing at 1.5 Hz; the
    /// same ramp without it is no oscillation (the trend is removed); a
    /// turn needing 0.95 of the grip is grip-limited whatever the roll does.
    /// Bug caught: the ramp itself counted as a swing, the growth taken the
    /// wrong way round, or grip never named.
    #[test]
    fn a_growing_oscillation_is_the_closed_loop_and_a_ramp_is_not() {
        let f = 1.5;
        let osc =
            |t: f64| 0.01 * t + 1e-3 * (0.5 * t).exp() * (std::f64::consts::TAU * f * t).sin();
        let d = run_of(osc, 12.0, 0.5);
        assert_eq!(d.cause, LossCause::ClosedLoop, "{d:?}");
        // The linear trend fitted to a growing swing shifts its crossings:
        // 1.56 Hz measured, a 0.1 Hz bound (a crossing counted twice or
        // missed would be 0.25 Hz off).
        assert!((d.frequency_hz.unwrap() - f).abs() < 0.1, "{d:?}");
        let ramp = run_of(|t| 0.05 * t, 12.0, 0.5);
        assert_eq!(ramp.cause, LossCause::Undetermined, "{ramp:?}");
        assert!(ramp.swing_last_rad.unwrap() < 1e-9, "{ramp:?}");
        let grip = run_of(|t| 0.05 * t, 12.0, 0.95);
        assert_eq!(grip.cause, LossCause::Grip);
    }
}
