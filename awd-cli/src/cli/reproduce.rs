//! `awd reproduce`: the paper suite on every model into DIR (figures,
//! report.md, summary.json) and the Sec. VII steady-turn verification in
//! DIR/verification.

use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result};
use clap::Args;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};

use compare::Manoeuvre;
use compare::analysis::steady_turn::{self, REPORT_FILE, RUN_DIR};
use compare::report;
use compare::report::output::{self, SUMMARY_FILE};
use compare::report::staging::Staging;
use compare::suite::SuiteConfig;

use super::compare::{run_suite, suite_outcome};
use super::{DEFAULT_VEHICLE, Outcome, load_vehicle, progress_bar};

/// The output directory of `reproduce` when `--out` is not given.
const DEFAULT_OUT: &str = "out";

/// Subdirectory of `reproduce`'s output holding the steady-turn verification.
const VERIFICATION_DIR: &str = "verification";

#[derive(Debug, Args)]
pub(crate) struct ReproduceArgs {
    /// Output directory, created if missing.
    #[arg(long, default_value = DEFAULT_OUT)]
    pub(crate) out: PathBuf,
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    pub(crate) vehicle: PathBuf,
    /// Also write a Foxglove-readable MCAP log per case (run.mcap).
    #[arg(long)]
    pub(crate) mcap: bool,
}

/// The main job: every manoeuvre of the paper suite on every model, the
/// figures, report.md and summary.json in DIR; the Sec. VII steady-turn
/// verification (trim + closed-loop balances against the paper) in
/// DIR/verification.
pub(crate) fn cmd_reproduce(a: &ReproduceArgs) -> Result<Outcome> {
    let vehicle = load_vehicle(&a.vehicle)?;
    let manoeuvre_file = Path::new(steady_turn::MANOEUVRE_FILE);
    let manoeuvre = Manoeuvre::from_file(manoeuvre_file)?;
    let mut cfg = SuiteConfig::paper(Path::new("."));
    cfg.vehicle_file = a.vehicle.clone();
    let stage = Staging::begin(&a.out)?;
    let suite = run_suite(cfg, Some(stage.path()), a.mcap)?;
    let verification = stage.path().join(VERIFICATION_DIR);
    let run_dir = verification.join(RUN_DIR);
    output::prepare_dir(&verification)?;
    output::prepare_dir(&run_dir)?;
    let model = Model::new(&vehicle, Options::default());
    let bar = progress_bar(&manoeuvre, false);
    let started = std::time::Instant::now();
    let v = steady_turn::verify(&model, &manoeuvre, SimConfig::default(), |_| bar.inc(1))
        .context("steady-turn verification")?;
    let verification_wall_s = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    output::write_timeseries(&run_dir, &v.run.samples, Some(&v.balances))?;
    let summary = v.summary(
        &a.vehicle.display().to_string(),
        &manoeuvre_file.display().to_string(),
        &manoeuvre,
    );
    output::write_json(&verification.join(SUMMARY_FILE), &summary)?;
    // Wall-clock time, kept out of the deterministic summary as the suite's is.
    output::write_json(
        &verification.join(report::TIMINGS_FILE),
        &serde_json::json!({ "verification_wall_s": verification_wall_s }),
    )?;
    output::write_atomic(
        &verification.join(REPORT_FILE),
        steady_turn::report_markdown(&summary).as_bytes(),
    )?;
    stage.commit()?;
    print!("{}", steady_turn::summary_table(&summary));
    println!("wrote {}", a.out.display());
    let mut outcome = suite_outcome(&suite);
    if let Some(f) = &v.run.failure {
        eprintln!("error: the steady-turn run did not complete: {f}");
        outcome = Outcome::RunFailed;
    }
    let failed: Vec<String> = suite
        .summary
        .manoeuvres
        .iter()
        .flat_map(|m| {
            m.cases.iter().filter(|c| !c.as_expected()).map(move |c| {
                format!(
                    "{} {} ({} at {} s; expected {}{})",
                    m.name,
                    c.model,
                    c.status,
                    c.failure_time_s
                        .map_or_else(|| "-".to_string(), vehicle::fmt_value),
                    c.outcome.expected_status.join(" or "),
                    c.outcome
                        .violations
                        .iter()
                        .map(|v| format!("; {v}"))
                        .collect::<String>()
                )
            })
        })
        .collect();
    for w in report::suite_warnings(&suite.summary) {
        eprintln!("warning: {w}");
    }
    if !failed.is_empty() {
        eprintln!(
            "runs that did not end as their manoeuvre declares (see the report): {}",
            failed.join(", ")
        );
    }
    Ok(outcome)
}
