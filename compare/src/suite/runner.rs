//! Running the suite: [`run_model`] (a catalogue model by name) and
//! [`Suite::run`], every job on rayon's pool, results in job order, then
//! the root loci, the family tables and the per-manoeuvre summaries.

use std::path::PathBuf;
use std::time::Instant;

use symbolic::Model;
use symbolic::balance;
use symbolic::road_friction::FrictionModels;
use vehicle::Vehicle;

use crate::analysis::family_modes::family_modes;
use crate::analysis::multibody_locus::{ModelLocus, multibody_root_locus};
use crate::analysis::root_locus::root_locus;
use crate::catalogue::{self, ModelId, Setup, symbolic_options_for};
use crate::parallel::parallel_map;
use crate::plant::{RunFailure, Status};
use crate::run::RunResult;
use crate::scenario::manoeuvre::Manoeuvre;
use crate::suite::config::{Entry, Job, SuiteConfig};
use crate::suite::error::SuiteError;
use crate::suite::summary::{JobRun, RunTiming, SuiteRun, SuiteSummary, Timings, display_path};
use crate::suite::table::REFERENCE_MODEL;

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

/// Run `manoeuvre` on the catalogue model named `model` with the drive
/// split of `vehicle` unless the manoeuvre sets one; `progress` gets the
/// simulated time [s]. Models are defined in [`ModelId`], built by
/// [`catalogue::run`].
pub fn run_model(
    model: &str,
    vehicle: &Vehicle,
    config: &SuiteConfig,
    manoeuvre: &Manoeuvre,
    progress: &mut dyn FnMut(f64),
) -> Result<RunResult, String> {
    let id = ModelId::from_name(model).map_err(|e| e.to_string())?;
    let setup = Setup {
        thin: config.symbolic_options,
        sim: config.sim,
    };
    catalogue::run(id, vehicle, &setup, manoeuvre, progress).map_err(|e| e.to_string())
}

/// The result of a run that could not start (e.g. the plant could not be built).
fn not_started(m: &Manoeuvre, split: f64, message: String) -> RunResult {
    RunResult {
        extra_columns: Vec::new(),
        extras: Vec::new(),
        samples: Vec::new(),
        scenes: Vec::new(),
        shapes: Vec::new(),
        status: Status::NotStarted.word().to_string(),
        failure: Some(RunFailure {
            status: Status::NotStarted,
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

impl Suite {
    /// Read the vehicle and every manoeuvre file and check the model names:
    /// every error before any work.
    pub fn load(config: SuiteConfig) -> Result<Self, SuiteError> {
        let vehicle = Vehicle::from_file(&config.vehicle_file)?;
        if config.manoeuvre_files.is_empty() {
            return Err(SuiteError::Empty("manoeuvre file"));
        }
        if config.models.is_empty() {
            return Err(SuiteError::Empty("model"));
        }
        for m in &config.models {
            if ModelId::from_name(m).is_err() {
                return Err(SuiteError::UnknownModel {
                    name: m.clone(),
                    known: ModelId::names().iter().map(|s| s.to_string()).collect(),
                });
            }
        }
        let mut entries: Vec<(PathBuf, Entry)> = Vec::new();
        for f in &config.manoeuvre_files {
            let e = Entry::from_file(f)?;
            let name = &e.manoeuvre().name;
            if entries.iter().any(|(_, x)| &x.manoeuvre().name == name) {
                return Err(SuiteError::DuplicateName {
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
        let thin = self.config.symbolic_options;
        let started = Instant::now();
        let runs: Vec<JobRun> = parallel_map(&jobs, |i, job| {
            let mut tick = |t: f64| progress(i, t);
            let result = run_model(
                &job.model,
                &self.vehicle,
                &self.config,
                &job.manoeuvre,
                &mut tick,
            )
            .unwrap_or_else(|msg| not_started(&job.manoeuvre, self.vehicle.drive.front_split, msg));
            // The balances of a symbolic run, under the options and the road
            // friction the run used.
            let job_model = ModelId::from_name(&job.model)
                .ok()
                .and_then(|id| symbolic_options_for(id, thin, &job.manoeuvre))
                .map(|o| model.with_options(o));
            let mut on_road = FrictionModels::default();
            let balances = result
                .samples
                .iter()
                .map(|s| {
                    let jm = job_model.as_ref()?;
                    s.state.map(|st| {
                        let o = &s.observation;
                        let scaled = on_road.get(jm, [o.rear.mu, o.front.mu]);
                        let m = scaled.as_deref().unwrap_or(jm);
                        balance::detail(m, &st, &s.inputs)
                    })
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
        let multibody_root_locus =
            multibody_root_locus(&self.vehicle, &self.config.multibody_root_locus_speeds_mps);
        // The other symbolic models' loci, beside the paper model's in the figure.
        let toroidal_root_locus = if self.config.root_locus_speeds_mps.is_empty() {
            Vec::new()
        } else {
            self.config
                .models
                .iter()
                .filter_map(|m| ModelId::from_name(m).ok())
                .filter(|&id| id != ModelId::Symbolic)
                .filter_map(|id| Some((id, id.symbolic_options(thin)?)))
                .map(|(id, options)| {
                    let (points, failures) = crate::analysis::root_locus::root_locus(
                        &model.with_options(options),
                        &self.config.root_locus_speeds_mps,
                    );
                    ModelLocus {
                        model: id.name().to_string(),
                        points,
                        failures,
                    }
                })
                .collect()
        };
        let root_locus_wall_s = started.elapsed().as_secs_f64();
        let started = Instant::now();
        // Asked for by the configuration, never by a manoeuvre's name alone.
        let steady_family = self.config.family.then(|| self.steady_family()).flatten();
        let family_modes = steady_family
            .as_ref()
            .map_or_else(Vec::new, |f| family_modes(&self.vehicle, thin, f.speed_mps));
        let family_wall_s = started.elapsed().as_secs_f64();
        let started = Instant::now();
        let roll_sweep = if self.config.roll_sweep {
            self.roll_sweep().unwrap_or_default()
        } else {
            Vec::new()
        };
        let roll_sweep_wall_s = started.elapsed().as_secs_f64();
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
            family_wall_s,
            roll_sweep_wall_s,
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
            toroidal_root_locus,
            roll_sweep,
            figures: Vec::new(),
        };
        SuiteRun {
            summary,
            runs,
            errors,
            timings,
        }
    }
}
