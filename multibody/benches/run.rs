//! A 30 s run (straight running at 15 m/s, then a gentle steady steer) at
//! the default 1 ms step and at 0.5 ms; prints the real-time factor.

use criterion::{Criterion, criterion_group, criterion_main};
use multibody::{Config, Inputs, Machine};

const SIMULATED_S: f64 = 30.0;
const OUTPUT_S: f64 = 0.01;

fn vehicle() -> vehicle::Vehicle {
    vehicle::Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))
    .expect("default vehicle")
}

/// Rider's lean feedback on the steering torque [N m/rad], [N m s/rad].
const LEAN_GAIN: (f64, f64) = (40.0, 8.0);
/// Lean held in the steady turn [rad].
const TURN_LEAN: f64 = 0.05;

/// The run: 10 s straight, then a steady turn held by a lean feedback.
fn run(m: &mut Machine) {
    m.set_straight_running(15.0);
    let n = (SIMULATED_S / OUTPUT_S).round() as usize;
    for k in 0..n {
        let t = k as f64 * OUTPUT_S;
        let o = m.observe();
        let target = if t > 10.0 { TURN_LEAN } else { 0.0 };
        let inputs = Inputs {
            tau_rear: 31.0,
            tau_steer: LEAN_GAIN.0 * (o.roll - target) + LEAN_GAIN.1 * o.roll_rate,
            ..Inputs::default()
        };
        m.advance(&inputs, OUTPUT_S).expect("benchmark run");
        std::hint::black_box(m.observe());
    }
}

fn bench(c: &mut Criterion) {
    let v = vehicle();
    let mut group = c.benchmark_group("run_30s");
    group.sample_size(10);
    for dt in [1e-3, 0.5e-3] {
        let config = Config {
            dt_s: dt,
            ..Config::default()
        };
        let mut m = Machine::new(&v, &config).expect("machine");
        let start = std::time::Instant::now();
        run(&mut m);
        let wall = start.elapsed().as_secs_f64();
        let o = m.observe();
        println!(
            "dt = {dt} s: 30 s simulated in {wall:.3} s wall = {:.1}× real time (final roll {:.3} rad, yaw rate {:.4} rad/s)",
            SIMULATED_S / wall,
            o.roll,
            o.yaw_rate
        );
        group.bench_function(format!("dt_{}us", (dt * 1e6).round()), |b| {
            b.iter(|| run(&mut m))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
