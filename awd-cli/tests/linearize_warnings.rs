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
/// on the full machine and on the welded (equivalent) one, and a JSON whose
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
