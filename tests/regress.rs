//! The regression gate: the paper suite on every model against
//! `fixtures/golden/` under the per-metric tolerances of `compare::regress`
//! (what `awd regress` prints for a CI log), and every run of every model
//! completes (issue 7: no model is excused; a capsize or a lost tire in any
//! run fails here by name, whatever the golden files say), unless its
//! manoeuvre declares that outcome (`[expected]`: the low-grip scenarios of
//! issue 17, whose uncontrolled runs spin out by design).

use std::path::Path;

use compare::regress;
use compare::suite::{Suite, SuiteConfig};

#[test]
fn the_paper_suite_matches_the_golden_results() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let suite = Suite::load(SuiteConfig::paper(root)).expect("the suite's files are valid");
    let run = suite.run(&|_, _| {});
    let failed: Vec<String> = run
        .summary
        .manoeuvres
        .iter()
        .flat_map(|m| {
            m.cases
                .iter()
                .filter(|c| !c.as_expected())
                .map(move |c| format!("{}/{}/{}: {}", m.name, c.case, c.model, c.status))
        })
        .collect();
    assert!(failed.is_empty(), "runs that did not complete: {failed:?}");
    let report = regress::check(&run.summary, &root.join(regress::GOLDEN_DIR))
        .expect("golden files readable");
    println!("{}", report.markdown());
    assert!(
        report.passed(),
        "regression against fixtures/golden:\n{}",
        report.markdown()
    );
}
