//! Speed of the symbolic model: one right-hand-side evaluation and a 30 s
//! run of the paper's steady turn (Sec. VII), on one core.
//! Real-time factor = 30 s / (time per run).

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use symbolic::dynamics::state_derivative;
use symbolic::sim::{SimConfig, Simulator};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn model() -> Model {
    let v = Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))
    .unwrap();
    Model::new(&v, Options::default())
}

fn benches(c: &mut Criterion) {
    let m = model();
    let t = solve(
        &m,
        &TrimTarget {
            speed: 15.0,
            yaw_rate: 0.075,
            front_split: 0.0,
        },
    )
    .unwrap();
    let x: [f64; 14] = std::array::from_fn(|i| {
        if i < 7 {
            t.state.q[i]
        } else {
            t.state.qd[i - 7]
        }
    });
    c.bench_function("rhs_eval", |b| {
        b.iter(|| state_derivative(&m, black_box(&x), black_box(&t.inputs)))
    });
    let mut g = c.benchmark_group("steady_turn_30s");
    g.sample_size(10);
    g.bench_function("dormand_prince_control_1khz", |b| {
        b.iter(|| {
            let mut sim = Simulator::new(&m, t.state, SimConfig::default());
            for _ in 0..30_000 {
                sim.advance(&t.inputs, 1e-3).unwrap();
            }
            black_box(sim.state().q)
        })
    });
    g.bench_function("dormand_prince_control_100hz", |b| {
        b.iter(|| {
            let mut sim = Simulator::new(&m, t.state, SimConfig::default());
            for _ in 0..3_000 {
                sim.advance(&t.inputs, 1e-2).unwrap();
            }
            black_box(sim.state().q)
        })
    });
    g.finish();
}

criterion_group!(rhs, benches);
criterion_main!(rhs);
