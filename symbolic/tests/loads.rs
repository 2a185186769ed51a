//! The load models: the paper's constant static loads and the quasi-static
//! longitudinal transfer, checked against the Newton–Euler pitch balance.

mod common;

use common::model;
use symbolic::balance::detail;
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Inputs, LoadModel, Options};

#[test]
fn quasi_static_transfer_closes_the_pitch_balance_of_straight_running() {
    let stat = model(Options::default());
    let qs = model(Options {
        loads: LoadModel::QuasiStaticTransfer,
        ..Options::default()
    });
    let target = TrimTarget {
        speed: 20.0,
        yaw_rate: 0.0,
        front_split: 0.0,
    };
    let ts = solve(&stat, &target).unwrap();
    let tq = solve(&qs, &target).unwrap();
    let ds = detail(&stat, &ts.state, &ts.inputs);
    let dq = detail(&qs, &tq.state, &tq.inputs);
    let v = stat.vehicle();
    let drag = 0.5 * v.aero.air_density * v.aero.drag_area * 400.0;
    // Static loads leave the drag's pitch moment to the ground constraint ...
    assert!(
        (ds.constraint_pitch_nm.abs() - drag * v.aero.cp_height).abs()
            < 0.01 * drag * v.aero.cp_height,
        "{}",
        ds.constraint_pitch_nm
    );
    // ... the transfer carries it, and the loads still add up to the weight.
    // (To within the file's rounding of l against the contact a/cos ε − t.)
    let g = &v.geometry;
    let rounding = tq.front.fz * (g.l - (g.a / g.caster.cos() - g.trail)).abs();
    assert!(
        dq.constraint_pitch_nm.abs() < 1e-6 + 1.01 * rounding,
        "pitch residual {}",
        dq.constraint_pitch_nm
    );
    assert!(dq.constraint_vertical_n.abs() < 1e-6);
    assert!(
        tq.front.fz < ts.front.fz && tq.rear.fz > ts.rear.fz,
        "drag unloads the front"
    );
    assert!(
        dq.balance.force_n < 1e-6 && dq.balance.moment_nm < 1e-6 && dq.balance.power_w.abs() < 1e-6
    );
}

#[test]
fn accelerating_moves_load_to_the_rear() {
    let qs = model(Options {
        loads: LoadModel::QuasiStaticTransfer,
        aero: false,
        ..Options::default()
    });
    let s = qs.straight_running(15.0);
    let obs = |tau: f64| {
        symbolic::sim::observe(
            &qs,
            0.0,
            &s,
            &Inputs {
                tau_rear: tau,
                ..Inputs::default()
            },
        )
    };
    // Rolling freely there is no transfer; with the wheel slipping under a
    // drive force X the rear gains X hG / w (X at the transferred loads).
    let mut driven = s;
    driven.qd[5] *= 1.004;
    let o = symbolic::sim::observe(&qs, 0.0, &driven, &Inputs::default());
    let v = qs.vehicle();
    let st = v.static_loads();
    let expected = (o.rear.fx + o.front.fx) * v.mass_centre_height() / v.wheelbase();
    assert!(o.rear.fx > 50.0);
    assert!(
        (o.rear.fz - st.rear - expected).abs() < 1e-6 * st.rear,
        "{} vs {}",
        o.rear.fz - st.rear,
        expected
    );
    assert!((obs(0.0).rear.fz - st.rear).abs() < 1e-6);
}
