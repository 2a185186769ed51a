//! Our side of the sympy/numba peer comparison (`bench/peer/run.py`): the
//! derivative at a given state, µs per right-hand side, and ms per 30 s run,
//! printed as one JSON line. Tires and aero off so that the peer, derived
//! from the printed energies (eqs. 32–43) and V alone, is the same model.
//!
//! Usage: `peer_rhs VEHICLE.toml q0..q6 qd0..qd6 tau_rear tau_front tau_steer`.

use std::hint::black_box;
use std::time::Instant;

use symbolic::dynamics::state_derivative;
use symbolic::integrate::Integrator;
use symbolic::sim::{SimConfig, Simulator};
use symbolic::{Inputs, Model, Options, State};
use vehicle::Vehicle;

/// Right-hand sides timed per repetition [-].
const RHS_CALLS: usize = 200_000;
/// Simulated time of the timed run [s].
const RUN_S: f64 = 30.0;
/// The peer's and our tolerances for the timed run (solve_ivp RK45 alike).
const RTOL: f64 = 1e-8;
const ATOL: f64 = 1e-9;
/// Repetitions; the minimum is reported (shared machine).
const REPEATS: usize = 5;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 18 {
        return Err("usage: peer_rhs VEHICLE.toml q(7) qd(7) tau_rear tau_front tau_steer".into());
    }
    let v = Vehicle::from_file(&args[0])?;
    let nums: Vec<f64> = args[1..]
        .iter()
        .map(|s| s.parse::<f64>())
        .collect::<Result<_, _>>()?;
    let options = Options {
        tires: false,
        aero: false,
        ..Options::default()
    };
    let m = Model::new(&v, options);
    let x: [f64; 14] = std::array::from_fn(|i| nums[i]);
    let u = Inputs {
        tau_rear: nums[14],
        tau_front: nums[15],
        tau_steer: nums[16],
    };
    let d = state_derivative(&m, &x, &u);
    let mut rhs_us = f64::INFINITY;
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        for _ in 0..RHS_CALLS {
            black_box(state_derivative(&m, black_box(&x), black_box(&u)));
        }
        rhs_us = rhs_us.min(t0.elapsed().as_secs_f64() * 1e6 / RHS_CALLS as f64);
    }
    // The timed run: 30 s from the given state, inputs held, one interval.
    let config = SimConfig {
        integrator: Integrator::DormandPrince {
            rtol: RTOL,
            atol: ATOL,
            max_step_s: f64::INFINITY,
        },
        capsize_roll: f64::INFINITY,
        ..SimConfig::default()
    };
    let start = State {
        q: std::array::from_fn(|i| x[i]),
        qd: std::array::from_fn(|i| x[7 + i]),
    };
    let mut run_ms = f64::INFINITY;
    let mut work = (0, 0);
    let mut end = [0.0; 7];
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        let mut sim = Simulator::new(&m, start, config);
        sim.advance(&u, RUN_S)?;
        run_ms = run_ms.min(t0.elapsed().as_secs_f64() * 1e3);
        work = sim.work();
        end = sim.state().q;
    }
    println!(
        "{{\"derivative\": {d:?}, \"rhs_us\": {rhs_us}, \"run_ms\": {run_ms}, \"steps\": {}, \"rhs_evaluations\": {}, \"end_q\": {end:?}}}",
        work.0, work.1
    );
    Ok(())
}
