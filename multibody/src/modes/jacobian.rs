//! The operating point (straight running held by the machine's own speed
//! loop) and the Jacobian of the step map about it by central differences.

use rapier3d_f64::na::{Complex, DMatrix};

use crate::actuation::Inputs;
use crate::engine::Sets;
use crate::machine::Machine;
use crate::modes::ModesError;
use crate::modes::state::{self, Component, StateLayout};
use crate::settle::{SpeedLoop, Until};

pub use crate::settle::{SETTLE_INTEGRAL_TIME_S, SETTLE_SPEED_TIME_CONSTANT_S};

/// Characteristic size of each component, the unit of its perturbation.
fn scale(c: Component) -> f64 {
    use Component::*;
    /// [rad]
    const ANGLE: f64 = 1e-2;
    /// [m]
    const LENGTH: f64 = 1e-3;
    /// [m/s]
    const SPEED: f64 = 1e-1;
    /// [rad/s]
    const RATE: f64 = 1e-1;
    /// [rad/s] of wheel spin (≈ SPEED / R)
    const SPIN: f64 = 3e-1;
    /// [-]
    const SLIP: f64 = 1e-3;
    match c {
        Roll | Pitch | Steer | Swingarm => ANGLE,
        Height | Fork => LENGTH,
        U | V | W | ForkRate => SPEED,
        RollRate | PitchRate | YawRate | SteerRate | SwingarmRate => RATE,
        RearSpin | FrontSpin => SPIN,
        RearLambda | RearTanAlpha | FrontLambda | FrontTanAlpha => SLIP,
    }
}

/// The straight-running operating point of a machine.
pub struct Nominal {
    /// The world at the operating point (after settling).
    pub sets: Sets,
    /// Its reduced state, lateral components set to exactly zero.
    pub z: Vec<f64>,
    /// The constant inputs holding it (drive torque split as the vehicle's).
    pub inputs: Inputs,
    /// The state's layout.
    pub layout: StateLayout,
    /// |u − speed| at the end of the settling run [m/s].
    pub speed_error_mps: f64,
    /// The speed asked for [m/s].
    pub speed: f64,
}

/// Settle the machine in straight running at `speed` [m/s] for `settle_s`
/// [s]: start rolling without slip, the modal speed loop
/// ([`SpeedLoop::modal`]: PI on the drive torque split by the vehicle's
/// front share, the drag times the rear radius fed forward) holds the
/// forward speed of A; then freeze the torque. A start the work budget
/// cannot step is refused first ([`Machine::check_step_cost`]).
pub fn settle(m: &mut Machine, speed: f64, settle_s: f64) -> Result<Nominal, ModesError> {
    m.set_straight_running(speed);
    m.check_step_cost()?;
    let speed_loop = SpeedLoop::modal(m, speed);
    let run = speed_loop
        .run(
            m,
            speed,
            Until::Elapsed {
                duration_s: settle_s,
            },
        )
        .map_err(ModesError::Settle)?;
    let inputs = speed_loop.inputs(run.command_nm);
    let layout = StateLayout::of(m);
    let mut z = state::get(m, &layout);
    // Straight running is mirror-symmetric: remove the round-off asymmetry.
    for (zi, c) in z.iter_mut().zip(&layout.components) {
        if c.is_lateral() {
            *zi = 0.0;
        }
    }
    Ok(Nominal {
        sets: m.state.sets.clone(),
        z,
        inputs,
        layout,
        speed_error_mps: (m.observe().common.u - speed).abs(),
        speed,
    })
}

/// The step map over `horizon_s` [s]: set z, advance with the nominal inputs
/// held, read z.
pub fn flow(
    m: &mut Machine,
    nominal: &Nominal,
    z: &[f64],
    horizon_s: f64,
) -> Result<Vec<f64>, ModesError> {
    state::set(m, &nominal.sets, &nominal.layout, z);
    m.advance(&nominal.inputs, horizon_s)
        .map_err(ModesError::Perturbed)?;
    Ok(state::get(m, &nominal.layout))
}

/// ∂z(T)/∂z(0) by central differences, perturbation `fraction` of each
/// component's characteristic size.
pub fn step_map_jacobian(
    m: &mut Machine,
    nominal: &Nominal,
    horizon_s: f64,
    fraction: f64,
) -> Result<DMatrix<f64>, ModesError> {
    let n = nominal.layout.len();
    let mut jac = DMatrix::zeros(n, n);
    for j in 0..n {
        let h = fraction * scale(nominal.layout.components[j]);
        let mut zp = nominal.z.clone();
        zp[j] += h;
        let mut zm = nominal.z.clone();
        zm[j] -= h;
        let fp = flow(m, nominal, &zp, horizon_s)?;
        let fm = flow(m, nominal, &zm, horizon_s)?;
        for i in 0..n {
            jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    Ok(jac)
}

/// Continuous-time eigenvalue λ = ln(μ)/T of a step-map eigenvalue μ
/// (principal branch) [1/s].
pub fn continuous(mu: Complex<f64>, horizon_s: f64) -> Complex<f64> {
    mu.ln() / horizon_s
}
