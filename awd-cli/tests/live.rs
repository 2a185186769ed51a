//! `awd simulate --live`: a Foxglove WebSocket client on 127.0.0.1
//! connects, subscribes to every channel the run advertises and receives
//! them while the run goes; the server closes when the run ends.

mod awd_bin;
#[path = "../../compare/tests/common/mod.rs"]
mod common;

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader};
use std::net::TcpStream;
use std::process::{Command, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use foxglove::messages::FrameTransforms;
use prost::Message as _;
use tungstenite::Message;
use tungstenite::client::IntoClientRequest;
use tungstenite::http::HeaderValue;

use awd_bin::{AWD, path_str};
use common::{Scratch, repo_root};

/// The manoeuvre served: a 3 s lean into a right turn (50 samples per second).
const MANOEUVRE: &str = "fixtures/manoeuvres/lean_right_3s.toml";

/// The `awd simulate` arguments of the test's run of `model` into `out`.
fn simulate(model: &str, out: &std::path::Path) -> Vec<String> {
    [
        "simulate",
        "--model",
        model,
        "--manoeuvre",
        MANOEUVRE,
        "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .chain([path_str(out).to_string(), "--json".to_string()])
    .collect()
}

/// Against a hang only (not a timing check): the longest the test waits
/// for the server's address, a frame, or the end [s].
const BUDGET_S: u64 = 300;
/// Most frames read before the test gives up [-] (the run sends ≈ 750).
const MAX_FRAMES: usize = 100_000;

/// The WebSocket subprotocol of Foxglove's server.
const SUBPROTOCOL: &str = "foxglove.sdk.v1";

/// What a client saw of one live run.
struct Served {
    /// Messages received per topic.
    received: BTreeMap<String, usize>,
    /// Whether the tf messages carried both wheels.
    wheels_seen: bool,
    /// Log time of the last tf message [ns].
    last_time: u64,
    /// The JSON bodies received on `/<model>/extras`.
    extras: Vec<serde_json::Value>,
    /// Whether the server closed the connection.
    closed: bool,
    /// The run's exit status.
    status: std::process::ExitStatus,
    /// The run's stderr.
    stderr: String,
}

/// Run `model` live at `pace` into `out`, subscribe to every channel it
/// advertises (also those advertised once the run starts) and read until
/// the server closes.
fn serve(model: &str, pace: &str, out: &std::path::Path) -> Served {
    let mut child = Command::new(AWD)
        .args(simulate(model, out))
        .args(["--live", "--live-pace", pace, "--live-wait-s", "120"])
        .current_dir(repo_root())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run awd");
    // The address from stderr; the rest of stderr kept for the messages.
    let (tx, rx) = mpsc::channel();
    let stderr = child.stderr.take().unwrap();
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            if let Some(rest) = line.split("ws://127.0.0.1:").nth(1) {
                let port: String = rest.chars().take_while(char::is_ascii_digit).collect();
                let _ = tx.send(port.parse::<u16>().unwrap());
            }
            text.push_str(&line);
            text.push('\n');
        }
        text
    });
    let port = rx
        .recv_timeout(Duration::from_secs(BUDGET_S))
        .expect("the server's address on stderr");

    let tcp = TcpStream::connect(("127.0.0.1", port)).unwrap();
    tcp.set_read_timeout(Some(Duration::from_secs(BUDGET_S)))
        .unwrap();
    let mut request = format!("ws://127.0.0.1:{port}")
        .into_client_request()
        .unwrap();
    request.headers_mut().insert(
        "Sec-WebSocket-Protocol",
        HeaderValue::from_static(SUBPROTOCOL),
    );
    let (mut ws, _) = tungstenite::client(request, tcp).expect("handshake");

    let mut topics: BTreeMap<u32, String> = BTreeMap::new();
    let mut received: BTreeMap<String, usize> = BTreeMap::new();
    let mut last_time = 0u64;
    let mut wheels_seen = false;
    let mut extras = Vec::new();
    let tf_topic = format!("/{model}/tf");
    let extras_topic = format!("/{model}/extras");
    let deadline = Instant::now() + Duration::from_secs(BUDGET_S);
    let mut closed = false;
    for _ in 0..MAX_FRAMES {
        assert!(Instant::now() < deadline, "no end within {BUDGET_S} s");
        let msg = match ws.read() {
            Ok(m) => m,
            Err(_) => {
                closed = true;
                break;
            }
        };
        match msg {
            Message::Text(t) => {
                let v: serde_json::Value = serde_json::from_str(t.as_str()).unwrap();
                if v["op"] == "advertise" {
                    let mut subs = Vec::new();
                    for c in v["channels"].as_array().unwrap() {
                        let sub = topics.len() as u32 + 1;
                        topics.insert(sub, c["topic"].as_str().unwrap().to_string());
                        subs.push(serde_json::json!({ "id": sub, "channelId": c["id"] }));
                    }
                    let subscribe = serde_json::json!({ "op": "subscribe", "subscriptions": subs });
                    ws.send(Message::Text(subscribe.to_string().into()))
                        .unwrap();
                }
            }
            Message::Binary(b) => {
                if b.first() != Some(&1) || b.len() < 13 {
                    continue;
                }
                let sub = u32::from_le_bytes(b[1..5].try_into().unwrap());
                let time = u64::from_le_bytes(b[5..13].try_into().unwrap());
                let topic = topics.get(&sub).expect("a subscription of ours").clone();
                if topic == extras_topic {
                    extras.push(serde_json::from_slice(&b[13..]).expect("a JSON body"));
                }
                if topic == tf_topic {
                    assert!(time >= last_time, "tf log times go forward");
                    last_time = time;
                    let tf = FrameTransforms::decode(&b[13..]).expect("a FrameTransforms");
                    wheels_seen |= ["rear_wheel", "front_wheel"].iter().all(|w| {
                        let frame = format!("{model}/{w}");
                        tf.transforms.iter().any(|t| t.child_frame_id == frame)
                    });
                }
                *received.entry(topic).or_default() += 1;
            }
            Message::Close(_) => {
                closed = true;
                break;
            }
            _ => {}
        }
    }
    let status = child.wait().unwrap();
    let stderr = reader.join().unwrap();
    Served {
        received,
        wheels_seen,
        last_time,
        extras,
        closed,
        status,
        stderr,
    }
}

/// Reference: Foxglove's WebSocket protocol (advertise, subscribe, binary
/// message data: opcode 1, u32 subscription, u64 log time, payload). Bugs
/// caught: a channel of `run.mcap` not served, messages not reaching a
/// subscriber, a server that outlives its run (the test would hang to its
/// budget), a tf payload that is not a FrameTransforms of the model's
/// bodies, a live run whose time series differs from a quiet one.
#[test]
fn a_client_subscribes_receives_every_channel_and_the_server_ends_with_the_run() {
    let dir = Scratch::new("live");
    let out = dir.path().join("out");
    let Served {
        received,
        wheels_seen,
        last_time,
        closed,
        status,
        stderr,
        ..
    } = serve("symbolic", "realtime", &out);
    assert!(status.success(), "awd failed: {stderr}");
    assert!(closed, "the server did not close after {MAX_FRAMES} frames");
    for suffix in ["tf", "scene", "states", "inputs", "tire_forces"] {
        let topic = format!("/symbolic/{suffix}");
        assert!(
            received.get(&topic).copied().unwrap_or(0) > 0,
            "nothing on {topic}: {received:?}"
        );
    }
    assert!(wheels_seen, "the tf messages carry both wheels");
    assert!(
        last_time > 2_000_000_000,
        "the run was served to its end: {last_time} ns"
    );
    assert!(
        out.join("summary.json").is_file(),
        "the run's files are written"
    );
    // The live view changes nothing in the run.
    let quiet = dir.path().join("quiet");
    let args = simulate("symbolic", &quiet);
    let o = awd_bin::awd(&args.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(o.status.success(), "{}", awd_bin::stderr(&o));
    let csv = |d: &std::path::Path| std::fs::read(d.join("timeseries.csv")).unwrap();
    assert_eq!(csv(&out), csv(&quiet), "timeseries.csv moved with --live");
}

/// Reference: the run's own `timeseries.csv` (the plant's signals the run
/// recorded). Bug caught (issue 18's leftover): the live view not sending
/// the plant's own signals (pitch, suspension travel, tire deflections, μ
/// under each tire), or sending other values than the run recorded, or
/// under other names.
#[test]
fn the_live_view_sends_the_plants_own_signals_as_the_run_records_them() {
    let dir = Scratch::new("live-extras");
    let out = dir.path().join("out");
    let served = serve("multibody", "realtime", &out);
    assert!(served.status.success(), "awd failed: {}", served.stderr);
    assert!(served.closed, "the server did not close");
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("timeseries.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    let first = served
        .extras
        .first()
        .unwrap_or_else(|| panic!("nothing on /multibody/extras: {:?}", served.received));
    assert!(first.get("pitch_rate_radps").is_some(), "{first}");
    // A viewer joins at any time; every message it got is a row of the run.
    for m in &served.extras {
        let t = m["t_s"].as_f64().expect("t_s");
        let row = rows
            .iter()
            .find(|r| r[0] == t)
            .unwrap_or_else(|| panic!("no row at t = {t}"));
        for (name, value) in m.as_object().expect("an object") {
            let col = header
                .iter()
                .position(|h| h == name)
                .unwrap_or_else(|| panic!("{name} is not a column of timeseries.csv"));
            assert_eq!(value.as_f64(), Some(row[col]), "{name} at t = {t}");
        }
    }
}
