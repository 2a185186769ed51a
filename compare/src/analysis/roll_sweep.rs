//! Where the paper's width stand-in stops (issue 19, item 3): the steady
//! turn at the suite's speed with the yaw rate rising until the point-mass
//! lean atan(V ψ̇ / g) goes from 5° to 45°, on the thin disc, the thin disc
//! with the stand-in (qsx2 = ρ/R), the toroidal model and the full machine;
//! each one's roll and steer error against the full machine.
//!
//! The symbolic rows are exact trims, the full machine's the steady state of
//! the closed-loop steady-turn manoeuvre at that yaw rate, as in the family
//! table ([`crate::analysis::steady_family`]), held by the cascaded rider
//! ([`crate::scenario::cascade`]): the paper's yaw-rate PI does not hold
//! the turns above 25°, which each point records as the least stable
//! closed-loop pole of both riders on the linearized toroidal model
//! ([`crate::analysis::closed_loop`]).

use serde::{Deserialize, Serialize};
use symbolic::Options;
use vehicle::Vehicle;

use crate::analysis::closed_loop::{SlowestPole, slowest_poles};
use crate::analysis::steady_family::{FamilyRow, multibody_run, operating_point, symbolic_row};
use crate::analysis::sweep_diagnosis::{LossDiagnosis, diagnose, trim_friction_use};
use crate::catalogue::{Engine, ModelId};
use crate::scenario::cascade::CascadeLoop;
use crate::scenario::manoeuvre::Manoeuvre;
use crate::scenario::profile::Profile;

/// The point-mass leans of the sweep [deg].
pub const SWEEP_LEANS_DEG: [f64; 9] = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0];

/// The models of the sweep, the reference (the full machine) last.
pub const SWEEP_MODELS: [ModelId; 4] = [
    ModelId::Symbolic,
    ModelId::SymbolicThinMx,
    ModelId::SymbolicToroidal,
    ModelId::Multibody,
];

/// Start of the full machine's yaw-rate ramp [s] (the steady turn's).
pub const RAMP_START_S: f64 = 1.0;
/// Duration of the full machine's yaw-rate ramp [s]: ten seconds, so that
/// the largest turn (ψ̇ = 0.65 rad/s at 45°, 15 m/s) is entered at a rate a
/// rider's PI loop follows without overshooting the grip.
pub const RAMP_DURATION_S: f64 = 10.0;

/// One lean of the sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// Point-mass lean atan(V ψ̇ / g) [deg].
    pub lean_deg: f64,
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Yaw rate V⁻¹ g tan(lean) [rad/s].
    pub yaw_rate_radps: f64,
    /// One row per [`SWEEP_MODELS`] member, in that order.
    pub rows: Vec<FamilyRow>,
    /// Why the full machine's row failed, measured
    /// ([`crate::analysis::sweep_diagnosis`]); `None` when it is `ok`.
    #[serde(default)]
    pub diagnosis: Option<LossDiagnosis>,
    /// The least stable closed-loop pole of the paper's rider (speed and
    /// yaw-rate PI) on the linearized toroidal model at this turn; `None`
    /// when it did not trim.
    #[serde(default)]
    pub paper_rider_pole: Option<SlowestPole>,
    /// The same for the cascaded rider that holds the full machine's turn.
    #[serde(default)]
    pub cascaded_rider_pole: Option<SlowestPole>,
}

impl SweepPoint {
    /// The row of `model`, when it is `ok`.
    pub fn ok_row(&self, model: ModelId) -> Option<&FamilyRow> {
        self.rows
            .iter()
            .find(|r| r.model == model.name() && r.status == crate::run::STATUS_OK)
    }

    /// `f` of `model`'s row minus `f` of the full machine's, when both are
    /// `ok` [unit of f].
    pub fn error(&self, model: ModelId, f: impl Fn(&FamilyRow) -> Option<f64>) -> Option<f64> {
        Some(f(self.ok_row(model)?)? - f(self.ok_row(ModelId::Multibody)?)?)
    }
}

/// The steady turn `steady_turn` at yaw rate `yaw_rate` [rad/s], its
/// yaw-rate target ramped over [`RAMP_DURATION_S`].
pub fn turn_at(steady_turn: &Manoeuvre, yaw_rate: f64) -> Manoeuvre {
    let mut m = steady_turn.clone();
    if let Some(y) = m.rider.yaw_rate.as_mut() {
        y.target = Profile::Ramp {
            t0_s: RAMP_START_S,
            t1_s: RAMP_START_S + RAMP_DURATION_S,
            from: 0.0,
            to: yaw_rate,
        };
    }
    m
}

/// [`turn_at`] held by the cascaded rider with the designed gains
/// ([`CascadeLoop::designed`]) instead of the paper's yaw-rate PI: the same
/// yaw-rate ramp, the same speed loop.
pub fn cascaded_turn_at(steady_turn: &Manoeuvre, yaw_rate: f64) -> Manoeuvre {
    let mut m = turn_at(steady_turn, yaw_rate);
    if let Some(y) = m.rider.yaw_rate.take() {
        m.rider.cascade = Some(CascadeLoop::designed(y.target));
    }
    m
}

/// The sweep for `vehicle` at the speed of the closed-loop steady-turn
/// manoeuvre `steady_turn`; `thin` are the suite's options of the paper's
/// model. Points in [`SWEEP_LEANS_DEG`] order, every (lean, model) pair
/// computed in parallel; `None` if the manoeuvre has no speed or yaw-rate
/// loop.
pub fn roll_sweep(
    vehicle: &Vehicle,
    steady_turn: &Manoeuvre,
    thin: Options,
) -> Option<Vec<SweepPoint>> {
    use rayon::prelude::*;
    let (speed, _) = operating_point(steady_turn)?;
    let yaw = |lean: f64| vehicle.gravity * lean.to_radians().tan() / speed;
    let jobs: Vec<(usize, ModelId)> = (0..SWEEP_LEANS_DEG.len())
        .flat_map(|i| SWEEP_MODELS.map(|m| (i, m)))
        .collect();
    let rows: Vec<(FamilyRow, Option<LossDiagnosis>)> = jobs
        .par_iter()
        .map(|&(i, member)| {
            let yaw_rate = yaw(SWEEP_LEANS_DEG[i]);
            match member.engine(thin) {
                Engine::Symbolic(o) => (symbolic_row(vehicle, member, o, (speed, yaw_rate)), None),
                Engine::Multibody(c) => {
                    let (row, run) = multibody_run(
                        vehicle,
                        member,
                        &c,
                        &cascaded_turn_at(steady_turn, yaw_rate),
                    );
                    let failed = row.status != crate::run::STATUS_OK;
                    let diagnosis = run
                        .filter(|_| failed)
                        .map(|r| diagnose(&r, steady_friction_use(vehicle, thin, speed, yaw_rate)));
                    (row, diagnosis)
                }
            }
        })
        .collect();
    let poles = |m: &Manoeuvre| -> Vec<Option<SlowestPole>> {
        let Some(o) = ModelId::SymbolicToroidal.symbolic_options(thin) else {
            return vec![None; SWEEP_LEANS_DEG.len()];
        };
        let model = symbolic::Model::new(vehicle, o);
        slowest_poles(
            &model,
            &m.rider,
            speed,
            &SWEEP_LEANS_DEG,
            m.control_period_s(),
        )
        .into_iter()
        .map(Result::ok)
        .collect()
    };
    let paper = poles(steady_turn);
    let cascaded = poles(&cascaded_turn_at(steady_turn, 0.0));
    let mut rows = rows.into_iter();
    Some(
        SWEEP_LEANS_DEG
            .iter()
            .enumerate()
            .map(|(i, &lean_deg)| {
                let (rows, diagnoses): (Vec<_>, Vec<_>) =
                    rows.by_ref().take(SWEEP_MODELS.len()).unzip();
                SweepPoint {
                    lean_deg,
                    speed_mps: speed,
                    yaw_rate_radps: yaw(lean_deg),
                    rows,
                    diagnosis: diagnoses.into_iter().flatten().next(),
                    paper_rider_pole: paper[i],
                    cascaded_rider_pole: cascaded[i],
                }
            })
            .collect(),
    )
}

/// The friction use of the toroidal trim at (speed, yaw rate), the steady
/// turn the full machine was asked to hold; `None` if it does not trim.
fn steady_friction_use(vehicle: &Vehicle, thin: Options, speed: f64, yaw_rate: f64) -> Option<f64> {
    let options = ModelId::SymbolicToroidal.symbolic_options(thin)?;
    let model = symbolic::Model::new(vehicle, options);
    let target = symbolic::trim::TrimTarget {
        speed,
        yaw_rate,
        front_split: vehicle.drive.front_split,
    };
    let trim = symbolic::trim::solve(&model, &target).ok()?;
    Some(trim_friction_use(vehicle, &trim))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::steady_family::Steady;

    fn row(model: ModelId, roll: f64, status: &str) -> FamilyRow {
        let s = Some(Steady {
            mean: roll,
            spread: 0.0,
        });
        FamilyRow {
            model: model.name().to_string(),
            physics: String::new(),
            method: String::new(),
            roll_rad: s,
            steer_rad: s,
            steer_torque_nm: None,
            drive_power_w: None,
            yaw_rate_radps: None,
            speed_mps: None,
            status: status.to_string(),
        }
    }

    /// Reference: the definition Δ = model − full machine. Bug caught: the
    /// error taken the other way round, against the wrong row, or a failed
    /// row's placeholder numbers entering the table.
    #[test]
    fn errors_are_model_minus_full_machine_and_only_between_ok_rows() {
        let p = SweepPoint {
            lean_deg: 5.0,
            speed_mps: 15.0,
            yaw_rate_radps: 0.05,
            rows: vec![
                row(ModelId::Symbolic, 0.08, crate::run::STATUS_OK),
                row(ModelId::SymbolicThinMx, 0.10, crate::run::STATUS_OK),
                row(ModelId::SymbolicToroidal, 0.2, "trim failed: x"),
                row(ModelId::Multibody, 0.11, crate::run::STATUS_OK),
            ],
            diagnosis: None,
            paper_rider_pole: None,
            cascaded_rider_pole: None,
        };
        let roll = |r: &FamilyRow| r.roll_rad.map(|s| s.mean);
        assert_eq!(p.error(ModelId::Symbolic, roll), Some(0.08 - 0.11));
        assert_eq!(p.error(ModelId::SymbolicThinMx, roll), Some(0.10 - 0.11));
        assert_eq!(p.error(ModelId::SymbolicToroidal, roll), None);
        let mut q = p.clone();
        q.rows[3].status = "tire_lost".to_string();
        assert_eq!(q.error(ModelId::Symbolic, roll), None);
    }
}
