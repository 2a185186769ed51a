//! The steady turn of Sec. VII: Newton trim, its balances, and its figures
//! against independent estimates.

mod common;

use common::model;
use symbolic::Options;
use symbolic::balance::detail;
use symbolic::trim::{TrimError, TrimTarget, solve, solve_direct};

const PAPER_TURN: TrimTarget = TrimTarget {
    speed: 15.0,
    yaw_rate: 0.075,
    front_split: 0.0,
};

#[test]
fn trim_satisfies_the_balances_to_the_floor() {
    let m = model(Options::default());
    for split in [0.0, 0.3, 0.7] {
        let t = solve(
            &m,
            &TrimTarget {
                front_split: split,
                ..PAPER_TURN
            },
        )
        .expect("trim converges");
        assert!(
            t.iterations <= 10,
            "Newton took {} iterations",
            t.iterations
        );
        assert!(t.balance.force_n <= 1e-6, "|ΔF| = {}", t.balance.force_n);
        assert!(
            t.balance.moment_nm <= 1e-6,
            "|ΔM| = {}",
            t.balance.moment_nm
        );
        assert!(
            t.balance.power_w.abs() <= 1e-6,
            "ΔP = {}",
            t.balance.power_w
        );
        // Split honoured.
        let total = t.inputs.tau_rear + t.inputs.tau_front;
        assert!((t.inputs.tau_front - split * total).abs() < 1e-9 * total.abs());
    }
}

#[test]
fn roll_matches_the_moment_balance_of_a_leaning_machine_with_gyroscopic_wheels() {
    // About the ground line: M g hG sinφ = M ay hG cosφ − ΣMx − ψ̇ Hs cosφ,
    // Hs the (negative) spin angular momentum along the axles. Leaving out
    // the gyroscopic term moves φ by ≈ 0.28°, so a sign error fails here.
    let m = model(Options::default());
    let v = m.vehicle();
    let t = solve(&m, &PAPER_TURN).unwrap();
    let mass = v.total_mass();
    let hg = v.mass_centre_height();
    let ay = PAPER_TURN.yaw_rate * t.state.qd[0];
    let hs = (v.wheels.rear.spin_inertia + v.flywheels.rear.inertia * v.flywheels.rear.ratio)
        * t.rear.spin_rate
        + (v.wheels.front.spin_inertia + v.flywheels.front.inertia * v.flywheels.front.ratio)
            * t.front.spin_rate;
    let mx = t.rear.mx + t.front.mx;
    let g = v.gravity;
    let mut phi: f64 = (ay / g).atan();
    for _ in 0..50 {
        let rhs = mass * ay * hg * phi.cos() - mx - PAPER_TURN.yaw_rate * hs * phi.cos();
        phi = (rhs / (mass * g * hg)).asin();
    }
    let err_deg = (t.roll - phi).to_degrees().abs();
    assert!(
        err_deg < 0.05,
        "trim roll {:.4}°, analytic {:.4}°",
        t.roll.to_degrees(),
        phi.to_degrees()
    );
    let no_gyro = ((mass * ay * hg * phi.cos() - mx) / (mass * g * hg)).asin();
    assert!(
        (t.roll - no_gyro).to_degrees().abs() > 0.2,
        "the gyroscopic term must matter"
    );
    assert!(
        t.roll > (ay / g).atan(),
        "gyroscopic and overturning moments add lean"
    );
}

#[test]
fn steer_matches_the_kinematic_steer_corrected_by_the_slip_angles() {
    // Steady-turn geometry: the front wheel's heading on the ground Δ obeys
    // Δ ≈ w/R + αf − αr, and δ = Δ cos φ / cos ε for a leaned steering axis
    // (small angles). The trim must agree to better than 2 %.
    let m = model(Options::default());
    let g = &m.vehicle().geometry;
    let t = solve(&m, &PAPER_TURN).unwrap();
    let w = m.vehicle().wheelbase();
    let ground = w / t.radius + t.front.alpha - t.rear.alpha;
    let predicted = ground * t.roll.cos() / g.caster.cos();
    assert!(
        (t.steer - predicted).abs() < 0.02 * predicted,
        "trim δ {:.4}°, predicted {:.4}°",
        t.steer.to_degrees(),
        predicted.to_degrees()
    );
}

#[test]
fn drive_power_is_drag_dominated() {
    let m = model(Options::default());
    let v = m.vehicle();
    let t = solve(&m, &PAPER_TURN).unwrap();
    let drag_power = 0.5 * v.aero.air_density * v.aero.drag_area * 15.0_f64.powi(3);
    let d = detail(&m, &t.state, &t.inputs);
    // Every watt is accounted for: drag, slip and tire-moment losses.
    let sum = -(d.aero_power_w + d.slip_power_w + d.tire_moment_power_w);
    assert!((t.drive_power - sum).abs() < 1e-6);
    assert!(
        (d.aero_power_w + drag_power).abs() < 0.01 * drag_power,
        "drag power {}",
        d.aero_power_w
    );
    assert!(
        t.drive_power > drag_power && t.drive_power < 1.05 * drag_power,
        "P = {}",
        t.drive_power
    );
}

#[test]
fn a_left_turn_trims_to_the_mirror_of_the_right_turn() {
    let m = model(Options::default());
    let r = solve(&m, &PAPER_TURN).unwrap();
    let l = solve(
        &m,
        &TrimTarget {
            yaw_rate: -PAPER_TURN.yaw_rate,
            ..PAPER_TURN
        },
    )
    .unwrap();
    assert!((r.roll + l.roll).abs() < 1e-12 && (r.steer + l.steer).abs() < 1e-12);
    assert!((r.inputs.tau_steer + l.inputs.tau_steer).abs() < 1e-9);
    assert!((r.drive_power - l.drive_power).abs() < 1e-9);
}

#[test]
fn bad_targets_are_refused() {
    let m = model(Options::default());
    for t in [
        TrimTarget {
            speed: -1.0,
            ..PAPER_TURN
        },
        TrimTarget {
            speed: f64::NAN,
            ..PAPER_TURN
        },
        TrimTarget {
            front_split: 1.5,
            ..PAPER_TURN
        },
    ] {
        assert!(matches!(solve(&m, &t), Err(TrimError::Invalid { .. })));
    }
}

/// Reference: the point-mass lean atan(V ψ̇ / g) = +6.5° of the 200 m
/// right-hand turn at 15 m/s, the rider's torque bound and |Mx| ≤ Z ρ.
/// Bug caught: an `ok` trim that leans out of its turn (front qsx2 = 5:
/// roll −41.6°, τ = −393 N m, issue 24) reported with no warning, or a
/// warning on the credible fixture.
#[test]
fn implausible_trims_warn_with_their_amounts() {
    use symbolic::plausibility::trim_warnings;
    let target = TrimTarget {
        speed: 15.0,
        yaw_rate: 0.075,
        front_split: 0.0,
    };
    let model = symbolic::Model::new(&common::vehicle(), Options::default());
    let t = solve(&model, &target).unwrap();
    assert_eq!(trim_warnings(&model, &t), Vec::<String>::new());

    let mut v = common::vehicle();
    v.tires.front.qsx2 = 5.0;
    let model = symbolic::Model::new(&v, Options::default());
    let t = solve(&model, &target).unwrap();
    assert!(t.residual < 1e-9, "the equations hold: {}", t.residual);
    assert!(t.roll < 0.0, "leans left in a right-hand turn: {}", t.roll);
    let w = trim_warnings(&model, &t);
    assert!(
        w.iter()
            .any(|w| w.contains("leans out of its turn") && w.contains("6.5")),
        "{w:?}"
    );
    assert!(w.iter().any(|w| w.contains("steering torque")), "{w:?}");
    assert!(
        w.iter()
            .any(|w| w.contains("front tire's overturning moment")),
        "{w:?}"
    );
}

/// The suite's toroidal model (exact front contact, quasi-static load
/// transfer) on the calibrated vehicle at the roll sweep's leans, 15 m/s
/// (issue 19). Reference: Newton from the point-mass lean fails from 38° up
/// (it wanders to a steer past 1.2 rad, where the front contact has no
/// solution, measured with `solve_direct`), so `solve` follows the family
/// up in yaw rate; where both converge the two must be the same root (to
/// 1e-9 rad), and every trim must satisfy the Newton–Euler balances
/// (eqs. 29–31, independent of the Lagrangian) to 1e-6. Bug caught: the
/// trim failing at 40° and 45° (the sweep's missing rows), or a
/// continuation that lands on another branch than the direct solve.
#[test]
fn toroidal_trim_converges_to_45_degrees_and_matches_the_direct_solve() {
    let m = model(Options {
        loads: symbolic::LoadModel::QuasiStaticTransfer,
        ..Options::toroidal()
    });
    let g = m.vehicle().gravity;
    let mut direct_failed = false;
    for lean_deg in [30.0, 35.0, 40.0, 45.0_f64] {
        let target = TrimTarget {
            speed: 15.0,
            yaw_rate: g * lean_deg.to_radians().tan() / 15.0,
            front_split: 0.0,
        };
        let t = solve(&m, &target).expect("trim converges");
        let b = detail(&m, &t.state, &t.inputs).balance;
        assert!(
            b.force_n < 1e-6 && b.moment_nm < 1e-6 && b.power_w < 1e-6,
            "{lean_deg}°: balances {b:?}"
        );
        // The torus leans further than the point mass, never less.
        assert!(
            t.roll > lean_deg.to_radians(),
            "{lean_deg}°: roll {}",
            t.roll
        );
        match solve_direct(&m, &target) {
            Ok(d) => assert!(
                (d.roll - t.roll).abs() < 1e-9 && (d.steer - t.steer).abs() < 1e-9,
                "{lean_deg}°: direct ({}, {}) vs solve ({}, {})",
                d.roll,
                d.steer,
                t.roll,
                t.steer
            ),
            Err(TrimError::NoConvergence { .. }) => direct_failed = true,
            Err(e) => panic!("{lean_deg}°: {e}"),
        }
    }
    assert!(
        direct_failed,
        "the continuation was never needed: the test tests nothing"
    );
}
