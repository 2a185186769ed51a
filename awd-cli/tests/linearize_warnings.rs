//! Every command that builds the multibody machine reports the split's
//! adjustments to the user's data (issue 23, item 1): `awd linearize
//! --model multibody` prints the raised inertia on stderr and carries it in
//! its JSON, as `simulate` does in its summary.

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use awd_bin::{awd, path_str, stderr, stdout};
use common::{Scratch, fixture};

/// The fixture's front frame line, and one too small for the wheel and
/// sliders it contains (compare/tests/warnings.rs: the steering head's
/// remainder needs its principal moments raised).
const FRONT_INERTIA: &str = "inertia = { xx = 3.3, yy = 3.6, zz = 0.6 }";
const SMALL_FRONT_INERTIA: &str = "inertia = { xx = 1.2338, yy = 1.2, zz = 0.442 }";
/// A front frame that holds its parts as given.
const ROOMY_FRONT_INERTIA: &str = "inertia = { xx = 4.0, yy = 4.5, zz = 1.5 }";

/// Reference: the split's own rule (`multibody::bodies::MIN_PRINCIPAL_INERTIA`
/// and the triangle inequality), whose warning names the body and the
/// amounts. Bug caught: `linearize` of a machine whose inertia was raised
/// saying so nowhere (the issue: no warning on stderr, none in the JSON),
/// on the full machine and on the equivalent one, and a JSON whose
/// warnings differ from what stderr said.
#[test]
fn linearize_reports_the_raised_inertia_on_stderr_and_in_its_json() {
    let s = Scratch::new("linearize-warnings");
    let base = std::fs::read_to_string(fixture("vehicles/paper_awd.toml")).unwrap();
    assert!(
        base.contains(FRONT_INERTIA),
        "the fixture's front frame line moved"
    );
    let v = s.path().join("small_front.toml");
    std::fs::write(&v, base.replacen(FRONT_INERTIA, SMALL_FRONT_INERTIA, 1)).unwrap();
    for extra in [&[][..], &["--equivalent"][..]] {
        let mut args = vec![
            "linearize",
            "--model",
            "multibody",
            "--vehicle",
            path_str(&v),
            "--speeds",
            "10",
            "--json",
        ];
        args.extend_from_slice(extra);
        let o = awd(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{extra:?}: {err}");
        let said: Vec<&str> = err
            .lines()
            .filter_map(|l| l.strip_prefix("warning: "))
            .collect();
        assert!(
            said.iter()
                .any(|w| w.contains("steering head's principal moments") && w.contains("raised to")),
            "{extra:?}: {err}"
        );
        let json: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON report");
        let carried: Vec<&str> = json["warnings"]
            .as_array()
            .expect("a warnings array")
            .iter()
            .map(|w| w.as_str().expect("text"))
            .collect();
        assert_eq!(
            carried, said,
            "{extra:?}: the JSON carries what stderr says"
        );
    }
    // A front frame roomy enough for its parts (compare/tests/warnings.rs)
    // is not adjusted, and nothing is said of the steering head.
    let roomy = s.path().join("roomy.toml");
    std::fs::write(&roomy, base.replacen(FRONT_INERTIA, ROOMY_FRONT_INERTIA, 1)).unwrap();
    let o = awd(&[
        "linearize",
        "--model",
        "multibody",
        "--equivalent",
        "--vehicle",
        path_str(&roomy),
        "--speeds",
        "10",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!stderr(&o).contains("steering head"), "{}", stderr(&o));
    assert!(!stdout(&o).contains("steering head"), "{}", stdout(&o));
}

/// Reference: the explicit step's stability limit on the slip damper
/// (`multibody::work::StepLimit`) and Meijaard et al. (2007), Table 2
/// (capsize −0.322866 at 5 m/s). Bug caught (issue 23, item 3): the
/// benchmark bicycle's own file (K = 1e7) refused with no way through, or
/// `--implicit-slip` not reaching the machine (refused as before), or
/// reaching it with a wrong step (a capsize eigenvalue off the benchmark's
/// by more than the 1 ms step's 0.2 %).
#[test]
fn linearize_takes_the_benchmark_bicycle_with_the_implicit_slip_damper() {
    let v = fixture("vehicles/benchmark_bicycle.toml");
    let base = [
        "linearize",
        "--model",
        "multibody",
        "--equivalent",
        "--vehicle",
        path_str(&v),
        "--speeds",
        "5",
        "--json",
    ];
    let refused = awd(&base);
    assert_eq!(refused.status.code(), Some(1), "{}", stderr(&refused));
    assert!(
        stderr(&refused).contains("--implicit-slip"),
        "{}",
        stderr(&refused)
    );
    let mut args = base.to_vec();
    args.push("--implicit-slip");
    let o = awd(&args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("json");
    let capsize = json["speeds"][0]["eigenvalues"]
        .as_array()
        .expect("eigenvalues")
        .iter()
        .find(|e| e["mode"] == "capsize")
        .and_then(|e| e["re"].as_f64())
        .expect("a capsize mode");
    let reference = -0.322_866_429_004_087;
    assert!(
        ((capsize - reference) / reference).abs() < 3e-3,
        "capsize {capsize} against Meijaard's {reference}"
    );
    let mut bad = args.clone();
    bad[2] = "symbolic";
    bad.retain(|a| *a != "--equivalent");
    let o = awd(&bad);
    assert_ne!(
        o.status.code(),
        Some(0),
        "symbolic with --implicit-slip accepted"
    );
}
