//! The regression verdict in the formats CI systems read: JUnit XML (one
//! test suite per golden file, one test case per metric group, i.e. per
//! `case/model` or `case/candidate_vs_reference`; a failure names each
//! metric with its golden value, current value and tolerance) and a
//! GitHub-flavoured Markdown job summary. Uses only the regression's types.

use std::fmt::Write as _;

use super::{Check, RegressReport, SEP, Verdict};

/// Package name of the JUnit test suites (CI systems group by it).
pub const JUNIT_PACKAGE: &str = "awd.regress";
/// Name of the JUnit test case holding the unmatched golden files.
pub const UNMATCHED_CASE: &str = "golden files";
/// Number of leading name parts that make a metric's group
/// (`case/model`, or `v_<speed>/<mode>` in the root locus).
pub const GROUP_PARTS: usize = 2;
/// Rows of the job summary's failure table; the rest are counted, not
/// listed (a GitHub job summary holds at most 1 MiB).
pub const MAX_SUMMARY_ROWS: usize = 200;

/// What the JUnit format wants beside the checks: when, where and how long.
#[derive(Debug, Clone, PartialEq)]
pub struct JunitRun {
    /// Start of the run, UTC, `YYYY-MM-DDTHH:MM:SS` (no zone, as the schema asks).
    pub timestamp: String,
    /// Host name (`localhost` when unknown).
    pub hostname: String,
    /// Wall-clock time of the suite [s].
    pub time_s: f64,
}

/// The group of a metric or status name: its first [`GROUP_PARTS`] parts.
pub fn group_of(name: &str) -> String {
    name.split(SEP)
        .take(GROUP_PARTS)
        .collect::<Vec<_>>()
        .join(&SEP.to_string())
}

/// Escape text for an XML attribute or element (the five predefined
/// entities; control characters other than tab/newline dropped, as XML 1.0
/// cannot hold them).
fn xml_escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&apos;"),
            '\t' | '\n' => o.push(ch),
            c if c.is_control() => {}
            c => o.push(c),
        }
    }
    o
}

/// One line saying why a check did not pass: the metric, golden value,
/// current value and tolerance.
pub fn failure_line(c: &Check) -> String {
    let golden = c.golden.as_deref().unwrap_or("none");
    let value = c.current.as_deref().unwrap_or("none");
    let what = match c.verdict {
        Verdict::Pass => "pass",
        Verdict::Fail => "fail",
        Verdict::Missing => "missing from the current run",
        Verdict::New => "new: no golden value",
    };
    let mut line = format!("{}: {what}; golden {golden}, value {value}", c.name);
    if let (Some(d), Some(a)) = (c.diff, c.allowed) {
        let _ = write!(line, ", |diff| {d:.3e}, allowed {a:.3e}");
    }
    if let Some(t) = c.tolerance {
        let _ = write!(line, " (abs_tol {:e}, rel_tol {:e})", t.abs, t.rel);
    }
    line
}

/// The golden files in check order, each once.
fn files(r: &RegressReport) -> Vec<&str> {
    let mut out: Vec<&str> = Vec::new();
    for c in &r.checks {
        if !out.contains(&c.file.as_str()) {
            out.push(&c.file);
        }
    }
    out
}

/// The groups of one file's checks in check order, with their checks.
fn groups<'a>(checks: &[&'a Check]) -> Vec<(String, Vec<&'a Check>)> {
    let mut out: Vec<(String, Vec<&'a Check>)> = Vec::new();
    for c in checks {
        let g = group_of(&c.name);
        match out.iter_mut().find(|(name, _)| *name == g) {
            Some((_, v)) => v.push(c),
            None => out.push((g, vec![c])),
        }
    }
    out
}

/// Write one `<testcase>`; `failures` empty for a pass.
fn testcase(o: &mut String, classname: &str, name: &str, failures: &[String]) {
    let _ = write!(
        o,
        "    <testcase name=\"{}\" classname=\"{}\" time=\"0\"",
        xml_escape(name),
        xml_escape(classname)
    );
    if failures.is_empty() {
        let _ = writeln!(o, "/>");
        return;
    }
    let _ = writeln!(o, ">");
    let message = match failures {
        [one] => one.clone(),
        [first, ..] => format!("{first} (and {} more)", failures.len() - 1),
        [] => String::new(),
    };
    let _ = writeln!(
        o,
        "      <failure type=\"regression\" message=\"{}\">{}</failure>",
        xml_escape(&message),
        xml_escape(&failures.join("\n"))
    );
    let _ = writeln!(o, "    </testcase>");
}

/// Write one `<testsuite>` with its counts.
fn testsuite(
    o: &mut String,
    id: usize,
    name: &str,
    run: &JunitRun,
    cases: &[(String, Vec<String>)],
) {
    let failed = cases.iter().filter(|(_, f)| !f.is_empty()).count();
    let _ = writeln!(
        o,
        "  <testsuite name=\"{}\" package=\"{JUNIT_PACKAGE}\" id=\"{id}\" timestamp=\"{}\" \
hostname=\"{}\" tests=\"{}\" failures=\"{failed}\" errors=\"0\" skipped=\"0\" time=\"{:.3}\">",
        xml_escape(name),
        xml_escape(&run.timestamp),
        xml_escape(&run.hostname),
        cases.len(),
        run.time_s.max(0.0)
    );
    let _ = writeln!(o, "    <properties/>");
    let classname = format!("{JUNIT_PACKAGE}.{name}");
    for (case, failures) in cases {
        testcase(o, &classname, case, failures);
    }
    let _ = writeln!(o, "    <system-out/>");
    let _ = writeln!(o, "    <system-err/>");
    let _ = writeln!(o, "  </testsuite>");
}

/// The report as JUnit XML (the Apache Ant structure CI systems read, our schema
/// `fixtures/schemas/junit/junit.xsd`): one test suite per golden file,
/// one test case per metric group, failing when any of its checks does
/// not pass; unmatched golden files are one failing case of their own.
pub fn junit_xml(r: &RegressReport, run: &JunitRun) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(o, "<testsuites>");
    let mut id = 0;
    for f in files(r) {
        let mine: Vec<&Check> = r.checks.iter().filter(|c| c.file == f).collect();
        let cases: Vec<(String, Vec<String>)> = groups(&mine)
            .into_iter()
            .map(|(g, checks)| {
                let failures = checks
                    .iter()
                    .filter(|c| c.verdict != Verdict::Pass)
                    .map(|c| failure_line(c))
                    .collect();
                (g, failures)
            })
            .collect();
        testsuite(&mut o, id, f, run, &cases);
        id += 1;
    }
    if !r.unmatched_files.is_empty() {
        let cases = vec![(UNMATCHED_CASE.to_string(), r.unmatched_files.clone())];
        testsuite(&mut o, id, UNMATCHED_CASE, run, &cases);
    }
    let _ = writeln!(o, "</testsuites>");
    o
}

/// Escape a table cell of GitHub-flavoured Markdown.
fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// The report as a GitHub-flavoured Markdown job summary: the verdict
/// first, then one row per golden file (groups and checks passing), then
/// the failing checks (at most [`MAX_SUMMARY_ROWS`]) with golden value,
/// current value and tolerance, then the unmatched files.
pub fn summary_markdown(r: &RegressReport) -> String {
    let mut o = String::new();
    let failures = r.failures();
    let _ = writeln!(o, "## Regression against the golden results\n");
    let _ = writeln!(
        o,
        "**{}**: {} checks, {} not passing, {} unmatched golden files.\n",
        if r.passed() { "PASS" } else { "REGRESSION" },
        r.checks.len(),
        failures.len(),
        r.unmatched_files.len()
    );
    let _ = writeln!(
        o,
        "| golden file | metric groups | failing groups | checks | failing checks |"
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|");
    for f in files(r) {
        let mine: Vec<&Check> = r.checks.iter().filter(|c| c.file == f).collect();
        let gs = groups(&mine);
        let failing_groups = gs
            .iter()
            .filter(|(_, cs)| cs.iter().any(|c| c.verdict != Verdict::Pass))
            .count();
        let failing = mine.iter().filter(|c| c.verdict != Verdict::Pass).count();
        let _ = writeln!(
            o,
            "| {} | {} | {failing_groups} | {} | {failing} |",
            cell(f),
            gs.len(),
            mine.len()
        );
    }
    if !failures.is_empty() {
        let _ = writeln!(
            o,
            "\n| golden file | metric | golden | value | \\|diff\\| | allowed | abs_tol | rel_tol | verdict |"
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---|");
        let dash = || "—".to_string();
        for c in failures.iter().take(MAX_SUMMARY_ROWS) {
            let _ = writeln!(
                o,
                "| {} | `{}` | {} | {} | {} | {} | {} | {} | {:?} |",
                cell(&c.file),
                cell(&c.name),
                cell(c.golden.as_deref().unwrap_or("—")),
                cell(c.current.as_deref().unwrap_or("—")),
                c.diff.map_or_else(dash, |d| format!("{d:.3e}")),
                c.allowed.map_or_else(dash, |d| format!("{d:.3e}")),
                c.tolerance.map_or_else(dash, |t| format!("{:e}", t.abs)),
                c.tolerance.map_or_else(dash, |t| format!("{:e}", t.rel)),
                c.verdict
            );
        }
        if failures.len() > MAX_SUMMARY_ROWS {
            let _ = writeln!(
                o,
                "\n{} more failing checks not listed (see the JUnit file or `awd regress`'s log).",
                failures.len() - MAX_SUMMARY_ROWS
            );
        }
    }
    if !r.unmatched_files.is_empty() {
        let _ = writeln!(o);
        for u in &r.unmatched_files {
            let _ = writeln!(o, "- {}", cell(u));
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regress::{GoldenFile, GoldenValue, compare_golden};
    use std::collections::BTreeMap;

    fn golden(name: &str, metrics: &[(&str, f64)]) -> GoldenFile {
        GoldenFile {
            name: name.to_string(),
            rule: String::new(),
            statuses: [("-/symbolic".to_string(), "ok".to_string())].into(),
            metrics: metrics
                .iter()
                .map(|(k, v)| {
                    (
                        k.to_string(),
                        GoldenValue {
                            value: *v,
                            abs_tol: 1e-9,
                            rel_tol: 1e-6,
                        },
                    )
                })
                .collect::<BTreeMap<_, _>>(),
        }
    }

    fn run() -> JunitRun {
        JunitRun {
            timestamp: "2026-01-02T03:04:05".to_string(),
            hostname: "localhost".to_string(),
            time_s: 1.5,
        }
    }

    /// Reference: the JUnit format (one case per metric group, a failure per
    /// failing group). Bug caught: a case per metric (thousands of cases), a
    /// failure that does not name the metric, golden, value and tolerance,
    /// or a passing group reported failing.
    #[test]
    fn one_case_per_group_and_the_failure_names_metric_golden_value_tolerance() {
        let g = golden(
            "m",
            &[
                ("-/symbolic/max_roll_rad", 0.5),
                ("-/symbolic/final_speed_mps", 10.0),
                ("-/multibody/max_roll_rad", 0.4),
            ],
        );
        let mut c = g.clone();
        c.metrics.get_mut("-/symbolic/max_roll_rad").unwrap().value = 0.6;
        c.metrics.insert(
            "-/multibody/max_roll_rad".to_string(),
            g.metrics["-/multibody/max_roll_rad"],
        );
        let r = compare_golden(&[g], &[c]);
        let x = junit_xml(&r, &run());
        assert_eq!(x.matches("<testcase ").count(), 2, "{x}");
        assert_eq!(x.matches("<failure ").count(), 1, "{x}");
        assert!(x.contains("tests=\"2\" failures=\"1\""), "{x}");
        let fail = x.split("<failure ").nth(1).unwrap();
        for part in [
            "-/symbolic/max_roll_rad",
            "golden 0.5",
            "value 0.6",
            "abs_tol 1e-9",
            "rel_tol 1e-6",
        ] {
            assert!(fail.contains(part), "{part} missing: {fail}");
        }
        let s = summary_markdown(&r);
        assert!(s.contains("**REGRESSION**"), "{s}");
        assert!(s.contains("| m | 2 | 1 | 4 | 1 |"), "{s}");
    }

    /// Reference: XML 1.0's predefined entities. Bug caught: a status text
    /// with `<`, `&` or a quote (a failure message) breaking the document.
    #[test]
    fn text_is_escaped() {
        assert_eq!(
            xml_escape("a<b & \"c\" 'd' >\u{1}"),
            "a&lt;b &amp; &quot;c&quot; &apos;d&apos; &gt;"
        );
    }

    /// Reference: the group rule (first two name parts). Bug caught: the
    /// comparison pairs or the root-locus modes split per metric.
    #[test]
    fn groups_are_case_and_model() {
        assert_eq!(
            group_of("-/symbolic_vs_multibody/roll_rad/rms_roll_rad"),
            "-/symbolic_vs_multibody"
        );
        assert_eq!(group_of("v_2.0/weave/0/re"), "v_2.0/weave");
        assert_eq!(group_of("d2/multibody/status"), "d2/multibody");
    }
}
