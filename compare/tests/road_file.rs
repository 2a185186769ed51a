//! The `[road]` section of manoeuvre files: parsed, validated with the file,
//! field, value and rule named, resolved relative to the manoeuvre file,
//! handed to the multibody plant, refused for the symbolic model.

mod common;

use std::path::Path;

use common::{Scratch, fixture};
use compare::scenario::manoeuvre::{refuse_for_symbolic, road_of};
use compare::{Manoeuvre, ManoeuvreError};
use multibody::road::Surface;

const HEAD: &str = r#"
name = "road"
description = "road test"
duration_s = 1.0
output_rate_hz = 10.0
[initial]
speed_mps = 15.0
"#;

fn parse(road: &str) -> Result<Manoeuvre, ManoeuvreError> {
    Manoeuvre::from_toml_str(&format!("{HEAD}{road}"), Path::new("m.toml"))
}

fn invalid(road: &str) -> (String, String, String) {
    match parse(road).unwrap_err() {
        ManoeuvreError::Invalid {
            file,
            field,
            value,
            rule,
        } => {
            assert_eq!(file, Path::new("m.toml"));
            (field, value, rule)
        }
        e => panic!("not a rule violation: {e}"),
    }
}

/// Reference: the section as written. Catches a μ-split or a patch lost on
/// the way to `multibody::Road` or to the symbolic models' friction map
/// (they must be the same map), or the patches not taking precedence.
#[test]
fn friction_reaches_the_multibody_road() {
    let m = parse(
        "[road]\nmu_split = { y_m = 0.5, left = 0.3, right = 0.9 }\n\
         friction = [{ x_min = 50.0, x_max = inf, y_min = -inf, y_max = inf, scale = 0.2 }]\n",
    )
    .unwrap();
    let road = road_of(&m);
    assert_eq!(road.surface, Surface::Flat);
    assert_eq!(road.friction_scale(10.0, 0.0), 0.3);
    assert_eq!(road.friction_scale(10.0, 1.0), 0.9);
    assert_eq!(road.friction_scale(60.0, 1.0), 0.2, "the patch comes first");
    // Friction is every model's: the symbolic models take the same map.
    assert!(refuse_for_symbolic(&m).is_ok());
    assert_eq!(compare::scenario::manoeuvre::friction_of(&m), road.friction);
    // No [road], or a bare one: flat, default friction, symbolic accepted.
    for text in ["", "[road]\n"] {
        let m = parse(text).unwrap();
        assert_eq!(road_of(&m), multibody::Road::default());
        assert!(refuse_for_symbolic(&m).is_ok());
    }
}

/// Reference: the fixture height file's own numbers. Catches a height file
/// resolved against the working directory instead of the manoeuvre file.
#[test]
fn the_height_field_is_read_relative_to_the_manoeuvre_file() {
    let m = Manoeuvre::from_file(fixture("manoeuvres/slope_cruise.toml")).unwrap();
    let Surface::HeightField(g) = road_of(&m).surface else {
        panic!("not a height field");
    };
    let text = std::fs::read_to_string(fixture("roads/slope_2pct.toml")).unwrap();
    let want: multibody::road::HeightGrid = toml::from_str(&text).unwrap();
    assert_eq!(g, want);
    // A height field is the multibody's only: refused for the symbolic models by name.
    let e = refuse_for_symbolic(&m).unwrap_err();
    assert!(
        e.contains("road.height_field") && e.contains("symbolic"),
        "{e}"
    );
    // The same text from another directory does not find the file.
    let s = Scratch::new("road-relative");
    let copy = s.path().join("slope_cruise.toml");
    std::fs::copy(fixture("manoeuvres/slope_cruise.toml"), &copy).unwrap();
    let e = Manoeuvre::from_file(&copy).unwrap_err().to_string();
    assert!(
        e.contains("road.height_field") && e.contains("cannot read"),
        "{e}"
    );
}

/// Reference: the rules of the README's `[road]` section and the friction
/// scale's documented range (`vehicle::ranges::FRICTION_SCALE`, wet ice to
/// half again the tire data's road). Catches a bad friction scale, an empty
/// patch or a broken grid accepted (a NaN or zero μ would silently remove a
/// tire's grip, a μ of 1e9 is no road).
#[test]
fn bad_roads_are_refused_naming_field_value_and_rule() {
    let (f, v, r) = invalid("[road]\nmu_split = { y_m = 0.0, left = 0.0, right = 1.0 }\n");
    assert_eq!((f.as_str(), v.as_str()), ("road.mu_split.left", "0"));
    assert!(r.contains("must lie in [0.02, 1.5]"), "{r}");
    let (f, v, r) = invalid("[road]\nmu_split = { y_m = 0.0, left = 0.3, right = 1.51 }\n");
    assert_eq!((f.as_str(), v.as_str()), ("road.mu_split.right", "1.51"));
    assert!(r.contains("must lie in [0.02, 1.5]"), "{r}");
    let (f, v, r) = invalid(
        "[road]\nfriction = [{ x_min = 0.0, x_max = 1.0, y_min = -1.0, y_max = 1.0, scale = 1e9 }]\n",
    );
    assert_eq!((f.as_str(), v.as_str()), ("road.friction[0].scale", "1e9"));
    assert!(r.contains("must lie in [0.02, 1.5]"), "{r}");
    let (f, _, r) = invalid("[road]\nmu_split = { y_m = nan, left = 0.5, right = 1.0 }\n");
    assert_eq!(f, "road.mu_split.y_m");
    assert!(r.contains("finite"));
    let (f, v, _) = invalid(
        "[road]\nfriction = [{ x_min = 5.0, x_max = 1.0, y_min = -1.0, y_max = 1.0, scale = 0.5 }]\n",
    );
    assert_eq!((f.as_str(), v.as_str()), ("road.friction[0].x_max", "1"));
    let (f, _, _) = invalid(
        "[road]\nfriction = [{ x_min = 0.0, x_max = 1.0, y_min = -1.0, y_max = 1.0, scale = -2.0 }]\n",
    );
    assert_eq!(f, "road.friction[0].scale");
    // Unknown keys are refused by the parser, naming the key.
    let e = parse("[road]\nmu = 0.3\n").unwrap_err().to_string();
    assert!(e.contains("mu"), "{e}");
    // A height file with a ragged grid, in a scratch dir next to the manoeuvre.
    let s = Scratch::new("road-ragged");
    std::fs::write(
        s.path().join("ragged.toml"),
        "x0 = 0.0\ny0 = 0.0\ndx = 1.0\ndy = 1.0\nheights = [[0.0, 0.0], [0.0]]\n",
    )
    .unwrap();
    let man = s.path().join("m.toml");
    std::fs::write(
        &man,
        format!("{HEAD}[road]\nheight_field = \"ragged.toml\"\n"),
    )
    .unwrap();
    let e = Manoeuvre::from_file(&man).unwrap_err().to_string();
    assert!(e.starts_with(&man.display().to_string()), "{e}");
    assert!(
        e.contains("road.height_field.heights") && e.contains("rectangular"),
        "{e}"
    );
    // The bad fixtures.
    for name in ["road_bad_mu.toml", "road_missing_height_file.toml"] {
        let path = fixture(&format!("manoeuvres/bad/{name}"));
        let e = Manoeuvre::from_file(&path).unwrap_err().to_string();
        assert!(
            e.starts_with(&path.display().to_string()) && e.contains("field `road."),
            "{e}"
        );
    }
}
