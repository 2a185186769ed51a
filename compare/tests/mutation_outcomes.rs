//! The seeded mutation campaign of issue 24 (item 6) on the outcomes of the
//! last session: low-grip roads (`[road]` friction patches, μ drawn over
//! the reference's ice-to-dry range), the traction and distribution fields
//! (`[rider.traction]`, `[rider.distribution]`, drawn in their documented
//! ranges), the work budget (light wheels and stiff tires drawn in the
//! vehicle ranges: refused up front or `over_budget`), failures with their
//! reason (`diverged` saying what), and the trims' plausibility warnings.
//!
//! Reference: the contract of issue 24 and independent recomputations:
//! the warnings against the trim's own numbers (lean side against
//! atan(V ψ̇ / g), |τ| against the rider's bound, |Mx| / Z against ρ), and
//! every CSV's text for NaN. Bugs it catches: a warning missing or
//! spurious, a NaN in a failed run's CSV, a failure with no reason, a
//! refusal naming no field, a status outside the README's table, a work
//! budget that lets a stiff case run unbounded (the run would not end).
//! Seeded and deterministic: the seed, the count and the tallies it prints
//! (`--nocapture`) are the same on every machine.

mod range_walk;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use compare::analysis::trim_report::TrimReport;
use compare::parallel::parallel_map;
use compare::report::output::timeseries_csv_with_extras;
use compare::scenario::ranges::{FILTER_TIME_S, MIN_SLIP_SPEED, SLIP_GAIN, SLIP_TARGET};
use compare::{Manoeuvre, single_run, suite::MODELS};
use range_walk::{End, concrete_fields, set};
use symbolic::plausibility::{RIDER_STEER_TORQUE_MAX_NM, STRAIGHT_LEAN_RAD};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};
use toml::{Table, Value};
use vehicle::ranges::vehicle_ranges;
use vehicle::{Range, Vehicle};

/// Seed of every draw.
const SEED: u64 = 0x5EED_0024;
/// Mutants drawn.
const COUNT: usize = 240;
/// Length of the runs [s].
const RUN_S: f64 = 0.3;
/// Road friction drawn from ice to dry asphalt [-]
/// (docs/sources.md, slip-regime notes: 0.05–0.15 ice, 0.9–1.2 dry).
const MU: Range = Range::new(0.05, 1.2, "-", "ice to dry asphalt");
/// Wheel spin inertias drawn for the work budget, the range's bottom
/// decade and a half [kg m²] (the budget's bound is ≈ 0.0029 here).
const LIGHT_WHEEL: Range = Range::new(1e-4, 0.01, "kg m²", "light wheels");
/// Statuses of the README's exit-code table (code 3) and `ok`.
const STATUSES: &[&str] = &[
    "ok",
    "capsized",
    "diverged",
    "step_failure",
    "tire_lost",
    "chatter",
    "over_budget",
    "wheel_left_road",
    "suspension_bottomed",
];
/// Speed and yaw rate of the trim [m/s, rad/s]: the paper's Sec. VII turn.
const TRIM: (f64, f64) = (15.0, 0.075);

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../fixtures")
}

/// xorshift64*: a tiny deterministic generator.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    /// A value in `r`: log-uniform where the range is positive and spans
    /// more than a decade, else uniform.
    fn within(&mut self, r: &Range) -> f64 {
        let u = self.unit();
        if r.min > 0.0 && r.max / r.min > 10.0 {
            (r.min.ln() + u * (r.max / r.min).ln()).exp()
        } else {
            r.min + u * (r.max - r.min)
        }
    }
}

/// One drawn case: what was changed, the vehicle and manoeuvre texts.
struct Case {
    label: String,
    /// The drawn values, shown exactly as parsed in refusals.
    drawn: Vec<f64>,
    vehicle: String,
    manoeuvre: String,
}

/// The low-grip manoeuvres (friction patches, traction control, the splits).
fn low_grip() -> Vec<(String, Table)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(fixtures().join("manoeuvres/low_grip"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
        .iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            (name, std::fs::read_to_string(p).unwrap().parse().unwrap())
        })
        .collect()
}

/// `doc` with its road's one patch at friction `mu` and the run cut to [`RUN_S`].
fn on_road(doc: &Table, mu: f64) -> Table {
    let mut d = set(doc, "duration_s", RUN_S);
    if let Some(Value::Array(patches)) = d
        .get_mut("road")
        .and_then(Value::as_table_mut)
        .and_then(|r| r.get_mut("friction"))
        && let Some(Value::Table(p)) = patches.first_mut()
    {
        p.insert("scale".into(), Value::Float(mu));
    }
    d
}

/// The traction and distribution fields with their ranges.
fn controller_fields() -> Vec<(&'static str, Range)> {
    vec![
        ("rider.traction.drive_slip_target", SLIP_TARGET),
        ("rider.traction.brake_slip_target", SLIP_TARGET),
        ("rider.traction.kp", SLIP_GAIN),
        ("rider.traction.ki", SLIP_GAIN),
        ("rider.traction.min_speed_mps", MIN_SLIP_SPEED),
        ("rider.distribution.acceleration_filter_s", FILTER_TIME_S),
    ]
}

/// Draw [`COUNT`] cases: a low-grip manoeuvre on a random μ with one of its
/// controller fields drawn, and the vehicle with one field drawn in its
/// range (a quarter of them a light wheel, for the work budget).
fn draw(rng: &mut Rng) -> Vec<Case> {
    let vtext = std::fs::read_to_string(fixtures().join("vehicles/paper_awd.toml")).unwrap();
    let vdoc: Table = vtext.parse().unwrap();
    let (vfields, _) = concrete_fields(&vdoc, &vehicle_ranges());
    let manoeuvres = low_grip();
    (0..COUNT)
        .map(|_| {
            let (file, mdoc) = &manoeuvres[rng.below(manoeuvres.len())];
            let mu = rng.within(&MU);
            let mut mdoc = on_road(mdoc, mu);
            let mut label = format!("{file} μ = {mu:.3}");
            let mut drawn = vec![mu];
            let held: Vec<_> = controller_fields()
                .into_iter()
                .filter(|(f, _)| {
                    let parent = f.rsplit_once('.').unwrap().0;
                    range_walk::get(&mdoc, parent).is_some()
                })
                .collect();
            if !held.is_empty() {
                let (f, r) = held[rng.below(held.len())];
                let x = rng.within(&r);
                mdoc = set(&mdoc, f, x);
                drawn.push(x);
                label.push_str(&format!(", {f} = {x:.4}"));
            }
            let (field, x) = if rng.below(4) == 0 {
                let wheel = ["rear", "front"][rng.below(2)];
                (
                    format!("wheels.{wheel}.spin_inertia"),
                    rng.within(&LIGHT_WHEEL),
                )
            } else {
                let (f, r) = &vfields[rng.below(vfields.len())];
                (f.clone(), rng.within(r))
            };
            label.push_str(&format!(", {field} = {x:.4e}"));
            drawn.push(x);
            Case {
                label,
                drawn,
                vehicle: toml::to_string(&set(&vdoc, &field, x)).unwrap(),
                manoeuvre: toml::to_string(&mdoc).unwrap(),
            }
        })
        .collect()
}

/// The plausibility warnings a trim must carry, recomputed from its own
/// numbers: (what, whether it holds).
fn expected_warnings(r: &TrimReport, v: &Vehicle) -> [(&'static str, bool); 3] {
    let ideal = (r.speed_mps * r.yaw_rate_radps / v.gravity).atan();
    let arm = |w: &compare::analysis::trim_report::WheelReport, rho: f64| {
        w.fz_n > 0.0 && w.mx_nm.abs() / w.fz_n > rho
    };
    let g = &v.geometry;
    [
        (
            "leans out of its turn",
            ideal.abs() > STRAIGHT_LEAN_RAD && r.roll_rad * ideal < 0.0,
        ),
        (
            "steering torque",
            r.steer_torque_nm.abs() > RIDER_STEER_TORQUE_MAX_NM,
        ),
        (
            "overturning moment",
            arm(&r.rear, g.rear_crown_radius) || arm(&r.front, g.front_crown_radius),
        ),
    ]
}

/// What one case did: (command, end) and the faults found.
fn exercise(case: &Case) -> (Vec<(String, End)>, Vec<String>) {
    let mut faults = Vec::new();
    let v = match Vehicle::from_toml_str(&case.vehicle, Path::new("mutant.toml")) {
        Ok(v) => v,
        Err(e) => return (vec![("load".into(), End::Refused(e.to_string()))], faults),
    };
    let m = Manoeuvre::from_toml_str(&case.manoeuvre, Path::new("mutant.toml"))
        .expect("in-range controller fields load");
    let mut ends = Vec::new();
    let model = Model::new(&v, Options::default());
    let target = TrimTarget {
        speed: TRIM.0,
        yaw_rate: TRIM.1,
        front_split: v.drive.front_split,
    };
    ends.push((
        "trim".to_string(),
        match solve(&model, &target) {
            Ok(t) => {
                let report = TrimReport::new(&model, &t);
                for (what, holds) in expected_warnings(&report, &v) {
                    let warned = report.warnings.iter().any(|w| w.contains(what));
                    if holds != warned {
                        faults.push(format!("trim: `{what}` holds {holds}, warned {warned}"));
                    }
                }
                if report.warnings.is_empty() {
                    End::Ok
                } else {
                    End::Failed("warned".into(), report.warnings.join("; "))
                }
            }
            Err(e) => End::Failed("trim_failed".into(), e.to_string()),
        },
    ));
    for model in MODELS {
        let end = match single_run::simulate(&v, Path::new("mutant.toml"), &m, model) {
            Err(e) => End::Refused(e.to_string()),
            Ok(run) => {
                let r = &run.result;
                let csv = timeseries_csv_with_extras(&r.samples, None, &r.extra_columns, &r.extras);
                if csv.contains("NaN") || csv.contains("inf") {
                    faults.push(format!(
                        "{model}: a `{}` run's CSV holds NaN or inf",
                        r.status
                    ));
                }
                if !STATUSES.contains(&r.status.as_str()) && r.status != "not_started" {
                    faults.push(format!(
                        "{model}: status `{}` off the README's table",
                        r.status
                    ));
                }
                match &r.failure {
                    None => End::Ok,
                    Some(f) if f.status == compare::plant::Status::NotStarted => {
                        End::Refused(f.message.clone())
                    }
                    Some(f) => End::Failed(f.status.word().to_string(), f.message.clone()),
                }
            }
        };
        ends.push((format!("simulate {model}"), end));
    }
    (ends, faults)
}

#[test]
fn low_grip_controller_and_budget_mutants_end_by_name_with_their_warnings() {
    let mut rng = Rng(SEED);
    let cases = draw(&mut rng);
    let results = parallel_map(&cases, |_, c| exercise(c));
    let mut tally: BTreeMap<String, usize> = BTreeMap::new();
    let mut faults = Vec::new();
    let (mut budget_refusals, mut low_grip_ok, mut diverged) = (0, 0, 0);
    for (case, (ends, found)) in cases.iter().zip(&results) {
        faults.extend(found.iter().map(|f| format!("{}: {f}", case.label)));
        for (command, end) in ends {
            *tally
                .entry(format!("{command} {}", end.word()))
                .or_default() += 1;
            // Warnings list computed amounts; the user's values are drawn.
            let fault = match end {
                End::Failed(s, _) if s == "warned" || s == "trim_failed" => None,
                _ => end.fault(&case.drawn),
            };
            if let Some(f) = fault {
                faults.push(format!("{} {command}: {f}", case.label));
            }
            match end {
                End::Refused(m) if m.contains("substeps") => budget_refusals += 1,
                End::Failed(s, _) if s == "over_budget" => budget_refusals += 1,
                End::Failed(s, _) if s == "diverged" => diverged += 1,
                End::Ok if command.starts_with("simulate") => low_grip_ok += 1,
                _ => {}
            }
        }
    }
    println!("mutation outcomes: seed {SEED:#x}, {COUNT} mutants");
    for (k, n) in &tally {
        println!("  {k}: {n}");
    }
    println!(
        "  work-budget refusals and over_budget runs: {budget_refusals}; diverged: {diverged}; ok low-grip runs: {low_grip_ok}"
    );
    assert!(faults.is_empty(), "{}", faults.join("\n"));
    assert!(budget_refusals > 0, "no mutant reached the work budget");
    assert!(low_grip_ok > 0, "no low-grip run ended ok");
    assert!(
        tally.keys().any(|k| k == "trim warned"),
        "no mutant drew a plausibility warning"
    );
}
