//! Print the machine's modes about straight running:
//! `cargo run --release -p multibody --example modes -- [full|equivalent|torus] [speeds...]`.

use multibody::Config;
use multibody::modes::{Settings, analyse};

/// The torus-equivalent machine without the `equivalent` overrides, so
/// that each physics can be switched on alone (stiff radial tires are lost).
fn step_base() -> Config {
    Config {
        thin_tires: false,
        suspension: multibody::Suspension::Locked,
        relaxation: false,
        tire_law: multibody::TireLaw::Paper,
        tire_loads: multibody::TireLoads::Static,
        drag_at_ground: true,
        ..Config::default()
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let config = match args.first().map(String::as_str) {
        Some("equivalent") => Config::equivalent(),
        Some("torus") => Config::equivalent_torus(),
        // The steps from the torus-equivalent machine to the full one.
        Some("torus_soft") => step_base(),
        Some("torus_suspension") => Config {
            suspension: multibody::Suspension::Free,
            ..step_base()
        },
        Some("torus_suspension_pacmc") => Config {
            suspension: multibody::Suspension::Free,
            tire_law: multibody::TireLaw::PacMc,
            ..step_base()
        },
        Some("torus_suspension_pacmc_relaxation") => Config {
            suspension: multibody::Suspension::Free,
            tire_law: multibody::TireLaw::PacMc,
            relaxation: true,
            ..step_base()
        },
        Some("torus_pacmc") => Config {
            tire_law: multibody::TireLaw::PacMc,
            ..step_base()
        },
        Some("torus_relaxation") => Config {
            relaxation: true,
            ..step_base()
        },
        Some("torus_dynamic_loads") => Config {
            tire_loads: multibody::TireLoads::Dynamic,
            drag_at_ground: false,
            ..step_base()
        },
        Some("full_thin") => Config {
            thin_tires: true,
            ..Config::default()
        },
        Some("full_dt05") => Config {
            dt_s: 5e-4,
            ..Config::default()
        },
        Some("torus_dt05") => Config {
            dt_s: 5e-4,
            ..Config::equivalent_torus()
        },
        Some("equivalent_dt05") => Config {
            dt_s: 5e-4,
            ..Config::equivalent()
        },
        _ => Config::default(),
    };
    let speeds: Vec<f64> = args.iter().skip(1).filter_map(|s| s.parse().ok()).collect();
    let v = vehicle::Vehicle::from_file("fixtures/vehicles/paper_awd.toml").expect("vehicle");
    for speed in if speeds.is_empty() {
        vec![15.0]
    } else {
        speeds
    } {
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
                    println!(
                        "  {:>14} {:>12.5} {:>12.5}  {:>8.3} Hz",
                        format!("{:?}", e.mode),
                        e.re,
                        e.im,
                        e.frequency_hz
                    );
                }
            }
            Err(e) => println!("speed {speed}: {e}"),
        }
    }
}
