//! Writing a suite's outputs: per-run `timeseries.csv`, per-case MCAP
//! (optional), the figures, the Markdown reports, `summary.json` and
//! `timings.json`, the independent pieces in parallel; and [`reproduce`],
//! load, run and write in one call.

use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::parallel::parallel_map;
use crate::report::figures::{self, FigureError};
use crate::report::html;
use crate::report::layout::{
    FIGURES_DIR, HTML_FILE, MCAP_FILE, REPORT_FILE, SUMMARY_FILE, TIMINGS_FILE,
};
use crate::report::markdown::{manoeuvre_markdown, report_markdown};
use crate::report::mcap_log::{self, ErrorLog, McapLogError, ModelLog};
use crate::report::output::{self, OutputError};
use crate::report::plan::{PlannedFigure, assign_planned, figure_plan};
use crate::report::staging::Staging;
use crate::suite::config::SuiteConfig;
use crate::suite::error::SuiteError;
use crate::suite::runner::Suite;
use crate::suite::summary::{JobRun, SuiteRun};
use crate::suite::table::SINGLE_CASE;

/// Why the suite could not be set up or written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The suite could not be set up (vehicle, manoeuvre files, model names).
    #[error(transparent)]
    Suite(#[from] SuiteError),
    /// An output could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A figure could not be drawn or written.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// An MCAP log could not be written.
    #[error(transparent)]
    Mcap(#[from] McapLogError),
}

/// The directory of a case inside the output directory.
fn case_dir(out: &Path, manoeuvre: &str, case: &str) -> PathBuf {
    if case == SINGLE_CASE {
        out.join(manoeuvre)
    } else {
        out.join(manoeuvre).join(case)
    }
}

/// What [`write_outputs`] wrote.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Written {
    /// Every file written, relative to the output directory, sorted.
    pub files: Vec<String>,
}

/// A unit of output work.
enum OutputWork<'a> {
    Timeseries(&'a JobRun),
    Mcap(usize, String),
    Figure(&'a PlannedFigure),
}

/// Write every output of `run` into `out` (created if missing), in
/// parallel; fills `run.timings.outputs_wall_s`.
pub fn write_outputs(run: &mut SuiteRun, out: &Path) -> Result<Written, ReportError> {
    write_outputs_with(run, out, false)
}

/// [`write_outputs`], with a Foxglove-readable MCAP log per case when `mcap`
/// (JSON-schema channels per model: states, inputs, tire forces; and the
/// model-against-model errors). Off by default: a log is ≈ 4 MB per case.
pub fn write_outputs_with(
    run: &mut SuiteRun,
    out: &Path,
    mcap: bool,
) -> Result<Written, ReportError> {
    let started = Instant::now();
    output::prepare_dir(out)?;
    output::prepare_dir(&out.join(FIGURES_DIR))?;
    for r in &run.runs {
        let dir = case_dir(out, &r.job.manoeuvre_name, &r.job.case).join(&r.job.model);
        std::fs::create_dir_all(&dir).map_err(|source| OutputError::Io {
            path: dir.clone(),
            action: "create the output directory",
            source,
        })?;
    }
    let plan = figure_plan(run);
    assign_planned(&mut run.summary, &plan);
    let mut work: Vec<OutputWork> = run.runs.iter().map(OutputWork::Timeseries).collect();
    let mut cases: Vec<(usize, String)> = Vec::new();
    for r in &run.runs {
        let key = (r.job.entry, r.job.case.clone());
        if !cases.contains(&key) {
            cases.push(key);
        }
    }
    if mcap {
        work.extend(cases.into_iter().map(|(e, c)| OutputWork::Mcap(e, c)));
    }
    work.extend(plan.iter().map(OutputWork::Figure));
    let shared: &SuiteRun = run;
    let results = parallel_map(&work, |_, w| -> Result<Vec<PathBuf>, ReportError> {
        match w {
            OutputWork::Timeseries(r) => {
                let dir = case_dir(out, &r.job.manoeuvre_name, &r.job.case).join(&r.job.model);
                let bal: Vec<Option<symbolic::balance::Balance>> =
                    r.balances.iter().map(|b| b.map(|d| d.balance)).collect();
                let with = bal.iter().any(Option::is_some).then_some(bal.as_slice());
                Ok(vec![output::write_run_timeseries(&dir, &r.result, with)?])
            }
            OutputWork::Mcap(entry, case) => {
                let runs: Vec<&JobRun> = shared
                    .runs
                    .iter()
                    .filter(|r| r.job.entry == *entry && &r.job.case == case)
                    .collect();
                let Some(first) = runs.first() else {
                    return Ok(Vec::new());
                };
                let models: Vec<ModelLog> = runs
                    .iter()
                    .map(|r| ModelLog::of_run(&r.job.model, &r.result))
                    .collect();
                let errors: Vec<ErrorLog> = shared
                    .errors
                    .iter()
                    .filter(|e| e.entry == *entry && &e.case == case)
                    .map(|e| ErrorLog {
                        reference: &e.reference,
                        candidate: &e.candidate,
                        points: &e.points,
                    })
                    .collect();
                let path = case_dir(out, &first.job.manoeuvre_name, case).join(MCAP_FILE);
                mcap_log::write_mcap(&path, &models, &errors)?;
                Ok(vec![path])
            }
            OutputWork::Figure(p) => {
                Ok(figures::render_both(&p.figure, &out.join(FIGURES_DIR), &p.stem)?.to_vec())
            }
        }
    });
    let mut files = Vec::new();
    for r in results {
        files.extend(r?);
    }
    let summary = &run.summary;
    for m in &summary.manoeuvres {
        let path = out.join(&m.name).join(REPORT_FILE);
        output::write_atomic(&path, manoeuvre_markdown(summary, m, "../").as_bytes())?;
        files.push(path);
    }
    let report = out.join(REPORT_FILE);
    let markdown = report_markdown(summary);
    output::write_atomic(&report, markdown.as_bytes())?;
    files.push(report);
    let page = out.join(HTML_FILE);
    output::write_atomic(
        &page,
        html::report_html(summary, &markdown, out)?.as_bytes(),
    )?;
    files.push(page);
    let summary_path = out.join(SUMMARY_FILE);
    output::write_json(&summary_path, summary)?;
    files.push(summary_path);
    run.timings.outputs_wall_s = started.elapsed().as_secs_f64();
    let timings_path = out.join(TIMINGS_FILE);
    output::write_json(&timings_path, &run.timings)?;
    files.push(timings_path);
    let mut rel: Vec<String> = files
        .iter()
        .map(|p| p.strip_prefix(out).unwrap_or(p).display().to_string())
        .collect();
    rel.sort();
    Ok(Written { files: rel })
}

/// Load, run and write the suite of `config` into `out`: what `awd
/// reproduce` and `awd compare` do. `progress(job, t_s)` as in [`Suite::run`].
pub fn reproduce(
    config: SuiteConfig,
    out: &Path,
    progress: &(dyn Fn(usize, f64) + Sync),
) -> Result<(SuiteRun, Written), ReportError> {
    let suite = Suite::load(config)?;
    // Written into a locked staging directory, swapped into place at the end.
    let stage = Staging::begin(out)?;
    let mut run = suite.run(progress);
    let written = write_outputs(&mut run, stage.path())?;
    stage.commit()?;
    Ok((run, written))
}
