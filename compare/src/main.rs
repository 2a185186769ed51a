//! `awd`: the workbench's command line. Subcommands `trim`, `linearize`,
//! `simulate` and `reproduce`; their JSON output is the contract other
//! tools rely on. Paths are relative to the current directory (run from the
//! repository root). Errors go to stderr with a non-zero exit code.

use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context as _, Result, bail};
use clap::{Args, Parser, Subcommand, ValueEnum};
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use symbolic::sim::SimConfig;
use symbolic::trim::TrimTarget;
use symbolic::{Model, Options, linearize, trim};
use vehicle::Vehicle;

use compare::modal_report::{ModalReport, SpeedModes};
use compare::multibody_plant::MultibodyPlant;
use compare::output::{self, SUMMARY_FILE};
use compare::plant::symbolic_plant;
use compare::run::{self, RunSummary};
use compare::steady_turn::{self, REPORT_FILE, RUN_DIR};
use compare::trim_report::TrimReport;
use compare::{Manoeuvre, RunResult};
use compare::{regress, report};

/// The vehicle used when `--vehicle` is not given, relative to the repository root.
const DEFAULT_VEHICLE: &str = "fixtures/vehicles/paper_awd.toml";
/// The output directory of `reproduce` when `--out` is not given.
const DEFAULT_OUT: &str = "out";

/// Subdirectory of `reproduce`'s output holding the steady-turn verification.
const VERIFICATION_DIR: &str = "verification";

#[derive(Debug, Parser)]
#[command(
    name = "awd",
    version,
    about = "AWD motorcycle workbench: trim, modes, runs, the paper's verification"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Solve a steady turn and print its roll, steer, torques, power and balances.
    Trim(TrimArgs),
    /// Eigenvalues about straight running at several speeds.
    Linearize(LinearizeArgs),
    /// Run a manoeuvre and write DIR/timeseries.csv and DIR/summary.json.
    Simulate(SimulateArgs),
    /// The paper's Sec. VII steady-turn verification: trim, 30 s closed-loop run, balances.
    Reproduce(ReproduceArgs),
    /// Run one manoeuvre (or sweep) on every model and report the comparison.
    Compare(CompareArgs),
    /// Run the paper suite and compare every metric with fixtures/golden/.
    Regress(RegressArgs),
}

#[derive(Debug, Args)]
struct TrimArgs {
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Horizontal speed [m/s].
    #[arg(long)]
    speed: f64,
    /// Yaw rate, positive turning right [rad/s].
    #[arg(long, allow_negative_numbers = true)]
    yaw_rate: f64,
    /// Front share ξ of the drive torque [-]; default the vehicle's.
    #[arg(long)]
    split: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Debug, Args)]
struct LinearizeArgs {
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Speeds of straight running, comma separated [m/s].
    #[arg(long, value_delimiter = ',', required = true, num_args = 1..)]
    speeds: Vec<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// Which model runs the manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum ModelKind {
    /// The paper's 7-DOF Lagrangian model.
    Symbolic,
    /// The rapier3d-f64 multibody reference machine.
    Multibody,
}

impl ModelKind {
    fn name(self) -> &'static str {
        match self {
            ModelKind::Symbolic => "symbolic",
            ModelKind::Multibody => "multibody",
        }
    }
}

#[derive(Debug, Args)]
struct SimulateArgs {
    /// Model to run.
    #[arg(long, value_enum, default_value_t = ModelKind::Symbolic)]
    model: ModelKind,
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Manoeuvre file (TOML).
    #[arg(long)]
    manoeuvre: PathBuf,
    /// Output directory, created if missing.
    #[arg(long)]
    out: PathBuf,
    /// Print the summary as one compact JSON line and show no progress bar.
    #[arg(long)]
    json: bool,
    /// Multibody only: the equivalence configuration (suspension locked,
    /// stiff thin tires, no relaxation, the paper's tire law at static loads).
    #[arg(long)]
    equivalent: bool,
}

#[derive(Debug, Args)]
struct CompareArgs {
    /// Manoeuvre file (TOML; a plain manoeuvre or a split sweep).
    #[arg(long)]
    manoeuvre: PathBuf,
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Output directory, created if missing.
    #[arg(long)]
    out: PathBuf,
    /// Also write a Foxglove-readable MCAP log per case (run.mcap).
    #[arg(long)]
    mcap: bool,
}

#[derive(Debug, Args)]
struct RegressArgs {
    /// Rewrite the golden files from this run instead of checking them.
    #[arg(long)]
    bless: bool,
}

#[derive(Debug, Args)]
struct ReproduceArgs {
    /// Output directory, created if missing.
    #[arg(long, default_value = DEFAULT_OUT)]
    out: PathBuf,
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Also write a Foxglove-readable MCAP log per case (run.mcap).
    #[arg(long)]
    mcap: bool,
}

/// What `awd simulate` prints and writes to DIR/summary.json.
#[derive(Debug, Serialize)]
struct SimulateSummary {
    /// Model name.
    model: &'static str,
    /// Vehicle file as given.
    vehicle_file: String,
    /// Manoeuvre file as given.
    manoeuvre_file: String,
    /// Manoeuvre name.
    manoeuvre: String,
    /// Time-series file written.
    timeseries_file: String,
    #[serde(flatten)]
    run: RunSummary,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Trim(a) => cmd_trim(&a),
        Command::Linearize(a) => cmd_linearize(&a),
        Command::Simulate(a) => cmd_simulate(&a),
        Command::Reproduce(a) => cmd_reproduce(&a),
        Command::Compare(a) => cmd_compare(&a),
        Command::Regress(a) => cmd_regress(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", describe(&e));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes on one line, skipping a cause whose text an
/// outer message already quotes.
fn describe(err: &anyhow::Error) -> String {
    let mut msg = String::new();
    for cause in err.chain() {
        let s = cause.to_string();
        if msg.contains(&s) {
            continue;
        }
        if !msg.is_empty() {
            msg.push_str(": ");
        }
        msg.push_str(&s);
    }
    msg
}

/// Refuse a command-line number that breaks `rule`.
fn check_arg(name: &str, value: f64, ok: bool, rule: &str) -> Result<()> {
    if ok {
        Ok(())
    } else {
        bail!("argument `{name}` = {value}: {rule}")
    }
}

fn load_vehicle(path: &Path) -> Result<Vehicle> {
    Ok(Vehicle::from_file(path)?)
}

fn print_json<T: Serialize>(value: &T, compact: bool) -> Result<()> {
    let text = if compact {
        serde_json::to_string(value)?
    } else {
        serde_json::to_string_pretty(value)?
    };
    println!("{text}");
    Ok(())
}

fn cmd_trim(a: &TrimArgs) -> Result<()> {
    check_arg(
        "--speed",
        a.speed,
        a.speed.is_finite() && a.speed > 0.0,
        "must be a positive number",
    )?;
    check_arg(
        "--yaw-rate",
        a.yaw_rate,
        a.yaw_rate.is_finite(),
        "must be a finite number",
    )?;
    if let Some(xi) = a.split {
        check_arg(
            "--split",
            xi,
            (0.0..=1.0).contains(&xi),
            "must lie in [0, 1]",
        )?;
    }
    let vehicle = load_vehicle(&a.vehicle)?;
    let target = TrimTarget {
        speed: a.speed,
        yaw_rate: a.yaw_rate,
        front_split: a.split.unwrap_or(vehicle.drive.front_split),
    };
    let model = Model::new(&vehicle, Options::default());
    let t = trim::solve(&model, &target)
        .with_context(|| format!("trim at {} m/s, {} rad/s", a.speed, a.yaw_rate))?;
    let report = TrimReport::from(&t);
    if a.json {
        print_json(&report, true)
    } else {
        print!("{}", report.table());
        Ok(())
    }
}

fn cmd_linearize(a: &LinearizeArgs) -> Result<()> {
    for &v in &a.speeds {
        check_arg(
            "--speeds",
            v,
            v.is_finite() && v > 0.0,
            "every speed must be a positive number",
        )?;
    }
    let vehicle = load_vehicle(&a.vehicle)?;
    let model = Model::new(&vehicle, Options::default());
    let mut speeds = Vec::with_capacity(a.speeds.len());
    for &v in &a.speeds {
        let l = linearize::straight(&model, v)
            .with_context(|| format!("straight-running trim at {v} m/s"))?;
        // The requested speed, exactly (the trim reproduces it to round-off).
        speeds.push(SpeedModes {
            speed_mps: v,
            ..SpeedModes::from(&l)
        });
    }
    let report = ModalReport { speeds };
    if a.json {
        print_json(&report, true)
    } else {
        print!("{}", report.table());
        Ok(())
    }
}

/// A progress bar over a run's samples on stderr; hidden when asked or
/// when stderr is not a terminal.
fn progress_bar(manoeuvre: &Manoeuvre, hidden: bool) -> ProgressBar {
    if hidden || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let samples = manoeuvre.control_steps() / manoeuvre.output_every() + 1;
    let bar = ProgressBar::with_draw_target(Some(samples), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template(
        "{msg} [{bar:40}] {percent:>3}% simulated, {elapsed} elapsed, eta {eta}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(manoeuvre.name.clone());
    bar
}

/// Run a manoeuvre on the symbolic model with a progress bar.
fn run_symbolic(model: &Model, manoeuvre: &Manoeuvre, hide_progress: bool) -> RunResult {
    let bar = progress_bar(manoeuvre, hide_progress);
    let mut plant = symbolic_plant(model, &manoeuvre.initial, SimConfig::default());
    let result = run::run_with_progress(
        &mut plant,
        manoeuvre,
        model.vehicle().drive.front_split,
        |_| bar.inc(1),
    );
    bar.finish_and_clear();
    result
}

fn run_multibody(
    vehicle: &Vehicle,
    manoeuvre: &Manoeuvre,
    equivalent: bool,
    hide_progress: bool,
) -> Result<RunResult> {
    let config = if equivalent {
        multibody::Config::equivalent()
    } else {
        multibody::Config::default()
    };
    let mut plant = MultibodyPlant::new(vehicle, &config, &manoeuvre.initial)?;
    let bar = progress_bar(manoeuvre, hide_progress);
    let result = run::run_with_progress(&mut plant, manoeuvre, vehicle.drive.front_split, |_| {
        bar.inc(1)
    });
    bar.finish_and_clear();
    Ok(result)
}

fn cmd_simulate(a: &SimulateArgs) -> Result<()> {
    let vehicle = load_vehicle(&a.vehicle)?;
    let manoeuvre = Manoeuvre::from_file(&a.manoeuvre)?;
    if a.equivalent && a.model != ModelKind::Multibody {
        bail!("--equivalent applies to --model multibody only");
    }
    output::prepare_dir(&a.out)?;
    let result = match a.model {
        ModelKind::Symbolic => run_symbolic(
            &Model::new(&vehicle, Options::default()),
            &manoeuvre,
            a.json,
        ),
        ModelKind::Multibody => run_multibody(&vehicle, &manoeuvre, a.equivalent, a.json)?,
    };
    for w in &result.warnings {
        eprintln!("warning: {w}");
    }
    let csv = output::write_run_timeseries(&a.out, &result, None)?;
    let summary = SimulateSummary {
        model: a.model.name(),
        vehicle_file: a.vehicle.display().to_string(),
        manoeuvre_file: a.manoeuvre.display().to_string(),
        manoeuvre: manoeuvre.name.clone(),
        timeseries_file: csv.display().to_string(),
        run: result.summary(),
    };
    output::write_json(&a.out.join(SUMMARY_FILE), &summary)?;
    print_json(&summary, a.json)
}

/// Run a suite with one progress bar per job (hidden off a terminal),
/// write its outputs if asked, and print its summary table.
fn run_suite(cfg: report::SuiteConfig, out: Option<&Path>, mcap: bool) -> Result<report::SuiteRun> {
    let suite = report::Suite::load(cfg)?;
    if let Some(o) = out {
        output::prepare_dir(o)?;
    }
    let jobs = suite.jobs();
    let mp = MultiProgress::new();
    if !std::io::stderr().is_terminal() {
        mp.set_draw_target(ProgressDrawTarget::hidden());
    }
    let style = ProgressStyle::with_template("{msg:32} [{bar:30}] {percent:>3}%")
        .unwrap_or_else(|_| ProgressStyle::default_bar());
    let bars: Vec<ProgressBar> = jobs
        .iter()
        .map(|j| {
            let b = mp.add(ProgressBar::new(j.expected_samples()));
            b.set_style(style.clone());
            b.set_message(j.label());
            b
        })
        .collect();
    let started = std::time::Instant::now();
    let mut run = suite.run(&|i, _t_s| bars[i].inc(1));
    bars.iter().for_each(ProgressBar::finish_and_clear);
    if let Some(o) = out {
        report::write_outputs_with(&mut run, o, mcap)?;
    }
    print!("{}", report::summary_table(&run.summary));
    eprintln!("suite finished in {:.1} s", started.elapsed().as_secs_f64());
    Ok(run)
}

fn cmd_compare(a: &CompareArgs) -> Result<()> {
    run_suite(
        report::SuiteConfig::single(&a.vehicle, &a.manoeuvre),
        Some(&a.out),
        a.mcap,
    )?;
    println!("wrote {}", a.out.display());
    Ok(())
}

fn cmd_regress(a: &RegressArgs) -> Result<()> {
    let run = run_suite(report::SuiteConfig::paper(Path::new(".")), None, false)?;
    let dir = Path::new(regress::GOLDEN_DIR);
    if a.bless {
        for p in regress::bless(&run.summary, dir)? {
            println!("wrote {}", p.display());
        }
        return Ok(());
    }
    let r = regress::check(&run.summary, dir)?;
    print!("{}", r.markdown());
    if !r.passed() {
        bail!("regression against {}", dir.display());
    }
    Ok(())
}

/// The main job: every manoeuvre of the paper suite on every model, the
/// figures, report.md and summary.json in DIR; the Sec. VII steady-turn
/// verification (trim + closed-loop balances against the paper) in
/// DIR/verification.
fn cmd_reproduce(a: &ReproduceArgs) -> Result<()> {
    let vehicle = load_vehicle(&a.vehicle)?;
    let manoeuvre_file = Path::new(steady_turn::MANOEUVRE_FILE);
    let manoeuvre = Manoeuvre::from_file(manoeuvre_file)?;
    let mut cfg = report::SuiteConfig::paper(Path::new("."));
    cfg.vehicle_file = a.vehicle.clone();
    let suite = run_suite(cfg, Some(&a.out), a.mcap)?;
    let verification = a.out.join(VERIFICATION_DIR);
    let run_dir = verification.join(RUN_DIR);
    output::prepare_dir(&verification)?;
    output::prepare_dir(&run_dir)?;
    let model = Model::new(&vehicle, Options::default());
    let bar = progress_bar(&manoeuvre, false);
    let v = steady_turn::verify(&model, &manoeuvre, SimConfig::default(), |_| bar.inc(1))
        .context("steady-turn verification")?;
    bar.finish_and_clear();
    output::write_timeseries(&run_dir, &v.run.samples, Some(&v.balances))?;
    let summary = v.summary(
        &a.vehicle.display().to_string(),
        &manoeuvre_file.display().to_string(),
        &manoeuvre,
    );
    output::write_json(&verification.join(SUMMARY_FILE), &summary)?;
    output::write_atomic(
        &verification.join(REPORT_FILE),
        steady_turn::report_markdown(&summary).as_bytes(),
    )?;
    print!("{}", steady_turn::summary_table(&summary));
    println!("wrote {}", a.out.display());
    if let Some(f) = &v.run.failure {
        bail!("the steady-turn run did not complete: {f}");
    }
    let failed: Vec<String> = suite
        .summary
        .manoeuvres
        .iter()
        .flat_map(|m| {
            m.cases
                .iter()
                .filter(|c| c.status != run::STATUS_OK)
                .map(move |c| {
                    format!(
                        "{} {} ({} at {} s)",
                        m.name,
                        c.model,
                        c.status,
                        c.failure_time_s
                            .map_or_else(|| "?".to_string(), vehicle::fmt_value)
                    )
                })
        })
        .collect();
    for w in report::suite_warnings(&suite.summary) {
        eprintln!("warning: {w}");
    }
    if !failed.is_empty() {
        eprintln!(
            "runs that did not complete (see the report): {}",
            failed.join(", ")
        );
    }
    Ok(())
}
