//! Everything written: figures (SVG, PNG), the Markdown reports and `report.html`,
//! `summary.json`, `timings.json`, per-run CSV, per-case MCAP, written
//! atomically through a staging directory. May use `suite` (what it reports
//! on), `analysis`, `run`, `observation`, `signals`, `parallel`, `text_table`; nothing uses it but `regress` and the CLI.

pub mod family_report;
pub mod figures;
pub mod html;
pub mod layout;
pub mod low_grip;
pub mod markdown;
pub mod mcap_log;
pub mod mcap_scene;
pub mod output;
pub mod plan;
pub mod staging;
pub mod timeseries;
pub mod width_report;
pub mod write;

pub use figures::FigureError;
pub use layout::{FIGURES_DIR, HTML_FILE, MCAP_FILE, REPORT_FILE, SUMMARY_FILE, TIMINGS_FILE};
pub use markdown::{manoeuvre_markdown, report_markdown, suite_warnings, summary_table};
pub use mcap_log::McapLogError;
pub use output::OutputError;
pub use plan::assign_figures;
pub use write::{ReportError, Written, reproduce, write_outputs, write_outputs_with};
