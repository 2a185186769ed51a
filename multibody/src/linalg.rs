//! Small fixed-size algebra on plain arrays, for quantities in the paper's
//! axes before they cross [`crate::axes`] into the engine.

/// A 3-vector [any unit].
pub type V3 = [f64; 3];
/// A 3×3 matrix, row-major [any unit].
pub type M3 = [[f64; 3]; 3];

/// a + b.
pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
/// a − b.
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
/// s a.
pub fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
/// a · b.
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
/// Entry-wise A + B.
pub fn madd(a: M3, b: M3) -> M3 {
    let mut r = a;
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x += b[i][j];
        }
    }
    r
}
/// Entry-wise A − B.
pub fn msub(a: M3, b: M3) -> M3 {
    madd(a, mscale(b, -1.0))
}
/// s A.
pub fn mscale(a: M3, s: f64) -> M3 {
    a.map(|row| row.map(|x| x * s))
}
/// A B.
pub fn mmul(a: M3, b: M3) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}
/// Aᵀ.
pub fn transpose(a: M3) -> M3 {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = a[j][i];
        }
    }
    r
}
/// R A Rᵀ: a tensor given in axes whose directions are R's columns, in the reference axes.
pub fn rotate_tensor(r: M3, a: M3) -> M3 {
    mmul(mmul(r, a), transpose(r))
}
/// diag(x, y, z).
pub fn diag(x: f64, y: f64, z: f64) -> M3 {
    [[x, 0.0, 0.0], [0.0, y, 0.0], [0.0, 0.0, z]]
}
/// Parallel-axis term m (|d|² E − d dᵀ) of a point mass m at offset d [kg m²].
pub fn parallel_axis(m: f64, d: V3) -> M3 {
    let d2 = dot(d, d);
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, x) in row.iter_mut().enumerate() {
            *x = m * (if i == j { d2 } else { 0.0 } - d[i] * d[j]);
        }
    }
    r
}
/// The rotation about y by `angle` (paper Ry, x̂ → (cos, 0, −sin)).
pub fn rot_y(angle: f64) -> M3 {
    let (s, c) = angle.sin_cos();
    [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]]
}
/// Largest absolute entry of A − B.
pub fn max_abs_diff(a: M3, b: M3) -> f64 {
    let mut m: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}
