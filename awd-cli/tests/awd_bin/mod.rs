//! The `awd` binary as the CLI tests run it: from the repository root,
//! its output captured, and the text of its streams.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

use crate::common::repo_root;

/// The binary cargo built for these tests.
pub const AWD: &str = env!("CARGO_BIN_EXE_awd");

/// Run `awd` with `args` from the repository root.
pub fn awd(args: &[&str]) -> Output {
    Command::new(AWD)
        .args(args)
        .current_dir(repo_root())
        .output()
        .expect("run awd")
}

/// What a run wrote to stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// What a run wrote to stdout.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A path as an argument (the tests' paths are UTF-8).
pub fn path_str(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}
