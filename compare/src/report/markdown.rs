//! The Markdown report (`report.md`: an index, the root loci, the family,
//! every manoeuvre) and the terminal's summary table, from the
//! [`SuiteSummary`] alone (deterministic: no timing).

use std::fmt::Write as _;

use crate::analysis::metrics::{BALANCE_WINDOW_S, BalanceStats, CURVATURE_WINDOW_S};
use crate::analysis::root_locus::LOCUS_MODES;
use crate::report::layout::FIGURES_DIR;
use crate::run::STATUS_OK;
use crate::suite::summary::{CaseSummary, ManoeuvreSummary, SuiteSummary};
use crate::suite::table::SYMBOLIC;
use crate::text_table::TextTable;

/// Prefix of the terminal's lines of the paper's numbers.
pub const PAPER_PREFIX: &str = "paper: ";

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

/// One section of a manoeuvre's report: it appends its Markdown to `o`
/// (nothing when the manoeuvre has nothing for it); `prefix` leads figure links.
type Section = fn(o: &mut String, summary: &SuiteSummary, m: &ManoeuvreSummary, prefix: &str);

/// The sections of a manoeuvre's report, in order.
const MANOEUVRE_SECTIONS: [Section; 7] = [
    heading_section,
    runs_section,
    balances_section,
    paper_section,
    model_against_model_section,
    awd_section,
    figures_section,
];

/// The report section of one manoeuvre ([`MANOEUVRE_SECTIONS`] in order);
/// `prefix` leads the figure links.
pub fn manoeuvre_markdown(summary: &SuiteSummary, m: &ManoeuvreSummary, prefix: &str) -> String {
    let mut o = String::new();
    for section in MANOEUVRE_SECTIONS {
        section(&mut o, summary, m, prefix);
    }
    o
}

/// The manoeuvre's name, file, duration and description.
fn heading_section(o: &mut String, _summary: &SuiteSummary, m: &ManoeuvreSummary, _prefix: &str) {
    let _ = writeln!(o, "## {}\n", m.name);
    let _ = writeln!(o, "File `{}`, {} s.\n", m.file, m.duration_s);
    let _ = writeln!(o, "{}\n", m.description.trim());
}

/// Every run: status, extremes, final values, slip energy.
fn runs_section(o: &mut String, _summary: &SuiteSummary, m: &ManoeuvreSummary, _prefix: &str) {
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
}

/// The Newton–Euler balances of the runs that have them (eqs. 29–31).
fn balances_section(o: &mut String, _summary: &SuiteSummary, m: &ManoeuvreSummary, _prefix: &str) {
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
}

/// Our numbers against the paper's.
fn paper_section(o: &mut String, _summary: &SuiteSummary, m: &ManoeuvreSummary, _prefix: &str) {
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
}

/// The errors of each model against the reference, and what explains them.
fn model_against_model_section(
    o: &mut String,
    summary: &SuiteSummary,
    m: &ManoeuvreSummary,
    _prefix: &str,
) {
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
                let why = crate::report::family_report::explain_pair(
                    &x.candidate,
                    &x.reference,
                    &f.rows,
                    &summary.family_modes,
                );
                // A manoeuvre without cases labels its one case "-".
                let case = if c.case == "-" {
                    String::new()
                } else {
                    format!("{}: ", c.case)
                };
                let _ = writeln!(
                    o,
                    "- {}`{}` vs `{}`: roll RMS {} of the reference's peak; {}.",
                    case,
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
}

/// The drive-split sweeps' findings.
fn awd_section(o: &mut String, _summary: &SuiteSummary, m: &ManoeuvreSummary, _prefix: &str) {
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
}

/// The manoeuvre's figures.
fn figures_section(o: &mut String, _summary: &SuiteSummary, m: &ManoeuvreSummary, prefix: &str) {
    if !m.figures.is_empty() {
        let _ = writeln!(o, "\n### Figures\n");
        for f in &m.figures {
            let _ = writeln!(o, "![{f}]({prefix}{f})\n");
        }
    }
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
    o.push_str(&crate::report::family_report::multibody_locus_markdown(
        &s.multibody_root_locus,
    ));
    if let Some(f) = &s.steady_family {
        o.push_str(&crate::report::family_report::family_markdown(
            &f.rows,
            f.speed_mps,
            f.yaw_rate_radps,
        ));
    }
    o.push_str(&crate::report::family_report::modes_markdown(
        &s.family_modes,
    ));
    o.push_str(&crate::report::width_report::width_markdown(s));
    o.push_str(&crate::report::low_grip::low_grip_markdown(s));
    for m in &s.manoeuvres {
        let _ = writeln!(o);
        o.push_str(&manoeuvre_markdown(s, m, ""));
    }
    o
}

/// A short plain-text table for the terminal: one line per run, then the
/// paper's numbers next to ours, each line naming its manoeuvre and model;
/// columns aligned whatever the names' length.
pub fn summary_table(s: &SuiteSummary) -> String {
    let mut runs = TextTable::new(
        &[
            "manoeuvre",
            "case",
            "model",
            "status",
            "max|φ| deg",
            "final V",
            "HR",
        ],
        &[4, 5, 6],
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
            runs.row(&[
                m.name.clone(),
                c.case.clone(),
                c.model.clone(),
                st,
                num(
                    c.metrics.as_ref().map(|x| x.max_abs_roll_rad.to_degrees()),
                    2,
                ),
                num(c.metrics.as_ref().map(|x| x.final_speed_mps), 2),
                num(hr, 4),
            ]);
        }
    }
    let mut o = runs.plain();
    let mut paper = TextTable::new(
        &["manoeuvre", "model", "quantity", "ours", "paper", "kind"],
        &[3, 4],
    );
    for m in &s.manoeuvres {
        for r in &m.paper {
            paper.row(&[
                m.name.clone(),
                r.model.clone(),
                r.quantity.clone(),
                r.ours
                    .map_or_else(|| "—".to_string(), |x| format!("{x:.4}")),
                format!("{}", r.paper),
                r.kind.clone(),
            ]);
        }
    }
    if !paper.rows.is_empty() {
        for line in paper.plain().lines() {
            let _ = writeln!(o, "{PAPER_PREFIX}{line}");
        }
    }
    o
}
