//! The figure plan: which figures the suite's runs make, each built from
//! the runs' samples (its file stem, the figure, the manoeuvres it shows).

use symbolic::balance::BalanceDetail;

use crate::analysis::awd::{self, SweepAnalysis};
use crate::report::figures::low_grip::{LOW_GRIP_FIGURE_SUFFIX, LowGripRun, low_grip_figure};
use crate::report::figures::paper::{self as figs, Overview, RollSteer};
use crate::report::figures::{Figure, Series};
use crate::report::layout::FIGURES_DIR;
use crate::run::Sample;
use crate::suite::summary::{JobRun, ManoeuvreSummary, SuiteRun, SuiteSummary};
use crate::suite::table::{
    ACCEL_IN_TURN, AWD_VS_RWD, MAJOR_STEER, MINOR_STEER, SINGLE_CASE, STEADY_TURN, SYMBOLIC,
};

/// Zoom of Fig. 5, the paper's 15–30 s [s].
pub const FIG5_ZOOM_S: (f64, f64) = (15.0, 30.0);

/// A figure to render: its file stem and the figure.
pub(crate) struct PlannedFigure {
    pub(crate) stem: String,
    pub(crate) figure: Figure,
    /// Manoeuvres it shows (names); empty for suite-wide figures.
    pub(crate) shows: Vec<String>,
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

/// The cases of `runs`, in first-seen order.
fn cases_of(runs: &[&JobRun]) -> Vec<String> {
    let mut c: Vec<String> = Vec::new();
    for r in runs {
        if !c.contains(&r.job.case) {
            c.push(r.job.case.clone());
        }
    }
    c
}

/// The path of each run in `runs`, coloured by case and model.
fn paths_of(runs: &[&JobRun], cases: &[String], models: &[String]) -> Vec<Series> {
    runs.iter()
        .map(|r| figs::path_series(run_label(r), run_color(r, cases, models), &r.result.samples))
        .collect()
}

/// Series of `f` against time for each run in `runs`.
fn series_of(
    runs: &[&JobRun],
    models: &[String],
    suffix: &str,
    f: impl Fn(&Sample) -> Option<f64> + Copy,
) -> Vec<Series> {
    let cases = cases_of(runs);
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

/// The slip figure of a low-grip scenario ([`LOW_GRIP_FIGURE_SUFFIX`]).
fn low_grip_plan(m: &ManoeuvreSummary, rs: &[&JobRun], models: &[String]) -> Option<PlannedFigure> {
    if !crate::report::low_grip::is_low_grip(m) {
        return None;
    }
    let runs: Vec<LowGripRun<'_>> = rs
        .iter()
        .map(|r| LowGripRun {
            label: run_label(r),
            color: models.iter().position(|x| *x == r.job.model).unwrap_or(0),
            samples: &r.result.samples,
        })
        .collect();
    Some(planned(
        &format!("{}{LOW_GRIP_FIGURE_SUFFIX}", m.name),
        low_grip_figure(&m.name, &runs, m.tire_peaks),
        &[&m.name],
    ))
}

/// One kind of figure of one manoeuvre: the figure, if the manoeuvre has it.
type ManoeuvreFigure = fn(&ManoeuvreSummary, &[&JobRun], &[String]) -> Option<PlannedFigure>;

/// One suite-level kind of figure: the figures it makes of the runs.
type SuiteFigure = fn(&SuiteRun) -> Vec<PlannedFigure>;

/// The figures of each manoeuvre, in plan order.
const MANOEUVRE_FIGURES: [ManoeuvreFigure; 3] = [low_grip_plan, overview_plan, drive_split_plan];

/// The suite-level figures after the manoeuvres', in plan order: the
/// paper's Figs. 5–10, then the roll sweep and the root locus.
const SUITE_FIGURES: [SuiteFigure; 7] = [
    fig5_balances_plan,
    fig6_torques_plan,
    fig7_loads_plan,
    fig8_fig9_plan,
    fig10_awd_plan,
    roll_sweep_plan,
    root_locus_plan,
];

/// Every figure of the suite: each manoeuvre's ([`MANOEUVRE_FIGURES`]),
/// then the suite's ([`SUITE_FIGURES`]).
pub(crate) fn figure_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    let models = &run.summary.models;
    let mut plan = Vec::new();
    for m in &run.summary.manoeuvres {
        let rs = runs_of(run, &m.name);
        plan.extend(MANOEUVRE_FIGURES.iter().filter_map(|f| f(m, &rs, models)));
    }
    plan.extend(SUITE_FIGURES.iter().flat_map(|f| f(run)));
    plan
}

/// Degrees of a sample's angle `f` [deg], for a series.
fn deg(f: fn(&Sample) -> f64) -> impl Fn(&Sample) -> Option<f64> + Copy {
    move |s: &Sample| Some(f(s).to_degrees())
}

/// A figure that shows the manoeuvres `shows`.
fn planned(stem: &str, figure: Figure, shows: &[&str]) -> PlannedFigure {
    PlannedFigure {
        stem: stem.to_string(),
        figure,
        shows: shows.iter().map(|s| s.to_string()).collect(),
    }
}

/// Whether the suite ran the manoeuvre `name`.
fn has(run: &SuiteRun, name: &str) -> bool {
    run.summary.manoeuvres.iter().any(|m| m.name == name)
}

/// Every signal of every run of a manoeuvre, against time, and the paths.
fn overview_plan(m: &ManoeuvreSummary, rs: &[&JobRun], models: &[String]) -> Option<PlannedFigure> {
    let cases: Vec<String> = m.cases.iter().map(|c| c.case.clone()).collect();
    let paths = paths_of(rs, &cases, models);
    let mut drive = series_of(rs, models, "rear", |s| Some(s.inputs.tau_rear));
    drive.extend(series_of(rs, models, "front", |s| Some(s.inputs.tau_front)));
    for (k, s) in drive.iter_mut().enumerate() {
        s.color = k;
    }
    let o = Overview {
        roll_deg: series_of(rs, models, "", deg(|s| s.observation.roll)),
        steer_deg: series_of(rs, models, "", deg(|s| s.observation.steer)),
        yaw_rate_radps: series_of(rs, models, "", |s| Some(s.observation.yaw_rate)),
        speed_mps: series_of(rs, models, "", |s| Some(s.observation.speed)),
        steer_torque_nm: series_of(rs, models, "", |s| Some(s.inputs.tau_steer)),
        drive_torque_nm: drive,
        fz_rear_n: series_of(rs, models, "", |s| Some(s.observation.rear.fz)),
        fz_front_n: series_of(rs, models, "", |s| Some(s.observation.front.fz)),
        paths,
    };
    Some(planned(
        &format!("{}_overview", m.name),
        figs::overview_figure(&format!("{} — every signal, every run", m.name), &o),
        &[&m.name],
    ))
}

/// A manoeuvre's drive-split sweep against RWD: handling, slip energy, peak slip.
fn drive_split_plan(
    m: &ManoeuvreSummary,
    _rs: &[&JobRun],
    _models: &[String],
) -> Option<PlannedFigure> {
    if m.sweeps.is_empty() {
        return None;
    }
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
    Some(planned(
        &format!("{}_sweep", m.name),
        figs::awd_sweep_figure(
            &format!("{} — drive split ξ against RWD", m.name),
            &handling,
            &energy,
            &peak,
        ),
        &[&m.name],
    ))
}

/// Fig. 5: the force, moment and power balances of the steady turn.
fn fig5_balances_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    if !has(run, STEADY_TURN) {
        return Vec::new();
    }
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
    vec![planned(
        "fig5_balances",
        figs::fig5_balances_figure(
            &bal(|b| b.balance.force_n),
            &bal(|b| b.balance.moment_nm),
            &bal(|b| b.balance.power_w),
            FIG5_ZOOM_S,
        ),
        &[STEADY_TURN],
    )]
}

/// Fig. 6: the steady turn's wheel torques and the steering tests' torques.
fn fig6_torques_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    if ![STEADY_TURN, MINOR_STEER, MAJOR_STEER]
        .iter()
        .any(|n| has(run, n))
    {
        return Vec::new();
    }
    let models = &run.summary.models;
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
    vec![planned(
        "fig6_torques",
        figs::fig6_torques_figure(&wheel, &steer),
        &[STEADY_TURN, MINOR_STEER, MAJOR_STEER],
    )]
}

/// Fig. 7: the vertical loads while accelerating in the turn.
fn fig7_loads_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    if !has(run, ACCEL_IN_TURN) {
        return Vec::new();
    }
    let (models, rs) = (&run.summary.models, runs_of(run, ACCEL_IN_TURN));
    vec![planned(
        "fig7_loads",
        figs::fig7_loads_figure(
            &series_of(&rs, models, "", |s| Some(s.observation.rear.fz)),
            &series_of(&rs, models, "", |s| Some(s.observation.front.fz)),
        ),
        &[ACCEL_IN_TURN],
    )]
}

/// Figs. 8 and 9: roll, steer and the paths of the steering-torque tests.
fn fig8_fig9_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    let models = &run.summary.models;
    let steer_cases: Vec<(&str, &str)> = [(MINOR_STEER, "mS"), (MAJOR_STEER, "MS")]
        .into_iter()
        .filter(|(n, _)| has(run, n))
        .collect();
    if steer_cases.is_empty() {
        return Vec::new();
    }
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
    let shows: Vec<&str> = steer_cases.iter().map(|(n, _)| *n).collect();
    vec![
        planned(
            "fig8_roll_steer",
            figs::fig8_roll_steer_figure(&cases),
            &shows,
        ),
        planned(
            "fig9_trajectories",
            figs::fig9_trajectories_figure(&paths),
            &shows,
        ),
    ]
}

/// Fig. 10: AWD against RWD, torques and paths.
fn fig10_awd_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    if !has(run, AWD_VS_RWD) {
        return Vec::new();
    }
    let models = &run.summary.models;
    let rs = runs_of(run, AWD_VS_RWD);
    let cases = cases_of(&rs);
    let steer = series_of(&rs, models, "τs", |s| Some(s.inputs.tau_steer));
    let drive = series_of(&rs, models, "τd", |s| {
        Some(s.inputs.tau_rear + s.inputs.tau_front)
    });
    let paths = paths_of(&rs, &cases, models);
    vec![planned(
        "fig10_awd_vs_rwd",
        figs::fig10_awd_figure(&steer, &drive, &paths),
        &[AWD_VS_RWD],
    )]
}

/// The roll sweep of the width stand-in (issue 19), when it ran.
fn roll_sweep_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    use crate::report::width_report::{ROLL_SWEEP_FIGURE, roll_sweep_figure};
    if run.summary.roll_sweep.is_empty() {
        return Vec::new();
    }
    vec![planned(
        ROLL_SWEEP_FIGURE,
        roll_sweep_figure(&run.summary.roll_sweep),
        &[],
    )]
}

/// The root locus: the paper's model alone, or every model's family.
fn root_locus_plan(run: &SuiteRun) -> Vec<PlannedFigure> {
    let s = &run.summary;
    if s.root_locus.is_empty() {
        return Vec::new();
    }
    let figure = if s.multibody_root_locus.is_empty() {
        figs::root_locus_figure(&s.root_locus, SYMBOLIC)
    } else {
        let mut models = vec![(SYMBOLIC.to_string(), s.root_locus.clone())];
        models.extend(
            s.toroidal_root_locus
                .iter()
                .chain(&s.multibody_root_locus)
                .map(|l| (l.model.clone(), l.points.clone())),
        );
        figs::family_figure(&models)
    };
    vec![planned("root_locus", figure, &[])]
}

/// Record in the summary of `run` which figures show what (the figure
/// paths of `summary.json`); [`write_outputs`](crate::report::write_outputs)
/// does it before writing.
pub fn assign_figures(run: &mut SuiteRun) {
    let plan = figure_plan(run);
    assign_planned(&mut run.summary, &plan);
}

/// Record in the summary which figures of `plan` show what.
pub(crate) fn assign_planned(summary: &mut SuiteSummary, plan: &[PlannedFigure]) {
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
