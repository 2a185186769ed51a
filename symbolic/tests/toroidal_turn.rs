//! Toroidal tires in motion: Newton–Euler balances at the torus contacts,
//! the steady turn against the classical toroidal-tire roll, trim and
//! linearization.

mod common;

use common::{Rng, vehicle};
use symbolic::balance::detail;
use symbolic::trim::{TrimTarget, solve};
use symbolic::{FrontContact, Inputs, Model, Options, State, TireShape, linearize};

const PAPER_TURN: TrimTarget = TrimTarget {
    speed: 15.0,
    yaw_rate: 0.075,
    front_split: 0.0,
};

fn rolling_states(n: usize, seed: u64, rear_radius: f64) -> Vec<(State, Inputs)> {
    let mut rng = Rng(seed);
    (0..n)
        .map(|_| {
            let u = rng.range(8.0, 25.0);
            let psi = rng.range(-3.0, 3.0);
            let q = [
                rng.range(-9.0, 9.0),
                rng.range(-9.0, 9.0),
                psi,
                rng.range(-0.6, 0.6),
                rng.range(-0.1, 0.1),
                0.0,
                0.0,
            ];
            let (s, c) = psi.sin_cos();
            let (vx, vy) = (u, rng.range(-0.3, 0.3));
            let qd = [
                vx * c - vy * s,
                vx * s + vy * c,
                rng.range(-0.3, 0.3),
                rng.range(-0.5, 0.5),
                rng.range(-0.5, 0.5),
                -u / rear_radius * rng.range(0.99, 1.01),
                -u / rear_radius * rng.range(0.99, 1.01),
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

/// Reference: Newton–Euler (eqs. 29–31) about A with the forces at the true
/// torus contacts, independent of the Lagrangian (with `Exact`, the road's
/// vertical reactions at P and S are solved from the vertical force and the
/// pitch moment). Catches forces applied at the wrong point, a wrong
/// material velocity at the contact (power), a kinematic term missing from
/// the EOMs; ≤ 1e-6 N, N m, W.
#[test]
fn newton_euler_balances_hold_at_the_torus_contacts() {
    let rr = vehicle().geometry.rear_radius;
    for contact in [FrontContact::Exact, FrontContact::Free] {
        let m = Model::new(
            &vehicle(),
            Options {
                front_contact: contact,
                ..Options::toroidal()
            },
        );
        for (s, u) in rolling_states(60, 21, rr) {
            let d = detail(&m, &s, &u);
            assert!(
                d.balance.force_n < 1e-6,
                "{contact:?} ΔF {:?}",
                d.force_residual_n
            );
            assert!(
                d.balance.moment_nm < 1e-6,
                "{contact:?} ΔM {:?}",
                d.moment_residual_nm
            );
            assert!(
                d.balance.power_w.abs() < 1e-6,
                "{contact:?} ΔP {}",
                d.balance.power_w
            );
        }
    }
}

/// Trim with torus tires at the paper's turn: converges, balances to 1e-6,
/// and differs from the thin trim (the crown moves the roll by the classical
/// ≈ asin(ρ sin θ / (hG − ρ)), tenths of a degree); the linearization about
/// straight running runs from 5 to 30 m/s with weave and capsize found.
#[test]
fn trim_and_linearization_run_with_torus_tires() {
    let m = Model::new(&vehicle(), Options::toroidal());
    let t = solve(&m, &PAPER_TURN).expect("toroidal trim converges");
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
    let thin = solve(&Model::new(&vehicle(), Options::default()), &PAPER_TURN).unwrap();
    assert!(
        (t.roll - thin.roll).abs() > 1e-3,
        "torus roll {} vs thin {}",
        t.roll,
        thin.roll
    );
    for speed in [5.0, 10.0, 15.0, 20.0, 25.0, 30.0] {
        let lin = linearize::straight(&m, speed).expect("linearization");
        assert!(
            lin.eigen
                .iter()
                .all(|e| e.re.is_finite() && e.im.is_finite())
        );
        let named = |n: &str| {
            lin.eigen
                .iter()
                .any(|e| format!("{:?}", e.mode).eq_ignore_ascii_case(n))
        };
        assert!(
            named("weave") && named("capsize"),
            "{speed} m/s: {:?}",
            lin.eigen
        );
    }
}

/// Reference: the classical toroidal-tire steady turn,
/// φ = θ + asin(ρ sin θ / (hG − ρ)), tan θ = V ψ̇ / g: the machine rolls
/// about the line through the tires' cross-section centres at height ρ, the
/// ground forces act on the road line through the contacts. Built so that
/// nothing else enters: equal crown radii; no gyroscopic moments (wheel spin
/// and flywheel inertias zero) and no frame inertias (two point masses: the
/// ψ̇² product-of-inertia terms vanish, except the point masses' own, which
/// the reference includes exactly with each mass's lateral acceleration
/// ψ̇ (u − ψ̇ yi)); tire moments Mx, Mz off (qsx2, qsx3, dt, ssz2, ssz3,
/// qdz8 = 0); no drag; zero trail and e = 0, so steering moves neither Gf
/// nor (upright) the front contact off the road line; the lever Sy the trail
/// at lean leaves is included (see below). Then the balance must hold to
/// 1e-6 rad (measured: 2e-7 toroidal, 1e-9 thin), for the thin disc (ρ = 0,
/// φ = θ to the same terms) and the torus. Catches a missing
/// lateral contact shift (the whole asin term, ≈ 0.8°), ρ measured from the
/// wrong point, or the mass centre heights not ρ + (h − ρ) cos φ.
#[test]
fn steady_turn_roll_matches_the_classical_toroidal_formula() {
    let mut v = vehicle();
    let crown = v.geometry.front_crown_radius;
    v.geometry.rear_crown_radius = crown;
    v.geometry.trail = 0.0;
    v.geometry.e = 0.0;
    v.wheels.rear.spin_inertia = 0.0;
    v.wheels.front.spin_inertia = 0.0;
    v.flywheels.rear.inertia = 0.0;
    v.flywheels.front.inertia = 0.0;
    for frame in [&mut v.rear_frame, &mut v.front_frame] {
        let i = &mut frame.inertia;
        (i.xx, i.yy, i.zz, i.xy, i.xz, i.yz) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    }
    for t in [&mut v.tires.rear, &mut v.tires.front] {
        (t.qsx2, t.qsx3, t.dt, t.ssz2, t.ssz3, t.qdz8) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    }
    for (shape, rho) in [(TireShape::Thin, 0.0), (TireShape::Toroidal, crown)] {
        let m = Model::new(
            &v,
            Options {
                aero: false,
                tire_shape: shape,
                ..Options::toroidal()
            },
        );
        let t = solve(&m, &PAPER_TURN).expect("trim");
        let (r, g) = (PAPER_TURN.yaw_rate, v.gravity);
        let u = t.state.qd[0];
        // Classical formula with V = speed of A, hG of the whole machine.
        let hg = v.mass_centre_height();
        let theta = (PAPER_TURN.speed * r / g).atan();
        let classical = theta + (rho * theta.sin() / (hg - rho)).asin();
        // Same balance, each point mass with its own lateral acceleration, and
        // the road's vertical force Nf at the front contact, whose steer-induced
        // offset Sy (≈ 2e-4 m: the trail at lean) is the one lever arm the
        // formula leaves out (S from the pose, itself checked against the torus
        // surface in `toroidal.rs`). Nf is the pitch balance about P of the two
        // weights (the road's reaction with the exact contact, not the tire law's
        // static load: zero trail moved S forward; the longitudinal inertial
        // forces, ≈ M ψ̇ v, change it by < 1 N, 1e-4 N m here):
        // Σ mi [g yi − ζi ψ̇ (u − ψ̇ yi)] − Nf Sy = 0, yi = (hi − ρ) sin φ, ζi = ρ + (hi − ρ) cos φ.
        let (_, hf) = v.front_mass_centre_upright();
        let (xf, _) = v.front_mass_centre_upright();
        let s = symbolic::kinematics::pose(&m, &t.state.q).s;
        let (s_x, s_y) = (s[0], s[1]);
        let b = v.geometry.b;
        let n_f = g * (v.rear_frame.mass * b + v.front_frame.mass * (xf + b)) / (s_x + b);
        let masses = [(v.rear_frame.mass, v.geometry.h), (v.front_frame.mass, hf)];
        let moment = |phi: f64| {
            masses
                .iter()
                .map(|&(mi, hi)| {
                    let (yi, zi) = ((hi - rho) * phi.sin(), rho + (hi - rho) * phi.cos());
                    mi * (g * yi - zi * r * (u - r * yi))
                })
                .sum::<f64>()
                - n_f * s_y
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if moment(mid) > 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let point_masses = 0.5 * (lo + hi);
        let correction = classical - theta;
        eprintln!(
            "trim roll {:.9} rad, classical {:.9}, point masses {:.9}, torus term {:.6}, steer {:.6}, Sy {:.3e} m",
            t.roll, classical, point_masses, correction, t.steer, s_y
        );
        assert!(
            (t.roll - point_masses).abs() < 1e-6,
            "{shape:?}: trim {} vs point-mass balance {}",
            t.roll,
            point_masses
        );
        // The classical formula itself leaves out the ψ̇² yi and Nf Sy terms
        // (≈ 1e-4 rad together here): 2e-4 is 1.6 % of its torus term.
        assert!(
            (t.roll - classical).abs() < 2e-4,
            "{shape:?}: trim {} vs classical {}",
            t.roll,
            classical
        );
        if shape == TireShape::Toroidal {
            assert!(
                correction > 0.5 * (crown * theta.sin() / hg),
                "torus term {correction}"
            );
        }
    }
}
