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
