//! Road friction on both models: the symbolic model and the multibody
//! machine in its equivalence configuration agree on a low-grip road as
//! they do on the dry one (tests/equivalence.rs), on a μ-split straight
//! acceleration and on a turn that crosses a low-μ patch; and on each the
//! friction matters (the wet run differs from the dry one by far more than
//! the two models differ from each other).
//!
//! Floors as tests/equivalence.rs (issue): roll RMS difference ≤ 2 % of
//! peak roll, steer ≤ 5 % of peak steer, trajectory ≤ 1 % of the distance
//! travelled; for the straight run, where roll and steer stay zero, the
//! rear slip λ RMS difference ≤ 5 % of its peak instead.

use std::path::Path;

use compare::Manoeuvre;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{RunResult, STATUS_OK, run};
use compare::symbolic_plant_for;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn vehicle() -> Vehicle {
    let f = format!(
        "{}/fixtures/vehicles/paper_awd.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    Vehicle::from_file(f).unwrap()
}

/// The manoeuvre of `toml` with the `[road]` section `road` appended.
fn manoeuvre(toml: &str, road: &str) -> Manoeuvre {
    let text = format!("{toml}\n{road}\n");
    Manoeuvre::from_toml_str(&text, Path::new("friction_equivalence.toml")).unwrap()
}

/// (symbolic, multibody equivalent) runs of `m`.
fn runs(v: &Vehicle, m: &Manoeuvre) -> (RunResult, RunResult) {
    let model = Model::new(v, Options::default());
    let mut sym = symbolic_plant_for(&model, m, SimConfig::default());
    let rs = run(&mut sym, m);
    let cfg = multibody::Config::equivalent();
    let mut mb = MultibodyPlant::for_manoeuvre(v, &cfg, m).unwrap();
    let rm = run(&mut mb, m);
    assert_eq!(rs.status, STATUS_OK, "symbolic: {:?}", rs.failure);
    assert_eq!(rm.status, STATUS_OK, "multibody: {:?}", rm.failure);
    assert_eq!(rs.samples.len(), rm.samples.len());
    (rs, rm)
}

/// Differences of run `b` from run `a`, each relative to `a`'s own scale.
#[derive(Debug, Clone, Copy)]
struct Difference {
    /// Roll RMS difference over a's peak |roll| [-].
    roll: f64,
    /// Steer RMS difference over a's peak |steer| [-].
    steer: f64,
    /// Largest distance between the positions of A over a's distance travelled [-].
    path: f64,
    /// Rear λ RMS difference over a's peak |λ| [-].
    rear_slip: f64,
    /// Peak |roll| of a [rad].
    peak_roll: f64,
    /// Peak rear |λ| of a [-].
    peak_rear_slip: f64,
}

fn difference(a: &RunResult, b: &RunResult) -> Difference {
    let n = a.samples.len() as f64;
    let (mut roll2, mut steer2, mut slip2) = (0.0, 0.0, 0.0);
    let (mut peak_roll, mut peak_steer, mut peak_slip, mut worst, mut travelled) =
        (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64, 0.0);
    for (i, (sa, sb)) in a.samples.iter().zip(&b.samples).enumerate() {
        assert_eq!(sa.t_s, sb.t_s);
        let (x, y) = (&sa.observation, &sb.observation);
        roll2 += (x.roll - y.roll).powi(2);
        steer2 += (x.steer - y.steer).powi(2);
        slip2 += (x.rear.lambda - y.rear.lambda).powi(2);
        peak_roll = peak_roll.max(x.roll.abs());
        peak_steer = peak_steer.max(x.steer.abs());
        peak_slip = peak_slip.max(x.rear.lambda.abs());
        worst = worst.max((x.x - y.x).hypot(x.y - y.y));
        if i > 0 {
            let p = &a.samples[i - 1].observation;
            travelled += (x.x - p.x).hypot(x.y - p.y);
        }
    }
    Difference {
        roll: (roll2 / n).sqrt() / peak_roll,
        steer: (steer2 / n).sqrt() / peak_steer,
        path: worst / travelled,
        rear_slip: (slip2 / n).sqrt() / peak_slip,
        peak_roll,
        peak_rear_slip: peak_slip,
    }
}

fn show(name: &str, d: &Difference) {
    eprintln!(
        "{name}: roll RMS {:.3} % of peak {:.2} deg, steer RMS {:.3} %, trajectory {:.4} %, \
         rear λ RMS {:.3} % of peak {:.4}",
        100.0 * d.roll,
        d.peak_roll.to_degrees(),
        100.0 * d.steer,
        100.0 * d.path,
        100.0 * d.rear_slip,
        d.peak_rear_slip
    );
}

/// A straight AWD acceleration under an open-loop drive torque (the same
/// inputs for both models), 1 kHz ticks (the machine's step).
const ACCELERATION: &str = r#"
name = "mu_split_acceleration"
description = "straight AWD acceleration from 12 m/s under an open-loop drive torque"
duration_s = 6.0
output_rate_hz = 100.0
control_rate_hz = 1000.0
front_split = 0.3

[initial]
speed_mps = 12.0

[inputs.tau_drive]
kind = "table"
t_s = [0.5, 1.5, 6.0]
value = [0.0, 180.0, 180.0]
"#;

/// The μ-split: the machine runs at y = 0, on the low side (y < 0.5 m)
/// of a split 0.3 / 1.0.
const MU_SPLIT: &str = "[road]\nmu_split = { y_m = 0.5, left = 0.3, right = 1.0 }";

/// Reference: the multibody machine in its equivalence configuration (an
/// independent engine with the same tire law and the same friction
/// scaling), and the dry run as the baseline of the friction's effect.
/// Bug caught: friction not reaching the symbolic model (its run would
/// equal the dry run), looked up on the wrong side of the split, or scaled
/// differently from the machine's (the models would part).
#[test]
fn both_models_agree_on_a_mu_split_acceleration() {
    let v = vehicle();
    let wet = manoeuvre(ACCELERATION, MU_SPLIT);
    let dry = manoeuvre(ACCELERATION, "");
    let (ws, wm) = runs(&v, &wet);
    let (ds, dm) = runs(&v, &dry);
    let models_wet = difference(&wm, &ws);
    let models_dry = difference(&dm, &ds);
    let friction = difference(&ds, &ws);
    show("μ-split, symbolic vs machine", &models_wet);
    show("dry, symbolic vs machine", &models_dry);
    show("symbolic, μ-split vs dry", &friction);
    let o = &ws.samples.last().unwrap().observation;
    assert_eq!((o.rear.mu, o.front.mu), (0.3, 0.3), "on the low side");
    assert!(models_wet.rear_slip <= 0.05, "{models_wet:?}");
    assert!(models_wet.path <= 0.01, "{models_wet:?}");
    assert!(
        friction.rear_slip > 10.0 * models_wet.rear_slip,
        "the friction must matter: {friction:?} against {models_wet:?}"
    );
}

/// The Sec. VII turn at 15 m/s held by the rider's yaw-rate loop (yaw rate
/// ramped to 0.075 rad/s over 1–5 s: lateral friction use about 0.12 on
/// the dry road), the speed held (well-damped gains of accel_in_turn);
/// 1 kHz ticks (the machine's step). A tighter turn (0.2 rad/s through a
/// μ = 0.5 band) loses the machine's front tire; 0.15 rad/s excites its
/// weave, which the models damp differently (steer RMS 13 % apart).
const TURN: &str = r#"
name = "low_mu_patch_turn"
description = "the Sec. VII right turn at 15 m/s through a band of low friction"
duration_s = 14.0
output_rate_hz = 100.0
control_rate_hz = 1000.0

[initial]
speed_mps = 15.0

[rider.speed]
target = { kind = "constant", value = 15.0 }
kp = 129.0
ki = 83.0

[rider.yaw_rate]
target = { kind = "ramp", t0_s = 1.0, t1_s = 5.0, from = 0.0, to = 0.075 }
kp = 50.0
ki = 150.0
sign = -1.0
"#;

/// A band of μ = 0.3 across the turn's path: 3 m ≤ y < 12 m (crossed
/// over about 5.3–7.8 s, the lateral friction use going from 0.12 to 0.4).
const PATCH: &str =
    "[road]\nfriction = [ { x_min = -inf, x_max = inf, y_min = 3.0, y_max = 12.0, scale = 0.3 } ]";

/// Reference: the multibody machine in its equivalence configuration, and
/// the dry run as the baseline of the friction's effect. The band is
/// crossed at a slant, so the front leaves it before the rear: for some
/// samples the two tires are on different surfaces, in both models at the
/// same sample. Bug caught: μ looked up at one point for both tires (or at
/// A), a lookup late by an interval or more, a rescaled model whose
/// carried derivative or multistep history is the dry one's, friction not
/// reaching the symbolic lateral force.
#[test]
fn both_models_agree_on_a_turn_through_a_low_mu_patch() {
    let v = vehicle();
    let wet = manoeuvre(TURN, PATCH);
    let dry = manoeuvre(TURN, "");
    let (ws, wm) = runs(&v, &wet);
    let (ds, dm) = runs(&v, &dry);
    show("machine, patch vs dry", &difference(&dm, &wm));
    let models_wet = difference(&wm, &ws);
    let models_dry = difference(&dm, &ds);
    let friction = difference(&ds, &ws);
    show("patch, symbolic vs machine", &models_wet);
    show("dry, symbolic vs machine", &models_dry);
    show("symbolic, patch vs dry", &friction);
    eprintln!(
        "symbolic wall time: dry {:.3} s, on the patch {:.3} s (AD path while μ ≠ 1)",
        ds.wall_time_s, ws.wall_time_s
    );
    assert!(
        models_dry.roll <= 0.02 && models_dry.steer <= 0.05,
        "{models_dry:?}"
    );
    assert!(models_wet.roll <= 0.02, "{models_wet:?}");
    assert!(models_wet.steer <= 0.05, "{models_wet:?}");
    assert!(models_wet.path <= 0.01, "{models_wet:?}");
    assert!(
        friction.steer > 3.0 * models_wet.steer && friction.roll > 2.0 * models_wet.roll,
        "the friction must matter: {friction:?} against {models_wet:?}"
    );
    // Each tire on its own surface: the same samples split in both models.
    let split = |r: &RunResult| -> Vec<f64> {
        r.samples
            .iter()
            .filter(|s| s.observation.rear.mu != s.observation.front.mu)
            .map(|s| s.t_s)
            .collect()
    };
    let (sa, sb) = (split(&ws), split(&wm));
    eprintln!("tires on different surfaces at t = {sa:?} (symbolic), {sb:?} (machine)");
    assert!(
        !sa.is_empty() && !sb.is_empty(),
        "the tires never on different surfaces"
    );
    // The paths agree to centimetres (a few ms at 15 m/s): the windows
    // match to one output sample.
    let sample = 1.0 / wet.output_rate_hz;
    for (a, b) in [(sa[0], sb[0]), (sa[sa.len() - 1], sb[sb.len() - 1])] {
        assert!((a - b).abs() <= sample * 1.001, "{sa:?} against {sb:?}");
    }
    let on_patch = ws
        .samples
        .iter()
        .filter(|s| s.observation.rear.mu == 0.3)
        .count();
    assert!(on_patch > 100, "{on_patch} samples on the patch");
}
