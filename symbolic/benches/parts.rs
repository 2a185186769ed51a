//! Cost of the parts of one right-hand-side evaluation.
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use symbolic::dynamics::{evaluate, generalized_forces};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn benches(c: &mut Criterion) {
    let v = Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))
    .unwrap();
    let m = Model::new(&v, Options::default());
    let t = solve(
        &m,
        &TrimTarget {
            speed: 15.0,
            yaw_rate: 0.075,
            front_split: 0.0,
        },
    )
    .unwrap();
    let (q, qd) = (t.state.q, t.state.qd);
    c.bench_function("evaluate_lagrangian", |b| {
        b.iter(|| evaluate(&m, black_box(&q), black_box(&qd)))
    });
    let ev = evaluate(&m, &q, &qd);
    c.bench_function("generalized_forces", |b| {
        b.iter(|| generalized_forces(&m, black_box(&q), black_box(&qd), &ev, &t.inputs))
    });
    c.bench_function("pose_f64", |b| {
        b.iter(|| symbolic::kinematics::pose(&m, black_box(&q)))
    });
}
criterion_group!(parts, benches);
criterion_main!(parts);
