//! The multibody machine's own modes against the symbolic model's: in the
//! equivalence configuration the rapier machine, linearized numerically
//! from its step map, has the paper model's weave, wobble and capsize.

use compare::suite::workbench_symbolic_options;
use multibody::modes::{Mode as MbMode, Settings, analyse};
use symbolic::Model;
use symbolic::linearize::{self, Mode as SymMode};

/// Speeds of the check [m/s].
const SPEEDS_MPS: [f64; 5] = [5.0, 10.0, 15.0, 20.0, 30.0];
/// Relative tolerance on each part of an eigenvalue [-].
const REL_TOL: f64 = 0.02;
/// Absolute tolerance where a part is near zero [1/s or rad/s].
const ABS_TOL: f64 = 0.05;
/// Integration step of the linearized machine [s]: rapier's integrator is
/// first order, its O(dt) error on the wobble exceeds 2 % at 1 ms.
const DT_S: f64 = 2.5e-4;

fn vehicle() -> vehicle::Vehicle {
    vehicle::Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/fixtures/vehicles/paper_awd.toml"
    ))
    .expect("default vehicle")
}

/// Reference: the symbolic model's linearization (`symbolic::linearize::
/// straight`, exact Jacobian by dual numbers) with the options the suite
/// uses, which shares the physics of the equivalence configuration.
/// Catches any difference between the two engines' straight-running
/// dynamics (geometry, inertia, tire-law slopes, gyroscopic coupling,
/// steering damper, drag), a wrong reduced-state chart or step-map
/// Jacobian, a nominal not in equilibrium, and mode names that differ.
#[test]
fn equivalent_machine_has_the_symbolic_weave_wobble_and_capsize() {
    let v = vehicle();
    let model = Model::new(&v, workbench_symbolic_options());
    let config = multibody::Config {
        dt_s: DT_S,
        ..multibody::Config::equivalent()
    };
    let mut failures = Vec::new();
    for speed in SPEEDS_MPS {
        let sym = linearize::straight(&model, speed).expect("symbolic trim");
        let mb = analyse(&v, &config, speed, &Settings::default()).expect("multibody");
        assert!(mb.max_phase_rad < std::f64::consts::PI * 0.9);
        for (sm, mm) in [
            (SymMode::Weave, MbMode::Weave),
            (SymMode::Wobble, MbMode::Wobble),
            (SymMode::Capsize, MbMode::Capsize),
        ] {
            let s = sym.eigen.iter().find(|e| e.mode == sm);
            let m = mb.linearization.mode(mm);
            let (Some(s), Some(m)) = (s, m) else {
                // Both without the mode (no steer-led oscillation above the
                // wobble threshold at low speed) agree; one without does not.
                if s.is_some() || m.is_some() {
                    failures.push(format!(
                        "{speed} m/s {sm:?}: symbolic {s:?}, multibody {m:?}"
                    ));
                } else {
                    println!("{speed} m/s {sm:?}: neither model has it");
                }
                continue;
            };
            // Each part within REL_TOL of the symbolic part (ABS_TOL where
            // the part is near zero). The wobble's imaginary part was 3.9 %
            // off (10 m/s) while the machine's steering head carried
            // 0.06 kg m² more inertia than the file (raised by the split to
            // a physical tensor); with the file's front frame holding its
            // parts (`paper_awd.toml`) the largest part error is 1.85 %.
            let distance = (s.re - m.re).hypot(s.im - m.im);
            let modulus = s.re.hypot(s.im);
            let part = |a: f64, b: f64| 100.0 * (a - b).abs() / a.abs().max(ABS_TOL);
            let line = format!(
                "{speed} m/s {sm:?}: symbolic {:.4} ± {:.4}i, multibody {:.4} ± {:.4}i \
                 (|Δλ|/|λ| {:.2} %, re {:.2} %, im {:.2} %)",
                s.re,
                s.im,
                m.re,
                m.im,
                100.0 * distance / modulus.max(ABS_TOL),
                part(s.re, m.re),
                part(s.im, m.im),
            );
            println!("{line}");
            let off = |a: f64, b: f64| (a - b).abs() > (REL_TOL * a.abs()).max(ABS_TOL);
            if off(s.re, m.re) || off(s.im, m.im) {
                failures.push(line);
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
