//! Matrix φ-functions of the exponential integrator ([`crate::exponential`]):
//! e^Z and φk(Z) = Σₘ Zᵐ / (m + k)!, k = 1..4 (so φk(z) = ∫₀¹ e^{(1−θ)z}
//! θ^{k−1}/(k−1)! dθ), by their Taylor series on Z / 2ˢ and s doublings.
//!
//! Doubling (Skaflestad & Wright, Appl. Numer. Math. 59, 2009, eq. 2.6):
//! φk(2z) = 2⁻ᵏ [e^z φk(z) + Σ_{j=1..k} φj(z) / (k − j)!]; all the matrices are
//! functions of one Z, so they commute.

use nalgebra::SMatrix;

/// Norm ‖Z / 2ˢ‖₁ at or below which the Taylor series is summed [-].
pub const TAYLOR_NORM: f64 = 0.5;
/// Terms of the Taylor series after the first: at ‖Z‖₁ ≤ 0.5 the first term
/// left out is below 0.5¹⁷ / 17! ≈ 2e-20 of the identity [-].
pub const TAYLOR_TERMS: usize = 16;
/// Most doublings: ‖Z‖₁ up to 0.5 · 2⁴⁰; beyond, the step is meaningless for
/// any physical model and the functions are refused [-].
pub const MAX_DOUBLINGS: i32 = 40;

/// e^Z, φ1(Z) … φ4(Z) of one matrix Z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Phi<const N: usize> {
    /// The matrix exponential e^Z.
    pub exp: SMatrix<f64, N, N>,
    /// φ1, φ2, φ3, φ4 in that order.
    pub phi: [SMatrix<f64, N, N>; 4],
}

/// e^Z and φ1..φ4 of `z`, or `None` when `z` is not finite or its norm
/// needs more than [`MAX_DOUBLINGS`] doublings.
pub fn phi_functions<const N: usize>(z: &SMatrix<f64, N, N>) -> Option<Phi<N>> {
    if !z.iter().all(|v| v.is_finite()) {
        return None;
    }
    let norm = z.column_iter().map(|c| c.lp_norm(1)).fold(0.0, f64::max);
    let doublings = if norm <= TAYLOR_NORM {
        0
    } else {
        (norm / TAYLOR_NORM).log2().ceil() as i32
    };
    if doublings > MAX_DOUBLINGS {
        return None;
    }
    let scaled = z * 0.5f64.powi(doublings);
    let identity = SMatrix::<f64, N, N>::identity();
    // Taylor: term_m = Zᵐ/m!; φk gets term_m · m!/(m + k)!.
    let mut term = identity;
    let mut exp = identity;
    let mut phi = [identity, identity * 0.5, identity / 6.0, identity / 24.0];
    for m in 1..=TAYLOR_TERMS {
        term = term * scaled / m as f64;
        exp += term;
        let mut factor = 1.0;
        for (k, p) in phi.iter_mut().enumerate() {
            factor /= (m + k + 1) as f64;
            *p += term * factor;
        }
    }
    for _ in 0..doublings {
        let e_plus = exp + identity;
        let [p1, p2, p3, p4] = phi;
        phi = [
            e_plus * p1 * 0.5,
            (e_plus * p2 + p1) * 0.25,
            (e_plus * p3 + p2 + p1 * 0.5) * 0.125,
            (e_plus * p4 + p3 + p2 * 0.5 + p1 / 6.0) * 0.0625,
        ];
        exp = exp * exp;
    }
    Some(Phi { exp, phi })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, SMatrix};

    /// Reference: the exponential of the augmented block matrix
    /// [[Z, I, 0, 0, 0], [0, 0, I, 0, 0], …, [0, 0, 0, 0, 0]], whose first block
    /// row is [e^Z, φ1, φ2, φ3, φ4] (Al-Mohy & Higham 2011, Thm 2.1), by
    /// nalgebra's Padé exponential, for matrices that need no doubling, a few
    /// and many. Catches a wrong doubling formula (an error of order one
    /// in φ2..φ4 as soon as a doubling runs) and too few Taylor terms.
    #[test]
    fn agree_with_the_exponential_of_the_augmented_matrix() {
        const N: usize = 3;
        let base = SMatrix::<f64, N, N>::new(-1.0, 2.0, 0.3, -0.5, -0.2, 1.1, 0.4, -0.7, -2.5);
        for scale in [0.1, 1.0, 7.0, 60.0] {
            let z = base * scale / 3.0;
            let got = phi_functions(&z).expect("finite");
            let mut big = DMatrix::<f64>::zeros(5 * N, 5 * N);
            big.view_mut((0, 0), (N, N)).copy_from(&z);
            for b in 0..4 {
                big.view_mut((b * N, (b + 1) * N), (N, N))
                    .fill_with_identity();
            }
            let e = big.exp();
            let want = |b: usize| e.view((0, b * N), (N, N)).clone_owned();
            let mut worst: f64 = 0.0;
            for (b, m) in std::iter::once(&got.exp).chain(&got.phi).enumerate() {
                let w = want(b);
                worst = worst.max((m - &w).norm() / w.norm().max(1e-300));
            }
            assert!(worst < 1e-12, "scale {scale}: relative error {worst:e}");
        }
    }

    /// Reference: the scalar closed forms φ1 = (e^z − 1)/z,
    /// φ2 = (e^z − 1 − z)/z², … on a diagonal matrix of decaying and growing
    /// rates. Catches a factorial off by one in the series.
    #[test]
    fn diagonal_matrices_give_the_scalar_closed_forms() {
        let rates = [-267.0e-3, -2.0, 0.75, -13.0];
        let z = SMatrix::<f64, 4, 4>::from_diagonal(&rates.into());
        let got = phi_functions(&z).expect("finite");
        for (i, &x) in rates.iter().enumerate() {
            let e = x.exp();
            let p1 = (e - 1.0) / x;
            let p2 = (e - 1.0 - x) / (x * x);
            let p3 = (e - 1.0 - x - x * x / 2.0) / x.powi(3);
            let p4 = (e - 1.0 - x - x * x / 2.0 - x.powi(3) / 6.0) / x.powi(4);
            for (k, want) in [e, p1, p2, p3, p4].into_iter().enumerate() {
                let m = if k == 0 { &got.exp } else { &got.phi[k - 1] };
                // The closed forms cancel digits at small z; 1e-9 is theirs.
                let rel = (m[(i, i)] - want).abs() / want.abs();
                assert!(rel < 1e-9, "rate {x}, φ{k}: {} vs {want}", m[(i, i)]);
            }
        }
    }

    /// A non-finite matrix is refused, not looped on.
    #[test]
    fn non_finite_matrices_are_refused() {
        let mut z = SMatrix::<f64, 2, 2>::zeros();
        z[(0, 1)] = f64::NAN;
        assert!(phi_functions(&z).is_none());
        z[(0, 1)] = 1e300;
        assert!(phi_functions(&z).is_none());
    }
}
