//! The report's "Low grip" section (issue 17, item 6): the scenarios of
//! [`LOW_GRIP_DIR`] on every model, their outcomes against the declared
//! ones and their slip metrics (RWD vs AWD vs AWD + control side by side),
//! then the model-against-model errors of the slip regime beside those of
//! the grip regime (the paper suite's other manoeuvres).

use std::fmt::Write as _;
use std::path::Path;

use crate::analysis::slip_comparison::SlipErrors;
use crate::analysis::slip_metrics::{FRICTION_USE_HIGH, PathDeviation, SLIP_BAND_REL, SlipMetrics};
use crate::report::figures::low_grip::LOW_GRIP_FIGURE_SUFFIX;
use crate::suite::summary::{CaseSummary, ManoeuvreSummary, SuiteSummary};
use crate::suite::table::{COMPARISONS, LOW_GRIP_DIR};

/// Whether a manoeuvre is one of the low-grip scenarios (its file lies in
/// [`LOW_GRIP_DIR`]).
pub fn is_low_grip(m: &ManoeuvreSummary) -> bool {
    Path::new(&m.file)
        .parent()
        .and_then(Path::file_name)
        .is_some_and(|d| d == LOW_GRIP_DIR)
}

/// "a / b" with `d` decimals, or a dash.
fn pair(a: Option<f64>, b: Option<f64>, d: usize) -> String {
    match (a, b) {
        (Some(a), Some(b)) => format!("{a:.d$} / {b:.d$}"),
        _ => "—".to_string(),
    }
}

/// Status and declaration of a run: "ok", or "**tire_lost** at 0.73 s";
/// a run that did not end as declared is marked.
fn outcome_text(c: &CaseSummary) -> String {
    let status = match c.failure_time_s {
        Some(t) if c.status != "ok" => format!("{} at {t:.2} s", c.status),
        _ => c.status.clone(),
    };
    let mark = if c.as_expected() {
        "as declared"
    } else {
        "**NOT AS DECLARED**"
    };
    let mut extra = String::new();
    for v in &c.outcome.violations {
        extra.push_str("; ");
        extra.push_str(&v.replace('|', "\\|"));
    }
    format!(
        "{status} ({} expected: {mark}{extra})",
        c.outcome.expected_status.join(" or ")
    )
}

/// The path deviation as text.
fn path_text(s: &SlipMetrics) -> String {
    match s.path {
        PathDeviation::Straight {
            peak_lateral_offset_m,
        } => format!("offset {peak_lateral_offset_m:.3} m"),
        PathDeviation::Turn {
            peak_curvature_error_1pm,
            ..
        } => format!("κ err {peak_curvature_error_1pm:.2e} 1/m"),
    }
}

/// The outcome and slip table of the low-grip scenarios.
fn outcome_table(o: &mut String, ms: &[&ManoeuvreSummary]) {
    let _ = writeln!(
        o,
        "| manoeuvre | model | ξ | outcome | peak \\|λ\\| r / f | time past band r / f [s] | friction use peak r / f | time above {FRICTION_USE_HIGH} r / f [s] | ΔV [m/s] | to target [s / m] | slip energy r / f [J] | path |"
    );
    let _ = writeln!(
        o,
        "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---|"
    );
    for m in ms {
        for c in &m.cases {
            let Some(s) = &c.slip else {
                let _ = writeln!(
                    o,
                    "| {} | {} | {:.2} | {} | — | — | — | — | — | — | — | — |",
                    m.name,
                    c.model,
                    c.front_split,
                    outcome_text(c)
                );
                continue;
            };
            let (r, f) = (&s.rear, &s.front);
            let target = match (s.time_to_target_s, s.distance_to_target_m) {
                (Some(t), Some(d)) => format!("{t:.2} / {d:.1}"),
                _ if s.target_speed_mps.is_some() => "not reached".to_string(),
                _ => "—".to_string(),
            };
            let _ = writeln!(
                o,
                "| {} | {} | {:.2} | {} | {} | {} | {} | {} | {:.2} | {} | {} | {} |",
                m.name,
                c.model,
                c.front_split,
                outcome_text(c),
                pair(Some(r.peak_abs_lambda), Some(f.peak_abs_lambda), 3),
                pair(r.time_above_target_s, f.time_above_target_s, 2),
                pair(Some(r.friction_use_peak), Some(f.friction_use_peak), 2),
                pair(
                    Some(r.friction_use_time_high_s),
                    Some(f.friction_use_time_high_s),
                    2
                ),
                s.speed_gained_mps,
                target,
                pair(Some(r.slip_energy_j), Some(f.slip_energy_j), 0),
                path_text(s),
            );
        }
    }
    let _ = writeln!(
        o,
        "\nPeak |λ| and the times are over the run as recorded (a run that ended in a failure \
         status is cut there: its peak is the slip at which it stopped). Time past band: λ > λ* (1 + \
         {SLIP_BAND_REL}) or λ < −λ*_brake (1 + {SLIP_BAND_REL}) of `[rider.traction]` (a dash \
         without traction control). Friction use: \
         the norm of (X, Y) in the tire's own friction ellipse μ (Z/Zo)(Dx, Dy), which both tire \
         laws hold at or below 1; the issue's √(X² + Y²)/(μ Z) is this with Dx = Dy = Zo. To \
         target: time and distance from the start to `expected.target_speed_mps`. Slip energy: \
         ∫ (X λ + Y tan α)|V| dt, the energy the tire's slip dissipates (docs/slip-regime.md). \
         Path: straight runs, the largest lateral offset from the initial line; turns, the \
         largest error of the path curvature ψ̇/V against the yaw-rate target's ψ̇*/V once the \
         target is steady."
    );
}

/// Largest of `f` over the comparisons of pair (`cand`, `refm`) in `ms` [unit of f].
fn worst(
    ms: &[&ManoeuvreSummary],
    cand: &str,
    refm: &str,
    f: impl Fn(&crate::analysis::comparison::Comparison, Option<&SlipErrors>) -> Option<f64>,
) -> Option<f64> {
    ms.iter()
        .flat_map(|m| &m.comparisons)
        .filter_map(|c| {
            let x = c.result.as_ref().ok()?;
            (x.candidate == cand && x.reference == refm).then_some(())?;
            f(x, c.slip.as_ref())
        })
        .reduce(f64::max)
}

/// The model-against-model errors, slip regime beside grip regime.
fn errors_table(o: &mut String, low: &[&ManoeuvreSummary], grip: &[&ManoeuvreSummary]) {
    let _ = writeln!(
        o,
        "Largest over the manoeuvres of each regime (grip: the paper suite's {} manoeuvres; \
         slip: the {} above), candidate − reference on the common span (a run that failed \
         early is compared up to its end).\n",
        grip.len(),
        low.len()
    );
    let _ = writeln!(
        o,
        "| candidate vs reference | regime | roll RMS [deg] | steer RMS [deg] | path max [m] | speed RMS [m/s] | λr RMS | λf RMS |"
    );
    let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|");
    let f = |x: Option<f64>, d: usize| x.map_or_else(|| "—".to_string(), |x| format!("{x:.d$}"));
    for (cand, refm) in COMPARISONS {
        for (regime, ms) in [("grip", grip), ("slip", low)] {
            let _ = writeln!(
                o,
                "| {cand} vs {refm} | {regime} | {} | {} | {} | {} | {} | {} |",
                f(
                    worst(ms, cand, refm, |x, _| Some(x.roll.rms.to_degrees())),
                    3
                ),
                f(
                    worst(ms, cand, refm, |x, _| Some(x.steer.rms.to_degrees())),
                    4
                ),
                f(
                    worst(ms, cand, refm, |x, _| Some(x.trajectory.max_distance_m)),
                    2
                ),
                f(worst(ms, cand, refm, |_, s| s.map(|s| s.speed_mps.rms)), 3),
                f(
                    worst(ms, cand, refm, |_, s| s.map(|s| s.rear_lambda.rms)),
                    4
                ),
                f(
                    worst(ms, cand, refm, |_, s| s.map(|s| s.front_lambda.rms)),
                    4
                ),
            );
        }
    }
    let _ = writeln!(
        o,
        "\nPer scenario (speed RMS [m/s] / λr RMS, over the common span):\n"
    );
    let _ = writeln!(o, "| manoeuvre | {} |", pair_names().join(" | "));
    let _ = writeln!(o, "|---|{}", "---:|".repeat(COMPARISONS.len()));
    for m in low {
        let cells: Vec<String> = COMPARISONS
            .iter()
            .map(|(cand, refm)| {
                let one = [*m];
                pair(
                    worst(&one, cand, refm, |_, s| s.map(|s| s.speed_mps.rms)),
                    worst(&one, cand, refm, |_, s| s.map(|s| s.rear_lambda.rms)),
                    4,
                )
            })
            .collect();
        let _ = writeln!(o, "| {} | {} |", m.name, cells.join(" | "));
    }
}

/// "candidate vs reference" of every pair.
fn pair_names() -> Vec<String> {
    COMPARISONS
        .iter()
        .map(|(c, r)| format!("{c} vs {r}"))
        .collect()
}

/// The "Low grip" section; empty when the suite has no low-grip scenario.
pub fn low_grip_markdown(s: &SuiteSummary) -> String {
    let low: Vec<&ManoeuvreSummary> = s.manoeuvres.iter().filter(|m| is_low_grip(m)).collect();
    if low.is_empty() {
        return String::new();
    }
    let grip: Vec<&ManoeuvreSummary> = s.manoeuvres.iter().filter(|m| !is_low_grip(m)).collect();
    let mut o = String::new();
    let _ = writeln!(o, "\n## Low grip\n");
    let _ = writeln!(
        o,
        "The slip regime (issue 17): straight acceleration on μ = 0.3 with RWD, AWD fixed and \
         AWD load-proportional, each with and without traction control; braking on μ = 0.4 with \
         and without lock prevention; a wet corner exit; a μ-split crossing; a turn across a \
         low-μ patch (`fixtures/manoeuvres/{LOW_GRIP_DIR}/`). Each file declares its outcome \
         (`[expected]`); an uncontrolled run that spins a wheel out is a declared result, and \
         `awd reproduce` exits non-zero only for a run that did not end as declared.\n"
    );
    let off: Vec<String> = low
        .iter()
        .flat_map(|m| m.cases.iter().map(move |c| (m, c)))
        .filter(|(_, c)| !c.as_expected())
        .map(|(m, c)| format!("{}/{}", m.name, c.model))
        .collect();
    let _ = writeln!(
        o,
        "{}\n",
        if off.is_empty() {
            "Every run ended as declared.".to_string()
        } else {
            format!("Runs NOT as declared: {}.", off.join(", "))
        }
    );
    let _ = writeln!(o, "### Outcomes and slip metrics\n");
    outcome_table(&mut o, &low);
    let _ = writeln!(
        o,
        "\n### Model against model, slip regime beside grip regime\n"
    );
    errors_table(&mut o, &low, &grip);
    let slip_fig = format!("{LOW_GRIP_FIGURE_SUFFIX}.svg");
    let figs: Vec<&String> = low
        .iter()
        .flat_map(|m| &m.figures)
        .filter(|f| f.ends_with(&slip_fig))
        .collect();
    if !figs.is_empty() {
        let _ = writeln!(o, "\n### Figures\n");
        for f in figs {
            let _ = writeln!(o, "![{f}]({f})");
        }
    }
    o
}
