//! The steady-turn family table in Markdown, with the differences between
//! neighbouring members measured (issue 7, items 3 and 4): each step of the
//! family adds one piece of physics, and the table says what it moved.

use std::fmt::Write as _;

use crate::steady_family::{FamilyRow, Steady};

fn deg(x: Option<Steady>) -> String {
    match x {
        Some(s) if s.spread == 0.0 => format!("{:.3}", s.mean.to_degrees()),
        Some(s) => format!(
            "{:.3} (±{:.3})",
            s.mean.to_degrees(),
            0.5 * s.spread.to_degrees()
        ),
        None => "—".to_string(),
    }
}

fn val(x: Option<Steady>, d: usize) -> String {
    match x {
        Some(s) if s.spread == 0.0 => format!("{:.*}", d, s.mean),
        Some(s) => format!("{:.*} (±{:.*})", d, s.mean, d, 0.5 * s.spread),
        None => "—".to_string(),
    }
}

/// The family table: one row per model, means (± half the spread over the
/// averaging window for the closed-loop multibody runs).
pub fn family_markdown(rows: &[FamilyRow], speed_mps: f64, yaw_rate_radps: f64) -> String {
    let mut o = String::new();
    let _ = writeln!(
        o,
        "\n## One steady turn across the model family ({speed_mps} m/s, {yaw_rate_radps} rad/s)\n"
    );
    let _ = writeln!(
        o,
        "Symbolic rows are exact trims; multibody rows are the closed-loop steady-turn \
         manoeuvre run to steady state, averaged over its last seconds (± half the \
         spread over that window). Each row adds physics to the one above it.\n"
    );
    let _ = writeln!(
        o,
        "| model | physics | roll [deg] | steer [deg] | steering torque [N m] | drive power [W] | status |"
    );
    let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---|");
    for r in rows {
        let _ = writeln!(
            o,
            "| `{}` | {} | {} | {} | {} | {} | {} |",
            r.model,
            r.physics,
            deg(r.roll_rad),
            deg(r.steer_rad),
            val(r.steer_torque_nm, 3),
            val(r.drive_power_w, 1),
            r.status
        );
    }
    let _ = writeln!(
        o,
        "\nWhat each step moves (row minus the row it extends):\n"
    );
    for (from, to) in STEPS {
        let (Some(a), Some(b)) = (find(rows, from), find(rows, to)) else {
            continue;
        };
        let d = |f: fn(&FamilyRow) -> Option<Steady>| match (f(a), f(b)) {
            (Some(x), Some(y)) => Some(y.mean - x.mean),
            _ => None,
        };
        let _ = writeln!(
            o,
            "- `{from}` → `{to}`: roll {}°, steer {}°, steering torque {} N m, drive power {} W",
            signed(d(|r| r.roll_rad).map(f64::to_degrees), 3),
            signed(d(|r| r.steer_rad).map(f64::to_degrees), 3),
            signed(d(|r| r.steer_torque_nm), 3),
            signed(d(|r| r.drive_power_w), 1),
        );
    }
    o
}

/// The steps of the family: (row, the row that adds one piece of physics to it).
pub const STEPS: [(&str, &str); 5] = [
    ("symbolic", "multibody_equivalent"),
    ("symbolic", "symbolic_toroidal"),
    ("symbolic_toroidal", "multibody_torus_equivalent"),
    ("multibody_equivalent", "multibody_torus_equivalent"),
    ("multibody_torus_equivalent", "multibody"),
];

fn find<'a>(rows: &'a [FamilyRow], model: &str) -> Option<&'a FamilyRow> {
    rows.iter()
        .find(|r| r.model == model && r.status == crate::run::STATUS_OK)
}

fn signed(x: Option<f64>, d: usize) -> String {
    x.map_or("—".to_string(), |v| format!("{v:+.d$}"))
}
