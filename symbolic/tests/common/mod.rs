//! Shared helpers of the symbolic model's tests.
#![allow(dead_code)]

use symbolic::{Model, Options};
use vehicle::Vehicle;

/// The default machine of the fixtures.
pub fn vehicle() -> Vehicle {
    Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))
    .expect("fixture")
}

pub fn model(options: Options) -> Model {
    Model::new(&vehicle(), options)
}

/// Deterministic pseudo-random numbers in [lo, hi) (SplitMix64).
pub struct Rng(pub u64);
impl Rng {
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// A random state with roll and steer within the given bounds.
    pub fn state(&mut self, roll: f64, steer: f64) -> ([f64; 7], [f64; 7]) {
        let q = [
            self.range(-50.0, 50.0),
            self.range(-50.0, 50.0),
            self.range(-3.0, 3.0),
            self.range(-roll, roll),
            self.range(-steer, steer),
            self.range(-9.0, 9.0),
            self.range(-9.0, 9.0),
        ];
        let qd = [
            self.range(-20.0, 20.0),
            self.range(-20.0, 20.0),
            self.range(-1.0, 1.0),
            self.range(-2.0, 2.0),
            self.range(-3.0, 3.0),
            self.range(-80.0, 0.0),
            self.range(-80.0, 0.0),
        ];
        (q, qd)
    }
}
