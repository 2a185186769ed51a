//! The comparison suite: which manoeuvres on which models ([`table`], data),
//! how a suite is configured and loaded ([`config`]), run in parallel
//! ([`runner`]) and reduced to numbers ([`summarize`] into [`summary`]).
//! May use `scenario`, `plant`, `run`, `analysis`, `parallel`; never `report`.

pub mod config;
pub mod error;
pub mod runner;
pub mod summarize;
pub mod summary;
pub mod table;

pub use config::{
    Entry, Job, SuiteConfig, root_locus_speeds, symbolic_options_of, workbench_symbolic_options,
};
pub use error::SuiteError;
pub use runner::{Suite, run_model};
pub use summary::*;
pub use table::*;
