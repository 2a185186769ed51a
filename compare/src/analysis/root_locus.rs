//! The root locus of straight running of the symbolic model: weave, wobble
//! and capsize eigenvalues against speed (`symbolic::linearize::straight`).

use serde::{Deserialize, Serialize};
use symbolic::Model;
use symbolic::linearize::{self, Mode};

use crate::parallel::parallel_map;

/// One eigenvalue of straight running at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RootLocusPoint {
    /// Speed [m/s].
    pub speed_mps: f64,
    /// The mode's name.
    pub mode: Mode,
    /// Real part [1/s].
    pub re: f64,
    /// Imaginary part [rad/s].
    pub im: f64,
}

/// The modes drawn in the root locus, with their legend names.
pub const LOCUS_MODES: [(Mode, &str); 3] = [
    (Mode::Weave, "weave"),
    (Mode::Wobble, "wobble"),
    (Mode::Capsize, "capsize"),
];

/// Weave, wobble and capsize eigenvalues at each speed, and the speeds
/// where straight running could not be trimmed.
pub fn root_locus(model: &Model, speeds: &[f64]) -> (Vec<RootLocusPoint>, Vec<(f64, String)>) {
    let per_speed = parallel_map(speeds, |_, &v| {
        linearize::straight(model, v)
            .map_err(|e| e.to_string())
            .map(|l| {
                l.eigen
                    .iter()
                    .filter(|e| LOCUS_MODES.iter().any(|(m, _)| *m == e.mode))
                    .map(|e| RootLocusPoint {
                        speed_mps: v,
                        mode: e.mode,
                        re: e.re,
                        im: e.im,
                    })
                    .collect::<Vec<_>>()
            })
    });
    let mut points = Vec::new();
    let mut failures = Vec::new();
    for (v, r) in speeds.iter().zip(per_speed) {
        match r {
            Ok(p) => points.extend(p),
            Err(e) => failures.push((*v, e)),
        }
    }
    (points, failures)
}
