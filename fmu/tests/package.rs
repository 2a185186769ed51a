//! Where `awd fmu` finds the FMU's binary.

use std::fs::File;
use std::time::{Duration, SystemTime};

use awd_fmu::package::{CDYLIB_FILE, PackageError, binary_beside};

/// Reference: cargo's layout (`cargo build` copies a cdylib up to
/// target/<profile>/, `cargo test` leaves it in deps/). Bug caught: CI's
/// `cargo test` build not found, a stale copied-up binary packed instead of
/// the newer one in deps/, a missing binary without the command to build it.
#[test]
fn the_binary_is_the_newer_of_target_dir_and_deps() {
    let dir = tempfile::tempdir().unwrap();
    let exe = dir.path().join("awd");
    match binary_beside(&exe) {
        Err(e @ PackageError::MissingBinary { .. }) => {
            assert!(e.to_string().contains("cargo build -p awd-fmu"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    std::fs::create_dir(dir.path().join("deps")).unwrap();
    let deps = dir.path().join("deps").join(CDYLIB_FILE);
    File::create(&deps).unwrap();
    assert_eq!(binary_beside(&exe).unwrap(), deps);
    let up = dir.path().join(CDYLIB_FILE);
    let old = SystemTime::now() - Duration::from_secs(3600);
    File::create(&up).unwrap().set_modified(old).unwrap();
    assert_eq!(binary_beside(&exe).unwrap(), deps, "deps/ is newer");
    File::options()
        .write(true)
        .open(&deps)
        .unwrap()
        .set_modified(old - Duration::from_secs(60))
        .unwrap();
    assert_eq!(
        binary_beside(&exe).unwrap(),
        up,
        "the copied-up one is newer"
    );
}
