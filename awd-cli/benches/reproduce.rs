//! `awd reproduce` as a whole: the paper suite on every model, the figures,
//! the report and the Sec. VII verification, as the release binary runs it
//! from the workspace root into a scratch directory.
//!
//! `cargo bench -p awd-cli --bench reproduce`. One sample is one whole
//! reproduce (≈ 70 s of CPU on this 2-core machine, spread over rayon's
//! pool), so the group takes the smallest sample criterion allows and its
//! run takes several minutes; report `uptime` with the figure.

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};

/// Criterion's smallest sample size.
const SAMPLES: usize = 10;

fn reproduce(out: &Path) {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let status = Command::new(env!("CARGO_BIN_EXE_awd"))
        .current_dir(root)
        .arg("reproduce")
        .arg("--out")
        .arg(out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .expect("awd reproduce starts");
    assert!(status.success(), "awd reproduce failed: {status}");
}

fn benches(c: &mut Criterion) {
    let out = std::env::temp_dir().join(format!("awd-bench-reproduce-{}", std::process::id()));
    let mut g = c.benchmark_group("reproduce");
    g.sample_size(SAMPLES)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(1));
    g.bench_function("whole", |b| b.iter(|| reproduce(&out)));
    g.finish();
    let _ = std::fs::remove_dir_all(&out);
}

criterion_group!(reproduce_group, benches);
criterion_main!(reproduce_group);
