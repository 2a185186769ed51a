//! The paper's width stand-in in the report (issue 19): the thin disc, the
//! thin disc with Mx = −R Z qsx2 φ (qsx2 = ρ/R) and the toroidal model
//! against the full machine, side by side on the mS and MS manoeuvres, and
//! the roll sweep from 5° to 45° of lean as a table and a figure.

use std::fmt::Write as _;

use crate::analysis::comparison::Comparison;
use crate::analysis::roll_sweep::{SWEEP_MODELS, SweepPoint};
use crate::analysis::steady_family::FamilyRow;
use crate::catalogue::ModelId;
use crate::report::figures::{Figure, Panel, Series};
use crate::report::layout::FIGURES_DIR;
use crate::suite::summary::SuiteSummary;
use crate::suite::table::{MAJOR_STEER, MINOR_STEER, MULTIBODY, SINGLE_CASE};

/// Stem of the roll-sweep figure in [`FIGURES_DIR`].
pub const ROLL_SWEEP_FIGURE: &str = "roll_sweep";

/// The candidates of the side-by-side table, each against the full machine.
pub const CANDIDATES: [ModelId; 3] = [
    ModelId::Symbolic,
    ModelId::SymbolicThinMx,
    ModelId::SymbolicToroidal,
];

fn comparison<'a>(s: &'a SuiteSummary, manoeuvre: &str, candidate: &str) -> Option<&'a Comparison> {
    let m = s.manoeuvres.iter().find(|m| m.name == manoeuvre)?;
    m.comparisons
        .iter()
        .filter(|c| c.case == SINGLE_CASE)
        .filter_map(|c| c.result.as_ref().ok())
        .find(|c| c.candidate == candidate && c.reference == MULTIBODY)
}

fn side_by_side(s: &SuiteSummary, o: &mut String) {
    let _ = writeln!(
        o,
        "| manoeuvre | model | roll RMS [deg] | roll max [deg] | roll RMS / peak | steer RMS [deg] | steer max [deg] | path max [m] | path final [m] |"
    );
    let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---:|");
    for manoeuvre in [MINOR_STEER, MAJOR_STEER] {
        for id in CANDIDATES {
            let Some(c) = comparison(s, manoeuvre, id.name()) else {
                let _ = writeln!(o, "| {manoeuvre} | `{id}` | — | — | — | — | — | — | — |");
                continue;
            };
            let _ = writeln!(
                o,
                "| {manoeuvre} | `{id}` | {:.3} | {:.3} | {} | {:.3} | {:.3} | {:.2} | {:.2} |",
                c.roll.rms.to_degrees(),
                c.roll.max_abs.to_degrees(),
                c.roll
                    .rms_normalized
                    .map_or("—".to_string(), |x| format!("{:.1} %", 100.0 * x)),
                c.steer.rms.to_degrees(),
                c.steer.max_abs.to_degrees(),
                c.trajectory.max_distance_m,
                c.trajectory.final_distance_m,
            );
        }
    }
}

fn roll(r: &FamilyRow) -> Option<f64> {
    r.roll_rad.map(|x| x.mean)
}

fn steer(r: &FamilyRow) -> Option<f64> {
    r.steer_rad.map(|x| x.mean)
}

fn cell_deg(x: Option<f64>) -> String {
    x.map_or("—".to_string(), |v| format!("{:+.3}", v.to_degrees()))
}

fn sweep_table(points: &[SweepPoint], o: &mut String) {
    let models: Vec<&str> = SWEEP_MODELS.iter().map(|m| m.name()).collect();
    let candidates = &SWEEP_MODELS[..SWEEP_MODELS.len() - 1];
    let _ = write!(o, "| lean [deg] | ψ̇ [rad/s] |");
    for m in &models {
        let _ = write!(o, " roll `{m}` [deg] |");
    }
    for m in candidates {
        let _ = write!(o, " Δroll `{m}` [deg] |");
    }
    for m in candidates {
        let _ = write!(o, " Δsteer `{m}` [deg] |");
    }
    let _ = writeln!(o);
    let cols = models.len() + 2 * candidates.len();
    let _ = writeln!(o, "|---:|---:|{}", "---:|".repeat(cols));
    for p in points {
        let _ = write!(o, "| {} | {:.4} |", p.lean_deg, p.yaw_rate_radps);
        for &m in &SWEEP_MODELS {
            let r = p.rows.iter().find(|r| r.model == m.name());
            let text = match r {
                Some(r) if r.status == crate::run::STATUS_OK => {
                    format!("{:.3}", roll(r).unwrap_or(f64::NAN).to_degrees())
                }
                // The status word (a trim failure's reason is in summary.json).
                Some(r) => format!("— ({})", r.status.split(':').next().unwrap_or_default()),
                None => "—".to_string(),
            };
            let _ = write!(o, " {text} |");
        }
        for &m in candidates {
            let _ = write!(o, " {} |", cell_deg(p.error(m, roll)));
        }
        for &m in candidates {
            let _ = write!(o, " {} |", cell_deg(p.error(m, steer)));
        }
        let _ = writeln!(o);
    }
}

/// The full machine's failed rows with their measured reasons.
fn losses(points: &[SweepPoint], o: &mut String) {
    let failed: Vec<_> = points
        .iter()
        .filter_map(|p| Some((p.lean_deg, p.diagnosis.as_ref()?)))
        .collect();
    if failed.is_empty() {
        return;
    }
    let _ = writeln!(
        o,
        "\nWhere `{MULTIBODY}` has no row, why (measured by \
         `compare::analysis::sweep_diagnosis`: the friction use of the toroidal \
         trim of the same turn, and the roll swing about its trend over the \
         {w} s before the failure against {w} s ending {g} s earlier):\n",
        w = crate::analysis::sweep_diagnosis::WINDOW_S,
        g = crate::analysis::sweep_diagnosis::WINDOW_GAP_S,
    );
    for (lean, d) in failed {
        let _ = writeln!(o, "- {lean}°: {}", d.sentence());
    }
}

/// The two riders' least stable closed-loop poles on the linearized toroidal
/// model, lean by lean: why the full machine's turns are held by the
/// cascaded rider and not by the paper's.
fn rider_poles(points: &[SweepPoint], o: &mut String) {
    if points.iter().all(|p| p.paper_rider_pole.is_none()) {
        return;
    }
    let lost: Vec<f64> = points
        .iter()
        .filter(|p| p.paper_rider_pole.is_some_and(|q| q.re > 0.0))
        .map(|p| p.lean_deg)
        .collect();
    let _ = writeln!(
        o,
        "
The full machine's turns are held by the cascaded rider \
         (`compare::scenario::cascade`, docs/cascaded-rider.md): the paper's yaw-rate PI \
         (P2 = 50, I2 = 150) makes an unstable closed loop {} (least stable \
         pole of the rider on the linearized toroidal model, `compare::analysis::closed_loop`, \
         λ = ln μ / dt at the control rate): an instability of the loop itself, in a model \
         with no grip limit, not a loss of grip:\n",
        lost.first()
            .map_or("at no lean of the sweep".to_string(), |l| format!(
                "from {l}° of lean up"
            ))
    );
    let _ = writeln!(
        o,
        "| lean [deg] | paper's rider λ [1/s] | cascaded rider λ [1/s] |"
    );
    let _ = writeln!(o, "|---:|---:|---:|");
    let cell = |q: Option<crate::analysis::closed_loop::SlowestPole>| {
        q.map_or("—".to_string(), |q| {
            format!("{:+.4} ± {:.3}i", q.re, q.im)
        })
    };
    for p in points {
        let _ = writeln!(
            o,
            "| {} | {} | {} |",
            p.lean_deg,
            cell(p.paper_rider_pole),
            cell(p.cascaded_rider_pole)
        );
    }
}

/// The section, empty when the suite has neither the comparisons nor the sweep.
pub fn width_markdown(s: &SuiteSummary) -> String {
    let mut o = String::new();
    let has_cmp = CANDIDATES
        .iter()
        .any(|id| comparison(s, MINOR_STEER, id.name()).is_some());
    if !has_cmp && s.roll_sweep.is_empty() {
        return o;
    }
    let _ = writeln!(o, "\n## The paper's width stand-in (thin + Mx)\n");
    let _ = writeln!(
        o,
        "`{}` is the paper's thin disc with the camber part of its overturning \
         moment (eq. 22), Mx = −R Z qsx2 φ, as its only trace of the tire width: \
         each tire's qsx2 = ρ/R from its own crown radius, replacing the file's \
         value (docs/overturning-width.md). Below, the thin disc without it, \
         with it, and the toroidal model against the full machine.\n",
        ModelId::SymbolicThinMx
    );
    if has_cmp {
        side_by_side(s, &mut o);
    }
    if let Some(p) = s.roll_sweep.first() {
        let _ = writeln!(
            o,
            "\n### Roll sweep: {} m/s, point-mass lean 5°–45°\n\nSymbolic rows are \
             trims, the full machine's the steady state of the closed-loop turn under \
             the cascaded rider (mean of the last 20 s of 60 s); Δ is the model minus \
             the full machine.\n",
            p.speed_mps
        );
        sweep_table(&s.roll_sweep, &mut o);
        losses(&s.roll_sweep, &mut o);
        rider_poles(&s.roll_sweep, &mut o);
        let _ = writeln!(o, "\n![roll sweep]({FIGURES_DIR}/{ROLL_SWEEP_FIGURE}.svg)");
    }
    o
}

/// The roll sweep as a figure: each model's roll against the lean, and the
/// roll and steer errors of each symbolic model against the full machine.
pub fn roll_sweep_figure(points: &[SweepPoint]) -> Figure {
    let series = |f: &dyn Fn(&SweepPoint, ModelId) -> Option<f64>, models: &[ModelId]| {
        models
            .iter()
            .enumerate()
            .map(|(i, &m)| {
                Series::line(
                    m.name(),
                    i,
                    points
                        .iter()
                        .filter_map(|p| Some((p.lean_deg, f(p, m)?.to_degrees())))
                        .collect(),
                )
            })
            .collect()
    };
    let roll_of = |p: &SweepPoint, m: ModelId| p.ok_row(m).and_then(roll);
    let error_of = |p: &SweepPoint, m: ModelId| p.error(m, roll);
    let steer_error_of = |p: &SweepPoint, m: ModelId| p.error(m, steer);
    let candidates = &SWEEP_MODELS[..SWEEP_MODELS.len() - 1];
    Figure::grid(
        "Roll sweep: the width stand-in against the full machine",
        1,
        3,
        vec![
            Panel {
                title: "steady-turn roll".to_string(),
                x_label: "point-mass lean [deg]".to_string(),
                y_label: "roll φ [deg]".to_string(),
                series: series(&roll_of, &SWEEP_MODELS),
                ..Panel::default()
            },
            Panel {
                title: format!("roll error against {MULTIBODY}"),
                x_label: "point-mass lean [deg]".to_string(),
                y_label: "Δroll [deg]".to_string(),
                series: series(&error_of, candidates),
                ..Panel::default()
            },
            Panel {
                title: format!("steer error against {MULTIBODY}"),
                x_label: "point-mass lean [deg]".to_string(),
                y_label: "Δsteer [deg]".to_string(),
                series: series(&steer_error_of, candidates),
                ..Panel::default()
            },
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::closed_loop::SlowestPole;

    fn point(lean_deg: f64, paper_re: f64) -> SweepPoint {
        let pole = |re| {
            Some(SlowestPole {
                lean_deg,
                re,
                im: 9.1,
            })
        };
        SweepPoint {
            lean_deg,
            speed_mps: 15.0,
            yaw_rate_radps: 0.1,
            rows: Vec::new(),
            diagnosis: None,
            paper_rider_pole: pole(paper_re),
            cascaded_rider_pole: pole(-0.0127),
        }
    }

    /// Reference: the definition, a pole with a positive real part is a turn
    /// the rider cannot hold. Bug caught: the report naming the first lean of
    /// the sweep (or a stable one) as the paper's rider's limit, or dropping
    /// the sign of the real part.
    #[test]
    fn the_papers_limit_is_the_first_lean_with_an_unstable_pole() {
        let pts = [point(15.0, -0.016), point(20.0, 0.1016), point(25.0, 0.696)];
        let mut o = String::new();
        rider_poles(&pts, &mut o);
        assert!(
            o.contains("unstable closed loop from 20° of lean up"),
            "{o}"
        );
        assert!(
            o.contains("| 20 | +0.1016 ± 9.100i | -0.0127 ± 9.100i |"),
            "{o}"
        );
        let mut none = String::new();
        rider_poles(&[point(15.0, -0.016)], &mut none);
        assert!(
            none.contains("unstable closed loop at no lean of the sweep"),
            "{none}"
        );
    }
}
