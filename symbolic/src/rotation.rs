//! The three elementary rotations of the frame chain (x forward, y right,
//! z down), as nalgebra matrices whose columns are the rotated frame's axes.

use nalgebra::Matrix3;
use vehicle::Scalar;

/// Right-handed rotation about x by an angle with sine `s`, cosine `c`.
#[inline]
pub fn rot_x<S: Scalar>(s: S, c: S) -> Matrix3<S> {
    let (o, z) = (S::one(), S::zero());
    Matrix3::new(o, z, z, z, c, -s, z, s, c)
}
/// Right-handed rotation about y.
#[inline]
pub fn rot_y<S: Scalar>(s: S, c: S) -> Matrix3<S> {
    let (o, z) = (S::one(), S::zero());
    Matrix3::new(c, z, s, z, o, z, -s, z, c)
}
/// Right-handed rotation about z.
#[inline]
pub fn rot_z<S: Scalar>(s: S, c: S) -> Matrix3<S> {
    let (o, z) = (S::one(), S::zero());
    Matrix3::new(c, -s, z, s, c, z, z, z, o)
}
