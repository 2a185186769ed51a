//! The manoeuvre file's optional `tire_shape` key (symbolic model only).

use std::path::Path;

use compare::scenario::manoeuvre::Manoeuvre;
use symbolic::TireShape;

/// A minimal valid manoeuvre with `extra` top-level keys.
fn parse(extra: &str) -> Result<Manoeuvre, compare::scenario::manoeuvre::ManoeuvreError> {
    let text = format!(
        "name = \"t\"\ndescription = \"d\"\nduration_s = 2.0\noutput_rate_hz = 100.0\n{extra}\n\
         [initial]\nspeed_mps = 15.0\n"
    );
    Manoeuvre::from_toml_str(&text, Path::new("fixtures/manoeuvres/x.toml"))
}

/// Reference: the format documented in fixtures/manoeuvres/README.md.
/// Catches the key being ignored, a wrong default (absent must stay thin,
/// i.e. `None`) and a misspelt shape accepted silently.
#[test]
fn tire_shape_is_optional_snake_case_and_checked() {
    assert_eq!(parse("").unwrap().tire_shape, None);
    assert_eq!(
        parse("tire_shape = \"toroidal\"").unwrap().tire_shape,
        Some(TireShape::Toroidal)
    );
    assert_eq!(
        parse("tire_shape = \"thin\"").unwrap().tire_shape,
        Some(TireShape::Thin)
    );
    assert!(parse("tire_shape = \"torus\"").is_err());
}
