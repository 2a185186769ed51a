//! The AD equations of motion against finite differences of T, the mass
//! matrix's structure, conservation of energy and mirror symmetry.

mod common;

use common::{Rng, model};
use symbolic::dynamics::{accelerations, evaluate, state_derivative};
use symbolic::energy::kinetic;
use symbolic::integrate::Integrator;
use symbolic::kinematics::{pose, rates};
use symbolic::sim::{SimConfig, Simulator};
use symbolic::{Inputs, Model, Options, State};

fn t_of(m: &Model, q: &[f64; 7], qd: &[f64; 7]) -> f64 {
    kinetic(m, &rates(m, &pose(m, q), qd))
}

fn free() -> Options {
    Options {
        tires: false,
        damper: false,
        aero: false,
        ..Options::default()
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_the_hessian_of_t() {
    let m = model(Options::default());
    for i in 0..=12 {
        for j in 0..=12 {
            let phi = -1.2 + 2.4 * i as f64 / 12.0;
            let delta = -0.8 + 1.6 * j as f64 / 12.0;
            let q = [1.0, -2.0, 0.3, phi, delta, 0.5, -0.5];
            let ev = evaluate(&m, &q, &[0.0; 7]);
            let mm = nalgebra::SMatrix::<f64, 7, 7>::from_fn(|a, b| ev.mass[a][b]);
            assert_eq!(mm, mm.transpose());
            let eig = mm.symmetric_eigenvalues();
            assert!(
                eig.min() > 0.0,
                "not positive definite at φ={phi}, δ={delta}: {eig}"
            );
        }
    }
    // Hessian of T by central differences of T itself, at random states.
    let mut rng = Rng(3);
    for _ in 0..20 {
        let (q, _) = rng.state(1.0, 0.6);
        let ev = evaluate(&m, &q, &[0.0; 7]);
        for a in 0..7 {
            for b in 0..7 {
                let mut ea = [0.0; 7];
                ea[a] += 1.0;
                ea[b] += 1.0;
                let (mut pa, mut pb) = ([0.0; 7], [0.0; 7]);
                pa[a] = 1.0;
                pb[b] = 1.0;
                let fd = t_of(&m, &q, &ea) - t_of(&m, &q, &pa) - t_of(&m, &q, &pb);
                assert!(
                    (fd - ev.mass[a][b]).abs() < 1e-10 * (1.0 + fd.abs()),
                    "M[{a}][{b}]"
                );
            }
        }
    }
}

#[test]
fn ad_lagrange_terms_equal_finite_differences_of_t() {
    let m = model(free());
    let mut rng = Rng(5);
    for _ in 0..20 {
        let (q, qd) = rng.state(0.9, 0.6);
        let qdd: [f64; 7] = std::array::from_fn(|_| rng.range(-3.0, 3.0));
        let ev = evaluate(&m, &q, &qd);
        // AD: d/dt ∂T/∂q̇ − ∂T/∂q + ∂V/∂q = M q̈ − f.
        let ad: [f64; 7] = std::array::from_fn(|i| {
            (0..7).map(|j| ev.mass[i][j] * qdd[j]).sum::<f64>() - ev.lagrange[i]
        });
        // FD: ∂T/∂q̇ by central differences, then its time derivative along
        // (q + q̇ s + ½ q̈ s², q̇ + q̈ s); ∂T/∂q and ∂V/∂q by central differences.
        // T is quadratic in q̇, so a central difference in q̇ is exact at any step.
        let hv = 1.0;
        let h = 1e-4;
        let p = |q: &[f64; 7], qd: &[f64; 7], i: usize| {
            let (mut a, mut b) = (*qd, *qd);
            a[i] += hv;
            b[i] -= hv;
            (t_of(&m, q, &a) - t_of(&m, q, &b)) / (2.0 * hv)
        };
        let at = |s: f64| -> ([f64; 7], [f64; 7]) {
            (
                std::array::from_fn(|k| q[k] + qd[k] * s + 0.5 * qdd[k] * s * s),
                std::array::from_fn(|k| qd[k] + qdd[k] * s),
            )
        };
        let v_of = |q: &[f64; 7]| symbolic::energy::potential(&m, &pose(&m, q));
        for i in 0..7 {
            let (q1, qd1) = at(h);
            let (q0, qd0) = at(-h);
            let dpdt = (p(&q1, &qd1, i) - p(&q0, &qd0, i)) / (2.0 * h);
            let (mut qa, mut qb) = (q, q);
            qa[i] += h;
            qb[i] -= h;
            let dtdq = (t_of(&m, &qa, &qd) - t_of(&m, &qb, &qd)) / (2.0 * h);
            let dvdq = (v_of(&qa) - v_of(&qb)) / (2.0 * h);
            let fd = dpdt - dtdq + dvdq;
            assert!(
                (fd - ad[i]).abs() < 1e-5 * (1.0 + ad[i].abs()),
                "eq {i}: FD {fd} vs AD {}",
                ad[i]
            );
        }
    }
}

#[test]
fn energy_is_conserved_without_tires_and_damper() {
    let m = model(free());
    let mut s = m.straight_running(12.0);
    s.q[3] = 0.2;
    s.qd[4] = 1.5;
    s.qd[2] = 0.3;
    let energy = |s: &State| {
        let ev = evaluate(&m, &s.q, &s.qd);
        ev.kinetic + ev.potential
    };
    let e0 = energy(&s);
    let config = SimConfig {
        integrator: Integrator::DormandPrince {
            rtol: 1e-12,
            atol: 1e-12,
            max_step_s: 0.01,
        },
        capsize_roll: 1e3,
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(&m, s, config);
    let mut worst: f64 = 0.0;
    for _ in 0..100 {
        sim.advance(&Inputs::default(), 0.1)
            .expect("free motion integrates");
        worst = worst.max((energy(sim.state()) - e0).abs() / e0.abs());
    }
    assert!(
        sim.state().q[3].abs() > 1.0,
        "the free machine should have fallen over"
    );
    assert!(worst < 1e-9, "relative energy drift {worst:e}");
}

#[test]
fn momentum_of_cyclic_coordinates_is_conserved_without_tires_and_gravity() {
    // No external forces: linear momentum (p_X, p_Y) and the angular momentum
    // about the vertical through the origin are constant.
    let m = model(Options {
        gravity: false,
        ..free()
    });
    let mut s = m.straight_running(8.0);
    s.q[3] = 0.3;
    s.qd[3] = 0.4;
    s.qd[4] = -1.0;
    let p0 = evaluate(&m, &s.q, &s.qd).momentum;
    let mut sim = Simulator::new(
        &m,
        s,
        SimConfig {
            capsize_roll: 1e3,
            ..SimConfig::default()
        },
    );
    for _ in 0..20 {
        sim.advance(
            &Inputs {
                tau_steer: 0.0,
                tau_rear: 0.0,
                tau_front: 0.0,
            },
            0.1,
        )
        .unwrap();
    }
    let st = sim.state();
    let p1 = evaluate(&m, &st.q, &st.qd).momentum;
    for i in [0, 1, 5, 6] {
        assert!(
            (p1[i] - p0[i]).abs() < 1e-8 * (1.0 + p0[i].abs()),
            "p[{i}] {} -> {}",
            p0[i],
            p1[i]
        );
    }
}

fn mirror(s: &State) -> State {
    let f = |v: &[f64; 7]| [v[0], -v[1], -v[2], -v[3], -v[4], v[5], v[6]];
    State {
        q: f(&s.q),
        qd: f(&s.qd),
    }
}

#[test]
fn a_left_turn_is_exactly_the_mirror_of_a_right_turn() {
    let m = model(Options::default());
    let mut rng = Rng(9);
    for _ in 0..50 {
        let (q, qd) = rng.state(0.5, 0.2);
        let s = State {
            q,
            qd: [
                15.0 + qd[0] * 0.1,
                qd[1] * 0.05,
                qd[2],
                qd[3],
                qd[4],
                -50.0 + qd[5] * 0.01,
                -50.0 + qd[6] * 0.01,
            ],
        };
        let u = Inputs {
            tau_rear: 20.0,
            tau_front: 5.0,
            tau_steer: 3.0,
        };
        let mu = Inputs {
            tau_steer: -3.0,
            ..u
        };
        let x = |s: &State| -> [f64; 14] {
            std::array::from_fn(|i| if i < 7 { s.q[i] } else { s.qd[i - 7] })
        };
        let d = state_derivative(&m, &x(&s), &u);
        let dm = state_derivative(&m, &x(&mirror(&s)), &mu);
        let sign = [1.0, -1.0, -1.0, -1.0, -1.0, 1.0, 1.0];
        let ms = mirror(&s);
        let e1 = symbolic::dynamics::evaluate(&m, &s.q, &s.qd);
        let e2 = symbolic::dynamics::evaluate(&m, &ms.q, &ms.qd);
        for i in 0..7 {
            assert_eq!(e2.lagrange[i], sign[i] * e1.lagrange[i], "lagrange {i}");
            for j in 0..7 {
                assert_eq!(
                    e2.mass[i][j],
                    sign[i] * sign[j] * e1.mass[i][j],
                    "mass {i} {j}"
                );
            }
        }
        let (_, c1, _) = accelerations(&m, &s.q, &s.qd, &u);
        let (_, c2, _) = accelerations(&m, &ms.q, &ms.qd, &mu);
        for k in 0..2 {
            assert_eq!(c2[k].forces.x, c1[k].forces.x);
            assert_eq!(c2[k].forces.y, -c1[k].forces.y);
            assert_eq!(c2[k].forces.mz, -c1[k].forces.mz);
        }
        for i in 0..14 {
            assert_eq!(dm[i], sign[i % 7] * d[i], "component {i}");
        }
    }
}
