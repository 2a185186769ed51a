//! The rigid-body limits of straight-line acceleration and braking on a
//! uniform road friction μ (issue 17, item 5), found by the rider's traction
//! control and lock prevention on the multibody machine, against the limits
//! derived by hand here from the vehicle file.
//!
//! Reference (docs/traction-control.md §Limits). Straight running at a
//! steady acceleration a, loads from the pitch balance about the rear
//! contact with the spin angular momentum of the wheels and the flywheel
//! (J a, J = Σ (I_w + n I_fly) / R) and the drag D at its centre of
//! pressure h_D (h_D = 0 where the machine applies it at the ground):
//!
//!   F_zf = (m g l_r − (m h + J) a − D h_D) / w,  F_zr = m g − F_zf;
//!
//! the longitudinal balance m a = X_r + X_f − D, a wheel at its limit
//! giving X = ±μ_p F_z (μ_p = μ D_x / Z_o: the Magic Formula's peak over
//! the load, both laws), a free wheel X = −(I_w + n² I_fly) a / R² (it is
//! spun up or down by its tire). In closed form, with D = 0 and J = 0 these
//! are the slip-regime notes' (docs/sources.md) a = μ g l_f / (w − μ h) (rear
//! drive), a = μ g (both), d = μ g l_r / (w − μ h) (front brake, below the
//! stoppie d = g l_f / h).
//! A tire law fed the static loads (the equivalence configuration) has
//! F_z = F_z0 in its limit instead. Everything is linear in D, so the
//! reference uses the window's mean of D = ½ ρ C_d A V².

use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{self, RunResult, STATUS_OK};
use compare::{Manoeuvre, Plant};
use vehicle::Vehicle;

mod common;
use common::fixture;

/// Road friction of the acceleration cases (packed snow to wet) [-].
const MU_ACCEL: f64 = 0.3;
/// Road friction of the braking case [-].
const MU_BRAKE: f64 = 0.4;
/// Initial speed [m/s].
const SPEED_MPS: f64 = 10.0;
/// The rider's full-throttle (or full-brake) total torque: far beyond
/// what either tire can pass at these μ (≈ 200 N m) [N m].
const FULL_TORQUE_NM: f64 = 1500.0;
/// Length of a run [s].
const DURATION_S: f64 = 3.0;
/// Start of the steady window, after the traction control's transient [s].
const WINDOW_START_S: f64 = 1.5;

/// Relative tolerance of the acceleration against a reference whose loads
/// are exact [-]: the traction control holds each wheel within a few
/// thousandths of slip of the law's peak, where the force is flat (a slip
/// error ε λ_peak costs ≈ 0.5 (ε C_x π/4)² of the peak: < 0.1 % for ε =
/// 10 %), the drag enters at the window's mean V² (exact: everything is
/// linear in D), and the speed of A differs from the mass centre's by the
/// pitch rate × arm (|θ̇| < 1e-3 rad/s in the window).
const EXACT_LOADS_TOLERANCE: f64 = 0.005;
/// Bound on the full machine's load transfer departing from the rigid-body
/// one, relative to the rigid-body transfer [-]. Measured: +6 % driving,
/// +13 % braking at the front. Isolated by the configuration (printed by a
/// scratch run of this test): with the suspension locked and the tire forces
/// at the road contact the acceleration is within 0.1 % of the reference
/// (the `multibody_locked` row); the free suspension alone gives +0.9 %
/// (rear drive) and +2.2 % (front brake), the forces applied at the
/// undeformed tire's bottom, a deflection δ below the road (X δ ≈ 9 N m of
/// extra pitch moment, `multibody::ForcePoint`), the rest. Neither is in
/// the rigid balance: a bound, not a model.
const FULL_TRANSFER_TOLERANCE: f64 = 0.15;

/// The locked machine's transfer bound: its tires' radial compliance
/// still pitches it by θ = ΔF (1/k_r + 1/k_f) / w under a transfer ΔF,
/// moving the mass centre by h θ against the contacts, which moves
/// m g h θ / w more load: relative m g h (1/k_r + 1/k_f) / w², twice
/// that for the bound (≈ 2 %) [-].
fn tire_compliance_transfer(v: &Vehicle) -> f64 {
    let mb = v.multibody.as_ref().unwrap();
    let compliance = 1.0 / mb.tires.rear.radial_stiffness + 1.0 / mb.tires.front.radial_stiffness;
    2.0 * v.total_mass() * v.gravity * v.mass_centre_height() * compliance / v.wheelbase().powi(2)
}

fn full_transfer(_: &Vehicle) -> f64 {
    FULL_TRANSFER_TOLERANCE
}

fn no_transfer(_: &Vehicle) -> f64 {
    0.0
}

/// How a plant's tire law sees the vertical load.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Loads {
    /// The dynamic load: the limit moves with the load transfer.
    Transfer,
    /// The static load F_z0, whatever the transfer.
    Static,
}

/// A plant the limits are checked on: its name, its builder, which loads
/// its tire law sees and where its drag acts. A symbolic plant with road
/// friction is one more row.
struct Model {
    name: &'static str,
    build: fn(&Vehicle, &Manoeuvre) -> Box<dyn Plant>,
    loads: Loads,
    drag_at_ground: bool,
    law: multibody::TireLaw,
    /// Relative bound on the departure of the model's steady load transfer
    /// from the rigid-body one (0: none can occur, the law sees static
    /// loads or the machine is rigid) [-].
    transfer_tolerance: fn(&Vehicle) -> f64,
}

fn full(v: &Vehicle, m: &Manoeuvre) -> Box<dyn Plant> {
    Box::new(MultibodyPlant::for_manoeuvre(v, &multibody::Config::default(), m).unwrap())
}

fn equivalent(v: &Vehicle, m: &Manoeuvre) -> Box<dyn Plant> {
    Box::new(MultibodyPlant::for_manoeuvre(v, &multibody::Config::equivalent(), m).unwrap())
}

fn locked(v: &Vehicle, m: &Manoeuvre) -> Box<dyn Plant> {
    let config = multibody::Config {
        suspension: multibody::Suspension::Locked,
        force_point: multibody::ForcePoint::Road,
        ..multibody::Config::default()
    };
    Box::new(MultibodyPlant::for_manoeuvre(v, &config, m).unwrap())
}

fn symbolic(v: &Vehicle, m: &Manoeuvre) -> Box<dyn Plant> {
    // The plant borrows its model; a test's few models may live for good.
    let model: &'static symbolic::Model = Box::leak(Box::new(symbolic::Model::new(
        v,
        symbolic::Options::default(),
    )));
    Box::new(compare::plant::symbolic_plant::symbolic_plant_for(
        model,
        m,
        symbolic::sim::SimConfig::default(),
    ))
}

const MODELS: [Model; 4] = [
    Model {
        name: "multibody",
        build: full,
        loads: Loads::Transfer,
        drag_at_ground: false,
        law: multibody::TireLaw::PacMc,
        transfer_tolerance: full_transfer,
    },
    Model {
        name: "multibody_equivalent",
        build: equivalent,
        loads: Loads::Static,
        drag_at_ground: true,
        law: multibody::TireLaw::Paper,
        transfer_tolerance: no_transfer,
    },
    // The full machine with its suspension locked and the tire forces at
    // the road contact: the rigid body of the reference with the full
    // machine's tire law, dynamic loads and drag at its centre of pressure.
    Model {
        name: "multibody_locked",
        build: locked,
        loads: Loads::Transfer,
        drag_at_ground: false,
        law: multibody::TireLaw::PacMc,
        transfer_tolerance: tire_compliance_transfer,
    },
    // The paper's model on the road's friction: static loads (eqs. 2-6),
    // the paper's tire law, as the equivalent machine.
    Model {
        name: "symbolic",
        build: symbolic,
        loads: Loads::Static,
        drag_at_ground: true,
        law: multibody::TireLaw::Paper,
        transfer_tolerance: no_transfer,
    },
];

fn vehicle() -> Vehicle {
    Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap()
}

/// Which wheels act, and how.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Case {
    /// Rear drive only.
    Rear,
    /// Both wheels driven, each limited by its traction control.
    Both,
    /// Front brake only.
    FrontBrake,
}

impl Case {
    fn mu(self) -> f64 {
        match self {
            Case::FrontBrake => MU_BRAKE,
            _ => MU_ACCEL,
        }
    }
    /// (sign of the rear, front tire force at its limit; 0: free wheel).
    fn limits(self) -> (f64, f64) {
        match self {
            Case::Rear => (1.0, 0.0),
            Case::Both => (1.0, 1.0),
            Case::FrontBrake => (0.0, -1.0),
        }
    }
    fn split_and_torque(self) -> (f64, f64) {
        match self {
            Case::Rear => (0.0, FULL_TORQUE_NM),
            Case::Both => (0.5, FULL_TORQUE_NM),
            Case::FrontBrake => (1.0, -FULL_TORQUE_NM),
        }
    }
}

/// The vehicle data of the reference.
struct Rigid {
    m: f64,
    g: f64,
    w: f64,
    h: f64,
    /// Static loads (rear, front) [N].
    fz0: (f64, f64),
    /// Spin angular momentum per unit speed, Σ (I_w + n I_fly) / R [kg m].
    j: f64,
    /// Free-wheel translational inertias (I_w + n² I_fly) / R² (rear, front) [kg].
    k: (f64, f64),
    /// Peak force over load of each tire at road μ = 1, D_x / Z_o (rear, front) [-].
    mu_p: (f64, f64),
    /// ½ ρ C_d A [kg/m].
    drag: f64,
    h_cp: f64,
}

impl Rigid {
    fn of(v: &Vehicle) -> Self {
        let fz0 = v.static_loads();
        let (rr, rf) = (v.geometry.rear_radius, v.geometry.front_radius);
        let (wr, wf) = (&v.wheels.rear, &v.wheels.front);
        let (fr, ff) = (&v.flywheels.rear, &v.flywheels.front);
        Self {
            m: v.total_mass(),
            g: v.gravity,
            w: v.wheelbase(),
            h: v.mass_centre_height(),
            fz0: (fz0.rear, fz0.front),
            j: (wr.spin_inertia + fr.ratio * fr.inertia) / rr
                + (wf.spin_inertia + ff.ratio * ff.inertia) / rf,
            k: (
                (wr.spin_inertia + fr.ratio.powi(2) * fr.inertia) / (rr * rr),
                (wf.spin_inertia + ff.ratio.powi(2) * ff.inertia) / (rf * rf),
            ),
            mu_p: (
                v.tires.rear.dx / v.tires.rear.nominal_load,
                v.tires.front.dx / v.tires.front.nominal_load,
            ),
            drag: 0.5 * v.aero.air_density * v.aero.drag_area,
            h_cp: v.aero.cp_height,
        }
    }

    /// The steady acceleration [m/s²] and the loads (rear, front) [N] of
    /// `case` on road friction `mu` under drag `d` [N], for `model`.
    fn limit(&self, case: Case, mu: f64, d: f64, model: &Model) -> (f64, (f64, f64)) {
        let h_d = if model.drag_at_ground { 0.0 } else { self.h_cp };
        // F_zf = cf + df a, F_zr = cr + dr a.
        let transfer = (self.m * self.h + self.j) / self.w;
        let cf = self.fz0.1 - d * h_d / self.w;
        let cr = self.fz0.0 + d * h_d / self.w;
        let (lr, lf) = case.limits();
        let law_load = |c: f64, dd: f64, z0: f64| match model.loads {
            Loads::Transfer => (c, dd),
            Loads::Static => (z0, 0.0),
        };
        let (cr_t, dr_t) = law_load(cr, transfer, self.fz0.0);
        let (cf_t, df_t) = law_load(cf, -transfer, self.fz0.1);
        let (mut num, mut den) = (-d, self.m);
        for (sign, mu_p, c, dd, k) in [
            (lr, self.mu_p.0, cr_t, dr_t, self.k.0),
            (lf, self.mu_p.1, cf_t, df_t, self.k.1),
        ] {
            if sign == 0.0 {
                den += k;
            } else {
                num += sign * mu * mu_p * c;
                den -= sign * mu * mu_p * dd;
            }
        }
        let a = num / den;
        (a, (cr + transfer * a, cf - transfer * a))
    }
}

/// The slip (λ) at which `model`'s law peaks for load `load` [N] on road
/// friction `mu`, driving (`sign` > 0) or braking, found by a scan of the
/// law itself (independent of the controller) [-].
fn peak_slip(v: &Vehicle, model: &Model, front: bool, load: f64, mu: f64, sign: f64) -> f64 {
    let (p, r) = if front {
        (&v.tires.front, v.geometry.front_radius)
    } else {
        (&v.tires.rear, v.geometry.rear_radius)
    };
    let mb = v.multibody.as_ref().unwrap();
    let cs = if front {
        &mb.tires.front.combined
    } else {
        &mb.tires.rear.combined
    };
    let x = |lambda: f64| {
        let s = vehicle::tire::Slip {
            lambda,
            alpha: 0.0,
            camber: 0.0,
        };
        sign * multibody::tire::evaluate(model.law, p, cs, r, load, &s, mu).x
    };
    let (mut best, mut at) = (f64::MIN, 0.0);
    for i in 1..=4000 {
        let l = sign * i as f64 * 1e-4;
        let f = x(l);
        if f > best {
            best = f;
            at = l;
        }
    }
    at
}

fn manoeuvre(case: Case, targets: ((f64, f64), (f64, f64))) -> Manoeuvre {
    let (xi, torque) = case.split_and_torque();
    let text = format!(
        "name = \"limit\"\ndescription = \"limit\"\nduration_s = {DURATION_S}\n\
         output_rate_hz = 100.0\ncontrol_rate_hz = 1000.0\nfront_split = {xi}\n\
         [initial]\nspeed_mps = {SPEED_MPS}\n\
         [inputs]\ntau_drive = {{ kind = \"constant\", value = {torque} }}\n\
         [rider.traction]\n\
         rear = {{ drive_slip_target = {}, brake_slip_target = {} }}\n\
         front = {{ drive_slip_target = {}, brake_slip_target = {} }}\n\
         [road]\nfriction = [{{ x_min = -inf, x_max = inf, y_min = -inf, y_max = inf, scale = {} }}]\n",
        targets.0.0,
        targets.0.1,
        targets.1.0,
        targets.1.1,
        case.mu()
    );
    Manoeuvre::from_toml_str(&text, std::path::Path::new("limit.toml")).unwrap()
}

/// Mean over the window of `f` of the samples.
fn mean(r: &RunResult, f: impl Fn(&run::Sample) -> f64) -> f64 {
    let w: Vec<f64> = r
        .samples
        .iter()
        .filter(|s| s.t_s >= WINDOW_START_S)
        .map(f)
        .collect();
    w.iter().sum::<f64>() / w.len() as f64
}

fn check(case: Case) {
    let v = vehicle();
    let rigid = Rigid::of(&v);
    for model in &MODELS {
        let mu = case.mu();
        // Targets at each wheel's peak under the reference loads (no drag).
        let (_, (zr, zf)) = rigid.limit(case, mu, 0.0, model);
        let (zr, zf) = match model.loads {
            Loads::Transfer => (zr, zf),
            Loads::Static => rigid.fz0,
        };
        let t = (
            (
                peak_slip(&v, model, false, zr, mu, 1.0),
                -peak_slip(&v, model, false, zr, mu, -1.0),
            ),
            (
                peak_slip(&v, model, true, zf, mu, 1.0),
                -peak_slip(&v, model, true, zf, mu, -1.0),
            ),
        );
        let m = manoeuvre(case, t);
        let mut plant = (model.build)(&v, &m);
        let r = run::run(plant.as_mut(), &m);
        assert_eq!(r.status, STATUS_OK, "{}: {:?}", model.name, r.failure);
        let first = r.samples.iter().find(|s| s.t_s >= WINDOW_START_S).unwrap();
        let last = r.samples.last().unwrap();
        let a = (last.observation.speed - first.observation.speed) / (last.t_s - first.t_s);
        let d = rigid.drag * mean(&r, |s| s.observation.speed.powi(2));
        let (want, loads) = rigid.limit(case, mu, d, model);
        let lr = mean(&r, |s| s.observation.rear.lambda);
        let lf = mean(&r, |s| s.observation.front.lambda);
        let fzr = mean(&r, |s| s.observation.rear.fz);
        let fzf = mean(&r, |s| s.observation.front.fz);
        let tr = mean(&r, |s| s.inputs.tau_rear);
        let tf = mean(&r, |s| s.inputs.tau_front);
        // The acceleration's tolerance: the exact part, plus what a load
        // transfer off by its bound moves at the limited wheels (a load
        // moved from one limited wheel to the other moves their peak
        // forces in opposite directions).
        let transfer = (loads.0 - rigid.fz0.0).abs();
        let transfer_tol = (model.transfer_tolerance)(&v);
        let (sr, sf) = case.limits();
        let moved = transfer_tol
            * transfer
            * mu
            * (sr.abs() * rigid.mu_p.0 - sf.abs() * rigid.mu_p.1).abs()
            / rigid.m;
        let tol = EXACT_LOADS_TOLERANCE * want.abs() + moved;
        println!(
            "{} {case:?} mu {mu}: a {a:.4} vs {want:.4} m/s² ({:+.2} %, tolerance {:.2} %); \
             slips {lr:.4} {lf:.4} (targets {t:?}); loads {fzr:.1} {fzf:.1} N vs {:.1} {:.1}; \
             torques {tr:.1} {tf:.1} N m; drag {d:.1} N",
            model.name,
            100.0 * (a - want) / want,
            100.0 * tol / want.abs(),
            loads.0,
            loads.1
        );
        assert!(
            (a - want).abs() <= tol,
            "{} {case:?}: a {a} vs {want}",
            model.name
        );
        if model.loads == Loads::Transfer {
            let off = (fzr - loads.0).abs();
            assert!(
                off <= transfer_tol * transfer + 1.0,
                "{} {case:?}: rear load {fzr} vs {}",
                model.name,
                loads.0
            );
        }
        if case == Case::Both {
            // The ideal split: each wheel's torque passes its peak force and
            // spins its wheel (and the flywheel, geared to the rear) up at
            // (1 + λ) a / R, λ the slip held.
            let (rr, rf) = (v.geometry.rear_radius, v.geometry.front_radius);
            let (law_r, law_f) = match model.loads {
                Loads::Transfer => loads,
                Loads::Static => rigid.fz0,
            };
            let want_r = rr * mu * rigid.mu_p.0 * law_r + rigid.k.0 * rr * (1.0 + lr) * a;
            let want_f = rf * mu * rigid.mu_p.1 * law_f + rigid.k.1 * rf * (1.0 + lf) * a;
            let xi_want = want_f / (want_f + want_r);
            let xi = tf / (tf + tr);
            // The split moves with the front load share: its tolerance is
            // the load bound's share of the total, plus the exact part.
            let xi_tol = EXACT_LOADS_TOLERANCE + transfer_tol * transfer / (rigid.m * rigid.g);
            println!(
                "   ideal split ξ* {xi_want:.4} (loads only: {:.4}), traction control's {xi:.4}",
                law_f / (law_f + law_r)
            );
            assert!(
                (xi - xi_want).abs() <= xi_tol,
                "{}: split {xi} vs {xi_want}",
                model.name
            );
        }
    }
}

/// Reference: rear drive only, a = μ_p μ F_zr / m with F_zr from the pitch
/// balance (notes: a = μ g l_f / (w − μ h) without drag and inertias), the
/// free front wheel spun up by its tire. Bug caught: a traction control that
/// settles off the peak (λ* from the default, 0.1, gives 9 % less on the
/// full machine), a slip estimate that is biased, torque leaking to the
/// front, a limit that ignores the load transfer.
#[test]
fn rear_drive_reaches_the_rear_wheel_friction_limit() {
    check(Case::Rear);
}

/// Reference: both wheels at their peak, a = μ_p μ g − D/m (notes: a = μ g),
/// and the split the two traction controls arrive at, from a 50/50 request,
/// equal to the ideal ξ* = F_zf / (F_zf + F_zr) corrected for the wheels'
/// spin-up torques. Bug caught: one wheel's limiter acting on the other
/// wheel's slip, a limiter that cuts a wheel below its peak, an ideal split
/// computed from the static loads.
#[test]
fn both_wheels_reach_mu_g_at_the_ideal_split() {
    check(Case::Both);
}

/// Reference: front brake only, d = μ_p μ F_zf / m with the rear wheel
/// spun down by its tire (notes: d = μ g l_r / (w − μ h), below the stoppie
/// bound g l_f / h, which the test checks too). Bug caught: a lock
/// prevention that lets the light front wheel lock (`tire_lost` at 18 ms
/// when the limiter started from the full request), that cuts the brake
/// below the peak, or a wrong sign on the braking side.
#[test]
fn front_brake_reaches_the_front_wheel_friction_limit_below_the_stoppie() {
    let r = Rigid::of(&vehicle());
    let stoppie = r.g * (r.fz0.0 / (r.m * r.g)) * r.w / r.h;
    let (d, _) = r.limit(Case::FrontBrake, MU_BRAKE, 0.0, &MODELS[0]);
    assert!(
        -d < stoppie,
        "deceleration {} beyond the stoppie {stoppie}",
        -d
    );
    check(Case::FrontBrake);
}
