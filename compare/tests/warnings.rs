//! Adjustments the models make to the user's data are warnings with the
//! amounts, carried to the run's summary (issue 9, item 1).
//!
//! Reference: the trace identity (the trace of a tensor is the sum of its
//! principal moments, so the inertia added, as a trace, equals the sum of
//! the raises of the principal moments the warning reports) and the split's
//! own rule (every moment at least `MIN_PRINCIPAL_INERTIA` afterwards).
//! Catches a silent adjustment (no warning), a warning with wrong amounts,
//! and a summary that drops the warnings.

use std::path::Path;

use compare::plant::Plant;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run;
use compare::scenario::manoeuvre::Manoeuvre;
use multibody::bodies::MIN_PRINCIPAL_INERTIA;
use vehicle::Vehicle;

fn fixture(rel: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../fixtures")
        .join(rel)
}

/// The numbers of a text, in order.
fn numbers(s: &str) -> Vec<f64> {
    s.split(|c: char| !(c.is_ascii_digit() || matches!(c, '.' | 'e' | '-')))
        .filter_map(|w| w.trim_matches(|c| c == '.' || c == 'e').parse().ok())
        .collect()
}

#[test]
fn a_raised_remainder_inertia_is_reported_with_its_amounts() {
    // The first front frame of docs/sources.md, vehicle data, too small for its
    // parts (see the fixture's note).
    let text = std::fs::read_to_string(fixture("vehicles/paper_awd.toml"))
        .unwrap()
        .replace(
            "inertia = { xx = 3.3, yy = 3.6, zz = 0.6 }",
            "inertia = { xx = 1.2338, yy = 1.2, zz = 0.442 }",
        );
    assert!(
        text.contains("xx = 1.2338"),
        "the fixture's front inertia line moved"
    );
    let v = Vehicle::from_toml_str(&text, Path::new("small_front.toml")).unwrap();
    let m = Manoeuvre::from_file(fixture("manoeuvres/minor_steer_torque.toml")).unwrap();
    let plant = MultibodyPlant::new(&v, &multibody::Config::default(), &m.initial).unwrap();
    let split = plant_split(&v);
    let adjusted = [split.rear_excess, split.front_excess]
        .iter()
        .filter(|e| e.iter().flatten().any(|&x| x != 0.0))
        .count();
    let warnings = plant.warnings();
    assert_eq!(warnings.len(), adjusted, "{warnings:?}");
    for w in &warnings {
        // before (3), after (3), the minimum, the added trace.
        let n = numbers(w);
        assert_eq!(n.len(), 8, "{w}: {n:?}");
        let (before, after, added) = (&n[0..3], &n[3..6], n[7]);
        assert!(
            before[0] < MIN_PRINCIPAL_INERTIA || before[0] + before[1] < before[2],
            "{w}"
        );
        assert!(
            after
                .iter()
                .all(|&x| x >= MIN_PRINCIPAL_INERTIA * (1.0 - 1e-5)),
            "{w}"
        );
        let raised: f64 = after.iter().zip(before).map(|(a, b)| a - b).sum();
        // Six significant digits in the message: agree to that.
        assert!(
            (raised - added).abs()
                <= 1e-5 * (added.abs() + before.iter().chain(after).map(|x| x.abs()).sum::<f64>()),
            "{w}"
        );
    }
    // This front frame cannot hold its parts: the warning must be there, not silent.
    assert!(
        warnings.iter().any(|w| w.contains("steering head")),
        "{warnings:?}"
    );

    // The run carries them to its summary (summary.json's `warnings`).
    let mut short = m.clone();
    short.duration_s = 0.05;
    let mut plant = MultibodyPlant::new(&v, &multibody::Config::default(), &short.initial).unwrap();
    let r = run::run(&mut plant, &short);
    assert_eq!(r.summary().warnings, warnings);
    let json = serde_json::to_value(r.summary()).unwrap();
    assert_eq!(
        json["warnings"].as_array().map(Vec::len),
        Some(warnings.len())
    );
}

fn plant_split(v: &Vehicle) -> multibody::bodies::Split {
    let machine = multibody::Machine::new(v, &multibody::Config::default()).unwrap();
    *machine.split()
}

#[test]
fn a_frame_that_holds_its_parts_gives_no_warning() {
    let text = std::fs::read_to_string(fixture("vehicles/paper_awd.toml"))
        .unwrap()
        .replace(
            "inertia = { xx = 3.3, yy = 3.6, zz = 0.6 }",
            "inertia = { xx = 4.0, yy = 4.5, zz = 1.5 }",
        );
    assert!(
        text.contains("xx = 4.0"),
        "the fixture's front inertia line moved"
    );
    let v = Vehicle::from_toml_str(&text, Path::new("roomy.toml")).unwrap();
    let split = plant_split(&v);
    assert!(split.front_excess.iter().flatten().all(|&x| x == 0.0));
    let w = split.warnings();
    assert!(w.iter().all(|w| !w.contains("steering head")), "{w:?}");
}
