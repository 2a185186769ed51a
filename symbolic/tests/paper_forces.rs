//! The paper's printed generalized forces (eqs. 2–6) against the exact
//! virtual work of the same tire forces and moments.
//!
//! Found: at δ = 0 they agree except (a) Qδ, where the printed (5) uses the
//! ground trail t as the arm normal to the steering axis (the geometry gives
//! t cos ε) and omits the overturning moment's axis component Mxf sin ε, and
//! (b) Qθ, where the exact work adds the aligning moment's component along
//! the cambered axle, Mz sin φ*. For δ ≠ 0, the printed exact-rotation forms
//! of (2)–(3) differ from the virtual work at second order in δ (upright),
//! their small-steer approximations at first order.

mod common;

use common::model;
use symbolic::dynamics::{evaluate, generalized_forces};
use symbolic::forces::Contact;
use symbolic::{ForceModel, Inputs, Model, Options};

fn q_of(m: &Model, phi: f64, delta: f64) -> ([f64; 7], [Contact<f64>; 2]) {
    let q = [0.0, 0.0, 0.0, phi, delta, 0.0, 0.0];
    let qd = [15.0, 0.2, 0.1, 0.05, 0.02, -49.5, -49.0];
    let ev = evaluate(m, &q, &qd);
    generalized_forces(m, &q, &qd, &ev, &Inputs::default())
}

fn opts(forces: ForceModel) -> Options {
    Options {
        forces,
        aero: false,
        ..Options::default()
    }
}

#[test]
fn at_zero_steer_exact_and_printed_forces_differ_only_by_the_identified_terms() {
    let exact = model(opts(ForceModel::Exact));
    let paper = model(opts(ForceModel::Paper));
    let g = &exact.vehicle().geometry;
    let (se, ce) = g.caster.sin_cos();
    for phi in [0.0, 0.1, -0.3, 0.5] {
        let (qe, c) = q_of(&exact, phi, 0.0);
        let (qp, _) = q_of(&paper, phi, 0.0);
        let scale = 1e-9 * 3000.0;
        // The file's l is a/cos ε − t to within its rounding of a.
        let l_geom = g.a / ce - g.trail;
        let yaw_tol = scale + c[1].forces.y.abs() * (g.l - l_geom).abs() * 1.0001;
        assert!(
            (qe[2] - qp[2]).abs() < yaw_tol,
            "Qψ at φ = {phi}: {} vs {}",
            qe[2],
            qp[2]
        );
        for i in [0, 1, 3] {
            assert!(
                (qe[i] - qp[i]).abs() < scale,
                "Q[{i}] at φ = {phi}: {} vs {}",
                qe[i],
                qp[i]
            );
        }
        let (f, z) = (&c[1].forces, c[1].load);
        let trail_arm = g.trail * (1.0 - ce) * (f.y * phi.cos() - z * phi.sin());
        let expected_delta = trail_arm + f.mx * se;
        assert!(
            (qe[4] - qp[4] - expected_delta).abs() < scale,
            "Qδ gap {} vs {expected_delta}",
            qe[4] - qp[4]
        );
        for (k, i) in [(0, 5), (1, 6)] {
            let axle = c[k].forces.mz * c[k].slip.camber.sin();
            assert!(
                (qe[i] - qp[i] - axle).abs() < scale,
                "Qθ gap {} vs {axle}",
                qe[i] - qp[i]
            );
        }
    }
}

/// Printed left-hand forms of (2)–(3) before their small-steer step.
fn printed_rotations(m: &Model, delta: f64, c: &[Contact<f64>; 2]) -> [f64; 3] {
    let g = &m.vehicle().geometry;
    let gamma = delta * g.caster.cos();
    let (r, f) = (&c[0].forces, &c[1].forces);
    [
        f.x * gamma.cos() - f.y * gamma.sin() + r.x,
        f.y * gamma.cos() + f.x * gamma.sin() + r.y,
        (f.y * gamma.cos() + f.x * gamma.sin()) * g.l - r.y * g.b + f.mz + r.mz,
    ]
}

#[test]
fn printed_rotations_agree_to_second_order_and_their_approximations_to_first() {
    let exact = model(opts(ForceModel::Exact));
    let paper = model(opts(ForceModel::Paper));
    // Qψ: the exact work also sees the contact S move with the steer; add its
    // first-order arm change (Sx − l) Fy − Sy Fx to the printed form.
    let gap = |delta: f64| -> ([f64; 3], [f64; 3]) {
        let (qe, c) = q_of(&exact, 0.0, delta);
        let (qp, _) = q_of(&paper, 0.0, delta);
        let mut rot = printed_rotations(&exact, delta, &c);
        let s = symbolic::kinematics::pose(&exact, &[0.0, 0.0, 0.0, 0.0, delta, 0.0, 0.0]).s;
        let f = c[1].force();
        rot[2] += (s[0] - exact.vehicle().geometry.l) * f[1] - s[1] * f[0];
        (
            std::array::from_fn(|i| qe[i] - rot[i]),
            std::array::from_fn(|i| qe[i] - qp[i]),
        )
    };
    let (rot1, apx1) = gap(2e-3);
    let (rot2, apx2) = gap(4e-3);
    for i in 0..3 {
        let order_rot = (rot2[i] / rot1[i]).abs().log2();
        let order_apx = (apx2[i] / apx1[i]).abs().log2();
        assert!(
            order_rot > 1.8,
            "Q[{i}]: printed rotation gap is of order {order_rot}"
        );
        assert!(
            (order_apx - 1.0).abs() < 0.2,
            "Q[{i}]: approximation gap is of order {order_apx}"
        );
    }
}
