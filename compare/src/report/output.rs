//! Run outputs: the time-series CSV and JSON summaries, all written
//! atomically (temporary file in the same directory, then rename, by
//! `tempfile`), with a writability check before any work starts.
//!
//! Numbers are printed with Rust's shortest round-trip formatting, so the
//! same run gives byte-identical files.

use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use crate::report::timeseries;
use crate::signals::SignalInfo;
use serde::Serialize;
use symbolic::balance::Balance;

use crate::run::Sample;

/// File name of the time series inside a run directory.
pub const TIMESERIES_FILE: &str = "timeseries.csv";
/// File name of the run summary inside a run directory.
pub const SUMMARY_FILE: &str = "summary.json";
/// Name prefix of the probe file used to check that a directory is writable.
const PROBE_PREFIX: &str = ".awd-write-probe";

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file-system operation failed.
    #[error("{path}: cannot {action}: {source}")]
    Io {
        /// The file or directory concerned.
        path: PathBuf,
        /// What was being done, e.g. "create the output directory".
        action: &'static str,
        /// The operating-system error.
        #[source]
        source: std::io::Error,
    },
    /// A value could not be turned into JSON.
    #[error("{path}: cannot serialize to JSON: {source}")]
    Json {
        /// The file it was meant for.
        path: PathBuf,
        /// The serializer's error.
        #[source]
        source: serde_json::Error,
    },
    /// The path has no file name to write to.
    #[error("{path}: not a file path")]
    NotAFile {
        /// The path given.
        path: PathBuf,
    },
    /// The output path exists and is not a directory.
    #[error("{path}: the output path exists and is not a directory")]
    NotADirectory {
        /// The path given.
        path: PathBuf,
    },
    /// Another run holds the output directory's lock.
    #[error(
        "{path}: another awd run is writing into this output directory (lock {lock} held); wait for it to finish or choose another --out"
    )]
    Busy {
        /// The output directory.
        path: PathBuf,
        /// Its lock file.
        lock: PathBuf,
    },
    /// The output directory holds files but no awd manifest: never replaced.
    #[error(
        "{path}: the output directory holds files not written by awd (no manifest.json); choose an empty or new directory"
    )]
    Foreign {
        /// The output directory.
        path: PathBuf,
    },
}

/// Balance column names, appended when balances are given.
pub const BALANCE_COLUMNS: [&str; 3] = [
    timeseries::BALANCE_SIGNALS[0].name,
    timeseries::BALANCE_SIGNALS[1].name,
    timeseries::BALANCE_SIGNALS[2].name,
];

/// The header of the time series, in column order ([`timeseries::header`]
/// without a plant's own signals).
pub fn timeseries_header(with_balances: bool) -> Vec<String> {
    timeseries::header(with_balances, &[])
        .iter()
        .map(|c| c.name.to_string())
        .collect()
}

/// The time series as CSV text with a header row. With `balances` (one per
/// sample), the balance columns are appended; a `None` balance is an empty cell.
pub fn timeseries_csv(samples: &[Sample], balances: Option<&[Option<Balance>]>) -> String {
    timeseries_csv_with_extras(samples, balances, &[], &[])
}

/// Mode a new output file is created with, before the umask, as
/// `File::create` does: `tempfile`'s own default (0o600) would leave every
/// output readable by its owner only [-].
#[cfg(unix)]
const OUTPUT_FILE_MODE: u32 = 0o666;

/// A `tempfile` builder for files named `prefix*` with the mode of
/// [`OUTPUT_FILE_MODE`].
fn temp_builder(prefix: &str) -> tempfile::Builder<'_, 'static> {
    let mut b = tempfile::Builder::new();
    b.prefix(prefix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt as _;
        b.permissions(fs::Permissions::from_mode(OUTPUT_FILE_MODE));
    }
    b
}

/// Create `dir` if missing and check that files can be written in it, by
/// creating and removing a probe file (`tempfile`). Call before any
/// simulation work.
pub fn prepare_dir(dir: &Path) -> Result<(), OutputError> {
    let io = |action, source| OutputError::Io {
        path: dir.to_path_buf(),
        action,
        source,
    };
    fs::create_dir_all(dir).map_err(|e| io("create the output directory", e))?;
    let mut probe = temp_builder(&format!("{PROBE_PREFIX}-"))
        .tempfile_in(dir)
        .map_err(|e| io("write in the output directory", e))?;
    let written = probe
        .write_all(b"probe")
        .and_then(|()| probe.as_file().sync_all());
    let removed = probe.close();
    written.map_err(|e| io("write in the output directory", e))?;
    removed.map_err(|e| io("remove a probe file in the output directory", e))
}

/// Write `bytes` to `path` atomically: a temporary file in the same
/// directory (`tempfile`, named `.NAME.tmp-*`), flushed, then renamed over
/// `path`. On failure the temporary file is removed and `path` is untouched.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), OutputError> {
    let name = path.file_name().ok_or_else(|| OutputError::NotAFile {
        path: path.to_path_buf(),
    })?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let io = |action, source| OutputError::Io {
        path: path.to_path_buf(),
        action,
        source,
    };
    let mut tmp = temp_builder(&format!(".{}.tmp-", name.to_string_lossy()))
        .tempfile_in(dir)
        .map_err(|e| io("create a temporary file", e))?;
    tmp.write_all(bytes)
        .and_then(|()| tmp.as_file().sync_all())
        .map_err(|e| io("write", e))?;
    // Dropped on any error above or here, the temporary file is removed.
    tmp.persist(path)
        .map_err(|e| io("rename the temporary file onto", e.error))?;
    Ok(())
}

/// Write `value` as pretty JSON (with a final newline) to `path`, atomically.
pub fn write_json<T: Serialize + ?Sized>(path: &Path, value: &T) -> Result<(), OutputError> {
    let mut text = serde_json::to_string_pretty(value).map_err(|source| OutputError::Json {
        path: path.to_path_buf(),
        source,
    })?;
    text.push('\n');
    write_atomic(path, text.as_bytes())
}

/// Write `DIR/timeseries.csv` atomically; returns its path.
pub fn write_timeseries(
    dir: &Path,
    samples: &[Sample],
    balances: Option<&[Option<Balance>]>,
) -> Result<PathBuf, OutputError> {
    let path = dir.join(TIMESERIES_FILE);
    write_atomic(&path, timeseries_csv(samples, balances).as_bytes())?;
    Ok(path)
}

/// [`timeseries_csv`] with a plant's own signals appended as columns
/// (`extra` their infos, `rows` one per sample; missing cells stay empty).
pub fn timeseries_csv_with_extras(
    samples: &[Sample],
    balances: Option<&[Option<Balance>]>,
    extra: &[SignalInfo],
    rows: &[Vec<f64>],
) -> String {
    timeseries::csv(&timeseries::columns(samples, balances, extra, rows))
}

/// Write a run's `timeseries.csv` into `dir` atomically, with its plant's own
/// signals appended; returns the path.
pub fn write_run_timeseries(
    dir: &Path,
    run: &crate::run::RunResult,
    balances: Option<&[Option<Balance>]>,
) -> Result<PathBuf, OutputError> {
    let path = dir.join(TIMESERIES_FILE);
    let text = timeseries_csv_with_extras(&run.samples, balances, &run.extra_columns, &run.extras);
    write_atomic(&path, text.as_bytes())?;
    Ok(path)
}
