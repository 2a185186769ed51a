//! `awd regress`: the paper suite against the golden files (or `--bless`),
//! with the verdict also as JUnit XML and a GitHub job summary for CI.

use std::path::{Path, PathBuf};
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use anyhow::Result;
use clap::Args;

use compare::regress::{self, ci};
use compare::report::output;
use compare::suite::SuiteConfig;

use super::compare::run_suite;
use super::{DEFAULT_VEHICLE, Outcome, RunFailedError};

#[derive(Debug, Args)]
pub(crate) struct RegressArgs {
    /// Rewrite the golden files from this run instead of checking them.
    #[arg(long)]
    pub(crate) bless: bool,
    /// Also write the verdict as JUnit XML to FILE (one test case per
    /// metric group; a failure names metric, golden, value and tolerance).
    #[arg(long, value_name = "FILE")]
    pub(crate) junit: Option<PathBuf>,
    /// Also write the verdict as GitHub-flavoured Markdown to FILE (for a
    /// job summary, e.g. `--summary "$GITHUB_STEP_SUMMARY"`).
    #[arg(long, value_name = "FILE")]
    pub(crate) summary: Option<PathBuf>,
    /// Directory of the golden files.
    #[arg(long, value_name = "DIR", default_value = regress::GOLDEN_DIR)]
    pub(crate) golden: PathBuf,
    /// Check (or bless) one manoeuvre file on every model instead of the
    /// paper suite (no root locus, no family table).
    #[arg(long, value_name = "FILE")]
    pub(crate) manoeuvre: Option<PathBuf>,
}

/// Seconds per day [s].
const SECONDS_PER_DAY: u64 = 86_400;

/// `YYYY-MM-DDTHH:MM:SS` (UTC) of seconds since the Unix epoch, by the
/// proleptic Gregorian calendar (days to civil date, H. Hinnant's algorithm).
fn utc_timestamp(secs: u64) -> String {
    let days = (secs / SECONDS_PER_DAY) as i64;
    let rem = secs % SECONDS_PER_DAY;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// This machine's name, `localhost` when it cannot be read.
fn hostname() -> String {
    std::env::var("HOSTNAME")
        .ok()
        .or_else(|| std::fs::read_to_string("/etc/hostname").ok())
        .map(|h| h.trim().to_string())
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "localhost".to_string())
}

pub(crate) fn cmd_regress(a: &RegressArgs) -> Result<Outcome> {
    let config = match &a.manoeuvre {
        Some(m) => SuiteConfig::single(Path::new(DEFAULT_VEHICLE), m),
        // The roll sweep has no golden: not run here.
        None => SuiteConfig {
            roll_sweep: false,
            ..SuiteConfig::paper(Path::new("."))
        },
    };
    let started_at = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    let started = Instant::now();
    let run = run_suite(config, None, false)?;
    let dir = a.golden.as_path();
    if a.bless {
        for p in regress::bless(&run.summary, dir)? {
            println!("wrote {}", p.display());
        }
        return Ok(Outcome::Ok);
    }
    let r = regress::check(&run.summary, dir)?;
    print!("{}", r.markdown());
    if let Some(path) = &a.junit {
        let meta = ci::JunitRun {
            timestamp: utc_timestamp(started_at),
            hostname: hostname(),
            time_s: started.elapsed().as_secs_f64(),
        };
        output::write_atomic(path, ci::junit_xml(&r, &meta).as_bytes())?;
    }
    if let Some(path) = &a.summary {
        output::write_atomic(path, ci::summary_markdown(&r).as_bytes())?;
    }
    if !r.passed() {
        return Err(RunFailedError(format!("regression against {}", dir.display())).into());
    }
    Ok(Outcome::Ok)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: known instants (the epoch; 2000-02-29, a leap day of a
    /// century leap year; 2026-12-20T22:57:28, `date -u -d @1797807448`).
    /// Bug caught: an off-by-one month or day in the civil conversion.
    #[test]
    fn timestamps_are_utc_civil_dates() {
        assert_eq!(utc_timestamp(0), "1970-01-01T00:00:00");
        assert_eq!(utc_timestamp(951_782_400), "2000-02-29T00:00:00");
        assert_eq!(utc_timestamp(1_797_807_448), "2026-12-20T22:57:28");
    }
}
