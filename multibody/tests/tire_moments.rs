//! The tire wrench the engine receives at each wheel of the leaning,
//! steered machine, against the tire law evaluated independently at the
//! probed slips, load and camber (issue 8, item 1).

mod common;

use multibody::probe::TireProbe;
use multibody::{Config, Inputs, TireLaw};
use vehicle::WheelId;
use vehicle::tire::Slip;

/// Relative tolerance of the wrench, of the force × radius scale [-].
const TOL: f64 = 1e-9;
/// Speed of the run [m/s].
const SPEED: f64 = 15.0;
/// Steering torque pulse that leans and steers the machine [N m].
const STEER_PULSE: f64 = 3.0;

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn comb(terms: &[([f64; 3], f64)]) -> [f64; 3] {
    let mut r = [0.0; 3];
    for (v, k) in terms {
        for i in 0..3 {
            r[i] += v[i] * k;
        }
    }
    r
}
fn unit(a: [f64; 3]) -> [f64; 3] {
    let n = common::norm(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

/// Run the machine into a lean and a steer with a steering-torque pulse.
fn leaning(law: TireLaw) -> multibody::Machine {
    let cfg = Config {
        tire_law: law,
        ..Config::default()
    };
    let mut m = common::machine(&cfg);
    m.set_straight_running(SPEED);
    let pulse = Inputs {
        tau_steer: STEER_PULSE,
        ..Inputs::default()
    };
    m.advance(&pulse, 0.2).expect("pulse");
    m.advance(&Inputs::default(), 0.4).expect("lean");
    m
}

/// Largest wrench error of one probe against the independent reference,
/// relative to |F| R; also returns (|Mx|, |Mz|) to show they are not zero.
fn wrench_error(p: &TireProbe, law: TireLaw, w: WheelId) -> (f64, f64, f64) {
    let v = common::vehicle();
    let spec = v.multibody.as_ref().unwrap();
    // Tire frame from the wheel's spin axis and the road normal alone:
    // x = y_wheel × z_down (normalised), y = z × x, z down.
    let down = [
        -p.road_normal_up[0],
        -p.road_normal_up[1],
        -p.road_normal_up[2],
    ];
    let heading = unit(cross(p.spin_axis, down));
    let lateral = cross(down, heading);
    // The law itself at the probed state, not the machine's copy of its output.
    let slip = Slip {
        lambda: p.lambda,
        alpha: p.tan_alpha.atan(),
        camber: p.camber,
    };
    let (params, radius) = (v.tires.get(w), v.radius(w));
    let law_out = match law {
        TireLaw::Paper => vehicle::tire::paper(params, radius, p.load, &slip),
        TireLaw::PacMc => {
            vehicle::pacmc::pacmc(params, &spec.tires.get(w).combined, radius, p.load, &slip)
        }
    };
    let force = comb(&[
        (heading, law_out.x),
        (lateral, law_out.y),
        (p.road_normal_up, p.radial_force),
    ]);
    // Torque about the wheel centre: the law's moments about the tire axes
    // plus the arm of the force applied at P.
    let moment = comb(&[(heading, law_out.mx), (down, law_out.mz)]);
    let arm = cross(sub(p.point, p.centre), force);
    let torque = comb(&[(moment, 1.0), (arm, 1.0)]);
    let scale = common::norm(force) * radius;
    let ef = common::dist(force, p.applied_force) / common::norm(force);
    let et = common::dist(torque, p.applied_torque) / scale;
    (ef.max(et), law_out.mx.abs(), law_out.mz.abs())
}

/// Reference: the tire law (paper eqs. 18–25, or PAC-MC) called directly at
/// the probed slips, load and camber, its moments Mx, Mz about a tire frame
/// rebuilt here from the wheel's spin axis and the road normal, plus the
/// contact force's arm (P − C) × F about the wheel centre; compared with the
/// torque rapier will integrate, to 1e-9 of |F| R.
/// Catches: a flipped Mx or Mz sign in `machine.rs`, moments about the wrong
/// axes (e.g. the wheel's own x instead of the road-plane heading at a
/// lean), the force applied at the wheel centre instead of at P, or a
/// dropped moment.
#[test]
fn wheel_receives_the_laws_moments_and_the_forces_arm() {
    for law in [TireLaw::PacMc, TireLaw::Paper] {
        let mut m = leaning(law);
        let o = m.observe();
        println!(
            "{law:?}: roll {:.2}°, steer {:.3}°",
            o.roll.to_degrees(),
            o.steer.to_degrees()
        );
        assert!(
            o.roll.abs() > 0.5f64.to_radians(),
            "not leaning: {}",
            o.roll
        );
        for w in WheelId::BOTH {
            let p = m.probe_tire(w, &Inputs::default());
            let (err, mx, mz) = wrench_error(&p, law, w);
            println!(
                "  {w:?}: camber {:.2}°, Mx {mx:.3} N m, Mz {mz:.3} N m, wrench error {err:.2e}",
                p.camber.to_degrees()
            );
            // The check would be empty if the moments vanished.
            assert!(mx > 0.05 && mz > 0.01, "{w:?}: moments too small to test");
            assert!(err < TOL, "{law:?} {w:?}: wrench off by {err:.3e} of |F| R");
        }
    }
}
