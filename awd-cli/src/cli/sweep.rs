//! `awd sweep`: run a parameter plan, or one shard of it, into a table; or
//! merge the tables of a plan's shards (`compare::sweep_plan`).

use std::path::PathBuf;

use anyhow::{Result, bail};
use clap::Args;

use compare::report::output;
use compare::report::staging::Staging;
use compare::sweep_plan::{self, Plan, ROWS_FILE, Rows, Shard, TABLE_FILE};

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Plan file (TOML): vehicle, manoeuvre, model and [[axis]] tables.
    #[arg(long, required_unless_present = "merge", conflicts_with = "merge")]
    plan: Option<PathBuf>,
    /// Output directory: DIR/table.csv (one row per run) and DIR/sweep.json.
    #[arg(long)]
    out: PathBuf,
    /// Run only shard i of N (0 <= i < N): the runs numbered i modulo N.
    #[arg(long, requires = "plan")]
    shard: Option<Shard>,
    /// Merge the output directories of a plan's shards into --out instead of running.
    #[arg(long, num_args = 1.., value_delimiter = ',')]
    merge: Vec<PathBuf>,
}

/// Write `rows` into a fresh `out` (staged, with its manifest).
fn write(out: &std::path::Path, rows: &Rows) -> Result<()> {
    let stage = Staging::begin(out)?;
    output::write_atomic(
        &stage.path().join(TABLE_FILE),
        sweep_plan::table_csv(rows).as_bytes(),
    )?;
    output::write_json(&stage.path().join(ROWS_FILE), rows)?;
    stage.commit()?;
    Ok(())
}

/// Run `awd sweep`; `Ok(true)` when every run ended `ok`.
pub fn run(a: &SweepArgs) -> Result<bool> {
    let rows = if a.merge.is_empty() {
        let Some(plan_file) = &a.plan else {
            bail!("--plan or --merge is required");
        };
        let plan = Plan::load(plan_file)?;
        let started = std::time::Instant::now();
        let rows = plan.run(a.shard);
        eprintln!(
            "{} of {} runs in {:.1} s",
            rows.rows.len(),
            rows.runs_total,
            started.elapsed().as_secs_f64()
        );
        rows
    } else {
        let parts = a
            .merge
            .iter()
            .map(|d| {
                let f = d.join(ROWS_FILE);
                sweep_plan::read_rows(&f).map(|r| (f, r))
            })
            .collect::<Result<Vec<_>, _>>()?;
        sweep_plan::merge(&parts)?
    };
    write(&a.out, &rows)?;
    print!("{}", sweep_plan::table_csv(&rows));
    Ok(rows
        .rows
        .iter()
        .all(|r| r.status == compare::run::STATUS_OK))
}
