//! The symbolic model's quasi-static longitudinal load transfer against the
//! pitch balance of the whole machine (issue 8, item 6).

mod common;

use symbolic::coords::{N_DOF, X};
use symbolic::dynamics::state_derivative;
use symbolic::model::LoadModel;
use symbolic::sim::observe;
use symbolic::{Inputs, Options};

/// Tolerance on the transfer, relative [-]: well below the drag's share
/// (D h_cp/w, ≥ 10 % of these transfers).
const TOL: f64 = 1e-3;

/// Reference: ΔZr = (m a hG + D h_cp)/w, with a the model's own forward
/// acceleration Ẍ (state derivative), m and hG from the vehicle file and D
/// = ½ ρ CdA V²; straight running with the rear wheel slipping and a drive torque, to 0.1 % of the
/// transfer. Measured: 1e-9 at small slip, 2e-4 at λ = 0.05 and −0.04:
/// near the grip peak X ∝ Z and `LOAD_ITERATIONS` = 5 fixed-point passes
/// leave ≈ 0.4⁵ of the first correction (not the ≈ 0.03⁵ its doc claims
/// for the linear range). The model's
/// quasi-static balance leaves out the wheels' spin-up moment a Σ I/R
/// that the multibody machine carries (`multibody/tests/load_transfer.rs`).
/// Catches: the transfer computed from other forces than those that
/// accelerate the machine (e.g. the static-load X), the drag at the wrong
/// height or dropped, the wrong sign (load moving forward), the wrong axle.
#[test]
fn quasi_static_transfer_is_m_a_h_over_w_plus_the_drag_moment() {
    let opts = Options {
        loads: LoadModel::QuasiStaticTransfer,
        ..Options::default()
    };
    let m = common::model(opts);
    let v = m.vehicle();
    let stat = m.static_loads();
    // Rear wheel slipping (λ) so that the tires push: a real acceleration.
    for (speed, drive, slip) in [
        (10.0, 150.0, 0.03),
        (20.0, 300.0, 0.05),
        (15.0, -100.0, -0.04),
    ] {
        let mut s = m.straight_running(speed);
        s.qd[symbolic::coords::THETA_R] *= 1.0 + slip;
        let u = Inputs {
            tau_rear: drive,
            ..Inputs::default()
        };
        let mut x = [0.0; 2 * N_DOF];
        x[..N_DOF].copy_from_slice(&s.q);
        x[N_DOF..].copy_from_slice(&s.qd);
        let a = state_derivative(&m, &x, &u)[N_DOF + X];
        let o = observe(&m, 0.0, &s, &u);
        let drag = 0.5 * v.aero.air_density * v.aero.drag_area * speed * speed;
        let want =
            (v.total_mass() * a * v.mass_centre_height() + drag * v.aero.cp_height) / v.wheelbase();
        let (dr, df) = (o.rear.fz - stat.rear, stat.front - o.front.fz);
        println!(
            "V {speed}, τ {drive}: a {a:.4}, ΔZr {dr:.4} N, −ΔZf {df:.4} N, predicted {want:.4} N"
        );
        assert!((dr - want).abs() < TOL * want.abs(), "rear {dr} vs {want}");
        assert!((df - want).abs() < TOL * want.abs(), "front {df} vs {want}");
    }
}
