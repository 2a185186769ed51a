//! The slip damper stepped implicitly (`Config::implicit_slip`, issue 23,
//! item 3): the Whipple benchmark bicycle (Meijaard et al. 2007, Table 2) on
//! tires far stiffer than the explicit step takes at 1 ms, linearized in
//! about a second; the same eigenvalues as the sub-stepped explicit step
//! where that one is affordable.

mod common;

use multibody::modes::{self, Mode};
use multibody::{BuildError, Config, Machine};

/// Speed of the eigenvalue checks [m/s].
const AT: f64 = 5.0;
/// Meijaard 2007, Table 2, at 5 m/s: castor, weave (re, im), capsize [1/s].
const CASTOR_AT_5: f64 = -14.078_389_692_798_2;
const WEAVE_AT_5: (f64, f64) = (-0.775_341_882_195_845, 4.464_867_713_788_23);
const CAPSIZE_AT_5: f64 = -0.322_866_429_004_087;

/// The stiffest tire of the checks [N]: the symbolic benchmark's limit, 230
/// times the most the explicit 1 ms step takes here (4.3e5 N).
const K: f64 = 1e8;
/// The steps of the checks [s]: the model's 1 ms and a quarter of it.
const STEPS_S: [f64; 2] = [1e-3, 2.5e-4];
/// Step-map perturbation [-]: at K = 1e8 the law is linear only below a
/// slip of about 1/B = 1e-5 (B at its range's top, 1e5), so the default
/// 1e-4 of each component's size would leave the linear range.
const PERTURBATION: f64 = 1e-6;
/// Meijaard's figures the checks hold [-]: each within this of Table 2
/// after removing the first-order step error (Richardson in dt, ratio 4).
const EXTRAPOLATED_TOL: f64 = 1e-3;
/// The same at the quarter step alone, the 0.5 % [-].
const QUARTER_STEP_TOL: f64 = 5e-3;

fn implicit(dt_s: f64) -> Config {
    Config {
        implicit_slip: true,
        dt_s,
        ..Config::equivalent()
    }
}

/// The eigenvalues about straight running at `speed` [m/s].
fn eigen(v: &vehicle::Vehicle, config: &Config, speed: f64) -> Vec<modes::Eigen> {
    let settings = modes::Settings {
        perturbation: PERTURBATION,
        ..modes::Settings::default()
    };
    modes::analyse(v, config, speed, &settings)
        .expect("straight running")
        .linearization
        .eigen
}

/// Castor, weave re, weave im, capsize at [`AT`] [1/s].
fn figures(v: &vehicle::Vehicle, config: &Config) -> [f64; 4] {
    let l = eigen(v, config, AT);
    let find = |m: Mode| l.iter().find(|e| e.mode == m).copied();
    let castor = l
        .iter()
        .filter(|e| e.im == 0.0)
        .min_by(|x, y| {
            (x.re - CASTOR_AT_5)
                .abs()
                .total_cmp(&(y.re - CASTOR_AT_5).abs())
        })
        .expect("a real eigenvalue")
        .re;
    let weave = find(Mode::Weave).unwrap_or_else(|| panic!("no weave in {l:?}"));
    let capsize = find(Mode::Capsize).unwrap_or_else(|| panic!("no capsize in {l:?}"));
    [castor, weave.re, weave.im, capsize.re]
}

/// Reference: Meijaard et al. (2007), Table 2, at 5 m/s (module doc), and
/// the order of the step: rapier's step is first order, so the error at
/// dt/4 is a quarter of that at dt, and Richardson's rule (4 f(dt/4) −
/// f(dt)) / 3 removes it. Bug caught (issue 23, item 3): the benchmark at
/// K = 1e8 refused or chattering at 1 ms (the explicit step takes 4.3e5 N
/// there), an implicit step that drifts (a lagging force, a wrong mobility:
/// unstable at this K), or a residual that is not the step's.
#[test]
fn the_benchmark_bicycle_at_k_1e8_converges_to_meijaard_as_the_step() {
    let v = common::benchmark(K);
    let [coarse, fine] = STEPS_S.map(|dt| figures(&v, &implicit(dt)));
    let reference = [CASTOR_AT_5, WEAVE_AT_5.0, WEAVE_AT_5.1, CAPSIZE_AT_5];
    let names = ["castor", "weave re", "weave im", "capsize"];
    let ratio = STEPS_S[0] / STEPS_S[1];
    for i in 0..4 {
        let rel = |x: f64| (x - reference[i]).abs() / reference[i].abs();
        let extrapolated = (ratio * fine[i] - coarse[i]) / (ratio - 1.0);
        eprintln!(
            "{}: dt {} s {:.6} ({:.2e}), dt {} s {:.6} ({:.2e}), extrapolated {:.6} ({:.2e}), Meijaard {:.6}",
            names[i],
            STEPS_S[0],
            coarse[i],
            rel(coarse[i]),
            STEPS_S[1],
            fine[i],
            rel(fine[i]),
            extrapolated,
            rel(extrapolated),
            reference[i]
        );
        assert!(rel(fine[i]) < QUARTER_STEP_TOL, "{}: {}", names[i], fine[i]);
        assert!(
            rel(extrapolated) < EXTRAPOLATED_TOL,
            "{}: extrapolated {extrapolated}",
            names[i]
        );
    }
    // The weave's real part, the figure the step moves most, moves by the
    // order: the error at dt/4 is a quarter of that at dt, within 25 %.
    let shrink = (coarse[1] - WEAVE_AT_5.0) / (fine[1] - WEAVE_AT_5.0);
    assert!(
        (shrink / ratio - 1.0).abs() < 0.25,
        "weave re error shrank {shrink}x for a {ratio}x smaller step"
    );
}

/// Weave speed and capsize speed (Meijaard 2007, Table 2) [m/s].
const WEAVE_SPEED: f64 = 4.292382;
const CAPSIZE_SPEED: f64 = 6.024262;
/// Brackets of the critical-speed searches [m/s].
const WEAVE_BRACKET: (f64, f64) = (4.25, 4.33);
const CAPSIZE_BRACKET: (f64, f64) = (6.0, 6.05);
/// A search ends when its bracket is this narrow [m/s]: far below the
/// tolerance, so the search adds nothing to the figure's error.
const SPEED_TOL_MPS: f64 = 1e-5;
/// Budget of a search (regula falsi, Illinois) [-].
const SEARCH_BUDGET: usize = 30;

/// The speed in `bracket` where `mode`'s real part crosses zero, by regula
/// falsi (Illinois) on the budget [m/s].
fn critical_speed(v: &vehicle::Vehicle, config: &Config, mode: Mode, bracket: (f64, f64)) -> f64 {
    let re = |s: f64| {
        eigen(v, config, s)
            .iter()
            .find(|e| e.mode == mode)
            .unwrap_or_else(|| panic!("no {mode:?} at {s} m/s"))
            .re
    };
    let ((mut a, mut fa), (mut b, mut fb)) =
        ((bracket.0, re(bracket.0)), (bracket.1, re(bracket.1)));
    assert!(
        fa * fb < 0.0,
        "{mode:?}: no crossing in {bracket:?} ({fa}, {fb})"
    );
    let mut side = 0;
    for _ in 0..SEARCH_BUDGET {
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = re(c);
        if fc * fb < 0.0 {
            (a, fa) = (b, fb);
            side = 0;
        } else {
            fa /= if side == 1 { 2.0 } else { 1.0 };
            side = 1;
        }
        (b, fb) = (c, fc);
        if (a - b).abs() < SPEED_TOL_MPS || fc == 0.0 {
            return c;
        }
    }
    panic!("{mode:?} speed search over its budget of {SEARCH_BUDGET}");
}

/// Reference: Meijaard et al. (2007), Table 2: the weave and capsize speeds,
/// and the step's first order as in the eigenvalue check (measured: the
/// weave speed 1.7e-3 off at 1 ms, 4.1e-4 at 0.25 ms, 1.9e-5 extrapolated;
/// the capsize speed 2.4e-5 off at both steps: a zero eigenvalue is a
/// neighbouring equilibrium, which the step keeps exactly). Bug caught: the
/// implicit machine right at 5 m/s only (a speed-dependent error: the slip
/// damper c = K/|Vx| changes with speed), critical speeds whose remaining
/// error is not the step's, and a capsize left nameless where its
/// eigenvalue crosses zero (`naming::RATE_FLOOR_PER_S`).
#[test]
fn the_benchmark_bicycle_at_k_1e8_has_meijaards_critical_speeds() {
    let v = common::benchmark(K);
    let ratio = STEPS_S[0] / STEPS_S[1];
    for (name, mode, bracket, reference) in [
        ("weave", Mode::Weave, WEAVE_BRACKET, WEAVE_SPEED),
        ("capsize", Mode::Capsize, CAPSIZE_BRACKET, CAPSIZE_SPEED),
    ] {
        let [coarse, fine] = STEPS_S.map(|dt| critical_speed(&v, &implicit(dt), mode, bracket));
        let extrapolated = (ratio * fine - coarse) / (ratio - 1.0);
        let rel = |x: f64| (x - reference).abs() / reference;
        eprintln!(
            "{name} speed: dt {} s {coarse:.6} ({:.2e}), dt {} s {fine:.6} ({:.2e}), extrapolated {extrapolated:.6} ({:.2e}), Meijaard {reference}",
            STEPS_S[0],
            rel(coarse),
            STEPS_S[1],
            rel(fine),
            rel(extrapolated)
        );
        assert!(rel(fine) < QUARTER_STEP_TOL, "{name}: {fine}");
        assert!(
            rel(extrapolated) < EXTRAPOLATED_TOL,
            "{name}: extrapolated {extrapolated}"
        );
    }
}

/// Reference: the same machine stepped explicitly, sub-stepped to
/// stability (`Config::equivalent`), where that is affordable (K = 4e4,
/// 6 substeps of the 1 ms step), at one step length (dt/8 for the explicit
/// one's 1 ms / 6, both near 0.15 ms). Bug caught: the implicit step
/// solving another model (a wrong sign of the law's slope, forces of the
/// start instead of the end), which the benchmark alone could hide at one K.
#[test]
fn the_implicit_step_agrees_with_the_substepped_explicit_one() {
    let v = common::benchmark(4e4);
    let explicit = figures(
        &v,
        &Config {
            dt_s: 1.25e-4,
            ..Config::equivalent()
        },
    );
    let implicit = figures(&v, &implicit(1.25e-4));
    for (e, i) in explicit.iter().zip(&implicit) {
        assert!(
            (e - i).abs() < 2e-3 * e.abs(),
            "explicit {explicit:?} implicit {implicit:?}"
        );
    }
}

/// Reference: the configuration's own rule. Bug caught: relaxed slips
/// (already integrated exactly) silently stepped as steady ones.
#[test]
fn implicit_slip_with_relaxation_is_refused_by_name() {
    let config = Config {
        implicit_slip: true,
        relaxation: true,
        ..Config::default()
    };
    let v = common::benchmark(1e4);
    match Machine::new(&v, &config) {
        Err(BuildError::Config { field, .. }) => assert_eq!(field, "implicit_slip"),
        Err(e) => panic!("another error: {e}"),
        Ok(_) => panic!("accepted"),
    }
}
