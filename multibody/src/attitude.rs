//! Attitude of a body in the paper's angles: yaw ψ, roll φ, pitch μ of
//! R = Rz(ψ) Rx(φ) Ry(μ) (paper axes), and the angle rates from an angular
//! velocity. Pure geometry on an engine rotation, used by the failure checks,
//! the observation and the modal state.

use rapier3d_f64::math::Rotation;

use crate::axes::{to_engine, to_paper};

/// Paper rotation matrix (columns: body axes in paper world axes) of an
/// engine rotation whose body axes coincide with the world's at build.
fn paper_matrix(r: Rotation) -> [[f64; 3]; 3] {
    let cols = [
        to_paper(r * to_engine([1.0, 0.0, 0.0])),
        to_paper(r * to_engine([0.0, 1.0, 0.0])),
        to_paper(r * to_engine([0.0, 0.0, 1.0])),
    ];
    let mut m = [[0.0; 3]; 3];
    for (j, c) in cols.iter().enumerate() {
        for i in 0..3 {
            m[i][j] = c[i];
        }
    }
    m
}

/// Yaw ψ, roll φ, pitch μ of R = Rz(ψ) Rx(φ) Ry(μ) (paper axes) [rad].
pub(crate) fn attitude(r: Rotation) -> (f64, f64, f64) {
    let m = paper_matrix(r);
    let roll = m[2][1].clamp(-1.0, 1.0).asin();
    let yaw = (-m[0][1]).atan2(m[1][1]);
    let pitch = (-m[2][0]).atan2(m[2][2]);
    (yaw, roll, pitch)
}

/// Roll φ of a main-frame rotation [rad]: the paper's x1-axis component of
/// the body's y axis, sin φ = R₂₁ (paper axes).
pub(crate) fn roll_of(r: Rotation) -> f64 {
    attitude(r).1
}

/// (ψ̇, φ̇, μ̇) [rad/s] from the angular velocity ω (paper axes) [rad/s] =
/// ψ̇ z + φ̇ x1 + μ̇ y2, at yaw `yaw` and roll `roll` [rad].
pub(crate) fn attitude_rates(yaw: f64, roll: f64, w: [f64; 3]) -> (f64, f64, f64) {
    let (sy, cy) = yaw.sin_cos();
    let (sr, cr) = roll.sin_cos();
    let cols = [[0.0, 0.0, 1.0], [cy, sy, 0.0], [-sy * cr, cy * cr, sr]];
    let det = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
            + c[0] * (a[1] * b[2] - a[2] * b[1])
    };
    let d = det(cols[0], cols[1], cols[2]);
    (
        det(w, cols[1], cols[2]) / d,
        det(cols[0], w, cols[2]) / d,
        det(cols[0], cols[1], w) / d,
    )
}
