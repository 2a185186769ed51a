//! Model against model in the slip regime: the errors of the speed and of
//! each wheel's slip λ, candidate − reference, on the reference's sample
//! times within the span both runs cover (the candidate interpolated). A
//! straight run has no roll or steer to compare; its speed and slips are
//! what the models can disagree on.

use serde::{Deserialize, Serialize};

use crate::analysis::comparison::interpolate;
use crate::run::Sample;

/// RMS and largest |error| of one signal [signal unit].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErrorStat {
    /// Root mean square of the error [signal unit].
    pub rms: f64,
    /// Largest |error| [signal unit].
    pub max_abs: f64,
}

/// The slip regime's errors of one candidate run against a reference run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlipErrors {
    /// End of the common span [s].
    pub t1_s: f64,
    /// Speed V [m/s].
    pub speed_mps: ErrorStat,
    /// Rear practical slip λr [-].
    pub rear_lambda: ErrorStat,
    /// Front practical slip λf [-].
    pub front_lambda: ErrorStat,
}

/// RMS and max |e| of the errors `e`; `None` when empty.
pub fn error_stat(e: &[f64]) -> Option<ErrorStat> {
    (!e.is_empty()).then(|| ErrorStat {
        rms: (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt(),
        max_abs: e.iter().map(|x| x.abs()).fold(0.0, f64::max),
    })
}

/// The errors of `candidate` against `reference` at the reference's
/// samples up to the earlier of the two runs' ends; `None` when the
/// span holds no sample.
pub fn slip_errors(reference: &[Sample], candidate: &[Sample]) -> Option<SlipErrors> {
    let t1_s = reference.last()?.t_s.min(candidate.last()?.t_s);
    let ct: Vec<f64> = candidate.iter().map(|s| s.t_s).collect();
    let series = |f: fn(&Sample) -> f64| -> Vec<f64> {
        let cv: Vec<f64> = candidate.iter().map(f).collect();
        reference
            .iter()
            .filter(|s| s.t_s <= t1_s)
            .map(|s| interpolate(&ct, &cv, s.t_s) - f(s))
            .collect()
    };
    Some(SlipErrors {
        t1_s,
        speed_mps: error_stat(&series(|s| s.observation.speed))?,
        rear_lambda: error_stat(&series(|s| s.observation.rear.lambda))?,
        front_lambda: error_stat(&series(|s| s.observation.front.lambda))?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: errors 3 and −4 have RMS √(25/2) and max 4, by hand.
    /// Bug caught: a mean of |e| for the RMS, the sign lost in max.
    #[test]
    fn error_stat_by_hand() {
        let s = error_stat(&[3.0, -4.0]).unwrap();
        assert!((s.rms - 12.5f64.sqrt()).abs() < 1e-12);
        assert_eq!(s.max_abs, 4.0);
        assert_eq!(error_stat(&[]), None);
    }
}
