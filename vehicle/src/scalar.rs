//! The scalar abstraction: `f64` or any forward-mode dual number over `f64`.

use num_dual::DualNum;

/// A real number or a dual number carrying derivatives with respect to `f64`
/// seeds. Every physics function is written once over `S: Scalar`, so the
/// same code yields values, Jacobians and linearizations.
pub trait Scalar: DualNum<Primitive = f64> + Copy {}

impl<T: DualNum<Primitive = f64> + Copy> Scalar for T {}

/// Lift an `f64` parameter into the scalar type.
#[inline]
pub fn c<S: Scalar>(x: f64) -> S {
    S::from(x)
}
