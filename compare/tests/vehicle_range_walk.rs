//! The vehicle half of the range table walked edge by edge (issue 24,
//! item 3): every field of `docs/input-ranges.md` / `vehicle::ranges`, set
//! in `paper_awd.toml` to its minimum, maximum and just inside each, is
//! trimmed and linearized on both symbolic tire shapes, linearized on both
//! multibody configurations and simulated (a 0.2 s steering pulse) on every
//! model; set just outside, it must be refused naming the field.
//!
//! Reference: the contract of issue 24 and the documented table, not the
//! code's output. Each command must end `ok` with every number finite,
//! refused by a message naming a field, or failed with a status and its
//! reason; no CSV row may hold NaN. Time is bounded by the models' own
//! budgets (the multibody work budget, the integrators' step limits), never
//! by a clock here. Bugs it catches: a bound the loader lets through into a
//! panic, a NaN, an unnamed refusal (the issue's "principal frame: mass or
//! inertia is not finite"), a failure with no reason (`diverged` with
//! "observation is not finite"), a range row the docs list but the walk
//! (or the loader) no longer knows. Run with `--nocapture` for the tally.

mod range_walk;

use std::path::Path;

use compare::Manoeuvre;
use compare::parallel::parallel_map;
use range_walk::commands::{self, MULTIBODY_CONFIGS, SHAPES};
use range_walk::{End, Tally, concrete_fields, inside, numeric_leaves, outside, set};
use toml::Table;
use vehicle::Vehicle;
use vehicle::ranges::{LONGITUDINAL, vehicle_ranges};

/// The walk's manoeuvre: 0.2 s at 15 m/s with a steering-torque pulse and
/// a little drive, open loop (the rider's speed loop is the manoeuvre
/// walk's), at the multibody's 1 kHz step rate for the control.
const MANOEUVRE: &str = r#"
name = "range_walk"
description = "0.2 s steering pulse with a little drive"
duration_s = 0.2
output_rate_hz = 100.0
control_rate_hz = 100.0

[initial]
speed_mps = 15.0

[inputs]
tau_steer = { kind = "pulse", t0_s = 0.05, width_s = 0.1, amplitude = -2.0 }
tau_drive = { kind = "constant", value = 20.0 }
"#;

/// Fields the symbolic model does not read: its commands skip them.
const MULTIBODY_ONLY: &str = "multibody.";

/// Fields whose value fixes `geometry.a` = (l + t) cos ε (a consistency
/// rule): walking them recomputes `a`, so the edge itself runs.
const A_FROM: [&str; 3] = ["geometry.l", "geometry.trail", "geometry.caster"];

fn fixture() -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures/vehicles/paper_awd.toml"),
    )
    .unwrap()
}

/// `doc` with `field` = `x`, and `geometry.a` recomputed when `field` fixes it.
fn edited(doc: &Table, field: &str, x: f64) -> Table {
    let d = set(doc, field, x);
    if !A_FROM.contains(&field) {
        return d;
    }
    let g = d["geometry"].as_table().unwrap();
    let num = |k: &str| g[k].as_float().unwrap();
    let a = (num("l") + num("trail")) * num("caster").cos();
    if LONGITUDINAL.check(a).is_ok() {
        set(&d, "geometry.a", a)
    } else {
        d
    }
}

/// Every command that reads `field`, on `v`: (command, end).
fn exercise(v: &Vehicle, field: &str, m: &Manoeuvre) -> Vec<(String, End)> {
    let mut ends = Vec::new();
    let symbolic_reads = !field.starts_with(MULTIBODY_ONLY);
    if symbolic_reads {
        for (shape, options) in SHAPES {
            ends.push((format!("trim {shape}"), commands::trim(v, options())));
            ends.push((
                format!("linearize {shape}"),
                commands::linearize_symbolic(v, options()),
            ));
        }
    }
    for (name, config) in MULTIBODY_CONFIGS {
        ends.push((
            format!("linearize {name}"),
            commands::linearize_multibody(v, &config()),
        ));
    }
    let models: Vec<&str> = commands::all_models()
        .into_iter()
        .filter(|m| symbolic_reads || m.starts_with("multibody"))
        .collect();
    ends.extend(commands::simulate_all(v, m, &models));
    ends
}

#[test]
fn every_vehicle_range_edge_ends_ok_refused_by_name_or_failed_by_name() {
    let text = fixture();
    let doc: Table = text.parse().unwrap();
    let (fields, empty_rows) = concrete_fields(&doc, &vehicle_ranges());
    assert!(
        empty_rows.is_empty(),
        "rows the fixture holds no field of: {empty_rows:?}"
    );
    let walked: Vec<&str> = fields.iter().map(|(f, _)| f.as_str()).collect();
    let unwalked: Vec<String> = numeric_leaves(&doc)
        .into_iter()
        .filter(|l| !walked.contains(&l.as_str()))
        .collect();
    assert!(
        unwalked.is_empty(),
        "fields with no range row: {unwalked:?}"
    );
    let m = Manoeuvre::from_toml_str(MANOEUVRE, Path::new("range_walk.toml")).unwrap();

    let mut cases = Vec::new();
    for (field, range) in &fields {
        for (edge, x) in inside(range) {
            cases.push((field.clone(), edge, x, true, *range));
        }
        for (edge, x) in outside(range) {
            cases.push((field.clone(), edge, x, false, *range));
        }
    }
    let results = parallel_map(&cases, |_, (field, _, x, accepted, _)| {
        let text = toml::to_string(&edited(&doc, field, *x)).unwrap();
        match Vehicle::from_toml_str(&text, Path::new("walk.toml")) {
            Err(e) => vec![("load".to_string(), End::Refused(e.to_string()))],
            Ok(_) if !accepted => vec![(
                "load".to_string(),
                End::Failed("accepted".into(), "a value outside the range".into()),
            )],
            Ok(v) => exercise(&v, field, &m),
        }
    });

    let mut tally = Tally::default();
    let mut faults = Vec::new();
    for ((field, edge, x, accepted, range), ends) in cases.iter().zip(&results) {
        let exact = [*x, range.min, range.max];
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
            match end {
                End::Refused(msg) if !accepted && !msg.contains(&format!("`{field}`")) => {
                    faults.push(format!("{case}: the refusal names another field: {msg}"))
                }
                End::Failed(s, _) if s == "non_finite" || s == "accepted" => {
                    faults.push(format!("{case}: {end:?}"))
                }
                _ => {}
            }
        }
    }
    println!(
        "vehicle range walk: {} fields, {} edges, {} command ends",
        fields.len(),
        cases.len(),
        results.iter().map(Vec::len).sum::<usize>()
    );
    tally.print("vehicle");
    assert!(faults.is_empty(), "{}", faults.join("\n"));
}
