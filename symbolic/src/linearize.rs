//! Linearization and modal analysis about straight running or a trim.

use nalgebra::{Complex, SMatrix, SVector};
use num_dual::DualSVec64;
use vehicle::Scalar;

use crate::coords::{DELTA, PHI, PSI, THETA_F, THETA_R, X, Y};
use crate::dynamics;
use crate::trim::{self, TrimError, TrimTarget};
use crate::{Inputs, Model, State};

pub use interface::modes::{Eigen, FAST_REAL, Linearization, Mode, WOBBLE_MIN_HZ};

/// Dimension of the reduced state z = (φ, δ, u, v, ψ̇, φ̇, δ̇, θ̇r, θ̇f):
/// the positions X, Y, ψ, θr, θf are cyclic and left out.
pub const N_REDUCED: usize = 9;
/// The mirror-odd (lateral) components of z: φ, δ, v, ψ̇, φ̇, δ̇.
pub const LATERAL: [usize; 6] = [0, 1, 3, 4, 5, 6];
/// The mirror-even (in-plane) components of z: u, θ̇r, θ̇f.
pub const IN_PLANE: [usize; 3] = [2, 7, 8];

/// Sweep budget of the real Schur decomposition behind the eigenvalues: a
/// 9×9 matrix converges in a few dozen; nalgebra's default is unbounded and
/// loops for ever on a Jacobian with entries of 1e30 (issue 9).
pub const SCHUR_MAX_ITERATIONS: usize = 10_000;

/// Why a linearization failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinearizeError {
    /// The operating point could not be trimmed.
    #[error(transparent)]
    Trim(#[from] TrimError),
    /// The Jacobian has a NaN or infinite entry.
    #[error("the Jacobian of the equations of motion is not finite")]
    NotFinite,
    /// The Schur decomposition ran out of its budget.
    #[error("the eigenvalues did not converge in {iterations} Schur iterations")]
    EigenBudget {
        /// The budget [-].
        iterations: usize,
    },
}

/// Reduced-state derivative ż = F(z) under inputs; u, v are Σ1 velocities of
/// A, so u̇ = Ẍ + ψ̇ v, v̇ = Ÿ − ψ̇ u at ψ = 0.
fn reduced<S: Scalar>(m: &Model, z: &[S; N_REDUCED], u: &Inputs) -> [S; N_REDUCED] {
    let zero = S::zero();
    let q = [zero, zero, zero, z[0], z[1], zero, zero];
    let qd = [z[2], z[3], z[4], z[5], z[6], z[7], z[8]];
    let (qdd, _, _) = dynamics::accelerations(m, &q, &qd, u);
    [
        z[5],
        z[6],
        qdd[X] + z[4] * z[3],
        qdd[Y] - z[4] * z[2],
        qdd[PSI],
        qdd[PHI],
        qdd[DELTA],
        qdd[THETA_R],
        qdd[THETA_F],
    ]
}

/// Linearize about straight running at `speed` [m/s], with the drive torque
/// that holds the speed (the zero-yaw-rate trim).
pub fn straight(model: &Model, speed: f64) -> Result<Linearization, LinearizeError> {
    let t = trim::solve(
        model,
        &TrimTarget {
            speed,
            yaw_rate: 0.0,
            front_split: model.vehicle().drive.front_split,
        },
    )?;
    about(model, &t.state, &t.inputs)
}

/// The Jacobian ∂ż/∂z at a state (ψ taken as zero) and inputs.
pub fn jacobian(
    model: &Model,
    state: &State,
    inputs: &Inputs,
) -> SMatrix<f64, N_REDUCED, N_REDUCED> {
    let z0 = reduced_state(state);
    let zd: [DualSVec64<N_REDUCED>; N_REDUCED] =
        std::array::from_fn(|i| DualSVec64::from_re(z0[i]).derivative(i));
    let f = reduced(model, &zd, inputs);
    SMatrix::from_fn(|i, j| f[i].eps.0.map_or(0.0, |e| e[j]))
}

/// The reduced state z of `state` (ψ taken as zero): Σ1 velocities of A.
fn reduced_state(state: &State) -> [f64; N_REDUCED] {
    let (q, qd) = (&state.q, &state.qd);
    let (s, c) = q[PSI].sin_cos();
    [
        q[PHI],
        q[DELTA],
        c * qd[X] + s * qd[Y],
        -s * qd[X] + c * qd[Y],
        qd[PSI],
        qd[PHI],
        qd[DELTA],
        qd[THETA_R],
        qd[THETA_F],
    ]
}

/// The input Jacobian ∂ż/∂(τwr, τwf, τ) at a state and inputs, one column
/// per input [unit of ż per N m]. The three torques enter the equations of
/// motion only as generalized forces (eq. 24's Q on θr, θf, δ; the mass
/// matrix and the tire forces do not depend on them), so ż is affine in
/// them and the difference over a unit torque is the derivative, exact up to
/// round-off.
pub fn input_jacobian(model: &Model, state: &State, inputs: &Inputs) -> SMatrix<f64, N_REDUCED, 3> {
    let z0 = reduced_state(state);
    let f0 = reduced(model, &z0, inputs);
    let bumped = |k: usize| {
        let mut u = *inputs;
        match k {
            0 => u.tau_rear += 1.0,
            1 => u.tau_front += 1.0,
            _ => u.tau_steer += 1.0,
        }
        reduced(model, &z0, &u)
    };
    let cols = [bumped(0), bumped(1), bumped(2)];
    SMatrix::from_fn(|i, j| cols[j][i] - f0[i])
}

/// Linearize about a given steady state and inputs; the eigen decomposition
/// is on the [`SCHUR_MAX_ITERATIONS`] budget.
pub fn about(
    model: &Model,
    state: &State,
    inputs: &Inputs,
) -> Result<Linearization, LinearizeError> {
    let a = jacobian(model, state, inputs);
    if a.iter().any(|x| !x.is_finite()) {
        return Err(LinearizeError::NotFinite);
    }
    let speed = state.qd[X].hypot(state.qd[Y]);
    let radius = model.vehicle().geometry.rear_radius;
    let mut raw: Vec<Raw> = Vec::with_capacity(N_REDUCED);
    if mirror_decoupled(&a) {
        // Straight running: the lateral and in-plane motions are exactly
        // apart, so each block has its own eigenvalues, and two of
        // different blocks that meet (capsize and surge near the capsize
        // speed) stay two real ones instead of a round-off pair.
        for (block, lateral) in [(&LATERAL[..], true), (&IN_PLANE[..], false)] {
            let sub = a.select_rows(block).select_columns(block);
            for l in eigenvalues(sub)?.iter().filter(|l| l.im >= 0.0) {
                let p = participation(&a, *l, speed, radius, block);
                raw.push((*l, p, lateral));
            }
        }
    } else {
        let all: Vec<usize> = (0..N_REDUCED).collect();
        let full = a.select_rows(&all).select_columns(&all);
        for l in eigenvalues(full)?.iter().filter(|l| l.im >= 0.0) {
            let p = participation(&a, *l, speed, radius, &all);
            let share = |idx: &[usize]| idx.iter().map(|&i| p[i]).fold(0.0, f64::max);
            raw.push((*l, p, share(&LATERAL) >= share(&IN_PLANE)));
        }
    }
    raw.sort_by(|x, y| y.0.re.total_cmp(&x.0.re).then(x.0.im.total_cmp(&y.0.im)));
    let modes = name_modes(&raw);
    let eigen = raw
        .iter()
        .zip(modes)
        .map(|((l, _, _), mode)| Eigen::new(l.re, l.im, mode))
        .collect();
    Ok(Linearization { speed, eigen })
}

/// One eigenvalue to name: λ [1/s], its participation (see
/// [`participation`]) and whether it is lateral.
type Raw = (Complex<f64>, [f64; N_REDUCED], bool);

/// Whether the Jacobian couples no lateral component to an in-plane one
/// (exactly: straight running's mirror symmetry makes those entries 0).
fn mirror_decoupled(a: &SMatrix<f64, N_REDUCED, N_REDUCED>) -> bool {
    LATERAL.iter().all(|&i| {
        IN_PLANE
            .iter()
            .all(|&j| a[(i, j)] == 0.0 && a[(j, i)] == 0.0)
    })
}

/// Eigenvalues of a square block, on the [`SCHUR_MAX_ITERATIONS`] budget.
fn eigenvalues(
    m: nalgebra::DMatrix<f64>,
) -> Result<nalgebra::DVector<Complex<f64>>, LinearizeError> {
    Ok(
        nalgebra::linalg::Schur::try_new(m, f64::EPSILON, SCHUR_MAX_ITERATIONS)
            .ok_or(LinearizeError::EigenBudget {
                iterations: SCHUR_MAX_ITERATIONS,
            })?
            .complex_eigenvalues(),
    )
}

/// Magnitudes of an eigenvector's components, made comparable: angles [rad],
/// rates divided by |λ| (→ angles), u and v divided by the speed, wheel
/// spins times R over the speed. The inverse iteration starts on the
/// components `block` (a block-diagonal Jacobian keeps it there, exactly).
fn participation(
    a: &SMatrix<f64, N_REDUCED, N_REDUCED>,
    l: Complex<f64>,
    speed: f64,
    radius: f64,
    block: &[usize],
) -> [f64; N_REDUCED] {
    let ac = a.map(|x| Complex::new(x, 0.0));
    let shift = l + Complex::new(1e-9 * (1.0 + l.norm()), 0.0);
    let m = ac - SMatrix::<Complex<f64>, N_REDUCED, N_REDUCED>::identity() * shift;
    let lu = m.lu();
    let mut x = SVector::<Complex<f64>, N_REDUCED>::zeros();
    for &i in block {
        x[i] = Complex::new(1.0, 0.0);
    }
    for _ in 0..3 {
        if let Some(y) = lu.solve(&x) {
            let n = y.norm();
            if n > 0.0 && n.is_finite() {
                x = y / Complex::new(n, 0.0);
            }
        }
    }
    let ln = l.norm().max(1e-9);
    let v = speed.max(1e-9);
    let w = [
        1.0,
        1.0,
        1.0 / v,
        1.0 / v,
        1.0 / ln,
        1.0 / ln,
        1.0 / ln,
        radius / v / ln.max(1.0),
        radius / v / ln.max(1.0),
    ];
    std::array::from_fn(|i| x[i].norm() * w[i])
}

/// Name the in-plane modes (wheel spin the fast real ones, longitudinal
/// the slow real ones), then the lateral ones by the shared rule
/// ([`interface::modes::name_lateral`]).
fn name_modes(raw: &[Raw]) -> Vec<Mode> {
    let mut modes = vec![Mode::Other; raw.len()];
    for (i, (l, _, lateral)) in raw.iter().enumerate() {
        if !lateral && l.im.abs() <= interface::modes::REAL_TOLERANCE {
            modes[i] = if l.re.abs() >= FAST_REAL {
                Mode::WheelSpin
            } else {
                Mode::Longitudinal
            };
        }
    }
    let candidates: Vec<interface::modes::Lateral> = raw
        .iter()
        .map(|(l, p, lateral)| interface::modes::Lateral {
            re: l.re,
            im: l.im,
            lateral: *lateral,
            roll: p[0],
            steer: p[1],
        })
        .collect();
    interface::modes::name_lateral(&candidates, &mut modes);
    modes
}
