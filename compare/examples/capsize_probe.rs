//! Capsize-mode probe: a 0.3 s steering-torque pulse at a given speed with
//! the rider holding the speed, then the roll's growth or decay rate, fitted
//! as the slope of ln|φ| over a window, on each step of the model chain
//! (symbolic thin → multibody equivalent → + torus crown radii → + suspension
//! → + PAC-MC → + relaxation → + dynamic loads = full machine).
//!
//! An independent check of the numerical linearization: it uses nothing but
//! time runs through the same `Plant` interface as `awd reproduce`.
//!
//! ```sh
//! cargo run --release -p compare --example capsize_probe -- \
//!     [--vehicle fixtures/vehicles/paper_awd.toml] [--speeds 15] [--pulse -2] \
//!     [--only symbolic,equivalent,+torus,...]
//! ```
//!
//! With `--manoeuvre FILE` (a manoeuvre or sweep file) it runs that file
//! instead on the same models and prints the peak and final roll and the
//! status of each run: the check that a manoeuvre completes on every model.

use std::path::Path;

use anyhow::{Context, Result};
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run;
use compare::scenario::manoeuvre::Manoeuvre;
use compare::symbolic_plant;
use multibody::{Config, Suspension, TireLaw, TireLoads};
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::Vehicle;

/// Pulse start and end [s].
const PULSE_T0_S: f64 = 1.0;
const PULSE_T1_S: f64 = 1.3;
/// Ramp time of each pulse edge (the table needs increasing times) [s].
const PULSE_EDGE_S: f64 = 0.01;
/// Simulated time per run [s].
const DURATION_S: f64 = 30.0;
/// Fit window start [s]: after the weave has died out.
const FIT_T0_S: f64 = 4.0;
/// Fit window end [s], or earlier when |φ| leaves the linear range.
const FIT_T1_S: f64 = 30.0;
/// |φ| beyond which the fit stops (linear range) [rad].
const FIT_MAX_ROLL_RAD: f64 = 0.15;
/// |φ| below which the fit stops (numerical floor) [rad].
const FIT_MIN_ROLL_RAD: f64 = 1e-6;

fn manoeuvre(speed: f64, pulse: f64) -> Result<Manoeuvre> {
    let (t0e, t1e) = (PULSE_T0_S + PULSE_EDGE_S, PULSE_T1_S + PULSE_EDGE_S);
    let text = format!(
        r#"
name = "capsize_probe"
description = "pulse"
duration_s = {DURATION_S}
output_rate_hz = 100.0
control_rate_hz = 100.0
[initial]
speed_mps = {speed}
[inputs.tau_steer]
kind = "table"
t_s = [{PULSE_T0_S}, {t0e}, {PULSE_T1_S}, {t1e}]
value = [0.0, {pulse}, {pulse}, 0.0]
[rider.speed]
target = {{ kind = "constant", value = {speed} }}
kp = 2.0
ki = 210.0
"#
    );
    Ok(Manoeuvre::from_toml_str(&text, Path::new("probe"))?)
}

/// Least-squares slope of ln|φ| against t over the fit window [1/s], with
/// the roll at 1.5 s and 12 s and the run status.
fn fit(r: &run::RunResult) -> (Option<f64>, f64, f64) {
    let mut pts = Vec::new();
    for s in &r.samples {
        let phi = s.observation.roll.abs();
        if s.t_s < FIT_T0_S {
            continue;
        }
        if s.t_s > FIT_T1_S || !(FIT_MIN_ROLL_RAD..=FIT_MAX_ROLL_RAD).contains(&phi) {
            break;
        }
        pts.push((s.t_s, phi.ln()));
    }
    let at = |t: f64| {
        r.samples
            .iter()
            .find(|s| s.t_s >= t)
            .map_or(f64::NAN, |s| s.observation.roll.to_degrees())
    };
    let slope = (pts.len() > 10).then(|| {
        let n = pts.len() as f64;
        let (mt, my) = pts
            .iter()
            .fold((0.0, 0.0), |(a, b), (t, y)| (a + t / n, b + y / n));
        let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| {
            (a + (t - mt) * (y - my), b + (t - mt) * (t - mt))
        });
        sxy / sxx
    });
    (slope, at(1.5), at(12.0))
}

fn chain() -> Vec<(&'static str, Config)> {
    let torus = Config {
        suspension: Suspension::Locked,
        relaxation: false,
        tire_law: TireLaw::Paper,
        tire_loads: TireLoads::Static,
        drag_at_ground: true,
        equivalent: false,
        ..Config::default()
    };
    let susp = Config {
        suspension: Suspension::Free,
        ..torus.clone()
    };
    let pacmc = Config {
        tire_law: TireLaw::PacMc,
        ..susp.clone()
    };
    let relax = Config {
        relaxation: true,
        ..pacmc.clone()
    };
    let dynamic = Config {
        tire_loads: TireLoads::Dynamic,
        ..relax.clone()
    };
    vec![
        ("equivalent", Config::equivalent()),
        ("+torus", torus),
        ("+suspension", susp),
        ("+pacmc", pacmc),
        ("+relaxation", relax),
        ("+dynamic_loads", dynamic),
        ("full(default)", Config::default()),
    ]
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
    };
    let path = arg("--vehicle").unwrap_or_else(|| "fixtures/vehicles/paper_awd.toml".into());
    let speeds: Vec<f64> = arg("--speeds")
        .unwrap_or_else(|| "15".into())
        .split(',')
        .map(str::parse)
        .collect::<Result<_, _>>()
        .context("--speeds")?;
    let pulse: f64 = arg("--pulse").unwrap_or_else(|| "-2".into()).parse()?;
    let only = arg("--only");
    let vehicle = Vehicle::from_file(&path)?;
    if let Some(file) = arg("--manoeuvre") {
        return run_file(&vehicle, &file, only.as_deref());
    }
    println!("# vehicle {path}, pulse {pulse} N m over {PULSE_T0_S}-{PULSE_T1_S} s");
    println!(
        "{:<16} {:>6} {:>10} {:>10} {:>10} {:>10}",
        "model", "V", "rate_1/s", "phi1.5deg", "phi12deg", "status"
    );
    for &speed in &speeds {
        let m = manoeuvre(speed, pulse)?;
        if only
            .as_deref()
            .is_none_or(|o| o.split(',').any(|n| n == "symbolic"))
        {
            let model = Model::new(&vehicle, Options::default());
            let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
            let r = run::run(&mut plant, &m);
            print_row("symbolic", speed, &r);
        }
        for (name, config) in chain() {
            if only
                .as_deref()
                .is_some_and(|o| !o.split(',').any(|n| n == name))
            {
                continue;
            }
            let mut plant = MultibodyPlant::new(&vehicle, &config, &m.initial)?;
            let r = run::run(&mut plant, &m);
            print_row(name, speed, &r);
        }
    }
    Ok(())
}

fn print_row(name: &str, speed: f64, r: &run::RunResult) {
    let (slope, p15, p12) = fit(r);
    let rate = slope.map_or_else(|| "-".to_string(), |s| format!("{s:+.3}"));
    println!(
        "{name:<16} {speed:>6.1} {rate:>10} {p15:>10.3} {p12:>10.3} {:>10}",
        r.status
    );
}

/// Whether `name` is selected by `--only`.
fn selected(only: Option<&str>, name: &str) -> bool {
    only.is_none_or(|o| o.split(',').any(|n| n == name))
}

/// Run a manoeuvre or sweep file on every selected model.
fn run_file(vehicle: &Vehicle, file: &str, only: Option<&str>) -> Result<()> {
    let text = std::fs::read_to_string(file).with_context(|| file.to_string())?;
    let points: Vec<Manoeuvre> = if compare::scenario::sweep::is_sweep_text(&text) {
        let sw = compare::scenario::sweep::SweepManoeuvre::from_file(file)?;
        (0..sw.sweep.front_split.len())
            .filter_map(|i| sw.point(i))
            .collect()
    } else {
        vec![Manoeuvre::from_file(file)?]
    };
    println!(
        "{:<28} {:<16} {:>9} {:>9} {:>9} {:>9} {:>8}",
        "manoeuvre", "model", "peak_deg", "end_deg", "endV_mps", "status", "t_fail"
    );
    for m in &points {
        if selected(only, "symbolic") {
            let model = Model::new(vehicle, Options::default());
            let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
            let r = run::run(&mut plant, m);
            print_file_row(&m.name, "symbolic", &r);
        }
        for (name, config) in chain() {
            if !selected(only, name) {
                continue;
            }
            let mut plant = MultibodyPlant::new(vehicle, &config, &m.initial)?;
            let r = run::run(&mut plant, m);
            print_file_row(&m.name, name, &r);
        }
    }
    Ok(())
}

fn print_file_row(manoeuvre: &str, name: &str, r: &run::RunResult) {
    let peak = r
        .samples
        .iter()
        .map(|s| s.observation.roll.abs())
        .fold(0.0, f64::max)
        .to_degrees();
    let last = r.samples.last().map(|s| s.observation);
    let end = last.map_or(f64::NAN, |o| o.roll.to_degrees());
    let speed = last.map_or(f64::NAN, |o| o.speed);
    let t_fail = r
        .failure_time_s
        .map_or_else(|| "-".to_string(), |t| format!("{t:.2}"));
    println!(
        "{manoeuvre:<28} {name:<16} {peak:>9.2} {end:>9.2} {speed:>9.2} {:>9} {t_fail:>8}",
        r.status
    );
}
