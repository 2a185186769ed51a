//! The manoeuvre half of the range table walked edge by edge (issue 24,
//! item 3): every row of `compare::scenario::ranges` (docs/input-ranges.md)
//! on at least one concrete field of a short manoeuvre that uses it, set to
//! its minimum, maximum and just inside each, simulated on every model and
//! compared (`awd compare`, whose per-model statuses must be `simulate`'s);
//! set just outside, refused naming the field.
//!
//! Reference: the contract of issue 24 and the documented table. Each run
//! must end `ok`, refused naming a field, or failed with a status and its
//! reason, with no NaN recorded; durations past [`RUN_CAP_S`] (the hour)
//! are checked through the loader and the run-size budgets only, as a CI
//! cannot ride for an hour. Time is bounded by the models' own budgets,
//! never by a clock here. Bugs it catches: a range bound that panics, hangs
//! or yields NaN in a run, an unnamed refusal, a failure without a reason,
//! a table row no walk covers. Run with `--nocapture` for the tally.

mod range_walk;

use std::path::Path;

use compare::Manoeuvre;
use compare::parallel::parallel_map;
use compare::scenario::budget;
use compare::scenario::ranges::manoeuvre_ranges;
use compare::single_run;
use range_walk::commands::{self, all_models};
use range_walk::{End, Tally, get, inside, outside, set};
use toml::Table;
use vehicle::{Range, Vehicle};

/// Longest manoeuvre the walk runs [s]; longer ones are loaded and checked
/// against the run budgets only.
const RUN_CAP_S: f64 = 1.0;
/// The documented row of the road's friction scales.
const FRICTION_ROW: &str = "road.friction[i].scale, road.mu_split.{left,right}";
/// Length of the walk's runs [s].
const RUN_S: f64 = 0.2;

/// Open loop: a steering pulse, a sine of drive, a constant torque per wheel.
const OPEN: &str = r#"
name = "walk_open"
description = "open-loop inputs"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 100.0
front_split = 0.0
[initial]
speed_mps = 15.0
roll_rad = 0.0
steer_rad = 0.0
yaw_rate_radps = 0.0
[inputs]
tau_steer = { kind = "pulse", t0_s = 0.05, width_s = 0.1, amplitude = -2.0 }
tau_drive = { kind = "sine", amplitude = 10.0, frequency_hz = 2.0, phase_rad = 0.0, offset = 20.0 }
"#;

/// Constant torques on the handlebar and on each wheel.
const TORQUES: &str = r#"
name = "walk_torques"
description = "constant torques"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 100.0
[initial]
speed_mps = 15.0
[inputs]
tau_steer = { kind = "constant", value = 0.0 }
tau_rear = { kind = "constant", value = 20.0 }
tau_front = { kind = "constant", value = 0.0 }
"#;

/// The rider's speed and yaw-rate loops (the Sec. VII turn's gains).
const YAW: &str = r#"
name = "walk_yaw"
description = "speed and yaw-rate loops"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 100.0
[initial]
speed_mps = 15.0
[rider.speed]
target = { kind = "constant", value = 15.0 }
kp = 2.0
ki = 210.0
[rider.yaw_rate]
target = { kind = "constant", value = 0.075 }
kp = 50.0
ki = 150.0
"#;

/// The rider's roll loop (minor_roll_target's gains), open-loop drive.
const ROLL: &str = r#"
name = "walk_roll"
description = "roll loop"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 100.0
[initial]
speed_mps = 15.0
[inputs]
tau_drive = { kind = "constant", value = 20.0 }
[rider.roll]
target = { kind = "constant", value = 0.05 }
kp = -20.0
ki = -10.0
kd = -4.0
"#;

/// The cascaded rider (`[rider.cascade]`) with the speed loop.
const CASCADE: &str = r#"
name = "walk_cascade"
description = "speed loop and the cascaded yaw-rate loop"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 100.0
[initial]
speed_mps = 15.0
[rider.speed]
target = { kind = "constant", value = 15.0 }
kp = 2.0
ki = 210.0
[rider.cascade]
target = { kind = "constant", value = 0.075 }
roll = { kp = 100.0, ki = 0.0, kd = 0.0 }
yaw_rate = { kp = 0.0, ki = 1.0 }
"#;

/// Traction control with lock prevention on μ = 0.3 under full drive.
const TRACTION: &str = r#"
name = "walk_traction"
description = "traction control on a low-grip road"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 1000.0
front_split = 0.5
[initial]
speed_mps = 10.0
[inputs]
tau_drive = { kind = "ramp", t0_s = 0.0, t1_s = 0.1, from = 0.0, to = 600.0 }
[road]
friction = [{ x_min = -inf, x_max = inf, y_min = -inf, y_max = inf, scale = 0.3 }]
[rider.traction]
drive_slip_target = 0.1
brake_slip_target = 0.1
kp = 200.0
ki = 2000.0
min_speed_mps = 1.0
rear = { drive_slip_target = 0.1 }
"#;

/// A μ-split under the drive: the left half grippier than the right.
const MU_SPLIT: &str = r#"
name = "walk_mu_split"
description = "a mu-split road under drive"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 1000.0
front_split = 0.5
[initial]
speed_mps = 10.0
[inputs]
tau_drive = { kind = "ramp", t0_s = 0.0, t1_s = 0.1, from = 0.0, to = 600.0 }
[road]
mu_split = { y_m = 0.0, left = 1.0, right = 0.3 }
"#;

/// The load-proportional split.
const LOAD_SPLIT: &str = r#"
name = "walk_load_split"
description = "load-proportional split"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 1000.0
[initial]
speed_mps = 10.0
[inputs]
tau_drive = { kind = "constant", value = 300.0 }
[rider.distribution]
kind = "load_proportional"
acceleration_filter_s = 0.05
"#;

/// The slip-equalising split.
const EQUALISING: &str = r#"
name = "walk_equalising"
description = "slip-equalising split"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 1000.0
[initial]
speed_mps = 10.0
[inputs]
tau_drive = { kind = "constant", value = 300.0 }
[rider.distribution]
kind = "slip_equalising"
kp = 1.0
ki = 10.0
"#;

/// The declared outcome of a low-grip run (it changes what the run is
/// judged against, not the run): traction control's base with an `[expected]`.
const EXPECTED: &str = r#"
name = "walk_expected"
description = "declared outcome"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 1000.0
[initial]
speed_mps = 10.0
[inputs]
tau_drive = { kind = "ramp", t0_s = 0.0, t1_s = 0.1, from = 0.0, to = 600.0 }
[road]
friction = [{ x_min = -inf, x_max = inf, y_min = -inf, y_max = inf, scale = 0.3 }]
[expected]
status = ["ok", "tire_lost"]
rear_peak_slip_min = 0.15
target_speed_mps = 15.0
"#;

/// What a walked value fixes beside itself (a consistency rule of the
/// file), so that the edge itself runs.
type Couple = fn(Table, f64) -> Table;

/// Nothing else.
fn alone(d: Table, _: f64) -> Table {
    d
}

/// A duration of a whole number of control periods: 1 kHz below 10 ms.
fn duration_rates(d: Table, x: f64) -> Table {
    let rate = if x < 0.01 { 1000.0 } else { 100.0 };
    set(&set(&d, "control_rate_hz", rate), "output_rate_hz", rate)
}

/// A control rate at least the output rate (a whole multiple of it).
fn output_rates(d: Table, x: f64) -> Table {
    set(&d, "control_rate_hz", x.max(100.0))
}

/// The output at the control rate, over whole periods of at least 0.2 s.
fn control_rates(d: Table, x: f64) -> Table {
    let d = set(&d, "output_rate_hz", x);
    set(&d, "duration_s", (RUN_S * x).ceil().max(1.0) / x)
}

/// Every walk: the documented row, the base file, the concrete field and
/// what it couples.
fn walks() -> Vec<(&'static str, &'static str, &'static str, Couple)> {
    vec![
        ("duration_s", OPEN, "duration_s", duration_rates),
        ("output_rate_hz", OPEN, "output_rate_hz", output_rates),
        ("control_rate_hz", OPEN, "control_rate_hz", control_rates),
        ("initial.speed_mps", OPEN, "initial.speed_mps", alone),
        ("initial.{roll,steer}_rad", OPEN, "initial.roll_rad", alone),
        ("initial.{roll,steer}_rad", OPEN, "initial.steer_rad", alone),
        (
            "initial.yaw_rate_radps",
            OPEN,
            "initial.yaw_rate_radps",
            alone,
        ),
        ("front_split", OPEN, "front_split", alone),
        (FRICTION_ROW, TRACTION, "road.friction[0].scale", alone),
        (FRICTION_ROW, MU_SPLIT, "road.mu_split.left", alone),
        (FRICTION_ROW, MU_SPLIT, "road.mu_split.right", alone),
        (
            "expected.rear_peak_slip_min",
            EXPECTED,
            "expected.rear_peak_slip_min",
            alone,
        ),
        (
            "expected.target_speed_mps",
            EXPECTED,
            "expected.target_speed_mps",
            alone,
        ),
        ("inputs.* values", TORQUES, "inputs.tau_steer.value", alone),
        ("inputs.* values", TORQUES, "inputs.tau_rear.value", alone),
        ("inputs.* values", TORQUES, "inputs.tau_front.value", alone),
        (
            "rider.speed.target values",
            YAW,
            "rider.speed.target.value",
            alone,
        ),
        (
            "rider.yaw_rate.target values",
            YAW,
            "rider.yaw_rate.target.value",
            alone,
        ),
        (
            "rider.roll.target values",
            ROLL,
            "rider.roll.target.value",
            alone,
        ),
        (
            "… times (t_s, t0_s, t1_s, width_s)",
            OPEN,
            "inputs.tau_steer.t0_s",
            alone,
        ),
        (
            "… times (t_s, t0_s, t1_s, width_s)",
            OPEN,
            "inputs.tau_steer.width_s",
            alone,
        ),
        (
            "… frequency_hz",
            OPEN,
            "inputs.tau_drive.frequency_hz",
            alone,
        ),
        ("… phase_rad", OPEN, "inputs.tau_drive.phase_rad", alone),
        ("rider.*.{kp,ki,kd}", YAW, "rider.speed.kp", alone),
        ("rider.*.{kp,ki,kd}", YAW, "rider.speed.ki", alone),
        ("rider.*.{kp,ki,kd}", YAW, "rider.yaw_rate.kp", alone),
        ("rider.*.{kp,ki,kd}", YAW, "rider.yaw_rate.ki", alone),
        ("rider.*.{kp,ki,kd}", ROLL, "rider.roll.kp", alone),
        ("rider.*.{kp,ki,kd}", ROLL, "rider.roll.ki", alone),
        ("rider.*.{kp,ki,kd}", ROLL, "rider.roll.kd", alone),
        (
            "rider.cascade.target values",
            CASCADE,
            "rider.cascade.target.value",
            alone,
        ),
        (
            "rider.*.{kp,ki,kd}",
            CASCADE,
            "rider.cascade.roll.kp",
            alone,
        ),
        (
            "rider.*.{kp,ki,kd}",
            CASCADE,
            "rider.cascade.roll.ki",
            alone,
        ),
        (
            "rider.*.{kp,ki,kd}",
            CASCADE,
            "rider.cascade.roll.kd",
            alone,
        ),
        (
            "rider.cascade.yaw_rate.{kp,ki}",
            CASCADE,
            "rider.cascade.yaw_rate.kp",
            alone,
        ),
        (
            "rider.cascade.yaw_rate.{kp,ki}",
            CASCADE,
            "rider.cascade.yaw_rate.ki",
            alone,
        ),
        (
            "rider.*.{kp,ki,kd}",
            EQUALISING,
            "rider.distribution.kp",
            alone,
        ),
        (
            "rider.*.{kp,ki,kd}",
            EQUALISING,
            "rider.distribution.ki",
            alone,
        ),
        (
            "rider.traction.*slip_target",
            TRACTION,
            "rider.traction.drive_slip_target",
            alone,
        ),
        (
            "rider.traction.*slip_target",
            TRACTION,
            "rider.traction.brake_slip_target",
            alone,
        ),
        (
            "rider.traction.*slip_target",
            TRACTION,
            "rider.traction.rear.drive_slip_target",
            alone,
        ),
        (
            "rider.traction.{kp,ki}",
            TRACTION,
            "rider.traction.kp",
            alone,
        ),
        (
            "rider.traction.{kp,ki}",
            TRACTION,
            "rider.traction.ki",
            alone,
        ),
        (
            "rider.traction.min_speed_mps",
            TRACTION,
            "rider.traction.min_speed_mps",
            alone,
        ),
        (
            "rider.distribution.acceleration_filter_s",
            LOAD_SPLIT,
            "rider.distribution.acceleration_filter_s",
            alone,
        ),
    ]
}

/// Load `text` as the walk's manoeuvre and run it on every model, or, past
/// [`RUN_CAP_S`], check it against the run budgets of every model.
fn exercise(v: &Vehicle, text: &str) -> Vec<(String, End)> {
    let m = match Manoeuvre::from_toml_str(text, Path::new("walk.toml")) {
        Err(e) => return vec![("load".into(), End::Refused(e.to_string()))],
        Ok(m) => m,
    };
    if m.duration_s > RUN_CAP_S {
        let dt = multibody::Config::default().dt_s;
        return [("budget symbolic", None), ("budget multibody", Some(dt))]
            .into_iter()
            .map(|(what, dt)| {
                let end = match budget::check(&m, dt) {
                    Ok(()) => End::Ok,
                    Err(e) => End::Refused(e.to_string()),
                };
                (what.to_string(), end)
            })
            .collect();
    }
    let mut ends = commands::simulate_all(v, &m, &all_models());
    ends.push(("compare".into(), compare_agrees(v, &m, &ends)));
    ends
}

/// `awd compare` of `m` (every model in one suite, with the
/// model-against-model errors): each model's status must be the one its
/// own `simulate` ended with, and every comparison a number or a message.
fn compare_agrees(v: &Vehicle, m: &Manoeuvre, simulated: &[(String, End)]) -> End {
    let (cases, comparisons) = match single_run::compare_models(v, Path::new("walk.toml"), m) {
        Err(e) => return End::Refused(e.to_string()),
        Ok(x) => x,
    };
    for case in &cases {
        let alone = simulated
            .iter()
            .find(|(c, _)| *c == format!("simulate {}", case.model))
            .map(|(_, e)| e.word());
        let word = if case.status == "not_started" {
            "refused".to_string()
        } else {
            case.status.clone()
        };
        if alone.as_deref() != Some(word.as_str()) {
            return End::Failed(
                "disagrees".into(),
                format!("{}: compare `{word}`, simulate {alone:?}", case.model),
            );
        }
    }
    match comparisons.iter().find_map(|c| c.result.as_ref().err()) {
        Some(e) if e.is_empty() => {
            End::Failed("disagrees".into(), "an empty comparison error".into())
        }
        _ => End::Ok,
    }
}

#[test]
fn every_manoeuvre_range_edge_ends_ok_refused_by_name_or_failed_by_name() {
    let ranges = manoeuvre_ranges();
    let walks = walks();
    let uncovered: Vec<&str> = ranges
        .iter()
        .map(|(row, _)| *row)
        .filter(|row| !walks.iter().any(|w| w.0 == *row))
        .collect();
    assert!(uncovered.is_empty(), "rows no walk covers: {uncovered:?}");
    let range_of = |row: &str| -> Range {
        ranges
            .iter()
            .find(|(r, _)| *r == row)
            .map(|(_, r)| *r)
            .expect("a documented row")
    };
    let vehicle = Vehicle::from_file(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/vehicles/paper_awd.toml"),
    )
    .unwrap();

    let mut cases = Vec::new();
    for (row, base, field, couple) in &walks {
        let doc: Table = base.parse().unwrap();
        assert!(get(&doc, field).is_some(), "{field} is in its base file");
        let r = range_of(row);
        let edges = inside(&r).into_iter().map(|e| (e, true));
        for ((edge, x), accepted) in edges.chain(outside(&r).into_iter().map(|e| (e, false))) {
            // Outside the range nothing is coupled: the refusal is the field's own.
            let edited = set(&doc, field, x);
            let edited = if accepted { couple(edited, x) } else { edited };
            let text = toml::to_string(&edited).unwrap();
            cases.push((field.to_string(), edge, x, accepted, text, r));
        }
    }
    let results = parallel_map(&cases, |_, (_, _, _, _, text, _)| exercise(&vehicle, text));

    let mut tally = Tally::default();
    let mut faults = Vec::new();
    for ((field, edge, x, accepted, _, range), ends) in cases.iter().zip(&results) {
        let exact = [*x, range.min, range.max];
        if !accepted {
            // Refused by the loader, naming the field.
            let named = matches!(&ends[..], [(c, End::Refused(m))]
                if c == "load" && m.contains(&format!("`{field}`")));
            if !named {
                faults.push(format!(
                    "{field} = {x} ({edge}): not refused by name: {ends:?}"
                ));
            }
        }
        for (command, end) in ends {
            tally.add(command, end);
            let case = format!("{field} = {x} ({edge}) {command}");
            if *accepted && *end != End::Ok {
                println!("  {case}: {end:?}");
            }
            if let Some(f) = end.fault(&exact) {
                faults.push(format!("{case}: {f}"));
            }
            if let End::Refused(msg) = end
                && !range_walk::shows_value_exactly(msg, field, *x)
            {
                faults.push(format!("{case}: the value is not shown as parsed: {msg}"));
            }
            if matches!(end, End::Failed(s, _) if s == "non_finite" || s == "disagrees") {
                faults.push(format!("{case}: {end:?}"));
            }
        }
    }
    println!(
        "manoeuvre range walk: {} fields, {} edges, {} command ends",
        walks.len(),
        cases.len(),
        results.iter().map(Vec::len).sum::<usize>()
    );
    tally.print("manoeuvre");
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}

/// Reference: the messages the walk found before their fixes (issue 24's
/// six-figure rule; the user's value exactly as parsed). Bug caught: a
/// checker that lets a raw float (`0.013000000000000005`), a rounded
/// user value (`-1.56923` for `-1.5692255304681018`) or "sliders's" through.
#[test]
fn the_walk_checks_flag_the_messages_it_found() {
    let chatter =
        "the front tire's fx chattered at t = 0.013000000000000005 s (sign alternating every step)";
    assert_eq!(
        range_walk::long_numbers(chatter, &[]),
        ["0.013000000000000005"]
    );
    let tensor = "walk.toml: field `front_frame.inertia` = -2.9999000000000002: principal moments must satisfy the triangle inequality I1 + I2 >= I3 (value is I1 + I2 - I3)";
    assert_eq!(
        range_walk::long_numbers(tensor, &[1e-4, 2000.0]),
        ["-2.9999000000000002"]
    );
    let x = -1.5692255304681018;
    let bound = std::f64::consts::FRAC_PI_2;
    let exact = format!("field `initial.roll_rad` = {x}: must lie strictly within ±{bound} rad");
    assert!(range_walk::long_numbers(&exact, &[x, -bound, bound]).is_empty());
    assert!(range_walk::shows_value_exactly(
        &exact,
        "initial.roll_rad",
        x
    ));
    let rounded = "manoeuvre field `initial.roll_rad` = -1.56923: the multibody model starts straight and upright only";
    assert!(!range_walk::shows_value_exactly(
        rounded,
        "initial.roll_rad",
        x
    ));
    assert!(range_walk::names_a_field(rounded));
    assert!(!range_walk::names_a_field(
        "cannot split off the main frame: principal frame: mass or inertia is not finite"
    ));
    let sliders = "diverged at t = 0.009 s: the fork sliders's speed 460.446 m/s is past the divergence limit 300 m/s";
    assert!(
        End::Failed("diverged".into(), sliders.into())
            .fault(&[])
            .is_some()
    );
    let fixed = "diverged at t = 0.009 s: the fork sliders' speed 460.446 m/s is past the divergence limit 300 m/s";
    assert!(
        End::Failed("diverged".into(), fixed.into())
            .fault(&[])
            .is_none()
    );
}
