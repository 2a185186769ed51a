//! The numbers of one run: extremes, final values, loads, slip energy,
//! peak slips and the balance residuals over the paper's window.

use serde::{Deserialize, Serialize};
use symbolic::balance::BalanceDetail;

use crate::analysis::awd::{self, PeakSlip, SlipEnergy};
use crate::analysis::comparison;
use crate::run::{RunResult, Sample};
use crate::scenario::manoeuvre::Manoeuvre;
use crate::scenario::profile::Profile;
use crate::scenario::sweep::DEFAULT_WINDOW_S;

/// Window of the balance statistics, the paper's 15–25 s [s].
pub const BALANCE_WINDOW_S: (f64, f64) = (15.0, 25.0);
/// Length of the window, ending at the end of the run, over which the
/// final path curvature of a run is averaged [s].
pub const CURVATURE_WINDOW_S: f64 = DEFAULT_WINDOW_S;
/// The paper's Fig. 7 loads: rear from, rear to, front from, front to [N].
pub const PAPER_FIG7_LOADS_N: [f64; 4] = [1430.0, 1500.0, 1000.0, 935.0];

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
/// The exact slip powers of a run, if every sample has balances [W].
pub fn exact_slip(balances: &[Option<BalanceDetail>]) -> Option<Vec<f64>> {
    balances
        .iter()
        .map(|b| b.map(|d| d.slip_power_w))
        .collect::<Option<Vec<f64>>>()
        .filter(|v| !v.is_empty())
}

/// Mean and max of `f` over the samples in [`BALANCE_WINDOW_S`] where defined.
fn window_stat(
    result: &RunResult,
    f: impl Fn(usize, &Sample) -> Option<f64>,
) -> Option<WindowStat> {
    let (t0, t1) = BALANCE_WINDOW_S;
    let v: Vec<f64> = result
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

/// The metrics of a run with at least one sample; `details` are the
/// balances at each sample with a symbolic state.
pub fn metrics(result: &RunResult, details: &[Option<BalanceDetail>]) -> Option<RunMetrics> {
    let s = &result.samples;
    let last = s.last()?;
    let first = s.first()?;
    let max_abs = |f: &dyn Fn(&Sample) -> f64| s.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
    let load = |f: &dyn Fn(&Sample) -> f64| LoadStat {
        initial_n: f(first),
        final_n: f(last),
        min_n: s.iter().map(f).fold(f64::INFINITY, f64::min),
        max_n: s.iter().map(f).fold(f64::NEG_INFINITY, f64::max),
    };
    let bal = |i: usize| details.get(i).copied().flatten();
    let balances = (|| {
        Some(BalanceStats {
            force_n: window_stat(result, |i, _| bal(i).map(|b| b.balance.force_n))?,
            moment_nm: window_stat(result, |i, _| bal(i).map(|b| b.balance.moment_nm))?,
            power_w: window_stat(result, |i, _| bal(i).map(|b| b.balance.power_w))?,
            abs_power_w: window_stat(result, |i, _| bal(i).map(|b| b.balance.power_w.abs()))?,
        })
    })();
    let exact = exact_slip(details);
    Some(RunMetrics {
        sim_time_s: result.sim_time_s,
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
        window_steer_rad: window_stat(result, |_, x| Some(x.observation.steer)).map(|w| w.mean),
        window_drive_power_w: window_stat(result, |_, x| Some(x.observation.drive_power))
            .map(|w| w.mean),
    })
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
pub fn at_time(s: &[Sample], t: f64, f: impl Fn(&Sample) -> f64) -> Option<f64> {
    let (first, last) = (s.first()?, s.last()?);
    if t < first.t_s || t > last.t_s {
        return None;
    }
    let ts: Vec<f64> = s.iter().map(|x| x.t_s).collect();
    let vs: Vec<f64> = s.iter().map(f).collect();
    Some(comparison::interpolate(&ts, &vs, t))
}
