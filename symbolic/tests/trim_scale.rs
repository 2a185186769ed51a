//! Trim and linearization tolerances relative to the problem's scale
//! (issue 9, item 6): the stiff-tire limit (B·C·D ≈ 1e8) converges at every
//! speed, and the ordinary machine still converges to the absolute floor.

mod common;

use symbolic::balance::Balance;
use symbolic::trim::{TOLERANCE, TrimTarget, solve};
use symbolic::{Model, Options, linearize};

/// Factor on the stiffness factors Bx, By: B·C·D from ≈ 3e4 to ≈ 3e8 N.
const STIFF: f64 = 1.0e4;

fn stiff_model() -> Model {
    let mut v = common::vehicle();
    for t in [&mut v.tires.rear, &mut v.tires.front] {
        t.bx *= STIFF;
        t.by *= STIFF;
    }
    Model::new(&v, Options::default())
}

/// The Newton–Euler balances (eqs. 29–31), computed apart from the
/// Lagrangian residual Newton drives to zero, relative to the weight.
fn relative_balance(m: &Model, b: &Balance, speed: f64) -> f64 {
    let v = m.vehicle();
    let weight = v.total_mass() * v.gravity;
    let length = v.wheelbase();
    (b.force_n / weight)
        .max(b.moment_nm / (weight * length))
        .max(b.power_w.abs() / (weight * speed))
}

/// Reference: the balances of eqs. 29–31 (independent of the residual) and
/// the rolling-without-slip limit, where the slips vanish as 1/K. Bug
/// caught: the absolute 1e-9 tolerance refusing a trim whose residual sits
/// at the round-off floor of 1e8 N stiffnesses ("Newton did not converge …
/// residual 1.6e-8"), or a relative tolerance so loose the balances break.
#[test]
fn stiff_tires_trim_at_every_speed_and_satisfy_the_balances() {
    let m = stiff_model();
    // Straight running at every speed (what `linearize` trims). A stiff
    // turn (15 m/s, 0.075 rad/s) still fails to converge from the kinematic
    // guess (residual ≈ 0.6 after 60 iterations): a start-point problem,
    // not a tolerance one, left open.
    let cases = [5.0f64, 8.0, 12.0, 15.0, 20.0, 30.0, 45.0].map(|v| (v, 0.0));
    for (speed, yaw_rate) in cases {
        let target = TrimTarget {
            speed,
            yaw_rate,
            front_split: m.vehicle().drive.front_split,
        };
        let t = solve(&m, &target)
            .unwrap_or_else(|e| panic!("trim at {speed} m/s, {yaw_rate} rad/s: {e}"));
        let rel = relative_balance(&m, &t.balance, speed);
        assert!(rel < 1e-9, "{speed} m/s, {yaw_rate} rad/s: balance {rel:e}");
        // Rolling without slip: the slips are the forces over ≈ 1e8.
        for w in [&t.rear, &t.front] {
            assert!(w.lambda.abs() < 1e-5, "λ = {}", w.lambda);
            assert!(w.alpha.abs() < 1e-5, "α = {}", w.alpha);
        }
        linearize::straight(&m, speed).unwrap_or_else(|e| panic!("linearize at {speed} m/s: {e}"));
    }
}

/// Reference: the absolute floor [`TOLERANCE`] for a machine of ordinary
/// stiffness. Bug caught: the scale rule loosening the default trim.
#[test]
fn the_default_machine_still_converges_to_the_absolute_floor() {
    let m = common::model(Options::default());
    for speed in [5.0, 15.0, 30.0] {
        let t = solve(
            &m,
            &TrimTarget {
                speed,
                yaw_rate: 0.075,
                front_split: 0.0,
            },
        )
        .unwrap();
        assert!(t.residual <= TOLERANCE, "{speed} m/s: {}", t.residual);
    }
}

/// Reference: the hanging inputs (a frame mass, `b`, `e` or `f` of
/// 1e30 looped in nalgebra's Schur decomposition). Bug caught: an unbounded
/// eigen decomposition or Newton line search: the call never returns.
#[test]
fn extreme_vehicles_linearize_or_fail_by_name_within_the_budget() {
    type Edit = fn(&mut vehicle::Vehicle);
    let edits: [(&str, Edit); 5] = [
        ("rear_frame.mass", |v| v.rear_frame.mass = 1e30),
        ("front_frame.mass", |v| v.front_frame.mass = 1e30),
        ("geometry.b", |v| v.geometry.b = 1e30),
        ("geometry.e", |v| v.geometry.e = 1e30),
        ("geometry.f", |v| v.geometry.f = 1e30),
    ];
    for (name, edit) in edits {
        let mut v = common::vehicle();
        edit(&mut v);
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let m = Model::new(&v, Options::default());
            let r = linearize::straight(&m, 15.0)
                .map(|_| ())
                .map_err(|e| e.to_string());
            let _ = tx.send(r);
        });
        let r = rx
            .recv_timeout(std::time::Duration::from_secs(20))
            .unwrap_or_else(|_| panic!("{name} = 1e30: linearize did not return"));
        println!("{name} = 1e30: {r:?}");
    }
}
