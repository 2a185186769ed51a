//! The machine's tire relaxation: a step in slip at speed V, the force's
//! lag against the first-order response 1 − e^(−V t/σ) with the vehicle
//! file's relaxation lengths (issue 8, item 2).

mod common;

use multibody::probe::TireProbe;
use multibody::{Config, Inputs, Machine};
use vehicle::WheelId;
use vehicle::tire::Slip;

/// Speed of the run [m/s]: high, so the machine's own response to the
/// force (sideslip decay ∝ 1/V) stays small over the rise (∝ σ/V).
const SPEED: f64 = 40.0;
/// Integration step, fine against σ/V [s].
const STEP: f64 = 1e-4;
/// Sideslip step [m/s] (tan α = 0.2 %, linear range).
const SIDESLIP: f64 = 0.08;
/// Longitudinal slip step [-] (0.2 %).
const SLIP_STEP: f64 = 0.002;
/// Time constants observed after the step [-].
const TIME_CONSTANTS: f64 = 4.0;
/// Largest |F − F_ref| over the rise, of the steady force at the step,
/// F_ref the law at the slip of the lag driven by the steady slip [-].
const TOL_RISE: f64 = 0.01;
/// Substeps of the reference's RK4 integration per machine step [-].
const RK4_SUBSTEPS: usize = 4;
/// Largest relative error of σ identified step by step from the machine [-].
const TOL_SIGMA: f64 = 1e-6;

fn machine() -> Machine {
    let cfg = Config {
        dt_s: STEP,
        ..Config::default()
    };
    let mut m = common::machine(&cfg);
    m.set_straight_running(SPEED);
    m
}

/// The law's force (x, y) at the probe's load and camber for the slips
/// (λ, tan α).
fn force_at(p: &TireProbe, w: WheelId, lambda: f64, tan_alpha: f64) -> (f64, f64) {
    let v = common::vehicle();
    let cs = &v.multibody.as_ref().unwrap().tires.get(w).combined;
    let slip = Slip {
        lambda,
        alpha: tan_alpha.atan(),
        camber: p.camber,
    };
    let f = vehicle::pacmc::pacmc(v.tires.get(w), cs, v.radius(w), p.load, &slip);
    (f.x, f.y)
}

/// One sample of one force component (lateral or longitudinal) after the step.
struct Sample {
    /// Time [s].
    t: f64,
    /// The machine's relaxed slip (tan α or λ) [-].
    slip: f64,
    /// Steady slip of the contact kinematics [-].
    steady: f64,
    /// Forward speed of the contact point [m/s].
    vx: f64,
    /// The machine's force [N].
    force: f64,
    /// The law's force at the steady slips [N].
    steady_force: f64,
    /// The whole probe (load, camber, the other slip).
    probe: TireProbe,
}

/// After a slip step at t = 0, record per step one [`Sample`] of one
/// component (lateral or longitudinal).
fn record(m: &mut Machine, w: WheelId, lateral: bool, sigma: f64) -> Vec<Sample> {
    let n = (TIME_CONSTANTS * sigma / SPEED / STEP).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    for _ in 0..=n {
        let t = m.time();
        let p = m.probe_tire(w, &Inputs::default());
        let (fx, fy) = force_at(&p, w, p.steady_lambda, p.steady_tan_alpha);
        out.push(if lateral {
            Sample {
                t,
                slip: p.tan_alpha,
                steady: p.steady_tan_alpha,
                vx: p.vx,
                force: p.forces.y,
                steady_force: fy,
                probe: p,
            }
        } else {
            Sample {
                t,
                slip: p.lambda,
                steady: p.steady_lambda,
                vx: p.vx,
                force: p.forces.x,
                steady_force: fx,
                probe: p,
            }
        });
        m.advance(&Inputs::default(), STEP).expect("run");
    }
    out
}

/// The reference slip at every sample: σ ṡ + |Vx| s = |Vx| s_ss from
/// s(0) = 0 (the state before the step), with the machine's recorded steady
/// slip s_ss and speed Vx interpolated linearly between samples, integrated
/// by classical RK4 ([`RK4_SUBSTEPS`] per step): independent of the
/// machine's exact update with s_ss held over each step. For a constant
/// s_ss it is s_ss (1 − e^(−V t/σ)).
fn reference(rec: &[Sample], sigma: f64) -> Vec<f64> {
    let mut s = 0.0;
    let mut out = vec![s];
    for pair in rec.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        let dt = b.t - a.t;
        let at = |tau: f64| {
            let u = tau / dt;
            let ss = a.steady + (b.steady - a.steady) * u;
            let vx = a.vx.abs() + (b.vx.abs() - a.vx.abs()) * u;
            (ss, vx)
        };
        let rate = |tau: f64, s: f64| {
            let (ss, vx) = at(tau);
            vx / sigma * (ss - s)
        };
        let h = dt / RK4_SUBSTEPS as f64;
        for k in 0..RK4_SUBSTEPS {
            let tau = k as f64 * h;
            let k1 = rate(tau, s);
            let k2 = rate(tau + h / 2.0, s + h / 2.0 * k1);
            let k3 = rate(tau + h / 2.0, s + h / 2.0 * k2);
            let k4 = rate(tau + h, s + h * k3);
            s += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        out.push(s);
    }
    out
}

/// What a record shows, each the largest over the rise [-].
struct Judged {
    /// |F − F_ref| over the steady force at the step (the step response's
    /// final value), F_ref the law at the reference slip (the other slip,
    /// load and camber the machine's).
    rise: f64,
    /// |F/F_ss − (1 − e^(−V t/σ))|, F_ss the instantaneous steady force:
    /// the pure step response, which ignores
    /// the machine's own change of the steady slip (shown, not asserted).
    step_rise: f64,
    /// Relative error of σ identified from one step of the machine.
    ident: f64,
    /// Departure of the steady slip from its value at the step.
    wander: f64,
}

/// Judge a record against the reference with length `sigma` [m].
fn judge(rec: &[Sample], w: WheelId, lateral: bool, sigma: f64) -> Judged {
    let refs = reference(rec, sigma);
    let mut j = Judged {
        rise: 0.0,
        step_rise: 0.0,
        ident: 0.0,
        wander: 0.0,
    };
    for (k, (r, s_ref)) in rec.iter().zip(&refs).enumerate() {
        let p = &r.probe;
        let (fx, fy) = if lateral {
            force_at(p, w, p.lambda, *s_ref)
        } else {
            force_at(p, w, *s_ref, p.tan_alpha)
        };
        let f_ref = if lateral { fy } else { fx };
        j.rise = j.rise.max(((r.force - f_ref) / rec[0].steady_force).abs());
        let step = 1.0 - (-SPEED * r.t / sigma).exp();
        j.step_rise = j.step_rise.max((r.force / r.steady_force - step).abs());
        j.wander = j.wander.max((r.steady / rec[0].steady - 1.0).abs());
        // σ from one step of the machine: s' − ss = (s − ss) e^(−|Vx| h/σ).
        if let Some(next) = rec.get(k + 1) {
            let d = (next.slip - r.steady) / (r.slip - r.steady);
            let fit = -r.vx.abs() * STEP / d.ln();
            j.ident = j.ident.max((fit / sigma - 1.0).abs());
        }
    }
    j
}

/// Reference: the first-order tire lag σ ṡ + V s = V s_ss, whose step
/// response is 1 − e^(−V t/σ), with σ the vehicle file's lateral length.
/// The whole machine is given a lateral velocity (tan α jumps at both
/// wheels); its own response then moves the steady slip s_ss during the
/// rise (measured: by 14 % at the rear, 62 % at the front, which puts the
/// pure step response 4 % and 56 % off), so the reference is that lag
/// driven by the recorded s_ss, integrated here by RK4 (for a constant
/// s_ss exactly s_ss (1 − e^(−V t/σ))), and the machine's lateral force is
/// compared with the law at the reference slip, to 1 % of the steady force
/// at the step over four time constants (measured 4e-4 rear, 2e-3 front:
/// the machine's own step, which holds s_ss over each 0.1 ms, half a step
/// behind the interpolated drive). Also σ identified step by step from the
/// relaxed slip.
/// Catches: lateral and longitudinal lengths swapped (σ 0.1 vs 0.2 m: at
/// t = σ/V the response is 0.86 instead of 0.63, 23 % off), relaxation
/// switched off in the machine's loop (the force at its steady value from
/// the step: 100 % off at t = 0), the wrong speed in the time constant, or
/// the relaxed state not being the one the force uses.
#[test]
fn lateral_force_lags_a_sideslip_step_by_sigma_over_v() {
    let v = common::vehicle();
    let spec = v.multibody.as_ref().unwrap();
    for w in WheelId::BOTH {
        let sigma = spec.tires.get(w).relaxation_length_lateral;
        let mut m = machine();
        m.kick_lateral_velocity(SIDESLIP);
        let rec = record(&mut m, w, true, sigma);
        let j = judge(&rec, w, true, sigma);
        println!(
            "{w:?} lateral σ {sigma} m: rise error {:.2e} (against the pure step response {:.2e}, \
             steady slip wandered {:.2e}), σ identification {:.2e}",
            j.rise, j.step_rise, j.wander, j.ident
        );
        assert!(
            rec[0].force.abs() < 1e-9 * rec[0].steady_force.abs().max(1.0),
            "force before the lag"
        );
        assert!(
            j.rise < TOL_RISE,
            "{w:?}: lateral rise off by {:.3e}",
            j.rise
        );
        assert!(
            j.ident < TOL_SIGMA,
            "{w:?}: lateral σ off by {:.3e}",
            j.ident
        );
    }
}

/// Reference: as above for the longitudinal length, with a step in the
/// front wheel's slip ratio (its spin rate kicked by κ V/R). The wheel's
/// spin inertia pulls the steady slip back during the rise (measured: by
/// 54 %, the pure step response 27 % off), so the force is compared, to 1 %
/// of the steady force at the step, with the law at the lag
/// σ ṡ + V s = V s_ss driven by the recorded steady slip (integrated here
/// by RK4; 1 − e^(−V t/σ) for a constant s_ss; measured 3e-3), and σ is
/// identified step by step.
/// Catches: the two lengths swapped (σ 0.2 instead of 0.1 m), the wrong
/// speed in the time constant, relaxation off in the machine's loop.
#[test]
fn longitudinal_force_lags_a_slip_step_by_sigma_over_v() {
    let v = common::vehicle();
    let spec = v.multibody.as_ref().unwrap();
    let w = WheelId::Front;
    let sigma = spec.tires.get(w).relaxation_length_longitudinal;
    let mut m = machine();
    // θ̇ < 0 rolling forward; a faster spin (more negative) drives: λ > 0.
    m.kick_front_spin(-SLIP_STEP * SPEED / v.radius(w));
    let rec = record(&mut m, w, false, sigma);
    let j = judge(&rec, w, false, sigma);
    println!(
        "front longitudinal σ {sigma} m: rise error {:.2e} (against the pure step response \
         {:.2e}, steady slip wandered {:.2e}), σ identification {:.2e}",
        j.rise, j.step_rise, j.wander, j.ident
    );
    assert!(j.rise < TOL_RISE, "longitudinal rise off by {:.3e}", j.rise);
    assert!(j.ident < TOL_SIGMA, "longitudinal σ off by {:.3e}", j.ident);
}
