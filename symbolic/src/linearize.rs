//! Linearization and modal analysis about straight running or a trim.

use serde::{Deserialize, Serialize};

use nalgebra::{Complex, SMatrix, SVector};
use num_dual::DualSVec64;
use vehicle::Scalar;

use crate::coords::{DELTA, PHI, PSI, THETA_F, THETA_R, X, Y};
use crate::dynamics;
use crate::trim::{self, TrimError, TrimTarget};
use crate::{Inputs, Model, State};

/// Name of a mode, from its eigenvector and frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    Weave,
    Wobble,
    Capsize,
    WheelSpin,
    Longitudinal,
    Other,
}

/// One eigenvalue with its mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Eigen {
    /// Real part [1/s].
    pub re: f64,
    /// Imaginary part [rad/s].
    pub im: f64,
    pub mode: Mode,
    /// Damping ratio ζ = −re/|λ| [-].
    pub damping: f64,
    /// Damped frequency im/2π [Hz].
    pub frequency_hz: f64,
}

/// Result of a linearization.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Linearization {
    /// Speed of the operating point [m/s].
    pub speed: f64,
    /// Eigenvalues, one per conjugate pair (im ≥ 0), sorted by real part descending.
    pub eigen: Vec<Eigen>,
}

/// Dimension of the reduced state z = (φ, δ, u, v, ψ̇, φ̇, δ̇, θ̇r, θ̇f):
/// the positions X, Y, ψ, θr, θf are cyclic and left out.
pub const N_REDUCED: usize = 9;
/// Oscillatory modes above this frequency with steer dominating are wobble [Hz].
pub const WOBBLE_MIN_HZ: f64 = 4.0;
/// Real modes faster than this are wheel-spin or other fast modes [1/s].
pub const FAST_REAL: f64 = 20.0;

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
    let (q, qd) = (&state.q, &state.qd);
    let (s, c) = q[PSI].sin_cos();
    let z0 = [
        q[PHI],
        q[DELTA],
        c * qd[X] + s * qd[Y],
        -s * qd[X] + c * qd[Y],
        qd[PSI],
        qd[PHI],
        qd[DELTA],
        qd[THETA_R],
        qd[THETA_F],
    ];
    let zd: [DualSVec64<N_REDUCED>; N_REDUCED] =
        std::array::from_fn(|i| DualSVec64::from_re(z0[i]).derivative(i));
    let f = reduced(model, &zd, inputs);
    SMatrix::from_fn(|i, j| f[i].eps.0.map_or(0.0, |e| e[j]))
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
    let eigenvalues = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, SCHUR_MAX_ITERATIONS)
        .ok_or(LinearizeError::EigenBudget {
            iterations: SCHUR_MAX_ITERATIONS,
        })?
        .complex_eigenvalues();
    let mut raw: Vec<(Complex<f64>, [f64; N_REDUCED])> = eigenvalues
        .iter()
        .filter(|l| l.im >= 0.0)
        .map(|&l| (l, participation(&a, l, speed, radius)))
        .collect();
    raw.sort_by(|x, y| y.0.re.total_cmp(&x.0.re).then(x.0.im.total_cmp(&y.0.im)));
    let modes = name_modes(&raw);
    let eigen = raw
        .iter()
        .zip(modes)
        .map(|((l, _), mode)| Eigen {
            re: l.re,
            im: l.im,
            mode,
            damping: if l.norm() > 0.0 {
                -l.re / l.norm()
            } else {
                0.0
            },
            frequency_hz: l.im / (2.0 * std::f64::consts::PI),
        })
        .collect();
    Ok(Linearization { speed, eigen })
}

/// Magnitudes of an eigenvector's components, made comparable: angles [rad],
/// rates divided by |λ| (→ angles), u and v divided by the speed, wheel
/// spins times R over the speed.
fn participation(
    a: &SMatrix<f64, N_REDUCED, N_REDUCED>,
    l: Complex<f64>,
    speed: f64,
    radius: f64,
) -> [f64; N_REDUCED] {
    let ac = a.map(|x| Complex::new(x, 0.0));
    let shift = l + Complex::new(1e-9 * (1.0 + l.norm()), 0.0);
    let m = ac - SMatrix::<Complex<f64>, N_REDUCED, N_REDUCED>::identity() * shift;
    let lu = m.lu();
    let mut x = SVector::<Complex<f64>, N_REDUCED>::from_element(Complex::new(1.0, 0.0));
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

fn name_modes(raw: &[(Complex<f64>, [f64; N_REDUCED])]) -> Vec<Mode> {
    let mut modes = vec![Mode::Other; raw.len()];
    let hz = |l: &Complex<f64>| l.im / (2.0 * std::f64::consts::PI);
    let steer_led = |p: &[f64; N_REDUCED]| p[1] > p[0];
    // Wobble: the fastest steer-dominated oscillation above WOBBLE_MIN_HZ.
    let wobble = raw
        .iter()
        .enumerate()
        .filter(|(_, (l, p))| l.im > 0.0 && hz(l) >= WOBBLE_MIN_HZ && steer_led(p))
        .max_by(|a, b| a.1.0.im.total_cmp(&b.1.0.im))
        .map(|(i, _)| i);
    if let Some(i) = wobble {
        modes[i] = Mode::Wobble;
    }
    // Weave: the slowest other oscillation with roll taking part.
    let weave = raw
        .iter()
        .enumerate()
        .filter(|(i, (l, _))| l.im > 0.0 && Some(*i) != wobble)
        .min_by(|a, b| a.1.0.im.total_cmp(&b.1.0.im))
        .map(|(i, _)| i);
    if let Some(i) = weave {
        modes[i] = Mode::Weave;
    }
    // Real modes: wheel spin and longitudinal by their dominant component,
    // capsize the slow roll-dominated one.
    let mut capsize: Option<(usize, f64)> = None;
    for (i, (l, p)) in raw.iter().enumerate() {
        if l.im != 0.0 {
            continue;
        }
        let spin = p[7].max(p[8]);
        let lateral = p[0].max(p[1]).max(p[3]);
        let fast = l.re.abs() >= FAST_REAL;
        if fast && spin >= lateral {
            modes[i] = Mode::WheelSpin;
        } else if !fast && p[2].max(spin) > lateral {
            modes[i] = Mode::Longitudinal;
        } else if l.re.abs() < FAST_REAL
            && p[0] >= p[1]
            && capsize.is_none_or(|(_, share)| p[0] > share)
        {
            capsize = Some((i, p[0]));
        }
    }
    if let Some((i, _)) = capsize {
        modes[i] = Mode::Capsize;
    }
    modes
}
