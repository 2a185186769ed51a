//! The numerical linearization of the machine itself (`multibody::modes`):
//! its state chart, its independence of the horizon and the perturbation,
//! and a known answer (the longitudinal mode from the drag).

mod common;

use multibody::modes::jacobian::{self, Nominal};
use multibody::modes::{Linearization, Mode, Settings, about, state};
use multibody::{Config, Machine};

const SPEED_MPS: f64 = 15.0;

fn settled(config: &Config) -> (Machine, Nominal) {
    let mut m = common::machine(config);
    let n = jacobian::settle(&mut m, SPEED_MPS, Settings::default().settle_s).expect("settle");
    (m, n)
}

fn eig(l: &Linearization, mode: Mode) -> (f64, f64) {
    let e = l
        .mode(mode)
        .unwrap_or_else(|| panic!("no {mode:?} in {l:#?}"));
    (e.re, e.im)
}

/// Reference: identity. Setting a reduced state and reading it back gives
/// it again (to round-off), for every component of the full machine.
/// Catches a chart that loses or mixes a component (axis sign of the root
/// velocities, the yaw removal, pitch sign, a joint left out), which would
/// make the step map a different map from the machine's.
#[test]
fn reduced_state_round_trips() {
    let (mut m, n) = settled(&Config::default());
    let z: Vec<f64> =
        n.z.iter()
            .enumerate()
            .map(|(i, &x)| x + 1e-3 * ((i as f64 * 0.7).sin() + 0.3))
            .collect();
    state::set(&mut m, &n.sets, &n.layout, &z);
    let back = state::get(&m, &n.layout);
    for ((a, b), c) in z.iter().zip(&back).zip(&n.layout.components) {
        assert!((a - b).abs() < 1e-12 * (1.0 + a.abs()), "{c:?}: {a} -> {b}");
    }
}

/// Reference: the N-step map of an autonomous map about a fixed point is
/// the one-step map to the power N, so its λ = ln μ / T cannot depend on
/// T; the central difference is exact to O(h²) for a smooth map. Catches a
/// nominal that is not an equilibrium (torque not holding the speed, a
/// transient left), a chart that does not compose (a state outside z, such
/// as the flywheel coupling or the relaxed slips, not carried), aliasing,
/// and a perturbation too large (nonlinearity) or too small (round-off).
#[test]
fn modes_do_not_depend_on_horizon_or_perturbation() {
    // The full machine's in-plane modes too, named by their energy (the
    // first of each name: at 1 ms the pitch pair is two real roots).
    let cases = [
        (
            Config::equivalent(),
            &[Mode::Weave, Mode::Wobble, Mode::Capsize][..],
        ),
        (
            Config::default(),
            &[
                Mode::Weave,
                Mode::Capsize,
                Mode::Bounce,
                Mode::Pitch,
                Mode::WheelHop,
                Mode::Relaxation,
            ][..],
        ),
    ];
    for (config, modes) in cases {
        let (mut m, n) = settled(&config);
        let base = about(&mut m, &n, &Settings::default()).unwrap();
        let long = about(
            &mut m,
            &n,
            &Settings {
                horizon_s: 2.0 * Settings::default().horizon_s,
                ..Settings::default()
            },
        )
        .unwrap();
        let coarse = about(
            &mut m,
            &n,
            &Settings {
                perturbation: 10.0 * Settings::default().perturbation,
                ..Settings::default()
            },
        )
        .unwrap();
        assert!(base.max_phase_rad < std::f64::consts::PI * 0.9);
        for &mode in modes {
            let (re, im) = eig(&base.linearization, mode);
            for other in [&long, &coarse] {
                let (r2, i2) = eig(&other.linearization, mode);
                let scale = re.hypot(im);
                assert!(
                    (re - r2).abs() < 1e-3 * scale + 1e-3 && (im - i2).abs() < 1e-3 * scale,
                    "{mode:?} ({:?}): {re} {im} vs {r2} {i2}",
                    config.equivalent
                );
            }
        }
    }
}

/// Reference: with the drive torque held, a forward-speed perturbation
/// decays by the drag alone, dV/dt = −ρ CdA V δV / M_eff, with M_eff the
/// mass plus the spin inertias over R² (the engine flywheel geared by its
/// ratio; the machine has no front rotor of its own, the file puts it in
/// the front wheel's spin inertia):
/// λ = −ρ CdA V / M_eff, from the vehicle data. The equivalence
/// configuration applies the drag at the ground (no pitch moment).
/// Catches a wrong forward-velocity chart (speed of the wrong point or
/// frame), a lost flywheel coupling (M_eff off by ratio² I), a torque that
/// is not held constant, and a wrong ln μ / T map.
#[test]
fn longitudinal_mode_is_the_drag_decay() {
    let v = common::vehicle();
    let (mut m, n) = settled(&Config::equivalent());
    let a = about(&mut m, &n, &Settings::default()).unwrap();
    let w = &v.wheels;
    let fly = &v.flywheels;
    let (rr, rf) = (v.geometry.rear_radius, v.geometry.front_radius);
    let m_eff = v.total_mass()
        + (w.rear.spin_inertia + fly.rear.ratio.powi(2) * fly.rear.inertia) / (rr * rr)
        + w.front.spin_inertia / (rf * rf);
    let expect = -v.aero.air_density * v.aero.drag_area * SPEED_MPS / m_eff;
    let (re, im) = eig(&a.linearization, Mode::Longitudinal);
    assert_eq!(im, 0.0);
    assert!(
        (re / expect - 1.0).abs() < 0.02,
        "longitudinal {re} 1/s, drag decay {expect} 1/s"
    );
}
