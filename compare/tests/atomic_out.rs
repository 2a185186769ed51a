//! Atomic, exclusive output directories (issue 9, item 4): staging beside
//! `--out`, a manifest written last, a lock against a second run, cleanup
//! after SIGINT and after SIGKILL, no stale file surviving a new run.

mod common;

use std::fs;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use common::{Scratch, fixture, repo_root};

const AWD: &str = env!("CARGO_BIN_EXE_awd");

fn simulate(out: &Path, manoeuvre: &str) -> Command {
    let mut c = Command::new(AWD);
    c.args(["simulate", "--json", "--manoeuvre"])
        .arg(fixture(manoeuvre))
        .arg("--out")
        .arg(out)
        .current_dir(repo_root());
    c
}

fn run(out: &Path, manoeuvre: &str) -> Output {
    simulate(out, manoeuvre).output().expect("run awd")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Entries of `dir` whose names start with `prefix`.
fn hidden(dir: &Path, prefix: &str) -> Vec<String> {
    Scratch::entries(dir)
        .into_iter()
        .filter(|n| n.starts_with(prefix))
        .collect()
}

const SHORT: &str = "manoeuvres/minor_steer_torque.toml";

/// Reference: the manifest's own definition (every file, size, SHA-256),
/// recomputed here. Bug caught: a stale file from an earlier run kept beside
/// new ones, or a manifest that does not match the files.
#[test]
fn a_second_run_replaces_the_output_and_the_manifest_matches_it() {
    let s = Scratch::new("atomic-replace");
    let out = s.path().join("out");
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    fs::write(out.join("stale.txt"), b"from an earlier run").unwrap();
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(
        Scratch::entries(&out),
        ["manifest.json", "summary.json", "timeseries.csv"]
    );
    let m: serde_json::Value =
        serde_json::from_str(&fs::read_to_string(out.join("manifest.json")).unwrap()).unwrap();
    let files = m["files"].as_array().unwrap();
    assert_eq!(files.len(), 2);
    for f in files {
        let bytes = fs::read(out.join(f["path"].as_str().unwrap())).unwrap();
        assert_eq!(f["size"].as_u64().unwrap(), bytes.len() as u64);
        let hash = compare::report::staging::sha256_hex(&bytes);
        assert_eq!(f["sha256"].as_str().unwrap(), hash);
    }
    // Nothing left beside it but the lock file.
    assert_eq!(hidden(s.path(), ".out"), [".out.awd-lock"]);
}

/// Reference: an advisory lock held by another process. Bug caught: two
/// runs writing into one directory and mixing their files.
#[test]
fn a_run_into_a_locked_output_is_refused() {
    let s = Scratch::new("atomic-lock");
    let out = s.path().join("out");
    let lock = fs::File::create(s.path().join(".out.awd-lock")).unwrap();
    lock.try_lock().expect("the test takes the lock");
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("another awd run is writing"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists(), "nothing written");
    drop(lock);
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// Reference: a SIGKILL leaves its staging directory. Bug caught: leftovers
/// of a killed run kept for good.
#[test]
fn leftovers_of_a_killed_run_are_removed_by_the_next() {
    let s = Scratch::new("atomic-kill");
    let out = s.path().join("out");
    let left = s.path().join(".out.awd-staging-999999-0");
    fs::create_dir_all(&left).unwrap();
    fs::write(left.join("timeseries.csv"), b"half").unwrap();
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(!left.exists());
}

/// Reference: what the user's directory held. Bug caught: a directory of
/// someone else's files deleted by the swap.
#[test]
fn a_directory_not_written_by_awd_is_never_replaced() {
    let s = Scratch::new("atomic-foreign");
    let out = s.path().join("mine");
    fs::create_dir_all(&out).unwrap();
    fs::write(out.join("notes.txt"), b"keep me").unwrap();
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("not written by awd"), "{}", stderr(&o));
    assert_eq!(fs::read(out.join("notes.txt")).unwrap(), b"keep me");
}

/// Reference: SIGINT's documented handling. Bug caught: a half-written
/// staging directory left behind, or an interrupted run replacing the output.
#[test]
fn sigint_removes_the_staging_directory_and_keeps_the_old_output() {
    let s = Scratch::new("atomic-sigint");
    let out = s.path().join("out");
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let before = fs::read(out.join("summary.json")).unwrap();
    let mut child = simulate(&out, "manoeuvres/steady_turn.toml")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while hidden(s.path(), ".out.awd-staging-").is_empty() {
        assert!(
            started.elapsed() < Duration::from_secs(20),
            "no staging dir"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    assert!(hidden(s.path(), ".out.awd-staging-").is_empty());
    assert_eq!(fs::read(out.join("summary.json")).unwrap(), before);
}
