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

/// Largest relative distance between the held planar model's hops and the
/// analytic quarter cars [-] (the central differences' error, ≈ 1e-9).
const TOL_QUARTER: f64 = 1e-6;

/// Reference: the textbook quarter car m ü + c u̇ + k u = 0 of each wheel
/// (front: sliders and wheel up the steering axis, the tire's rate times
/// cos²ε; rear: the axle on its arc with the swingarm's inertia and the
/// geared flywheel referred to the wheel), λ = −c/2m ± i √(k/m − (c/2m)²); against the planar model with
/// its sprung body held and the tires' longitudinal force off. This checks
/// the reference of the test above: its kinematics (the cos²ε, the arc, the
/// swingarm's share) and its Hessian. The full model's (and the machine's) hops
/// sit 12 % (front) and 18 % (rear) from the quarter cars, printed: the sprung body and the spin lag move them,
/// which the full planar model captures.
/// Catches: in the planar model, the fork axis or the swingarm arc wrong,
/// the tire rate not projected, a mass or inertia dropped, the flywheel
/// geared to the absolute instead of the relative spin.
#[test]
fn the_planar_model_held_reduces_to_the_quarter_cars() {
    let v = common::vehicle();
    let m = common::machine(&config());
    let held = common::planar::held_hops(&m, &v);
    let full = Linear::of(&m, &v, SPEED).eigenvalues(SLOWEST);
    for (name, [mass, k, c]) in ["front", "rear"]
        .into_iter()
        .zip(common::planar::quarter_cars(&m, &v))
    {
        let re = -c / (2.0 * mass);
        let quarter = Complex::new(re, (k / mass - re * re).sqrt());
        let (near, d) = held
            .iter()
            .map(|s| (*s, (*s - quarter).norm() / quarter.norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("two hops");
        let coupled = full
            .iter()
            .map(|s| (*s - quarter).norm() / quarter.norm())
            .fold(f64::INFINITY, f64::min);
        println!(
            "{name} quarter car {}; held model {}; distance {d:.2e}; full model's nearest {coupled:.2e}",
            show(quarter),
            show(near)
        );
        assert!(
            d < TOL_QUARTER,
            "{name}: held model {near} vs quarter car {quarter}"
        );
    }
}
