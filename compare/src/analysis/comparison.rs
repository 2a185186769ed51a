//! Two runs of one manoeuvre side by side: both resampled on a common time
//! base, then the errors of the candidate against the reference for roll,
//! steer, yaw rate and the vertical loads, and the deviation of the paths.
//!
//! The common time base is the overlap of the two runs at the coarser of
//! their two sample periods, t_k = t0 + k·h (never accumulated); both runs
//! are linearly interpolated on it. An error is candidate − reference; a
//! normalized error divides by the peak |value| of the reference signal over
//! the common base.

use serde::{Deserialize, Serialize};

use crate::run::Sample;

/// Relative slack on the end of the common time base, in sample periods [-]:
/// keeps the last common instant when round-off puts it a hair past the end.
const END_SLACK: f64 = 1.0e-9;

/// Why two runs could not be compared.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ComparisonError {
    /// A run has fewer than two samples.
    #[error("run `{run}` has {samples} samples: at least 2 are needed to compare")]
    TooShort {
        /// Which run.
        run: String,
        /// How many samples it has [-].
        samples: usize,
    },
    /// A run's times are not finite and strictly increasing.
    #[error("run `{run}`: sample times must be finite and strictly increasing (at index {index})")]
    BadTimes {
        /// Which run.
        run: String,
        /// First offending index [-].
        index: usize,
    },
    /// The runs do not overlap in time.
    #[error("runs `{reference}` and `{candidate}` do not overlap in time")]
    NoOverlap {
        /// The reference run.
        reference: String,
        /// The candidate run.
        candidate: String,
    },
}

/// The signals compared, one vector per signal, on one time base.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Times [s].
    pub t_s: Vec<f64>,
    /// Position of A, inertial x (forward at the start) [m].
    pub x_m: Vec<f64>,
    /// Position of A, inertial y (right at the start) [m].
    pub y_m: Vec<f64>,
    /// Yaw ψ [rad].
    pub yaw_rad: Vec<f64>,
    /// Roll φ, positive leaning right [rad].
    pub roll_rad: Vec<f64>,
    /// Steer δ, positive turning right [rad].
    pub steer_rad: Vec<f64>,
    /// Yaw rate ψ̇ [rad/s].
    pub yaw_rate_radps: Vec<f64>,
    /// Horizontal speed of A [m/s].
    pub speed_mps: Vec<f64>,
    /// Rear vertical load [N].
    pub fz_rear_n: Vec<f64>,
    /// Front vertical load [N].
    pub fz_front_n: Vec<f64>,
}

/// A reader of one signal from a sample.
type Reader = fn(&Sample) -> f64;
/// A field of a trace.
type Field = fn(&mut Trace) -> &mut Vec<f64>;

/// Every signal of a trace (but time): how to read it and where it goes.
const SIGNALS: [(Reader, Field); 9] = [
    (|s| s.observation.x, |t| &mut t.x_m),
    (|s| s.observation.y, |t| &mut t.y_m),
    (|s| s.observation.yaw, |t| &mut t.yaw_rad),
    (|s| s.observation.roll, |t| &mut t.roll_rad),
    (|s| s.observation.steer, |t| &mut t.steer_rad),
    (|s| s.observation.yaw_rate, |t| &mut t.yaw_rate_radps),
    (|s| s.observation.speed, |t| &mut t.speed_mps),
    (|s| s.observation.rear.fz, |t| &mut t.fz_rear_n),
    (|s| s.observation.front.fz, |t| &mut t.fz_front_n),
];

impl Trace {
    /// The signals of `samples` at their own times.
    pub fn from_samples(samples: &[Sample]) -> Self {
        let mut t = Trace {
            t_s: samples.iter().map(|s| s.t_s).collect(),
            ..Trace::default()
        };
        for (read, field) in SIGNALS {
            *field(&mut t) = samples.iter().map(read).collect();
        }
        t
    }

    /// Number of instants [-].
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// Whether the trace has no instant.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// The trace linearly interpolated at `times` [s] (held outside its span).
    pub fn resample(&self, times: &[f64]) -> Trace {
        let at = |v: &[f64]| -> Vec<f64> {
            times
                .iter()
                .map(|&t| interpolate(&self.t_s, v, t))
                .collect()
        };
        Trace {
            t_s: times.to_vec(),
            x_m: at(&self.x_m),
            y_m: at(&self.y_m),
            yaw_rad: at(&self.yaw_rad),
            roll_rad: at(&self.roll_rad),
            steer_rad: at(&self.steer_rad),
            yaw_rate_radps: at(&self.yaw_rate_radps),
            speed_mps: at(&self.speed_mps),
            fz_rear_n: at(&self.fz_rear_n),
            fz_front_n: at(&self.fz_front_n),
        }
    }
}

/// Linear interpolation of (ts, vs) at t, held at the ends; NaN when empty.
pub fn interpolate(ts: &[f64], vs: &[f64], t: f64) -> f64 {
    let n = ts.len().min(vs.len());
    if n == 0 {
        return f64::NAN;
    }
    let i = ts[..n].partition_point(|&x| x <= t);
    if i == 0 {
        vs[0]
    } else if i == n {
        vs[n - 1]
    } else {
        let (t0, t1, v0, v1) = (ts[i - 1], ts[i], vs[i - 1], vs[i]);
        if t == t0 {
            v0
        } else {
            v0 + (v1 - v0) * ((t - t0) / (t1 - t0))
        }
    }
}

/// Check that `ts` holds at least two finite, strictly increasing times.
fn check_times(run: &str, ts: &[f64]) -> Result<(), ComparisonError> {
    if ts.len() < 2 {
        return Err(ComparisonError::TooShort {
            run: run.to_string(),
            samples: ts.len(),
        });
    }
    for (i, t) in ts.iter().enumerate() {
        if !t.is_finite() || (i > 0 && *t <= ts[i - 1]) {
            return Err(ComparisonError::BadTimes {
                run: run.to_string(),
                index: i,
            });
        }
    }
    Ok(())
}

/// Mean sample period of increasing times with at least two entries [s].
fn mean_period(ts: &[f64]) -> f64 {
    (ts[ts.len() - 1] - ts[0]) / (ts.len() - 1) as f64
}

/// The common time base of two runs' times [s]: their overlap, at the
/// coarser of the two mean sample periods, t_k = t0 + k·h.
pub fn common_time_base(
    reference: (&str, &[f64]),
    candidate: (&str, &[f64]),
) -> Result<Vec<f64>, ComparisonError> {
    let (rn, rt) = reference;
    let (cn, ct) = candidate;
    check_times(rn, rt)?;
    check_times(cn, ct)?;
    let t0 = rt[0].max(ct[0]);
    let t1 = rt[rt.len() - 1].min(ct[ct.len() - 1]);
    if t1 <= t0 {
        return Err(ComparisonError::NoOverlap {
            reference: rn.to_string(),
            candidate: cn.to_string(),
        });
    }
    let h = mean_period(rt).max(mean_period(ct));
    let n = ((t1 - t0) / h + END_SLACK).floor() as usize;
    Ok((0..=n).map(|k| t0 + k as f64 * h).collect())
}

/// Errors of one signal, candidate − reference, over the common base.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SignalError {
    /// Root mean square of the error [signal unit].
    pub rms: f64,
    /// Largest |error| [signal unit].
    pub max_abs: f64,
    /// Peak |value| of the reference signal [signal unit].
    pub reference_peak: f64,
    /// RMS over the reference peak; `None` when the peak is zero [-].
    pub rms_normalized: Option<f64>,
    /// Largest |error| over the reference peak; `None` when the peak is zero [-].
    pub max_normalized: Option<f64>,
}

/// The error metrics of `candidate` against `reference` (same length, at
/// least one value).
pub fn signal_error(reference: &[f64], candidate: &[f64]) -> SignalError {
    let n = reference.len().min(candidate.len());
    let (mut sum_sq, mut max_abs, mut peak) = (0.0_f64, 0.0_f64, 0.0_f64);
    for (r, c) in reference[..n].iter().zip(&candidate[..n]) {
        let e = c - r;
        sum_sq += e * e;
        max_abs = max_abs.max(e.abs());
        peak = peak.max(r.abs());
    }
    let rms = if n == 0 {
        0.0
    } else {
        (sum_sq / n as f64).sqrt()
    };
    let norm = |x: f64| (peak > 0.0).then(|| x / peak);
    SignalError {
        rms,
        max_abs,
        reference_peak: peak,
        rms_normalized: norm(rms),
        max_normalized: norm(max_abs),
    }
}

/// Deviation of the candidate's path from the reference's at equal time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrajectoryError {
    /// Largest distance between the positions of A [m].
    pub max_distance_m: f64,
    /// Distance at the last common instant [m].
    pub final_distance_m: f64,
    /// Largest |heading difference|, wrapped to [−π, π] [rad].
    pub max_heading_diff_rad: f64,
    /// Heading difference candidate − reference at the last common
    /// instant, wrapped to (−π, π] [rad].
    pub final_heading_diff_rad: f64,
}

/// `a` wrapped to (−π, π] [rad].
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = a - TAU * (a / TAU).round();
    if w <= -PI { w + TAU } else { w }
}

/// The errors at one instant of the common base, candidate − reference.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorPoint {
    /// Time [s].
    pub t_s: f64,
    /// Roll error [rad].
    pub roll_rad: f64,
    /// Steer error [rad].
    pub steer_rad: f64,
    /// Yaw-rate error [rad/s].
    pub yaw_rate_radps: f64,
    /// Distance between the positions of A [m].
    pub distance_m: f64,
    /// Heading difference, wrapped [rad].
    pub heading_rad: f64,
    /// Rear vertical load error [N].
    pub fz_rear_n: f64,
    /// Front vertical load error [N].
    pub fz_front_n: f64,
}

/// Every metric of one candidate model against the reference model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// Name of the reference run (e.g. the model name).
    pub reference: String,
    /// Name of the candidate run.
    pub candidate: String,
    /// Start of the common time base [s].
    pub t0_s: f64,
    /// End of the common time base [s].
    pub t1_s: f64,
    /// Instants of the common time base [-].
    pub points: usize,
    /// Roll errors [rad].
    pub roll: SignalError,
    /// Steer errors [rad].
    pub steer: SignalError,
    /// Yaw-rate errors [rad/s].
    pub yaw_rate: SignalError,
    /// Rear vertical load errors [N].
    pub fz_rear: SignalError,
    /// Front vertical load errors [N].
    pub fz_front: SignalError,
    /// Path deviation.
    pub trajectory: TrajectoryError,
}

/// Compare two runs, each named and given by its samples: the metrics and
/// the error at every instant of the common time base.
pub fn compare(
    reference: (&str, &[Sample]),
    candidate: (&str, &[Sample]),
) -> Result<(Comparison, Vec<ErrorPoint>), ComparisonError> {
    compare_traces(
        (reference.0, &Trace::from_samples(reference.1)),
        (candidate.0, &Trace::from_samples(candidate.1)),
    )
}

/// [`compare`] on traces.
pub fn compare_traces(
    reference: (&str, &Trace),
    candidate: (&str, &Trace),
) -> Result<(Comparison, Vec<ErrorPoint>), ComparisonError> {
    let (rn, rt) = reference;
    let (cn, ct) = candidate;
    let base = common_time_base((rn, &rt.t_s), (cn, &ct.t_s))?;
    let r = rt.resample(&base);
    let c = ct.resample(&base);
    let points: Vec<ErrorPoint> = (0..base.len())
        .map(|k| ErrorPoint {
            t_s: base[k],
            roll_rad: c.roll_rad[k] - r.roll_rad[k],
            steer_rad: c.steer_rad[k] - r.steer_rad[k],
            yaw_rate_radps: c.yaw_rate_radps[k] - r.yaw_rate_radps[k],
            distance_m: (c.x_m[k] - r.x_m[k]).hypot(c.y_m[k] - r.y_m[k]),
            heading_rad: wrap_angle(c.yaw_rad[k] - r.yaw_rad[k]),
            fz_rear_n: c.fz_rear_n[k] - r.fz_rear_n[k],
            fz_front_n: c.fz_front_n[k] - r.fz_front_n[k],
        })
        .collect();
    // The base has at least one instant: the overlap is not empty.
    let last = points[points.len() - 1];
    let trajectory = TrajectoryError {
        max_distance_m: points.iter().map(|p| p.distance_m).fold(0.0, f64::max),
        final_distance_m: last.distance_m,
        max_heading_diff_rad: points
            .iter()
            .map(|p| p.heading_rad.abs())
            .fold(0.0, f64::max),
        final_heading_diff_rad: last.heading_rad,
    };
    let comparison = Comparison {
        reference: rn.to_string(),
        candidate: cn.to_string(),
        t0_s: base[0],
        t1_s: base[base.len() - 1],
        points: base.len(),
        roll: signal_error(&r.roll_rad, &c.roll_rad),
        steer: signal_error(&r.steer_rad, &c.steer_rad),
        yaw_rate: signal_error(&r.yaw_rate_radps, &c.yaw_rate_radps),
        fz_rear: signal_error(&r.fz_rear_n, &c.fz_rear_n),
        fz_front: signal_error(&r.fz_front_n, &c.fz_front_n),
        trajectory,
    };
    Ok((comparison, points))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_keeps_the_half_open_interval() {
        use std::f64::consts::PI;
        assert_eq!(wrap_angle(0.5), 0.5);
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
        assert!((wrap_angle(3.0 - (-3.0)) - (6.0 - 2.0 * PI)).abs() < 1e-15);
    }

    #[test]
    fn interpolation_holds_at_the_ends() {
        let ts = [0.0, 1.0, 2.0];
        let vs = [0.0, 2.0, 6.0];
        assert_eq!(interpolate(&ts, &vs, -1.0), 0.0);
        assert_eq!(interpolate(&ts, &vs, 0.5), 1.0);
        assert_eq!(interpolate(&ts, &vs, 1.5), 4.0);
        assert_eq!(interpolate(&ts, &vs, 2.0), 6.0);
        assert_eq!(interpolate(&ts, &vs, 9.0), 6.0);
        assert!(interpolate(&[], &[], 0.0).is_nan());
    }
}
