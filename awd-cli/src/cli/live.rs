//! `awd simulate --live [PORT]`: the run served while it goes over the
//! Foxglove WebSocket protocol on 127.0.0.1, on the channels of `run.mcap`
//! (the 3D scene, the plots and the plant's own signals), paced at real time or as fast as it goes.

use std::sync::Arc;
use std::thread;
use std::time::{Duration, Instant};

use anyhow::{Context as _, Result};
use clap::ValueEnum;
use foxglove::messages::{FrameTransforms, SceneUpdate};
use foxglove::{Context, Encode, PartialMetadata, RawChannel, Schema, WebSocketServerHandle};

use compare::Sample;
use compare::report::mcap_log::{self, log_time};
use compare::report::mcap_scene::{self, PathPieces, SCENE_SUFFIX, TF_SUFFIX};
use compare::run::Observer;
use compare::signals::SignalInfo;
use interface::{BodyShape, Scene};

/// The host the live view binds to: this machine only.
pub(crate) const LIVE_HOST: &str = "127.0.0.1";
/// Simulated time between two sendings of the shapes, for viewers that
/// join late (nothing is kept for them) [s].
const SHAPES_EVERY_S: f64 = 1.0;
/// Longest wait for a first viewer before the run starts [s].
pub(crate) const MAX_WAIT_S: f64 = 600.0;

/// How the live view paces the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub(crate) enum Pace {
    /// Simulated time follows the wall clock (never ahead of it).
    Realtime,
    /// As fast as the model runs.
    Fast,
}

/// One channel on the server.
struct Live {
    channel: Arc<RawChannel>,
}

impl Live {
    fn new(ctx: &Arc<Context>, topic: &str, encoding: &str, schema: Schema) -> Result<Self> {
        let channel = ctx
            .channel_builder(topic)
            .message_encoding(encoding)
            .schema(schema)
            .build_raw()
            .with_context(|| format!("live view: cannot open channel {topic}"))?;
        Ok(Self { channel })
    }

    fn send(&self, ns: u64, data: &[u8]) {
        self.channel
            .log_with_meta(data, PartialMetadata::with_log_time(ns));
    }
}

/// The message's bytes: encoding into a growing `Vec` cannot run out of
/// room, the only way it fails.
fn encode<T: Encode>(m: &T) -> Vec<u8> {
    mcap_scene::encode(m).unwrap_or_default()
}

fn typed<T: Encode>(ctx: &Arc<Context>, topic: &str) -> Result<Live> {
    let schema = T::get_schema().context("live view: a message type without a schema")?;
    Live::new(ctx, topic, &T::get_message_encoding(), schema)
}

/// The live view of one model's run: a WebSocket server and its channels.
pub(crate) struct LiveView {
    server: Option<WebSocketServerHandle>,
    /// The channels' context: dropping it would withdraw them from the
    /// server (viewers see them unadvertised).
    context: Arc<Context>,
    model: &'static str,
    pace: Pace,
    started: Instant,
    tf: Live,
    scene: Live,
    plots: Vec<Live>,
    /// `/<model>/extras`, opened when the run names the plant's own
    /// signals (they are known only once the plant is built).
    extras: Option<Live>,
    extra_columns: Vec<SignalInfo>,
    shapes: Vec<BodyShape>,
    shapes_sent_s: Option<f64>,
    path: PathPieces,
}

impl LiveView {
    /// Serve `model`'s channels on port `port` (0: any free port, printed).
    pub(crate) fn start(model: &'static str, port: u16, pace: Pace) -> Result<Self> {
        // Channels first, then the server: a viewer who connects at once
        // gets them all in one advertisement (one advertised while the
        // viewer subscribes can refuse the subscription as unknown).
        let ctx = Context::new();
        let tf = typed::<FrameTransforms>(&ctx, &format!("/{model}/{TF_SUFFIX}"))?;
        let scene = typed::<SceneUpdate>(&ctx, &format!("/{model}/{SCENE_SUFFIX}"))?;
        let plots = mcap_log::plot_channels()
            .into_iter()
            .map(|(suffix, name, schema)| {
                let data = serde_json::to_vec(&schema).unwrap_or_default();
                Live::new(
                    &ctx,
                    &format!("/{model}/{suffix}"),
                    mcap_log::MESSAGE_ENCODING,
                    Schema::new(name, mcap_log::SCHEMA_ENCODING, data),
                )
            })
            .collect::<Result<_>>()?;
        let server = ctx
            .websocket_server()
            .name("awd")
            .bind(LIVE_HOST, port)
            .start_blocking()
            .with_context(|| format!("live view: cannot serve on {LIVE_HOST}:{port}"))?;
        eprintln!(
            "live view: ws://{LIVE_HOST}:{} (Foxglove: open connection, Foxglove WebSocket)",
            server.port()
        );
        Ok(Self {
            server: Some(server),
            context: ctx,
            model,
            pace,
            started: Instant::now(),
            tf,
            scene,
            plots,
            extras: None,
            extra_columns: Vec::new(),
            shapes: Vec::new(),
            shapes_sent_s: None,
            path: PathPieces::default(),
        })
    }

    /// Whether a viewer subscribes to any of the channels.
    fn watched(&self) -> bool {
        [&self.tf, &self.scene]
            .into_iter()
            .chain(&self.plots)
            .chain(&self.extras)
            .any(|l| l.channel.has_sinks())
    }

    /// Wait up to `wait_s` [s] (at most [`MAX_WAIT_S`]) for a first viewer
    /// to subscribe (a connection alone receives nothing).
    pub(crate) fn wait_for_viewer(&self, wait_s: f64) {
        let deadline = Instant::now() + Duration::from_secs_f64(wait_s.clamp(0.0, MAX_WAIT_S));
        while !self.watched() && Instant::now() < deadline {
            thread::sleep(Duration::from_millis(20));
        }
    }

    /// Stop serving (the viewers' connections close).
    pub(crate) fn stop(&mut self) {
        if let Some(s) = self.server.take() {
            s.stop().wait_blocking();
        }
    }
}

impl Drop for LiveView {
    fn drop(&mut self) {
        self.stop();
    }
}

impl Observer for LiveView {
    fn start(&mut self, shapes: &[BodyShape], extra_columns: &[SignalInfo]) {
        self.shapes = shapes.to_vec();
        self.extra_columns = extra_columns.to_vec();
        if !extra_columns.is_empty() {
            let (suffix, name, schema) = mcap_log::extras_channel(extra_columns);
            let data = serde_json::to_vec(&schema).unwrap_or_default();
            let topic = format!("/{}/{suffix}", self.model);
            // A channel the server cannot open is a view the less, not a
            // failed run: said once, on stderr.
            match Live::new(
                &self.context,
                &topic,
                mcap_log::MESSAGE_ENCODING,
                Schema::new(name, mcap_log::SCHEMA_ENCODING, data),
            ) {
                Ok(l) => self.extras = Some(l),
                Err(e) => eprintln!("warning: {e:#}"),
            }
        }
        self.started = Instant::now();
    }

    fn sample(&mut self, s: &Sample, scene: Option<&Scene>, extras: &[f64]) {
        if self.pace == Pace::Realtime {
            let ahead = s.t_s - self.started.elapsed().as_secs_f64();
            if ahead > 0.0 {
                thread::sleep(Duration::from_secs_f64(ahead));
            }
        }
        let Ok(ns) = log_time("live", s.t_s) else {
            return;
        };
        for (live, body) in self.plots.iter().zip(mcap_log::plot_messages(s)) {
            live.send(ns, &serde_json::to_vec(&body).unwrap_or_default());
        }
        if let Some(live) = &self.extras {
            let body = mcap_log::extras_message(s.t_s, &self.extra_columns, extras);
            live.send(ns, &serde_json::to_vec(&body).unwrap_or_default());
        }
        let Some(scene) = scene else { return };
        let m = self.model;
        self.tf
            .send(ns, &encode(&mcap_scene::transforms(m, 0, scene, ns)));
        if self
            .shapes_sent_s
            .is_none_or(|t| s.t_s - t >= SHAPES_EVERY_S)
        {
            self.scene
                .send(ns, &encode(&mcap_scene::shapes_update(m, &self.shapes, ns)));
            self.shapes_sent_s = Some(s.t_s);
        }
        self.scene
            .send(ns, &encode(&mcap_scene::contacts_update(m, scene, ns)));
        // A live run's end is not known ahead: its last short piece stays unsent.
        if let Some((k, piece)) = self.path.push([s.observation.x, s.observation.y], false) {
            self.scene
                .send(ns, &encode(&mcap_scene::path_update(m, k, &piece, ns)));
        }
    }
}
