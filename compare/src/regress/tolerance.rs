//! Per-metric tolerances of the regression gate, chosen by the unit suffix
//! of a metric's name.

use serde::{Deserialize, Serialize};

/// Separator of the parts of a metric name.
pub const SEP: char = '/';

/// A tolerance: absolute (in the metric's unit) and relative [-].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tolerance {
    /// Absolute tolerance [metric unit].
    pub abs: f64,
    /// Relative tolerance [-].
    pub rel: f64,
}

/// Relative tolerance of every metric [-]: far above round-off, far below
/// any modelling change worth noticing.
pub const REL_TOL: f64 = 1.0e-6;

/// Tolerances by metric-name suffix (first match wins); the absolute part
/// is in the suffix's unit and covers values that should be zero.
pub const TOLERANCES: &[(&str, Tolerance)] = &[
    (
        "_rad",
        Tolerance {
            abs: 1.0e-9,
            rel: REL_TOL,
        },
    ),
    (
        "_radps",
        Tolerance {
            abs: 1.0e-9,
            rel: REL_TOL,
        },
    ),
    (
        "_1pm",
        Tolerance {
            abs: 1.0e-12,
            rel: REL_TOL,
        },
    ),
    (
        "_mps",
        Tolerance {
            abs: 1.0e-9,
            rel: REL_TOL,
        },
    ),
    (
        "_m",
        Tolerance {
            abs: 1.0e-6,
            rel: REL_TOL,
        },
    ),
    (
        "_nm",
        Tolerance {
            abs: 1.0e-6,
            rel: REL_TOL,
        },
    ),
    (
        "_n",
        Tolerance {
            abs: 1.0e-6,
            rel: REL_TOL,
        },
    ),
    (
        "_w",
        Tolerance {
            abs: 1.0e-6,
            rel: REL_TOL,
        },
    ),
    (
        "_j",
        Tolerance {
            abs: 1.0e-6,
            rel: REL_TOL,
        },
    ),
    (
        "_s",
        Tolerance {
            abs: 1.0e-9,
            rel: 0.0,
        },
    ),
    (
        "_ratio",
        Tolerance {
            abs: 1.0e-9,
            rel: REL_TOL,
        },
    ),
];
/// Tolerance of dimensionless metrics without a listed suffix (slips,
/// ratios, counts) [-].
pub const DEFAULT_TOLERANCE: Tolerance = Tolerance {
    abs: 1.0e-9,
    rel: REL_TOL,
};

/// The tolerance of a metric: by the unit suffix of the last part of its
/// name that has one (e.g. `balances/force_n/mean` goes by `force_n`).
pub fn tolerance_for(name: &str) -> Tolerance {
    name.rsplit(SEP)
        .find_map(|part| {
            TOLERANCES
                .iter()
                .find(|(suffix, _)| part.ends_with(suffix))
                .map(|(_, t)| *t)
        })
        .unwrap_or(DEFAULT_TOLERANCE)
}
