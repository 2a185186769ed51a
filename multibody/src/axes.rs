//! The one boundary between the paper's axes and the engine's.
//!
//! The paper (and every signal this crate reports) uses x forward, y right,
//! z down. Inside, rapier runs z-up: x forward, y left, z up. The two differ
//! by a half turn about x, a proper rotation, so the same map converts
//! points, directions, angular velocities, torques and (by congruence)
//! inertia tensors. Nothing else in the crate flips a sign for the axes.

use rapier3d_f64::math::{Matrix, Vector};

/// A 3-vector as plain data, paper axes unless said otherwise [any unit].
pub type V3 = [f64; 3];
/// A 3×3 tensor as plain data, row-major, paper axes [any unit].
pub type M3 = [[f64; 3]; 3];

/// A paper-axes vector (x forward, y right, z down) in engine axes [same unit].
#[inline]
pub fn to_engine(p: [f64; 3]) -> Vector {
    Vector::new(p[0], -p[1], -p[2])
}

/// An engine-axes vector in paper axes (x forward, y right, z down) [same unit].
#[inline]
pub fn to_paper(v: Vector) -> [f64; 3] {
    [v.x, -v.y, -v.z]
}

/// A symmetric tensor (inertia [kg m²]) given in paper axes, in engine axes.
pub fn tensor_to_engine(m: [[f64; 3]; 3]) -> Matrix {
    let s = [1.0, -1.0, -1.0];
    let e = |i: usize, j: usize| m[i][j] * s[i] * s[j];
    Matrix::from_cols(
        Vector::new(e(0, 0), e(1, 0), e(2, 0)),
        Vector::new(e(0, 1), e(1, 1), e(2, 1)),
        Vector::new(e(0, 2), e(1, 2), e(2, 2)),
    )
}

/// Upward unit vector of the engine world (the road normal on flat ground).
pub const UP: Vector = Vector::Z;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_handedness() {
        let p = [1.0, 2.0, 3.0];
        assert_eq!(to_paper(to_engine(p)), p);
        // x × y = z holds in both frames: the map is a proper rotation.
        let x = to_engine([1.0, 0.0, 0.0]);
        let y = to_engine([0.0, 1.0, 0.0]);
        assert_eq!(to_paper(x.cross(y)), [0.0, 0.0, 1.0]);
        // Down in the paper is minus up in the engine.
        assert_eq!(to_engine([0.0, 0.0, 1.0]), -UP);
    }
}
