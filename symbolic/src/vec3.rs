//! Minimal 3-vector and 3×3 matrix algebra over any scalar.

use vehicle::Scalar;

/// A 3-vector (components in a named frame, documented where used).
pub type V3<S> = [S; 3];
/// A 3×3 matrix, row-major; as a rotation its columns are the frame's axes.
pub type M3<S> = [[S; 3]; 3];

#[inline]
pub fn zero<S: Scalar>() -> V3<S> {
    [S::zero(); 3]
}
#[inline]
pub fn add<S: Scalar>(a: V3<S>, b: V3<S>) -> V3<S> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
#[inline]
pub fn sub<S: Scalar>(a: V3<S>, b: V3<S>) -> V3<S> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
#[inline]
pub fn scale<S: Scalar>(a: V3<S>, k: S) -> V3<S> {
    [a[0] * k, a[1] * k, a[2] * k]
}
#[inline]
pub fn dot<S: Scalar>(a: V3<S>, b: V3<S>) -> S {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
#[inline]
pub fn cross<S: Scalar>(a: V3<S>, b: V3<S>) -> V3<S> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
#[inline]
pub fn norm<S: Scalar>(a: V3<S>) -> S {
    dot(a, a).sqrt()
}
/// M v.
#[inline]
pub fn mul<S: Scalar>(m: &M3<S>, v: V3<S>) -> V3<S> {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}
/// Mᵀ v: components of v in the frame whose axes are M's columns.
#[inline]
pub fn mul_t<S: Scalar>(m: &M3<S>, v: V3<S>) -> V3<S> {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}
/// A B.
#[inline]
pub fn matmul<S: Scalar>(a: &M3<S>, b: &M3<S>) -> M3<S> {
    let mut r = [[S::zero(); 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    r
}
/// Column `j` of M: the j-th axis of the frame M maps from.
#[inline]
pub fn col<S: Scalar>(m: &M3<S>, j: usize) -> V3<S> {
    [m[0][j], m[1][j], m[2][j]]
}
/// Right-handed rotation about x by an angle with sine `s`, cosine `c`.
#[inline]
pub fn rot_x<S: Scalar>(s: S, c: S) -> M3<S> {
    let (o, z) = (S::one(), S::zero());
    [[o, z, z], [z, c, -s], [z, s, c]]
}
/// Right-handed rotation about y.
#[inline]
pub fn rot_y<S: Scalar>(s: S, c: S) -> M3<S> {
    let (o, z) = (S::one(), S::zero());
    [[c, z, s], [z, o, z], [-s, z, c]]
}
/// Right-handed rotation about z.
#[inline]
pub fn rot_z<S: Scalar>(s: S, c: S) -> M3<S> {
    let (o, z) = (S::one(), S::zero());
    [[c, -s, z], [s, c, z], [z, z, o]]
}
/// Bilinear form aᵀ I b with a symmetric constant matrix.
#[inline]
pub fn bilinear<S: Scalar>(i: &[[f64; 3]; 3], a: V3<S>, b: V3<S>) -> S {
    let ib = [
        b[0] * i[0][0] + b[1] * i[0][1] + b[2] * i[0][2],
        b[0] * i[1][0] + b[1] * i[1][1] + b[2] * i[1][2],
        b[0] * i[2][0] + b[1] * i[2][1] + b[2] * i[2][2],
    ];
    dot(a, ib)
}
/// Lift a constant vector into the scalar type.
#[inline]
pub fn lift<S: Scalar>(v: [f64; 3]) -> V3<S> {
    [S::from(v[0]), S::from(v[1]), S::from(v[2])]
}
/// Real parts.
#[inline]
pub fn re<S: Scalar>(v: V3<S>) -> [f64; 3] {
    [v[0].re(), v[1].re(), v[2].re()]
}
