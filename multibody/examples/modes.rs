//! Print the machine's modes about straight running:
//! `cargo run --release -p multibody --example modes -- [full|equivalent|torus] [speeds...]`.

use multibody::Config;
use multibody::modes::{Settings, analyse};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let config = match args.first().map(String::as_str) {
        Some("equivalent") => Config::equivalent(),
        Some("torus") => Config::equivalent_torus(),
        _ => Config::default(),
    };
    let speeds: Vec<f64> = args.iter().skip(1).filter_map(|s| s.parse().ok()).collect();
    let v = vehicle::Vehicle::from_file("fixtures/vehicles/paper_awd.toml").expect("vehicle");
    for speed in if speeds.is_empty() { vec![15.0] } else { speeds } {
        let t = std::time::Instant::now();
        match analyse(&v, &config, speed, &Settings::default()) {
            Ok(a) => {
                println!(
                    "speed {speed} m/s: torque {:.3} N m, speed error {:.2e}, max phase {:.3} rad, {:.2} s",
                    a.drive_torque,
                    a.speed_error_mps,
                    a.max_phase_rad,
                    t.elapsed().as_secs_f64()
                );
                for e in &a.linearization.eigen {
                    println!("  {:>14} {:>12.5} {:>12.5}  {:>8.3} Hz", format!("{:?}", e.mode), e.re, e.im, e.frequency_hz);
                }
            }
            Err(e) => println!("speed {speed}: {e}"),
        }
    }
}
