//! The declared outcome of a low-grip manoeuvre decides `awd compare`'s exit
//! code (issue 17, item 4).

#[path = "../../compare/tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{Scratch, repo_root};
use compare::suite::{LOW_GRIP_DIR, MANOEUVRE_DIR};

/// A file of the suite's low-grip folder.
fn low_grip(name: &str) -> PathBuf {
    repo_root()
        .join(MANOEUVRE_DIR)
        .join(LOW_GRIP_DIR)
        .join(format!("{name}.toml"))
}

const AWD: &str = env!("CARGO_BIN_EXE_awd");

/// Reference: the README's exit-code table: 0 when every run ended as
/// declared, 3 where one did not. The same uncontrolled run (it ends
/// `tire_lost` on every model) exits 0 as declared and 3 when the copy
/// declares `ok`, and the report says which. Bug caught: the exit code
/// still read from the bare status (3 for a declared spin-out), or the
/// declaration ignored (0 for an undeclared failure).
#[test]
fn the_exit_code_follows_the_declared_outcome() {
    let s = Scratch::new("low-grip-exit");
    let awd = |m: &Path, out: &str| {
        Command::new(AWD)
            .args(["compare", "--manoeuvre"])
            .arg(m)
            .arg("--out")
            .arg(s.path().join(out))
            .current_dir(repo_root())
            .output()
            .unwrap()
    };
    let declared = low_grip("accel_mu03_rwd");
    let o = awd(&declared, "declared");
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&declared).unwrap();
    let wrong = text.replace("status = [\"tire_lost\"]", "status = [\"ok\"]");
    assert_ne!(wrong, text);
    let m = s.path().join("accel_mu03_rwd.toml");
    std::fs::write(&m, wrong).unwrap();
    let o = awd(&m, "wrong");
    assert_eq!(o.status.code(), Some(3));
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(s.path().join("wrong/summary.json")).unwrap(),
    )
    .unwrap();
    let case = &summary["manoeuvres"][0]["cases"][0];
    assert_eq!(case["status"], "tire_lost");
    assert_eq!(case["outcome"]["expected_status"][0], "ok");
    assert_eq!(case["outcome"]["status_as_expected"], false);
}
