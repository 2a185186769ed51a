//! Runs as an MCAP file that Foxglove opens and plots as is: JSON messages
//! on JSON-schema channels, per model `/<model>/states`, `/<model>/inputs`,
//! `/<model>/tire_forces`, `/<model>/extras` (the plant's own signals, when
//! it has any), all from the signal tables ([`crate::signals`]), and
//! `/comparison/errors` when runs are compared;
//! and the 3D scene of every model that has one on Foxglove's well-known
//! protobuf schemas, `/<model>/tf` and `/<model>/scene` ([`mcap_scene`]).
//! Every message's log (and publish) time is its sample time in
//! nanoseconds. Uncompressed chunks; the same runs give the same bytes.

use std::collections::BTreeMap;
use std::io::Cursor;
use std::path::{Path, PathBuf};

use crate::signals::{self, INPUT_SIGNALS, Part, Signal, SignalInfo};
use foxglove::Encode;
use interface::{BodyShape, Scene};
use serde_json::{Map, Value, json};

use crate::analysis::comparison::ErrorPoint;
use crate::report::mcap_scene::{self, PathPieces, SCENE_SUFFIX, TF_SUFFIX};
use crate::report::output::{self, OutputError};
use crate::run::{RunResult, Sample};

/// Schema encoding of every channel.
pub const SCHEMA_ENCODING: &str = "jsonschema";
/// Message encoding of every channel.
pub const MESSAGE_ENCODING: &str = "json";
/// Topic of the comparison errors.
pub const ERRORS_TOPIC: &str = "/comparison/errors";
/// Suffix of the states topic, after `/<model>`.
pub const STATES_SUFFIX: &str = "states";
/// Suffix of the inputs topic.
pub const INPUTS_SUFFIX: &str = "inputs";
/// Suffix of the tire forces topic.
pub const TIRE_FORCES_SUFFIX: &str = "tire_forces";
/// Suffix of the topic of a plant's own signals (the multibody machine's
/// pitch, suspension travel, tire deflections …).
pub const EXTRAS_SUFFIX: &str = "extras";
/// Nanoseconds per second [ns/s].
const NS_PER_S: f64 = 1.0e9;

/// Why an MCAP file could not be made.
#[derive(Debug, thiserror::Error)]
pub enum McapLogError {
    /// A model name cannot be a topic segment.
    #[error("model name `{0}` cannot name an MCAP topic: use letters, digits, '_' and '-'")]
    BadModelName(String),
    /// A sample time cannot be a log time.
    #[error("sample time {t_s} s of `{topic}` cannot be a log time (finite, not negative)")]
    BadTime {
        /// The topic.
        topic: String,
        /// The time [s].
        t_s: f64,
    },
    /// The MCAP writer failed.
    #[error("{path}: MCAP writer: {message}")]
    Mcap {
        /// The file being made.
        path: PathBuf,
        /// The writer's message.
        message: String,
    },
    /// The file could not be written.
    #[error(transparent)]
    Output(#[from] OutputError),
}

/// One model's run to log.
#[derive(Debug, Clone, Copy)]
pub struct ModelLog<'a> {
    /// Model name: the first topic segment.
    pub model: &'a str,
    /// Its samples.
    pub samples: &'a [Sample],
    /// Where its parts were, one per sample (empty: no 3D scene).
    pub scenes: &'a [Scene],
    /// What its parts look like.
    pub shapes: &'a [BodyShape],
    /// The plant's own signals (empty: no `/<model>/extras` channel).
    pub extra_columns: &'a [SignalInfo],
    /// Their values, one row per sample.
    pub extras: &'a [Vec<f64>],
}

impl<'a> ModelLog<'a> {
    /// The log of `run` under the name `model`.
    pub fn of_run(model: &'a str, run: &'a RunResult) -> Self {
        Self {
            model,
            samples: &run.samples,
            scenes: &run.scenes,
            shapes: &run.shapes,
            extra_columns: &run.extra_columns,
            extras: &run.extras,
        }
    }
}

/// One comparison's errors to log.
#[derive(Debug, Clone, Copy)]
pub struct ErrorLog<'a> {
    /// Reference model.
    pub reference: &'a str,
    /// Candidate model.
    pub candidate: &'a str,
    /// Errors on the common time base.
    pub points: &'a [ErrorPoint],
}

/// A message field: name, description with unit, reader.
type Field<T> = (&'static str, &'static str, fn(&T) -> f64);

/// Fields of `/<model>/states` besides the machine's signals of the table:
/// the time, and roll and steer in degrees for plotting (degrees at the edge).
const STATE_EDGE_FIELDS: &[Field<Sample>] = &[
    ("t_s", "time [s]", |s| s.t_s),
    ("roll_deg", "roll φ [deg]", |s| {
        s.observation.roll.to_degrees()
    }),
    ("steer_deg", "steer δ [deg]", |s| {
        s.observation.steer.to_degrees()
    }),
];

/// A field's description with its unit, `meaning [unit]`.
fn described(description: &str, unit: &str) -> String {
    format!("{description} [{unit}]")
}

/// A JSON-schema property of a numeric field.
fn number_property(description: &str) -> Value {
    json!({ "type": ["number", "null"], "description": description })
}

/// The properties of `/<model>/states`: [`STATE_EDGE_FIELDS`] and the
/// machine's signals of [`SIGNALS`] ([`Part::Machine`]).
fn state_properties() -> Map<String, Value> {
    let mut p = number_properties(STATE_EDGE_FIELDS);
    for sig in signals::of_part(Part::Machine) {
        p.insert(
            sig.name.to_string(),
            number_property(&described(sig.description, sig.unit)),
        );
    }
    p
}

/// The properties of one wheel in `/<model>/tire_forces`: the rear wheel's
/// signals of [`SIGNALS`] without their prefix (the front's are the same).
fn wheel_properties() -> Map<String, Value> {
    signals::of_part(Part::Rear)
        .map(|sig| {
            let meaning = sig
                .description
                .strip_prefix("rear ")
                .unwrap_or(sig.description);
            (
                sig.short_name().to_string(),
                number_property(&described(meaning, sig.unit)),
            )
        })
        .collect()
}

/// The properties of `/<model>/inputs`: the time and [`INPUT_SIGNALS`].
fn input_properties() -> Map<String, Value> {
    let mut p = number_properties(&STATE_EDGE_FIELDS[..1]);
    for sig in &INPUT_SIGNALS {
        p.insert(
            sig.name.to_string(),
            number_property(&described(sig.description, sig.unit)),
        );
    }
    p
}

/// Fields of `/comparison/errors` (besides the model names).
const ERROR_FIELDS: &[Field<ErrorPoint>] = &[
    ("t_s", "time [s]", |e| e.t_s),
    (
        "roll_rad",
        "roll error, candidate − reference [rad]",
        |e| e.roll_rad,
    ),
    ("roll_deg", "roll error [deg]", |e| e.roll_rad.to_degrees()),
    ("steer_rad", "steer error [rad]", |e| e.steer_rad),
    ("steer_deg", "steer error [deg]", |e| {
        e.steer_rad.to_degrees()
    }),
    ("yaw_rate_radps", "yaw-rate error [rad/s]", |e| {
        e.yaw_rate_radps
    }),
    (
        "distance_m",
        "distance between the paths at equal time [m]",
        |e| e.distance_m,
    ),
    ("heading_rad", "heading difference, wrapped [rad]", |e| {
        e.heading_rad
    }),
    ("fz_rear_n", "rear vertical load error [N]", |e| e.fz_rear_n),
    ("fz_front_n", "front vertical load error [N]", |e| {
        e.fz_front_n
    }),
];

/// JSON-schema properties of numeric fields.
fn number_properties<T>(fields: &[Field<T>]) -> Map<String, Value> {
    fields
        .iter()
        .map(|(name, desc, _)| (name.to_string(), number_property(desc)))
        .collect()
}

/// A JSON schema of an object with `properties`.
fn object_schema(title: &str, properties: Map<String, Value>) -> Value {
    json!({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "title": title,
        "type": "object",
        "properties": properties,
    })
}

/// The numeric fields of `x` as a JSON object (non-finite numbers are null).
fn numbers<T>(fields: &[Field<T>], x: &T) -> Map<String, Value> {
    fields
        .iter()
        .map(|(name, _, f)| (name.to_string(), Value::from(f(x))))
        .collect()
}

/// Whether `name` can be a topic segment.
fn valid_model_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-'))
}

/// Log time of a sample time [ns].
pub fn log_time(topic: &str, t_s: f64) -> Result<u64, McapLogError> {
    if !t_s.is_finite() || t_s < 0.0 || t_s * NS_PER_S > u64::MAX as f64 {
        return Err(McapLogError::BadTime {
            topic: topic.to_string(),
            t_s,
        });
    }
    Ok((t_s * NS_PER_S).round() as u64)
}

/// The plot channels of one model, in the order [`plot_messages`] gives
/// their messages: topic suffix, schema name, JSON schema.
pub fn plot_channels() -> [(&'static str, &'static str, Value); 3] {
    let wheel = object_schema("awd.Wheel", wheel_properties());
    let mut tire_props = Map::new();
    tire_props.insert(
        "t_s".to_string(),
        json!({ "type": "number", "description": "time [s]" }),
    );
    tire_props.insert("rear".to_string(), wheel.clone());
    tire_props.insert("front".to_string(), wheel);
    [
        (
            STATES_SUFFIX,
            "awd.States",
            object_schema("awd.States", state_properties()),
        ),
        (
            INPUTS_SUFFIX,
            "awd.Inputs",
            object_schema("awd.Inputs", input_properties()),
        ),
        (
            TIRE_FORCES_SUFFIX,
            "awd.TireForces",
            object_schema("awd.TireForces", tire_props),
        ),
    ]
}

/// The signals of `part` in `x` as JSON fields, without the part's prefix
/// when `short` (non-finite numbers are null).
fn signal_numbers<T>(
    table: impl Iterator<Item = &'static Signal<T>>,
    x: &T,
    short: bool,
    into: &mut Map<String, Value>,
) where
    T: 'static,
{
    for sig in table {
        let name = if short { sig.short_name() } else { sig.name };
        into.insert(name.to_string(), Value::from((sig.get)(x)));
    }
}

/// The plot messages of one sample, in [`plot_channels`] order.
pub fn plot_messages(s: &Sample) -> [Map<String, Value>; 3] {
    let mut states = numbers(STATE_EDGE_FIELDS, s);
    signal_numbers(
        signals::of_part(Part::Machine),
        &s.observation,
        false,
        &mut states,
    );
    let mut inputs = numbers(&STATE_EDGE_FIELDS[..1], s);
    signal_numbers(INPUT_SIGNALS.iter(), &s.inputs, false, &mut inputs);
    let mut tires = Map::new();
    tires.insert("t_s".to_string(), Value::from(s.t_s));
    for (part, key) in [(Part::Rear, "rear"), (Part::Front, "front")] {
        let mut wheel = Map::new();
        signal_numbers(signals::of_part(part), &s.observation, true, &mut wheel);
        tires.insert(key.to_string(), Value::Object(wheel));
    }
    [states, inputs, tires]
}

/// The channel of the plant's own signals `extra`: topic suffix, schema
/// name and schema, as [`plot_channels`] gives the others.
pub fn extras_channel(extra: &[SignalInfo]) -> (&'static str, &'static str, Value) {
    (EXTRAS_SUFFIX, EXTRAS_SCHEMA, extras_schema(extra))
}

/// The schema name of `/<model>/extras`.
const EXTRAS_SCHEMA: &str = "awd.Extras";

/// The schema of `/<model>/extras`: the time and the plant's own signals.
fn extras_schema(extra: &[SignalInfo]) -> Value {
    let mut p = number_properties(&STATE_EDGE_FIELDS[..1]);
    for c in extra {
        p.insert(
            c.name.to_string(),
            number_property(&described(c.description, c.unit)),
        );
    }
    object_schema(EXTRAS_SCHEMA, p)
}

/// The message of `/<model>/extras` at time `t_s` [s] with `row`'s values.
pub fn extras_message(t_s: f64, extra: &[SignalInfo], row: &[f64]) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("t_s".to_string(), Value::from(t_s));
    for (c, x) in extra.iter().zip(row) {
        m.insert(c.name.to_string(), Value::from(*x));
    }
    m
}

/// A channel being written: its id and next sequence number.
struct Channel {
    id: u16,
    sequence: u32,
}

/// Writes channels and messages into an in-memory MCAP.
struct Log {
    writer: mcap::Writer<Cursor<Vec<u8>>>,
    path: PathBuf,
}

impl Log {
    fn err(&self, e: mcap::McapError) -> McapLogError {
        McapLogError::Mcap {
            path: self.path.clone(),
            message: e.to_string(),
        }
    }

    fn channel(
        &mut self,
        topic: &str,
        schema_name: &str,
        schema: &Value,
    ) -> Result<Channel, McapLogError> {
        let data = serde_json::to_vec(schema).unwrap_or_default();
        let schema_id = self
            .writer
            .add_schema(schema_name, SCHEMA_ENCODING, &data)
            .map_err(|e| self.err(e))?;
        let id = self
            .writer
            .add_channel(schema_id, topic, MESSAGE_ENCODING, &BTreeMap::new())
            .map_err(|e| self.err(e))?;
        Ok(Channel { id, sequence: 0 })
    }

    /// A channel of a Foxglove well-known type `T` (protobuf).
    fn typed_channel<T: Encode>(&mut self, topic: &str) -> Result<Channel, McapLogError> {
        let Some(schema) = T::get_schema() else {
            return Err(McapLogError::Mcap {
                path: self.path.clone(),
                message: format!("{topic}: the message type has no schema"),
            });
        };
        let schema_id = self
            .writer
            .add_schema(&schema.name, &schema.encoding, &schema.data)
            .map_err(|e| self.err(e))?;
        let id = self
            .writer
            .add_channel(
                schema_id,
                topic,
                &T::get_message_encoding(),
                &BTreeMap::new(),
            )
            .map_err(|e| self.err(e))?;
        Ok(Channel { id, sequence: 0 })
    }

    /// Write `message` (a Foxglove type) at log time `time` [ns].
    fn typed<T: Encode>(
        &mut self,
        ch: &mut Channel,
        topic: &str,
        time: u64,
        message: &T,
    ) -> Result<(), McapLogError> {
        let data = mcap_scene::encode(message).map_err(|e| McapLogError::Mcap {
            path: self.path.clone(),
            message: format!("{topic}: {e}"),
        })?;
        self.write(ch, time, &data)
    }

    fn message(
        &mut self,
        ch: &mut Channel,
        topic: &str,
        t_s: f64,
        body: &Map<String, Value>,
    ) -> Result<(), McapLogError> {
        let time = log_time(topic, t_s)?;
        let data = serde_json::to_vec(body).unwrap_or_default();
        self.write(ch, time, &data)
    }

    fn write(&mut self, ch: &mut Channel, time: u64, data: &[u8]) -> Result<(), McapLogError> {
        let header = mcap::records::MessageHeader {
            channel_id: ch.id,
            sequence: ch.sequence,
            log_time: time,
            publish_time: time,
        };
        ch.sequence = ch.sequence.wrapping_add(1);
        self.writer
            .write_to_known_channel(&header, data)
            .map_err(|e| self.err(e))
    }

    /// The 3D scene of model `m` in lane `lane`: the transforms at every
    /// sample, the shapes once, the contacts at every sample and the path in
    /// pieces of [`PATH_PIECE_SAMPLES`].
    fn scene(&mut self, m: &ModelLog, lane: usize) -> Result<(), McapLogError> {
        if m.scenes.is_empty() || m.scenes.len() != m.samples.len() {
            return Ok(());
        }
        let tf_topic = format!("/{}/{TF_SUFFIX}", m.model);
        let scene_topic = format!("/{}/{SCENE_SUFFIX}", m.model);
        let mut tf = self.typed_channel::<foxglove::messages::FrameTransforms>(&tf_topic)?;
        let mut sc = self.typed_channel::<foxglove::messages::SceneUpdate>(&scene_topic)?;
        let mut path = PathPieces::default();
        let last = m.samples.len() - 1;
        for (i, (s, scene)) in m.samples.iter().zip(m.scenes).enumerate() {
            let ns = log_time(&tf_topic, s.t_s)?;
            let transforms = mcap_scene::transforms(m.model, lane, scene, ns);
            self.typed(&mut tf, &tf_topic, ns, &transforms)?;
            if i == 0 {
                let shapes = mcap_scene::shapes_update(m.model, m.shapes, ns);
                self.typed(&mut sc, &scene_topic, ns, &shapes)?;
            }
            let contacts = mcap_scene::contacts_update(m.model, scene, ns);
            self.typed(&mut sc, &scene_topic, ns, &contacts)?;
            if let Some((k, piece)) = path.push([s.observation.x, s.observation.y], i == last) {
                let update = mcap_scene::path_update(m.model, k, &piece, ns);
                self.typed(&mut sc, &scene_topic, ns, &update)?;
            }
        }
        Ok(())
    }
}

/// The MCAP bytes of `models` and `errors`; `path` names the file in errors.
pub fn mcap_bytes(
    models: &[ModelLog],
    errors: &[ErrorLog],
    path: &Path,
) -> Result<Vec<u8>, McapLogError> {
    for m in models {
        if !valid_model_name(m.model) {
            return Err(McapLogError::BadModelName(m.model.to_string()));
        }
    }
    let writer = mcap::WriteOptions::new()
        .compression(None)
        .profile("")
        .create(Cursor::new(Vec::new()))
        .map_err(|e| McapLogError::Mcap {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
    let mut log = Log {
        writer,
        path: path.to_path_buf(),
    };
    for (lane, m) in models.iter().enumerate() {
        log.scene(m, lane)?;
    }
    for m in models {
        let mut channels = Vec::with_capacity(3);
        for (suffix, name, schema) in plot_channels() {
            let topic = format!("/{}/{suffix}", m.model);
            channels.push((log.channel(&topic, name, &schema)?, topic));
        }
        for s in m.samples {
            for ((ch, topic), body) in channels.iter_mut().zip(plot_messages(s)) {
                log.message(ch, topic, s.t_s, &body)?;
            }
        }
        if !m.extra_columns.is_empty() {
            let (suffix, name, schema) = extras_channel(m.extra_columns);
            let topic = format!("/{}/{suffix}", m.model);
            let mut ch = log.channel(&topic, name, &schema)?;
            for (s, row) in m.samples.iter().zip(m.extras) {
                let body = extras_message(s.t_s, m.extra_columns, row);
                log.message(&mut ch, &topic, s.t_s, &body)?;
            }
        }
    }
    if !errors.is_empty() {
        let mut props = number_properties(ERROR_FIELDS);
        for name in ["reference", "candidate"] {
            props.insert(
                name.to_string(),
                json!({ "type": "string", "description": format!("{name} model") }),
            );
        }
        let schema = object_schema("awd.ComparisonErrors", props);
        let mut ch = log.channel(ERRORS_TOPIC, "awd.ComparisonErrors", &schema)?;
        for e in errors {
            for p in e.points {
                let mut body = numbers(ERROR_FIELDS, p);
                body.insert("reference".to_string(), Value::from(e.reference));
                body.insert("candidate".to_string(), Value::from(e.candidate));
                log.message(&mut ch, ERRORS_TOPIC, p.t_s, &body)?;
            }
        }
    }
    log.writer.finish().map_err(|e| log.err(e))?;
    Ok(log.writer.into_inner().into_inner())
}

/// Write `models` and `errors` to the MCAP file `path`, atomically.
pub fn write_mcap(
    path: &Path,
    models: &[ModelLog],
    errors: &[ErrorLog],
) -> Result<(), McapLogError> {
    let bytes = mcap_bytes(models, errors, path)?;
    output::write_atomic(path, &bytes)?;
    Ok(())
}
