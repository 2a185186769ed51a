//! The model catalogue from the command line: every catalogue model runs by
//! its name, the summary names the model that ran, and the older flags are
//! the catalogue models they stand for, to the byte.

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

use awd_bin::awd;
use common::{Scratch, fixture};
use compare::ModelId;

/// The minor steering-torque test cut to 0.3 s (enough for every model to
/// build, settle its cruise torque and take 300 control steps).
fn short_manoeuvre(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(fixture("manoeuvres/minor_steer_torque.toml")).unwrap();
    assert!(text.contains("duration_s = 30.0"));
    let p = dir.join("short.toml");
    std::fs::write(
        &p,
        text.replacen("duration_s = 30.0", "duration_s = 0.3", 1),
    )
    .unwrap();
    p
}

/// `awd simulate` with `args` into `out`; the summary's JSON and the CSV.
fn simulate(manoeuvre: &Path, out: &Path, args: &[&str]) -> (serde_json::Value, Vec<u8>) {
    let mut all = vec![
        "simulate",
        "--manoeuvre",
        manoeuvre.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--json",
    ];
    all.extend_from_slice(args);
    let o = awd(&all);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    (summary, std::fs::read(out.join("timeseries.csv")).unwrap())
}

/// Reference: the catalogue (`ModelId::ALL`). Bug caught: a model the
/// library knows that `--model` refuses, or a summary that names another
/// configuration than the one that ran (issue 24: `--equivalent` was
/// reported as `multibody`).
#[test]
fn every_catalogue_model_runs_by_name_and_the_summary_names_it() {
    let s = Scratch::new("catalogue-names");
    let m = short_manoeuvre(s.path());
    for &id in ModelId::ALL {
        let out = s.path().join(id.name());
        let (summary, csv) = simulate(&m, &out, &["--model", id.name()]);
        assert_eq!(summary["model"], id.name());
        assert_eq!(summary["status"], "ok", "{id}");
        assert!(csv.len() > 100, "{id}: empty time series");
    }
    let o = awd(&[
        "simulate",
        "--model",
        "bicycle",
        "--manoeuvre",
        "x",
        "--out",
        "y",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("symbolic_toroidal_static"));
}

/// Reference: the README's table of the older flags. Bug caught: an alias
/// that builds a different configuration than the catalogue model it
/// stands for (the time series would differ), or a flag accepted on a model
/// it does not apply to.
#[test]
fn the_older_flags_are_the_catalogue_models_they_stand_for() {
    let s = Scratch::new("catalogue-aliases");
    let m = short_manoeuvre(s.path());
    let pairs: [(&[&str], ModelId); 2] = [
        (
            &["--model", "multibody", "--equivalent"],
            ModelId::MultibodyEquivalent,
        ),
        (
            &["--model", "symbolic", "--tire-shape", "toroidal"],
            ModelId::SymbolicToroidalStatic,
        ),
    ];
    for (i, (flags, id)) in pairs.into_iter().enumerate() {
        let (a, csv_a) = simulate(&m, &s.path().join(format!("alias{i}")), flags);
        let (b, csv_b) = simulate(
            &m,
            &s.path().join(format!("named{i}")),
            &["--model", id.name()],
        );
        assert_eq!(a["model"], id.name(), "{flags:?}");
        assert_eq!(b["model"], id.name());
        assert!(csv_a == csv_b, "{flags:?} differs from --model {id}");
    }
    for flags in [
        ["--model", "symbolic", "--equivalent"].as_slice(),
        ["--model", "multibody", "--tire-shape", "thin"].as_slice(),
    ] {
        let mut all = vec!["simulate", "--manoeuvre", m.to_str().unwrap(), "--out"];
        let out = s.path().join("refused");
        all.push(out.to_str().unwrap());
        all.extend_from_slice(flags);
        let o = awd(&all);
        assert_eq!(o.status.code(), Some(1), "{flags:?} accepted");
        assert!(!out.exists(), "{flags:?} wrote output");
    }
}

/// Reference: the symbolic models' own linearization (the exact Jacobian of
/// the options the catalogue gives them). Bug caught: `awd linearize
/// --model symbolic_toroidal` running the static-load model or naming it
/// otherwise.
#[test]
fn linearize_takes_every_symbolic_catalogue_model() {
    for id in [ModelId::SymbolicToroidal, ModelId::SymbolicToroidalStatic] {
        let o = awd(&[
            "linearize",
            "--model",
            id.name(),
            "--speeds",
            "10",
            "--json",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["model"], id.name());
    }
    let static_loads = awd(&[
        "linearize",
        "--model",
        "symbolic_toroidal_static",
        "--speeds",
        "10",
        "--json",
    ]);
    let transfer = awd(&[
        "linearize",
        "--model",
        "symbolic_toroidal",
        "--speeds",
        "10",
        "--json",
    ]);
    let eig = |o: &Output| -> serde_json::Value {
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["speeds"][0].clone()
    };
    assert_ne!(
        eig(&static_loads),
        eig(&transfer),
        "the load transfer changes nothing"
    );
}
