//! The regression gate: the paper suite on every model against
//! `fixtures/golden/` under the per-metric tolerances of `compare::regress`
//! (what `awd regress` prints for a CI log).

use std::path::Path;

use compare::regress;
use compare::report::{Suite, SuiteConfig};

#[test]
fn the_paper_suite_matches_the_golden_results() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let suite = Suite::load(SuiteConfig::paper(root)).expect("the suite's files are valid");
    let run = suite.run(&|_, _| {});
    let report = regress::check(&run.summary, &root.join(regress::GOLDEN_DIR))
        .expect("golden files readable");
    println!("{}", report.markdown());
    assert!(
        report.passed(),
        "regression against fixtures/golden:\n{}",
        report.markdown()
    );
}
