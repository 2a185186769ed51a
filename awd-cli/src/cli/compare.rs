//! `awd compare`: one manoeuvre (or sweep) file on every model, the
//! comparison report written to DIR; and the suite runner with progress
//! bars that `regress` and `reproduce` share.

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};

use anyhow::Result;
use clap::Args;
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

use compare::report;
use compare::report::staging::Staging;
use compare::scenario::budget;
use compare::suite::{Suite, SuiteConfig, SuiteRun};

use super::{DEFAULT_VEHICLE, Outcome};

#[derive(Debug, Args)]
pub(crate) struct CompareArgs {
    /// Manoeuvre file (TOML; a plain manoeuvre or a split sweep).
    #[arg(long)]
    pub(crate) manoeuvre: PathBuf,
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    pub(crate) vehicle: PathBuf,
    /// Output directory, created if missing.
    #[arg(long)]
    pub(crate) out: PathBuf,
    /// Also write a Foxglove-readable MCAP log per case (run.mcap).
    #[arg(long)]
    pub(crate) mcap: bool,
}

/// Run a suite with one progress bar per job (hidden off a terminal),
/// write its outputs if asked, and print its summary table.
pub(crate) fn run_suite(cfg: SuiteConfig, out: Option<&Path>, mcap: bool) -> Result<SuiteRun> {
    let suite = Suite::load(cfg)?;
    let jobs = suite.jobs();
    for j in &jobs {
        let dt = (j.model == "multibody").then_some(multibody::Config::default().dt_s);
        budget::check(&j.manoeuvre, dt)?;
    }
    let mp = MultiProgress::new();
    if !std::io::stderr().is_terminal() {
        mp.set_draw_target(ProgressDrawTarget::hidden());
    }
    let style = ProgressStyle::with_template("{msg:32} [{bar:30}] {percent:>3}%")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    let bars: Vec<ProgressBar> = jobs
        .iter()
        .map(|j| {
            let b = mp.add(ProgressBar::new(j.expected_samples()));
            b.set_style(style.clone());
            b.set_message(j.label());
            b
        })
        .collect();
    let started = std::time::Instant::now();
    let mut run = suite.run(&|i, _t_s| bars[i].inc(1));
    bars.iter().for_each(ProgressBar::finish_and_clear);
    if let Some(o) = out {
        report::write_outputs_with(&mut run, o, mcap)?;
    }
    print!("{}", report::summary_table(&run.summary));
    eprintln!("suite finished in {:.1} s", started.elapsed().as_secs_f64());
    Ok(run)
}

/// Whether every case of a suite ended as its manoeuvre declares
/// (`[expected]`; without one: `ok`).
pub(crate) fn suite_outcome(run: &SuiteRun) -> Outcome {
    let all = run
        .summary
        .manoeuvres
        .iter()
        .all(|m| m.cases.iter().all(|c| c.as_expected()));
    if all { Outcome::Ok } else { Outcome::RunFailed }
}

pub(crate) fn cmd_compare(a: &CompareArgs) -> Result<Outcome> {
    let cfg = SuiteConfig::single(&a.vehicle, &a.manoeuvre);
    let stage = Staging::begin(&a.out)?;
    let run = run_suite(cfg, Some(stage.path()), a.mcap)?;
    stage.commit()?;
    println!("wrote {}", a.out.display());
    Ok(suite_outcome(&run))
}
