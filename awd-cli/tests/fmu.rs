//! `awd fmu` from the command line: an FMU written, bad input refused with
//! exit code 1 and the rule (the FMU itself: python/tests/test_fmu.py).

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use awd_bin::awd;
use common::Scratch;

/// Reference: the FMI 3.0 archive layout (a zip with modelDescription.xml,
/// binaries/x86_64-linux/<modelIdentifier>.so, resources/). Bug caught: the
/// FMU not written, an entry missing, the binary not found beside awd
/// after `cargo test` (it stays in deps/).
#[test]
fn writes_a_zip_with_the_description_binary_and_resources() {
    let dir = Scratch::new("fmu_ok");
    let out = dir.path().join("m.fmu");
    let o = awd(&["fmu", "--speed", "12", "--out", out.to_str().unwrap()]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[..2], b"PK", "a zip");
    // The zip's central directory names its entries in plain text.
    let text = String::from_utf8_lossy(&bytes);
    for entry in [
        "modelDescription.xml",
        "binaries/x86_64-linux/awd_fmu.so",
        "resources/vehicle.toml",
        "resources/fmu.toml",
    ] {
        assert!(text.contains(entry), "{entry} missing");
    }
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(summary["initial"]["speed_mps"], 12.0);
    assert_eq!(summary["size_bytes"], bytes.len() as u64);
}

/// Reference: the documented ranges (docs/input-ranges.md: speed 0.1-100
/// m/s, control rate 1 Hz-10 kHz) and the multibody's upright start.
/// Bug caught: an FMU written that fails in the user's tool, or a refusal
/// that does not name the value and the rule.
#[test]
fn bad_input_is_exit_1_naming_the_rule() {
    let dir = Scratch::new("fmu_bad");
    let out = dir.path().join("bad.fmu");
    let o = out.to_str().unwrap();
    for (args, needle) in [
        (vec!["--speed", "-3"], "speed"),
        (vec!["--step", "10"], "communication_step_s"),
        (vec!["--vehicle", "no/such.toml"], "no/such.toml"),
        (
            vec![
                "--manoeuvre",
                "fixtures/manoeuvres/slope_cruise.toml",
                "--model",
                "multibody",
            ],
            "road",
        ),
    ] {
        let mut all = vec!["fmu", "--out", o];
        all.extend(args.iter().copied());
        let r = awd(&all);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!out.exists(), "{args:?} left an FMU");
    }
}
