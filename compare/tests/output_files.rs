//! CSV layout, round-trip number printing and atomic writing.

mod common;

use common::{Scratch, observation};
use compare::plant::Inputs;
use compare::report::output::{
    self, BALANCE_COLUMNS, OutputError, SUMMARY_FILE, TIMESERIES_FILE, timeseries_csv,
    timeseries_header,
};
use compare::report::timeseries;
use compare::run::Sample;
use compare::signals::SignalInfo;
use symbolic::balance::Balance;

/// The columns every consumer relies on, in order.
const REQUIRED: &[&str] = &[
    "t_s",
    "x_m",
    "y_m",
    "yaw_rad",
    "roll_rad",
    "steer_rad",
    "speed_mps",
    "yaw_rate_radps",
    "roll_rate_radps",
    "steer_rate_radps",
    "tau_steer_nm",
    "tau_rear_nm",
    "tau_front_nm",
    "rear_fx_n",
    "rear_fy_n",
    "rear_fz_n",
    "rear_lambda",
    "rear_alpha_rad",
    "front_fx_n",
    "front_fy_n",
    "front_fz_n",
    "front_lambda",
    "front_alpha_rad",
    "drive_power_w",
];

fn sample(t: f64, x: f64) -> Sample {
    let mut o = observation(t, 15.0, 0.075, 0.1);
    o.x = x;
    o.rear.fx = 97.25;
    o.front.alpha = -1.0e-7;
    o.drive_power = 1446.0;
    Sample {
        t_s: t,
        observation: o,
        inputs: Inputs {
            tau_rear: 30.0,
            tau_front: 0.5,
            tau_steer: -1.25,
        },
        state: None,
    }
}

#[test]
fn header_starts_with_the_required_columns_in_order() {
    let h = timeseries_header(false);
    assert_eq!(&h[..REQUIRED.len()], REQUIRED);
    let unique: std::collections::BTreeSet<_> = h.iter().collect();
    assert_eq!(unique.len(), h.len(), "no duplicate column");
    let hb = timeseries_header(true);
    assert_eq!(&hb[..h.len()], &h[..]);
    assert_eq!(&hb[h.len()..], BALANCE_COLUMNS);
}

#[test]
fn rows_match_the_header_and_hold_the_values() {
    let samples = [sample(0.0, 0.0), sample(0.01, 0.15)];
    let csv = timeseries_csv(&samples, None);
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 3);
    let h: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(h, timeseries_header(false));
    let col = |name: &str| h.iter().position(|c| *c == name).unwrap();
    let row: Vec<&str> = lines[2].split(',').collect();
    assert_eq!(row.len(), h.len());
    assert_eq!(row[col("t_s")], "0.01");
    assert_eq!(row[col("x_m")], "0.15");
    assert_eq!(row[col("speed_mps")], "15.0");
    assert_eq!(row[col("yaw_rate_radps")], "0.075");
    assert_eq!(row[col("roll_rad")], "0.1");
    assert_eq!(row[col("tau_steer_nm")], "-1.25");
    assert_eq!(row[col("tau_rear_nm")], "30.0");
    assert_eq!(row[col("tau_front_nm")], "0.5");
    assert_eq!(row[col("rear_fx_n")], "97.25");
    assert_eq!(row[col("front_alpha_rad")], "-1e-7");
    assert_eq!(row[col("drive_power_w")], "1446.0");
    assert!(csv.ends_with('\n'));
}

#[test]
fn numbers_round_trip_exactly() {
    let values = [
        0.1 + 0.2,
        1.0e-7,
        1.0 / 3.0,
        1.0e300,
        -0.0,
        5e-324,
        f64::MAX,
    ];
    let samples: Vec<Sample> = values.iter().map(|&x| sample(1.0, x)).collect();
    let csv = timeseries_csv(&samples, None);
    let h = timeseries_header(false);
    let col = h.iter().position(|c| c == "x_m").unwrap();
    for (line, &x) in csv.lines().skip(1).zip(&values) {
        let cell = line.split(',').nth(col).unwrap();
        let back: f64 = cell.parse().unwrap();
        assert_eq!(back.to_bits(), x.to_bits(), "{cell}");
    }
    let nan = timeseries_csv(&[sample(0.0, f64::NAN)], None);
    assert!(nan.lines().nth(1).unwrap().split(',').nth(col) == Some("NaN"));
}

#[test]
fn balance_columns_and_missing_balances() {
    let samples = [sample(0.0, 0.0), sample(0.01, 0.0)];
    let b = [
        Some(Balance {
            force_n: 0.5,
            moment_nm: 0.25,
            power_w: -0.125,
        }),
        None,
    ];
    let csv = timeseries_csv(&samples, Some(&b));
    let lines: Vec<&str> = csv.lines().collect();
    let n = timeseries_header(true).len();
    for l in &lines {
        assert_eq!(l.split(',').count(), n, "{l}");
    }
    assert!(lines[1].ends_with(",0.5,0.25,-0.125"));
    assert!(lines[2].ends_with(",,,"));
}

#[test]
fn same_samples_give_identical_bytes() {
    let s = Scratch::new("determinism");
    let samples: Vec<Sample> = (0..50)
        .map(|k| sample(k as f64 / 100.0, (k as f64).sqrt()))
        .collect();
    let a = output::write_timeseries(s.path(), &samples, None).unwrap();
    let first = std::fs::read(&a).unwrap();
    output::write_timeseries(s.path(), &samples, None).unwrap();
    assert_eq!(std::fs::read(&a).unwrap(), first);
    assert_eq!(
        Scratch::entries(s.path()),
        vec![TIMESERIES_FILE.to_string()]
    );
}

#[test]
fn atomic_write_creates_and_replaces_without_leftovers() {
    let s = Scratch::new("atomic");
    let p = s.path().join("a.txt");
    output::write_atomic(&p, b"one").unwrap();
    assert_eq!(std::fs::read(&p).unwrap(), b"one");
    output::write_atomic(&p, b"two").unwrap();
    assert_eq!(std::fs::read(&p).unwrap(), b"two");
    assert_eq!(Scratch::entries(s.path()), vec!["a.txt".to_string()]);
}

/// Reference: the mode `File::create` gives a new file in the same
/// directory (0o666 less the umask), which the hand-written writer had.
/// Bug caught: outputs left at `tempfile`'s 0o600, readable by their owner only.
#[cfg(unix)]
#[test]
fn atomic_write_gives_the_mode_of_a_created_file() {
    use std::os::unix::fs::PermissionsExt as _;
    let s = Scratch::new("atomic-mode");
    let p = s.path().join("a.txt");
    output::write_atomic(&p, b"one").unwrap();
    let plain = s.path().join("plain.txt");
    std::fs::File::create(&plain).unwrap();
    let mode = |p: &std::path::Path| std::fs::metadata(p).unwrap().permissions().mode();
    assert_eq!(mode(&p), mode(&plain));
}

#[test]
fn failed_atomic_write_leaves_no_file() {
    let s = Scratch::new("atomic-fail");
    // The target is a non-empty directory: the final rename must fail.
    let target = s.path().join(TIMESERIES_FILE);
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("keep"), b"x").unwrap();
    let e = output::write_atomic(&target, b"data").unwrap_err();
    assert!(matches!(e, OutputError::Io { .. }), "{e:?}");
    assert!(e.to_string().contains(TIMESERIES_FILE), "{e}");
    assert_eq!(
        Scratch::entries(s.path()),
        vec![TIMESERIES_FILE.to_string()],
        "no temporary file left"
    );
    assert_eq!(Scratch::entries(&target), vec!["keep".to_string()]);
    // A missing directory: nothing is created.
    let missing = s.path().join("missing").join("x.csv");
    assert!(output::write_atomic(&missing, b"data").is_err());
    assert!(!s.path().join("missing").exists());
    // Not a file path.
    assert!(matches!(
        output::write_atomic(std::path::Path::new("/"), b""),
        Err(OutputError::NotAFile { .. })
    ));
}

#[test]
fn prepare_dir_creates_and_leaves_nothing_behind() {
    let s = Scratch::new("prepare");
    let dir = s.path().join("a").join("b");
    output::prepare_dir(&dir).unwrap();
    assert!(dir.is_dir());
    assert!(Scratch::entries(&dir).is_empty());
    output::prepare_dir(&dir).unwrap();
}

#[test]
fn prepare_dir_refuses_a_path_under_a_file() {
    let s = Scratch::new("prepare-fail");
    let file = s.path().join("plain");
    std::fs::write(&file, b"x").unwrap();
    let dir = file.join("out");
    let e = output::prepare_dir(&dir).unwrap_err();
    assert!(e.to_string().starts_with(&dir.display().to_string()), "{e}");
    assert!(
        e.to_string().contains("cannot create the output directory"),
        "{e}"
    );
    assert_eq!(Scratch::entries(s.path()), vec!["plain".to_string()]);
}

#[test]
fn json_is_written_atomically_and_parses_back() {
    let s = Scratch::new("json");
    let p = s.path().join(SUMMARY_FILE);
    let v = serde_json::json!({"status": "ok", "failure_time_s": null, "x": 0.1});
    output::write_json(&p, &v).unwrap();
    let back: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    assert_eq!(back, v);
    assert_eq!(Scratch::entries(s.path()), vec![SUMMARY_FILE.to_string()]);
}

/// Reference: `timeseries.csv` itself, parsed back (shortest round-trip
/// numbers, so exact). The columns Python returns are built from the signal
/// tables, not by reading the CSV; they must hold the CSV's names in its
/// order and its cells bit for bit (an empty cell a missing value), with
/// balances and a plant's own signals, a short row and a NaN among them.
/// Bug caught: Python's columns and the CSV drifting apart.
#[test]
fn the_columns_are_the_csv_cell_for_cell() {
    let samples = [sample(0.0, 0.5), sample(0.01, f64::NAN), sample(0.02, -3.0)];
    let b = [
        Some(Balance {
            force_n: 0.5,
            moment_nm: 0.25,
            power_w: -0.125,
        }),
        None,
        Some(Balance {
            force_n: 1.0 / 3.0,
            moment_nm: 0.0,
            power_w: 1e-300,
        }),
    ];
    let extra = [
        SignalInfo {
            name: "a_m",
            unit: "m",
            description: "a",
        },
        SignalInfo {
            name: "b_rad",
            unit: "rad",
            description: "b",
        },
    ];
    let rows = vec![vec![1.5, 2.5], vec![0.1], vec![f64::NAN, -0.0]];
    let cols = timeseries::columns(&samples, Some(&b), &extra, &rows);
    let csv = output::timeseries_csv_with_extras(&samples, Some(&b), &extra, &rows);
    let mut lines = csv.lines();
    let names: Vec<&str> = lines.next().unwrap().split(',').collect();
    let mine: Vec<&str> = cols.iter().map(|c| c.info.name).collect();
    assert_eq!(names, mine);
    assert_eq!(&names[names.len() - 2..], ["a_m", "b_rad"]);
    let mut n = 0;
    for (i, line) in lines.enumerate() {
        for (cell, c) in line.split(',').zip(&cols) {
            let back: Option<f64> = (!cell.is_empty()).then(|| cell.parse().unwrap());
            assert_eq!(
                back.map(f64::to_bits),
                c.cells[i].map(f64::to_bits),
                "{} row {i}",
                c.info.name
            );
            n += 1;
        }
    }
    assert_eq!(n, 3 * cols.len());
    assert_eq!(cols.last().unwrap().cells[1], None, "short row: empty cell");
}
