//! MCAP logs read back with the mcap crate: channel names, encodings,
//! message counts, log times and values; deterministic bytes.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

use common::{Scratch, fixture};
use compare::analysis::comparison::compare;
use compare::plant::multibody_plant::{EXTRA_SIGNALS, MultibodyPlant};
use compare::report::mcap_log::{
    ERRORS_TOPIC, ErrorLog, MESSAGE_ENCODING, McapLogError, ModelLog, SCHEMA_ENCODING, mcap_bytes,
    write_mcap,
};
use compare::signals::{INPUT_SIGNALS, Part, SIGNALS};
use compare::symbolic_plant;
use compare::{Manoeuvre, Sample, run};
use serde_json::Value;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};

/// A 1 s steering pulse at 15 m/s on the symbolic model, 21 samples.
fn short_run() -> Vec<Sample> {
    let text = "name = \"pulse\"\ndescription = \"d\"\nduration_s = 1.0\noutput_rate_hz = 20.0\ncontrol_rate_hz = 100.0\n\
                [initial]\nspeed_mps = 15.0\n[inputs]\ntau_steer = { kind = \"pulse\", t0_s = 0.2, width_s = 0.3, amplitude = -1.0 }\n\
                [rider.speed]\ntarget = { kind = \"constant\", value = 15.0 }\n";
    let m = Manoeuvre::from_toml_str(text, Path::new("pulse.toml")).unwrap();
    let v = vehicle::Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    let model = Model::new(&v, Options::default());
    let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
    let r = run::run(&mut plant, &m);
    assert!(r.is_ok());
    r.samples
}

#[test]
fn a_log_reads_back_with_channels_counts_and_values() {
    let a = short_run();
    assert_eq!(a.len(), 21);
    let mut b = a.clone();
    for s in &mut b {
        s.observation.roll += 0.01;
    }
    let (_, points) = compare(("symbolic", &a), ("other", &b)).unwrap();
    let dir = Scratch::new("mcap");
    let path = dir.path().join("run.mcap");
    write_mcap(
        &path,
        &[
            ModelLog {
                model: "symbolic",
                samples: &a,
                scenes: &[],
                shapes: &[],
                extra_columns: &[],
                extras: &[],
            },
            ModelLog {
                model: "other",
                samples: &b,
                scenes: &[],
                shapes: &[],
                extra_columns: &[],
                extras: &[],
            },
        ],
        &[ErrorLog {
            reference: "symbolic",
            candidate: "other",
            points: &points,
        }],
    )
    .unwrap();
    let bytes = std::fs::read(&path).unwrap();
    let mut counts: BTreeMap<String, usize> = BTreeMap::new();
    let mut first: BTreeMap<String, (u64, Value)> = BTreeMap::new();
    let mut tenth_states = None;
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        let ch = &m.channel;
        assert_eq!(ch.message_encoding, MESSAGE_ENCODING);
        let schema = ch.schema.as_ref().expect("every channel has a schema");
        assert_eq!(schema.encoding, SCHEMA_ENCODING);
        let schema_json: Value = serde_json::from_slice(&schema.data).unwrap();
        assert_eq!(schema_json["type"], "object");
        let msg: Value = serde_json::from_slice(&m.data).unwrap();
        let n = counts.entry(ch.topic.clone()).or_insert(0);
        if *n == 10 && ch.topic == "/symbolic/states" {
            tenth_states = Some((m.log_time, msg.clone()));
        }
        *n += 1;
        first.entry(ch.topic.clone()).or_insert((m.log_time, msg));
    }
    let topics: Vec<&str> = counts.keys().map(String::as_str).collect();
    assert_eq!(
        topics,
        vec![
            ERRORS_TOPIC,
            "/other/inputs",
            "/other/states",
            "/other/tire_forces",
            "/symbolic/inputs",
            "/symbolic/states",
            "/symbolic/tire_forces",
        ]
    );
    assert!(counts.values().all(|&n| n == 21), "{counts:?}");
    let (t, states) = tenth_states.unwrap();
    // Sample 10 is at 0.5 s: 500 ms in nanoseconds.
    assert_eq!(t, 500_000_000);
    assert_eq!(states["t_s"].as_f64(), Some(a[10].t_s));
    assert_eq!(states["roll_rad"].as_f64(), Some(a[10].observation.roll));
    assert_eq!(states["speed_mps"].as_f64(), Some(a[10].observation.speed));
    let (_, tires) = &first["/symbolic/tire_forces"];
    assert_eq!(
        tires["rear"]["fz_n"].as_f64(),
        Some(a[0].observation.rear.fz)
    );
    let (_, errors) = &first[ERRORS_TOPIC];
    assert_eq!(errors["candidate"], "other");
    assert!((errors["roll_rad"].as_f64().unwrap() - 0.01).abs() < 1e-15);
    let (t0, inputs) = &first["/symbolic/inputs"];
    assert_eq!(*t0, 0);
    assert_eq!(inputs["tau_steer_nm"].as_f64(), Some(0.0));
}

#[test]
fn logs_are_deterministic_and_names_are_checked() {
    let a = short_run();
    let p = Path::new("x.mcap");
    let one = mcap_bytes(
        &[ModelLog {
            model: "symbolic",
            samples: &a,
            scenes: &[],
            shapes: &[],
            extra_columns: &[],
            extras: &[],
        }],
        &[],
        p,
    )
    .unwrap();
    let two = mcap_bytes(
        &[ModelLog {
            model: "symbolic",
            samples: &a,
            scenes: &[],
            shapes: &[],
            extra_columns: &[],
            extras: &[],
        }],
        &[],
        p,
    )
    .unwrap();
    assert_eq!(one, two);
    // Without comparisons there is no errors channel.
    let topics: Vec<String> = mcap::MessageStream::new(&one)
        .unwrap()
        .map(|m| m.unwrap().channel.topic.clone())
        .collect();
    assert!(!topics.iter().any(|t| t == ERRORS_TOPIC));
    assert!(matches!(
        mcap_bytes(
            &[ModelLog {
                model: "bad/name",
                samples: &a,
                scenes: &[],
                shapes: &[],
                extra_columns: &[],
                extras: &[],
            }],
            &[],
            p
        ),
        Err(McapLogError::BadModelName(_))
    ));
    let mut neg = a.clone();
    neg[0].t_s = -1.0;
    assert!(matches!(
        mcap_bytes(
            &[ModelLog {
                model: "m",
                samples: &neg,
                scenes: &[],
                shapes: &[],
                extra_columns: &[],
                extras: &[],
            }],
            &[],
            p
        ),
        Err(McapLogError::BadTime { .. })
    ));
}

/// A 1 s steering pulse on the full multibody machine: its own signals
/// beside the common ones.
fn multibody_run() -> compare::RunResult {
    let text = "name = \"pulse\"\ndescription = \"d\"\nduration_s = 1.0\noutput_rate_hz = 20.0\ncontrol_rate_hz = 100.0\n\
                [initial]\nspeed_mps = 15.0\n[inputs]\ntau_steer = { kind = \"pulse\", t0_s = 0.2, width_s = 0.3, amplitude = -1.0 }\n\
                [rider.speed]\ntarget = { kind = \"constant\", value = 15.0 }\n";
    let m = Manoeuvre::from_toml_str(text, Path::new("pulse.toml")).unwrap();
    let v = vehicle::Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    let mut plant = MultibodyPlant::for_manoeuvre(&v, &multibody::Config::default(), &m).unwrap();
    let r = run::run(&mut plant, &m);
    assert!(r.is_ok(), "{:?}", r.failure);
    r
}

/// Reference: the signal tables (`compare::signals::SIGNALS`,
/// `INPUT_SIGNALS`, the multibody plant's `EXTRA_SIGNALS`) and the run's
/// own numbers. Every signal of every table is in the log under its name
/// (a wheel's without its prefix, under `rear`/`front`), its schema says its
/// unit, and its value is the run's. Bug caught: a channel's field list
/// written by hand drifting from the CSV's, a signal logged under the other
/// wheel, the plant's own signals missing from the log.
#[test]
fn every_signal_of_the_tables_is_logged_under_its_name_with_its_value() {
    let r = multibody_run();
    let k = 10;
    let (s, extras) = (&r.samples[k], &r.extras[k]);
    let dir = Scratch::new("mcap-signals");
    let path = dir.path().join("run.mcap");
    let bytes = mcap_bytes(&[ModelLog::of_run("multibody", &r)], &[], &path).unwrap();
    let mut at_k: BTreeMap<String, (Value, Value)> = BTreeMap::new();
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    for m in mcap::MessageStream::new(&bytes).unwrap() {
        let m = m.unwrap();
        if m.channel.message_encoding != MESSAGE_ENCODING {
            continue; // the 3D scene, on protobuf schemas
        }
        let n = seen.entry(m.channel.topic.clone()).or_insert(0);
        if *n == k {
            let schema: Value =
                serde_json::from_slice(&m.channel.schema.as_ref().unwrap().data).unwrap();
            let msg: Value = serde_json::from_slice(&m.data).unwrap();
            at_k.insert(m.channel.topic.clone(), (schema, msg));
        }
        *n += 1;
    }
    assert_eq!(seen["/multibody/extras"], r.samples.len());
    let field = |topic: &str, wheel: Option<&str>, name: &str| {
        let (schema, msg) = &at_k[topic];
        let (props, msg) = match wheel {
            Some(w) => (&schema["properties"][w]["properties"], &msg[w]),
            None => (&schema["properties"], msg),
        };
        let description = props[name]["description"]
            .as_str()
            .unwrap_or("")
            .to_string();
        (description, msg[name].as_f64())
    };
    for sig in &SIGNALS {
        let (topic, wheel) = match sig.part {
            Part::Machine => ("/multibody/states", None),
            Part::Rear => ("/multibody/tire_forces", Some("rear")),
            Part::Front => ("/multibody/tire_forces", Some("front")),
        };
        let (d, x) = field(topic, wheel, sig.short_name());
        assert!(d.ends_with(&format!("[{}]", sig.unit)), "{}: {d}", sig.name);
        assert_eq!(x, Some((sig.get)(&s.observation)), "{}", sig.name);
    }
    for sig in &INPUT_SIGNALS {
        let (d, x) = field("/multibody/inputs", None, sig.name);
        assert!(d.ends_with(&format!("[{}]", sig.unit)), "{}: {d}", sig.name);
        assert_eq!(x, Some((sig.get)(&s.inputs)), "{}", sig.name);
    }
    assert_eq!(r.extra_columns.len(), EXTRA_SIGNALS.len());
    for (i, sig) in EXTRA_SIGNALS.iter().enumerate() {
        assert_eq!(r.extra_columns[i], sig.info());
        let (d, x) = field("/multibody/extras", None, sig.name);
        assert!(d.ends_with(&format!("[{}]", sig.unit)), "{}: {d}", sig.name);
        assert_eq!(x, Some(extras[i]), "{}", sig.name);
    }
    // A planted fault the check must see: the front's fz logged as the rear's.
    assert_ne!(s.observation.front.fz, s.observation.rear.fz);
}
