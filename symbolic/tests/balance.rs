//! The Newton–Euler balances (eqs. 29–31) of the Lagrangian model's motion:
//! forces, moments about A and power, evaluated independently of the EOMs.

mod common;

use common::{Rng, model};
use symbolic::balance::detail;
use symbolic::{ForceModel, Inputs, Options, State};

fn rolling_states(n: usize, seed: u64) -> Vec<(State, Inputs)> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let u = rng.range(8.0, 25.0);
            let q = [
                rng.range(-9.0, 9.0),
                rng.range(-9.0, 9.0),
                rng.range(-3.0, 3.0),
                rng.range(-0.6, 0.6),
                rng.range(-0.1, 0.1),
                0.0,
                0.0,
            ];
            let (s, c) = q[2].sin_cos();
            let (vx, vy) = (u, rng.range(-0.3, 0.3));
            let qd = [
                vx * c - vy * s,
                vx * s + vy * c,
                rng.range(-0.3, 0.3),
                rng.range(-0.5, 0.5),
                rng.range(-0.5, 0.5),
                -u / 0.3048 * rng.range(0.99, 1.01),
                -u / 0.3048 * rng.range(0.99, 1.01),
            ];
            let i = Inputs {
                tau_rear: rng.range(-50.0, 100.0),
                tau_front: rng.range(-30.0, 60.0),
                tau_steer: rng.range(-20.0, 20.0),
            };
            (State { q, qd }, i)
        })
        .collect()
}

#[test]
fn newton_euler_balances_hold_for_the_exact_model_in_any_motion() {
    let m = model(Options::default());
    for (s, u) in rolling_states(100, 21) {
        let d = detail(&m, &s, &u);
        let scale_f = 2500.0;
        assert!(
            d.balance.force_n < 1e-9 * scale_f,
            "ΔF {:?}",
            d.force_residual_n
        );
        assert!(
            d.balance.moment_nm < 1e-9 * scale_f,
            "ΔM {:?}",
            d.moment_residual_nm
        );
        assert!(
            d.balance.power_w.abs() < 1e-9 * 1e5,
            "ΔP {}",
            d.balance.power_w
        );
    }
}

#[test]
fn balances_detect_a_wrong_model() {
    // The paper's printed generalized forces are not the exact virtual work:
    // evaluated on its own motion, the Newton–Euler balance sees the gap.
    let m = model(Options {
        forces: ForceModel::Paper,
        ..Options::default()
    });
    let worst = rolling_states(50, 4)
        .iter()
        .map(|(s, u)| detail(&m, s, u).balance.moment_nm)
        .fold(0.0, f64::max);
    assert!(worst > 1e-3, "a test that cannot fail: {worst}");
}
