//! The rider's closed loop on the linearized symbolic model at a steady
//! turn (issue 19): the plant ż = A z + B u from `symbolic::linearize` at
//! the trim, held over each control period (zero-order hold, as the run
//! loop holds the inputs), closed by the manoeuvre's rider loops with their
//! forward-Euler integrals, and the eigenvalues of that discrete loop given
//! as continuous-time equivalents λ = ln(μ) / dt. A λ with a positive real
//! part is a turn the rider cannot hold, whatever the grip.
//!
//! This is how the cascaded rider's gains are designed (docs/cascaded-rider.md)
//! and how the paper's yaw-rate PI is shown to lose the large-lean turns.

use nalgebra::{Complex, DMatrix, DVector, SMatrix};
use serde::{Deserialize, Serialize};
use symbolic::Model;
use symbolic::linearize::{self, LinearizeError, N_REDUCED};
use symbolic::trim::{self, TrimTarget};

use crate::scenario::cascade::FEED_FORWARD_GRAVITY_MPS2;
use crate::scenario::rider::RiderSpec;

/// Index of the roll φ in the reduced state z [-].
const Z_ROLL: usize = 0;
/// Index of the forward velocity u of A [-].
const Z_U: usize = 2;
/// Index of the lateral velocity v of A [-].
const Z_V: usize = 3;
/// Index of the yaw rate ψ̇ [-].
const Z_YAW_RATE: usize = 4;
/// Index of the roll rate φ̇ [-].
const Z_ROLL_RATE: usize = 5;
/// Rider inputs: total drive torque and steering torque [-].
const N_INPUTS: usize = 2;

/// The linearized steady turn: ż = A z + B (T, τ) about the trim, with the
/// drive torque T split by ξ.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearTurn {
    /// Speed of the trim [m/s].
    pub speed_mps: f64,
    /// Yaw rate of the trim [rad/s].
    pub yaw_rate_radps: f64,
    /// Roll of the trim [rad].
    pub roll_rad: f64,
    /// ∂ż/∂z [1/s, …].
    pub a: SMatrix<f64, N_REDUCED, N_REDUCED>,
    /// ∂ż/∂(T, τ) [unit of ż per N m].
    pub b: SMatrix<f64, N_REDUCED, N_INPUTS>,
    /// u and v of A at the trim [m/s].
    pub uv: (f64, f64),
}

/// Linearize `model` about its trim at `speed` [m/s] and `yaw_rate` [rad/s].
pub fn linear_turn(model: &Model, speed: f64, yaw_rate: f64) -> Result<LinearTurn, LinearizeError> {
    let xi = model.vehicle().drive.front_split;
    let t = trim::solve(
        model,
        &TrimTarget {
            speed,
            yaw_rate,
            front_split: xi,
        },
    )?;
    let a = linearize::jacobian(model, &t.state, &t.inputs);
    let b3 = linearize::input_jacobian(model, &t.state, &t.inputs);
    let b = SMatrix::from_fn(|i, j| match j {
        0 => (1.0 - xi) * b3[(i, 0)] + xi * b3[(i, 1)],
        _ => b3[(i, 2)],
    });
    let (s, c) = t.state.q[symbolic::coords::PSI].sin_cos();
    let (xd, yd) = (
        t.state.qd[symbolic::coords::X],
        t.state.qd[symbolic::coords::Y],
    );
    Ok(LinearTurn {
        speed_mps: speed,
        yaw_rate_radps: yaw_rate,
        roll_rad: t.roll,
        a,
        b,
        uv: (c * xd + s * yd, -s * xd + c * yd),
    })
}

/// The rider as a linear law about the turn: inputs u = K x and integrator
/// rates İ = E x, x = (z, I), one integrator per loop integral.
struct LinearLaw {
    /// Integrators [-].
    n: usize,
    /// Rows: T, τ; columns: z then the integrators.
    k: DMatrix<f64>,
    /// Rows: integrators; columns as in `k`.
    e: DMatrix<f64>,
}

impl LinearLaw {
    fn new(n: usize) -> Self {
        Self {
            n,
            k: DMatrix::zeros(N_INPUTS, N_REDUCED + n),
            e: DMatrix::zeros(n, N_REDUCED + n),
        }
    }
}

/// A functional of x = (z, I) [its unit per component].
type Row = DVector<f64>;

fn unit(len: usize, i: usize, scale: f64) -> Row {
    let mut r = Row::zeros(len);
    r[i] = scale;
    r
}

/// The manoeuvre rider's loops as a linear law about `turn`; errors are
/// target − measurement with fixed targets, so each is minus the measured
/// deviation (plus, in the cascade, the roll target's own deviation).
fn law(turn: &LinearTurn, rider: &RiderSpec) -> LinearLaw {
    let has = |b: bool| usize::from(b);
    let n = has(rider.speed.as_ref().is_some_and(|s| s.ki != 0.0))
        + has(rider.yaw_rate.as_ref().is_some_and(|y| y.ki != 0.0))
        + has(rider.roll.as_ref().is_some_and(|r| r.ki != 0.0))
        + has(rider.cascade.as_ref().is_some_and(|c| c.yaw_rate.ki != 0.0))
        + has(rider.cascade.as_ref().is_some_and(|c| c.roll.ki != 0.0));
    let len = N_REDUCED + n;
    let mut l = LinearLaw::new(n);
    let (u0, v0) = turn.uv;
    let v = u0.hypot(v0);
    // Deviation of the measured horizontal speed: (u0 du + v0 dv) / V.
    let mut d_speed = Row::zeros(len);
    d_speed[Z_U] = u0 / v;
    d_speed[Z_V] = v0 / v;
    let d_yaw = unit(len, Z_YAW_RATE, 1.0);
    let d_roll = unit(len, Z_ROLL, 1.0);
    let d_roll_rate = unit(len, Z_ROLL_RATE, 1.0);
    let mut next = N_REDUCED;
    // The integral term ki I of an error, a new integrator state; none
    // (and no term) when ki = 0, so that no disconnected integrator adds
    // an eigenvalue of 0.
    let mut integral = |l: &mut LinearLaw, error: &Row, ki: f64| {
        if ki == 0.0 {
            return Row::zeros(len);
        }
        let i = next;
        l.e.set_row(i - N_REDUCED, &error.transpose());
        next += 1;
        unit(len, i, ki)
    };
    if let Some(s) = &rider.speed {
        let e = -&d_speed;
        let out = &e * s.kp + integral(&mut l, &e, s.ki);
        l.k.set_row(0, &(l.k.row(0) + out.transpose()));
    }
    if let Some(y) = &rider.yaw_rate {
        let e = -&d_yaw;
        let out = (&e * y.kp + integral(&mut l, &e, y.ki)) * y.sign;
        l.k.set_row(1, &(l.k.row(1) + out.transpose()));
    }
    if let Some(r) = &rider.roll {
        let e = -&d_roll;
        let out = &e * r.kp + integral(&mut l, &e, r.ki) - &d_roll_rate * r.kd;
        l.k.set_row(1, &(l.k.row(1) + out.transpose()));
    }
    if let Some(c) = &rider.cascade {
        // Roll target: atan(V r / g) at the measured V, plus the outer PI.
        let x = v * turn.yaw_rate_radps / FEED_FORWARD_GRAVITY_MPS2;
        let d_ff = &d_speed * (turn.yaw_rate_radps / FEED_FORWARD_GRAVITY_MPS2 / (1.0 + x * x));
        let e_yaw = -&d_yaw;
        let d_target = d_ff + &e_yaw * c.yaw_rate.kp + integral(&mut l, &e_yaw, c.yaw_rate.ki);
        let e_roll = d_target - &d_roll;
        let i_roll = integral(&mut l, &e_roll, c.roll.ki);
        let out = (&e_roll * c.roll.kp + i_roll - &d_roll_rate * c.roll.kd) * c.sign;
        l.k.set_row(1, &(l.k.row(1) + out.transpose()));
    }
    debug_assert_eq!(next, len);
    l
}

/// Why the closed loop has no eigenvalues.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ClosedLoopError {
    /// The turn could not be linearized.
    #[error(transparent)]
    Linearize(#[from] LinearizeError),
    /// The eigenvalues did not converge in the Schur budget.
    #[error("the closed-loop eigenvalues did not converge in {0} Schur iterations")]
    EigenBudget(usize),
}

/// The eigenvalues of the rider `rider` closing the loop on `turn` at the
/// control period `dt` [s], as continuous-time equivalents ln(μ)/dt, the
/// least stable first [1/s, rad/s].
pub fn closed_loop_eigenvalues(
    turn: &LinearTurn,
    rider: &RiderSpec,
    dt: f64,
) -> Result<Vec<Complex<f64>>, ClosedLoopError> {
    let l = law(turn, rider);
    let len = N_REDUCED + l.n;
    // Zero-order hold: exp([[A, B], [0, 0]] dt) = [[Φ, Γ], [0, I]].
    let m = N_REDUCED + N_INPUTS;
    let mut aug = DMatrix::zeros(m, m);
    aug.view_mut((0, 0), (N_REDUCED, N_REDUCED))
        .copy_from(&(turn.a * dt));
    aug.view_mut((0, N_REDUCED), (N_REDUCED, N_INPUTS))
        .copy_from(&(turn.b * dt));
    let ex = aug.exp();
    let phi = ex.view((0, 0), (N_REDUCED, N_REDUCED)).clone_owned();
    let gamma = ex.view((0, N_REDUCED), (N_REDUCED, N_INPUTS)).clone_owned();
    let mut closed = DMatrix::identity(len, len);
    closed
        .view_mut((0, 0), (N_REDUCED, N_REDUCED))
        .copy_from(&phi);
    let top = &gamma * &l.k;
    let mut upper = closed.view_mut((0, 0), (N_REDUCED, len));
    upper += top;
    let mut lower = closed.view_mut((N_REDUCED, 0), (l.n, len));
    lower += &l.e * dt;
    let schur =
        nalgebra::linalg::Schur::try_new(closed, f64::EPSILON, linearize::SCHUR_MAX_ITERATIONS)
            .ok_or(ClosedLoopError::EigenBudget(
                linearize::SCHUR_MAX_ITERATIONS,
            ))?;
    let mut out: Vec<Complex<f64>> = schur
        .complex_eigenvalues()
        .iter()
        .map(|mu| mu.ln() / dt)
        .collect();
    out.sort_by(|a, b| b.re.total_cmp(&a.re).then(a.im.total_cmp(&b.im)));
    Ok(out)
}

/// The least stable closed-loop eigenvalue at one lean.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlowestPole {
    /// Point-mass lean of the turn [deg].
    pub lean_deg: f64,
    /// Real part [1/s]: positive, the rider cannot hold the turn.
    pub re: f64,
    /// Imaginary part [rad/s] (the positive one of a pair).
    pub im: f64,
}

/// The least stable closed-loop pole of `rider` on `model` at each
/// point-mass lean of `leans_deg` [deg] at `speed` [m/s], control period
/// `dt` [s], in the leans' order.
pub fn slowest_poles(
    model: &Model,
    rider: &RiderSpec,
    speed: f64,
    leans_deg: &[f64],
    dt: f64,
) -> Vec<Result<SlowestPole, ClosedLoopError>> {
    let g = model.vehicle().gravity;
    leans_deg
        .iter()
        .map(|&lean| {
            let turn = linear_turn(model, speed, g * lean.to_radians().tan() / speed)?;
            let l = closed_loop_eigenvalues(&turn, rider, dt)?;
            let top = l[0];
            Ok(SlowestPole {
                lean_deg: lean,
                re: top.re,
                im: top.im.abs(),
            })
        })
        .collect()
}

/// Poles faster than this [rad/s] are the chassis's and the inner loop's
/// (weave, wobble, the roll loop); slower ones the rider's slow loops (the
/// speed loop, the outer yaw-rate loop).
pub const FAST_POLE_RADPS: f64 = 2.0;
/// Least decay rate every closed-loop pole of a designed rider must have
/// at every lean [1/s]: a time constant under 100 s, so that the sweep's
/// 60 s turn settles (the paper's speed loop alone decays at 0.013 1/s).
pub const MIN_DECAY_PER_S: f64 = 0.01;

/// The design criterion of a rider over a set of turns.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Margins {
    /// Largest real part of any closed-loop pole over the turns [1/s].
    pub slowest_re: f64,
    /// Largest real part of the poles with |λ| > [`FAST_POLE_RADPS`] [1/s].
    pub fast_re: f64,
}

impl Margins {
    /// Every pole decays at [`MIN_DECAY_PER_S`] or faster.
    pub fn admissible(&self) -> bool {
        self.slowest_re <= -MIN_DECAY_PER_S
    }
}

/// The [`Margins`] of `rider` over `turns` at control period `dt` [s].
pub fn margins(
    turns: &[LinearTurn],
    rider: &RiderSpec,
    dt: f64,
) -> Result<Margins, ClosedLoopError> {
    let mut m = Margins {
        slowest_re: f64::NEG_INFINITY,
        fast_re: f64::NEG_INFINITY,
    };
    for t in turns {
        for l in closed_loop_eigenvalues(t, rider, dt)? {
            m.slowest_re = m.slowest_re.max(l.re);
            if l.norm() > FAST_POLE_RADPS {
                m.fast_re = m.fast_re.max(l.re);
            }
        }
    }
    Ok(m)
}
