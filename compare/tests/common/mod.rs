//! Helpers shared by the integration tests: fixture paths, scratch
//! directories, observations and a toy plant.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use compare::plant::Inputs;
use compare::{Observation, WheelSignals};
use compare::{Plant, RunFailure};

/// The repository root (the workspace directory).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("compare sits in the workspace")
        .to_path_buf()
}

/// A file under `fixtures/`.
pub fn fixture(rel: &str) -> PathBuf {
    repo_root().join("fixtures").join(rel)
}

/// A fresh, empty scratch directory under Cargo's per-target temp dir,
/// removed on drop.
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(name: &str) -> Self {
        static NEXT: AtomicU64 = AtomicU64::new(0);
        let n = NEXT.fetch_add(1, Ordering::Relaxed);
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("compare-{name}-{}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create scratch dir");
        Scratch(dir)
    }
    pub fn path(&self) -> &Path {
        &self.0
    }
    /// Names of the entries in `dir`, sorted.
    pub fn entries(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .map(|rd| {
                rd.filter_map(|e| e.ok())
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        v.sort();
        v
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// An observation with every signal zero except those given.
pub fn observation(t: f64, speed: f64, yaw_rate: f64, roll: f64) -> Observation {
    Observation {
        t,
        x: 0.0,
        y: 0.0,
        yaw: 0.0,
        roll,
        steer: 0.0,
        speed,
        u: speed,
        v: 0.0,
        yaw_rate,
        roll_rate: 0.0,
        steer_rate: 0.0,
        rear: WheelSignals::default(),
        front: WheelSignals::default(),
        drive_power: 0.0,
    }
}

/// A toy plant with the signs of a motorcycle in a steady turn: speed
/// driven by the total drive torque against linear drag, yaw rate driven
/// by minus the steering torque (counter-steering) with first-order lag.
/// Euler-integrated; optionally fails at a given time.
#[derive(Debug, Clone)]
pub struct ToyPlant {
    pub t: f64,
    pub speed: f64,
    pub yaw_rate: f64,
    pub last: Inputs,
    pub advances: usize,
    pub fail_at_s: Option<f64>,
    /// The drive split ξ of its "vehicle" [-].
    pub front_split: f64,
}

/// Speed gain of the toy plant [m/s² per N m].
pub const TOY_DRIVE_GAIN: f64 = 0.1;
/// Linear drag of the toy plant [1/s].
pub const TOY_DRAG: f64 = 2.0;
/// Yaw gain of the toy plant [rad/s² per N m].
pub const TOY_STEER_GAIN: f64 = 0.5;
/// Yaw damping of the toy plant [1/s].
pub const TOY_YAW_DAMPING: f64 = 2.0;

impl ToyPlant {
    pub fn new(speed: f64) -> Self {
        Self {
            t: 0.0,
            speed,
            yaw_rate: 0.0,
            last: Inputs::default(),
            advances: 0,
            fail_at_s: None,
            front_split: 0.0,
        }
    }

    /// The toy with the drive split ξ of its "vehicle" [-].
    pub fn with_front_split(self, front_split: f64) -> Self {
        Self {
            front_split,
            ..self
        }
    }
}

impl Plant for ToyPlant {
    fn front_split(&self) -> f64 {
        self.front_split
    }
    fn observe(&self) -> Observation {
        let mut o = observation(self.t, self.speed, self.yaw_rate, 0.0);
        o.drive_power = (self.last.tau_rear + self.last.tau_front) * self.speed;
        o
    }
    fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), RunFailure> {
        if let Some(tf) = self.fail_at_s
            && self.t + dt > tf + 1e-12
        {
            return Err(RunFailure {
                status: compare::plant::Status::Capsized,
                t_s: self.t + dt,
                message: "toy capsize".into(),
            });
        }
        let drive = inputs.tau_rear + inputs.tau_front;
        self.speed += dt * (TOY_DRIVE_GAIN * drive - TOY_DRAG * self.speed);
        self.yaw_rate +=
            dt * (-TOY_STEER_GAIN * inputs.tau_steer - TOY_YAW_DAMPING * self.yaw_rate);
        self.t += dt;
        self.last = *inputs;
        self.advances += 1;
        Ok(())
    }
}
