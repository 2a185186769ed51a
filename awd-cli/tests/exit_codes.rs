//! The `awd` exit codes (0 ok, 1 bad input, 2 usage, 3 a run failed) and
//! negative numbers as option values (issue 9, item 5).

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use awd_bin::{awd, path_str, stderr};
use common::{Scratch, fixture};

/// Reference: the documented table. Bug caught: codes changed or undocumented.
#[test]
fn help_documents_the_exit_codes() {
    let o = awd(&["--help"]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8_lossy(&o.stdout);
    for line in [
        "Exit codes:",
        "  0  ",
        "  1  bad input",
        "  2  usage",
        "  3  a run",
    ] {
        assert!(text.contains(line), "{line:?} missing from\n{text}");
    }
    assert_eq!(awd(&["fly"]).status.code(), Some(2), "usage error");
}

/// Reference: clap would read `-15` as a flag. Bug caught: "unexpected
/// argument '-1'" (usage, 2) instead of the physics rule (bad input, 1).
#[test]
fn negative_values_reach_the_physics_check() {
    for (args, needle) in [
        (
            vec!["--speed", "-15", "--yaw-rate", "0.075"],
            "argument `--speed` = -15",
        ),
        (
            vec!["--speed", "-inf", "--yaw-rate", "0"],
            "argument `--speed` = -inf",
        ),
        (
            vec!["--speed", "15", "--yaw-rate", "-0.075", "--split", "-0.1"],
            "argument `--split` = -0.1",
        ),
    ] {
        let mut a = vec!["trim"];
        a.extend(args);
        let o = awd(&a);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{}", stderr(&o));
    }
    let o = awd(&["linearize", "--speeds", "-5,10"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("argument `--speeds` = -5"),
        "{}",
        stderr(&o)
    );
    let o = awd(&[
        "trim",
        "--vehicle",
        "missing.toml",
        "--speed",
        "15",
        "--yaw-rate",
        "0",
    ]);
    assert_eq!(o.status.code(), Some(1), "a missing file is bad input");
}

/// A manoeuvre that capsizes the machine within a second: a held −25 N m
/// steering torque with no rider on the yaw rate.
const CAPSIZE: &str = r#"
name = "capsize"
description = "a held steering torque throws the machine over"
duration_s = 3.0
output_rate_hz = 100.0
control_rate_hz = 100.0

[initial]
speed_mps = 10.0

[inputs.tau_steer]
kind = "table"
t_s = [0.2, 0.4]
value = [0.0, -25.0]
"#;

/// Reference: the documented codes. Bug caught: a capsized run exiting 0
/// (a script cannot tell), or its outputs not written.
#[test]
fn a_failed_run_exits_3_with_its_outputs_written() {
    let s = Scratch::new("exit-capsize");
    let m = s.path().join("capsize.toml");
    std::fs::write(&m, CAPSIZE).unwrap();
    let out = s.path().join("out");
    let o = awd(&[
        "simulate",
        "--manoeuvre",
        path_str(&m),
        "--out",
        path_str(&out),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_ne!(summary["status"], "ok");
    assert!(out.join("timeseries.csv").is_file());
    // The same machine on the default steady turn is fine: exit 0.
    let out_ok = s.path().join("ok");
    let o = awd(&[
        "simulate",
        "--manoeuvre",
        path_str(&fixture("manoeuvres/minor_steer_torque.toml")),
        "--out",
        path_str(&out_ok),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Reference: each speed is independent. Bug caught: one failing speed
/// aborting the list, or the failure hidden behind exit 0.
#[test]
fn linearize_reports_a_failing_speed_and_carries_on() {
    // 300 m/s: no straight-running trim (the drag outgrows the tire's grip).
    let o = awd(&["linearize", "--speeds", "5,300,10", "--json"]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let speeds = v["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), 3);
    assert!(!speeds[0]["eigenvalues"].as_array().unwrap().is_empty());
    assert!(speeds[0].get("error").is_none());
    assert!(speeds[1]["eigenvalues"].as_array().unwrap().is_empty());
    assert!(speeds[1]["error"].as_str().unwrap().contains("m/s"));
    assert!(!speeds[2]["eigenvalues"].as_array().unwrap().is_empty());
    assert!(stderr(&o).contains("300 m/s"), "{}", stderr(&o));
}

/// Reference: the work budget's rule on a running start
/// (`multibody::Machine::check_step_cost`, docs/input-ranges.md "What the
/// multibody machine can run"), which `simulate` applies before the first
/// step. Bug caught: `linearize --model multibody` settling a wheel too
/// light for the step and ending `linearize_failed` (exit 3) where
/// `simulate` of the same file refuses it by name (exit 1).
#[test]
fn linearize_refuses_the_light_wheel_that_simulate_refuses() {
    let s = Scratch::new("exit-light-wheel");
    let base = std::fs::read_to_string(fixture("vehicles/paper_awd.toml")).unwrap();
    let from = "spin_inertia = 1.0508";
    assert!(base.contains(from), "the rear wheel's spin inertia");
    let v = s.path().join("light.toml");
    std::fs::write(&v, base.replacen(from, "spin_inertia = 1e-4", 1)).unwrap();
    let out = s.path().join("out");
    let simulate = awd(&[
        "simulate",
        "--model",
        "multibody",
        "--equivalent",
        "--vehicle",
        path_str(&v),
        "--manoeuvre",
        path_str(&fixture("manoeuvres/minor_steer_torque.toml")),
        "--out",
        path_str(&out),
    ]);
    let linearize = awd(&[
        "linearize",
        "--model",
        "multibody",
        "--equivalent",
        "--vehicle",
        path_str(&v),
        "--speeds",
        "15",
    ]);
    for (command, o) in [("simulate", &simulate), ("linearize", &linearize)] {
        assert_eq!(o.status.code(), Some(1), "{command}: {}", stderr(o));
        let err = stderr(o);
        assert!(
            err.contains("`wheels.rear.spin_inertia` = 0.0001") && err.contains("spin_inertia ≥"),
            "{command}: {err}"
        );
    }
    assert!(linearize.stdout.is_empty(), "no modal report");
    assert!(!out.exists(), "nothing written");
}

/// Reference: the documented budgets of `compare::scenario::budget` and the input
/// ranges of `docs/input-ranges.md`. The issue's examples (`duration_s =
/// 1e7` grew memory for ever, `control_rate_hz = 1e6` ran for minutes) are
/// now outside their fields' ranges and refused by name; values inside the
/// ranges whose product exceeds a budget are refused with the numbers: too
/// many control steps by the file's rule on `duration_s`
/// (`manoeuvre::MAX_CONTROL_STEPS`), too many samples by the run budget.
/// Bug caught: an unbounded run accepted instead of refused up front.
#[test]
fn runs_past_the_budget_are_refused_up_front_with_the_numbers() {
    let s = Scratch::new("exit-budget");
    let base = std::fs::read_to_string(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let cases: [(&[(&str, &str)], &str); 4] = [
        (
            &[("duration_s = 30.0", "duration_s = 1e7")],
            "field `duration_s`",
        ),
        (
            &[("control_rate_hz = 100.0", "control_rate_hz = 1e6")],
            "field `control_rate_hz`",
        ),
        (
            &[
                ("duration_s = 30.0", "duration_s = 3600.0"),
                ("control_rate_hz = 100.0", "control_rate_hz = 1000.0"),
            ],
            "field `duration_s` = 3600: gives 3.6e6 control steps at control_rate_hz = 1000: at most 2e6",
        ),
        (
            &[
                ("duration_s = 30.0", "duration_s = 3600.0"),
                ("output_rate_hz = 100.0", "output_rate_hz = 200.0"),
                ("control_rate_hz = 100.0", "control_rate_hz = 200.0"),
            ],
            "run budget of 5.0000e5 (MAX_OUTPUT_SAMPLES)",
        ),
    ];
    for (edits, needle) in cases {
        let mut text = base.clone();
        for (from, to) in edits {
            assert!(text.contains(from), "{from}");
            text = text.replacen(from, to, 1);
        }
        let m = s.path().join("big.toml");
        std::fs::write(&m, text).unwrap();
        let out = s.path().join("out");
        let o = awd(&[
            "simulate",
            "--manoeuvre",
            path_str(&m),
            "--out",
            path_str(&out),
            "--json",
        ]);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let err = stderr(&o);
        assert!(err.contains(needle), "{needle}: {err}");
        assert!(!out.exists(), "nothing written");
    }
}
