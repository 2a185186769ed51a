//! Integrators: fixed-step RK4 and adaptive Dormand–Prince 5(4).

use serde::{Deserialize, Serialize};

/// Integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Integrator {
    /// Classic fixed-step Runge–Kutta 4 with step `step_s` [s].
    Rk4 { step_s: f64 },
    /// Embedded Dormand–Prince 5(4) with error control.
    DormandPrince {
        rtol: f64,
        atol: f64,
        max_step_s: f64,
    },
}

impl Default for Integrator {
    fn default() -> Self {
        Integrator::DormandPrince {
            rtol: 1e-8,
            atol: 1e-9,
            max_step_s: 0.01,
        }
    }
}

/// Smallest step the adaptive integrator may take before giving up [s].
pub const MIN_STEP_S: f64 = 1e-10;
/// Step-size controller: safety factor and growth limits (Hairer–Wanner).
const SAFETY: f64 = 0.9;
const MAX_GROWTH: f64 = 5.0;
const MIN_SHRINK: f64 = 0.2;

/// Why integration over an interval failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepError {
    /// A derivative or the state became non-finite at time `t`.
    NonFinite { t: f64 },
    /// The adaptive step fell below [`MIN_STEP_S`] at time `t`.
    StepUnderflow { t: f64 },
}

/// One classic RK4 step of size h.
pub fn rk4_step<const N: usize>(
    f: &mut impl FnMut(&[f64; N]) -> [f64; N],
    x: &[f64; N],
    h: f64,
) -> [f64; N] {
    let k1 = f(x);
    let k2 = f(&axpy(x, h / 2.0, &k1));
    let k3 = f(&axpy(x, h / 2.0, &k2));
    let k4 = f(&axpy(x, h, &k3));
    std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

fn axpy<const N: usize>(x: &[f64; N], a: f64, y: &[f64; N]) -> [f64; N] {
    std::array::from_fn(|i| x[i] + a * y[i])
}

fn finite<const N: usize>(x: &[f64; N]) -> bool {
    x.iter().all(|v| v.is_finite())
}

// Dormand–Prince 5(4) tableau (Dormand & Prince 1980; Hairer, Nørsett, Wanner, Table 5.2).
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// Integrate x' = f(x) over `duration` with the scheme, starting from `x`.
/// `h` carries the adaptive step between calls (0 lets it choose). The
/// result is deterministic: the same inputs give bit-identical outputs.
pub fn advance<const N: usize>(
    scheme: &Integrator,
    f: &mut impl FnMut(&[f64; N]) -> [f64; N],
    x: &[f64; N],
    t0: f64,
    duration: f64,
    h: &mut f64,
) -> Result<[f64; N], StepError> {
    match *scheme {
        Integrator::Rk4 { step_s } => {
            let n = (duration / step_s).round().max(1.0) as usize;
            let hh = duration / n as f64;
            let mut y = *x;
            for i in 0..n {
                y = rk4_step(f, &y, hh);
                if !finite(&y) {
                    return Err(StepError::NonFinite {
                        t: t0 + hh * (i + 1) as f64,
                    });
                }
            }
            Ok(y)
        }
        Integrator::DormandPrince {
            rtol,
            atol,
            max_step_s,
        } => {
            let mut t = 0.0;
            let mut y = *x;
            let mut k1 = f(&y);
            if !finite(&k1) {
                return Err(StepError::NonFinite { t: t0 });
            }
            if *h <= 0.0 {
                *h = max_step_s.min(duration);
            }
            while t < duration {
                let last = duration - t <= *h * (1.0 + 1e-12);
                let hs = if last { duration - t } else { *h };
                let k2 = f(&std::array::from_fn(|i| y[i] + hs * A21 * k1[i]));
                let k3 = f(&std::array::from_fn(|i| {
                    y[i] + hs * (A31 * k1[i] + A32 * k2[i])
                }));
                let k4 = f(&std::array::from_fn(|i| {
                    y[i] + hs * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])
                }));
                let k5 = f(&std::array::from_fn(|i| {
                    y[i] + hs * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
                }));
                let k6 = f(&std::array::from_fn(|i| {
                    y[i] + hs
                        * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i])
                }));
                let yn: [f64; N] = std::array::from_fn(|i| {
                    y[i] + hs * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i])
                });
                let k7 = f(&yn);
                let mut err = 0.0;
                let mut ok = finite(&yn) && finite(&k7);
                if ok {
                    for i in 0..N {
                        let e = hs
                            * (E1 * k1[i]
                                + E3 * k3[i]
                                + E4 * k4[i]
                                + E5 * k5[i]
                                + E6 * k6[i]
                                + E7 * k7[i]);
                        let sc = atol + rtol * y[i].abs().max(yn[i].abs());
                        err += (e / sc).powi(2);
                    }
                    err = (err / N as f64).sqrt();
                    ok = err.is_finite();
                }
                if ok && err <= 1.0 {
                    t += hs;
                    y = yn;
                    k1 = k7;
                    let grow = if err == 0.0 {
                        MAX_GROWTH
                    } else {
                        (SAFETY * err.powf(-0.2)).min(MAX_GROWTH)
                    };
                    if !last {
                        *h = (hs * grow).min(max_step_s);
                    }
                } else {
                    let shrink = if ok {
                        (SAFETY * err.powf(-0.2)).max(MIN_SHRINK)
                    } else {
                        MIN_SHRINK
                    };
                    *h = hs * shrink;
                    if *h < MIN_STEP_S {
                        return Err(if ok {
                            StepError::StepUnderflow { t: t0 + t }
                        } else {
                            StepError::NonFinite { t: t0 + t }
                        });
                    }
                }
            }
            Ok(y)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = −ω² x: exact solution cos(ω t).
    fn osc(x: &[f64; 2]) -> [f64; 2] {
        [x[1], -4.0 * x[0]]
    }

    #[test]
    fn rk4_is_fourth_order() {
        let err = |h: f64| {
            let mut hh = 0.0;
            let y = advance(
                &Integrator::Rk4 { step_s: h },
                &mut osc,
                &[1.0, 0.0],
                0.0,
                1.0,
                &mut hh,
            )
            .unwrap();
            (y[0] - 2.0f64.cos()).abs()
        };
        let ratio = err(0.02) / err(0.01);
        assert!((ratio - 16.0).abs() < 0.5, "{ratio}");
    }

    #[test]
    fn dormand_prince_meets_tolerance_and_is_deterministic() {
        let scheme = Integrator::DormandPrince {
            rtol: 1e-10,
            atol: 1e-12,
            max_step_s: 0.5,
        };
        let mut h = 0.0;
        let mut x = [1.0, 0.0];
        for i in 0..10 {
            x = advance(&scheme, &mut osc, &x, i as f64, 1.0, &mut h).unwrap();
        }
        assert!((x[0] - 20.0f64.cos()).abs() < 1e-8, "{}", x[0]);
        let mut h2 = 0.0;
        let mut x2 = [1.0, 0.0];
        for i in 0..10 {
            x2 = advance(&scheme, &mut osc, &x2, i as f64, 1.0, &mut h2).unwrap();
        }
        assert_eq!(x.map(f64::to_bits), x2.map(f64::to_bits));
    }

    #[test]
    fn non_finite_is_reported() {
        let mut blow = |x: &[f64; 1]| [if x[0] > 2.0 { f64::NAN } else { x[0] }];
        let mut h = 0.0;
        let r = advance(
            &Integrator::Rk4 { step_s: 0.01 },
            &mut blow,
            &[1.0],
            0.0,
            5.0,
            &mut h,
        );
        assert!(matches!(r, Err(StepError::NonFinite { .. })));
    }
}
