//! Accuracy (not timing) of the continuous zero-order-hold stepping, and the
//! integrator's budget ending stiff runs by name. Timing lives in
//! `benches/rhs.rs`.

mod common;

use common::vehicle;
use symbolic::coords::{DELTA, PHI};
use symbolic::integrate::{DEFAULT_MIN_STEP_S, Integrator};
use symbolic::sim::{Failure, SimConfig, Simulator, StepLimit, Stepping, observe};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Inputs, Model, Options, State};
use symbolic::{exponential, multistep};

/// Control period of the closed loop below [s] (1 kHz: the worst case).
const CONTROL_PERIOD_S: f64 = 1e-3;
/// Closed-loop run length [s].
const RUN_S: f64 = 3.0;
/// Length of the steady turn of the fixed-step comparison [s] (the bench's).
const LONG_RUN_S: f64 = 30.0;
/// Largest error of the opt-in Adams–Bashforth stepping against the tight
/// reference over the 30 s turn, in integrator tolerances [-] (measured
/// 6.6e4; the default's is below 1).
const ADAMS_ERROR_BOUND: f64 = 1e5;
/// Largest error of the opt-in exponential Adams stepping against the same
/// reference [-] (measured 554 with `exponential::JACOBIAN_PERIOD_S` = 0.5 s).
const EXPONENTIAL_ERROR_BOUND: f64 = 1e3;
/// How many times more accurate the exponential stepping must be than the
/// plain Adams–Bashforth one (measured 119; the exact linear part is all
/// that differs) [-].
const EXPONENTIAL_GAIN: f64 = 50.0;
/// Length of the steering-pulse transient [s].
const TRANSIENT_S: f64 = 3.0;
/// Steering-torque pulse of the transient [N m] and its length [s].
const PULSE_NM: f64 = 50.0;
const PULSE_S: f64 = 0.3;
/// Roll-rate feedback of the transient's rider [N m per rad/s].
const ROLL_RATE_GAIN: f64 = 5.0;
/// Largest error of the exponential stepping over the transient, in
/// integrator tolerances (measured 2.2e4) [-].
const TRANSIENT_ERROR_BOUND: f64 = 5e4;
/// How many times more accurate than AB3 it must be there (measured 14) [-].
const TRANSIENT_GAIN: f64 = 5.0;
/// The pulse must lean the machine at least this far [rad].
const MIN_PEAK_ROLL_RAD: f64 = 0.4;
/// Yaw-rate loop gain of the test's feedback [N m per rad/s] (the paper's P2).
const YAW_RATE_GAIN: f64 = 50.0;
/// Speed loop gain of the test's feedback [N m per m/s] (the paper's P1).
const SPEED_GAIN: f64 = 2.0;
/// Initial roll of the stiff-tire runs [rad].
const START_ROLL_RAD: f64 = 0.05;
/// Initial steer rate of the stiff-tire runs [rad/s].
const START_STEER_RATE_RADPS: f64 = 0.5;
/// The yaw-rate target steps up by this much at t = 0 [rad/s], so the loop works.
const YAW_RATE_STEP: f64 = 0.02;

/// The state of a run at every tick, with the work it took.
struct Trace {
    states: Vec<State>,
    steps: u64,
    evaluations: u64,
}

fn flat(s: &State) -> [f64; 14] {
    std::array::from_fn(|i| if i < 7 { s.q[i] } else { s.qd[i - 7] })
}

/// The trimmed 15 m/s, 0.075 rad/s turn driven by a proportional rider whose
/// inputs change at every 1 kHz tick (as the PI rider's do). When
/// `check_observation`, every observation the simulator hands out is compared
/// bit for bit with a fresh evaluation at that state under those inputs.
fn closed_loop(m: &Model, config: SimConfig, check_observation: bool) -> Trace {
    closed_loop_for(m, config, check_observation, RUN_S)
}

fn closed_loop_for(m: &Model, config: SimConfig, check_observation: bool, run_s: f64) -> Trace {
    closed_loop_at(m, config, check_observation, run_s, CONTROL_PERIOD_S)
}

fn closed_loop_at(
    m: &Model,
    config: SimConfig,
    check_observation: bool,
    run_s: f64,
    period_s: f64,
) -> Trace {
    let target = TrimTarget {
        speed: 15.0,
        yaw_rate: 0.075,
        front_split: 0.0,
    };
    let trim = solve(m, &target).expect("the paper's turn trims");
    let mut sim = Simulator::new(m, trim.state, config);
    let ticks = (run_s / period_s).round() as usize;
    let mut states = vec![*sim.state()];
    for k in 0..ticks {
        let obs = sim.observe();
        if check_observation && k > 0 {
            let fresh = observe(m, sim.time(), sim.state(), sim.inputs());
            assert_eq!(obs, fresh, "stale observation at tick {k}");
        }
        let yaw_error = target.yaw_rate + YAW_RATE_STEP - obs.yaw_rate;
        let u = Inputs {
            tau_rear: trim.inputs.tau_rear + SPEED_GAIN * (target.speed - obs.speed),
            tau_front: trim.inputs.tau_front,
            // Counter-steering: more yaw rate wants less steering torque.
            tau_steer: trim.inputs.tau_steer - YAW_RATE_GAIN * yaw_error,
        };
        sim.advance(&u, period_s).expect("the loop holds the turn");
        states.push(*sim.state());
    }
    let (steps, evaluations) = sim.work();
    Trace {
        states,
        steps,
        evaluations,
    }
}

/// Largest difference between two traces in units of the integrator's
/// tolerance, atol + rtol |x| per component [-].
fn worst(a: &Trace, b: &Trace, rtol: f64, atol: f64) -> f64 {
    a.states
        .iter()
        .zip(&b.states)
        .flat_map(|(x, y)| {
            let (x, y) = (flat(x), flat(y));
            (0..14).map(move |i| (x[i] - y[i]).abs() / (atol + rtol * x[i].abs().max(y[i].abs())))
        })
        .fold(0.0, f64::max)
}

/// Reference: the former path (fresh derivative and observation at every
/// control update, `Stepping::RestartEachInterval`) and a run of it at a
/// 10⁴ times tighter tolerance. The continuous path must agree with the
/// former one to the integrator tolerance, be no less accurate against the
/// tight run, hand out the very observation a fresh evaluation gives, and
/// save one evaluation per control update.
/// Catches: a wrong or missing input correction of the carried derivative
/// (a sign error moves the state by ~Δu dt² per tick, and the error control,
/// which never re-evaluates k1, pays for it in rejected steps); an
/// observation taken from an intermediate stage or under the old inputs; a
/// carried derivative that is silently recomputed (no saving).
#[test]
fn continuous_hold_matches_the_former_path_and_a_tight_reference() {
    let m = Model::new(&vehicle(), Options::default());
    let (rtol, atol) = match Integrator::default() {
        Integrator::DormandPrince { rtol, atol, .. } => (rtol, atol),
        Integrator::Rk4 { .. } => unreachable!("the default is adaptive"),
    };
    let continuous = closed_loop(&m, SimConfig::default(), true);
    let former_config = SimConfig {
        stepping: Stepping::RestartEachInterval,
        ..SimConfig::default()
    };
    let former = closed_loop(&m, former_config, false);
    let tight = closed_loop(
        &m,
        SimConfig {
            integrator: Integrator::DormandPrince {
                rtol: rtol * 1e-4,
                atol: atol * 1e-4,
                max_step_s: 0.01,
            },
            ..former_config
        },
        false,
    );
    let between = worst(&continuous, &former, rtol, atol);
    assert!(between <= 1.0, "continuous vs former: {between} tolerances");
    let err_new = worst(&continuous, &tight, rtol, atol);
    let err_old = worst(&former, &tight, rtol, atol);
    assert!(
        err_new <= 1.1 * err_old.max(1.0),
        "continuous error {err_new} vs former {err_old} tolerances"
    );
    eprintln!(
        "continuous vs former {between:.3e}, vs tight: continuous {err_new:.3e}, former \
         {err_old:.3e} tolerances; steps {} vs {}, evaluations {} vs {}",
        continuous.steps, former.steps, continuous.evaluations, former.evaluations
    );
    let ticks = continuous.states.len() as u64 - 1;
    let slack = former.steps / 100;
    assert!(
        continuous.steps <= former.steps + slack,
        "{} vs {} steps",
        continuous.steps,
        former.steps
    );
    assert!(
        continuous.evaluations + (ticks - 1) <= former.evaluations + 6 * slack,
        "{} vs {} evaluations over {ticks} ticks",
        continuous.evaluations,
        former.evaluations
    );
}

/// Reference: issue 9 (a tire `bx`, `by`, `b_phi`, `c_phi` or `ct` of 1e30
/// made `simulate` crawl at 0.01× real time). With one such coefficient the
/// slip stiffness is beyond any explicit step, so the run must end in a
/// `step_failure` naming the step-size limit, within a small number of step
/// attempts. Catches a budget that is not checked on accepted steps (the
/// controller settles at a stability-limited crawl, rarely rejecting).
#[test]
fn absurdly_stiff_tires_end_in_step_failure_not_a_crawl() {
    type Field = fn(&mut vehicle::TireParams) -> &mut f64;
    let fields: [(&str, Field); 5] = [
        ("bx", |t| &mut t.bx),
        ("by", |t| &mut t.by),
        ("b_phi", |t| &mut t.b_phi),
        ("c_phi", |t| &mut t.c_phi),
        ("ct", |t| &mut t.ct),
    ];
    for (name, field) in fields {
        let mut v = vehicle();
        *field(&mut v.tires.rear) = 1e30;
        *field(&mut v.tires.front) = 1e30;
        let m = Model::new(&v, Options::default());
        // Leaning and steering, so that every slip (and stiffness) is excited.
        let mut start = m.straight_running(15.0);
        start.q[PHI] = START_ROLL_RAD;
        start.qd[DELTA] = START_STEER_RATE_RADPS;
        let mut sim = Simulator::new(&m, start, SimConfig::default());
        let mut outcome = Ok(());
        for _ in 0..3000 {
            outcome = sim.advance(&Inputs::default(), 0.01);
            if outcome.is_err() {
                break;
            }
        }
        let (steps, _) = sim.work();
        eprintln!("{name} = 1e30: {outcome:?} after {steps} step attempts");
        match outcome {
            Err(Failure::StepFailure {
                reason: StepLimit::StepTooSmall { step_s, min_step_s },
                ..
            }) => {
                assert!(step_s < min_step_s && min_step_s == DEFAULT_MIN_STEP_S);
                assert!(
                    (1..100_000).contains(&steps),
                    "{name}: {steps} step attempts first"
                );
            }
            other => panic!("{name} = 1e30: expected a step failure, got {other:?}"),
        }
    }
}

/// Reference: the default path at a 10⁴ times tighter tolerance over the
/// bench's 30 s turn at 1 kHz. The default stepping stays within the
/// integrator tolerance of it (measured 0.07 tolerances). The opt-in
/// Adams–Bashforth stepping (one right-hand side per tick) does *not*: it
/// is held to [`ADAMS_ERROR_BOUND`] (measured 6.6e4 tolerances, about 1e-4
/// in the rates after 30 s; the tick's input change puts a kink in the
/// trajectory the extrapolation cannot follow), which is why it is not the
/// default. It must hand out the observation a fresh evaluation gives and
/// spend about one evaluation per tick.
/// The opt-in exponential Adams stepping (one right-hand side per tick, the
/// linear part exact) is held to [`EXPONENTIAL_ERROR_BOUND`] and must beat
/// Adams–Bashforth by [`EXPONENTIAL_GAIN`].
/// Catches: the default's error control loosened; a history not corrected
/// for the new inputs or wrong weights (errors of order one in the rates);
/// a wrong or dropped linear part of the exponential step (it falls back to
/// the Adams–Bashforth error) or an error estimate that refuses its steps
/// (the evaluation count).
#[test]
fn thirty_second_turn_against_a_tight_reference_default_and_adams_bashforth() {
    let m = Model::new(&vehicle(), Options::default());
    let (rtol, atol) = match Integrator::default() {
        Integrator::DormandPrince { rtol, atol, .. } => (rtol, atol),
        Integrator::Rk4 { .. } => unreachable!("the default is adaptive"),
    };
    let adams_config = SimConfig {
        stepping: Stepping::AdamsBashforth,
        ..SimConfig::default()
    };
    let adams = closed_loop_for(&m, adams_config, true, LONG_RUN_S);
    let exponential_config = SimConfig {
        stepping: Stepping::ExponentialAdams,
        ..SimConfig::default()
    };
    let exponential = closed_loop_for(&m, exponential_config, true, LONG_RUN_S);
    let default = closed_loop_for(&m, SimConfig::default(), false, LONG_RUN_S);
    let tight_config = SimConfig {
        integrator: Integrator::DormandPrince {
            rtol: rtol * 1e-4,
            atol: atol * 1e-4,
            max_step_s: 0.01,
        },
        ..SimConfig::default()
    };
    let tight = closed_loop_for(&m, tight_config, false, LONG_RUN_S);
    let err_adams = worst(&adams, &tight, rtol, atol);
    let err_default = worst(&default, &tight, rtol, atol);
    let err_exponential = worst(&exponential, &tight, rtol, atol);
    let ticks = adams.states.len() as u64 - 1;
    eprintln!(
        "vs tight over {LONG_RUN_S} s: adams {err_adams:.3e}, exponential {err_exponential:.3e}, \
         default {err_default:.3e} tolerances; evaluations adams {} exponential {} default {} \
         over {ticks} ticks",
        adams.evaluations, exponential.evaluations, default.evaluations
    );
    assert!(
        err_exponential <= EXPONENTIAL_ERROR_BOUND,
        "exponential error {err_exponential} tolerances"
    );
    assert!(
        err_exponential * EXPONENTIAL_GAIN <= err_adams,
        "exponential {err_exponential} vs adams {err_adams} tolerances"
    );
    assert!(
        exponential.evaluations <= ticks + 10 * exponential::ORDER as u64,
        "{} evaluations over {ticks} ticks",
        exponential.evaluations
    );
    assert!(err_default <= 1.0, "default error {err_default} tolerances");
    assert!(
        err_adams <= ADAMS_ERROR_BOUND,
        "adams error {err_adams} tolerances"
    );
    assert!(
        adams.evaluations <= ticks + 10 * multistep::ORDER as u64,
        "{} evaluations over {ticks} ticks",
        adams.evaluations
    );
}

/// Transient of the major-steer-torque kind, at 1 kHz: a 15 m/s straight
/// run hit by a steering-torque pulse ([`PULSE_NM`] for [`PULSE_S`]) that
/// lays the machine over and lets it weave, with the inputs changing every
/// tick through a steer damper-like feedback. Reference: the default path
/// at a 10⁴ times tighter tolerance. Catches an exponential step that goes
/// unstable or drifts when the state (and so J(x)) moves far from where A
/// was taken: its error must stay within [`TRANSIENT_ERROR_BOUND`] and
/// below Adams–Bashforth's by [`TRANSIENT_GAIN`]. (Far from A the kink
/// error grows: measured 2.2e4 tolerances against AB3's 3.1e5 and the
/// default's 0.035.)
#[test]
fn exponential_adams_follows_a_large_transient() {
    let m = Model::new(&vehicle(), Options::default());
    let (rtol, atol) = (1e-8, 1e-9);
    let run = |config: SimConfig| {
        let mut sim = Simulator::new(&m, m.straight_running(15.0), config);
        let mut states = vec![*sim.state()];
        let ticks = (TRANSIENT_S / CONTROL_PERIOD_S).round() as usize;
        for k in 0..ticks {
            let obs = sim.observe();
            let t = k as f64 * CONTROL_PERIOD_S;
            let pulse = if t < PULSE_S { PULSE_NM } else { 0.0 };
            let u = Inputs {
                tau_rear: SPEED_GAIN * (15.0 - obs.speed),
                tau_front: 0.0,
                tau_steer: pulse - ROLL_RATE_GAIN * obs.roll_rate,
            };
            sim.advance(&u, CONTROL_PERIOD_S)
                .expect("the transient runs");
            states.push(*sim.state());
        }
        let (steps, evaluations) = sim.work();
        (
            Trace {
                states,
                steps,
                evaluations,
            },
            sim.state().q[PHI],
        )
    };
    let (tight, roll) = run(SimConfig {
        integrator: Integrator::DormandPrince {
            rtol: rtol * 1e-4,
            atol: atol * 1e-4,
            max_step_s: 0.01,
        },
        ..SimConfig::default()
    });
    let (exponential, _) = run(SimConfig {
        stepping: Stepping::ExponentialAdams,
        ..SimConfig::default()
    });
    let (default, _) = run(SimConfig::default());
    let (adams, _) = run(SimConfig {
        stepping: Stepping::AdamsBashforth,
        ..SimConfig::default()
    });
    let err_adams = worst(&adams, &tight, rtol, atol);
    eprintln!(
        "transient: adams {err_adams:.3e} tolerances, {} evaluations",
        adams.evaluations
    );
    let err = worst(&exponential, &tight, rtol, atol);
    let err_default = worst(&default, &tight, rtol, atol);
    let peak_roll = tight
        .states
        .iter()
        .map(|s| s.q[PHI].abs())
        .fold(0.0, f64::max);
    eprintln!(
        "transient: peak roll {peak_roll:.3} rad, final {roll:.3} rad; exponential {err:.3e}, \
         default {err_default:.3e} tolerances; evaluations {} vs {} (steps {})",
        exponential.evaluations, default.evaluations, exponential.steps
    );
    assert!(
        peak_roll > MIN_PEAK_ROLL_RAD,
        "the pulse must lay the machine over"
    );
    assert!(
        err <= TRANSIENT_ERROR_BOUND,
        "exponential error {err} tolerances"
    );
    assert!(
        err * TRANSIENT_GAIN <= err_adams,
        "exponential {err} vs adams {err_adams} tolerances"
    );
}
