//! The paper's Sec. VII verification: a steady turn at 15 m/s and
//! 0.075 rad/s, as a trim and as a 30 s closed-loop run with the two PI
//! loops, with the Newton–Euler balances (eqs. 29–31) averaged over 15–25 s,
//! placed next to the values the paper reports.

use std::fmt::Write as _;

use serde::{Deserialize, Serialize};
use symbolic::Model;
use symbolic::balance::Balance;
use symbolic::sim::SimConfig;
use symbolic::trim::{self, TrimError, TrimTarget};

use crate::analysis::trim_report::TrimReport;
use crate::plant::symbolic_plant::symbolic_plant;
use crate::run::{self, RunResult, RunSummary, Sample};
use crate::scenario::manoeuvre::Manoeuvre;
use crate::text_table::TextTable;

/// The manoeuvre of the closed-loop run, relative to the repository root.
pub const MANOEUVRE_FILE: &str = "fixtures/manoeuvres/steady_turn.toml";
/// Sub-directory of the output directory holding the run's time series.
pub const RUN_DIR: &str = "steady_turn";
/// File name of the Markdown report in the output directory.
pub const REPORT_FILE: &str = "report.md";
/// The model the verification runs: the paper's, named as the catalogue
/// names it (`ModelId::Symbolic`; a test holds the two equal).
pub const VERIFIED_MODEL: &str = "symbolic";
/// Speed of the paper's steady turn [m/s].
pub const TRIM_SPEED_MPS: f64 = 15.0;
/// Yaw rate of the paper's steady turn [rad/s].
pub const TRIM_YAW_RATE_RADPS: f64 = 0.075;
/// Start of the averaging window, as in the paper's ΔP mean [s].
pub const WINDOW_START_S: f64 = 15.0;
/// End of the averaging window [s].
pub const WINDOW_END_S: f64 = 25.0;

/// What the paper reports for the steady turn (Sec. VII, Fig. 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PaperValues {
    /// Speed [m/s].
    pub speed_mps: f64,
    /// Yaw rate [rad/s].
    pub yaw_rate_radps: f64,
    /// Turn radius [m].
    pub radius_m: f64,
    /// Steering angle δ [deg].
    pub steer_deg: f64,
    /// Traction power [W].
    pub traction_power_w: f64,
    /// |ΔF| at steady state [N].
    pub force_residual_n: f64,
    /// |ΔM| at steady state [N m].
    pub moment_residual_nm: f64,
    /// Mean ΔP between 15 and 25 s [W].
    pub power_residual_w: f64,
}

/// The paper's numbers.
pub const PAPER: PaperValues = PaperValues {
    speed_mps: 15.0,
    yaw_rate_radps: 0.075,
    radius_m: 200.0,
    steer_deg: 0.53,
    traction_power_w: 1446.0,
    force_residual_n: 0.4,
    moment_residual_nm: 0.3,
    power_residual_w: 0.32,
};

/// Mean, least and greatest value of a signal over a window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stat {
    /// Mean [signal unit].
    pub mean: f64,
    /// Least value [signal unit].
    pub min: f64,
    /// Greatest value [signal unit].
    pub max: f64,
}

/// The statistics of `f(index, sample)` over the samples with
/// t0_s ≤ t ≤ t1_s [s] where it is defined; `None` when there is none.
pub fn window_stat(
    samples: &[Sample],
    t0_s: f64,
    t1_s: f64,
    f: impl Fn(usize, &Sample) -> Option<f64>,
) -> Option<Stat> {
    let mean = run::window_mean(samples, t0_s, t1_s, &f)?;
    let (min, max) = samples
        .iter()
        .enumerate()
        .filter(|(_, s)| s.t_s >= t0_s && s.t_s <= t1_s)
        .filter_map(|(i, s)| f(i, s))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    Some(Stat { mean, min, max })
}

/// Statistics of the run over [t0_s, t1_s]; `None` where no sample has the
/// value (e.g. the run failed before the window).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WindowStats {
    /// Window start [s].
    pub t0_s: f64,
    /// Window end [s].
    pub t1_s: f64,
    /// Samples in the window [-].
    pub samples: usize,
    /// |ΔF| [N].
    pub force_n: Option<Stat>,
    /// |ΔM| [N m].
    pub moment_nm: Option<Stat>,
    /// ΔP [W].
    pub power_w: Option<Stat>,
    /// |ΔP| [W].
    pub abs_power_w: Option<Stat>,
    /// Horizontal speed [m/s].
    pub speed_mps: Option<Stat>,
    /// Yaw rate [rad/s].
    pub yaw_rate_radps: Option<Stat>,
    /// Mean speed over mean yaw rate [m].
    pub radius_m: Option<f64>,
    /// Roll [deg].
    pub roll_deg: Option<Stat>,
    /// Steer [deg].
    pub steer_deg: Option<Stat>,
    /// Steering torque [N m].
    pub steer_torque_nm: Option<Stat>,
    /// Drive (traction) power [W].
    pub drive_power_w: Option<Stat>,
}

/// Statistics of the signals and balances over [t0_s, t1_s] [s];
/// `balances` has one entry per sample.
pub fn window_stats(
    samples: &[Sample],
    balances: &[Option<Balance>],
    t0_s: f64,
    t1_s: f64,
) -> WindowStats {
    let stat = |f: &dyn Fn(usize, &Sample) -> Option<f64>| window_stat(samples, t0_s, t1_s, f);
    let bal = |i: usize| balances.get(i).copied().flatten();
    let speed = stat(&|_, s| Some(s.observation.speed));
    let yaw_rate = stat(&|_, s| Some(s.observation.yaw_rate));
    WindowStats {
        t0_s,
        t1_s,
        samples: samples
            .iter()
            .filter(|s| s.t_s >= t0_s && s.t_s <= t1_s)
            .count(),
        force_n: stat(&|i, _| bal(i).map(|b| b.force_n)),
        moment_nm: stat(&|i, _| bal(i).map(|b| b.moment_nm)),
        power_w: stat(&|i, _| bal(i).map(|b| b.power_w)),
        abs_power_w: stat(&|i, _| bal(i).map(|b| b.power_w.abs())),
        speed_mps: speed,
        yaw_rate_radps: yaw_rate,
        radius_m: speed.zip(yaw_rate).map(|(v, r)| v.mean / r.mean),
        roll_deg: stat(&|_, s| Some(s.observation.roll.to_degrees())),
        steer_deg: stat(&|_, s| Some(s.observation.steer.to_degrees())),
        steer_torque_nm: stat(&|_, s| Some(s.inputs.tau_steer)),
        drive_power_w: stat(&|_, s| Some(s.observation.drive_power)),
    }
}

/// Everything the verification computed.
#[derive(Debug, Clone, PartialEq)]
pub struct Verification {
    /// The trim at the paper's speed and yaw rate.
    pub trim: TrimReport,
    /// The closed-loop run.
    pub run: RunResult,
    /// Balances at every sample of the run.
    pub balances: Vec<Option<Balance>>,
    /// Statistics of the run over the window.
    pub window: WindowStats,
}

/// The serializable summary written to `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SteadyTurnSummary {
    /// The vehicle file used.
    pub vehicle_file: String,
    /// The manoeuvre file used.
    pub manoeuvre_file: String,
    /// The manoeuvre as parsed.
    pub manoeuvre: Manoeuvre,
    /// The trim.
    pub trim: TrimReport,
    /// The run's status and timing.
    pub run: RunSummary,
    /// The run's statistics over the window.
    pub window: WindowStats,
    /// The paper's values.
    pub paper: PaperValues,
}

/// Solve the trim and run the closed-loop manoeuvre on the symbolic model,
/// evaluating the balances at every sample; `progress` gets the simulated
/// time [s]. The trim uses the manoeuvre's drive split if it has one.
pub fn verify(
    model: &Model,
    manoeuvre: &Manoeuvre,
    config: SimConfig,
    progress: impl FnMut(f64),
) -> Result<Verification, TrimError> {
    let split = manoeuvre.front_split_or(model.vehicle().drive.front_split);
    let target = TrimTarget {
        speed: TRIM_SPEED_MPS,
        yaw_rate: TRIM_YAW_RATE_RADPS,
        front_split: split,
    };
    let trim = TrimReport::new(model, &trim::solve(model, &target)?);
    let mut plant = symbolic_plant(model, &manoeuvre.initial, config);
    let result = run::run_with_progress(&mut plant, manoeuvre, progress);
    let balances = run::balances(model, &result.samples);
    let window = window_stats(&result.samples, &balances, WINDOW_START_S, WINDOW_END_S);
    Ok(Verification {
        trim,
        run: result,
        balances,
        window,
    })
}

impl Verification {
    /// The summary, naming the input files.
    pub fn summary(
        &self,
        vehicle_file: &str,
        manoeuvre_file: &str,
        manoeuvre: &Manoeuvre,
    ) -> SteadyTurnSummary {
        SteadyTurnSummary {
            vehicle_file: vehicle_file.to_string(),
            manoeuvre_file: manoeuvre_file.to_string(),
            manoeuvre: manoeuvre.clone(),
            trim: self.trim.clone(),
            run: self.run.summary(),
            window: self.window,
            paper: PAPER,
        }
    }
}

/// How a quantity is printed.
#[derive(Clone, Copy)]
enum Fmt {
    /// Fixed, with this many decimals.
    Fixed(usize),
    /// Scientific, with this many decimals (residuals near round-off).
    Sci(usize),
}

/// A value in format `f`, or a dash when absent.
fn num(x: Option<f64>, f: Fmt) -> String {
    match (x, f) {
        (None, _) => "—".to_string(),
        (Some(x), Fmt::Fixed(d)) => format!("{x:.d$}"),
        (Some(x), Fmt::Sci(d)) => format!("{x:.d$e}"),
    }
}

/// A paper value as the paper states it, or a dash.
fn as_stated(x: Option<f64>) -> String {
    x.map_or_else(|| "—".to_string(), |x| format!("{x}"))
}

/// A window range as "min … max", or a dash.
fn range(x: Option<Stat>, f: Fmt) -> String {
    x.map_or_else(
        || "—".to_string(),
        |s| format!("{} … {}", num(Some(s.min), f), num(Some(s.max), f)),
    )
}

/// One comparison row: quantity, trim, run mean, run range, paper.
struct Row {
    /// Quantity and unit; `|` stands for a norm.
    quantity: &'static str,
    cells: [String; 4],
}

/// The comparison rows, shared by the report and the terminal table.
fn rows(s: &SteadyTurnSummary) -> Vec<Row> {
    let (t, w, p) = (&s.trim, &s.window, &s.paper);
    let row = |quantity, trim: Option<f64>, run: Option<Stat>, paper: Option<f64>, f| Row {
        quantity,
        cells: [
            num(trim, f),
            num(run.map(|r| r.mean), f),
            range(run, f),
            as_stated(paper),
        ],
    };
    let (f1, f3, f4, sci) = (Fmt::Fixed(1), Fmt::Fixed(3), Fmt::Fixed(4), Fmt::Sci(2));
    vec![
        row(
            "speed [m/s]",
            Some(t.speed_mps),
            w.speed_mps,
            Some(p.speed_mps),
            f3,
        ),
        row(
            "yaw rate [rad/s]",
            Some(t.yaw_rate_radps),
            w.yaw_rate_radps,
            Some(p.yaw_rate_radps),
            f4,
        ),
        Row {
            quantity: "radius [m]",
            cells: [
                num(Some(t.radius_m), f1),
                num(w.radius_m, f1),
                "—".to_string(),
                as_stated(Some(p.radius_m)),
            ],
        },
        row(
            "steer [deg]",
            Some(t.steer_deg),
            w.steer_deg,
            Some(p.steer_deg),
            f3,
        ),
        row("roll [deg]", Some(t.roll_deg), w.roll_deg, None, f3),
        row(
            "steering torque [N m]",
            Some(t.steer_torque_nm),
            w.steer_torque_nm,
            None,
            f3,
        ),
        row(
            "traction power [W]",
            Some(t.drive_power_w),
            w.drive_power_w,
            Some(p.traction_power_w),
            f1,
        ),
        row(
            "|ΔF| [N]",
            Some(t.balance.force_n),
            w.force_n,
            Some(p.force_residual_n),
            sci,
        ),
        row(
            "|ΔM| [N m]",
            Some(t.balance.moment_nm),
            w.moment_nm,
            Some(p.moment_residual_nm),
            sci,
        ),
        row(
            "ΔP [W]",
            Some(t.balance.power_w),
            w.power_w,
            Some(p.power_residual_w),
            sci,
        ),
        row(
            "|ΔP| [W]",
            Some(t.balance.power_w.abs()),
            w.abs_power_w,
            None,
            sci,
        ),
    ]
}

/// Header of the comparison columns.
const COLUMNS: [&str; 5] = ["quantity", "trim", "run mean", "run min … max", "paper"];

/// The Markdown report: ours next to the paper's. Deterministic (no timing).
pub fn report_markdown(s: &SteadyTurnSummary) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# Steady-turn verification (paper Sec. VII)\n");
    let _ = writeln!(
        out,
        "Vehicle `{}`; closed-loop run `{}` ({} s, speed and yaw-rate PI loops). \
         Trim at {} m/s and {} rad/s; run statistics over {}–{} s ({} samples). \
         Run status: **{}**{}.\n",
        s.vehicle_file,
        s.manoeuvre_file,
        s.manoeuvre.duration_s,
        s.trim.speed_mps,
        s.trim.yaw_rate_radps,
        s.window.t0_s,
        s.window.t1_s,
        s.window.samples,
        s.run.status,
        s.run
            .failure_time_s
            .map_or_else(String::new, |t| format!(" at t = {t} s")),
    );
    let _ = writeln!(out, "| {} |", COLUMNS.join(" | "));
    let _ = writeln!(out, "|---|---:|---:|---:|---:|");
    for r in rows(s) {
        let _ = writeln!(
            out,
            "| {} | {} |",
            r.quantity.replace('|', "\\|"),
            r.cells.join(" | ")
        );
    }
    let _ = writeln!(
        out,
        "\nBalances are the Newton–Euler residuals of eqs. (29)–(31), evaluated at every \
         output sample with the model's accelerations. The vehicle's parameters are \
         representative, not the paper's (its Tables 4–5 are missing), so the figures \
         are expected to be close to the paper's, not equal; the residuals should be at \
         or below the paper's. A wide min … max range means the run is not yet steady \
         in the window."
    );
    out
}

/// A short plain-text table for the terminal, columns aligned, its title
/// naming the model the verification runs (the paper's, `symbolic`).
pub fn summary_table(s: &SteadyTurnSummary) -> String {
    let mut t = TextTable::new(&COLUMNS, &[1, 2, 3, 4]);
    for r in rows(s) {
        let [a, b, c, d] = &r.cells;
        t.row(&[r.quantity, a, b, c, d]);
    }
    let mut out = format!("steady-turn verification, model {VERIFIED_MODEL}, against the paper\n");
    out.push_str(&t.plain());
    let _ = writeln!(out, "run status: {}", s.run.status);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::observation::{Observation, WheelSignals};
    use crate::plant::Inputs;
    use crate::run::RunSummary;
    use symbolic::State;

    fn sample(t: f64, speed: f64, yaw_rate: f64) -> Sample {
        let w = WheelSignals::default();
        let observation = Observation {
            t,
            x: 0.0,
            y: 0.0,
            yaw: 0.0,
            roll: 0.0,
            steer: 0.0,
            speed,
            u: speed,
            v: 0.0,
            yaw_rate,
            roll_rate: 0.0,
            steer_rate: 0.0,
            rear: w,
            front: w,
            drive_power: 100.0 * t,
        };
        let state: Option<State> = None;
        Sample {
            t_s: t,
            observation,
            inputs: Inputs::default(),
            state,
        }
    }

    #[test]
    fn window_stats_cover_the_window_only() {
        let samples: Vec<Sample> = (0..=30)
            .map(|k| sample(k as f64, 15.0 + k as f64, 0.5))
            .collect();
        let balances: Vec<Option<Balance>> = samples
            .iter()
            .map(|s| {
                (s.t_s >= 20.0).then_some(Balance {
                    force_n: s.t_s,
                    moment_nm: 1.0,
                    power_w: -2.0,
                })
            })
            .collect();
        let w = window_stats(&samples, &balances, 15.0, 25.0);
        assert_eq!(w.samples, 11);
        let speed = w.speed_mps.unwrap();
        assert_eq!((speed.mean, speed.min, speed.max), (35.0, 30.0, 40.0));
        assert_eq!(w.radius_m, Some(70.0));
        let f = w.force_n.unwrap();
        assert_eq!((f.mean, f.min, f.max), (22.5, 20.0, 25.0));
        assert_eq!(w.power_w.unwrap().mean, -2.0);
        assert_eq!(w.abs_power_w.unwrap().mean, 2.0);
        assert_eq!(w.drive_power_w.unwrap().mean, 2000.0);
        let empty = window_stats(&samples[..10], &balances[..10], 15.0, 25.0);
        assert_eq!(empty.samples, 0);
        assert!(empty.speed_mps.is_none() && empty.force_n.is_none() && empty.radius_m.is_none());
    }

    #[test]
    fn report_of_a_failed_run_shows_dashes_and_escapes_norms() {
        let samples: Vec<Sample> = (0..5).map(|k| sample(k as f64, 15.0, 0.0)).collect();
        let window = window_stats(&samples, &[], WINDOW_START_S, WINDOW_END_S);
        let manoeuvre = Manoeuvre::from_toml_str(
            "name = \"m\"\ndescription = \"d\"\nduration_s = 30.0\noutput_rate_hz = 100.0\n[initial]\nspeed_mps = 15.0\n",
            std::path::Path::new("m.toml"),
        )
        .unwrap();
        let s = SteadyTurnSummary {
            vehicle_file: "v.toml".into(),
            manoeuvre_file: "m.toml".into(),
            manoeuvre,
            trim: TrimReport {
                speed_mps: 15.0,
                yaw_rate_radps: 0.075,
                radius_m: 200.0,
                ..Default::default()
            },
            run: RunSummary {
                status: "capsized".into(),
                failure_time_s: Some(4.0),
                failure_message: Some("capsized".into()),
                sim_time_s: 4.0,
                wall_time_s: 0.1,
                real_time_factor: Some(40.0),
                samples: 5,
                front_split: 0.0,
                warnings: Vec::new(),
            },
            window,
            paper: PAPER,
        };
        let md = report_markdown(&s);
        assert!(md.contains("Run status: **capsized** at t = 4 s."), "{md}");
        assert!(
            md.contains("| \\|ΔF\\| [N] | 0.00e0 | — | — | 0.4 |"),
            "{md}"
        );
        assert!(
            md.contains("| traction power [W] | 0.0 | — | — | 1446 |"),
            "{md}"
        );
        assert!(!md.contains("wall"), "the report is deterministic");
        let table = summary_table(&s);
        assert!(table.contains("run status: capsized"));
        assert!(table.contains("|ΔF| [N]"));
        assert!(table.contains("model symbolic"), "{table}");
        assert_eq!(VERIFIED_MODEL, crate::catalogue::ModelId::Symbolic.name());
    }
}
