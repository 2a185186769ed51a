//! Atomic, exclusive output directories (issue 9, item 4): staging beside
//! `--out`, a manifest written last, a lock against a second run, cleanup
//! after SIGINT and after SIGKILL, no stale file surviving a new run.

#[path = "../../compare/tests/common/mod.rs"]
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
/// Longest wait for a started run's staging directory [s]: a budget
/// against a hang, far past what a loaded machine needs (it is not a
/// timing check).
const STAGING_WAIT_S: u64 = 300;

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
    // Nothing left beside it, not even the lock file.
    assert!(
        hidden(s.path(), ".out.").is_empty(),
        "{:?}",
        hidden(s.path(), ".out.")
    );
}

/// Environment variable that makes this test binary, re-run as a child on
/// [`a_run_into_a_locked_output_is_refused`] alone, hold the lock named by
/// its value until it is killed.
const HOLD_LOCK: &str = "AWD_TEST_HOLD_LOCK";
/// What the holder prints once it holds the lock.
const LOCK_HELD: &str = "AWD-TEST-LOCK-HELD";

/// Reference: an advisory lock held by another process. Bug caught: two
/// runs writing into one directory and mixing their files; a lock that
/// outlives the process that held it.
///
/// The lock is held by a child process (this binary re-run as the holder),
/// not by this test's threads: a lock taken here would be shared with every
/// child another test thread forks at that moment (the open file
/// description goes with the fork until the child's exec), so dropping it
/// here would not release it (issue 24: the old form of this test failed
/// under load with the second run still refused).
#[test]
fn a_run_into_a_locked_output_is_refused() {
    if let Ok(path) = std::env::var(HOLD_LOCK) {
        hold_lock_until_killed(Path::new(&path));
    }
    let s = Scratch::new("atomic-lock");
    let out = s.path().join("out");
    let lock_path = s.path().join(".out.awd-lock");
    let mut holder = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "a_run_into_a_locked_output_is_refused"])
        .args(["--nocapture", "--test-threads=1"])
        .env(HOLD_LOCK, &lock_path)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    let mut reader = std::io::BufReader::new(holder.stdout.take().unwrap());
    while !line.contains(LOCK_HELD) {
        line.clear();
        let n = std::io::BufRead::read_line(&mut reader, &mut line).unwrap();
        assert!(n > 0, "the lock holder exited before taking the lock");
    }
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("another awd run is writing"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists(), "nothing written");
    holder.kill().unwrap();
    holder.wait().unwrap();
    let o = run(&out, SHORT);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

/// The lock holder's side of [`a_run_into_a_locked_output_is_refused`]:
/// take the lock, say so on stdout, and wait to be killed.
fn hold_lock_until_killed(path: &Path) -> ! {
    let lock = fs::File::create(path).expect("the holder creates the lock file");
    lock.try_lock().expect("the holder takes the lock");
    println!("{LOCK_HELD}");
    loop {
        std::thread::park();
    }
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
            started.elapsed() < Duration::from_secs(STAGING_WAIT_S),
            "no staging dir after {STAGING_WAIT_S} s"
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
