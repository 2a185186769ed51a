//! Speed of the symbolic model: one right-hand-side evaluation and 30 s runs
//! of the paper's steady turn (Sec. VII) with the inputs updated at 100 Hz
//! and 1 kHz by a proportional rider (so they change at every update, as the
//! PI rider's do), on one core, for the continuous zero-order hold and the
//! former restart-each-interval path (AD) or the opt-in Adams–Bashforth
//! path (generated); and the same 30 s as one interval.
//! Real-time factor = 30 s / (time per run). Each with the generated
//! closed-form evaluation (the default) and the AD reference
//! ([`Evaluator`]).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use symbolic::dynamics::state_derivative;
use symbolic::sim::{SimConfig, Simulator, Stepping};
use symbolic::trim::{Trim, TrimTarget, solve};
use symbolic::{Evaluator, Inputs, Model, Options};
use vehicle::Vehicle;

/// Simulated time of one run [s].
const RUN_S: f64 = 30.0;
/// Yaw-rate gain of the benchmark's rider [N m per rad/s] (the paper's P2).
const YAW_RATE_GAIN: f64 = 50.0;
/// Speed gain of the benchmark's rider [N m per m/s] (the paper's P1).
const SPEED_GAIN: f64 = 2.0;

fn model(evaluation: Evaluator) -> Model {
    let v = Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))
    .unwrap();
    Model::new(
        &v,
        Options {
            evaluation,
            ..Options::default()
        },
    )
}

/// 30 s of the trimmed turn with the inputs updated every `period_s` [s].
fn closed_loop(m: &Model, trim: &Trim, target: &TrimTarget, config: SimConfig, period_s: f64) {
    let mut sim = Simulator::new(m, trim.state, config);
    for _ in 0..(RUN_S / period_s).round() as usize {
        let obs = sim.observe();
        let u = Inputs {
            tau_rear: trim.inputs.tau_rear + SPEED_GAIN * (target.speed - obs.speed),
            tau_front: trim.inputs.tau_front,
            tau_steer: trim.inputs.tau_steer - YAW_RATE_GAIN * (target.yaw_rate - obs.yaw_rate),
        };
        sim.advance(&u, period_s).unwrap();
    }
    black_box(sim.state().q);
}

fn benches(c: &mut Criterion) {
    let target = TrimTarget {
        speed: 15.0,
        yaw_rate: 0.075,
        front_split: 0.0,
    };
    let evaluators = [("ad", Evaluator::Ad), ("generated", Evaluator::Generated)];
    let t = solve(&model(Evaluator::Ad), &target).unwrap();
    let x: [f64; 14] = std::array::from_fn(|i| {
        if i < 7 {
            t.state.q[i]
        } else {
            t.state.qd[i - 7]
        }
    });
    let mut g = c.benchmark_group("rhs_eval");
    for (name, evaluation) in evaluators {
        let m = model(evaluation);
        g.bench_function(name, |b| {
            b.iter(|| state_derivative(&m, black_box(&x), black_box(&t.inputs)))
        });
    }
    g.finish();
    let mut g = c.benchmark_group("steady_turn_30s");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(5));
    for (ename, evaluation) in evaluators {
        let m = model(evaluation);
        let mut variants = vec![("continuous", Stepping::Continuous)];
        if evaluation == Evaluator::Ad {
            variants.push(("restart", Stepping::RestartEachInterval));
        } else {
            variants.push(("adams", Stepping::AdamsBashforth));
            variants.push(("exponential", Stepping::ExponentialAdams));
        }
        for (name, stepping) in variants {
            let config = SimConfig {
                stepping,
                ..SimConfig::default()
            };
            for (rate, period) in [("100hz", 1e-2), ("1khz", 1e-3)] {
                g.bench_function(format!("{ename}_{name}_control_{rate}"), |b| {
                    b.iter(|| closed_loop(&m, &t, &target, config, period))
                });
            }
        }
        g.bench_function(format!("{ename}_one_interval"), |b| {
            b.iter(|| {
                let mut sim = Simulator::new(&m, t.state, SimConfig::default());
                sim.advance(&t.inputs, RUN_S).unwrap();
                black_box(sim.state().q)
            })
        });
    }
    g.finish();
}

criterion_group!(rhs, benches);
criterion_main!(rhs);
