//! Linearization: AD Jacobian against finite differences, the longitudinal
//! mode against its closed form, and eigenvalues against nonlinear runs.

mod common;

use common::model;
use symbolic::linearize::{Mode, jacobian, straight};
use symbolic::sim::{SimConfig, Simulator};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Options, State};

#[test]
fn ad_jacobian_equals_finite_differences() {
    let m = model(Options::default());
    let t = solve(
        &m,
        &TrimTarget {
            speed: 12.0,
            yaw_rate: 0.1,
            front_split: 0.3,
        },
    )
    .unwrap();
    let a = jacobian(&m, &t.state, &t.inputs);
    let to_state = |z: &[f64; 9]| State {
        q: [0.0, 0.0, 0.0, z[0], z[1], 0.0, 0.0],
        qd: [z[2], z[3], z[4], z[5], z[6], z[7], z[8]],
    };
    let q = &t.state;
    let z0 = [
        q.q[3], q.q[4], q.qd[0], q.qd[1], q.qd[2], q.qd[3], q.qd[4], q.qd[5], q.qd[6],
    ];
    let f = |z: &[f64; 9]| {
        let s = to_state(z);
        let (qdd, _, _) = symbolic::dynamics::accelerations(&m, &s.q, &s.qd, &t.inputs);
        [
            z[5],
            z[6],
            qdd[0] + z[4] * z[3],
            qdd[1] - z[4] * z[2],
            qdd[2],
            qdd[3],
            qdd[4],
            qdd[5],
            qdd[6],
        ]
    };
    for j in 0..9 {
        let h = 1e-6 * (1.0 + z0[j].abs());
        let (mut zp, mut zm) = (z0, z0);
        zp[j] += h;
        zm[j] -= h;
        let (fp, fm) = (f(&zp), f(&zm));
        for i in 0..9 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            assert!(
                (fd - a[(i, j)]).abs() < 1e-5 * (1.0 + a[(i, j)].abs()),
                "A[{i}][{j}] AD {} FD {fd}",
                a[(i, j)]
            );
        }
    }
}

#[test]
fn longitudinal_mode_is_the_drag_time_constant() {
    // Straight running: du/dt = −ρ Cd A u δu / (M + Σ i_spin / R²).
    let m = model(Options::default());
    let v = m.vehicle();
    for speed in [5.0, 15.0, 30.0] {
        let l = straight(&m, speed).unwrap();
        let e = l
            .eigen
            .iter()
            .find(|e| e.mode == Mode::Longitudinal)
            .expect("a longitudinal mode");
        let r = v.geometry.rear_radius;
        let spin = v.wheels.rear.spin_inertia
            + v.wheels.front.spin_inertia
            + v.flywheels.rear.inertia * v.flywheels.rear.ratio.powi(2);
        let expected =
            -v.aero.air_density * v.aero.drag_area * speed / (v.total_mass() + spin / (r * r));
        assert!(
            (e.re - expected).abs() < 0.01 * expected.abs(),
            "{speed} m/s: {} vs {expected}",
            e.re
        );
    }
}

#[test]
fn modes_are_named_and_weave_stabilizes_with_speed() {
    let m = model(Options::default());
    let slow = straight(&m, 3.0).unwrap();
    let fast = straight(&m, 15.0).unwrap();
    let weave = |l: &symbolic::linearize::Linearization| {
        *l.eigen
            .iter()
            .find(|e| e.mode == Mode::Weave)
            .expect("weave")
    };
    assert!(weave(&slow).re > 0.0, "weave is unstable at walking speed");
    assert!(weave(&fast).re < 0.0, "and stable at 15 m/s");
    assert!(weave(&fast).frequency_hz > weave(&slow).frequency_hz);
    for mode in [
        Mode::Wobble,
        Mode::Capsize,
        Mode::WheelSpin,
        Mode::Longitudinal,
    ] {
        assert!(
            fast.eigen.iter().any(|e| e.mode == mode),
            "{mode:?} missing at 15 m/s"
        );
    }
    let wobble = fast.eigen.iter().find(|e| e.mode == Mode::Wobble).unwrap();
    assert!(wobble.frequency_hz > 4.0 * weave(&fast).frequency_hz);
}

/// Growth rate and angular frequency of roll in a nonlinear run from a small
/// perturbation of straight running, fitted over [t0, t1].
fn fitted(speed: f64, t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let m = model(Options::default());
    let t = solve(
        &m,
        &TrimTarget {
            speed,
            yaw_rate: 0.0,
            front_split: 0.0,
        },
    )
    .unwrap();
    let mut s = t.state;
    s.qd[3] = 1e-12;
    // Fixed steps: the accuracy of a linear response does not depend on its size.
    let config = SimConfig {
        integrator: symbolic::integrate::Integrator::Rk4 { step_s: 1e-3 },
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(&m, s, config);
    let dt = 0.002;
    let mut out = vec![];
    while sim.time() < t1 {
        sim.advance(&t.inputs, dt).unwrap();
        if sim.time() >= t0 {
            out.push((sim.time(), sim.state().q[3]));
        }
    }
    out
}

#[test]
fn capsize_eigenvalue_matches_a_nonlinear_run() {
    // At 15 m/s the slowest lateral mode is capsize: after the oscillatory
    // modes die out, roll decays as exp(λ t).
    let m = model(Options::default());
    let l = straight(&m, 15.0).unwrap();
    let cap = l.eigen.iter().find(|e| e.mode == Mode::Capsize).unwrap();
    let series = fitted(15.0, 6.0, 14.0);
    let (ta, pa) = series[0];
    let (tb, pb) = *series.last().unwrap();
    let rate = (pb / pa).ln() / (tb - ta);
    assert!(
        (rate - cap.re).abs() < 0.01 * cap.re.abs(),
        "run {rate}, eigenvalue {}",
        cap.re
    );
}

#[test]
fn weave_eigenvalue_matches_a_nonlinear_run() {
    // At 3 m/s weave grows: successive roll peaks grow by exp(2π re/im) and
    // come every 2π/im.
    let m = model(Options::default());
    let l = straight(&m, 3.0).unwrap();
    let w = l.eigen.iter().find(|e| e.mode == Mode::Weave).unwrap();
    let series = fitted(3.0, 1.0, 12.0);
    let peaks: Vec<(f64, f64)> = series
        .windows(3)
        .filter(|x| x[1].1 > x[0].1 && x[1].1 >= x[2].1)
        .map(|x| x[1])
        .collect();
    assert!(peaks.len() >= 3, "{peaks:?}");
    let (a, b) = (peaks[peaks.len() - 2], peaks[peaks.len() - 1]);
    let period = b.0 - a.0;
    let growth = (b.1 / a.1).ln() / period;
    assert!(
        (2.0 * std::f64::consts::PI / period - w.im).abs() < 0.01 * w.im,
        "ω run {}, eigen {}",
        2.0 * std::f64::consts::PI / period,
        w.im
    );
    assert!(
        (growth - w.re).abs() < 0.02 * w.re.abs(),
        "growth run {growth}, eigen {}",
        w.re
    );
}

/// Reference: eq. (24)'s generalized forces of the three torques, unit
/// vectors on δ (τ) and minus unit vectors on θr, θf (τwr, τwf, which act
/// on the wheel against the frame), and the mass matrix M(q) of the
/// energies: a unit torque changes the accelerations by M⁻¹ Q and nothing
/// else (the torques move no tire force at a fixed state). So M times each
/// column's acceleration part must be that Q, and the two position rows
/// zero. Bug caught: the input Jacobian's columns swapped or of the wrong
/// sign, a column taken at the wrong state, or the drive split applied twice.
#[test]
fn input_jacobian_is_the_mass_matrix_inverse_of_the_torques_generalized_forces() {
    use symbolic::coords::{DELTA, THETA_F, THETA_R};
    let m = model(Options::default());
    let t = solve(
        &m,
        &TrimTarget {
            speed: 12.0,
            yaw_rate: 0.1,
            front_split: 0.3,
        },
    )
    .unwrap();
    let b = symbolic::linearize::input_jacobian(&m, &t.state, &t.inputs);
    let ev = symbolic::dynamics::evaluate(&m, &t.state.q, &t.state.qd);
    for (col, (dof, sign)) in [(THETA_R, -1.0), (THETA_F, -1.0), (DELTA, 1.0)]
        .into_iter()
        .enumerate()
    {
        assert_eq!((b[(0, col)], b[(1, col)]), (0.0, 0.0));
        let qdd: Vec<f64> = (2..9).map(|i| b[(i, col)]).collect();
        for (i, row) in ev.mass.iter().enumerate() {
            let q: f64 = row.iter().zip(&qdd).map(|(a, x)| a * x).sum();
            let want = if i == dof { sign } else { 0.0 };
            assert!(
                (q - want).abs() < 1e-8,
                "column {col}, row {i}: {q} vs {want}"
            );
        }
    }
}
