//! The commands a range walk runs on one input, through the library paths
//! the `awd` binary and the Python package call: `trim` and `linearize`
//! (symbolic thin and toroidal, `symbolic::trim::solve`,
//! `symbolic::linearize::straight`; multibody equivalent and full,
//! `multibody::modes::straight`) and `simulate` on every model
//! (`compare::single_run::simulate`, the suite's `run_model`).

use std::path::Path;

use compare::analysis::trim_report::TrimReport;
use compare::single_run;
use compare::suite::MODELS;
use compare::{Manoeuvre, RunResult};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options, linearize};
use vehicle::Vehicle;

use super::End;

/// Speed of the trims and linearizations [m/s]: the paper's Sec. VII.
pub const SPEED_MPS: f64 = 15.0;
/// Yaw rate of the trims [rad/s]: the paper's 200 m turn at 15 m/s.
pub const YAW_RATE_RADPS: f64 = 0.075;

/// A named configuration of a model.
pub type Named<T> = (&'static str, fn() -> T);

/// The symbolic tire shapes, named as the commands' `--tire-shape`.
pub const SHAPES: [Named<Options>; 2] =
    [("thin", Options::default), ("toroidal", Options::toroidal)];

/// The multibody configurations, named as `linearize --model multibody`.
pub const MULTIBODY_CONFIGS: [Named<multibody::Config>; 2] = [
    ("multibody_equivalent", multibody::Config::equivalent),
    ("multibody", multibody::Config::default),
];

/// `awd trim` at the Sec. VII turn on the symbolic model of `options`:
/// its report's numbers must be finite (its plausibility warnings may say
/// the data is nonsense; that is not a failure).
pub fn trim(v: &Vehicle, options: Options) -> End {
    let model = Model::new(v, options);
    let target = TrimTarget {
        speed: SPEED_MPS,
        yaw_rate: YAW_RATE_RADPS,
        front_split: v.drive.front_split,
    };
    match solve(&model, &target) {
        Ok(t) => {
            let report = TrimReport::new(&model, &t);
            if super::all_finite(&report) {
                End::Ok
            } else {
                End::Failed(
                    "non_finite".into(),
                    "an ok trim with a non-finite number".into(),
                )
            }
        }
        Err(e @ symbolic::trim::TrimError::Invalid { .. }) => End::Refused(e.to_string()),
        Err(e) => End::Failed("trim_failed".into(), e.to_string()),
    }
}

/// `awd linearize --speeds 15` on the symbolic model of `options`.
pub fn linearize_symbolic(v: &Vehicle, options: Options) -> End {
    let model = Model::new(v, options);
    match linearize::straight(&model, SPEED_MPS) {
        Ok(l) if l.eigen.iter().all(|e| e.re.is_finite() && e.im.is_finite()) => End::Ok,
        Ok(_) => End::Failed("non_finite".into(), "a non-finite eigenvalue".into()),
        Err(e) => End::Failed("linearize_failed".into(), e.to_string()),
    }
}

/// `awd linearize --model multibody [--equivalent] --speeds 15`; a machine
/// that cannot be built is a refusal (exit 1), a failed analysis a failure.
pub fn linearize_multibody(v: &Vehicle, config: &multibody::Config) -> End {
    if let Err(e) = multibody::modes::check_start(v, config, SPEED_MPS) {
        return End::Refused(format!("cannot build the multibody machine: {e}"));
    }
    match multibody::modes::straight(v, config, SPEED_MPS) {
        Ok(l) if l.eigen.iter().all(|e| e.re.is_finite() && e.im.is_finite()) => End::Ok,
        Ok(_) => End::Failed("non_finite".into(), "a non-finite eigenvalue".into()),
        Err(e) => End::Failed("linearize_failed".into(), e.to_string()),
    }
}

/// Whether every recorded number of a run is finite, failed or not: no
/// CSV may hold NaN (issue 24, item 2).
pub fn run_is_finite(r: &RunResult) -> bool {
    r.samples.iter().all(|s| {
        let i = &s.inputs;
        s.t_s.is_finite()
            && s.observation.is_finite()
            && [i.tau_steer, i.tau_front, i.tau_rear]
                .iter()
                .all(|x| x.is_finite())
    }) && r.extras.iter().flatten().all(|x| x.is_finite())
}

/// `awd simulate --model MODEL` of `m` on `v`: a refusal before the run,
/// or the run's status.
pub fn simulate(v: &Vehicle, m: &Manoeuvre, model: &str) -> End {
    match single_run::simulate(v, Path::new("walk.toml"), m, model) {
        Err(e) => End::Refused(e.to_string()),
        Ok(run) if !run_is_finite(&run.result) => End::Failed(
            "non_finite".into(),
            format!("a `{}` run recorded a non-finite number", run.result.status),
        ),
        Ok(run) if run.result.status == "not_started" => {
            End::Refused(run.result.failure.map(|f| f.message).unwrap_or_default())
        }
        Ok(run) => match run.result.failure {
            None => End::Ok,
            Some(f) => End::Failed(f.status.word().to_string(), f.message),
        },
    }
}

/// Every model's simulate command: (name, end).
pub fn simulate_all(v: &Vehicle, m: &Manoeuvre, models: &[&'static str]) -> Vec<(String, End)> {
    models
        .iter()
        .map(|model| (format!("simulate {model}"), simulate(v, m, model)))
        .collect()
}

/// The names of every model of the suite.
pub fn all_models() -> Vec<&'static str> {
    MODELS.to_vec()
}
