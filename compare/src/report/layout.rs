//! The names of what a suite's report writes in its output directory.

/// File name of the Markdown report.
pub const REPORT_FILE: &str = "report.md";
/// File name of the report as one self-contained page (`report::html`).
pub const HTML_FILE: &str = "report.html";
/// File name of the summary with every number.
pub const SUMMARY_FILE: &str = "summary.json";
/// File name of the wall-clock timings (not deterministic).
pub const TIMINGS_FILE: &str = "timings.json";
/// File name of a case's MCAP log.
pub const MCAP_FILE: &str = "run.mcap";
/// Sub-directory of the figures.
pub const FIGURES_DIR: &str = "figures";
