//! Unit tests of the manoeuvre loader's private helpers.

use super::*;

#[test]
fn whole_numbers() {
    assert!(is_whole(0.1 * 1000.0));
    assert!(is_whole(30.0 * 1000.0));
    assert!(!is_whole(1000.0 / 60.0));
}
