//! What CI systems and people read of a run (issue 22): `awd regress
//! --junit/--summary` on a short manoeuvre against golden files blessed in a
//! scratch directory, `awd compare`'s aligned table, and `summary.json`'s
//! comparisons tagged by `status`. (The JUnit file is validated against its
//! XSD, and summary.json against its JSON Schema, in python/tests/test_ci_output.py.)

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};

use awd_bin::awd;
use common::Scratch;

/// A 2 s straight run at 15 m/s: every model completes it, quickly.
const SHORT: &str = "name = \"short\"\ndescription = \"2 s straight\"\nduration_s = 2.0\n\
output_rate_hz = 10.0\ncontrol_rate_hz = 100.0\n[initial]\nspeed_mps = 15.0\n\
[rider.speed]\ntarget = { kind = \"constant\", value = 15.0 }\n";

/// The metric the perturbation test moves.
const METRIC: &str = "-/symbolic/final_speed_mps";

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

fn short_manoeuvre(dir: &Path) -> PathBuf {
    let m = dir.join("short.toml");
    std::fs::write(&m, SHORT).unwrap();
    m
}

/// Reference: the JUnit format (a `<failure>` per failing test case, the
/// counts in `<testsuite>`) and the golden rule |current − golden| ≤
/// abs + rel·|golden|. Bug caught: `--junit`/`--summary` not written when
/// the check fails, a failure that does not carry metric, golden, value and
/// tolerance, or a pass reported as a failure.
#[test]
fn regress_writes_junit_and_a_job_summary_that_name_the_failing_metric() {
    let d = Scratch::new("ci-regress");
    let m = short_manoeuvre(d.path());
    let golden = d.path().join("golden");
    let o = awd(&[
        "regress",
        "--manoeuvre",
        s(&m),
        "--golden",
        s(&golden),
        "--bless",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let (junit, summary) = (d.path().join("junit.xml"), d.path().join("summary.md"));
    let args = [
        "regress",
        "--manoeuvre",
        s(&m),
        "--golden",
        s(&golden),
        "--junit",
        s(&junit),
        "--summary",
        s(&summary),
    ];
    let o = awd(&args);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let x = std::fs::read_to_string(&junit).unwrap();
    assert!(x.contains("<testcase name=\"-/symbolic\""), "{x}");
    assert!(!x.contains("<failure"), "{x}");
    assert!(
        std::fs::read_to_string(&summary)
            .unwrap()
            .contains("**PASS**")
    );

    // Move one golden value far outside its tolerance.
    let file = golden.join("short.json");
    let mut g: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
    let v = g["metrics"][METRIC]["value"]
        .as_f64()
        .expect("metric blessed");
    g["metrics"][METRIC]["value"] = serde_json::json!(v + 1.0);
    std::fs::write(&file, serde_json::to_string_pretty(&g).unwrap()).unwrap();
    let o = awd(&args);
    assert_eq!(o.status.code(), Some(3), "{}", text(&o.stderr));
    let x = std::fs::read_to_string(&junit).unwrap();
    assert_eq!(x.matches("<failure ").count(), 1, "{x}");
    let failure = x.split("<failure ").nth(1).unwrap();
    for part in [
        METRIC.to_string(),
        format!("golden {:?}", v + 1.0),
        format!("value {v:?}"),
        "abs_tol".to_string(),
        "rel_tol".to_string(),
    ] {
        assert!(failure.contains(&part), "{part} missing: {failure}");
    }
    let md = std::fs::read_to_string(&summary).unwrap();
    assert!(md.contains("**REGRESSION**") && md.contains(METRIC), "{md}");
}

/// Reference: aligned columns (each column starts at one offset on every
/// line) and the summary's published shape. Bug caught: a long model name
/// (`multibody_equivalent`, `symbolic_toroidal`) pushing a column out; a
/// comparison written as serde's `{"result": {"Ok": …}}`.
#[test]
fn compare_prints_an_aligned_table_and_tags_comparisons_by_status() {
    let d = Scratch::new("ci-compare");
    let m = short_manoeuvre(d.path());
    let out = d.path().join("out");
    let o = awd(&["compare", "--manoeuvre", s(&m), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let stdout = text(&o.stdout);
    let lines: Vec<&str> = stdout
        .lines()
        .take_while(|l| !l.starts_with("paper"))
        .collect();
    let header = lines[0];
    let col = |l: &str, word: &str| l.find(word).map(|i| l[..i].chars().count());
    let status_at = col(header, "status").expect("a status column");
    let runs: Vec<&&str> = lines.iter().filter(|l| l.starts_with("short ")).collect();
    assert_eq!(runs.len(), 5, "{stdout}");
    for l in runs {
        assert_eq!(col(l, " ok").map(|c| c + 1), Some(status_at), "{stdout}");
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let comparisons = summary["manoeuvres"][0]["comparisons"].as_array().unwrap();
    assert!(!comparisons.is_empty());
    for c in comparisons {
        assert_eq!(c["status"], "ok", "{c}");
        assert!(
            c.get("result").is_none() && c["candidate"].is_string(),
            "{c}"
        );
    }
}
