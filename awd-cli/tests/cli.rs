//! The `awd` binary: bad input is refused with the file named and nothing
//! written; the model-backed subcommands keep their JSON contract.

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use std::path::Path;

use awd_bin::{awd, path_str, stderr, stdout};
use common::{Scratch, fixture};

/// A copy of the default vehicle with one line replaced.
fn broken_vehicle(dir: &Path, from: &str, to: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(fixture("vehicles/paper_awd.toml")).unwrap();
    assert!(text.contains(from));
    let p = dir.join("broken_vehicle.toml");
    std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
    p
}

#[test]
fn help_lists_the_subcommands() {
    let o = awd(&["--help"]);
    assert!(o.status.success());
    for cmd in ["trim", "linearize", "simulate", "reproduce"] {
        assert!(stdout(&o).contains(cmd), "{}", stdout(&o));
    }
    assert!(!awd(&["fly"]).status.success());
}

#[test]
fn simulate_with_bad_manoeuvres_fails_naming_the_file_and_writes_nothing() {
    let s = Scratch::new("cli-bad-manoeuvre");
    let bad = fixture("manoeuvres/bad");
    let mut n = 0;
    for entry in std::fs::read_dir(&bad).unwrap() {
        let m = entry.unwrap().path();
        if m.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let out = s.path().join(m.file_stem().unwrap());
        let o = awd(&[
            "simulate",
            "--model",
            "symbolic",
            "--manoeuvre",
            path_str(&m),
            "--out",
            path_str(&out),
        ]);
        let err = stderr(&o);
        assert!(!o.status.success(), "{}", m.display());
        assert!(err.contains(path_str(&m)), "{err}");
        assert!(err.contains("field `"), "the field is named: {err}");
        assert!(!out.join("timeseries.csv").exists());
        assert!(!out.exists(), "no output directory for bad input");
        n += 1;
    }
    assert!(n >= 4);
}

#[test]
fn simulate_negative_duration_message_names_field_value_rule() {
    let s = Scratch::new("cli-neg-duration");
    let m = fixture("manoeuvres/bad/negative_duration.toml");
    let out = s.path().join("out");
    let o = awd(&[
        "simulate",
        "--manoeuvre",
        path_str(&m),
        "--out",
        path_str(&out),
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains(&format!(
            "{}: field `duration_s` = -1: must be positive",
            m.display()
        )),
        "{err}"
    );
    assert!(!out.exists());
}

#[test]
fn simulate_missing_manoeuvre_fails() {
    let s = Scratch::new("cli-missing-manoeuvre");
    let out = s.path().join("out");
    let o = awd(&[
        "simulate",
        "--manoeuvre",
        "no/such/file.toml",
        "--out",
        path_str(&out),
    ]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("no/such/file.toml"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn simulate_with_bad_vehicle_names_the_field() {
    let s = Scratch::new("cli-bad-vehicle");
    let v = broken_vehicle(s.path(), "mass = 217.45", "mass = -1.0");
    let out = s.path().join("out");
    let m = fixture("manoeuvres/steady_turn.toml");
    let o = awd(&[
        "simulate",
        "--vehicle",
        path_str(&v),
        "--manoeuvre",
        path_str(&m),
        "--out",
        path_str(&out),
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains(&format!(
            "{}: field `rear_frame.mass` = -1: must lie in [2, 1500] kg",
            v.display()
        )),
        "{err}"
    );
    assert!(!out.exists());
}

#[test]
fn simulate_multibody_writes_the_same_columns_as_symbolic() {
    let s = Scratch::new("cli-multibody");
    let man = s.path().join("short.toml");
    std::fs::write(
        &man,
        "name = \"short\"\ndescription = \"2 s straight\"\nduration_s = 2.0\noutput_rate_hz = 10.0\ncontrol_rate_hz = 100.0\n[initial]\nspeed_mps = 15.0\n[rider.speed]\ntarget = { kind = \"constant\", value = 15.0 }\n",
    )
    .unwrap();
    let mut headers = vec![];
    for (model, extra) in [
        ("symbolic", None),
        ("multibody", None),
        ("multibody", Some("--equivalent")),
    ] {
        let out = s.path().join(format!("{model}{}", extra.unwrap_or("")));
        let mut args = vec![
            "simulate",
            "--model",
            model,
            "--manoeuvre",
            path_str(&man),
            "--out",
            path_str(&out),
            "--json",
        ];
        args.extend(extra);
        let o = awd(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let summary: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
        assert_eq!(summary["status"], "ok");
        let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
        assert_eq!(csv.lines().count(), 22, "header + 21 samples");
        headers.push(csv.lines().next().unwrap().to_string());
    }
    // The same columns first, then the multibody's own signals.
    assert!(
        headers[1].starts_with(&format!("{},", headers[0])),
        "{}",
        headers[1]
    );
    for extra in [
        "fork_travel_m",
        "swingarm_travel_m",
        "rear_fz_radial_n",
        "front_contact_x_m",
    ] {
        assert!(headers[1].contains(extra), "{extra} missing");
    }
    let out = s.path().join("bad");
    let o = awd(&[
        "simulate",
        "--model",
        "symbolic",
        "--equivalent",
        "--manoeuvre",
        path_str(&man),
        "--out",
        path_str(&out),
    ]);
    assert!(
        !o.status.success() && stderr(&o).contains("--equivalent"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    let o = awd(&[
        "simulate",
        "--model",
        "adams",
        "--manoeuvre",
        path_str(&man),
        "--out",
        path_str(&out),
    ]);
    assert!(!o.status.success(), "an unknown model is a usage error");
}

#[test]
fn simulate_into_an_unwritable_directory_fails_before_running() {
    let s = Scratch::new("cli-unwritable");
    let file = s.path().join("plain");
    std::fs::write(&file, b"x").unwrap();
    let out = file.join("out");
    let m = fixture("manoeuvres/steady_turn.toml");
    let o = awd(&[
        "simulate",
        "--manoeuvre",
        path_str(&m),
        "--out",
        path_str(&out),
        "--json",
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(err.contains(path_str(&out)), "{err}");
    assert!(err.contains("cannot create the output directory"), "{err}");
    assert!(stdout(&o).is_empty(), "no summary: nothing ran");
}

#[test]
fn trim_with_missing_vehicle_fails() {
    let o = awd(&[
        "trim",
        "--vehicle",
        "no/such/vehicle.toml",
        "--speed",
        "15",
        "--yaw-rate",
        "0.075",
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("no/such/vehicle.toml: cannot read the vehicle file"),
        "{}",
        stderr(&o)
    );
    assert!(stdout(&o).is_empty());
}

#[test]
fn trim_with_malformed_vehicle_names_the_field() {
    let s = Scratch::new("cli-trim-vehicle");
    let v = broken_vehicle(s.path(), "caster = 0.47124", "caster = \"steep\"");
    let o = awd(&[
        "trim",
        "--vehicle",
        path_str(&v),
        "--speed",
        "15",
        "--yaw-rate",
        "0.075",
        "--json",
    ]);
    assert!(!o.status.success());
    let err = stderr(&o);
    assert!(
        err.contains(path_str(&v)) && err.contains("caster"),
        "{err}"
    );
}

#[test]
fn trim_refuses_bad_numbers() {
    for (args, needle) in [
        (
            vec!["--speed=-1", "--yaw-rate", "0.075"],
            "argument `--speed` = -1",
        ),
        (
            vec!["--speed", "nan", "--yaw-rate", "0.075"],
            "argument `--speed` = NaN",
        ),
        (
            vec!["--speed", "15", "--yaw-rate", "inf"],
            "argument `--yaw-rate` = inf",
        ),
        (
            vec!["--speed", "15", "--yaw-rate", "0.075", "--split", "2"],
            "argument `--split` = 2",
        ),
    ] {
        let mut a = vec!["trim"];
        a.extend(args);
        let o = awd(&a);
        assert!(!o.status.success());
        assert!(stderr(&o).contains(needle), "{}", stderr(&o));
    }
    assert!(
        !awd(&["trim", "--speed", "fast", "--yaw-rate", "0"])
            .status
            .success()
    );
}

#[test]
fn linearize_refuses_bad_speeds() {
    assert!(!awd(&["linearize", "--speeds", "5,abc"]).status.success());
    let o = awd(&["linearize", "--speeds", "5,0"]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("argument `--speeds` = 0"),
        "{}",
        stderr(&o)
    );
    let o = awd(&["linearize", "--vehicle", "missing.toml", "--speeds", "5"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("missing.toml"));
}

#[test]
fn reproduce_with_missing_vehicle_fails_and_writes_nothing() {
    let s = Scratch::new("cli-reproduce-missing");
    let out = s.path().join("out");
    let o = awd(&[
        "reproduce",
        "--vehicle",
        "no/such/vehicle.toml",
        "--out",
        path_str(&out),
    ]);
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("no/such/vehicle.toml"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
}

// ---- Model-backed: the contract of the JSON outputs. ----

#[test]
fn trim_prints_one_json_object_with_the_contract_fields() {
    let o = awd(&["trim", "--speed", "15", "--yaw-rate", "0.075", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(
        text.trim().lines().count(),
        1,
        "one JSON object on one line"
    );
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    for k in [
        "roll_deg",
        "steer_deg",
        "steer_torque_nm",
        "drive_power_w",
        "sideslip_deg",
        "radius_m",
        "tau_rear_nm",
        "tau_front_nm",
        "iterations",
    ] {
        assert!(v[k].is_number(), "{k}: {text}");
    }
    for k in ["force_n", "moment_nm", "power_w"] {
        assert!(v["balance"][k].is_number(), "balance.{k}");
    }
    for w in ["rear", "front"] {
        for k in ["lambda", "alpha_deg", "fx_n", "fy_n", "fz_n"] {
            assert!(v[w][k].is_number(), "{w}.{k}");
        }
    }
    assert!((v["radius_m"].as_f64().unwrap() - 200.0).abs() < 1e-6);
    // Turning right: leaning right.
    assert!(v["roll_deg"].as_f64().unwrap() > 0.0);
    let table = awd(&["trim", "--speed", "15", "--yaw-rate", "0.075"]);
    assert!(table.status.success());
    assert!(stdout(&table).contains("steer"));
}

#[test]
fn linearize_prints_eigenvalues_per_speed() {
    let o = awd(&["linearize", "--speeds", "5,10,15", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    let speeds = v["speeds"].as_array().unwrap();
    assert_eq!(speeds.len(), 3);
    for (s, expect) in speeds.iter().zip([5.0, 10.0, 15.0]) {
        assert!((s["speed_mps"].as_f64().unwrap() - expect).abs() < 1e-9);
        let eig = s["eigenvalues"].as_array().unwrap();
        assert!(!eig.is_empty());
        for e in eig {
            assert!(e["re"].is_number() && e["im"].is_number() && e["mode"].is_string());
        }
    }
    assert!(awd(&["linearize", "--speeds", "5,10"]).status.success());
}

#[test]
fn simulate_steady_turn_writes_csv_and_summary_deterministically() {
    let s = Scratch::new("cli-simulate");
    let m = fixture("manoeuvres/steady_turn.toml");
    let run = |dir: &Path| {
        let o = awd(&[
            "simulate",
            "--model",
            "symbolic",
            "--manoeuvre",
            path_str(&m),
            "--out",
            path_str(dir),
            "--json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
        assert_eq!(v["status"], "ok");
        assert!(v["failure_time_s"].is_null());
        assert_eq!(v["sim_time_s"], 30.0);
        assert!(v["wall_time_s"].is_number());
        assert!(v["real_time_factor"].is_number());
        let file: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(file["status"], "ok");
        std::fs::read(dir.join("timeseries.csv")).unwrap()
    };
    let a = run(&s.path().join("a"));
    let b = run(&s.path().join("b"));
    assert_eq!(a, b, "bit-reproducible time series");
    let text = String::from_utf8(a).unwrap();
    assert_eq!(text.lines().count(), 3002);
    assert!(text.starts_with("t_s,x_m,y_m,yaw_rad,roll_rad,steer_rad,speed_mps,yaw_rate_radps,"));
}

#[test]
fn reproduce_writes_the_suite_and_the_steady_turn_verification() {
    let s = Scratch::new("cli-reproduce");
    let out = s.path().join("out");
    let o = awd(&["reproduce", "--out", path_str(&out)]);
    // 0: every run of the suite ends as its manoeuvre declares (the paper's
    // `ok`, the low-grip scenarios' own outcomes); 3 would be one that did not.
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stdout(&o).contains("traction power"));
    // The suite's report and summary at the top, every model's runs listed.
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for model in ["symbolic", "multibody_equivalent", "multibody"] {
        assert!(report.contains(model), "report lacks {model}");
    }
    assert!(out.join("summary.json").is_file());
    // The Sec. VII verification in its own directory.
    let ver = out.join("verification");
    assert!(ver.join("steady_turn").join("timeseries.csv").is_file());
    assert!(ver.join("report.md").is_file());
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(ver.join("summary.json")).unwrap()).unwrap();
    assert_eq!(v["run"]["status"], "ok");
    assert_eq!(v["paper"]["traction_power_w"], 1446.0);
    // The wall time of every stage is accounted for (issue 18: the family
    // table, its modes and the verification were missing from the timings).
    let read = |p: std::path::PathBuf| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    let t = read(out.join("timings.json"));
    for k in [
        "runs_wall_s",
        "root_locus_wall_s",
        "family_wall_s",
        "roll_sweep_wall_s",
        "outputs_wall_s",
    ] {
        assert!(
            t[k].as_f64().is_some_and(|x| x > 0.0),
            "timings.json {k}: {}",
            t[k]
        );
    }
    let tv = read(ver.join("timings.json"));
    assert!(
        tv["verification_wall_s"].as_f64().is_some_and(|x| x > 0.0),
        "{tv}"
    );
    for k in ["force_n", "moment_nm"] {
        let mean = v["window"][k]["mean"].as_f64().unwrap();
        assert!(
            mean.abs()
                < v["paper"][if k == "force_n" {
                    "force_residual_n"
                } else {
                    "moment_residual_nm"
                }]
                .as_f64()
                .unwrap()
        );
    }
    let csv = std::fs::read_to_string(ver.join("steady_turn").join("timeseries.csv")).unwrap();
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .ends_with("balance_force_n,balance_moment_nm,balance_power_w")
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("| paper |") && report.contains("1446"));
}
