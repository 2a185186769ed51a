//! Timing of the symbolic model on a shared machine: one right-hand side
//! and 30 s runs of the paper's steady turn (15 m/s, 0.075 rad/s) with the
//! inputs updated at 100 Hz and 1 kHz by a proportional rider, each with
//! the AD reference and the generated evaluation, for the thin-disc model
//! (the default options) and the toroidal one (`Options::toroidal()`, each
//! trimmed for itself). Minimum over repetitions
//! of both the wall time and this thread's CPU time (Linux
//! `/proc/thread-self/schedstat`: the time the thread was on a core, which
//! other sessions' load does not inflate by time slicing). Prints Markdown.
//!
//! Usage: `cargo run --release -p symbolic --example rhs_timing`.

use std::hint::black_box;
use std::time::Instant;

use symbolic::codegen;
use symbolic::coords::{DELTA, PHI};
use symbolic::dynamics::state_derivative;
use symbolic::sim::{SimConfig, Simulator, Stepping};
use symbolic::trim::{Trim, TrimTarget, solve};
use symbolic::{Evaluator, FrontContact, Inputs, Model, Options, pitch};
use vehicle::Vehicle;

/// Right-hand sides per repetition [-].
const RHS_CALLS: usize = 200_000;
/// Repetitions; the minimum is reported [-].
const REPEATS: usize = 7;
/// Simulated time of one run [s].
const RUN_S: f64 = 30.0;
/// The rider's yaw-rate and speed gains [N m per rad/s], [N m per m/s] (P2, P1).
const YAW_RATE_GAIN: f64 = 50.0;
const SPEED_GAIN: f64 = 2.0;

/// CPU time of this thread [s], if the kernel reports it.
fn cpu_s() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// Minimum wall and CPU time of `f` over the repetitions [s].
fn time(mut f: impl FnMut()) -> (f64, f64) {
    let (mut wall, mut cpu) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..REPEATS {
        let (c0, t0) = (cpu_s(), Instant::now());
        f();
        wall = wall.min(t0.elapsed().as_secs_f64());
        if let (Some(a), Some(b)) = (c0, cpu_s()) {
            cpu = cpu.min(b - a);
        }
    }
    (wall, cpu)
}

/// One closed-loop run; the right-hand sides it evaluated.
fn closed_loop(
    m: &Model,
    trim: &Trim,
    target: &TrimTarget,
    period_s: f64,
    stepping: Stepping,
) -> u64 {
    let config = SimConfig {
        stepping,
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(m, trim.state, config);
    for _ in 0..(RUN_S / period_s).round() as usize {
        let obs = sim.observe();
        let u = Inputs {
            tau_rear: trim.inputs.tau_rear + SPEED_GAIN * (target.speed - obs.speed),
            tau_front: trim.inputs.tau_front,
            tau_steer: trim.inputs.tau_steer - YAW_RATE_GAIN * (target.yaw_rate - obs.yaw_rate),
        };
        sim.advance(&u, period_s).expect("the turn runs");
    }
    black_box(sim.state().q);
    sim.work().1
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let v = Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))?;
    let target = TrimTarget {
        speed: 15.0,
        yaw_rate: 0.075,
        front_split: 0.0,
    };
    println!(
        "| tires | evaluation | measure | wall (min of {REPEATS}) | CPU (min of {REPEATS}) | real-time factor (CPU) | RHS per control interval |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (tires, options) in [
        ("thin", Options::default()),
        ("toroidal", Options::toroidal()),
    ] {
        let model = |evaluation| {
            Model::new(
                &v,
                Options {
                    evaluation,
                    ..options
                },
            )
        };
        let trim = solve(&model(Evaluator::Ad), &target)?;
        let x: [f64; 14] = std::array::from_fn(|i| {
            if i < 7 {
                trim.state.q[i]
            } else {
                trim.state.qd[i - 7]
            }
        });
        for (name, evaluation) in [("AD", Evaluator::Ad), ("generated", Evaluator::Generated)] {
            let m = model(evaluation);
            assert_eq!(
                m.uses_generated_evaluation(),
                evaluation == Evaluator::Generated,
                "{tires} {name}: the evaluation timed is the one named"
            );
            let (w, c) = time(|| {
                for _ in 0..RHS_CALLS {
                    black_box(state_derivative(&m, black_box(&x), black_box(&trim.inputs)));
                }
            });
            let n = RHS_CALLS as f64;
            println!(
                "| {tires} | {name} | one RHS | {:.3} µs | {:.3} µs | | |",
                w / n * 1e6,
                c / n * 1e6
            );
            if evaluation == Evaluator::Generated {
                // What the first use of a model costs: its two recordings.
                let (w, c) = time(|| {
                    black_box((codegen::params(&m), codegen::rhs_params(&m)));
                });
                println!(
                    "| {tires} | {name} | recording on first use (evaluation and RHS) | {:.1} ms | {:.1} ms | | |",
                    w * 1e3,
                    c * 1e3
                );
            }
            if options.front_contact == FrontContact::Exact && evaluation == Evaluator::Generated {
                // The part of it that is not generated: the f64 Newton for μ0.
                let (w, c) = time(|| {
                    for _ in 0..RHS_CALLS {
                        black_box(pitch::start(&m, black_box(x[PHI]), black_box(x[DELTA])));
                    }
                });
                println!(
                    "| {tires} | {name} | of which the f64 pitch Newton (`pitch::start`) | {:.3} µs | {:.3} µs | | |",
                    w / n * 1e6,
                    c / n * 1e6
                );
            }
            let mut steppings = vec![("", Stepping::Continuous)];
            if evaluation == Evaluator::Generated {
                steppings.push((", Adams–Bashforth (opt-in)", Stepping::AdamsBashforth));
                steppings.push((", exponential Adams (opt-in)", Stepping::ExponentialAdams));
            }
            for (label, stepping) in steppings {
                for (rate, period) in [("100 Hz", 1e-2), ("1 kHz", 1e-3)] {
                    let mut evaluations = 0;
                    let (w, c) =
                        time(|| evaluations = closed_loop(&m, &trim, &target, period, stepping));
                    println!(
                        "| {tires} | {name} | 30 s turn, inputs at {rate}{label} | {:.1} ms | {:.1} ms | {:.0}× | {:.1} |",
                        w * 1e3,
                        c * 1e3,
                        RUN_S / c,
                        evaluations as f64 * period / RUN_S
                    );
                }
            }
        }
    }
    Ok(())
}
