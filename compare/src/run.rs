//! Drive a [`Plant`] through a [`Manoeuvre`]: inputs updated at the control
//! rate and held between ticks, samples recorded at the output rate.

use std::time::Instant;

use crate::observation::Observation;
use crate::plant::Inputs;
use interface::{BodyShape, Scene};
use serde::{Deserialize, Serialize};
use symbolic::balance::{self, Balance};
use symbolic::{Model, State};

use crate::plant::controller::Controller;
use crate::plant::controls::Controls;
use crate::plant::{Plant, RunFailure, Status};
use crate::scenario::manoeuvre::Manoeuvre;
use crate::signals::SignalInfo;

/// Status word of a run that reached the end of the manoeuvre.
pub const STATUS_OK: &str = Status::Ok.word();

/// Most samples reserved up front [-]; longer runs grow the buffer as they go.
const MAX_PREALLOCATED_SAMPLES: u64 = 1 << 20;

/// What a run tells as it goes: the plant's shapes and own signals at the
/// start, then each recorded sample with the plant's scene if it has one
/// and its own signals' values (a progress bar, a live view). Any closure
/// of the simulated time [s] is one.
pub trait Observer {
    /// The run starts; the plant's parts look like `shapes`, and each
    /// sample carries the values of `extra_columns` (the plant's own signals).
    fn start(&mut self, shapes: &[BodyShape], extra_columns: &[SignalInfo]) {
        let _ = (shapes, extra_columns);
    }
    /// A sample was recorded, with the plant's scene there and the values
    /// of its own signals (in the order of `start`'s `extra_columns`).
    fn sample(&mut self, sample: &Sample, scene: Option<&Scene>, extras: &[f64]);
}

impl<F: FnMut(f64)> Observer for F {
    fn sample(&mut self, sample: &Sample, _: Option<&Scene>, _: &[f64]) {
        self(sample.t_s)
    }
}

/// One recorded instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time of the control tick, k / control rate [s].
    pub t_s: f64,
    /// What the plant showed at that tick.
    pub observation: Observation,
    /// The inputs held over the interval that ended at this tick: the ones
    /// the observation is under (zero at t = 0) [N m].
    pub inputs: Inputs,
    /// The symbolic state, if the plant has one.
    pub state: Option<State>,
}

/// The outcome of a run: the samples up to the end or the failure.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    /// Samples at the output rate, up to the end or the last tick before a failure.
    pub samples: Vec<Sample>,
    /// The plant's own signals beyond the common observation (name, unit,
    /// meaning), in the order of each row of `extras`.
    pub extra_columns: Vec<SignalInfo>,
    /// Values of those signals, one row per sample (empty without them).
    pub extras: Vec<Vec<f64>>,
    /// Where the parts were, one per sample (empty for a plant that cannot
    /// say, [`Plant::scene`]).
    pub scenes: Vec<Scene>,
    /// What the parts look like ([`Plant::shapes`]).
    pub shapes: Vec<BodyShape>,
    /// [`STATUS_OK`] or the failure's status word (e.g. `capsized`).
    pub status: String,
    /// The failure, if the run stopped early.
    pub failure: Option<RunFailure>,
    /// When the failure happened [s]; `None` when ok.
    pub failure_time_s: Option<f64>,
    /// Simulated time completed [s].
    pub sim_time_s: f64,
    /// Wall-clock time of the run [s].
    pub wall_time_s: f64,
    /// Simulated over wall-clock time [-]; `None` when the wall time is zero.
    pub real_time_factor: Option<f64>,
    /// The drive split used, ξ [-].
    pub front_split: f64,
    /// Adjustments the plant made to the user's data (see [`Plant::warnings`]).
    pub warnings: Vec<String>,
}

/// The serializable summary of a run, as printed and written by `awd`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// [`STATUS_OK`] or the failure's status word.
    pub status: String,
    /// When the failure happened [s]; null when ok.
    pub failure_time_s: Option<f64>,
    /// The failure's explanation; null when ok.
    pub failure_message: Option<String>,
    /// Simulated time completed [s].
    pub sim_time_s: f64,
    /// Wall-clock time of the run [s].
    pub wall_time_s: f64,
    /// Simulated over wall-clock time [-]; null when the wall time is zero.
    pub real_time_factor: Option<f64>,
    /// Number of recorded samples [-].
    pub samples: usize,
    /// The drive split used, ξ [-].
    pub front_split: f64,
    /// Adjustments the model made to the user's data, with the amounts.
    #[serde(default)]
    pub warnings: Vec<String>,
}

impl RunResult {
    /// Whether the run reached the end of the manoeuvre.
    pub fn is_ok(&self) -> bool {
        self.failure.is_none()
    }

    /// The summary, without the samples.
    pub fn summary(&self) -> RunSummary {
        RunSummary {
            status: self.status.clone(),
            failure_time_s: self.failure_time_s,
            failure_message: self.failure.as_ref().map(|f| f.message.clone()),
            sim_time_s: self.sim_time_s,
            wall_time_s: self.wall_time_s,
            real_time_factor: self.real_time_factor,
            samples: self.samples.len(),
            front_split: self.front_split,
            warnings: self.warnings.clone(),
        }
    }
}

/// Run `manoeuvre` on `plant`, which must be at the manoeuvre's initial
/// condition. The drive split is resolved here, once: the manoeuvre's if it
/// sets one, else that of the vehicle the plant was built from
/// ([`Plant::front_split`]).
pub fn run<P: Plant + ?Sized>(plant: &mut P, manoeuvre: &Manoeuvre) -> RunResult {
    run_with_progress(plant, manoeuvre, |_| {})
}

/// [`run`], calling `progress` with the simulated time [s] at every sample.
pub fn run_with_progress<P, F>(plant: &mut P, manoeuvre: &Manoeuvre, mut progress: F) -> RunResult
where
    P: Plant + ?Sized,
    F: FnMut(f64),
{
    run_observed(plant, manoeuvre, &mut progress)
}

/// [`run`], telling `observer` of the start and of every sample.
pub fn run_observed<P>(
    plant: &mut P,
    manoeuvre: &Manoeuvre,
    observer: &mut dyn Observer,
) -> RunResult
where
    P: Plant + ?Sized,
{
    let started = Instant::now();
    let mut controls = Controls::new(manoeuvre, plant.front_split());
    controls.calibrate(manoeuvre, plant.controller_calibration());
    // Asked only of a rider who will hold it: finding it may cost a run.
    if controls.rider().cruises()
        && let Some(cruise) =
            plant.cruise_drive_torque(manoeuvre.initial.speed_mps, controls.front_split())
    {
        controls.start_cruising(cruise);
    }
    drive(plant, manoeuvre, &mut controls, observer, started)
}

/// Drive `plant` (at the manoeuvre's initial condition) with any
/// [`Controller`] over the manoeuvre's duration, at its control and output
/// rates: the manoeuvre gives the timing only, the controller every input
/// (the file's profiles and rider are not used). The run's drive split is the
/// controller's, else the manoeuvre's or the plant's vehicle's.
pub fn run_controller<P, C, F>(
    plant: &mut P,
    manoeuvre: &Manoeuvre,
    controller: &mut C,
    mut progress: F,
) -> RunResult
where
    P: Plant + ?Sized,
    C: Controller + ?Sized,
    F: FnMut(f64),
{
    drive(plant, manoeuvre, controller, &mut progress, Instant::now())
}

/// The loop of every run: observe, record, ask the controller, advance.
fn drive<P, C>(
    plant: &mut P,
    manoeuvre: &Manoeuvre,
    controller: &mut C,
    observer: &mut dyn Observer,
    started: Instant,
) -> RunResult
where
    P: Plant + ?Sized,
    C: Controller + ?Sized,
{
    let shapes = plant.shapes();
    let extra_columns = plant.extra_columns();
    observer.start(&shapes, &extra_columns);
    let steps = manoeuvre.control_steps();
    let every = manoeuvre.output_every();
    let dt = manoeuvre.control_period_s();
    let expected = (steps / every)
        .saturating_add(1)
        .min(MAX_PREALLOCATED_SAMPLES);
    let mut samples = Vec::with_capacity(usize::try_from(expected).unwrap_or(0));
    let mut held = Inputs::default();
    let mut extras = Vec::with_capacity(samples.capacity());
    let mut scenes = Vec::new();
    let mut failure = None;
    let mut completed = 0.0;
    for k in 0..=steps {
        let t = manoeuvre.tick_time_s(k);
        completed = t;
        let obs = plant.observe();
        // The last tick is recorded too, on the output grid or not, so the
        // time series ends at the simulated time.
        let recorded = k % every == 0 || k == steps;
        let (extra, scene) = if recorded {
            (plant.extra_signals(), plant.scene())
        } else {
            (Vec::new(), None)
        };
        if !obs.is_finite()
            || !extra.iter().all(|x| x.is_finite())
            || scene.as_ref().is_some_and(|s| !s.is_finite())
        {
            // Never recorded: no output holds a non-finite number. The
            // plant names the cause where it can.
            failure = Some(non_finite_failure(plant, t));
            break;
        }
        if recorded {
            let sample = Sample {
                t_s: t,
                observation: obs,
                inputs: held,
                state: plant.symbolic_state(),
            };
            observer.sample(&sample, scene.as_ref(), &extra);
            samples.push(sample);
            extras.push(extra);
            scenes.extend(scene);
        }
        if k == 0
            && let Err(f) = plant.check_start()
        {
            failure = Some(f);
            break;
        }
        if k == steps {
            break;
        }
        let inputs = controller.inputs(t, &obs);
        if let Err(f) = plant.advance(&inputs, dt) {
            failure = Some(f);
            break;
        }
        held = inputs;
    }
    let wall_time_s = started.elapsed().as_secs_f64();
    RunResult {
        extra_columns,
        extras,
        samples,
        scenes,
        shapes,
        status: failure
            .as_ref()
            .map_or_else(|| STATUS_OK.to_string(), |f| f.status.word().to_string()),
        failure_time_s: failure.as_ref().map(|f| f.t_s),
        failure,
        sim_time_s: completed,
        wall_time_s,
        real_time_factor: (wall_time_s > 0.0).then(|| completed / wall_time_s),
        front_split: controller
            .front_split()
            .unwrap_or_else(|| manoeuvre.front_split_or(plant.front_split())),
        warnings: plant
            .warnings()
            .into_iter()
            .chain(controller.warnings())
            .collect(),
    }
}

/// The failure of a plant whose observation at `t` [s] is not finite: its
/// own reason if it names one ([`Plant::check_start`]), else `diverged`.
pub fn non_finite_failure<P: Plant + ?Sized>(plant: &P, t: f64) -> RunFailure {
    plant.check_start().err().unwrap_or_else(|| RunFailure {
        status: Status::Diverged,
        t_s: t,
        message: format!(
            "diverged at t = {} s: the plant's observation is not finite",
            vehicle::fmt_value(t)
        ),
    })
}

/// The Newton–Euler balances (eqs. 29–31) at every sample that carries a
/// symbolic state, under the inputs the sample is under; `None` elsewhere.
pub fn balances(model: &Model, samples: &[Sample]) -> Vec<Option<Balance>> {
    samples
        .iter()
        .map(|s| {
            s.state
                .map(|state| balance::evaluate(model, &state, &s.inputs))
        })
        .collect()
}

/// Mean of `f(index, sample)` over the samples with t0_s ≤ t ≤ t1_s [s]
/// where it is defined; `None` when there is none.
pub fn window_mean(
    samples: &[Sample],
    t0_s: f64,
    t1_s: f64,
    f: impl Fn(usize, &Sample) -> Option<f64>,
) -> Option<f64> {
    let (sum, n) = samples
        .iter()
        .enumerate()
        .filter(|(_, s)| s.t_s >= t0_s && s.t_s <= t1_s)
        .filter_map(|(i, s)| f(i, s))
        .fold((0.0, 0usize), |(sum, n), x| (sum + x, n + 1));
    (n > 0).then(|| sum / n as f64)
}
