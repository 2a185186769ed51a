//! Shared helpers of the physics checks.
#![allow(dead_code)]

pub mod modal_energy;
pub mod planar;

use multibody::{Config, Machine};

/// The default machine.
pub fn vehicle() -> vehicle::Vehicle {
    vehicle::Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))
    .expect("default vehicle")
}

/// Largest stiffness factor B a file may give (`tires.*.bx`) [-].
pub const MAX_B: f64 = vehicle::ranges::MF_STIFFNESS_FACTOR.max;

/// The Whipple benchmark bicycle (`fixtures/vehicles/benchmark_bicycle.toml`,
/// Meijaard et al. 2007) on moment-free tires of slip stiffness `k` = B C D
/// [N], within the file's ranges: B at most [`MAX_B`], the peak D raised past that.
pub fn benchmark(k: f64) -> vehicle::Vehicle {
    let mut v = vehicle::Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/benchmark_bicycle.toml"
    ))
    .expect("benchmark vehicle");
    for t in [&mut v.tires.rear, &mut v.tires.front] {
        t.bx = (k / (t.cx * t.dx)).min(MAX_B);
        t.dx = k / (t.bx * t.cx);
        t.by = (k / (t.cy * t.dy)).min(MAX_B);
        t.dy = k / (t.by * t.cy);
    }
    v
}

/// A machine of the default vehicle.
pub fn machine(config: &Config) -> Machine {
    Machine::new(&vehicle(), config).expect("machine")
}

/// |a − b| for 3-vectors.
pub fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// |a|.
pub fn norm(a: [f64; 3]) -> f64 {
    dist(a, [0.0; 3])
}
