//! Steady turning: the trim for a speed, a yaw rate and a drive split.

use serde::{Deserialize, Serialize};

use nalgebra::{SMatrix, SVector};
use num_dual::DualSVec64;
use vehicle::Scalar;

use crate::balance::{self, Balance};
use crate::coords::{DELTA, N_DOF, THETA_F, THETA_R, X, Y};
use crate::dynamics;
use crate::sim::{WheelSignals, observe};
use crate::{Inputs, Model, State};

/// What the steady turn must achieve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrimTarget {
    /// Horizontal speed of A [m/s].
    pub speed: f64,
    /// Yaw rate ψ̇ [rad/s], positive turning right.
    pub yaw_rate: f64,
    /// Front share ξ of the total drive torque [-].
    pub front_split: f64,
}

/// A solved steady turn.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trim {
    /// The target it achieves.
    pub target: TrimTarget,
    /// The steady state (X = Y = ψ = θ = 0).
    pub state: State,
    /// The inputs holding it.
    pub inputs: Inputs,
    /// Roll φ [rad].
    pub roll: f64,
    /// Steer δ [rad].
    pub steer: f64,
    /// Sideslip of A, atan(v/u) [rad].
    pub sideslip: f64,
    /// Turn radius of A, speed / yaw rate [m].
    pub radius: f64,
    /// Rear tire slips, camber, forces and load at the trim.
    pub rear: WheelSignals,
    /// Front tire slips, camber, forces and load at the trim.
    pub front: WheelSignals,
    /// Power of the drive torques [W].
    pub drive_power: f64,
    /// Newton–Euler balances at the trim (eqs. 29–31).
    pub balance: Balance,
    /// Newton iterations used [-].
    pub iterations: usize,
    /// Final residual norm of the equations of motion [N, N m].
    pub residual: f64,
}

/// Why a trim was not found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrimError {
    /// A field of the [`TrimTarget`] breaks its rule (speed positive, yaw
    /// rate finite, front split in [0, 1]).
    #[error("trim target {field} = {value_} is invalid: {rule}", value_ = vehicle::fmt_value(*.value))]
    Invalid {
        /// The target's field: `speed`, `yaw_rate` or `front_split`.
        field: &'static str,
        /// Its value, in the field's unit (m/s, rad/s or -).
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
    /// Newton converged to a root no machine rides: |roll| or |steer| past
    /// [`MAX_ROLL_RAD`] or [`MAX_STEER_RAD`], a lateral speed of A not below
    /// the speed, or a non-finite unknown.
    #[error("the solution found is no steady turn (roll {roll_} rad, steer {steer_} rad)", roll_ = vehicle::fmt_value(*.roll), steer_ = vehicle::fmt_value(*.steer))]
    Unphysical {
        /// Roll φ of that root [rad].
        roll: f64,
        /// Steer δ of that root [rad].
        steer: f64,
    },
    /// Newton spent [`MAX_ITERATIONS`], met a singular Jacobian, or its line
    /// search found no finite residual ([`NewtonStop`] says which).
    #[error("Newton did not converge in {iterations} iterations (residual {residual_}): {why} at roll {roll_} rad, steer {steer_} rad", residual_ = vehicle::fmt_value(*.residual), roll_ = vehicle::fmt_value(*.roll), steer_ = vehicle::fmt_value(*.steer))]
    NoConvergence {
        /// Newton iterations done [-].
        iterations: usize,
        /// Residual norm of the equations of motion there [N, N m].
        residual: f64,
        /// What stopped Newton: its iteration budget, a singular Jacobian
        /// or no finite trial along the step.
        why: NewtonStop,
        /// Roll φ of the last iterate [rad].
        roll: f64,
        /// Steer δ of the last iterate [rad].
        steer: f64,
    },
}

/// What stopped a Newton solve short of convergence.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum NewtonStop {
    /// [`MAX_ITERATIONS`] spent.
    #[error("iteration budget spent")]
    Budget,
    /// The Jacobian of the residual could not be factored.
    #[error("singular Jacobian")]
    Singular,
    /// Every trial of the line search, down to [`MIN_STEP_FRACTION`], gave a
    /// non-finite residual.
    #[error("no finite trial along the step")]
    NotFinite,
}

/// Newton iteration limit.
pub const MAX_ITERATIONS: usize = 60;
/// Convergence: residual norm of the EOMs [N, N m], the floor for a
/// machine of ordinary stiffness.
pub const TOLERANCE: f64 = 1e-9;
/// Convergence relative to the problem's scale: the residual may also be
/// this many times the round-off floor ε·‖|J|·|z|‖ (the residual a change of
/// one ulp in every unknown makes), so stiff tires (B·C·D ≈ 1e8, whose
/// floor is ≈ 1e-8) converge too [-].
pub const ROUNDOFF_FACTOR: f64 = 64.0;

/// Yaw-rate steps of the continuation that [`solve`] falls back on when
/// Newton from the kinematic start fails: the trims at (k / n) ψ̇ for
/// k = 1..n, each started from the one before (k = 1 from the kinematic
/// start), so the last is the target's [-].
pub const CONTINUATION_STEPS: usize = 8;

/// Smallest fraction of a Newton step the backtracking tries [-].
pub const MIN_STEP_FRACTION: f64 = 1e-3;

/// Largest |roll| a trim may have [rad] (a lean past 80° is no steady turn).
pub const MAX_ROLL_RAD: f64 = 1.4;
/// Largest |steer| a trim may have [rad] (the steering lock region).
pub const MAX_STEER_RAD: f64 = 0.7;

/// Number of trim unknowns: φ, δ, v, θ̇r, θ̇f, τ, τd.
const N: usize = 7;

/// State of the steady turn for unknowns z (ψ = 0, A at the origin).
fn state_of<S: Scalar>(t: &TrimTarget, z: &[S; N]) -> ([S; N_DOF], [S; N_DOF]) {
    let v = z[2];
    let u = (S::from(t.speed * t.speed) - v * v).sqrt();
    let zero = S::zero();
    let q = [zero, zero, zero, z[0], z[1], zero, zero];
    let qd = [u, v, S::from(t.yaw_rate), zero, zero, z[3], z[4]];
    (q, qd)
}

/// EOM residual M q̈ − Q − f at the steady accelerations Ẍ = −ψ̇ v, Ÿ = ψ̇ u.
fn residual<S: Scalar>(m: &Model, t: &TrimTarget, z: &[S; N]) -> [S; N] {
    let (q, qd) = state_of(t, z);
    let ev = dynamics::evaluate(m, &q, &qd);
    let (mut rhs, _) = dynamics::generalized_forces(m, &q, &qd, &ev, &Inputs::default());
    rhs[DELTA] += z[5];
    let (tau_rear, tau_front) = vehicle::split_drive(z[6], t.front_split);
    rhs[THETA_R] -= tau_rear;
    rhs[THETA_F] -= tau_front;
    let r = S::from(t.yaw_rate);
    let mut qdd = [S::zero(); N_DOF];
    qdd[X] = -r * qd[Y];
    qdd[Y] = r * qd[X];
    std::array::from_fn(|i| {
        ev.mass[i]
            .iter()
            .zip(&qdd)
            .fold(-rhs[i] - ev.lagrange[i], |acc, (mij, a)| acc + *mij * *a)
    })
}

/// The convergence tolerance at unknowns `z` with Jacobian `jac`: the larger
/// of [`TOLERANCE`] and [`ROUNDOFF_FACTOR`] times the round-off floor.
fn tolerance(jac: &SMatrix<f64, N, N>, z: &[f64; N]) -> f64 {
    let floor = (0..N)
        .map(|i| {
            let row: f64 = (0..N).map(|j| (jac[(i, j)] * z[j]).abs()).sum();
            row * row
        })
        .sum::<f64>()
        .sqrt()
        * f64::EPSILON;
    if floor.is_finite() {
        TOLERANCE.max(ROUNDOFF_FACTOR * floor)
    } else {
        TOLERANCE
    }
}

fn check(field: &'static str, value: f64, ok: bool, rule: &'static str) -> Result<(), TrimError> {
    if ok {
        Ok(())
    } else {
        Err(TrimError::Invalid { field, value, rule })
    }
}

/// The kinematic turn: lean atan(V r / g), steer w r / (V cos ε), the
/// sideslip velocity b r, rolling wheels and the drive torque of the drag.
fn kinematic_start(model: &Model, target: &TrimTarget) -> [f64; N] {
    let v = model.vehicle();
    let g = &v.geometry;
    let (speed, r) = (target.speed, target.yaw_rate);
    let drag = 0.5 * v.aero.air_density * v.aero.drag_area * speed * speed;
    [
        (speed * r / v.gravity).atan(),
        v.wheelbase() * r / (speed * g.caster.cos()),
        g.b * r,
        -speed / g.rear_radius,
        -speed / g.front_radius,
        0.0,
        drag * g.rear_radius,
    ]
}

/// Newton with exact (AD) Jacobians and backtracking from `z`, within
/// [`MAX_ITERATIONS`]: the unknowns, the iterations and the residual norm.
fn newton(
    model: &Model,
    target: &TrimTarget,
    mut z: [f64; N],
) -> Result<([f64; N], usize, f64), TrimError> {
    let mut res = residual(model, target, &z);
    let mut norm = res.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut iterations = 0;
    let fail = |why, iterations, residual, z: &[f64; N]| TrimError::NoConvergence {
        iterations,
        residual,
        why,
        roll: z[0],
        steer: z[1],
    };
    loop {
        let zd: [DualSVec64<N>; N] =
            std::array::from_fn(|i| DualSVec64::from_re(z[i]).derivative(i));
        let rd = residual(model, target, &zd);
        let jac = SMatrix::<f64, N, N>::from_fn(|i, j| rd[i].eps.0.map_or(0.0, |e| e[j]));
        if norm <= tolerance(&jac, &z) {
            return Ok((z, iterations, norm));
        }
        if iterations == MAX_ITERATIONS {
            return Err(fail(NewtonStop::Budget, iterations, norm, &z));
        }
        iterations += 1;
        let b = SVector::<f64, N>::from_fn(|i, _| -res[i]);
        let Some(step) = jac.lu().solve(&b) else {
            return Err(fail(NewtonStop::Singular, iterations, norm, &z));
        };
        // Backtracking keeps Newton inside the tire law's range far from the guess.
        let mut alpha = 1.0;
        loop {
            let trial: [f64; N] = std::array::from_fn(|i| z[i] + alpha * step[i]);
            let rt = residual(model, target, &trial);
            let nt = rt.iter().map(|x| x * x).sum::<f64>().sqrt();
            if nt.is_finite() && (nt < norm || alpha < MIN_STEP_FRACTION) {
                z = trial;
                res = rt;
                norm = nt;
                break;
            }
            if alpha < MIN_STEP_FRACTION {
                // Every trial non-finite: the line search has its budget too.
                return Err(fail(NewtonStop::NotFinite, iterations, norm, &z));
            }
            alpha *= 0.5;
        }
    }
}

/// The target's fields in their ranges, or the first that is not.
fn validate(target: &TrimTarget) -> Result<(), TrimError> {
    check(
        "speed",
        target.speed,
        target.speed.is_finite() && target.speed > 0.0,
        "must be a positive number of m/s",
    )?;
    check(
        "yaw_rate",
        target.yaw_rate,
        target.yaw_rate.is_finite(),
        "must be a finite number of rad/s",
    )?;
    check(
        "front_split",
        target.front_split,
        (0.0..=1.0).contains(&target.front_split),
        "must lie in [0, 1]",
    )
}

/// Solve the steady turn by Newton with exact (AD) Jacobians from the
/// kinematic start, and when that fails by the continuation in yaw rate
/// ([`CONTINUATION_STEPS`]); `iterations` are the last Newton solve's.
pub fn solve(model: &Model, target: &TrimTarget) -> Result<Trim, TrimError> {
    validate(target)?;
    solve_with(model, target, true)
}

/// [`solve`] without the continuation: Newton from the kinematic start
/// only (what [`solve`] tries first; its failure names why and where).
pub fn solve_direct(model: &Model, target: &TrimTarget) -> Result<Trim, TrimError> {
    validate(target)?;
    solve_with(model, target, false)
}

/// Newton from the kinematic start, then (with `continuation`) the climb in
/// yaw rate when that fails, then the physical check and the report.
fn solve_with(model: &Model, target: &TrimTarget, continuation: bool) -> Result<Trim, TrimError> {
    let mut found = newton(model, target, kinematic_start(model, target));
    if continuation && matches!(found, Err(TrimError::NoConvergence { .. })) {
        // The kinematic start is the point-mass lean; the toroidal model
        // leans further (4.8° more at 45° and 15 m/s), and Newton from there
        // wanders to a steer past 1.2 rad where the front contact has no
        // solution (38°-45°, issue 19): follow the family up in yaw rate.
        let mut z = None;
        for k in 1..CONTINUATION_STEPS {
            let step = TrimTarget {
                yaw_rate: target.yaw_rate * k as f64 / CONTINUATION_STEPS as f64,
                ..*target
            };
            let from = z.unwrap_or_else(|| kinematic_start(model, &step));
            match newton(model, &step, from) {
                Ok((zk, _, _)) => z = Some(zk),
                Err(e) => {
                    z = None;
                    found = Err(e);
                    break;
                }
            }
        }
        if let Some(z) = z {
            found = newton(model, target, z);
        }
    }
    let (z, iterations, norm) = found?;
    // Newton can land on a root no machine rides (a steer past the lock at
    // walking pace): refuse it rather than report it.
    let physical = z.iter().all(|x| x.is_finite())
        && z[0].abs() < MAX_ROLL_RAD
        && z[1].abs() < MAX_STEER_RAD
        && z[2].abs() < target.speed;
    if !physical {
        return Err(TrimError::Unphysical {
            roll: z[0],
            steer: z[1],
        });
    }
    let (speed, r) = (target.speed, target.yaw_rate);
    let (q, qd) = state_of(target, &z);
    let state = State { q, qd };
    let (tau_rear, tau_front) = vehicle::split_drive(z[6], target.front_split);
    let inputs = Inputs {
        tau_rear,
        tau_front,
        tau_steer: z[5],
    };
    let obs = observe(model, 0.0, &state, &inputs);
    Ok(Trim {
        target: *target,
        state,
        inputs,
        roll: z[0],
        steer: z[1],
        sideslip: (qd[Y] / qd[X]).atan(),
        radius: speed / r,
        rear: obs.rear,
        front: obs.front,
        drive_power: obs.drive_power,
        balance: balance::evaluate(model, &state, &inputs),
        iterations,
        residual: norm,
    })
}
