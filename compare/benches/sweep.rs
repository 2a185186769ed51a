//! Criterion: what a sweep run costs against a single run (issue 18: a
//! sweep of N runs ≤ 1.2 × N single runs). The plan is the issue's own
//! case: `fixtures/manoeuvres/steady_turn.toml`, whose name once made every
//! run compute the steady-turn family table and its modes, here shortened to
//! [`DURATION_S`] and swept over [`SPEEDS_MPS`] on the paper's model.
//! `sweep` runs the plan ([`Plan::run`], rayon over the runs: set
//! `RAYON_NUM_THREADS=1` for the per-run overhead alone); `single` runs the
//! same points one by one through the path of `awd simulate`
//! ([`single_run::simulate`]), so the ratio of the two is the sweep's cost
//! per run over a run's.

use std::hint::black_box;
use std::path::{Path, PathBuf};

use compare::single_run;
use compare::sweep_plan::Plan;
use criterion::{Criterion, criterion_group, criterion_main};
use vehicle::Vehicle;

/// Duration of each run [s].
const DURATION_S: f64 = 5.0;
/// The sweep's speeds [m/s].
const SPEEDS_MPS: [f64; 4] = [12.0, 14.0, 15.0, 16.0];

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures")
}

/// The plan file, written into `dir`.
fn plan_file(dir: &Path) -> PathBuf {
    let f = fixtures();
    let speeds: Vec<String> = SPEEDS_MPS.iter().map(|v| format!("{v:?}")).collect();
    let text = format!(
        "vehicle = {:?}\nmanoeuvre = {:?}\nmodel = \"symbolic\"\n\
         [[axis]]\nkey = \"manoeuvre.duration_s\"\nvalues = [{DURATION_S:?}]\n\
         [[axis]]\nkey = \"manoeuvre.initial.speed_mps\"\nvalues = [{}]\n",
        f.join("vehicles/paper_awd.toml"),
        f.join("manoeuvres/steady_turn.toml"),
        speeds.join(", ")
    );
    let path = dir.join("plan.toml");
    std::fs::write(&path, text).expect("the plan is written");
    path
}

fn bench(c: &mut Criterion) {
    let dir = tempfile::tempdir().expect("a scratch directory");
    let plan = Plan::load(&plan_file(dir.path())).expect("the plan loads");
    let vehicle_file = fixtures().join("vehicles/paper_awd.toml");
    let v = Vehicle::from_file(&vehicle_file).expect("the paper's vehicle");
    let base = compare::Manoeuvre::from_file(fixtures().join("manoeuvres/steady_turn.toml"))
        .expect("the steady turn");
    let points: Vec<compare::Manoeuvre> = SPEEDS_MPS
        .iter()
        .map(|&speed| {
            let mut m = base.clone();
            m.duration_s = DURATION_S;
            m.initial.speed_mps = speed;
            m
        })
        .collect();
    let mut g = c.benchmark_group("sweep_vs_single");
    g.sample_size(10);
    g.bench_function(format!("sweep/{}_runs", SPEEDS_MPS.len()), |b| {
        b.iter(|| black_box(plan.run(None)))
    });
    g.bench_function(
        format!("single/{}_runs_one_by_one", SPEEDS_MPS.len()),
        |b| {
            b.iter(|| {
                for m in &points {
                    black_box(single_run::simulate(&v, &vehicle_file, m, "symbolic").is_ok());
                }
            })
        },
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
