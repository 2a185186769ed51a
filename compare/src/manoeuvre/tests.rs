//! Unit tests of the manoeuvre loader's private helpers.

use super::*;

#[test]
fn field_path_of_key_inline_and_header() {
    let t = "a = 1\n[inputs]\ntau_x = { kind = 'constant' }\n[rider.speed] # c\nkp = 2\n";
    let at = |s: &str| field_path_at(t, t.find(s).unwrap());
    assert_eq!(at("a = 1").as_deref(), Some("a"));
    assert_eq!(at("tau_x").as_deref(), Some("inputs.tau_x"));
    assert_eq!(at("{ kind").as_deref(), Some("inputs.tau_x"));
    assert_eq!(at("[rider").as_deref(), Some("rider.speed"));
    assert_eq!(at("kp").as_deref(), Some("rider.speed.kp"));
}

#[test]
fn whole_numbers() {
    assert!(is_whole(0.1 * 1000.0));
    assert!(is_whole(30.0 * 1000.0));
    assert!(!is_whole(1000.0 / 60.0));
}
