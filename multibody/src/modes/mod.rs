//! The machine's own modes about straight running, numerically: settle at
//! the speed with its own speed loop, take the Jacobian Φ = ∂z(T)/∂z(0) of
//! the step map over a short horizon T by central differences in the
//! reduced state z (cyclic X, Y, ψ and spin angles removed, see [`state`]),
//! and map its eigenvalues μ to continuous time, λ = ln μ / T.
//!
//! The result has the shape of the symbolic model's linearization (one
//! eigenvalue per conjugate pair, im ≥ 0, sorted by real part descending),
//! with the same JSON names for weave, wobble and capsize. The integrator
//! is rapier's first-order one at `config.dt_s`: λ carries its O(dt) error.

pub mod energy;
pub mod jacobian;
pub mod naming;
pub mod state;

use rapier3d_f64::na::DMatrix;
use serde::{Deserialize, Serialize};
use vehicle::Vehicle;

use crate::config::Config;
use crate::error::{BuildError, Failure};
use crate::machine::Machine;
pub use interface::modes::{Eigen, Linearization, Mode};
pub use naming::ALIAS_LIMIT_RAD;
use naming::Weights;
pub use state::{Component, StateLayout};

/// Default horizon of the step map [s].
pub const DEFAULT_HORIZON_S: f64 = 0.01;
/// Default perturbation, a fraction of each component's characteristic size [-].
pub const DEFAULT_PERTURBATION: f64 = 1e-4;
/// Default settling run before the linearization [s].
pub const DEFAULT_SETTLE_S: f64 = 3.0;

/// How the linearization is taken.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// Horizon T of the step map, rounded to whole steps [s].
    pub horizon_s: f64,
    /// Perturbation as a fraction of each component's size [-].
    pub perturbation: f64,
    /// Settling run at the speed before linearizing [s].
    pub settle_s: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            horizon_s: DEFAULT_HORIZON_S,
            perturbation: DEFAULT_PERTURBATION,
            settle_s: DEFAULT_SETTLE_S,
        }
    }
}

/// A linearization with what it was taken from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// The eigenvalues and names.
    pub linearization: Linearization,
    /// Reduced state components.
    pub layout: StateLayout,
    /// The operating point's reduced state.
    pub nominal: Vec<f64>,
    /// Total drive torque holding the speed [N m].
    pub drive_torque: f64,
    /// |u − speed| at the end of the settling run [m/s].
    pub speed_error_mps: f64,
    /// Horizon actually used (whole steps) [s].
    pub horizon_s: f64,
    /// Largest |Im λ| T over the modes [rad]; below π or frequencies alias.
    pub max_phase_rad: f64,
    /// The step-map Jacobian as measured, row-major (the eigenvalues are
    /// those of its lateral and in-plane blocks, the couplings between them
    /// dropped as the differences' error).
    pub step_map: Vec<Vec<f64>>,
}

/// Why a linearization failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModesError {
    /// The machine could not be built.
    #[error("building the machine: {0}")]
    Build(#[from] BuildError),
    /// A setting is out of range.
    #[error("linearization setting `{field}` = {value}: {rule}")]
    Setting {
        /// The field.
        field: String,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        rule: String,
    },
    /// Straight running failed while settling.
    #[error("settling in straight running: {0}")]
    Settle(Failure),
    /// A perturbed run failed within the horizon.
    #[error("perturbed run: {0}")]
    Perturbed(Failure),
    /// A mode turns by more than [`ALIAS_LIMIT_RAD`] over the horizon.
    #[error("mode at {im} rad/s aliases over the {horizon_s} s horizon; shorten it")]
    Aliased {
        /// Imaginary part [rad/s].
        im: f64,
        /// Horizon [s].
        horizon_s: f64,
    },
}

fn setting(field: &str, value: f64, ok: bool, rule: &str) -> Result<(), ModesError> {
    if ok {
        Ok(())
    } else {
        Err(ModesError::Setting {
            field: field.into(),
            value,
            rule: rule.into(),
        })
    }
}

/// Linearize the machine of `vehicle` in `config` about straight running at
/// `speed` [m/s], with the default [`Settings`].
pub fn straight(
    vehicle: &Vehicle,
    config: &Config,
    speed: f64,
) -> Result<Linearization, ModesError> {
    analyse(vehicle, config, speed, &Settings::default()).map(|a| a.linearization)
}

/// Refuse up front a straight-running start at `speed` [m/s] that the work
/// budget cannot step, by the rule `simulate` applies to a running start
/// ([`Machine::check_step_cost`]: the field and the bound it implies), so
/// that linearizing a machine refuses what simulating it refuses.
pub fn check_start(vehicle: &Vehicle, config: &Config, speed: f64) -> Result<(), BuildError> {
    let mut m = Machine::new(vehicle, config)?;
    m.set_straight_running(speed);
    m.check_step_cost()
}

/// Linearize about straight running at `speed` [m/s] with `settings`.
pub fn analyse(
    vehicle: &Vehicle,
    config: &Config,
    speed: f64,
    settings: &Settings,
) -> Result<Analysis, ModesError> {
    setting(
        "speed",
        speed,
        speed.is_finite() && speed >= crate::slip::MIN_SLIP_SPEED_MPS,
        "must be a finite speed of at least MIN_SLIP_SPEED_MPS",
    )?;
    let h = settings.horizon_s;
    setting("horizon_s", h, h.is_finite() && h > 0.0, "must be positive")?;
    let p = settings.perturbation;
    setting(
        "perturbation",
        p,
        p.is_finite() && p > 0.0 && p < 1.0,
        "must lie in (0, 1)",
    )?;
    let s = settings.settle_s;
    setting(
        "settle_s",
        s,
        s.is_finite() && s >= 0.0,
        "must not be negative",
    )?;
    let mut m = Machine::new(vehicle, config)?;
    let nominal = jacobian::settle(&mut m, speed, settings.settle_s)?;
    about(&mut m, &nominal, settings)
}

/// Linearize a machine about an operating point it has settled at
/// ([`jacobian::settle`]), with the horizon and perturbation of `settings`.
pub fn about(
    m: &mut Machine,
    nominal: &jacobian::Nominal,
    settings: &Settings,
) -> Result<Analysis, ModesError> {
    let (h, p) = (settings.horizon_s, settings.perturbation);
    let speed = nominal.speed;
    let dt = m.desc.config.dt_s;
    let horizon = (h / dt).round().max(1.0) * dt;
    let phi = jacobian::step_map_jacobian(m, nominal, horizon, p)?;
    let weights = Weights { speed };
    let energy = energy::ModalEnergy::of(m, &nominal.sets, &nominal.layout, &nominal.z);
    // Straight running is mirror-symmetric: the exact step map does not
    // couple the lateral components to the in-plane ones, and what the
    // differences leave there is their error. Each block has its own
    // eigenvalues, so two of different blocks that meet (capsize and surge
    // near the capsize speed) stay two real ones of known symmetry instead
    // of a mixed pair (issue 23).
    let lateral: Vec<bool> = nominal
        .layout
        .components
        .iter()
        .map(|c| c.is_lateral())
        .collect();
    let n = phi.nrows();
    let decoupled = DMatrix::from_fn(n, n, |i, j| {
        if lateral[i] == lateral[j] {
            phi[(i, j)]
        } else {
            0.0
        }
    });
    let mut raw: Vec<naming::Raw> = Vec::with_capacity(n);
    for side in [true, false] {
        let block: Vec<usize> = (0..n).filter(|&i| lateral[i] == side).collect();
        if block.is_empty() {
            continue;
        }
        let sub = decoupled.select_rows(&block).select_columns(&block);
        for &mu in sub.complex_eigenvalues().iter().filter(|mu| mu.im >= 0.0) {
            let l = jacobian::continuous(mu, horizon);
            let support: Vec<bool> = lateral.iter().map(|&x| x == side).collect();
            let x = naming::eigenvector(&decoupled, mu, &support);
            let p = naming::participation(&nominal.layout, &x, l, &weights);
            raw.push((l, p, energy.shares(&x)));
        }
    }
    raw.sort_by(|x, y| y.0.re.total_cmp(&x.0.re).then(x.0.im.total_cmp(&y.0.im)));
    let max_phase_rad = raw
        .iter()
        .map(|(l, _, _)| l.im * horizon)
        .fold(0.0, f64::max);
    let modes = naming::name_modes(&raw, horizon);
    let eigen = raw
        .iter()
        .zip(modes)
        .map(|((l, _, _), mode)| Eigen::new(l.re, l.im, mode))
        .collect();
    let drive_torque = nominal.inputs.tau_rear + nominal.inputs.tau_front;
    Ok(Analysis {
        linearization: Linearization { speed, eigen },
        layout: nominal.layout.clone(),
        nominal: nominal.z.clone(),
        drive_torque,
        speed_error_mps: nominal.speed_error_mps,
        horizon_s: horizon,
        max_phase_rad,
        step_map: (0..phi.nrows())
            .map(|i| phi.row(i).iter().copied().collect())
            .collect(),
    })
}
