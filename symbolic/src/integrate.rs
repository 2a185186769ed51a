//! Integrators: fixed-step RK4 and adaptive Dormand–Prince 5(4), with a
//! work budget (smallest step, most steps) that ends in a named error
//! instead of a crawl.
//!
//! The adaptive integrator carries its state across calls in a [`Carry`]:
//! the step size and the derivative at the current state (first-same-as-last,
//! so an interval does not start with a fresh evaluation). The caller owns
//! the validity of that derivative: when the right-hand side changes between
//! calls (a zero-order-hold input update) it must correct or drop it.

use serde::{Deserialize, Serialize};

/// Integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Integrator {
    /// Classic fixed-step Runge–Kutta 4 with step `step_s` [s].
    Rk4 {
        /// Nominal step [s]: each interval is split into round(duration /
        /// `step_s`) equal steps, at least one.
        step_s: f64,
    },
    /// Embedded Dormand–Prince 5(4) with error control.
    DormandPrince {
        /// Relative tolerance of the local error, per state component [-].
        rtol: f64,
        /// Absolute tolerance of the local error, in each state component's
        /// own unit (m, rad, m/s, rad/s); the scale is atol + rtol |y|.
        atol: f64,
        /// Largest step the controller may take [s].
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

/// Default smallest step the adaptive step-size controller may ask for
/// before the run ends in a step failure [s]. The machine's fastest physical
/// time scale (the wheel-spin slip mode, tire relaxation absent) is of the
/// order of milliseconds; a controller asking for a microsecond is fighting
/// stiffness an explicit method cannot resolve (issue 9: a tire stiffness of
/// 1e30 crawled at 0.01x real time).
pub const DEFAULT_MIN_STEP_S: f64 = 1e-6;
/// Default largest number of step attempts (accepted or rejected) over the
/// life of one simulator [-]: a 30 s run at 1 kHz control takes about 3e4,
/// so this allows runs more than 300 times longer before giving up.
pub const DEFAULT_MAX_STEPS: u64 = 10_000_000;

/// Work limits of the adaptive integrator.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepBudget {
    /// Smallest step the controller may ask for [s]; a smaller one is a
    /// failure (the truncated step that lands on an interval's end is exempt).
    pub min_step_s: f64,
    /// Most step attempts, accepted or rejected, over a simulator's life [-].
    pub max_steps: u64,
}

impl Default for StepBudget {
    fn default() -> Self {
        Self {
            min_step_s: DEFAULT_MIN_STEP_S,
            max_steps: DEFAULT_MAX_STEPS,
        }
    }
}
/// Step-size controller: safety factor and growth limits (Hairer–Wanner).
const SAFETY: f64 = 0.9;
const MAX_GROWTH: f64 = 5.0;
const MIN_SHRINK: f64 = 0.2;

/// Why integration over an interval failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepError {
    /// A derivative or the state became non-finite at time `t` [s].
    NonFinite {
        /// Time it was found [s]: the failing step's start (Dormand–Prince) or
        /// end (RK4).
        t: f64,
    },
    /// The controller asked for a step `h` [s] below the budget's minimum at time `t` [s].
    StepTooSmall {
        /// Time reached when the controller asked for the step [s].
        t: f64,
        /// The step asked for [s].
        h: f64,
    },
    /// The budget's `steps` step attempts were spent by time `t` [s].
    TooManySteps {
        /// Time reached when the budget ran out [s].
        t: f64,
        /// Step attempts spent, accepted or rejected [-].
        steps: u64,
    },
}

/// What the adaptive integrator carries from one call to the next.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Carry<const N: usize> {
    /// Step size to try next [s]; 0 lets the integrator choose.
    pub h: f64,
    /// f(x) at the state the next call starts from, if the caller vouches
    /// for it (same right-hand side); `None` evaluates it afresh.
    pub derivative: Option<[f64; N]>,
    /// Step attempts so far, accepted or rejected [-].
    pub steps: u64,
    /// Right-hand-side evaluations so far [-].
    pub evaluations: u64,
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

/// The step-size controller's error norm (Hairer, Nørsett, Wanner, eq.
/// II.4.11): the RMS of the local error estimate `e(i)` over the scale
/// atol + rtol max(|y0|, |y1|) of a step from `y0` to `y1` [-].
pub fn error_norm(e: impl Fn(usize) -> f64, y0: &[f64], y1: &[f64], rtol: f64, atol: f64) -> f64 {
    let mut err = 0.0;
    for i in 0..y0.len() {
        let sc = atol + rtol * y0[i].abs().max(y1[i].abs());
        err += (e(i) / sc).powi(2);
    }
    (err / y0.len() as f64).sqrt()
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

/// Integrate x' = f(x) over `duration` [s] from `x` at time `t0` [s] with the
/// scheme, within `budget`. `carry` holds the step size and the derivative
/// between calls and counts the work. Deterministic: the same inputs give
/// bit-identical outputs. On success `carry.derivative` is f at the result.
pub fn advance<const N: usize>(
    scheme: &Integrator,
    budget: &StepBudget,
    f: &mut impl FnMut(&[f64; N]) -> [f64; N],
    x: &[f64; N],
    t0: f64,
    duration: f64,
    carry: &mut Carry<N>,
) -> Result<[f64; N], StepError> {
    let start = carry.derivative.take();
    match *scheme {
        Integrator::Rk4 { step_s } => {
            let n = (duration / step_s).round().max(1.0) as usize;
            if carry.steps.saturating_add(n as u64) > budget.max_steps {
                return Err(StepError::TooManySteps {
                    t: t0,
                    steps: carry.steps,
                });
            }
            let hh = duration / n as f64;
            let mut y = *x;
            for i in 0..n {
                y = rk4_step(f, &y, hh);
                carry.steps += 1;
                carry.evaluations += 4;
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
        } => dormand_prince(
            DpSettings {
                rtol,
                atol,
                max_step_s,
                budget: *budget,
            },
            f,
            x,
            start,
            t0,
            duration,
            carry,
        ),
    }
}

/// The adaptive scheme's settings for one call.
#[derive(Debug, Clone, Copy)]
struct DpSettings {
    rtol: f64,
    atol: f64,
    max_step_s: f64,
    budget: StepBudget,
}

/// Dormand–Prince 5(4) with first-same-as-last across calls.
fn dormand_prince<const N: usize>(
    s: DpSettings,
    f: &mut impl FnMut(&[f64; N]) -> [f64; N],
    x: &[f64; N],
    start: Option<[f64; N]>,
    t0: f64,
    duration: f64,
    carry: &mut Carry<N>,
) -> Result<[f64; N], StepError> {
    let mut eval = |y: &[f64; N], carry: &mut Carry<N>| {
        carry.evaluations += 1;
        f(y)
    };
    let mut t = 0.0;
    let mut y = *x;
    let mut k1 = match start {
        Some(d) => d,
        None => eval(&y, carry),
    };
    if !finite(&k1) {
        return Err(StepError::NonFinite { t: t0 });
    }
    if carry.h <= 0.0 {
        carry.h = s.max_step_s;
    }
    while t < duration {
        if carry.steps >= s.budget.max_steps {
            return Err(StepError::TooManySteps {
                t: t0 + t,
                steps: carry.steps,
            });
        }
        carry.steps += 1;
        let h = carry.h;
        let last = duration - t <= h * (1.0 + 1e-12);
        let hs = if last { duration - t } else { h };
        let k2 = eval(&std::array::from_fn(|i| y[i] + hs * A21 * k1[i]), carry);
        let k3 = eval(
            &std::array::from_fn(|i| y[i] + hs * (A31 * k1[i] + A32 * k2[i])),
            carry,
        );
        let k4 = eval(
            &std::array::from_fn(|i| y[i] + hs * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i])),
            carry,
        );
        let k5 = eval(
            &std::array::from_fn(|i| {
                y[i] + hs * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i])
            }),
            carry,
        );
        let k6 = eval(
            &std::array::from_fn(|i| {
                y[i] + hs * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i])
            }),
            carry,
        );
        let yn: [f64; N] = std::array::from_fn(|i| {
            y[i] + hs * (B1 * k1[i] + B3 * k3[i] + B4 * k4[i] + B5 * k5[i] + B6 * k6[i])
        });
        let k7 = eval(&yn, carry);
        let mut err = 0.0;
        let mut ok = finite(&yn) && finite(&k7);
        if ok {
            let e = |i: usize| {
                hs * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
            };
            err = error_norm(e, &y, &yn, s.rtol, s.atol);
            ok = err.is_finite();
        }
        if ok && err <= 1.0 {
            // Land exactly on the interval's end: no sliver step from rounding.
            t = if last { duration } else { t + hs };
            y = yn;
            k1 = k7;
            let grow = if err == 0.0 {
                MAX_GROWTH
            } else {
                (SAFETY * err.powf(-0.2)).min(MAX_GROWTH)
            };
            if !last {
                carry.h = (hs * grow).min(s.max_step_s);
            }
        } else {
            let shrink = if ok {
                (SAFETY * err.powf(-0.2)).max(MIN_SHRINK)
            } else {
                MIN_SHRINK
            };
            carry.h = hs * shrink;
            if !ok && carry.h < s.budget.min_step_s {
                return Err(StepError::NonFinite { t: t0 + t });
            }
        }
        if carry.h < s.budget.min_step_s {
            return Err(StepError::StepTooSmall {
                t: t0 + t,
                h: carry.h,
            });
        }
    }
    carry.derivative = Some(k1);
    Ok(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator x'' = −ω² x: exact solution cos(ω t).
    fn osc(x: &[f64; 2]) -> [f64; 2] {
        [x[1], -4.0 * x[0]]
    }

    fn run(
        scheme: &Integrator,
        f: &mut impl FnMut(&[f64; 2]) -> [f64; 2],
        intervals: usize,
        dt: f64,
        carry: &mut Carry<2>,
    ) -> Result<[f64; 2], StepError> {
        let mut x = [1.0, 0.0];
        for i in 0..intervals {
            x = advance(
                scheme,
                &StepBudget::default(),
                f,
                &x,
                i as f64 * dt,
                dt,
                carry,
            )?;
        }
        Ok(x)
    }

    /// Reference: RK4's global error is O(h⁴), so halving h divides it by 16.
    /// Catches a wrong RK4 weight (order drops to 1–3).
    #[test]
    fn rk4_is_fourth_order() {
        let err = |h: f64| {
            let y = run(
                &Integrator::Rk4 { step_s: h },
                &mut osc,
                1,
                1.0,
                &mut Carry::default(),
            )
            .unwrap();
            (y[0] - 2.0f64.cos()).abs()
        };
        let ratio = err(0.02) / err(0.01);
        assert!((ratio - 16.0).abs() < 0.5, "{ratio}");
    }

    /// Reference: cos(2t). Catches a wrong tableau entry, a broken error
    /// estimate, or state leaking between runs (bit-identical reruns).
    #[test]
    fn dormand_prince_meets_tolerance_and_is_deterministic() {
        let scheme = Integrator::DormandPrince {
            rtol: 1e-10,
            atol: 1e-12,
            max_step_s: 0.5,
        };
        let x = run(&scheme, &mut osc, 10, 1.0, &mut Carry::default()).unwrap();
        assert!((x[0] - 20.0f64.cos()).abs() < 1e-8, "{}", x[0]);
        let x2 = run(&scheme, &mut osc, 10, 1.0, &mut Carry::default()).unwrap();
        assert_eq!(x.map(f64::to_bits), x2.map(f64::to_bits));
    }

    /// Reference: the same exact solution cos(2t) over 1,000 short intervals.
    /// With the derivative carried (FSAL) an interval costs one evaluation
    /// less than with a fresh start, and the answer stays within tolerance.
    /// Catches a carried derivative that belongs to another state (the
    /// result would leave the tolerance) and a carry that is never used.
    #[test]
    fn carried_derivative_saves_one_evaluation_per_interval() {
        let scheme = Integrator::DormandPrince {
            rtol: 1e-10,
            atol: 1e-12,
            max_step_s: 0.5,
        };
        let (n, dt) = (1000, 1e-3);
        let mut carried = Carry::default();
        let x = run(&scheme, &mut osc, n, dt, &mut carried).unwrap();
        let mut fresh = Carry::default();
        let mut y = [1.0, 0.0];
        for i in 0..n {
            fresh.derivative = None;
            y = advance(
                &scheme,
                &StepBudget::default(),
                &mut osc,
                &y,
                i as f64 * dt,
                dt,
                &mut fresh,
            )
            .unwrap();
        }
        let exact = (2.0 * n as f64 * dt).cos();
        assert!((x[0] - exact).abs() < 1e-9, "{}", x[0] - exact);
        assert!((y[0] - exact).abs() < 1e-9, "{}", y[0] - exact);
        assert_eq!(carried.steps, fresh.steps);
        assert_eq!(fresh.evaluations - carried.evaluations, n as u64 - 1);
    }

    /// Reference: x' = −k x with k far beyond what an explicit step of the
    /// minimum size can resolve. Catches a budget that is never checked (the
    /// call would take ~1e10 steps instead of failing).
    #[test]
    fn stiff_problem_fails_by_step_size_not_crawl() {
        let mut stiff = |x: &[f64; 1]| [-1e12 * x[0]];
        let r = advance(
            &Integrator::default(),
            &StepBudget::default(),
            &mut stiff,
            &[1.0],
            0.0,
            1.0,
            &mut Carry::default(),
        );
        match r {
            Err(StepError::StepTooSmall { h, .. }) => assert!(h < DEFAULT_MIN_STEP_S),
            other => panic!("expected StepTooSmall, got {other:?}"),
        }
    }

    /// Reference: counting. A budget of 10 attempts on a problem needing
    /// more ends in TooManySteps with exactly 10 attempts spent.
    #[test]
    fn step_count_budget_is_enforced() {
        let budget = StepBudget {
            max_steps: 10,
            ..StepBudget::default()
        };
        let mut carry = Carry::default();
        let scheme = Integrator::DormandPrince {
            rtol: 1e-10,
            atol: 1e-12,
            max_step_s: 0.01,
        };
        let r = advance(
            &scheme,
            &budget,
            &mut osc,
            &[1.0, 0.0],
            0.0,
            1.0,
            &mut carry,
        );
        assert!(
            matches!(r, Err(StepError::TooManySteps { steps: 10, .. })),
            "{r:?}"
        );
        let r = advance(
            &Integrator::Rk4 { step_s: 0.01 },
            &budget,
            &mut osc,
            &[1.0, 0.0],
            0.0,
            1.0,
            &mut Carry::default(),
        );
        assert!(matches!(r, Err(StepError::TooManySteps { .. })), "{r:?}");
    }

    #[test]
    fn non_finite_is_reported() {
        let mut blow = |x: &[f64; 1]| [if x[0] > 2.0 { f64::NAN } else { x[0] }];
        let r = advance(
            &Integrator::Rk4 { step_s: 0.01 },
            &StepBudget::default(),
            &mut blow,
            &[1.0],
            0.0,
            5.0,
            &mut Carry::default(),
        );
        assert!(matches!(r, Err(StepError::NonFinite { .. })));
        let r = advance(
            &Integrator::default(),
            &StepBudget::default(),
            &mut blow,
            &[1.0],
            0.0,
            5.0,
            &mut Carry::default(),
        );
        assert!(matches!(r, Err(StepError::NonFinite { .. })), "{r:?}");
    }
}
