//! [`Expr`] as a `num_dual::DualNum<Primitive = f64>`, i.e. a
//! [`vehicle::Scalar`]: the arithmetic, `num-traits` and elementary-function
//! traits the scalar-generic model code is written against, each recording
//! its operation on the tape.

use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

use num_dual::{DualNum, DualStruct, Mappable};
use num_traits::{FromPrimitive, Inv, Num, One, Signed, Zero};

use super::expr::{Bin, Expr, ONE, Un, ZERO};

macro_rules! binary_ops {
    ($($tr:ident $m:ident $atr:ident $am:ident $op:ident;)*) => {$(
        impl $tr for Expr {
            type Output = Expr;
            #[inline]
            fn $m(self, o: Expr) -> Expr {
                self.binary(Bin::$op, o)
            }
        }
        impl<'r> $tr<&'r Expr> for Expr {
            type Output = Expr;
            #[inline]
            fn $m(self, o: &'r Expr) -> Expr {
                self.binary(Bin::$op, *o)
            }
        }
        impl $tr<f64> for Expr {
            type Output = Expr;
            #[inline]
            fn $m(self, o: f64) -> Expr {
                self.binary(Bin::$op, Expr::konst(o))
            }
        }
        impl $atr for Expr {
            #[inline]
            fn $am(&mut self, o: Expr) {
                *self = self.binary(Bin::$op, o);
            }
        }
        impl $atr<f64> for Expr {
            #[inline]
            fn $am(&mut self, o: f64) {
                *self = self.binary(Bin::$op, Expr::konst(o));
            }
        }
    )*};
}

binary_ops! {
    Add add AddAssign add_assign Add;
    Sub sub SubAssign sub_assign Sub;
    Mul mul MulAssign mul_assign Mul;
    Div div DivAssign div_assign Div;
    Rem rem RemAssign rem_assign Rem;
}

impl Neg for Expr {
    type Output = Expr;
    #[inline]
    fn neg(self) -> Expr {
        self.unary(Un::Neg)
    }
}

impl PartialEq for Expr {
    fn eq(&self, o: &Self) -> bool {
        self.val == o.val
    }
}
impl PartialOrd for Expr {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        self.val.partial_cmp(&o.val)
    }
}
impl PartialEq<f64> for Expr {
    fn eq(&self, o: &f64) -> bool {
        self.val == *o
    }
}
impl PartialOrd<f64> for Expr {
    fn partial_cmp(&self, o: &f64) -> Option<std::cmp::Ordering> {
        self.val.partial_cmp(o)
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "v{} (= {})", self.id, self.val)
    }
}

impl Zero for Expr {
    fn zero() -> Self {
        Expr { id: ZERO, val: 0.0 }
    }
    fn is_zero(&self) -> bool {
        self.id == ZERO
    }
}
impl One for Expr {
    fn one() -> Self {
        Expr { id: ONE, val: 1.0 }
    }
}

impl Num for Expr {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(Expr::konst)
    }
}

impl Signed for Expr {
    fn abs(&self) -> Self {
        self.unary(Un::Abs)
    }
    fn abs_sub(&self, o: &Self) -> Self {
        if self.val <= o.val {
            Self::zero()
        } else {
            *self - *o
        }
    }
    fn signum(&self) -> Self {
        self.unary(Un::Signum)
    }
    fn is_positive(&self) -> bool {
        self.val.is_sign_positive()
    }
    fn is_negative(&self) -> bool {
        self.val.is_sign_negative()
    }
}

impl Inv for Expr {
    type Output = Expr;
    fn inv(self) -> Expr {
        self.unary(Un::Recip)
    }
}

impl Sum for Expr {
    fn sum<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        iter.fold(Expr::zero(), |a, b| a + b)
    }
}
impl Product for Expr {
    fn product<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        iter.fold(Expr::one(), |a, b| a * b)
    }
}

impl FromPrimitive for Expr {
    fn from_i64(n: i64) -> Option<Self> {
        Some(Expr::konst(n as f64))
    }
    fn from_u64(n: u64) -> Option<Self> {
        Some(Expr::konst(n as f64))
    }
    fn from_f64(n: f64) -> Option<Self> {
        Some(Expr::konst(n))
    }
}

impl From<f64> for Expr {
    fn from(x: f64) -> Self {
        Expr::konst(x)
    }
}

impl DualStruct for Expr {
    type Real = f64;
    type Inner = f64;
    fn re(&self) -> f64 {
        self.val
    }
    fn from_inner(inner: &f64) -> Self {
        Expr::konst(*inner)
    }
}

impl Mappable<Self> for Expr {
    type Output<O> = O;
    fn map_dual<G: Fn(Self) -> O, O>(self, g: G) -> O {
        g(self)
    }
}

macro_rules! unary_methods {
    ($($m:ident $op:ident),*) => {$(
        #[inline]
        fn $m(&self) -> Self {
            self.unary(Un::$op)
        }
    )*};
}

impl DualNum for Expr {
    type Primitive = f64;
    const NDERIV: usize = 0;
    type InnerDual = f64;

    fn from_re(re: f64) -> Self {
        Expr::konst(re)
    }
    fn scale(self, factor: &f64) -> Self {
        self * *factor
    }
    fn powi(&self, n: i32) -> Self {
        self.powi_expr(n)
    }
    fn powf(&self, n: f64) -> Self {
        self.binary(Bin::Powf, Expr::konst(n))
    }
    fn log(&self, base: f64) -> Self {
        self.binary(Bin::Log, Expr::konst(base))
    }
    fn sin_cos(&self) -> (Self, Self) {
        (self.unary(Un::Sin), self.unary(Un::Cos))
    }
    fn atan2(&self, other: Self) -> Self {
        self.binary(Bin::Atan2, other)
    }
    fn sph_j0(&self) -> Self {
        // j0(x) = sin x / x (the model never calls the Bessel functions).
        self.sin() / *self
    }
    fn sph_j1(&self) -> Self {
        (self.sin() / *self - self.cos()) / *self
    }
    fn sph_j2(&self) -> Self {
        let x2 = *self * *self;
        ((Expr::konst(3.0) / x2 - Expr::one()) * self.sin() - self.cos() * 3.0 / *self) / *self
    }
    unary_methods!(
        recip Recip, sqrt Sqrt, cbrt Cbrt, exp Exp, exp2 Exp2, exp_m1 ExpM1, ln Ln,
        log2 Log2, log10 Log10, ln_1p Ln1p, sin Sin, cos Cos, tan Tan, asin Asin,
        acos Acos, atan Atan, sinh Sinh, cosh Cosh, tanh Tanh, asinh Asinh,
        acosh Acosh, atanh Atanh
    );
}
