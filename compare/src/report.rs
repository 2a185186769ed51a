//! The comparison workbench end to end: a suite of manoeuvre files run on a
//! list of models in parallel, each run reduced to metrics, models compared
//! against the reference model, the AWD sweeps analysed, and everything
//! written out: `report.md` (one section per manoeuvre, also as
//! `<manoeuvre>/report.md`), `summary.json` (every number, deterministic),
//! `timings.json` (wall-clock times), per-run `timeseries.csv`, per-case
//! `run.mcap`, and the figures in `figures/` (SVG and PNG).
//!
//! Models are named; [`run_model`] holds one match arm per model. Today only
//! [`SYMBOLIC`] is in [`MODELS`]; the multibody model joins by adding its
//! arm and its name. Model-against-model errors are those of every model
//! against [`REFERENCE_MODEL`] (the richer multibody model, as the paper
//! uses Adams), when both ran.
//!
//! A run that fails (capsized, diverged, could not be built) keeps its
//! status and time in every output and does not stop the others.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Serialize};
use symbolic::balance::{self, BalanceDetail};
use symbolic::linearize;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::{Vehicle, VehicleError};

use crate::awd::{self, PeakSlip, SlipEnergy, SweepAnalysis, SweepManoeuvre};
use crate::comparison::{self, Comparison, ComparisonError, ErrorPoint};
use crate::figures::paper::{self as figs, LOCUS_MODES, Overview, RollSteer, RootLocusPoint};
use crate::figures::{self, Figure, FigureError, Series};
use crate::manoeuvre::{Manoeuvre, ManoeuvreError};
use crate::mcap_log::{self, ErrorLog, McapLogError, ModelLog};
use crate::output::{self, OutputError};
use crate::plant::symbolic_plant;
use crate::profile::Profile;
use crate::run::{self, RunResult, STATUS_OK, Sample};
use crate::steady_turn::PAPER;
use crate::{Plant, RunFailure};

/// Name of the paper's symbolic model.
pub const SYMBOLIC: &str = "symbolic";
/// Name of the multibody model (rapier3d-f64, full configuration: suspensions,
/// toroidal tires, PAC-MC combined slip with relaxation).
pub const MULTIBODY: &str = "multibody";
/// Name of the multibody model in its equivalence configuration (suspension
/// locked, stiff thin tires, no relaxation, the paper's law at static loads):
/// the same physics as the symbolic model, by an independent engine.
pub const MULTIBODY_EQUIVALENT: &str = "multibody_equivalent";
/// The models [`run_model`] can run, in report order.
pub const MODELS: &[&str] = &[SYMBOLIC, SYMBOLIC_TOROIDAL, MULTIBODY_EQUIVALENT, MULTIBODY];
/// Name of the Lagrangian model with toroidal tires, the exact front contact
/// and the quasi-static load transfer ([`toroidal_options`]): the simple
/// model with the richer machine's tire width, the one compared with the
/// full machine.
pub const SYMBOLIC_TOROIDAL: &str = "symbolic_toroidal";
/// The model the others are compared against.
pub const REFERENCE_MODEL: &str = MULTIBODY;
/// The (candidate, reference) pairs of the model-against-model errors:
/// where the physics is the same (symbolic vs the equivalence
/// configuration), and against the full machine, as the paper does with Adams.
pub const COMPARISONS: [(&str, &str); 4] = [
    (SYMBOLIC, MULTIBODY_EQUIVALENT),
    (SYMBOLIC_TOROIDAL, MULTIBODY),
    (SYMBOLIC, MULTIBODY),
    (MULTIBODY_EQUIVALENT, MULTIBODY),
];
/// Directory of the manoeuvre files, relative to the repository root.
pub const MANOEUVRE_DIR: &str = "fixtures/manoeuvres";
/// The vehicle of the paper suite, relative to the repository root.
pub const DEFAULT_VEHICLE: &str = "fixtures/vehicles/paper_awd.toml";
/// The paper suite's manoeuvre files, in [`MANOEUVRE_DIR`], in report order.
pub const SUITE_FILES: &[&str] = &[
    "steady_turn.toml",
    "minor_steer_torque.toml",
    "minor_roll_target.toml",
    "major_steer_torque.toml",
    "accel_in_turn.toml",
    "awd_vs_rwd.toml",
    "torque_split_sweep.toml",
];
/// Name of the steady-turn manoeuvre (Figs. 5, 6).
pub const STEADY_TURN: &str = "steady_turn";
/// Name of the minor steering-torque manoeuvre (Figs. 6, 8, 9).
pub const MINOR_STEER: &str = "minor_steer_torque";
/// Name of the major steering-torque manoeuvre (Figs. 6, 8, 9).
pub const MAJOR_STEER: &str = "major_steer_torque";
/// Name of the acceleration in a turn (Fig. 7).
pub const ACCEL_IN_TURN: &str = "accel_in_turn";
/// Name of the RWD-against-AWD scenarios (Fig. 10).
pub const AWD_VS_RWD: &str = "awd_vs_rwd";
/// File name of the Markdown report.
pub const REPORT_FILE: &str = "report.md";
/// File name of the summary with every number.
pub const SUMMARY_FILE: &str = "summary.json";
/// File name of the wall-clock timings (not deterministic).
pub const TIMINGS_FILE: &str = "timings.json";
/// File name of a case's MCAP log.
pub const MCAP_FILE: &str = "run.mcap";
/// Sub-directory of the figures.
pub const FIGURES_DIR: &str = "figures";
/// Case name of a manoeuvre that is not a sweep.
pub const SINGLE_CASE: &str = "-";
/// Window of the balance statistics, the paper's 15–25 s [s].
pub const BALANCE_WINDOW_S: (f64, f64) = (15.0, 25.0);
/// Zoom of Fig. 5, the paper's 15–30 s [s].
pub const FIG5_ZOOM_S: (f64, f64) = (15.0, 30.0);
/// Root-locus speeds: from, to, step [m/s].
pub const ROOT_LOCUS_SPEEDS_MPS: (f64, f64, f64) = (2.0, 40.0, 1.0);
/// Length of the window, ending at the end of the run, over which the
/// final path curvature of a run is averaged [s].
pub const CURVATURE_WINDOW_S: f64 = awd::DEFAULT_WINDOW_S;
/// The paper's Fig. 7 loads: rear from, rear to, front from, front to [N].
pub const PAPER_FIG7_LOADS_N: [f64; 4] = [1430.0, 1500.0, 1000.0, 935.0];

/// Why the suite could not be set up or written.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The vehicle file was refused.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// A manoeuvre file was refused.
    #[error(transparent)]
    Manoeuvre(#[from] ManoeuvreError),
    /// A model name is not one of [`MODELS`].
    #[error("unknown model `{name}`: the models are {known:?}")]
    UnknownModel {
        /// The name given.
        name: String,
        /// The known names.
        known: Vec<String>,
    },
    /// Two manoeuvre files share a name (their outputs would collide).
    #[error("{file}: manoeuvre name `{name}` is used twice in the suite")]
    DuplicateName {
        /// The second file.
        file: PathBuf,
        /// The name.
        name: String,
    },
    /// The suite has nothing to run.
    #[error("the suite has no {0}")]
    Empty(&'static str),
    /// An output could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// A figure could not be drawn or written.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// An MCAP log could not be written.
    #[error(transparent)]
    Mcap(#[from] McapLogError),
}

/// A manoeuvre file of the suite: one manoeuvre, or a drive-split sweep.
#[derive(Debug, Clone, PartialEq)]
pub enum Entry {
    /// One run per model.
    Single(Manoeuvre),
    /// One run per split per model.
    Sweep(SweepManoeuvre),
}

impl Entry {
    /// Read a manoeuvre or sweep file (a sweep has a `[sweep]` table).
    pub fn from_file(path: &Path) -> Result<Self, ManoeuvreError> {
        let text = std::fs::read_to_string(path).map_err(|source| ManoeuvreError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        if awd::is_sweep_text(&text) {
            SweepManoeuvre::from_toml_str(&text, path).map(Entry::Sweep)
        } else {
            Manoeuvre::from_toml_str(&text, path).map(Entry::Single)
        }
    }

    /// The manoeuvre (of a sweep: without its split).
    pub fn manoeuvre(&self) -> &Manoeuvre {
        match self {
            Entry::Single(m) => m,
            Entry::Sweep(s) => &s.manoeuvre,
        }
    }

    /// The cases: (label, manoeuvre to run); [`SINGLE_CASE`] for a single one.
    pub fn cases(&self) -> Vec<(String, Manoeuvre)> {
        match self {
            Entry::Single(m) => vec![(SINGLE_CASE.to_string(), m.clone())],
            Entry::Sweep(s) => (0..s.sweep.front_split.len())
                .filter_map(|i| s.point(i).map(|m| (s.label(i), m)))
                .collect(),
        }
    }
}

/// What to run and how.
#[derive(Debug, Clone, PartialEq)]
pub struct SuiteConfig {
    /// The vehicle file.
    pub vehicle_file: PathBuf,
    /// The manoeuvre and sweep files, in report order.
    pub manoeuvre_files: Vec<PathBuf>,
    /// The models to run, names from [`MODELS`].
    pub models: Vec<String>,
    /// Options of the symbolic model: the paper's model (exact forces,
    /// constant static loads), the physics the multibody's equivalence
    /// configuration shares.
    pub symbolic_options: Options,
    /// Integrator and capsize limit of the symbolic model.
    pub sim: SimConfig,
    /// Speeds of the root locus [m/s]; empty for none.
    pub root_locus_speeds_mps: Vec<f64>,
    /// Speeds of the multibody machines' root locus [m/s]; empty for none.
    pub multibody_root_locus_speeds_mps: Vec<f64>,
}

/// The symbolic options of the workbench: the paper's model, constant
/// static loads (`LoadModel::QuasiStaticTransfer` is the option that moves them).
pub fn workbench_symbolic_options() -> Options {
    Options::default()
}

pub use crate::steady_family::toroidal_options;

/// The symbolic options of a symbolic model name; `None` for other models.
pub fn symbolic_options_of(model: &str, thin: Options) -> Option<Options> {
    match model {
        SYMBOLIC => Some(thin),
        SYMBOLIC_TOROIDAL => Some(toroidal_options(thin)),
        _ => None,
    }
}

/// The root-locus speeds of [`ROOT_LOCUS_SPEEDS_MPS`] [m/s].
pub fn root_locus_speeds() -> Vec<f64> {
    let (from, to, step) = ROOT_LOCUS_SPEEDS_MPS;
    let n = ((to - from) / step).round() as usize;
    (0..=n).map(|k| from + k as f64 * step).collect()
}

impl SuiteConfig {
    /// The paper suite: every file of [`SUITE_FILES`], every model of
    /// [`MODELS`], the root locus; paths under `repo_root`.
    pub fn paper(repo_root: &Path) -> Self {
        Self {
            vehicle_file: repo_root.join(DEFAULT_VEHICLE),
            manoeuvre_files: SUITE_FILES
                .iter()
                .map(|f| repo_root.join(MANOEUVRE_DIR).join(f))
                .collect(),
            models: MODELS.iter().map(|m| m.to_string()).collect(),
            symbolic_options: workbench_symbolic_options(),
            sim: SimConfig::default(),
            root_locus_speeds_mps: root_locus_speeds(),
            multibody_root_locus_speeds_mps: crate::multibody_locus::MULTIBODY_LOCUS_SPEEDS_MPS
                .to_vec(),
        }
    }

    /// One manoeuvre or sweep file on every model, without root locus.
    pub fn single(vehicle_file: &Path, manoeuvre_file: &Path) -> Self {
        Self {
            vehicle_file: vehicle_file.to_path_buf(),
            manoeuvre_files: vec![manoeuvre_file.to_path_buf()],
            models: MODELS.iter().map(|m| m.to_string()).collect(),
            symbolic_options: workbench_symbolic_options(),
            sim: SimConfig::default(),
            root_locus_speeds_mps: Vec::new(),
            multibody_root_locus_speeds_mps: Vec::new(),
        }
    }
}

/// One run of the suite: a case of a manoeuvre on a model.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    /// Index of the entry in the suite [-].
    pub entry: usize,
    /// Manoeuvre name.
    pub manoeuvre_name: String,
    /// Case label ([`SINGLE_CASE`] unless a sweep).
    pub case: String,
    /// Model name.
    pub model: String,
    /// The manoeuvre to run.
    pub manoeuvre: Manoeuvre,
}

impl Job {
    /// A short name for progress bars, e.g. `awd_vs_rwd/d2/symbolic`.
    pub fn label(&self) -> String {
        if self.case == SINGLE_CASE {
            format!("{}/{}", self.manoeuvre_name, self.model)
        } else {
            format!("{}/{}/{}", self.manoeuvre_name, self.case, self.model)
        }
    }

    /// Number of samples the run records when it completes [-] (for a progress bar).
    pub fn expected_samples(&self) -> u64 {
        self.manoeuvre.control_steps() / self.manoeuvre.output_every() + 1
    }
}

/// A loaded, validated suite, ready to run.
#[derive(Debug, Clone)]
pub struct Suite {
    /// What was asked.
    pub config: SuiteConfig,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The entries, with their files.
    pub entries: Vec<(PathBuf, Entry)>,
}

/// Run `manoeuvre` on the model named `model` with the drive split of
/// `vehicle` unless the manoeuvre sets one; `progress` gets the simulated
/// time [s]. **Add a model here** (and its name to [`MODELS`]).
pub fn run_model(
    model: &str,
    vehicle: &Vehicle,
    config: &SuiteConfig,
    manoeuvre: &Manoeuvre,
    progress: &mut dyn FnMut(f64),
) -> Result<RunResult, String> {
    let split = vehicle.drive.front_split;
    if let Some(options) =
        symbolic_options_of(model, manoeuvre.symbolic_options(config.symbolic_options))
    {
        crate::road_file::refuse_for_symbolic(manoeuvre)?;
        let m = Model::new(vehicle, options);
        let mut plant = symbolic_plant(&m, &manoeuvre.initial, config.sim);
        return Ok(drive(&mut plant, manoeuvre, split, progress));
    }
    match model {
        MULTIBODY | MULTIBODY_EQUIVALENT => {
            let config = if model == MULTIBODY {
                multibody::Config::default()
            } else {
                multibody::Config::equivalent()
            };
            let mut plant =
                crate::multibody_plant::MultibodyPlant::for_manoeuvre(vehicle, &config, manoeuvre)
                    .map_err(|e| e.to_string())?;
            Ok(drive(&mut plant, manoeuvre, split, progress))
        }
        other => Err(format!("unknown model `{other}`")),
    }
}

/// [`run::run_with_progress`] on any plant.
fn drive<P: Plant + ?Sized>(
    plant: &mut P,
    m: &Manoeuvre,
    split: f64,
    progress: &mut dyn FnMut(f64),
) -> RunResult {
    run::run_with_progress(plant, m, split, progress)
}

/// The result of a run that could not start (e.g. the plant could not be built).
fn not_started(m: &Manoeuvre, split: f64, message: String) -> RunResult {
    RunResult {
        extra_columns: Vec::new(),
        extras: Vec::new(),
        samples: Vec::new(),
        status: "not_started".to_string(),
        failure: Some(RunFailure {
            status: "not_started".to_string(),
            t_s: 0.0,
            message,
        }),
        failure_time_s: Some(0.0),
        sim_time_s: 0.0,
        wall_time_s: 0.0,
        real_time_factor: None,
        front_split: m.front_split_or(split),
        warnings: Vec::new(),
    }
}

/// Apply `f` to every item on rayon's pool; results in item order
/// (deterministic whatever the scheduling).
pub fn parallel_map<T: Sync, R: Send>(
    items: &[T],
    f: impl Fn(usize, &T) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    items.par_iter().enumerate().map(|(i, x)| f(i, x)).collect()
}

/// Statistics of a signal over a window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WindowStat {
    /// Mean [signal unit].
    pub mean: f64,
    /// Largest value [signal unit].
    pub max: f64,
}

/// The balance residuals of a run over [`BALANCE_WINDOW_S`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BalanceStats {
    /// |ΔF| [N].
    pub force_n: WindowStat,
    /// |ΔM| [N m].
    pub moment_nm: WindowStat,
    /// ΔP [W].
    pub power_w: WindowStat,
    /// |ΔP| [W].
    pub abs_power_w: WindowStat,
}

/// A vertical load at chosen instants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadStat {
    /// At the first sample [N].
    pub initial_n: f64,
    /// At the last sample [N].
    pub final_n: f64,
    /// Least [N].
    pub min_n: f64,
    /// Greatest [N].
    pub max_n: f64,
}

/// Every number of one run. Angles in rad (degrees only in the report).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunMetrics {
    /// Simulated time completed [s].
    pub sim_time_s: f64,
    /// Largest |roll| [rad].
    pub max_abs_roll_rad: f64,
    /// Largest |steer| [rad].
    pub max_abs_steer_rad: f64,
    /// Largest |steering torque| [N m].
    pub max_abs_steer_torque_nm: f64,
    /// Roll at the end [rad].
    pub final_roll_rad: f64,
    /// Steer at the end [rad].
    pub final_steer_rad: f64,
    /// Yaw rate at the end [rad/s].
    pub final_yaw_rate_radps: f64,
    /// Speed at the end [m/s].
    pub final_speed_mps: f64,
    /// Position x at the end [m].
    pub final_x_m: f64,
    /// Position y at the end [m].
    pub final_y_m: f64,
    /// Yaw at the end [rad].
    pub final_yaw_rad: f64,
    /// Mean path curvature over the last [`CURVATURE_WINDOW_S`] [1/m].
    pub final_curvature_1pm: Option<f64>,
    /// Rear vertical load.
    pub fz_rear: LoadStat,
    /// Front vertical load.
    pub fz_front: LoadStat,
    /// Slip energy over the run.
    pub slip_energy: SlipEnergy,
    /// Peak rear slips.
    pub peak_rear_slip: PeakSlip,
    /// Balance residuals over [`BALANCE_WINDOW_S`], for runs with a symbolic state.
    pub balances: Option<BalanceStats>,
    /// Mean steer over [`BALANCE_WINDOW_S`] [rad].
    pub window_steer_rad: Option<f64>,
    /// Mean drive (traction) power over [`BALANCE_WINDOW_S`] [W].
    pub window_drive_power_w: Option<f64>,
}

/// One run's status and metrics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseSummary {
    /// Case label ([`SINGLE_CASE`] unless a sweep).
    pub case: String,
    /// Model name.
    pub model: String,
    /// Drive split used, ξ [-].
    pub front_split: f64,
    /// [`STATUS_OK`] or the failure's status word.
    pub status: String,
    /// When the run failed [s]; null when ok.
    pub failure_time_s: Option<f64>,
    /// Why it failed; null when ok.
    pub failure_message: Option<String>,
    /// Recorded samples [-].
    pub samples: usize,
    /// The metrics; null when the run recorded no sample.
    pub metrics: Option<RunMetrics>,
    /// Adjustments the model made to the user's data, with the amounts.
    #[serde(default)]
    pub warnings: Vec<String>,
}

/// A model-against-model comparison of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseComparison {
    /// Case label.
    pub case: String,
    /// The metrics, or why the runs could not be compared.
    pub result: Result<Comparison, String>,
}

/// One of the paper's numbers next to ours.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperRow {
    /// Quantity and unit, e.g. `steer δ [deg]`.
    pub quantity: String,
    /// Model name.
    pub model: String,
    /// Our value, in the quantity's unit; null when the run has none.
    pub ours: Option<f64>,
    /// The paper's value, in the quantity's unit.
    pub paper: f64,
    /// `calibration` where the representative data were chosen to approach
    /// the paper's number (operating point, loads: `docs/calibration.md`),
    /// `verification` where the number checks the model (balance residuals).
    pub kind: String,
}

/// Everything about one manoeuvre file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ManoeuvreSummary {
    /// Manoeuvre name.
    pub name: String,
    /// The file.
    pub file: String,
    /// The file's description.
    pub description: String,
    /// Duration [s].
    pub duration_s: f64,
    /// Every run.
    pub cases: Vec<CaseSummary>,
    /// Every model against the reference model, per case.
    pub comparisons: Vec<CaseComparison>,
    /// The drive-split analysis per model (sweeps only).
    pub sweeps: Vec<SweepAnalysis>,
    /// The paper's numbers next to ours.
    pub paper: Vec<PaperRow>,
    /// Figures showing this manoeuvre, relative to the output directory.
    pub figures: Vec<String>,
}

/// The whole suite's numbers, as written to `summary.json` (deterministic:
/// no wall-clock time).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SuiteSummary {
    /// The vehicle file.
    pub vehicle_file: String,
    /// The models run.
    pub models: Vec<String>,
    /// The reference model of the comparisons.
    pub reference_model: String,
    /// Options of the symbolic model.
    pub symbolic_options: Options,
    /// One entry per manoeuvre file.
    pub manoeuvres: Vec<ManoeuvreSummary>,
    /// Weave, wobble and capsize eigenvalues of straight running, symbolic model.
    pub root_locus: Vec<RootLocusPoint>,
    /// Speeds where straight running could not be trimmed, with why [m/s].
    pub root_locus_failures: Vec<(f64, String)>,
    /// The steady turn of the [`STEADY_TURN`] manoeuvre on every member of
    /// the model family (`crate::steady_family`); null without that manoeuvre.
    pub steady_family: Option<SteadyFamily>,
    /// Capsize, weave and wobble of every family member at the steady
    /// turn's speed (`crate::family_modes`); empty without that manoeuvre.
    pub family_modes: Vec<crate::family_modes::ModelModes>,
    /// Weave, wobble and capsize of the multibody machines (equivalent,
    /// torus-equivalent, full), from their own step maps.
    #[serde(default)]
    pub multibody_root_locus: Vec<crate::multibody_locus::ModelLocus>,
    /// Figures of the whole suite, relative to the output directory.
    pub figures: Vec<String>,
}

/// The steady-turn family table and its operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteadyFamily {
    /// Speed target [m/s].
    pub speed_mps: f64,
    /// Yaw-rate target [rad/s].
    pub yaw_rate_radps: f64,
    /// One row per model.
    pub rows: Vec<crate::steady_family::FamilyRow>,
}

/// Wall-clock time of one run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunTiming {
    /// The job's label.
    pub job: String,
    /// Wall-clock time [s].
    pub wall_time_s: f64,
    /// Simulated over wall-clock time [-].
    pub real_time_factor: Option<f64>,
}

/// Wall-clock times (not deterministic, kept out of the summary).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Timings {
    /// Running and reducing every run, in parallel [s].
    pub runs_wall_s: f64,
    /// The root locus [s].
    pub root_locus_wall_s: f64,
    /// Writing every output (CSV, MCAP, figures, reports) [s].
    pub outputs_wall_s: f64,
    /// Each run.
    pub runs: Vec<RunTiming>,
}

/// A finished run with what was derived from it.
#[derive(Debug, Clone)]
pub struct JobRun {
    /// The job.
    pub job: Job,
    /// The run.
    pub result: RunResult,
    /// The balances at every sample with a symbolic state.
    pub balances: Vec<Option<BalanceDetail>>,
}

/// Errors of one case on the common time base, for the MCAP logs.
#[derive(Debug, Clone)]
pub struct CaseErrors {
    /// Entry index [-].
    pub entry: usize,
    /// Case label.
    pub case: String,
    /// Reference model.
    pub reference: String,
    /// Candidate model.
    pub candidate: String,
    /// The errors.
    pub points: Vec<ErrorPoint>,
}

/// The suite after running: numbers, runs and timings.
#[derive(Debug, Clone)]
pub struct SuiteRun {
    /// Every number (what `summary.json` holds).
    pub summary: SuiteSummary,
    /// Every run, in job order.
    pub runs: Vec<JobRun>,
    /// Model-against-model errors over time.
    pub errors: Vec<CaseErrors>,
    /// Wall-clock times.
    pub timings: Timings,
}

impl Suite {
    /// Read the vehicle and every manoeuvre file and check the model names:
    /// every error before any work.
    pub fn load(config: SuiteConfig) -> Result<Self, ReportError> {
        let vehicle = Vehicle::from_file(&config.vehicle_file)?;
        if config.manoeuvre_files.is_empty() {
            return Err(ReportError::Empty("manoeuvre file"));
        }
        if config.models.is_empty() {
            return Err(ReportError::Empty("model"));
        }
        for m in &config.models {
            if !MODELS.contains(&m.as_str()) {
                return Err(ReportError::UnknownModel {
                    name: m.clone(),
                    known: MODELS.iter().map(|s| s.to_string()).collect(),
                });
            }
        }
        let mut entries: Vec<(PathBuf, Entry)> = Vec::new();
        for f in &config.manoeuvre_files {
            let e = Entry::from_file(f)?;
            let name = &e.manoeuvre().name;
            if entries.iter().any(|(_, x)| &x.manoeuvre().name == name) {
                return Err(ReportError::DuplicateName {
                    file: f.clone(),
                    name: name.clone(),
                });
            }
            entries.push((f.clone(), e));
        }
        Ok(Self {
            config,
            vehicle,
            entries,
        })
    }

    /// Every run, in order: entries, then cases, then models.
    pub fn jobs(&self) -> Vec<Job> {
        let mut jobs = Vec::new();
        for (i, (_, e)) in self.entries.iter().enumerate() {
            for (case, m) in e.cases() {
                for model in &self.config.models {
                    jobs.push(Job {
                        entry: i,
                        manoeuvre_name: e.manoeuvre().name.clone(),
                        case: case.clone(),
                        model: model.clone(),
                        manoeuvre: m.clone(),
                    });
                }
            }
        }
        jobs
    }

    /// A symbolic model of the suite's vehicle (for balances and the root locus).
    pub fn symbolic_model(&self) -> Model {
        Model::new(&self.vehicle, self.config.symbolic_options)
    }

    /// Run every job in parallel and reduce the results; `progress(job, t_s)`
    /// is called from the worker threads with the simulated time of job
    /// `job` (an index into [`jobs`](Self::jobs)).
    pub fn run(&self, progress: &(dyn Fn(usize, f64) + Sync)) -> SuiteRun {
        let jobs = self.jobs();
        let model = self.symbolic_model();
        let started = Instant::now();
        let toroidal = Model::new(
            &self.vehicle,
            toroidal_options(self.config.symbolic_options),
        );
        let runs: Vec<JobRun> = parallel_map(&jobs, |i, job| {
            let model = if job.model == SYMBOLIC_TOROIDAL {
                &toroidal
            } else {
                &model
            };
            let mut tick = |t: f64| progress(i, t);
            let result = run_model(
                &job.model,
                &self.vehicle,
                &self.config,
                &job.manoeuvre,
                &mut tick,
            )
            .unwrap_or_else(|msg| not_started(&job.manoeuvre, self.vehicle.drive.front_split, msg));
            // The balances under the loads this job's symbolic run used.
            let job_model = model.with_options(job.manoeuvre.symbolic_options(*model.options()));
            let balances = result
                .samples
                .iter()
                .map(|s| {
                    s.state
                        .map(|st| balance::detail(&job_model, &st, &s.inputs))
                })
                .collect();
            JobRun {
                job: job.clone(),
                result,
                balances,
            }
        });
        let runs_wall_s = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let (root_locus, root_locus_failures) =
            root_locus(&model, &self.config.root_locus_speeds_mps);
        let multibody_root_locus = crate::multibody_locus::multibody_root_locus(
            &self.vehicle,
            &self.config.multibody_root_locus_speeds_mps,
        );
        let root_locus_wall_s = started.elapsed().as_secs_f64();
        let steady_family = self.steady_family();
        let thin = self.config.symbolic_options;
        let family_modes = steady_family.as_ref().map_or_else(Vec::new, |f| {
            crate::family_modes::family_modes(&self.vehicle, thin, f.speed_mps)
        });
        let mut errors = Vec::new();
        let manoeuvres = self
            .entries
            .iter()
            .enumerate()
            .map(|(i, (file, entry))| self.summarize(i, file, entry, &runs, &mut errors))
            .collect();
        let timings = Timings {
            runs_wall_s,
            root_locus_wall_s,
            outputs_wall_s: 0.0,
            runs: runs
                .iter()
                .map(|r| RunTiming {
                    job: r.job.label(),
                    wall_time_s: r.result.wall_time_s,
                    real_time_factor: r.result.real_time_factor,
                })
                .collect(),
        };
        let summary = SuiteSummary {
            vehicle_file: display_path(&self.config.vehicle_file),
            models: self.config.models.clone(),
            reference_model: REFERENCE_MODEL.to_string(),
            symbolic_options: self.config.symbolic_options,
            manoeuvres,
            root_locus,
            root_locus_failures,
            steady_family,
            family_modes,
            multibody_root_locus,
            figures: Vec::new(),
        };
        let mut run = SuiteRun {
            summary,
            runs,
            errors,
            timings,
        };
        let plan = figure_plan(&run);
        assign_figures(&mut run.summary, &plan);
        run
    }

    /// The family table at the operating point of the suite's
    /// [`STEADY_TURN`] manoeuvre, if the suite has it.
    fn steady_family(&self) -> Option<SteadyFamily> {
        let (_, entry) = self
            .entries
            .iter()
            .find(|(_, e)| e.manoeuvre().name == STEADY_TURN)?;
        let m = entry.manoeuvre();
        let (speed_mps, yaw_rate_radps) = crate::steady_family::operating_point(m)?;
        let thin = self.config.symbolic_options;
        let rows = crate::steady_family::table(&self.vehicle, m, thin)?;
        Some(SteadyFamily {
            speed_mps,
            yaw_rate_radps,
            rows,
        })
    }

    /// The summary of entry `i`.
    fn summarize(
        &self,
        i: usize,
        file: &Path,
        entry: &Entry,
        runs: &[JobRun],
        errors: &mut Vec<CaseErrors>,
    ) -> ManoeuvreSummary {
        let mine: Vec<&JobRun> = runs.iter().filter(|r| r.job.entry == i).collect();
        let cases = mine.iter().map(|r| case_summary(r)).collect();
        let mut comparisons = Vec::new();
        let run_of = |case: &str, model: &str| {
            mine.iter()
                .find(|r| r.job.case == case && r.job.model == model)
        };
        for (case, _) in entry.cases() {
            for (cand_model, ref_model) in COMPARISONS {
                let (Some(reference), Some(cand)) =
                    (run_of(&case, ref_model), run_of(&case, cand_model))
                else {
                    continue;
                };
                let res: Result<(Comparison, Vec<ErrorPoint>), ComparisonError> =
                    comparison::compare(
                        (&reference.job.model, &reference.result.samples),
                        (&cand.job.model, &cand.result.samples),
                    );
                let result = match res {
                    Ok((c, points)) => {
                        errors.push(CaseErrors {
                            entry: i,
                            case: case.clone(),
                            reference: reference.job.model.clone(),
                            candidate: cand.job.model.clone(),
                            points,
                        });
                        Ok(c)
                    }
                    Err(e) => Err(e.to_string()),
                };
                comparisons.push(CaseComparison {
                    case: case.clone(),
                    result,
                });
            }
        }
        let sweeps = match entry {
            Entry::Single(_) => Vec::new(),
            Entry::Sweep(s) => self
                .config
                .models
                .iter()
                .map(|model| {
                    let slips: Vec<(&JobRun, Option<Vec<f64>>)> = entry
                        .cases()
                        .iter()
                        .filter_map(|(case, _)| {
                            mine.iter()
                                .find(|r| &r.job.case == case && &r.job.model == model)
                        })
                        .map(|r| (*r, exact_slip(r)))
                        .collect();
                    let pairs: Vec<(&RunResult, Option<&[f64]>)> = slips
                        .iter()
                        .map(|(r, p)| (&r.result, p.as_deref()))
                        .collect();
                    awd::analyse_sweep(model, s, &pairs)
                })
                .collect(),
        };
        let m = entry.manoeuvre();
        ManoeuvreSummary {
            name: m.name.clone(),
            file: display_path(file),
            description: m.description.clone(),
            duration_s: m.duration_s,
            paper: paper_rows(m, &mine),
            cases,
            comparisons,
            sweeps,
            figures: Vec::new(),
        }
    }
}

/// `path` relative to the current directory when it lies below it, for
/// shorter, machine-independent names in the outputs.
pub fn display_path(path: &Path) -> String {
    std::env::current_dir()
        .ok()
        .and_then(|cwd| path.strip_prefix(&cwd).ok().map(Path::to_path_buf))
        .unwrap_or_else(|| path.to_path_buf())
        .display()
        .to_string()
}

/// The exact slip powers of a run, if every sample has balances [W].
fn exact_slip(r: &JobRun) -> Option<Vec<f64>> {
    r.balances
        .iter()
        .map(|b| b.map(|d| d.slip_power_w))
        .collect::<Option<Vec<f64>>>()
        .filter(|v| !v.is_empty())
}

/// Mean and max of `f` over the samples in [`BALANCE_WINDOW_S`] where defined.
fn window_stat(r: &JobRun, f: impl Fn(usize, &Sample) -> Option<f64>) -> Option<WindowStat> {
    let (t0, t1) = BALANCE_WINDOW_S;
    let v: Vec<f64> = r
        .result
        .samples
        .iter()
        .enumerate()
        .filter(|(_, s)| s.t_s >= t0 && s.t_s <= t1)
        .filter_map(|(i, s)| f(i, s))
        .collect();
    (!v.is_empty()).then(|| WindowStat {
        mean: v.iter().sum::<f64>() / v.len() as f64,
        max: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    })
}

/// The metrics of a run with at least one sample.
fn metrics(r: &JobRun) -> Option<RunMetrics> {
    let s = &r.result.samples;
    let last = s.last()?;
    let first = s.first()?;
    let max_abs = |f: &dyn Fn(&Sample) -> f64| s.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
    let load = |f: &dyn Fn(&Sample) -> f64| LoadStat {
        initial_n: f(first),
        final_n: f(last),
        min_n: s.iter().map(f).fold(f64::INFINITY, f64::min),
        max_n: s.iter().map(f).fold(f64::NEG_INFINITY, f64::max),
    };
    let bal = |i: usize| r.balances.get(i).copied().flatten();
    let balances = (|| {
        Some(BalanceStats {
            force_n: window_stat(r, |i, _| bal(i).map(|b| b.balance.force_n))?,
            moment_nm: window_stat(r, |i, _| bal(i).map(|b| b.balance.moment_nm))?,
            power_w: window_stat(r, |i, _| bal(i).map(|b| b.balance.power_w))?,
            abs_power_w: window_stat(r, |i, _| bal(i).map(|b| b.balance.power_w.abs()))?,
        })
    })();
    let exact = exact_slip(r);
    Some(RunMetrics {
        sim_time_s: r.result.sim_time_s,
        max_abs_roll_rad: max_abs(&|x| x.observation.roll),
        max_abs_steer_rad: max_abs(&|x| x.observation.steer),
        max_abs_steer_torque_nm: max_abs(&|x| x.inputs.tau_steer),
        final_roll_rad: last.observation.roll,
        final_steer_rad: last.observation.steer,
        final_yaw_rate_radps: last.observation.yaw_rate,
        final_speed_mps: last.observation.speed,
        final_x_m: last.observation.x,
        final_y_m: last.observation.y,
        final_yaw_rad: last.observation.yaw,
        final_curvature_1pm: awd::mean_curvature(s, last.t_s - CURVATURE_WINDOW_S, last.t_s),
        fz_rear: load(&|x| x.observation.rear.fz),
        fz_front: load(&|x| x.observation.front.fz),
        slip_energy: awd::slip_energy(s, exact.as_deref()),
        peak_rear_slip: awd::peak_rear_slip(s),
        balances,
        window_steer_rad: window_stat(r, |_, x| Some(x.observation.steer)).map(|w| w.mean),
        window_drive_power_w: window_stat(r, |_, x| Some(x.observation.drive_power))
            .map(|w| w.mean),
    })
}

/// The summary of one run.
fn case_summary(r: &JobRun) -> CaseSummary {
    CaseSummary {
        case: r.job.case.clone(),
        model: r.job.model.clone(),
        front_split: r.result.front_split,
        status: r.result.status.clone(),
        failure_time_s: r.result.failure_time_s,
        failure_message: r.result.failure.as_ref().map(|f| f.message.clone()),
        samples: r.result.samples.len(),
        metrics: metrics(r),
        warnings: r.result.warnings.clone(),
    }
}

/// The acceleration window of a manoeuvre: its speed target's ramp, else
/// the whole run [s].
pub fn acceleration_window(m: &Manoeuvre) -> (f64, f64) {
    match m.rider.speed.as_ref().map(|s| &s.target) {
        Some(Profile::Ramp { t0_s, t1_s, .. }) => (*t0_s, t1_s.min(m.duration_s)),
        _ => (0.0, m.duration_s),
    }
}

/// A sample signal interpolated at `t` [s]; `None` outside the run.
fn at_time(s: &[Sample], t: f64, f: impl Fn(&Sample) -> f64) -> Option<f64> {
    let (first, last) = (s.first()?, s.last()?);
    if t < first.t_s || t > last.t_s {
        return None;
    }
    let ts: Vec<f64> = s.iter().map(|x| x.t_s).collect();
    let vs: Vec<f64> = s.iter().map(f).collect();
    Some(comparison::interpolate(&ts, &vs, t))
}

/// The paper's numbers next to ours, for the manoeuvres the paper reports on.
fn paper_rows(m: &Manoeuvre, runs: &[&JobRun]) -> Vec<PaperRow> {
    let mut rows = Vec::new();
    for r in runs {
        let model = r.job.model.clone();
        let mut row = |quantity: &str, ours: Option<f64>, paper: f64| {
            let kind = if quantity.contains('Δ') {
                PAPER_VERIFICATION
            } else {
                PAPER_CALIBRATION
            };
            rows.push(PaperRow {
                quantity: quantity.to_string(),
                model: model.clone(),
                ours,
                paper,
                kind: kind.to_string(),
            });
        };
        if m.name == STEADY_TURN {
            let met = metrics(r);
            let b = met.as_ref().and_then(|x| x.balances);
            row(
                "mean |ΔF| 15–25 s [N]",
                b.map(|b| b.force_n.mean),
                PAPER.force_residual_n,
            );
            row(
                "mean |ΔM| 15–25 s [N m]",
                b.map(|b| b.moment_nm.mean),
                PAPER.moment_residual_nm,
            );
            row(
                "mean ΔP 15–25 s [W]",
                b.map(|b| b.power_w.mean),
                PAPER.power_residual_w,
            );
            row(
                "mean steer δ 15–25 s [deg]",
                met.as_ref()
                    .and_then(|x| x.window_steer_rad)
                    .map(f64::to_degrees),
                PAPER.steer_deg,
            );
            row(
                "mean traction power 15–25 s [W]",
                met.as_ref().and_then(|x| x.window_drive_power_w),
                PAPER.traction_power_w,
            );
        }
        if m.name == ACCEL_IN_TURN {
            let (t0, t1) = acceleration_window(m);
            let s = &r.result.samples;
            let [r0, r1, f0, f1] = PAPER_FIG7_LOADS_N;
            row(
                &format!("rear load Fzr at {t0} s [N]"),
                at_time(s, t0, |x| x.observation.rear.fz),
                r0,
            );
            row(
                &format!("rear load Fzr at {t1} s [N]"),
                at_time(s, t1, |x| x.observation.rear.fz),
                r1,
            );
            row(
                &format!("front load Fzf at {t0} s [N]"),
                at_time(s, t0, |x| x.observation.front.fz),
                f0,
            );
            row(
                &format!("front load Fzf at {t1} s [N]"),
                at_time(s, t1, |x| x.observation.front.fz),
                f1,
            );
        }
    }
    rows
}

/// [`PaperRow::kind`] of a number the representative data were tuned toward.
pub const PAPER_CALIBRATION: &str = "calibration";
/// [`PaperRow::kind`] of a number that checks the model.
pub const PAPER_VERIFICATION: &str = "verification";

/// Weave, wobble and capsize eigenvalues at each speed, and the speeds
/// where straight running could not be trimmed.
pub fn root_locus(model: &Model, speeds: &[f64]) -> (Vec<RootLocusPoint>, Vec<(f64, String)>) {
    let per_speed = parallel_map(speeds, |_, &v| {
        linearize::straight(model, v)
            .map_err(|e| e.to_string())
            .map(|l| {
                l.eigen
                    .iter()
                    .filter(|e| LOCUS_MODES.iter().any(|(m, _)| *m == e.mode))
                    .map(|e| RootLocusPoint {
                        speed_mps: v,
                        mode: e.mode,
                        re: e.re,
                        im: e.im,
                    })
                    .collect::<Vec<_>>()
            })
    });
    let mut points = Vec::new();
    let mut failures = Vec::new();
    for (v, r) in speeds.iter().zip(per_speed) {
        match r {
            Ok(p) => points.extend(p),
            Err(e) => failures.push((*v, e)),
        }
    }
    (points, failures)
}

/// A figure to render: its file stem and the figure.
struct PlannedFigure {
    stem: String,
    figure: Figure,
    /// Manoeuvres it shows (names); empty for suite-wide figures.
    shows: Vec<String>,
}

/// The series label of a run: the model, with the case of a sweep.
fn run_label(r: &JobRun) -> String {
    if r.job.case == SINGLE_CASE {
        r.job.model.clone()
    } else {
        format!("{}, {}", r.job.model, r.job.case)
    }
}

/// Colour index of a run: by case, then model.
fn run_color(r: &JobRun, cases: &[String], models: &[String]) -> usize {
    let c = cases.iter().position(|x| *x == r.job.case).unwrap_or(0);
    let m = models.iter().position(|x| *x == r.job.model).unwrap_or(0);
    c * models.len().max(1) + m
}

/// The runs of the manoeuvre named `name`.
fn runs_of<'a>(run: &'a SuiteRun, name: &str) -> Vec<&'a JobRun> {
    run.runs
        .iter()
        .filter(|r| r.job.manoeuvre_name == name)
        .collect()
}

/// Series of `f` against time for each run in `runs`.
fn series_of(
    runs: &[&JobRun],
    models: &[String],
    suffix: &str,
    f: impl Fn(&Sample) -> Option<f64> + Copy,
) -> Vec<Series> {
    let cases: Vec<String> = {
        let mut c: Vec<String> = Vec::new();
        for r in runs {
            if !c.contains(&r.job.case) {
                c.push(r.job.case.clone());
            }
        }
        c
    };
    runs.iter()
        .map(|r| {
            let label = if suffix.is_empty() {
                run_label(r)
            } else {
                format!("{}, {suffix}", run_label(r))
            };
            figs::time_series(label, run_color(r, &cases, models), &r.result.samples, f)
        })
        .collect()
}

/// Every figure of the suite.
fn figure_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    let models = &run.summary.models;
    let mut plan = Vec::new();
    let deg = |f: fn(&Sample) -> f64| move |s: &Sample| Some(f(s).to_degrees());
    for m in &run.summary.manoeuvres {
        let rs = runs_of(run, &m.name);
        let paths: Vec<Series> = {
            let cases: Vec<String> = m.cases.iter().map(|c| c.case.clone()).collect();
            rs.iter()
                .map(|r| {
                    figs::path_series(
                        run_label(r),
                        run_color(r, &cases, models),
                        &r.result.samples,
                    )
                })
                .collect()
        };
        let mut drive = series_of(&rs, models, "rear", |s| Some(s.inputs.tau_rear));
        drive.extend(series_of(&rs, models, "front", |s| {
            Some(s.inputs.tau_front)
        }));
        for (k, s) in drive.iter_mut().enumerate() {
            s.color = k;
        }
        let o = Overview {
            roll_deg: series_of(&rs, models, "", deg(|s| s.observation.roll)),
            steer_deg: series_of(&rs, models, "", deg(|s| s.observation.steer)),
            yaw_rate_radps: series_of(&rs, models, "", |s| Some(s.observation.yaw_rate)),
            speed_mps: series_of(&rs, models, "", |s| Some(s.observation.speed)),
            steer_torque_nm: series_of(&rs, models, "", |s| Some(s.inputs.tau_steer)),
            drive_torque_nm: drive,
            fz_rear_n: series_of(&rs, models, "", |s| Some(s.observation.rear.fz)),
            fz_front_n: series_of(&rs, models, "", |s| Some(s.observation.front.fz)),
            paths,
        };
        plan.push(PlannedFigure {
            stem: format!("{}_overview", m.name),
            figure: figs::overview_figure(&format!("{} — every signal, every run", m.name), &o),
            shows: vec![m.name.clone()],
        });
        if !m.sweeps.is_empty() {
            let line = |label: String,
                        color: usize,
                        f: &dyn Fn(&awd::SweepPoint) -> Option<f64>,
                        sw: &SweepAnalysis| {
                Series::line(
                    label,
                    color,
                    sw.points
                        .iter()
                        .filter_map(|p| f(p).map(|v| (p.front_split, v)))
                        .collect(),
                )
            };
            let mut handling = Vec::new();
            let mut energy = Vec::new();
            let mut peak = Vec::new();
            for (k, sw) in m.sweeps.iter().enumerate() {
                handling.push(line(sw.model.clone(), k, &|p| p.handling_ratio, sw));
                energy.push(line(
                    format!("{}, rear", sw.model),
                    3 * k,
                    &|p| Some(p.slip_energy.rear_j),
                    sw,
                ));
                energy.push(line(
                    format!("{}, front", sw.model),
                    3 * k + 1,
                    &|p| Some(p.slip_energy.front_j),
                    sw,
                ));
                energy.push(line(
                    format!("{}, total", sw.model),
                    3 * k + 2,
                    &|p| Some(p.slip_energy.total_j),
                    sw,
                ));
                peak.push(line(
                    sw.model.clone(),
                    k,
                    &|p| Some(p.peak_rear_slip.lambda),
                    sw,
                ));
            }
            plan.push(PlannedFigure {
                stem: format!("{}_sweep", m.name),
                figure: figs::awd_sweep_figure(
                    &format!("{} — drive split ξ against RWD", m.name),
                    &handling,
                    &energy,
                    &peak,
                ),
                shows: vec![m.name.clone()],
            });
        }
    }
    let has = |n: &str| run.summary.manoeuvres.iter().any(|m| m.name == n);
    if has(STEADY_TURN) {
        let rs = runs_of(run, STEADY_TURN);
        let bal = |f: fn(&BalanceDetail) -> f64| -> Vec<Series> {
            rs.iter()
                .enumerate()
                .map(|(k, r)| {
                    Series::line(
                        r.job.model.clone(),
                        k,
                        r.result
                            .samples
                            .iter()
                            .zip(&r.balances)
                            .filter_map(|(s, b)| b.map(|b| (s.t_s, f(&b))))
                            .collect(),
                    )
                })
                .collect()
        };
        plan.push(PlannedFigure {
            stem: "fig5_balances".to_string(),
            figure: figs::fig5_balances_figure(
                &bal(|b| b.balance.force_n),
                &bal(|b| b.balance.moment_nm),
                &bal(|b| b.balance.power_w),
                FIG5_ZOOM_S,
            ),
            shows: vec![STEADY_TURN.to_string()],
        });
    }
    if has(STEADY_TURN) || has(MINOR_STEER) || has(MAJOR_STEER) {
        let st = runs_of(run, STEADY_TURN);
        let mut wheel = series_of(&st, models, "τwr", |s| Some(s.inputs.tau_rear));
        wheel.extend(series_of(&st, models, "τwf", |s| Some(s.inputs.tau_front)));
        let mut steer = series_of(&runs_of(run, MINOR_STEER), models, "τmS", |s| {
            Some(s.inputs.tau_steer)
        });
        steer.extend(series_of(&runs_of(run, MAJOR_STEER), models, "τMS", |s| {
            Some(s.inputs.tau_steer)
        }));
        for (k, s) in wheel.iter_mut().enumerate() {
            s.color = k;
        }
        for (k, s) in steer.iter_mut().enumerate() {
            s.color = k;
        }
        plan.push(PlannedFigure {
            stem: "fig6_torques".to_string(),
            figure: figs::fig6_torques_figure(&wheel, &steer),
            shows: vec![
                STEADY_TURN.to_string(),
                MINOR_STEER.to_string(),
                MAJOR_STEER.to_string(),
            ],
        });
    }
    if has(ACCEL_IN_TURN) {
        let rs = runs_of(run, ACCEL_IN_TURN);
        plan.push(PlannedFigure {
            stem: "fig7_loads".to_string(),
            figure: figs::fig7_loads_figure(
                &series_of(&rs, models, "", |s| Some(s.observation.rear.fz)),
                &series_of(&rs, models, "", |s| Some(s.observation.front.fz)),
            ),
            shows: vec![ACCEL_IN_TURN.to_string()],
        });
    }
    let steer_cases: Vec<(&str, &str)> = [(MINOR_STEER, "mS"), (MAJOR_STEER, "MS")]
        .into_iter()
        .filter(|(n, _)| has(n))
        .collect();
    if !steer_cases.is_empty() {
        let cases: Vec<RollSteer> = steer_cases
            .iter()
            .map(|(n, t)| {
                let rs = runs_of(run, n);
                RollSteer {
                    title: t.to_string(),
                    roll_deg: series_of(&rs, models, "", deg(|s| s.observation.roll)),
                    steer_deg: series_of(&rs, models, "", deg(|s| s.observation.steer)),
                }
            })
            .collect();
        let paths: Vec<(String, Vec<Series>)> = steer_cases
            .iter()
            .map(|(n, t)| {
                let rs = runs_of(run, n);
                (
                    t.to_string(),
                    rs.iter()
                        .enumerate()
                        .map(|(k, r)| figs::path_series(run_label(r), k, &r.result.samples))
                        .collect(),
                )
            })
            .collect();
        let shows: Vec<String> = steer_cases.iter().map(|(n, _)| n.to_string()).collect();
        plan.push(PlannedFigure {
            stem: "fig8_roll_steer".to_string(),
            figure: figs::fig8_roll_steer_figure(&cases),
            shows: shows.clone(),
        });
        plan.push(PlannedFigure {
            stem: "fig9_trajectories".to_string(),
            figure: figs::fig9_trajectories_figure(&paths),
            shows,
        });
    }
    if has(AWD_VS_RWD) {
        let rs = runs_of(run, AWD_VS_RWD);
        let cases: Vec<String> = {
            let mut c: Vec<String> = Vec::new();
            for r in &rs {
                if !c.contains(&r.job.case) {
                    c.push(r.job.case.clone());
                }
            }
            c
        };
        let steer = series_of(&rs, models, "τs", |s| Some(s.inputs.tau_steer));
        let drive = series_of(&rs, models, "τd", |s| {
            Some(s.inputs.tau_rear + s.inputs.tau_front)
        });
        let paths: Vec<Series> = rs
            .iter()
            .map(|r| {
                figs::path_series(
                    run_label(r),
                    run_color(r, &cases, models),
                    &r.result.samples,
                )
            })
            .collect();
        plan.push(PlannedFigure {
            stem: "fig10_awd_vs_rwd".to_string(),
            figure: figs::fig10_awd_figure(&steer, &drive, &paths),
            shows: vec![AWD_VS_RWD.to_string()],
        });
    }
    if !run.summary.root_locus.is_empty() {
        plan.push(PlannedFigure {
            stem: "root_locus".to_string(),
            figure: if run.summary.multibody_root_locus.is_empty() {
                figs::root_locus_figure(&run.summary.root_locus, SYMBOLIC)
            } else {
                let mut models = vec![(SYMBOLIC.to_string(), run.summary.root_locus.clone())];
                models.extend(
                    run.summary
                        .multibody_root_locus
                        .iter()
                        .map(|l| (l.model.clone(), l.points.clone())),
                );
                crate::multibody_locus::family_figure(&models)
            },
            shows: Vec::new(),
        });
    }
    plan
}

/// Record in the summary which figures show what.
fn assign_figures(summary: &mut SuiteSummary, plan: &[PlannedFigure]) {
    let path = |stem: &str| format!("{FIGURES_DIR}/{stem}.svg");
    summary.figures = plan.iter().map(|p| path(&p.stem)).collect();
    for m in &mut summary.manoeuvres {
        m.figures = plan
            .iter()
            .filter(|p| p.shows.contains(&m.name))
            .map(|p| path(&p.stem))
            .collect();
    }
}

/// The directory of a case inside the output directory.
fn case_dir(out: &Path, manoeuvre: &str, case: &str) -> PathBuf {
    if case == SINGLE_CASE {
        out.join(manoeuvre)
    } else {
        out.join(manoeuvre).join(case)
    }
}

/// What [`write_outputs`] wrote.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Written {
    /// Every file written, relative to the output directory, sorted.
    pub files: Vec<String>,
}

/// A unit of output work.
enum OutputWork<'a> {
    Timeseries(&'a JobRun),
    Mcap(usize, String),
    Figure(&'a PlannedFigure),
}

/// Write every output of `run` into `out` (created if missing), in
/// parallel; fills `run.timings.outputs_wall_s`.
pub fn write_outputs(run: &mut SuiteRun, out: &Path) -> Result<Written, ReportError> {
    write_outputs_with(run, out, false)
}

/// [`write_outputs`], with a Foxglove-readable MCAP log per case when `mcap`
/// (JSON-schema channels per model: states, inputs, tire forces; and the
/// model-against-model errors). Off by default: a log is ≈ 4 MB per case.
pub fn write_outputs_with(
    run: &mut SuiteRun,
    out: &Path,
    mcap: bool,
) -> Result<Written, ReportError> {
    let started = Instant::now();
    output::prepare_dir(out)?;
    output::prepare_dir(&out.join(FIGURES_DIR))?;
    for r in &run.runs {
        let dir = case_dir(out, &r.job.manoeuvre_name, &r.job.case).join(&r.job.model);
        std::fs::create_dir_all(&dir).map_err(|source| OutputError::Io {
            path: dir.clone(),
            action: "create the output directory",
            source,
        })?;
    }
    let plan = figure_plan(run);
    let mut work: Vec<OutputWork> = run.runs.iter().map(OutputWork::Timeseries).collect();
    let mut cases: Vec<(usize, String)> = Vec::new();
    for r in &run.runs {
        let key = (r.job.entry, r.job.case.clone());
        if !cases.contains(&key) {
            cases.push(key);
        }
    }
    if mcap {
        work.extend(cases.into_iter().map(|(e, c)| OutputWork::Mcap(e, c)));
    }
    work.extend(plan.iter().map(OutputWork::Figure));
    let shared: &SuiteRun = run;
    let results = parallel_map(&work, |_, w| -> Result<Vec<PathBuf>, ReportError> {
        match w {
            OutputWork::Timeseries(r) => {
                let dir = case_dir(out, &r.job.manoeuvre_name, &r.job.case).join(&r.job.model);
                let bal: Vec<Option<symbolic::balance::Balance>> =
                    r.balances.iter().map(|b| b.map(|d| d.balance)).collect();
                let with = bal.iter().any(Option::is_some).then_some(bal.as_slice());
                Ok(vec![output::write_run_timeseries(&dir, &r.result, with)?])
            }
            OutputWork::Mcap(entry, case) => {
                let runs: Vec<&JobRun> = shared
                    .runs
                    .iter()
                    .filter(|r| r.job.entry == *entry && &r.job.case == case)
                    .collect();
                let Some(first) = runs.first() else {
                    return Ok(Vec::new());
                };
                let models: Vec<ModelLog> = runs
                    .iter()
                    .map(|r| ModelLog {
                        model: &r.job.model,
                        samples: &r.result.samples,
                    })
                    .collect();
                let errors: Vec<ErrorLog> = shared
                    .errors
                    .iter()
                    .filter(|e| e.entry == *entry && &e.case == case)
                    .map(|e| ErrorLog {
                        reference: &e.reference,
                        candidate: &e.candidate,
                        points: &e.points,
                    })
                    .collect();
                let path = case_dir(out, &first.job.manoeuvre_name, case).join(MCAP_FILE);
                mcap_log::write_mcap(&path, &models, &errors)?;
                Ok(vec![path])
            }
            OutputWork::Figure(p) => {
                Ok(figures::render_both(&p.figure, &out.join(FIGURES_DIR), &p.stem)?.to_vec())
            }
        }
    });
    let mut files = Vec::new();
    for r in results {
        files.extend(r?);
    }
    let summary = &run.summary;
    for m in &summary.manoeuvres {
        let path = out.join(&m.name).join(REPORT_FILE);
        output::write_atomic(&path, manoeuvre_markdown(summary, m, "../").as_bytes())?;
        files.push(path);
    }
    let report = out.join(REPORT_FILE);
    output::write_atomic(&report, report_markdown(summary).as_bytes())?;
    files.push(report);
    let summary_path = out.join(SUMMARY_FILE);
    output::write_json(&summary_path, summary)?;
    files.push(summary_path);
    run.timings.outputs_wall_s = started.elapsed().as_secs_f64();
    let timings_path = out.join(TIMINGS_FILE);
    output::write_json(&timings_path, &run.timings)?;
    files.push(timings_path);
    let mut rel: Vec<String> = files
        .iter()
        .map(|p| p.strip_prefix(out).unwrap_or(p).display().to_string())
        .collect();
    rel.sort();
    Ok(Written { files: rel })
}

/// A number with `d` decimals, or a dash.
fn num(x: Option<f64>, d: usize) -> String {
    x.map_or_else(|| "—".to_string(), |x| format!("{x:.d$}"))
}

/// A number in scientific notation with `d` decimals, or a dash.
fn sci(x: Option<f64>, d: usize) -> String {
    x.map_or_else(|| "—".to_string(), |x| format!("{x:.d$e}"))
}

/// Every distinct warning of the suite's runs, "model: warning", in first-seen order.
pub fn suite_warnings(s: &SuiteSummary) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for c in s.manoeuvres.iter().flat_map(|m| &m.cases) {
        for w in &c.warnings {
            let line = format!("{}: {w}", c.model);
            if !out.contains(&line) {
                out.push(line);
            }
        }
    }
    out
}

/// A status with its failure time.
fn status_text(c: &CaseSummary) -> String {
    match c.failure_time_s {
        Some(t) if c.status != STATUS_OK => format!("**{}** at {t:.2} s", c.status),
        _ => c.status.clone(),
    }
}

/// A Markdown table cell (pipes escaped).
fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// The report section of one manoeuvre; `prefix` leads the figure links.
pub fn manoeuvre_markdown(summary: &SuiteSummary, m: &ManoeuvreSummary, prefix: &str) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "## {}\n", m.name);
    let _ = writeln!(o, "File `{}`, {} s.\n", m.file, m.duration_s);
    let _ = writeln!(o, "{}\n", m.description.trim());
    let _ = writeln!(o, "### Runs\n");
    let _ = writeln!(
        o,
        "| case | model | ξ | status | simulated [s] | max \\|φ\\| [deg] | max \\|δ\\| [deg] | final V [m/s] | final ψ̇ [rad/s] | final κ [1/m] | slip energy rear / front [J] | peak \\|λr\\| |"
    );
    let _ = writeln!(
        o,
        "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for c in &m.cases {
        let mt = c.metrics.as_ref();
        let _ = writeln!(
            o,
            "| {} | {} | {:.2} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            c.case,
            c.model,
            c.front_split,
            status_text(c),
            num(mt.map(|x| x.sim_time_s), 2),
            num(mt.map(|x| x.max_abs_roll_rad.to_degrees()), 2),
            num(mt.map(|x| x.max_abs_steer_rad.to_degrees()), 3),
            num(mt.map(|x| x.final_speed_mps), 3),
            num(mt.map(|x| x.final_yaw_rate_radps), 4),
            sci(mt.and_then(|x| x.final_curvature_1pm), 3),
            mt.map_or_else(
                || "—".to_string(),
                |x| format!("{:.1} / {:.1}", x.slip_energy.rear_j, x.slip_energy.front_j)
            ),
            num(mt.map(|x| x.peak_rear_slip.lambda), 5),
        );
    }
    let _ = writeln!(
        o,
        "\nSlip energy per tire: −∫ F·v_slip dt from the tire signals; negative where the tire \
         law's camber thrust pushes along the slip on balance (the sum over both tires is the \
         dissipation). κ: mean path curvature ψ̇/V over the last {CURVATURE_WINDOW_S} s."
    );
    let with_bal: Vec<(&CaseSummary, BalanceStats)> = m
        .cases
        .iter()
        .filter_map(|c| c.metrics.as_ref().and_then(|x| x.balances).map(|b| (c, b)))
        .collect();
    if !with_bal.is_empty() {
        let (t0, t1) = BALANCE_WINDOW_S;
        let _ = writeln!(o, "\n### Newton–Euler balances (eqs. 29–31), {t0}–{t1} s\n");
        let _ = writeln!(
            o,
            "| case | model | mean \\|ΔF\\| [N] | max \\|ΔF\\| [N] | mean \\|ΔM\\| [N m] | max \\|ΔM\\| [N m] | mean ΔP [W] | max \\|ΔP\\| [W] |"
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|");
        for (c, b) in with_bal {
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                c.case,
                c.model,
                sci(Some(b.force_n.mean), 2),
                sci(Some(b.force_n.max), 2),
                sci(Some(b.moment_nm.mean), 2),
                sci(Some(b.moment_nm.max), 2),
                sci(Some(b.power_w.mean), 2),
                sci(Some(b.abs_power_w.max), 2),
            );
        }
    }
    if !m.paper.is_empty() {
        let _ = writeln!(o, "\n### Against the paper\n");
        let _ = writeln!(o, "| quantity | model | ours | paper | kind |");
        let _ = writeln!(o, "|---|---|---:|---:|---|");
        for r in &m.paper {
            let ours = match r.ours {
                Some(x) if x != 0.0 && x.abs() < 1e-2 => sci(Some(x), 2),
                x => num(x, 3),
            };
            let _ = writeln!(
                o,
                "| {} | {} | {} | {} | {} |",
                cell(&r.quantity),
                r.model,
                ours,
                r.paper,
                r.kind
            );
        }
        let _ = writeln!(
            o,
            "\nThe machine is representative, not the paper's (its Tables 4–5 are missing). Rows \
             marked `calibration` are numbers its data were tuned toward within physical ranges \
             (`docs/calibration.md`): agreement there is by construction, not a validation. Rows \
             marked `verification` check the model: the balance residuals should be at or below \
             the paper's (ours use the model's own accelerations)."
        );
    }
    let _ = writeln!(o, "\n### Model against model\n");
    if m.comparisons.is_empty() {
        let _ = writeln!(
            o,
            "Models run: {}. The reference model `{}` did not run, so there are no model-against-model \
             errors; they appear here once it is added to the suite.",
            summary.models.join(", "),
            summary.reference_model
        );
    } else {
        let _ = writeln!(
            o,
            "Errors candidate − reference on the common time base; normalized by the reference's peak.\n"
        );
        let _ = writeln!(
            o,
            "| case | candidate vs reference | roll RMS [deg] | roll max [deg] | roll max / peak | steer RMS [deg] | steer max [deg] | yaw rate RMS [rad/s] | path max / final [m] | heading max [deg] | Fzr RMS [N] | Fzf RMS [N] |"
        );
        let _ = writeln!(
            o,
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
        );
        for c in &m.comparisons {
            match &c.result {
                Ok(x) => {
                    let _ = writeln!(
                        o,
                        "| {} | {} vs {} | {:.3} | {:.3} | {} | {:.4} | {:.4} | {:.4} | {:.2} / {:.2} | {:.2} | {:.2} | {:.2} |",
                        c.case,
                        x.candidate,
                        x.reference,
                        x.roll.rms.to_degrees(),
                        x.roll.max_abs.to_degrees(),
                        num(x.roll.max_normalized, 3),
                        x.steer.rms.to_degrees(),
                        x.steer.max_abs.to_degrees(),
                        x.yaw_rate.rms,
                        x.trajectory.max_distance_m,
                        x.trajectory.final_distance_m,
                        x.trajectory.max_heading_diff_rad.to_degrees(),
                        x.fz_rear.rms,
                        x.fz_front.rms,
                    );
                }
                Err(e) => {
                    let _ = writeln!(o, "| {} | not compared: {} |||||||||||", c.case, cell(e));
                }
            }
        }
        if let Some(f) = &summary.steady_family {
            let _ = writeln!(
                o,
                "\nWhat explains them (steady-turn family table and modes at {} m/s above):\n",
                f.speed_mps
            );
            for c in &m.comparisons {
                let Ok(x) = &c.result else { continue };
                let why = crate::family_report::explain_pair(
                    &x.candidate,
                    &x.reference,
                    &f.rows,
                    &summary.family_modes,
                );
                let _ = writeln!(
                    o,
                    "- {} `{}` vs `{}`: roll RMS {} of the reference's peak; {}.",
                    c.case,
                    x.candidate,
                    x.reference,
                    x.roll
                        .rms_normalized
                        .map_or("—".to_string(), |r| format!("{:.1} %", 100.0 * r)),
                    if why.is_empty() {
                        "—".to_string()
                    } else {
                        why
                    }
                );
            }
        }
    }
    for sw in &m.sweeps {
        let _ = writeln!(
            o,
            "\n### AWD findings, {} (curvature window {}–{} s)\n",
            sw.model, sw.window_t0_s, sw.window_t1_s
        );
        let _ = writeln!(
            o,
            "| case | ξ | status | mean κ [1/m] | handling ratio | slip energy rear [J] | front [J] | total [J] | exact total [J] | peak \\|λr\\| | mean drive torque [N m] |"
        );
        let _ = writeln!(o, "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|");
        for p in &sw.points {
            let _ = writeln!(
                o,
                "| {} | {:.2} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {} | {:.5} | {} |",
                p.label,
                p.front_split,
                p.status,
                sci(p.mean_curvature_1pm, 4),
                num(p.handling_ratio, 4),
                p.slip_energy.rear_j,
                p.slip_energy.front_j,
                p.slip_energy.total_j,
                num(p.slip_energy.exact_total_j, 2),
                p.peak_rear_slip.lambda,
                num(p.mean_drive_torque_nm, 2),
            );
        }
        let _ = writeln!(o);
        for f in &sw.findings {
            let _ = writeln!(o, "- {f}");
        }
        let _ = writeln!(
            o,
            "\nSlip energy per tire is −∫ F·v_slip dt from the tire signals (v_slip,x = −λ V, \
             v_slip,y = −tan α V, V the speed of A); the exact total is the same integral of \
             the symbolic balances' slip power."
        );
    }
    if !m.figures.is_empty() {
        let _ = writeln!(o, "\n### Figures\n");
        for f in &m.figures {
            let _ = writeln!(o, "![{f}]({prefix}{f})\n");
        }
    }
    o
}

/// The whole report: an index, the root locus, then every manoeuvre.
/// Deterministic (no timing).
pub fn report_markdown(s: &SuiteSummary) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "# Comparison workbench: the paper's validation reproduced, and AWD explored\n"
    );
    let _ = writeln!(
        o,
        "Vehicle `{}`. Models: {} (reference for errors: `{}`). Symbolic loads: {:?}.\n",
        s.vehicle_file,
        s.models.join(", "),
        s.reference_model,
        s.symbolic_options.loads
    );
    let _ = writeln!(o, "| manoeuvre | runs | ok | failed |");
    let _ = writeln!(o, "|---|---:|---:|---|");
    for m in &s.manoeuvres {
        let failed: Vec<String> = m
            .cases
            .iter()
            .filter(|c| c.status != STATUS_OK)
            .map(|c| format!("{}/{}: {}", c.case, c.model, status_text(c)))
            .collect();
        let _ = writeln!(
            o,
            "| [{}](#{}) | {} | {} | {} |",
            m.name,
            m.name,
            m.cases.len(),
            m.cases.len() - failed.len(),
            if failed.is_empty() {
                "—".to_string()
            } else {
                cell(&failed.join("; "))
            }
        );
    }
    let warnings = suite_warnings(s);
    if !warnings.is_empty() {
        let _ = writeln!(o, "\n## Warnings\n");
        let _ = writeln!(
            o,
            "Adjustments the models made to the vehicle's data (the runs use the adjusted values):\n"
        );
        for w in &warnings {
            let _ = writeln!(o, "- {}", cell(w));
        }
    }
    if !s.root_locus.is_empty() {
        let _ = writeln!(o, "\n## Root locus of straight running ({SYMBOLIC})\n");
        let speeds: Vec<f64> = {
            let mut v: Vec<f64> = s.root_locus.iter().map(|p| p.speed_mps).collect();
            v.dedup();
            v
        };
        if let (Some(a), Some(b)) = (speeds.first(), speeds.last()) {
            let _ = writeln!(
                o,
                "Weave, wobble and capsize eigenvalues from {a} to {b} m/s.\n"
            );
        }
        for (v, e) in &s.root_locus_failures {
            let _ = writeln!(o, "\n- no trim at {v} m/s: {}", cell(e));
        }
        let unstable: Vec<String> = LOCUS_MODES
            .iter()
            .filter_map(|(mode, name)| {
                let sp: Vec<f64> = s
                    .root_locus
                    .iter()
                    .filter(|p| p.mode == *mode && p.re > 0.0)
                    .map(|p| p.speed_mps)
                    .collect();
                (!sp.is_empty()).then(|| {
                    format!(
                        "{name} unstable at {} of the speeds ({}–{} m/s)",
                        sp.len(),
                        sp[0],
                        sp[sp.len() - 1]
                    )
                })
            })
            .collect();
        let _ = writeln!(
            o,
            "{}\n",
            if unstable.is_empty() {
                "Every weave, wobble and capsize eigenvalue has a negative real part.".to_string()
            } else {
                format!("Unstable: {}.", unstable.join("; "))
            }
        );
        let _ = writeln!(o, "![root locus]({FIGURES_DIR}/root_locus.svg)\n");
    }
    o.push_str(&crate::multibody_locus::markdown(&s.multibody_root_locus));
    if let Some(f) = &s.steady_family {
        o.push_str(&crate::family_report::family_markdown(
            &f.rows,
            f.speed_mps,
            f.yaw_rate_radps,
        ));
    }
    o.push_str(&crate::family_report::modes_markdown(&s.family_modes));
    for m in &s.manoeuvres {
        let _ = writeln!(o);
        o.push_str(&manoeuvre_markdown(s, m, ""));
    }
    o
}

/// A short plain-text table for the terminal: one line per run.
pub fn summary_table(s: &SuiteSummary) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "{:<22} {:<8} {:<10} {:<22} {:>10} {:>10} {:>10}",
        "manoeuvre", "case", "model", "status", "max|φ| deg", "final V", "HR"
    );
    for m in &s.manoeuvres {
        for c in &m.cases {
            let hr = m
                .sweeps
                .iter()
                .filter(|sw| sw.model == c.model)
                .flat_map(|sw| sw.points.iter())
                .find(|p| p.label == c.case)
                .and_then(|p| p.handling_ratio);
            let st = match c.failure_time_s {
                Some(t) if c.status != STATUS_OK => format!("{} at {t:.2} s", c.status),
                _ => c.status.clone(),
            };
            let _ = writeln!(
                o,
                "{:<22} {:<8} {:<10} {:<22} {:>10} {:>10} {:>10}",
                m.name,
                c.case,
                c.model,
                st,
                num(
                    c.metrics.as_ref().map(|x| x.max_abs_roll_rad.to_degrees()),
                    2
                ),
                num(c.metrics.as_ref().map(|x| x.final_speed_mps), 2),
                num(hr, 4),
            );
        }
    }
    for m in &s.manoeuvres {
        for r in &m.paper {
            let _ = writeln!(
                o,
                "paper: {:<16} {:<34} ours {:>12} paper {}",
                m.name,
                r.quantity,
                r.ours
                    .map_or_else(|| "—".to_string(), |x| format!("{x:.4}")),
                r.paper
            );
        }
    }
    o
}

/// Load, run and write the suite of `config` into `out`: what `awd
/// reproduce` and `awd compare` do. `progress(job, t_s)` as in [`Suite::run`].
pub fn reproduce(
    config: SuiteConfig,
    out: &Path,
    progress: &(dyn Fn(usize, f64) + Sync),
) -> Result<(SuiteRun, Written), ReportError> {
    let suite = Suite::load(config)?;
    // Written into a locked staging directory, swapped into place at the end.
    let stage = crate::staging::Staging::begin(out)?;
    let mut run = suite.run(progress);
    let written = write_outputs(&mut run, stage.path())?;
    stage.commit()?;
    Ok((run, written))
}
