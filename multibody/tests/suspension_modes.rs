//! Bounce, pitch and wheel-hop modes of the machine on its springs against
//! the independent planar model of `common::planar` (issue 8, item 3).
//!
//! The machine's modes are the in-plane block of its step-map Jacobian
//! (`multibody::modes::analyse`, lateral components dropped: straight
//! running is mirror-symmetric, so the blocks decouple), at a step short
//! enough that rapier's first-order integrator error stays well below the
//! tolerance.

mod common;

use common::planar::Linear;
use multibody::Config;
use multibody::modes::{self, Settings, jacobian};
use rapier3d_f64::na::{Complex, DMatrix};

/// Speed of straight running [m/s].
const SPEED: f64 = 15.0;
/// Machine step: |λ| dt ≈ 0.02 for the fastest in-plane mode compared [s].
const STEP: f64 = 1e-4;
/// Relative distance |λ_machine − λ_model| / |λ_model| allowed [-].
const TOL: f64 = 0.02;
/// Modes slower than this are not compared (the longitudinal one) [1/s].
const SLOWEST: f64 = 1.0;

/// The machine's in-plane eigenvalues (im ≥ 0) from its step map.
fn machine_eigenvalues(config: &Config) -> Vec<Complex<f64>> {
    let v = common::vehicle();
    let settings = Settings::default();
    let a = modes::analyse(&v, config, SPEED, &settings).expect("linearization");
    let keep: Vec<usize> = (0..a.layout.components.len())
        .filter(|&i| !a.layout.components[i].is_lateral())
        .collect();
    let phi = DMatrix::from_fn(keep.len(), keep.len(), |i, j| a.step_map[keep[i]][keep[j]]);
    phi.complex_eigenvalues()
        .iter()
        .filter(|mu| mu.im >= 0.0)
        .map(|&mu| jacobian::continuous(mu, a.horizon_s))
        .collect()
}

fn config() -> Config {
    Config {
        aero: false,
        dt_s: STEP,
        ..Config::default()
    }
}

/// Each model eigenvalue's relative distance to the nearest machine one.
fn distances(
    model: &[Complex<f64>],
    machine: &[Complex<f64>],
) -> Vec<(Complex<f64>, Complex<f64>, f64)> {
    model
        .iter()
        .map(|&s| {
            let near = *machine
                .iter()
                .min_by(|a, b| (**a - s).norm().total_cmp(&(**b - s).norm()))
                .expect("machine eigenvalues");
            (s, near, (near - s).norm() / s.norm())
        })
        .collect()
}

fn show(s: Complex<f64>) -> String {
    format!(
        "{:9.3} {:+9.3}i ({:6.3} Hz, ζ {:.3})",
        s.re,
        s.im,
        s.norm() / std::f64::consts::TAU,
        -s.re / s.norm()
    )
}

/// Reference: the independent planar model of the module doc (its own
/// kinematics, equilibrium, Hessian of its potential, slip stiffness from
/// the law), every in-plane eigenvalue faster than `SLOWEST` — bounce,
/// pitch, both wheel hops, the wheel-spin and longitudinal-lag modes —
/// against the nearest eigenvalue of the machine's in-plane step map, within
/// 2 % of |λ| (frequency and damping at once).
/// Catches (planted and seen to fail): suspension damping doubled (bounce
/// turns real, distance 0.87; front hop ζ 0.60 → 0.25), the longitudinal and
/// lateral relaxation lengths swapped (tire-lag modes 25–31 % off, front hop
/// 7 %). Also, by the frequencies' square-root law: a spring or radial tire
/// rate off by more than ≈ 4 %, a wrong lever or wheel inertia.
#[test]
fn suspension_modes_match_the_planar_model() {
    let v = common::vehicle();
    let m = common::machine(&config());
    let model = Linear::of(&m, &v, SPEED).eigenvalues(SLOWEST);
    let machine = machine_eigenvalues(&config());
    for (s, near, d) in distances(&model, &machine) {
        println!(
            "model {}  machine {}  distance {d:.2e}",
            show(s),
            show(near)
        );
    }
    let oscillatory = model.iter().filter(|s| s.im > SLOWEST).count();
    assert!(oscillatory >= 4, "bounce, pitch and two hops: {model:?}");
    for (s, near, d) in distances(&model, &machine) {
        assert!(
            d < TOL,
            "mode {s} of the model vs {near} of the machine: {d:.3e}"
        );
    }
}
