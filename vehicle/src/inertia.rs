//! A symmetric 3×3 inertia tensor in named body axes.

use serde::{Deserialize, Serialize};

/// Entries of a symmetric inertia matrix about a mass centre [kg m²].
///
/// These are the matrix entries themselves, so a product of inertia
/// ∫xz dm = C enters as `xz = −C`: the paper's rear tensor (eq. 36) with
/// Crxz is `xz = −Crxz`, its diagonal front tensor (eq. 40) has zero products.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertia {
    /// I_xx [kg m²].
    pub xx: f64,
    /// I_yy [kg m²].
    pub yy: f64,
    /// I_zz [kg m²].
    pub zz: f64,
    /// Matrix entry I_xy [kg m²].
    #[serde(default)]
    pub xy: f64,
    /// Matrix entry I_xz [kg m²].
    #[serde(default)]
    pub xz: f64,
    /// Matrix entry I_yz [kg m²].
    #[serde(default)]
    pub yz: f64,
}

impl Inertia {
    /// The full matrix, row-major.
    pub fn matrix(&self) -> [[f64; 3]; 3] {
        [
            [self.xx, self.xy, self.xz],
            [self.xy, self.yy, self.yz],
            [self.xz, self.yz, self.zz],
        ]
    }

    /// Principal moments, ascending (closed-form eigenvalues of a symmetric 3×3).
    pub fn principal_moments(&self) -> [f64; 3] {
        let m = self.matrix();
        let p1 = m[0][1].powi(2) + m[0][2].powi(2) + m[1][2].powi(2);
        let tr = m[0][0] + m[1][1] + m[2][2];
        if p1 == 0.0 {
            let mut d = [m[0][0], m[1][1], m[2][2]];
            d.sort_by(f64::total_cmp);
            return d;
        }
        let q = tr / 3.0;
        let p2 = (m[0][0] - q).powi(2) + (m[1][1] - q).powi(2) + (m[2][2] - q).powi(2) + 2.0 * p1;
        let p = (p2 / 6.0).sqrt();
        let mut b = [[0.0; 3]; 3];
        for (i, row) in b.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = (m[i][j] - if i == j { q } else { 0.0 }) / p;
            }
        }
        let det_b = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1])
            - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
            + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
        let r = (det_b / 2.0).clamp(-1.0, 1.0);
        let phi = r.acos() / 3.0;
        let e1 = q + 2.0 * p * phi.cos();
        let e3 = q + 2.0 * p * (phi + 2.0 * std::f64::consts::FRAC_PI_3).cos();
        let e2 = tr - e1 - e3;
        let mut d = [e1, e2, e3];
        d.sort_by(f64::total_cmp);
        d
    }
}
