//! The rider's drive controller (issue 17, item 3): the manoeuvre file's
//! `[rider.traction]` and `[rider.distribution]` tables, the fixed split
//! unchanged, the load-proportional estimate against the plant's true
//! loads, the slip-equalising split, and traction control holding its
//! slip target past the tire's peak.

use std::path::Path;

use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{self, RunResult, STATUS_OK};
use compare::scenario::check::ManoeuvreError;
use compare::scenario::distribution::Calibration;
use compare::scenario::traction::DEFAULT_DRIVE_SLIP_TARGET;
use compare::{Manoeuvre, symbolic_plant};
use symbolic::Model;
use symbolic::sim::SimConfig;
use vehicle::Vehicle;

mod common;
use common::fixture;

fn vehicle() -> Vehicle {
    Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap()
}

/// A straight run from 10 m/s under the constant total torque `torque`
/// [N m] with the front split `xi`, on road friction `mu`, with `rider`
/// appended (TOML tables of `[rider.*]`).
fn straight(torque: f64, xi: f64, mu: f64, duration: f64, rider: &str) -> String {
    format!(
        "name = \"t\"\ndescription = \"t\"\nduration_s = {duration}\noutput_rate_hz = 100.0\n\
         control_rate_hz = 1000.0\nfront_split = {xi}\n[initial]\nspeed_mps = 10.0\n\
         [inputs]\ntau_drive = {{ kind = \"constant\", value = {torque} }}\n\
         [road]\nfriction = [{{ x_min = -inf, x_max = inf, y_min = -inf, y_max = inf, scale = {mu} }}]\n\
         {rider}"
    )
}

fn parse(text: &str) -> Result<Manoeuvre, ManoeuvreError> {
    Manoeuvre::from_toml_str(text, Path::new("t.toml"))
}

fn multibody(v: &Vehicle, m: &Manoeuvre, config: multibody::Config) -> RunResult {
    let mut plant = MultibodyPlant::for_manoeuvre(v, &config, m).unwrap();
    let r = run::run(&mut plant, m);
    assert_eq!(r.status, STATUS_OK, "{:?}", r.failure);
    r
}

/// Samples with t ≥ `from` [s].
fn after(r: &RunResult, from: f64) -> impl Iterator<Item = &run::Sample> {
    r.samples.iter().filter(move |s| s.t_s >= from)
}

/// Reference: the manoeuvre format's rule (every error names the file, the
/// field path, the value and the rule; unknown fields refused). Bug caught:
/// a slip target or gain that escapes validation, a misspelt key or
/// strategy silently ignored.
#[test]
fn bad_tables_are_refused_by_field() {
    let bad = |rider: &str| parse(&straight(0.0, 0.0, 1.0, 1.0, rider)).unwrap_err();
    let field = |e: ManoeuvreError| match e {
        ManoeuvreError::Invalid { field, value, .. } => format!("{field} = {value}"),
        ManoeuvreError::Parse { message, .. } => message,
        other => other.to_string(),
    };
    assert_eq!(
        field(bad("[rider.traction]\ndrive_slip_target = 0.0\n")),
        "rider.traction.drive_slip_target = 0"
    );
    assert_eq!(
        field(bad(
            "[rider.traction]\nfront = { brake_slip_target = 2.0 }\n"
        )),
        "rider.traction.front.brake_slip_target = 2"
    );
    assert_eq!(
        field(bad("[rider.traction]\nkp = -1.0\n")),
        "rider.traction.kp = -1"
    );
    assert_eq!(
        field(bad(
            "[rider.distribution]\nkind = \"load_proportional\"\nacceleration_filter_s = -1.0\n"
        )),
        "rider.distribution.acceleration_filter_s = -1"
    );
    assert!(field(bad("[rider.traction]\nslip_targte = 0.1\n")).contains("slip_targte"));
    assert!(
        field(bad("[rider.distribution]\nkind = \"torque_vectoring\"\n"))
            .contains("torque_vectoring")
    );
    assert!(field(bad("[rider.traction]\nslip = \"true\"\n")).contains("true"));
    // The defaults parse.
    let m = parse(&straight(
        0.0,
        0.0,
        1.0,
        1.0,
        "[rider.traction]\n[rider.distribution]\nkind = \"slip_equalising\"\n",
    ))
    .unwrap();
    let t = m.rider.traction.unwrap();
    assert_eq!(t.drive_slip_target, DEFAULT_DRIVE_SLIP_TARGET);
    assert_eq!(t.targets(true), (t.drive_slip_target, t.brake_slip_target));
}

/// Reference: today's fixed split, τwf = ξ τ, τwr = (1 − ξ) τ, from the
/// rider's speed loop (no drive controller). Bug caught: a `kind = "fixed"`
/// table or a traction control that never limits (targets at 1) changing
/// the inputs by a single bit, so that existing runs would move.
#[test]
fn fixed_split_and_idle_traction_control_leave_the_inputs_bit_identical() {
    let v = vehicle();
    let model = Model::new(&v, symbolic::Options::default());
    let base = "name = \"t\"\ndescription = \"t\"\nduration_s = 2.0\noutput_rate_hz = 100.0\n\
                front_split = 0.3\n[initial]\nspeed_mps = 12.0\n\
                [rider.speed]\ntarget = { kind = \"ramp\", t0_s = 0.5, t1_s = 1.5, from = 12.0, to = 13.0 }\n";
    let run_with = |extra: &str| {
        let m = parse(&format!("{base}{extra}")).unwrap();
        let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
        run::run(&mut plant, &m)
    };
    let plain = run_with("");
    assert_eq!(plain.status, STATUS_OK);
    for extra in [
        "[rider.distribution]\nkind = \"fixed\"\n",
        "[rider.traction]\ndrive_slip_target = 1.0\nbrake_slip_target = 1.0\n",
    ] {
        let other = run_with(extra);
        assert_eq!(other.samples.len(), plain.samples.len());
        for (a, b) in plain.samples.iter().zip(&other.samples) {
            assert_eq!(a.inputs, b.inputs, "{extra}");
            assert_eq!(a.observation, b.observation, "{extra}");
        }
    }
}

/// Reference: the plant's true vertical loads (the full multibody machine's
/// tire loads) under a steady drive below the grip limit on μ = 1, against
/// the controller's estimate ξ = l_r / w − (h / w) â / g from the vehicle
/// data and the measured speed. Tolerance: the estimate leaves out the
/// drag's pitch moment D h_D / w, the wheels' spin angular momentum J â / w
/// (both computed here and added to the bound) and the full machine's own
/// departure from the rigid transfer (≤ 15 % of it, tests/traction_limits.rs).
/// Bug caught: an estimate with the transfer's sign wrong (ξ rising with the
/// acceleration), a split that reads the static loads only, an unfiltered
/// difference of the speed (wheel-hop noise in ξ).
#[test]
fn load_proportional_split_follows_the_true_loads() {
    let v = vehicle();
    let text = straight(
        400.0,
        0.0,
        1.0,
        3.0,
        "[rider.distribution]\nkind = \"load_proportional\"\n",
    );
    let m = parse(&text).unwrap();
    let r = multibody(&v, &m, multibody::Config::default());
    let c = Calibration::of_vehicle(&v);
    let (m_tot, w) = (v.total_mass(), v.wheelbase());
    let (rr, rf) = (v.geometry.rear_radius, v.geometry.front_radius);
    let j = (v.wheels.rear.spin_inertia + v.flywheels.rear.ratio * v.flywheels.rear.inertia) / rr
        + v.wheels.front.spin_inertia / rf;
    let mut worst: (f64, f64) = (0.0, 0.0);
    let window: Vec<_> = after(&r, 1.0).collect();
    // The acceleration for the bound: a centred difference over ±SPAN samples.
    const SPAN: usize = 5;
    for k in SPAN..window.len() - SPAN {
        let (s0, s, s1) = (window[k - SPAN], window[k], window[k + SPAN]);
        let o = &s.observation;
        let xi = s.inputs.tau_front / (s.inputs.tau_front + s.inputs.tau_rear);
        let truth = o.front.fz / (o.front.fz + o.rear.fz);
        let a = (s1.observation.speed - s0.observation.speed) / (s1.t_s - s0.t_s);
        let drag = 0.5 * v.aero.air_density * v.aero.drag_area * o.speed.powi(2);
        let weight = m_tot * v.gravity;
        let transfer = c.static_front_share - truth;
        let bound =
            0.002 + (drag * v.aero.cp_height + j * a.abs()) / w / weight + 0.15 * transfer.abs();
        assert!(
            (xi - truth).abs() <= bound,
            "t {}: ξ̂ {xi} vs true share {truth} (bound {bound})",
            s.t_s
        );
        if (xi - truth).abs() > worst.0 {
            worst = ((xi - truth).abs(), bound);
        }
    }
    let last = r.samples.last().unwrap();
    let xi_end = last.inputs.tau_front / (last.inputs.tau_front + last.inputs.tau_rear);
    println!(
        "load-proportional: worst |ξ̂ − true share| {:.4} (bound there {:.4}), ξ̂ at the end {xi_end:.4}",
        worst.0, worst.1
    );
    assert!(
        xi_end < c.static_front_share - 0.02,
        "the split must move to the rear under acceleration: {xi_end}"
    );
}

/// Reference: the strategy's own definition, λr = λf at steady state (the
/// plant's true slips), on μ = 0.3 below the limit. Bug caught: the error's
/// sign reversed (ξ runs to 0 or 1 and one wheel spins), no integral action
/// (a steady slip difference stays), the anti-windup stuck at a bound.
#[test]
fn slip_equalising_split_drives_the_slips_equal() {
    let v = vehicle();
    let text = straight(
        300.0,
        0.0,
        0.3,
        3.0,
        "[rider.distribution]\nkind = \"slip_equalising\"\n",
    );
    let r = multibody(&v, &parse(&text).unwrap(), multibody::Config::equivalent());
    for s in after(&r, 2.0) {
        let o = &s.observation;
        let (lr, lf) = (o.rear.lambda, o.front.lambda);
        assert!(lr > 0.005, "driving: {lr}");
        assert!(
            (lr - lf).abs() < 0.02 * lr,
            "t {}: slips {lr} {lf} not equal",
            s.t_s
        );
    }
    let last = r.samples.last().unwrap().inputs;
    let xi = last.tau_front / (last.tau_front + last.tau_rear);
    println!("slip equalising: ξ at the end {xi:.4}");
    assert!(xi > 0.1 && xi < 0.9, "{xi}");
}

/// Reference: the acceptance rule: with traction control every
/// wheel stays within its target band after the transient; the band here is
/// ±0.01 of slip about the default λ* = 0.1, which on μ = 0.3 lies past the
/// rear tire's peak (≈ 0.05), where an open-loop wheel would spin up
/// without bound. Without it the same throttle spins the rear beyond 0.15
/// (checked first). Bug caught: a limiter unstable past the peak (its gain
/// below the falling slope's), a slip estimate biased by the rolling radius.
#[test]
fn traction_control_holds_the_default_target_past_the_peak() {
    let v = vehicle();
    let open = parse(&straight(300.0, 0.0, 0.3, 0.6, "")).unwrap();
    let mut plant =
        MultibodyPlant::for_manoeuvre(&v, &multibody::Config::default(), &open).unwrap();
    let r = run::run(&mut plant, &open);
    let peak = r
        .samples
        .iter()
        .map(|s| s.observation.rear.lambda)
        .fold(0.0, f64::max);
    assert!(peak >= 0.15, "uncontrolled rear slip peak {peak}");

    let tc = parse(&straight(300.0, 0.0, 0.3, 3.0, "[rider.traction]\n")).unwrap();
    let r = multibody(&v, &tc, multibody::Config::default());
    let mut worst: f64 = 0.0;
    for s in after(&r, 1.0) {
        let l = s.observation.rear.lambda;
        worst = worst.max((l - DEFAULT_DRIVE_SLIP_TARGET).abs());
    }
    println!("traction control: uncontrolled peak {peak:.3}, worst |λr − λ*| after 1 s {worst:.4}");
    assert!(worst < 0.01, "rear slip left its band by {worst}");
}

/// The low-grip fixtures of issue 17, item 4 (`fixtures/manoeuvres/low_grip/`,
/// not yet in the suite), on both multibody configurations.
const LOW_GRIP: [&str; 8] = [
    "accel_mu03_rwd",
    "accel_mu03_rwd_tc",
    "accel_mu03_awd_fixed",
    "accel_mu03_awd_fixed_tc",
    "accel_mu03_awd_load",
    "accel_mu03_awd_load_tc",
    "brake_mu04",
    "brake_mu04_lock_prevention",
];

/// Reference: the acceptance rules for these scenarios: the
/// uncontrolled RWD acceleration on μ = 0.3 spins the rear to a peak
/// |λ| ≥ 0.15, and every case with traction control or lock prevention
/// ends `ok` with every wheel's slip within 0.02 of its band (|λ| ≤ λ* +
/// 0.02) after the first second of full torque. Bug caught: a fixture
/// that no longer parses or whose name is not its file's, a controller
/// that lets a wheel spin or lock in the suite's scenarios.
#[test]
fn low_grip_fixtures_run_with_their_outcomes() {
    let v = vehicle();
    for name in LOW_GRIP {
        let m = Manoeuvre::from_file(fixture(&format!("manoeuvres/low_grip/{name}.toml"))).unwrap();
        assert_eq!(m.name, name);
        for (config_name, config) in [
            ("multibody", multibody::Config::default()),
            ("multibody_equivalent", multibody::Config::equivalent()),
        ] {
            let mut plant = MultibodyPlant::for_manoeuvre(&v, &config, &m).unwrap();
            let r = run::run(&mut plant, &m);
            let peak = |f: fn(&compare::Observation) -> f64| {
                r.samples
                    .iter()
                    .map(|s| f(&s.observation).abs())
                    .fold(0.0, f64::max)
            };
            let (pr, pf) = (peak(|o| o.rear.lambda), peak(|o| o.front.lambda));
            let last = r.samples.last().unwrap().observation;
            println!(
                "{name:28} {config_name:21} {:10} peak |λ| rear {pr:.3} front {pf:.3}; end t {:.2} s, speed {:.2} m/s",
                r.status, last.t, last.speed
            );
            if name == "accel_mu03_rwd" {
                assert!(pr >= 0.15, "{config_name}: uncontrolled rear peak {pr}");
            }
            if let Some(t) = &m.rider.traction {
                assert_eq!(r.status, STATUS_OK, "{name} {config_name}: {:?}", r.failure);
                let (dr, br) = t.targets(false);
                let (df, bf) = t.targets(true);
                for s in after(&r, 1.7) {
                    let o = &s.observation;
                    for (l, d, b) in [(o.rear.lambda, dr, br), (o.front.lambda, df, bf)] {
                        assert!(
                            l <= d + 0.02 && l >= -b - 0.02,
                            "{name} {config_name} t {}: slip {l} outside [-{b}, {d}]",
                            s.t_s
                        );
                    }
                }
            }
        }
    }
}
