//! Reading and validating vehicle files: every refusal names the file, the
//! field, the value and the rule.

use std::path::Path;

use vehicle::{Vehicle, VehicleError};

const FIXTURE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../fixtures/vehicles/paper_awd.toml"
);

fn fixture_text() -> String {
    std::fs::read_to_string(FIXTURE).unwrap()
}

/// Replace the first line starting with `key =` inside `[section]`.
fn with(section: &str, key: &str, value: &str) -> String {
    let mut out = String::new();
    let mut inside = false;
    let mut done = false;
    for line in fixture_text().lines() {
        let t = line.trim_start();
        if t.starts_with('[') {
            inside = t.starts_with(&format!("[{section}]"));
        }
        if inside && !done && t.starts_with(&format!("{key} =")) {
            out.push_str(&format!("{key} = {value}\n"));
            done = true;
        } else {
            out.push_str(line);
            out.push('\n');
        }
    }
    assert!(done, "{section}.{key} not in the fixture");
    out
}

fn refuse(text: &str) -> String {
    let file = Path::new("bad_vehicle.toml");
    let e = Vehicle::from_toml_str(text, file).expect_err("must be refused");
    let msg = e.to_string();
    assert!(
        msg.starts_with("bad_vehicle.toml"),
        "error does not name the file: {msg}"
    );
    msg
}

#[test]
fn the_default_machine_loads_and_matches_vehicle_data() {
    let v = Vehicle::from_file(FIXTURE).unwrap();
    assert!((v.total_mass() - 248.1).abs() < 1e-9);
    assert!((v.wheelbase() - 1.414).abs() < 1e-12);
    assert!((v.fork_offset() - 0.0350).abs() < 1e-4);
    let loads = v.static_loads();
    assert!((loads.rear + loads.front - v.total_mass() * v.gravity).abs() < 1e-9);
    assert!(v.source.contains("representative"));
}

#[test]
fn rule_violations_name_field_value_and_rule() {
    for (section, key, value, field, rule) in [
        (
            "rear_frame",
            "mass",
            "-3.0",
            "rear_frame.mass",
            "must lie in [2, 1500] kg",
        ),
        (
            "geometry",
            "rear_radius",
            "0.0",
            "geometry.rear_radius",
            "must lie in [0.05, 1] m",
        ),
        (
            "geometry",
            "caster",
            "1.2",
            "geometry.caster",
            "must lie in",
        ),
        (
            "geometry",
            "a",
            "0.7021",
            "geometry.a",
            "(l + t) cos(caster)",
        ),
        ("steering", "damper", "nan", "steering.damper", "finite"),
        ("tires.front", "cy", "2.5", "tires.front.cy", "shape factor"),
        (
            "drive",
            "front_split",
            "1.5",
            "drive.front_split",
            "must lie in",
        ),
        (
            "wheels.rear",
            "spin_inertia",
            "5.0",
            "wheels.rear.spin_inertia",
            "twice the diametral",
        ),
    ] {
        let msg = refuse(&with(section, key, value));
        assert!(msg.contains(&format!("`{field}`")), "{msg}");
        assert!(msg.contains(rule), "{msg}");
        let shown = if value == "nan" {
            "NaN"
        } else {
            value.trim_end_matches(".0")
        };
        assert!(msg.contains(shown), "value missing: {msg}");
    }
}

#[test]
fn inertia_tensors_must_be_physical() {
    // Not positive definite.
    let msg = refuse(&with(
        "front_frame",
        "inertia",
        "{ xx = 1.0, yy = 1.0, zz = 1.0, xz = 2.0 }",
    ));
    assert!(
        msg.contains("front_frame.inertia") && msg.contains("positive definite"),
        "{msg}"
    );
    // Positive definite but no rigid body has it: I1 + I2 < I3.
    let msg = refuse(&with(
        "rear_frame",
        "inertia",
        "{ xx = 1.0, yy = 1.0, zz = 3.0 }",
    ));
    assert!(msg.contains("triangle inequality"), "{msg}");
}

#[test]
fn malformed_files_are_refused_with_the_field() {
    let msg = refuse(&fixture_text().replace("[steering]\n", "[steering]\ncolour = \"red\"\n"));
    assert!(msg.contains("colour"), "{msg}");
    let msg = refuse(&fixture_text().replace("damper = 6.7791", ""));
    assert!(msg.contains("damper"), "{msg}");
    let msg = refuse(&fixture_text().replace("mass = 217.45", "mass = \"heavy\""));
    assert!(msg.contains("mass"), "{msg}");
    let msg = refuse("this is not toml = = =");
    assert!(!msg.is_empty());
}

#[test]
fn a_missing_file_names_the_path() {
    let e = Vehicle::from_file("no/such/vehicle.toml").unwrap_err();
    assert!(matches!(e, VehicleError::Io { .. }));
    assert!(e.to_string().contains("no/such/vehicle.toml"));
}

#[test]
fn principal_moments_of_a_rotated_tensor() {
    let i = vehicle::Inertia {
        xx: 2.0,
        yy: 3.0,
        zz: 4.0,
        xy: 0.0,
        xz: 0.5,
        yz: 0.0,
    };
    let p = i.principal_moments();
    let (a, b) = (3.0 - 0.5f64.hypot(1.0), 3.0 + 0.5f64.hypot(1.0));
    assert!(
        (p[0] - a).abs() < 1e-12 && (p[1] - 3.0).abs() < 1e-12 && (p[2] - b).abs() < 1e-12,
        "{p:?}"
    );
}
