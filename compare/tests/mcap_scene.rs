//! The 3D scene in `run.mcap` read back as Foxglove reads it: every message
//! decoded with the schema its channel names, and the transforms, shapes,
//! contacts and force arrows checked against the run's own observation
//! (contact points, cambers, forces) and the wheels' geometry.

mod common;

use std::path::Path;

use compare::plant::multibody_plant::MultibodyPlant;
use compare::report::mcap_log::{ModelLog, mcap_bytes};
use compare::report::mcap_scene::{LANE_SPACING_M, arrow_force};
use compare::run::{self, STATUS_OK};
use compare::{Manoeuvre, RunResult, symbolic_plant};
use foxglove::Encode;
use foxglove::messages::{FrameTransform, FrameTransforms, SceneUpdate};
use interface::{Body, Shape};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use prost::Message;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options, TireShape};
use vehicle::Vehicle;

use common::fixture;

/// Agreement asked of a logged number with the run's [m, N, rad].
const TOL: f64 = 1e-9;

fn vehicle() -> Vehicle {
    Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap()
}

fn manoeuvre() -> Manoeuvre {
    Manoeuvre::from_file(fixture("manoeuvres/lean_right_3s.toml")).unwrap()
}

/// The kinds of model a case shows: thin and toroidal symbolic, the
/// equivalent and the full multibody machine, and the equivalent one with
/// its locked parts welded (`Config::weld_locked_parts`).
fn runs() -> Vec<(&'static str, RunResult)> {
    let (v, m) = (vehicle(), manoeuvre());
    let symbolic = |shape| {
        let options = Options {
            tire_shape: shape,
            ..Options::default()
        };
        let model = Model::new(&v, options);
        let mut plant = symbolic_plant(&model, &m.initial, SimConfig::default());
        run::run(&mut plant, &m)
    };
    let multibody = |config| {
        let mut plant = MultibodyPlant::for_manoeuvre(&v, &config, &m).unwrap();
        run::run(&mut plant, &m)
    };
    vec![
        ("symbolic", symbolic(TireShape::Thin)),
        ("symbolic_toroidal", symbolic(TireShape::Toroidal)),
        (
            "multibody_equivalent",
            multibody(multibody::Config::equivalent()),
        ),
        ("multibody", multibody(multibody::Config::default())),
        (
            "multibody_equivalent_welded",
            multibody(multibody::Config {
                weld_locked_parts: true,
                ..multibody::Config::equivalent()
            }),
        ),
    ]
}

fn logs<'a>(runs: &'a [(&'static str, RunResult)]) -> Vec<ModelLog<'a>> {
    runs.iter()
        .map(|(name, r)| ModelLog::of_run(name, r))
        .collect()
}

fn rotation(t: &FrameTransform) -> UnitQuaternion<f64> {
    let q = t.rotation.as_ref().unwrap();
    UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.x, q.y, q.z))
}

fn translation(t: &FrameTransform) -> Vector3<f64> {
    let v = t.translation.as_ref().unwrap();
    Vector3::new(v.x, v.y, v.z)
}

fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= TOL * (1.0 + b.abs()),
        "{what}: log {a} against run {b}"
    );
}

/// The messages of each typed topic, decoded with its channel's schema.
struct Decoded {
    tf: Vec<(String, u64, FrameTransforms)>,
    scene: Vec<(String, u64, SceneUpdate)>,
}

/// Decode every message of `bytes` by its channel's schema name; the schema
/// bytes must be Foxglove's own, JSON channels must parse.
fn decode(bytes: &[u8]) -> Decoded {
    let (tf_schema, scene_schema) = (
        FrameTransforms::get_schema().unwrap(),
        SceneUpdate::get_schema().unwrap(),
    );
    let mut d = Decoded {
        tf: Vec::new(),
        scene: Vec::new(),
    };
    for msg in mcap::MessageStream::new(bytes).unwrap() {
        let msg = msg.unwrap();
        let schema = msg
            .channel
            .schema
            .as_ref()
            .expect("every channel has a schema");
        let topic = msg.channel.topic.clone();
        match schema.name.as_str() {
            "foxglove.FrameTransforms" => {
                assert_eq!(schema.encoding, "protobuf");
                assert_eq!(msg.channel.message_encoding, "protobuf");
                assert_eq!(schema.data.as_ref(), tf_schema.data.as_ref());
                let m = FrameTransforms::decode(msg.data.as_ref()).unwrap();
                d.tf.push((topic, msg.log_time, m));
            }
            "foxglove.SceneUpdate" => {
                assert_eq!(schema.data.as_ref(), scene_schema.data.as_ref());
                let m = SceneUpdate::decode(msg.data.as_ref()).unwrap();
                d.scene.push((topic, msg.log_time, m));
            }
            name => {
                assert!(name.starts_with("awd."), "unknown schema {name}");
                assert_eq!(schema.encoding, "jsonschema");
                serde_json::from_slice::<serde_json::Value>(&msg.data).unwrap();
            }
        }
    }
    d
}

/// Reference: the run's observation (contact points, cambers, tire forces,
/// computed apart from the scene) and the wheel's geometry. Bugs caught: a
/// missing or doubled axis flip (wheels under the road in Foxglove's world,
/// contacts off by 2z), a quaternion in the wrong component order (cambers
/// off), a body logged in another's frame, an arrow not standing for its
/// force, a sample dropped or repeated, a lane offset lost.
#[test]
fn transforms_contacts_and_arrows_equal_the_run() {
    let runs = runs();
    for (name, r) in &runs {
        assert_eq!(r.status, STATUS_OK, "{name}: {:?}", r.failure);
        assert_eq!(r.scenes.len(), r.samples.len(), "{name}");
    }
    let bytes = mcap_bytes(&logs(&runs), &[], Path::new("run.mcap")).unwrap();
    let d = decode(&bytes);
    let v = vehicle();
    for (lane, (name, r)) in runs.iter().enumerate() {
        let tfs: Vec<_> =
            d.tf.iter()
                .filter(|m| m.0 == format!("/{name}/tf"))
                .collect();
        assert_eq!(
            tfs.len(),
            r.samples.len(),
            "{name}: one transform set per sample"
        );
        let road = format!("{name}/road");
        for ((_, ns, tf), s) in tfs.iter().zip(&r.samples) {
            assert_eq!(*ns, (s.t_s * 1e9).round() as u64);
            let root = &tf.transforms[0];
            assert_eq!(
                (root.parent_frame_id.as_str(), root.child_frame_id.as_str()),
                ("world", road.as_str())
            );
            close(translation(root).y, lane as f64 * LANE_SPACING_M, "lane");
            let world = (translation(root), rotation(root));
            for (wheel, obs, radius) in [
                (Body::RearWheel, &s.observation.rear, v.geometry.rear_radius),
                (
                    Body::FrontWheel,
                    &s.observation.front,
                    v.geometry.front_radius,
                ),
            ] {
                let t = tf
                    .transforms
                    .iter()
                    .find(|t| t.child_frame_id == format!("{name}/{}", wheel.name()))
                    .unwrap_or_else(|| panic!("{name}: no {wheel:?}"));
                assert_eq!(t.parent_frame_id, road);
                // The axle's downward component is the sine of the camber.
                let axle = rotation(t) * Vector3::y();
                close(
                    axle.z.asin(),
                    obs.camber,
                    &format!("{name} {wheel:?} camber"),
                );
                // In Foxglove's z-up world the centre stands about R above the road.
                let up = world.0 + world.1 * translation(t);
                assert!(
                    up.z > 0.95 * radius * s.observation.roll.cos() && up.z < 1.01 * radius,
                    "{name} {wheel:?}: centre {} m above the road, R = {radius}",
                    up.z
                );
            }
        }
        let contacts: Vec<_> = d
            .scene
            .iter()
            .filter(|m| m.0 == format!("/{name}/scene"))
            .flat_map(|m| m.2.entities.iter().map(move |e| (m.1, e)))
            .filter(|(_, e)| e.id == format!("{name}/contacts"))
            .collect();
        assert_eq!(
            contacts.len(),
            r.samples.len(),
            "{name}: contacts per sample"
        );
        for ((_, e), (s, extra)) in contacts.iter().zip(r.samples.iter().zip(&r.extras)) {
            assert_eq!(e.frame_id, road);
            for (k, obs) in [&s.observation.rear, &s.observation.front]
                .iter()
                .enumerate()
            {
                let p = e.spheres[k]
                    .pose
                    .as_ref()
                    .unwrap()
                    .position
                    .as_ref()
                    .unwrap();
                close(p.x, obs.contact[0], &format!("{name} contact x"));
                close(p.y, obs.contact[1], &format!("{name} contact y"));
                let f = arrow_force(&e.arrows[k]).unwrap();
                close(
                    f[0].hypot(f[1]),
                    obs.fx.hypot(obs.fy),
                    &format!("{name} |Fxy|"),
                );
                // The vertical force: the load (symbolic), the radial force (multibody).
                let vertical = if r.extra_columns.is_empty() {
                    obs.fz
                } else {
                    let i = r
                        .extra_columns
                        .iter()
                        .position(|c| {
                            c.name.ends_with("fz_radial_n")
                                && c.name.starts_with(["rear", "front"][k])
                        })
                        .unwrap();
                    extra[i]
                };
                assert!(
                    (-f[2] - vertical).abs() <= 1e-6 * vertical.abs().max(1.0),
                    "{name}: arrow's vertical {} N against {vertical} N",
                    -f[2]
                );
            }
        }
    }
}

/// Reference: the wheel's own dimensions (vehicle file) and a torus's
/// equation. Bug caught: a shape sent with the wrong size, a torus of the
/// wrong radii, a shape not locked to its body's frame, shapes re-sent.
#[test]
fn shapes_are_sent_once_locked_to_their_bodies() {
    let runs = runs();
    let bytes = mcap_bytes(&logs(&runs), &[], Path::new("run.mcap")).unwrap();
    let d = decode(&bytes);
    for (name, r) in &runs {
        let shaped: Vec<_> = d
            .scene
            .iter()
            .filter(|m| m.0 == format!("/{name}/scene"))
            .flat_map(|m| m.2.entities.iter())
            .filter(|e| e.frame_locked)
            .collect();
        assert_eq!(shaped.len(), r.shapes.len(), "{name}: shapes once each");
        for s in &r.shapes {
            let e = shaped
                .iter()
                .find(|e| e.frame_id == format!("{name}/{}", s.body.name()))
                .unwrap();
            match s.shape {
                Shape::Box { size } => {
                    let got = e.cubes[0].size.as_ref().unwrap();
                    assert_eq!([got.x, got.y, got.z], size);
                }
                Shape::Wheel {
                    radius,
                    crown_radius,
                } if crown_radius > 0.0 => {
                    let t = &e.triangles[0];
                    assert!(
                        !t.indices.is_empty()
                            && t.indices.iter().all(|&i| (i as usize) < t.points.len())
                    );
                    let a = radius - crown_radius;
                    for p in &t.points {
                        let tube = (p.x.hypot(p.z) - a).hypot(p.y);
                        close(tube, crown_radius, &format!("{name} torus"));
                    }
                }
                Shape::Wheel { radius, .. } => {
                    let size = e.cylinders[0].size.as_ref().unwrap();
                    close(size.x, 2.0 * radius, "disc diameter");
                }
            }
        }
        let has = |b: Body| r.shapes.iter().any(|s| s.body == b);
        assert!(
            has(Body::RearFrame)
                && has(Body::FrontFrame)
                && has(Body::RearWheel)
                && has(Body::FrontWheel)
        );
        assert_eq!(has(Body::Swingarm), name.starts_with("multibody"), "{name}");
    }
}

/// Reference: the run's path of A. Bug caught: a piece lost or doubled, a
/// path that does not join up. Also the same runs give the same bytes.
#[test]
fn the_path_pieces_join_into_the_run_path_and_bytes_repeat() {
    let runs = runs();
    let logs = logs(&runs);
    let bytes = mcap_bytes(&logs, &[], Path::new("run.mcap")).unwrap();
    assert_eq!(
        bytes,
        mcap_bytes(&logs, &[], Path::new("run.mcap")).unwrap()
    );
    let d = decode(&bytes);
    for (name, r) in &runs {
        let mut path: Vec<[f64; 2]> = Vec::new();
        for (_, _, u) in d.scene.iter().filter(|m| m.0 == format!("/{name}/scene")) {
            for e in u
                .entities
                .iter()
                .filter(|e| e.id.starts_with(&format!("{name}/path/")))
            {
                let pts: Vec<_> = e.lines[0].points.iter().map(|p| [p.x, p.y]).collect();
                if let Some(last) = path.last() {
                    assert_eq!(*last, pts[0], "{name}: pieces join");
                    path.extend(&pts[1..]);
                } else {
                    path.extend(pts);
                }
            }
        }
        let want: Vec<_> = r
            .samples
            .iter()
            .map(|s| [s.observation.x, s.observation.y])
            .collect();
        assert_eq!(path, want, "{name}");
    }
}
