//! The machine split into a shared description and a plain-data state
//! (issue 18, item 5): a snapshot is a clone of the state, machines of one
//! description are independent, and a description moved to another road is
//! the one built on that road.

mod common;

use std::sync::Arc;

use multibody::road::{FrictionPatch, HeightGrid, Surface};
use multibody::{Config, Description, Inputs, Machine, Road, State, Suspension};

/// Speed of the runs [m/s].
const SPEED: f64 = 15.0;
/// Control interval of the runs [s].
const INTERVAL_S: f64 = 0.01;
/// Intervals before the snapshot [-].
const LEAD_IN: usize = 20;
/// Intervals compared after it [-].
const COMPARED: usize = 40;
/// Peak steering torque of the test input [N m]: enough to lean and turn
/// the machine, so that every coordinate moves.
const STEER_PEAK_NM: f64 = 8.0;
/// Drive torque of the test input [N m].
const DRIVE_NM: f64 = 40.0;
/// Friction scale of the low-grip road [-].
const LOW_MU: f64 = 0.6;
/// Start of the bump of the bumpy road, ahead of the front wheel and
/// within the run's reach [m].
const BUMP_X0_M: f64 = 2.0;
/// Grid spacing of the bump along x [m].
const BUMP_DX_M: f64 = 0.1;
/// Grid lines of the bump along x [-].
const BUMP_LINES: usize = 11;
/// Height of the bump [m].
const BUMP_HEIGHT_M: f64 = 0.005;
/// Half-width of the bump's grid across the road [m].
const BUMP_HALF_WIDTH_M: f64 = 1.0;

/// The inputs of interval `k`: a drive torque and a steering torque that
/// changes sign, so that the state is far from any symmetric one.
fn inputs(k: usize) -> Inputs {
    let phase = k as f64 * INTERVAL_S * 2.0 * std::f64::consts::PI;
    Inputs {
        tau_steer: STEER_PEAK_NM * phase.sin(),
        ..Inputs::drive(DRIVE_NM, 0.3)
    }
}

/// Advance `m` over intervals `from..to`, the state after each.
fn run(m: &mut Machine, from: usize, to: usize) -> Vec<State> {
    (from..to)
        .map(|k| {
            m.advance(&inputs(k), INTERVAL_S).expect("the run holds");
            m.state().clone()
        })
        .collect()
}

/// Whether two runs' states agree bit for bit, interval by interval.
fn same_runs(a: &[State], b: &[State]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.same_bits(y))
}

/// Reference: determinism of the step map, z(t + T) = Φ(z(t), u): from the
/// same state with the same inputs the machine must retrace its run.
/// Restore a snapshot taken mid-run and replay: every later state is
/// identical to the bit.
/// Bug caught: a field that changes while running kept outside the state
/// (slip states, airborne timers, chatter counters, the world's sets), so
/// that a restored machine carries the later run's value; or stepping that
/// depends on the pipeline's leftovers.
#[test]
fn a_restored_snapshot_replays_the_run_bit_for_bit() {
    let mut m = common::machine(&Config::default());
    m.set_straight_running(SPEED);
    run(&mut m, 0, LEAD_IN);
    let snapshot = m.state().clone();
    let first = run(&mut m, LEAD_IN, LEAD_IN + COMPARED);
    assert!(
        !first.last().unwrap().same_bits(&snapshot),
        "the run moves the state"
    );
    m.restore(snapshot.clone()).expect("own state");
    assert!(m.state().same_bits(&snapshot));
    let again = run(&mut m, LEAD_IN, LEAD_IN + COMPARED);
    assert!(same_runs(&first, &again), "the replay departs from the run");
    assert_eq!(m.time().to_bits(), first.last().unwrap().time().to_bits());
}

/// Reference: a description is immutable, so machines of one description
/// (shared through one `Arc`) and a machine built afresh from the same
/// vehicle and configuration are the same machine.
/// Bug caught: state leaking into the description (or shared between
/// machines), or a build that depends on anything but its inputs.
#[test]
fn machines_of_one_description_step_alike() {
    let v = common::vehicle();
    let config = Config::default();
    let desc = Arc::new(Description::new(&v, &config).expect("description"));
    let mut a = Machine::from_description(Arc::clone(&desc));
    let mut b = Machine::from_description(Arc::clone(&desc));
    let mut c = Machine::new(&v, &config).expect("machine");
    for m in [&mut a, &mut b, &mut c] {
        m.set_straight_running(SPEED);
    }
    // Interleaved, so that anything shared would be advanced twice.
    let mut runs = [Vec::new(), Vec::new(), Vec::new()];
    for k in 0..COMPARED {
        for (m, r) in [&mut a, &mut b, &mut c].into_iter().zip(&mut runs) {
            m.advance(&inputs(k), INTERVAL_S).expect("the run holds");
            r.push(m.state().clone());
        }
    }
    assert!(
        same_runs(&runs[0], &runs[1]),
        "two machines of one description"
    );
    assert!(
        same_runs(&runs[0], &runs[2]),
        "a shared and a fresh description"
    );
}

/// Reference: the road enters the description only through its ground and
/// its configuration's road; a description of a bumpy low-grip road moved
/// to the flat road (`Description::on_road`) must be the one built on the
/// flat road.
/// Bug caught: `on_road` keeping the old ground (the bump) or friction map,
/// which the cruising torque relies on to settle on a flat road.
#[test]
fn a_description_moved_to_another_road_is_the_one_built_there() {
    let v = common::vehicle();
    let bump = (0..BUMP_LINES)
        .map(|i| {
            let h =
                BUMP_HEIGHT_M * (std::f64::consts::PI * i as f64 / (BUMP_LINES - 1) as f64).sin();
            vec![h; 3]
        })
        .collect();
    let low = Road {
        surface: Surface::HeightField(HeightGrid {
            x0: BUMP_X0_M,
            y0: -BUMP_HALF_WIDTH_M,
            dx: BUMP_DX_M,
            dy: BUMP_HALF_WIDTH_M,
            heights: bump,
        }),
        friction: vec![FrictionPatch {
            x_min: f64::NEG_INFINITY,
            x_max: f64::INFINITY,
            y_min: f64::NEG_INFINITY,
            y_max: f64::INFINITY,
            scale: LOW_MU,
        }]
        .into(),
    };
    let on_low = Config {
        road: low,
        ..Config::default()
    };
    let low_desc = Description::new(&v, &on_low).expect("low-grip description");
    let moved = Arc::new(low_desc.on_road(&Road::default()).expect("flat road"));
    let built = Arc::new(Description::new(&v, &Config::default()).expect("flat"));
    let states = |d: Arc<Description>| {
        let mut m = Machine::from_description(d);
        m.set_straight_running(SPEED);
        run(&mut m, 0, COMPARED)
    };
    let low_run = states(Arc::new(low_desc));
    let flat_run = states(built);
    assert!(
        !same_runs(&low_run, &flat_run),
        "the road matters to the run"
    );
    assert!(same_runs(&states(moved), &flat_run));
}

/// Reference: a state is the state of one world; the locked suspension
/// has two joint DOFs fewer than the free one.
/// Bug caught: `restore` accepting a state of another description, which
/// would index the wrong bodies and DOFs.
#[test]
fn a_state_of_another_world_is_refused() {
    let free = common::machine(&Config::default());
    let mut locked = common::machine(&Config {
        suspension: Suspension::Locked,
        ..Config::default()
    });
    let e = locked
        .restore(free.state().clone())
        .expect_err("another world");
    assert_eq!(e.state_dofs, e.dofs + 2, "{e}");
    assert_eq!(e.state_bodies, e.bodies, "{e}");
}
