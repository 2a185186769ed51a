//! The documented input ranges (`docs/input-ranges.md`) against the ones the
//! loaders enforce, and the messages of the examples of issue 9.
//!
//! Reference: the table in the docs and the issue's quoted inputs. Catches a
//! range changed in code but not in the docs (or the reverse), a typo value
//! (1e30, 1e-30, 1e7 s, 1e6 Hz) accepted again, a missing-field message that
//! names the wrong field, and a pre-parser refusing a valid sweep file.

use std::path::Path;

use compare::scenario::manoeuvre::Manoeuvre;
use compare::scenario::sweep::SweepManoeuvre;
use vehicle::Vehicle;
use vehicle::ranges::{markdown_rows, vehicle_ranges};

fn fixture(rel: &str) -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../fixtures")
            .join(rel),
    )
    .unwrap()
}

#[test]
fn the_docs_list_exactly_the_enforced_ranges() {
    let doc = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/input-ranges.md"),
    )
    .unwrap();
    let mut rows = markdown_rows(&vehicle_ranges());
    rows.extend(markdown_rows(&compare::scenario::ranges::manoeuvre_ranges()));
    let missing: Vec<&String> = rows.iter().filter(|r| !doc.contains(r.as_str())).collect();
    assert!(
        missing.is_empty(),
        "docs/input-ranges.md lacks these rows:\n{}",
        missing
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    let table_rows = doc.lines().filter(|l| l.starts_with("| `")).count();
    assert_eq!(
        table_rows,
        rows.len(),
        "the docs list ranges the code does not enforce"
    );
}

/// Replace `old` by `new` in `text`, which must hold it.
fn edit(text: &str, old: &str, new: &str) -> String {
    assert!(text.contains(old), "{old}");
    text.replacen(old, new, 1)
}

#[test]
fn the_issue_examples_are_refused_with_field_value_and_range() {
    let v = fixture("vehicles/paper_awd.toml");
    for (old, new, field, value) in [
        (
            "diametral_inertia = 0.55",
            "diametral_inertia = 1e30",
            "wheels.rear.diametral_inertia",
            "1e30",
        ),
        ("qsx2 = 0.0", "qsx2 = 1e30", "tires.rear.qsx2", "1e30"),
        (
            "rear_crown_radius = 0.080",
            "rear_crown_radius = 1e-30",
            "geometry.rear_crown_radius",
            "1e-30",
        ),
        ("mass = 217.45", "mass = 1e-30", "rear_frame.mass", "1e-30"),
        (
            "radial_stiffness = 170000.0",
            "radial_stiffness = 1e-30",
            "multibody.tires.rear.radial_stiffness",
            "1e-30",
        ),
        ("b = 0.4846", "b = 1e30", "geometry.b", "1e30"),
        ("bx = 12.0", "bx = 1e30", "tires.rear.bx", "1e30"),
    ] {
        let msg = Vehicle::from_toml_str(&edit(&v, old, new), Path::new("v.toml"))
            .unwrap_err()
            .to_string();
        assert!(msg.contains(&format!("`{field}` = {value}")), "{msg}");
        assert!(
            msg.contains("must lie in [") || msg.contains("must not exceed"),
            "{msg}"
        );
    }
    let m = fixture("manoeuvres/steady_turn.toml");
    for (old, new, field) in [
        ("duration_s = 30.0", "duration_s = 1e7", "duration_s"),
        (
            "control_rate_hz = 100.0 ",
            "control_rate_hz = 1e6 ",
            "control_rate_hz",
        ),
    ] {
        let msg = Manoeuvre::from_toml_str(&edit(&m, old, new), Path::new("m.toml"))
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains(&format!("`{field}`")) && msg.contains("must lie in ["),
            "{msg}"
        );
    }
}

#[test]
fn a_missing_field_is_named_with_its_table() {
    let m = fixture("manoeuvres/steady_turn.toml");
    let msg = Manoeuvre::from_toml_str(&edit(&m, "duration_s = 30.0", ""), Path::new("m.toml"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("field `duration_s`: missing field"), "{msg}");
    let msg = Manoeuvre::from_toml_str(&edit(&m, "speed_mps = 15.0", ""), Path::new("m.toml"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("field `initial.speed_mps`"), "{msg}");
    let v = fixture("vehicles/paper_awd.toml");
    let msg = Vehicle::from_toml_str(&edit(&v, "damper = 6.7791", ""), Path::new("v.toml"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("field `steering.damper`"), "{msg}");
}

#[test]
fn a_sweep_line_inside_a_multi_line_description_is_text() {
    let s = fixture("manoeuvres/torque_split_sweep.toml");
    let text = edit(
        &s,
        "description = \"\"\"\\\n",
        "description = \"\"\"\n[sweep]\nfront_split = [9.0]\n",
    );
    let sweep = SweepManoeuvre::from_toml_str(&text, Path::new("s.toml")).unwrap();
    assert!(sweep.manoeuvre.description.contains("[sweep]"));
    assert_eq!(sweep.sweep.front_split.len(), 8);
    // An error after the sweep table keeps its line in the original text.
    let bad = format!(
        "{text}\n[rider.speed]\ntarget = {{ kind = \"constant\", value = 15.0 }}\nkp = \"x\"\n"
    );
    let line = bad.lines().count();
    let msg = SweepManoeuvre::from_toml_str(&bad, Path::new("s.toml"))
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains(&format!("s.toml:{line}:")) && msg.contains("rider.speed.kp"),
        "{msg}"
    );
}
