//! Sweep plans without running them: shard parsing, run numbering, the
//! split of a plan into shards, the merge's checks, and dotted-key changes
//! validated as files.

use std::path::{Path, PathBuf};

use compare::overrides::{self, OverrideError};
use compare::sweep_plan::{self, Plan, Row, Rows, Shard};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn plan_in(dir: &Path) -> Plan {
    let f = dir.join("plan.toml");
    let text = format!(
        "vehicle = {:?}\nmanoeuvre = {:?}\nmodel = \"symbolic\"\n\n\
         [[axis]]\nkey = \"vehicle.drive.front_split\"\nvalues = [0.0, 0.5]\n\n\
         [[axis]]\nkey = \"manoeuvre.initial.speed_mps\"\nvalues = [10.0, 12.0, 14.0]\n",
        repo().join("fixtures/vehicles/paper_awd.toml"),
        repo().join("fixtures/manoeuvres/minor_steer_torque.toml"),
    );
    std::fs::write(&f, text).unwrap();
    Plan::load(&f).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("awd-sweep-plan-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn shards_parse_and_refuse_bad_text() {
    assert_eq!("1/4".parse::<Shard>(), Ok(Shard { index: 1, count: 4 }));
    for bad in ["4/4", "0/0", "1", "a/2", "-1/2"] {
        assert!(bad.parse::<Shard>().is_err(), "{bad}");
    }
}

#[test]
fn runs_are_numbered_first_axis_slowest_and_shards_partition_them() {
    let dir = tmp("order");
    let plan = plan_in(&dir);
    assert_eq!(plan.len(), 6);
    let p4 = plan.point(4);
    assert_eq!(p4[0].1.as_float(), Some(0.5));
    assert_eq!(p4[1].1.as_float(), Some(12.0));
    let mut all: Vec<usize> = (0..3)
        .flat_map(|i| plan.runs_of(Some(Shard { index: i, count: 3 })))
        .collect();
    all.sort_unstable();
    assert_eq!(all, (0..6).collect::<Vec<_>>());
    assert_eq!(plan.runs_of(Some(Shard { index: 1, count: 3 })), vec![1, 4]);
}

fn rows(runs: &[usize], sha: &str) -> Rows {
    Rows {
        plan_sha256: sha.to_string(),
        runs_total: 3,
        shard: None,
        rows: runs
            .iter()
            .map(|&run| Row {
                run,
                parameters: Vec::new(),
                status: "ok".into(),
                failure_time_s: None,
                failure_message: None,
                metrics: Default::default(),
            })
            .collect(),
    }
}

#[test]
fn merge_wants_every_run_once_from_one_plan() {
    let part = |r: &[usize], sha: &str| (PathBuf::from("x"), rows(r, sha));
    let ok = sweep_plan::merge(&[part(&[1], "a"), part(&[0, 2], "a")]).unwrap();
    assert_eq!(ok.rows.iter().map(|r| r.run).collect::<Vec<_>>(), [0, 1, 2]);
    let missing = sweep_plan::merge(&[part(&[0, 2], "a")]).unwrap_err();
    assert!(
        missing.to_string().contains("run 1 is in no shard"),
        "{missing}"
    );
    let twice = sweep_plan::merge(&[part(&[0, 1], "a"), part(&[1, 2], "a")]).unwrap_err();
    assert!(twice.to_string().contains("more than one shard"), "{twice}");
    let other = sweep_plan::merge(&[part(&[0], "a"), part(&[1, 2], "b")]).unwrap_err();
    assert!(other.to_string().contains("another plan"), "{other}");
}

#[test]
fn a_changed_vehicle_gets_the_message_of_a_file_with_that_value() {
    let file = repo().join("fixtures/vehicles/paper_awd.toml");
    let v = vehicle::Vehicle::from_file(&file).unwrap();
    let same = overrides::vehicle_with(&v, &file, &[]).unwrap();
    assert_eq!(same, v);
    let change = [("drive.front_split".to_string(), toml::Value::Float(1.5))];
    let err = overrides::vehicle_with(&v, &file, &change).unwrap_err();
    let text = std::fs::read_to_string(&file)
        .unwrap()
        .replace("front_split = 0.0 ", "front_split = 1.5 ");
    let from_file = vehicle::Vehicle::from_toml_str(&text, &file).unwrap_err();
    assert_eq!(err.to_string(), from_file.to_string());
    let unknown = [("geometry.trial".to_string(), toml::Value::Float(0.1))];
    let err = overrides::vehicle_with(&v, &file, &unknown).unwrap_err();
    assert!(err.to_string().contains("unknown field `trial`"), "{err}");
    let through = [("name.first".to_string(), toml::Value::Integer(1))];
    assert!(matches!(
        overrides::vehicle_with(&v, &file, &through),
        Err(OverrideError::Key { .. })
    ));
}
