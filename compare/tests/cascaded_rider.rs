//! The cascaded rider's design (issue 19): the closed loop of each rider on
//! the linearized toroidal model at the roll sweep's turns (15 m/s, 5°–45°
//! of point-mass lean), at the steady turn's 100 Hz control rate.

mod common;

use compare::analysis::closed_loop::{
    LinearTurn, MIN_DECAY_PER_S, closed_loop_eigenvalues, linear_turn, margins,
};
use compare::analysis::roll_sweep::{SWEEP_LEANS_DEG, cascaded_turn_at};
use compare::scenario::cascade::{
    CASCADE_ROLL_KD, CASCADE_ROLL_KI, CASCADE_ROLL_KP, CASCADE_YAW_RATE_KI, CASCADE_YAW_RATE_KP,
};
use compare::scenario::rider::RiderSpec;
use compare::suite::config::workbench_symbolic_options;
use compare::{Manoeuvre, ModelId};
use vehicle::Vehicle;

use common::fixture;

const SPEED_MPS: f64 = 15.0;

/// The design grid of docs/cascaded-rider.md: inner kp, kd; outer ki, kp.
const GRID_ROLL_KP: [f64; 9] = [20.0, 40.0, 60.0, 80.0, 100.0, 150.0, 200.0, 300.0, 500.0];
const GRID_ROLL_KD: [f64; 8] = [0.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0];
const GRID_YAW_KI: [f64; 5] = [0.3, 1.0, 2.0, 3.0, 5.0];
const GRID_YAW_KP: [f64; 3] = [0.0, 0.3, 1.0];

fn setup() -> (symbolic::Model, Manoeuvre, Vec<LinearTurn>) {
    let v = Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    let m = Manoeuvre::from_file(fixture("manoeuvres/steady_turn.toml")).unwrap();
    let o = ModelId::SymbolicToroidal
        .symbolic_options(workbench_symbolic_options())
        .unwrap();
    let model = symbolic::Model::new(&v, o);
    let turns = SWEEP_LEANS_DEG
        .iter()
        .map(|l| {
            linear_turn(
                &model,
                SPEED_MPS,
                v.gravity * l.to_radians().tan() / SPEED_MPS,
            )
            .unwrap()
        })
        .collect();
    (model, m, turns)
}

fn cascaded(m: &Manoeuvre) -> RiderSpec {
    cascaded_turn_at(m, 0.1).rider
}

/// Reference: with no rider the closed loop is the plant held over each
/// period, whose eigenvalues are e^{λ dt} of the open-loop λ of
/// `symbolic::linearize::about` (an independent eigen decomposition of
/// the same Jacobian), so ln(μ)/dt must give them back. Bug caught: a
/// wrong zero-order hold (Φ ≠ e^{A dt}), a wrong log, or an input matrix
/// leaking into the loop without a rider.
#[test]
fn without_a_rider_the_loop_has_the_open_loop_eigenvalues() {
    let (model, m, turns) = setup();
    let dt = m.control_period_s();
    let t = &turns[5];
    let closed = closed_loop_eigenvalues(t, &RiderSpec::default(), dt).unwrap();
    let g = model.vehicle().gravity;
    let trim = symbolic::trim::solve(
        &model,
        &symbolic::trim::TrimTarget {
            speed: SPEED_MPS,
            yaw_rate: g * 30f64.to_radians().tan() / SPEED_MPS,
            front_split: model.vehicle().drive.front_split,
        },
    )
    .unwrap();
    let open = symbolic::linearize::about(&model, &trim.state, &trim.inputs).unwrap();
    for e in &open.eigen {
        let nearest = closed
            .iter()
            .map(|c| (c.re - e.re).hypot(c.im.abs() - e.im.abs()))
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 1e-6 * (1.0 + e.re.hypot(e.im)),
            "{e:?} not in {closed:?}"
        );
    }
}

/// Reference: last stop's measurement on the full machine, that at 30°
/// the paper's rider loses the turn in a roll oscillation of 1.5 Hz that
/// grows, with the grip to spare (`roll_sweep_limit.rs`). The linear
/// closed loop of the same rider on the toroidal model, a different model,
/// must show it independently: stable at 5°–15°, a pole with a positive
/// real part at 30° and above, at 30° of 1.3–1.7 Hz (the frequency falls
/// with the lean: 1.16 Hz at 45°). Bug caught: a
/// closed loop that does not close (no pole moves), a sign error in the
/// rider's law (the small turns unstable too), or the loss blamed on the
/// wrong mode.
#[test]
fn the_papers_rider_is_unstable_at_30_degrees_and_above() {
    let (_, m, turns) = setup();
    let dt = m.control_period_s();
    for (lean, t) in SWEEP_LEANS_DEG.iter().zip(&turns) {
        let top = closed_loop_eigenvalues(t, &m.rider, dt).unwrap()[0];
        eprintln!("paper's rider, {lean}°: {top:.4}");
        if *lean <= 15.0 {
            assert!(top.re < 0.0, "{lean}°: {top}");
        }
        if *lean >= 30.0 {
            assert!(top.re > 0.0, "{lean}°: {top}");
        }
        if *lean == 30.0 {
            let hz = top.im.abs() / std::f64::consts::TAU;
            assert!((1.3..1.7).contains(&hz), "{lean}°: {hz} Hz");
        }
    }
}

/// Reference: the design rule of docs/cascaded-rider.md: every pole at
/// every lean of 5°–45° decays at [`MIN_DECAY_PER_S`] or faster, and among
/// the grid's gains that do, the designed ones leave the fast poles
/// (|λ| > `closed_loop::FAST_POLE_RADPS`: weave, wobble, the roll loop) the largest
/// decay rate at the worst lean. Bug caught: a gain constant edited without
/// its derivation, or a design whose loop is unstable at some lean (the
/// full machine's 45° turn would then be luck).
#[test]
fn the_designed_cascade_is_stable_from_5_to_45_degrees_and_the_best_of_the_grid() {
    let (_, m, turns) = setup();
    let dt = m.control_period_s();
    let rider = cascaded(&m);
    let c = rider.cascade.as_ref().unwrap();
    assert_eq!(
        (
            c.roll.kp,
            c.roll.ki,
            c.roll.kd,
            c.yaw_rate.kp,
            c.yaw_rate.ki
        ),
        (
            CASCADE_ROLL_KP,
            CASCADE_ROLL_KI,
            CASCADE_ROLL_KD,
            CASCADE_YAW_RATE_KP,
            CASCADE_YAW_RATE_KI
        )
    );
    for (lean, t) in SWEEP_LEANS_DEG.iter().zip(&turns) {
        let top = closed_loop_eigenvalues(t, &rider, dt).unwrap()[0];
        eprintln!("cascaded rider, {lean}°: {top:.4}");
        assert!(top.re <= -MIN_DECAY_PER_S, "{lean}°: {top}");
    }
    let designed = margins(&turns, &rider, dt).unwrap();
    assert!(designed.admissible(), "{designed:?}");
    let mut best = (f64::INFINITY, [0.0; 4]);
    for kp in GRID_ROLL_KP {
        for kd in GRID_ROLL_KD {
            for yki in GRID_YAW_KI {
                for ykp in GRID_YAW_KP {
                    let mut r = rider.clone();
                    let c = r.cascade.as_mut().unwrap();
                    (c.roll.kp, c.roll.kd, c.yaw_rate.ki, c.yaw_rate.kp) = (kp, kd, yki, ykp);
                    let g = margins(&turns, &r, dt).unwrap();
                    if g.admissible() && g.fast_re < best.0 {
                        best = (g.fast_re, [kp, kd, yki, ykp]);
                    }
                }
            }
        }
    }
    eprintln!("designed {designed:?}, grid best {best:?}");
    assert_eq!(
        best.1,
        [
            CASCADE_ROLL_KP,
            CASCADE_ROLL_KD,
            CASCADE_YAW_RATE_KI,
            CASCADE_YAW_RATE_KP
        ]
    );
    assert_eq!(best.0, designed.fast_re);
}
