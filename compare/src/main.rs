//! `awd`: the workbench's command line. Subcommands `trim`, `linearize`,
//! `simulate` and `reproduce`; their JSON output is the contract other
//! tools rely on. Paths are relative to the current directory (run from the
//! repository root). Errors go to stderr; the exit codes are documented in
//! [`EXIT_CODES_HELP`] (0 ok, 1 bad input, 2 usage, 3 a run failed).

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
use compare::staging::{self, Staging};
use compare::steady_turn::{self, REPORT_FILE, RUN_DIR};
use compare::trim_report::TrimReport;
use compare::{Manoeuvre, RunResult};
use compare::{regress, report};

mod sweep_cmd;

/// The vehicle used when `--vehicle` is not given, relative to the repository root.
const DEFAULT_VEHICLE: &str = "fixtures/vehicles/paper_awd.toml";
/// The output directory of `reproduce` when `--out` is not given.
const DEFAULT_OUT: &str = "out";

/// Subdirectory of `reproduce`'s output holding the steady-turn verification.
const VERIFICATION_DIR: &str = "verification";

/// Exit code: every run ended with status `ok`.
const EXIT_OK: u8 = 0;
/// Exit code: bad input (a file, a value, an output directory) or an I/O error.
const EXIT_BAD_INPUT: u8 = 1;
/// Exit code: a run ended in a failure status (capsized, diverged,
/// step_failure, tire_lost, chatter, …) or a trim or linearization failed;
/// the outputs are still written.
const EXIT_RUN_FAILED: u8 = 3;

/// Exit code after SIGINT or SIGTERM (the shell's 128 + SIGINT).
const EXIT_INTERRUPTED: i32 = 130;

/// The exit codes, as printed by `awd --help` (2 is clap's usage error).
const EXIT_CODES_HELP: &str = "Exit codes:
  0  every run ended with status ok
  1  bad input: a vehicle or manoeuvre file, a value, an output directory
  2  usage: unknown subcommand or flag, a value that does not parse
  3  a run ended in a failure status (capsized, diverged, step_failure,
     tire_lost, chatter, ...), a trim or a linearization failed, or the
     regression check failed; the outputs are still written
  130 interrupted (SIGINT/SIGTERM); the partial output is removed

Outputs: every command writes into a fresh staging directory beside --out,
locked against a second run, and renames it into place at the end with
manifest.json (every file, its size and SHA-256) written last.";

/// How a command that ran to its end went.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Outcome {
    /// Every run ok.
    Ok,
    /// A run ended in a failure status (outputs written).
    RunFailed,
}

/// The outcome of a set of run statuses: `RunFailed` if any is not `ok`.
fn outcome_of<'a>(statuses: impl IntoIterator<Item = &'a str>) -> Outcome {
    if statuses.into_iter().all(|s| s == run::STATUS_OK) {
        Outcome::Ok
    } else {
        Outcome::RunFailed
    }
}

#[derive(Debug, Parser)]
#[command(
    name = "awd",
    version,
    about = "AWD motorcycle workbench: trim, modes, runs, the paper's verification",
    after_help = EXIT_CODES_HELP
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
    /// Run a parameter plan (or shard i/N of it) into one table; or merge the shards' tables.
    Sweep(sweep_cmd::SweepArgs),
}

#[derive(Debug, Args)]
struct TrimArgs {
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Horizontal speed [m/s].
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// Yaw rate, positive turning right [rad/s].
    #[arg(long, allow_hyphen_values = true)]
    yaw_rate: f64,
    /// Front share ξ of the drive torque [-]; default the vehicle's.
    #[arg(long, allow_hyphen_values = true)]
    split: Option<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Tire cross-section of the symbolic model.
    #[arg(long, value_enum, default_value_t = TireShapeArg::Thin)]
    tire_shape: TireShapeArg,
}

/// Tire cross-section of the symbolic model (`--tire-shape`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum TireShapeArg {
    /// Thin discs (the paper's model).
    Thin,
    /// Torus tires with the crown radii of the vehicle file and the exact
    /// front contact (`Options::toroidal()`).
    Toroidal,
}

impl From<TireShapeArg> for symbolic::TireShape {
    fn from(t: TireShapeArg) -> Self {
        match t {
            TireShapeArg::Thin => symbolic::TireShape::Thin,
            TireShapeArg::Toroidal => symbolic::TireShape::Toroidal,
        }
    }
}

/// Symbolic options for a tire shape: the default (thin) or `Options::toroidal()`.
fn symbolic_options(shape: symbolic::TireShape) -> Options {
    match shape {
        symbolic::TireShape::Thin => Options::default(),
        symbolic::TireShape::Toroidal => Options::toroidal(),
    }
}

#[derive(Debug, Args)]
struct LinearizeArgs {
    /// Vehicle file (TOML).
    #[arg(long, default_value = DEFAULT_VEHICLE)]
    vehicle: PathBuf,
    /// Speeds of straight running, comma separated [m/s]; a speed that
    /// fails is reported and the others still run (exit code 3).
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        num_args = 1,
        allow_hyphen_values = true
    )]
    speeds: Vec<f64>,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
    /// Tire cross-section of the symbolic model.
    #[arg(long, value_enum, default_value_t = TireShapeArg::Thin)]
    tire_shape: TireShapeArg,
    /// Which model to linearize (the multibody numerically, from its step map).
    #[arg(long, value_enum, default_value = "symbolic")]
    model: ModelKind,
    /// Multibody only: the equivalence configuration (thin tires).
    #[arg(long, conflicts_with = "torus_equivalent")]
    equivalent: bool,
    /// Multibody only: the equivalence configuration with toroidal tires.
    #[arg(long)]
    torus_equivalent: bool,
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
    /// Symbolic only: tire cross-section; overrides the manoeuvre file's
    /// `tire_shape` (absent from both: thin).
    #[arg(long, value_enum)]
    tire_shape: Option<TireShapeArg>,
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
    // SIGINT/SIGTERM: remove this run's staging directories, then exit as
    // a shell expects of a signalled process (128 + signal number).
    if let Err(e) = compare::signals::install(staging::cleanup_active, EXIT_INTERRUPTED) {
        eprintln!(
            "warning: no signal handler, an interrupted run leaves its staging directory: {e}"
        );
    }
    let result = match cli.command {
        Command::Trim(a) => cmd_trim(&a),
        Command::Linearize(a) => cmd_linearize(&a),
        Command::Simulate(a) => cmd_simulate(&a),
        Command::Reproduce(a) => cmd_reproduce(&a),
        Command::Compare(a) => cmd_compare(&a),
        Command::Regress(a) => cmd_regress(&a),
        Command::Sweep(a) => {
            sweep_cmd::run(&a).map(|ok| if ok { Outcome::Ok } else { Outcome::RunFailed })
        }
    };
    match result {
        Ok(Outcome::Ok) => ExitCode::from(EXIT_OK),
        Ok(Outcome::RunFailed) => ExitCode::from(EXIT_RUN_FAILED),
        Err(e) => {
            eprintln!("error: {}", describe(&e));
            if e.downcast_ref::<RunFailedError>().is_some() {
                ExitCode::from(EXIT_RUN_FAILED)
            } else {
                ExitCode::from(EXIT_BAD_INPUT)
            }
        }
    }
}

/// A computation (trim, linearization) that ran on valid input and failed:
/// exit code 3 rather than 1.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
struct RunFailedError(String);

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

fn cmd_trim(a: &TrimArgs) -> Result<Outcome> {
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
    let model = Model::new(&vehicle, symbolic_options(a.tire_shape.into()));
    let t = trim::solve(&model, &target).map_err(|e| {
        let msg = format!("trim at {} m/s, {} rad/s: {e}", a.speed, a.yaw_rate);
        match e {
            trim::TrimError::Invalid { .. } => anyhow::anyhow!(msg),
            _ => RunFailedError(msg).into(),
        }
    })?;
    let report = TrimReport::from(&t);
    if a.json {
        print_json(&report, true)?;
    } else {
        print!("{}", report.table());
    }
    Ok(Outcome::Ok)
}

fn cmd_linearize(a: &LinearizeArgs) -> Result<Outcome> {
    for &v in &a.speeds {
        check_arg(
            "--speeds",
            v,
            v.is_finite() && v > 0.0,
            "every speed must be a positive number",
        )?;
    }
    let vehicle = load_vehicle(&a.vehicle)?;
    if a.model == ModelKind::Multibody {
        return linearize_multibody(a, &vehicle);
    }
    if a.equivalent || a.torus_equivalent {
        bail!("--equivalent and --torus-equivalent apply to --model multibody only");
    }
    let model = Model::new(&vehicle, symbolic_options(a.tire_shape.into()));
    let mut speeds = Vec::with_capacity(a.speeds.len());
    let mut outcome = Outcome::Ok;
    for &v in &a.speeds {
        // The requested speed, exactly (the trim reproduces it to round-off).
        match linearize::straight(&model, v) {
            Ok(l) => speeds.push(SpeedModes {
                speed_mps: v,
                ..SpeedModes::from(&l)
            }),
            Err(e) => {
                let error = format!("straight running at {v} m/s: {e}");
                eprintln!("error: {error}");
                outcome = Outcome::RunFailed;
                speeds.push(SpeedModes::failed(v, error));
            }
        }
    }
    let report = ModalReport {
        model: ModelKind::Symbolic.name().to_string(),
        speeds,
    };
    if a.json {
        print_json(&report, true)?;
    } else {
        print!("{}", report.table());
    }
    Ok(outcome)
}

/// `awd linearize --model multibody`: the rapier machine's own modes.
fn linearize_multibody(a: &LinearizeArgs, vehicle: &Vehicle) -> Result<Outcome> {
    let (config, name) = if a.equivalent {
        (multibody::Config::equivalent(), "multibody_equivalent")
    } else if a.torus_equivalent {
        (
            multibody::Config::equivalent_torus(),
            "multibody_torus_equivalent",
        )
    } else {
        (multibody::Config::default(), "multibody")
    };
    let mut speeds = Vec::with_capacity(a.speeds.len());
    let mut outcome = Outcome::Ok;
    for &v in &a.speeds {
        match multibody::modes::straight(vehicle, &config, v) {
            Ok(l) => speeds.push(SpeedModes::from(&l)),
            Err(e) => {
                let error = format!("multibody straight running at {v} m/s: {e}");
                eprintln!("error: {error}");
                outcome = Outcome::RunFailed;
                speeds.push(SpeedModes::failed(v, error));
            }
        }
    }
    let report = ModalReport {
        model: name.to_string(),
        speeds,
    };
    if a.json {
        print_json(&report, true)?;
    } else {
        print!("{}", report.table());
    }
    Ok(outcome)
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
    let mut plant = MultibodyPlant::for_manoeuvre(vehicle, &config, manoeuvre)?;
    let bar = progress_bar(manoeuvre, hide_progress);
    let result = run::run_with_progress(&mut plant, manoeuvre, vehicle.drive.front_split, |_| {
        bar.inc(1)
    });
    bar.finish_and_clear();
    Ok(result)
}

fn cmd_simulate(a: &SimulateArgs) -> Result<Outcome> {
    let vehicle = load_vehicle(&a.vehicle)?;
    let manoeuvre = Manoeuvre::from_file(&a.manoeuvre)?;
    if a.equivalent && a.model != ModelKind::Multibody {
        bail!("--equivalent applies to --model multibody only");
    }
    if a.tire_shape.is_some() && a.model != ModelKind::Symbolic {
        bail!("--tire-shape applies to --model symbolic only");
    }
    if a.model == ModelKind::Symbolic {
        compare::road_file::refuse_for_symbolic(&manoeuvre).map_err(anyhow::Error::msg)?;
    }
    let multibody_dt =
        (a.model == ModelKind::Multibody).then_some(multibody::Config::default().dt_s);
    compare::budget::check(&manoeuvre, multibody_dt)?;
    let stage = Staging::begin(&a.out)?;
    let result = match a.model {
        ModelKind::Symbolic => run_symbolic(
            &Model::new(
                &vehicle,
                manoeuvre.symbolic_options(symbolic_options(
                    a.tire_shape
                        .map(Into::into)
                        .or(manoeuvre.tire_shape)
                        .unwrap_or_default(),
                )),
            ),
            &manoeuvre,
            a.json,
        ),
        ModelKind::Multibody => run_multibody(&vehicle, &manoeuvre, a.equivalent, a.json)?,
    };
    for w in &result.warnings {
        eprintln!("warning: {w}");
    }
    output::write_run_timeseries(stage.path(), &result, None)?;
    let summary = SimulateSummary {
        model: a.model.name(),
        vehicle_file: a.vehicle.display().to_string(),
        manoeuvre_file: a.manoeuvre.display().to_string(),
        manoeuvre: manoeuvre.name.clone(),
        timeseries_file: a.out.join(output::TIMESERIES_FILE).display().to_string(),
        run: result.summary(),
    };
    output::write_json(&stage.path().join(SUMMARY_FILE), &summary)?;
    stage.commit()?;
    print_json(&summary, a.json)?;
    Ok(outcome_of([summary.run.status.as_str()]))
}

/// Run a suite with one progress bar per job (hidden off a terminal),
/// write its outputs if asked, and print its summary table.
fn run_suite(cfg: report::SuiteConfig, out: Option<&Path>, mcap: bool) -> Result<report::SuiteRun> {
    let suite = report::Suite::load(cfg)?;
    let jobs = suite.jobs();
    for j in &jobs {
        let dt = (j.model == "multibody").then_some(multibody::Config::default().dt_s);
        compare::budget::check(&j.manoeuvre, dt)?;
    }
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

/// Whether every case of a suite ended `ok`.
fn suite_outcome(run: &report::SuiteRun) -> Outcome {
    outcome_of(
        run.summary
            .manoeuvres
            .iter()
            .flat_map(|m| m.cases.iter().map(|c| c.status.as_str())),
    )
}

fn cmd_compare(a: &CompareArgs) -> Result<Outcome> {
    let cfg = report::SuiteConfig::single(&a.vehicle, &a.manoeuvre);
    let stage = Staging::begin(&a.out)?;
    let run = run_suite(cfg, Some(stage.path()), a.mcap)?;
    stage.commit()?;
    println!("wrote {}", a.out.display());
    Ok(suite_outcome(&run))
}

fn cmd_regress(a: &RegressArgs) -> Result<Outcome> {
    let run = run_suite(report::SuiteConfig::paper(Path::new(".")), None, false)?;
    let dir = Path::new(regress::GOLDEN_DIR);
    if a.bless {
        for p in regress::bless(&run.summary, dir)? {
            println!("wrote {}", p.display());
        }
        return Ok(Outcome::Ok);
    }
    let r = regress::check(&run.summary, dir)?;
    print!("{}", r.markdown());
    if !r.passed() {
        return Err(RunFailedError(format!("regression against {}", dir.display())).into());
    }
    Ok(Outcome::Ok)
}

/// The main job: every manoeuvre of the paper suite on every model, the
/// figures, report.md and summary.json in DIR; the Sec. VII steady-turn
/// verification (trim + closed-loop balances against the paper) in
/// DIR/verification.
fn cmd_reproduce(a: &ReproduceArgs) -> Result<Outcome> {
    let vehicle = load_vehicle(&a.vehicle)?;
    let manoeuvre_file = Path::new(steady_turn::MANOEUVRE_FILE);
    let manoeuvre = Manoeuvre::from_file(manoeuvre_file)?;
    let mut cfg = report::SuiteConfig::paper(Path::new("."));
    cfg.vehicle_file = a.vehicle.clone();
    let stage = Staging::begin(&a.out)?;
    let suite = run_suite(cfg, Some(stage.path()), a.mcap)?;
    let verification = stage.path().join(VERIFICATION_DIR);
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
    stage.commit()?;
    print!("{}", steady_turn::summary_table(&summary));
    println!("wrote {}", a.out.display());
    let mut outcome = suite_outcome(&suite);
    if let Some(f) = &v.run.failure {
        eprintln!("error: the steady-turn run did not complete: {f}");
        outcome = Outcome::RunFailed;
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
    Ok(outcome)
}
