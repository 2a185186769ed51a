//! Driving on the roads of manoeuvre files: the full multibody machine,
//! through the manoeuvre's `[road]` section, against analytic results.

mod common;

use common::fixture;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{self, STATUS_OK};
use compare::{Manoeuvre, RunResult};
use vehicle::Vehicle;

fn vehicle() -> Vehicle {
    Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap()
}

fn drive(v: &Vehicle, m: &Manoeuvre) -> RunResult {
    let mut plant = MultibodyPlant::for_manoeuvre(v, &multibody::Config::default(), m).unwrap();
    run::run(&mut plant, m)
}

/// Mean total drive torque τwr + τwf over samples with t ≥ `from` [N m].
fn mean_drive_torque(r: &RunResult, from: f64) -> f64 {
    let w: Vec<f64> = r
        .samples
        .iter()
        .filter(|s| s.t_s >= from)
        .map(|s| s.inputs.tau_rear + s.inputs.tau_front)
        .collect();
    w.iter().sum::<f64>() / w.len() as f64
}

/// Reference: statics on an incline. At steady speed the drive must add the
/// weight's component along the road, m g sin θ (θ = atan of the 2 % rise),
/// shared as X_r + X_f with τ_i = ρ_i X_i, τwf = ξ τ, τwr = (1 − ξ) τ, so
/// Δτ = m g sin θ / ((1 − ξ)/Rr + ξ/Rf): the machine applies its tire
/// forces at the undeformed tire's lowest point P, at the unloaded radius R
/// from the axle (`multibody::contact`: the rigid-ring refinement ≈ R − δ/3
/// is not modelled), so R is the lever. The same manoeuvre without its
/// `[road]` is the flat baseline (drag and tire losses cancel). Catches a
/// height field that never reaches the plant (Δτ = 0), a road normal or
/// gravity direction wrong on the slope (the weight's component would be
/// lost or doubled), and forces applied at the deflected contact instead of
/// P (the lever R − Z/k is 2.7 % shorter, outside the 1 % tolerance).
/// Measured: Δτ = 14.828 N m, −0.04 % from the reference.
#[test]
fn the_speed_loop_adds_the_slope_s_weight_component() {
    let v = vehicle();
    let slope = Manoeuvre::from_file(fixture("manoeuvres/slope_cruise.toml")).unwrap();
    let mut flat = slope.clone();
    flat.road = None;
    let (on_slope, on_flat) = (drive(&v, &slope), drive(&v, &flat));
    assert_eq!(on_slope.status, STATUS_OK, "{:?}", on_slope.failure);
    assert_eq!(on_flat.status, STATUS_OK, "{:?}", on_flat.failure);

    // The slope of the fixture, from its grid: rise per metre along x.
    let text = std::fs::read_to_string(fixture("roads/slope_2pct.toml")).unwrap();
    let g: multibody::road::HeightGrid = toml::from_str(&text).unwrap();
    let n = g.heights.len();
    let rise = (g.heights[n - 1][0] - g.heights[n - 2][0]) / g.dx;
    let theta = rise.atan();

    let (rho_r, rho_f) = (v.geometry.rear_radius, v.geometry.front_radius);
    let xi = v.drive.front_split;
    let weight_along = v.total_mass() * v.gravity * theta.sin();
    let want = weight_along / ((1.0 - xi) / rho_r + xi / rho_f);

    let from = slope.duration_s - 6.0;
    let got = mean_drive_torque(&on_slope, from) - mean_drive_torque(&on_flat, from);
    let err = (got - want) / want;
    println!(
        "slope {theta:.5} rad: Δτ {got:.4} N m vs m g sinθ R {want:.4} N m ({:+.3} %)",
        100.0 * err
    );
    assert!(err.abs() < 0.01, "Δτ {got} vs {want}");
    let last = on_slope.samples.last().unwrap().observation;
    assert!(
        (last.speed - 15.0).abs() < 0.01,
        "speed held: {}",
        last.speed
    );
}
