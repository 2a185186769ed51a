//! Mutation test of the input files (issue 9, item 7): every shipped vehicle
//! and manoeuvre file is mutated field by field (deleted, 0, negated, NaN,
//! ±inf, 1e30, 1e-30, wrong type), given an unknown key, truncated, emptied
//! and replaced by binary noise; what the loaders accept is trimmed,
//! linearized and simulated for a short bounded run on both models.
//!
//! Reference: the contract of issue 9, not the code's output. Asserts no
//! panic, no run past its model's work budget (counted in integration steps
//! and engine steps, never in wall-clock time, so that the verdict does not
//! depend on the machine's load), no NaN or inf in any output of a run
//! whose status is `ok`, and that every refusal names a field (a whole-file
//! mutation may name a line and column instead). Bugs it catches: a range
//! check removed or widened to let 1e30 / 1e-30 through into a hang or a
//! silent nonsense result, a loader that panics on odd input, a refusal that
//! only says "invalid value". Seeded and deterministic: the counts it prints
//! (`--nocapture`) are the same on every machine.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use compare::parallel::parallel_map;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{self, RunResult, STATUS_OK};
use compare::scenario::manoeuvre::{Manoeuvre, ManoeuvreError};
use compare::scenario::sweep::{SweepManoeuvre, is_sweep_text};
use compare::symbolic_plant;
use symbolic::sim::SimConfig;
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options, linearize};
use toml::{Table, Value};
use vehicle::{Vehicle, VehicleError};

/// Seed of the truncation points and the binary noise.
const SEED: u64 = 0x5EED_0009;
/// Length of the bounded simulations [s].
const SHORT_RUN_S: f64 = 0.5;
/// Truncation points per file.
const TRUNCATIONS: usize = 6;
/// Binary-noise files per input file.
const NOISE_FILES: usize = 2;
/// Length of one binary-noise file [bytes].
const NOISE_BYTES: usize = 256;
/// Speed of the trim and the linearization [m/s].
const TRIM_SPEED_MPS: f64 = 15.0;
/// Yaw rate of the turning trim [rad/s] (the paper's Sec. VII turn).
const TRIM_YAW_RATE: f64 = 0.075;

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
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// One step of a path into a TOML document.
#[derive(Clone, Debug)]
enum Key {
    Name(String),
    Index(usize),
}

fn path_text(path: &[Key]) -> String {
    let mut s = String::new();
    for k in path {
        match k {
            Key::Name(n) if s.is_empty() => s.push_str(n),
            Key::Name(n) => s.push_str(&format!(".{n}")),
            Key::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// Every leaf (non-table, non-array value) and every table of `v`.
fn walk(v: &Value, path: &mut Vec<Key>, leaves: &mut Vec<Vec<Key>>, tables: &mut Vec<Vec<Key>>) {
    match v {
        Value::Table(t) => {
            tables.push(path.clone());
            for (k, x) in t {
                path.push(Key::Name(k.clone()));
                walk(x, path, leaves, tables);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Key::Index(i));
                walk(x, path, leaves, tables);
                path.pop();
            }
        }
        _ => leaves.push(path.clone()),
    }
}

fn at<'a>(v: &'a mut Value, path: &[Key]) -> &'a mut Value {
    path.iter().fold(v, |v, k| match (k, v) {
        (Key::Name(n), Value::Table(t)) => t.get_mut(n).expect("path exists"),
        (Key::Index(i), Value::Array(a)) => &mut a[*i],
        _ => panic!("bad path"),
    })
}

/// The mutated texts of one file, each with a label and whether it
/// mutates a single field (so that its refusal must name a field).
fn mutants(text: &str, rng: &mut Rng) -> Vec<(String, String, bool)> {
    let doc: Value = Value::Table(text.parse::<Table>().expect("fixture parses"));
    let (mut leaves, mut tables) = (Vec::new(), Vec::new());
    walk(&doc, &mut Vec::new(), &mut leaves, &mut tables);
    let mut out = Vec::new();
    let emit = |d: &Value, label: String, out: &mut Vec<(String, String, bool)>| {
        let t = toml::to_string(d).expect("mutant serializes");
        out.push((label, t, true));
    };
    for path in &leaves {
        let name = path_text(path);
        let mut d = doc.clone();
        let x = at(&mut d, path).clone();
        match path.split_last() {
            Some((Key::Name(last), parent)) => {
                if let Value::Table(t) = at(&mut d, parent) {
                    t.remove(last);
                }
                emit(&d, format!("{name}: deleted"), &mut out);
            }
            Some((Key::Index(i), parent)) => {
                if let Value::Array(a) = at(&mut d, parent) {
                    a.remove(*i);
                }
                emit(&d, format!("{name}: deleted"), &mut out);
            }
            None => {}
        }
        let magnitude = x.as_float().or(x.as_integer().map(|i| i as f64));
        let mut values: Vec<(Value, &str)> = vec![
            (Value::Float(0.0), "0"),
            (
                Value::Float(-magnitude.filter(|m| *m != 0.0).unwrap_or(1.0).abs()),
                "negative",
            ),
            (Value::Float(f64::NAN), "NaN"),
            (Value::Float(f64::INFINITY), "inf"),
            (Value::Float(f64::NEG_INFINITY), "-inf"),
            (Value::Float(1e30), "1e30"),
            (Value::Float(1e-30), "1e-30"),
        ];
        values.push(if x.is_str() {
            (Value::Integer(7), "wrong type")
        } else {
            (Value::String("wrong".into()), "wrong type")
        });
        for (v, label) in values {
            let mut d = doc.clone();
            *at(&mut d, path) = v;
            emit(&d, format!("{name}: {label}"), &mut out);
        }
    }
    for path in &tables {
        let mut d = doc.clone();
        if let Value::Table(t) = at(&mut d, path) {
            t.insert("unknown_key".into(), Value::Float(1.0));
        }
        let name = path_text(path);
        let name = if name.is_empty() { "(top)" } else { &name };
        emit(&d, format!("{name}: unknown key"), &mut out);
    }
    out.push(("(file): empty".into(), String::new(), false));
    for _ in 0..TRUNCATIONS {
        let mut cut = rng.below(text.len());
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        out.push((
            format!("(file): truncated at {cut}"),
            text[..cut].to_string(),
            false,
        ));
    }
    for k in 0..NOISE_FILES {
        let bytes: Vec<u8> = (0..NOISE_BYTES).map(|_| rng.next() as u8).collect();
        let noise = String::from_utf8_lossy(&bytes).into_owned();
        out.push((format!("(file): binary noise {k}"), noise, false));
    }
    out
}

/// What happened to one mutant.
#[derive(Debug)]
enum Outcome {
    /// Refused by the loader; whether the message names a field, and
    /// whether it gives a line and column (a TOML syntax error).
    Refused {
        names_field: bool,
        located: bool,
        message: String,
    },
    /// Loaded; the statuses of what ran on it (`ok` or a failure word).
    Ran(Vec<String>),
}

/// Whether a vehicle refusal names a field.
fn vehicle_names_field(e: &VehicleError) -> bool {
    match e {
        VehicleError::Invalid { field, .. } => !field.is_empty(),
        VehicleError::Parse { message, .. } => message.contains("field `"),
        VehicleError::Io { .. } => false,
    }
}

/// Whether a manoeuvre refusal names a field.
fn manoeuvre_names_field(e: &ManoeuvreError) -> bool {
    match e {
        ManoeuvreError::Invalid { field, .. } => !field.is_empty(),
        ManoeuvreError::Parse { field, .. } => field.as_deref().is_some_and(|f| !f.is_empty()),
        ManoeuvreError::Io { .. } => false,
    }
}

/// Whether every number of a serializable output is finite (serde_json
/// writes NaN and inf as null).
fn all_finite(x: &impl serde::Serialize) -> bool {
    fn finite(v: &serde_json::Value) -> bool {
        match v {
            serde_json::Value::Null => false,
            serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
            serde_json::Value::Array(a) => a.iter().all(finite),
            serde_json::Value::Object(o) => o.values().all(finite),
            _ => true,
        }
    }
    serde_json::to_value(x).is_ok_and(|v| finite(&v))
}

/// The status of a run, after checking that an `ok` run is all finite.
fn checked(label: &str, what: &str, r: &RunResult) -> String {
    if r.status == STATUS_OK {
        for s in &r.samples {
            assert!(
                all_finite(&s.observation) && all_finite(&s.inputs),
                "{label}: {what} ok but non-finite output at t = {}",
                s.t_s
            );
        }
        for row in &r.extras {
            assert!(row.iter().all(|x| x.is_finite()), "{label}: {what} extras");
        }
    }
    format!("{what} {}", r.status)
}

/// `m` cut to [`SHORT_RUN_S`] (a whole number of control periods).
fn shortened(m: &Manoeuvre) -> Manoeuvre {
    let mut s = m.clone();
    let ticks = (SHORT_RUN_S * s.control_rate_hz).round().max(1.0);
    s.duration_s = s.duration_s.min(ticks / s.control_rate_hz);
    s
}

/// Trim and linearize `v` (when `trim`; a manoeuvre mutant does not change
/// them), and run `m` (shortened) on both models of `v`.
fn exercise(label: &str, v: &Vehicle, m: &Manoeuvre, trim: bool) -> Vec<String> {
    let model = Model::new(v, Options::default());
    let mut statuses = Vec::new();
    if trim {
        statuses.extend(trim_and_linearize(label, &model, v));
    }
    let short = shortened(m);
    let config = SimConfig::default();
    let mut plant = symbolic_plant(&model, &short.initial, config);
    statuses.push(checked(label, "symbolic", &run::run(&mut plant, &short)));
    let (steps, _) = plant.work();
    assert!(
        steps <= config.budget.max_steps,
        "{label}: symbolic took {steps} integration steps, past its budget of {}",
        config.budget.max_steps
    );
    if v.multibody.is_some() {
        let config = multibody::Config::default();
        match MultibodyPlant::new(v, &config, &short.initial) {
            Ok(mut p) => {
                statuses.push(checked(label, "multibody", &run::run(&mut p, &short)));
                // The machine's budget: on average at most
                // `max_substeps_per_step` engine steps per step of dt_s.
                let w = p.machine().work();
                let budget = config.max_substeps_per_step * w.steps.max(1) as f64;
                assert!(
                    w.substeps as f64 <= budget,
                    "{label}: multibody took {} engine steps for {} steps, past its budget of {budget}",
                    w.substeps,
                    w.steps
                );
            }
            Err(_) => statuses.push("multibody not_started".to_string()),
        }
    }
    statuses
}

/// The statuses of a turning trim and a straight-running linearization.
fn trim_and_linearize(label: &str, model: &Model, v: &Vehicle) -> Vec<String> {
    let mut statuses = Vec::new();
    let target = TrimTarget {
        speed: TRIM_SPEED_MPS,
        yaw_rate: TRIM_YAW_RATE,
        front_split: v.drive.front_split,
    };
    statuses.push(match solve(model, &target) {
        Ok(t) => {
            assert!(all_finite(&t.inputs) && t.roll.is_finite() && t.steer.is_finite());
            "trim ok".to_string()
        }
        Err(_) => "trim failed".to_string(),
    });
    statuses.push(match linearize::straight(model, TRIM_SPEED_MPS) {
        Ok(l) => {
            assert!(
                l.eigen.iter().all(|e| e.re.is_finite() && e.im.is_finite()),
                "{label}: non-finite eigenvalue"
            );
            "linearize ok".to_string()
        }
        Err(_) => "linearize failed".to_string(),
    });
    statuses
}

/// Load a manoeuvre or sweep file's text; a sweep's first point is run.
fn load_manoeuvre(text: &str, file: &Path, sweep: bool) -> Result<Manoeuvre, ManoeuvreError> {
    if sweep {
        SweepManoeuvre::from_toml_str(text, file).map(|s| s.point(0).expect("one point at least"))
    } else {
        Manoeuvre::from_toml_str(text, file)
    }
}

/// One mutant: label, text, whether it mutates the whole file, and the
/// manoeuvre file it comes from (with whether it is a sweep); `None` for the vehicle.
type Case = (String, String, bool, Option<(PathBuf, bool)>);

#[derive(Default)]
struct Tally {
    refused: usize,
    refused_by_position: usize,
    loaded: usize,
    statuses: BTreeMap<String, usize>,
}

impl Tally {
    fn add(&mut self, label: &str, whole_file: bool, o: &Outcome, failures: &mut Vec<String>) {
        match o {
            Outcome::Refused {
                names_field,
                located,
                message,
            } => {
                self.refused += 1;
                if !names_field {
                    if whole_file && *located {
                        self.refused_by_position += 1;
                    } else {
                        failures.push(format!("{label}: refusal names no field: {message}"));
                    }
                }
            }
            Outcome::Ran(s) => {
                self.loaded += 1;
                for x in s {
                    *self.statuses.entry(x.clone()).or_default() += 1;
                }
            }
        }
    }
}

#[test]
fn mutated_inputs_are_refused_by_name_or_run_cleanly() {
    let started = Instant::now();
    let mut rng = Rng(SEED);
    let base_vehicle = Vehicle::from_file(fixtures().join("vehicles/paper_awd.toml")).unwrap();
    let base_manoeuvre =
        Manoeuvre::from_file(fixtures().join("manoeuvres/minor_steer_torque.toml")).unwrap();

    // Vehicle mutants, run under the shortened minor steering manoeuvre.
    let vtext = std::fs::read_to_string(fixtures().join("vehicles/paper_awd.toml")).unwrap();
    let mut cases: Vec<Case> = mutants(&vtext, &mut rng)
        .into_iter()
        .map(|(l, t, single)| (format!("paper_awd.toml {l}"), t, !single, None))
        .collect();
    // Manoeuvre mutants, run on the default machine.
    let mut names: Vec<PathBuf> = std::fs::read_dir(fixtures().join("manoeuvres"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    names.sort();
    for p in &names {
        let text = std::fs::read_to_string(p).unwrap();
        let sweep = is_sweep_text(&text);
        let file = p.file_name().unwrap().to_string_lossy().to_string();
        for (l, t, single) in mutants(&text, &mut rng) {
            cases.push((format!("{file} {l}"), t, !single, Some((p.clone(), sweep))));
        }
    }

    let results = parallel_map(&cases, |_, (label, text, _, manoeuvre)| match manoeuvre {
        None => match Vehicle::from_toml_str(text, Path::new("mutant.toml")) {
            Err(e) => Outcome::Refused {
                names_field: vehicle_names_field(&e),
                located: matches!(e, VehicleError::Parse { .. }),
                message: e.to_string(),
            },
            Ok(v) => Outcome::Ran(exercise(label, &v, &base_manoeuvre, true)),
        },
        Some((_, sweep)) => match load_manoeuvre(text, Path::new("mutant.toml"), *sweep) {
            Err(e) => Outcome::Refused {
                names_field: manoeuvre_names_field(&e),
                located: matches!(e, ManoeuvreError::Parse { .. }),
                message: e.to_string(),
            },
            Ok(m) => Outcome::Ran(exercise(label, &base_vehicle, &m, false)),
        },
    });

    let (mut vt, mut mt) = (Tally::default(), Tally::default());
    let mut failures = Vec::new();
    for ((label, _, whole_file, manoeuvre), outcome) in cases.iter().zip(&results) {
        let tally = if manoeuvre.is_none() {
            &mut vt
        } else {
            &mut mt
        };
        tally.add(label, *whole_file, outcome, &mut failures);
    }
    for (what, t) in [("vehicle", &vt), ("manoeuvre", &mt)] {
        println!(
            "{what} mutants: {} refused ({} of them whole-file, located by line), {} loaded",
            t.refused, t.refused_by_position, t.loaded
        );
        for (status, n) in &t.statuses {
            println!("  {what} {status}: {n}");
        }
    }
    println!(
        "mutation test took {:.1} s",
        started.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The loaders must refuse the bulk of the nonsense: every field gets
    // NaN, ±inf and a wrong type, at least four of its nine mutants.
    assert!(vt.refused > vt.loaded && mt.refused > mt.loaded);
}
