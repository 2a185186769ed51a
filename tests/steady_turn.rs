//! Cross-crate: the closed-loop run of `fixtures/manoeuvres/steady_turn.toml`
//! (rider PI loops with the paper's gains) settles on the Newton trim of the
//! same turn, and its balances over 15–25 s close to round-off of the
//! model's own scale (the paper reports 0.4 N / 0.3 N m / 0.32 W for its own).

use compare::Manoeuvre;
use compare::analysis::steady_turn::verify;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::Vehicle;

/// Relative size of a balance residual allowed against the model's own scale [-].
const BALANCE_REL: f64 = 1e-9;

/// Reference: the Newton trim of the same turn, and the balances (29)–(31),
/// which hold identically for the exact equations of motion. The balances are
/// bounded by 1e-9 of the model's own scale (weight m g for forces, m g h for
/// moments, m g V for power), not by the paper's 0.4 N / 0.3 N m / 0.32 W,
/// which a model sitting at round-off would pass with any missing term below
/// those sizes (e.g. a dropped tire-moment power of 0.1 W).
#[test]
fn the_closed_loop_turn_settles_on_the_trim_with_balances_at_round_off() {
    let root = env!("CARGO_MANIFEST_DIR");
    let v = Vehicle::from_file(format!("{root}/fixtures/vehicles/paper_awd.toml")).unwrap();
    let m = Manoeuvre::from_file(format!("{root}/fixtures/manoeuvres/steady_turn.toml")).unwrap();
    let model = Model::new(&v, Options::default());
    let ver = verify(&model, &m, SimConfig::default(), |_| {}).unwrap();
    assert!(ver.run.is_ok());
    let last = ver.run.samples.last().unwrap().observation;
    assert!(
        (last.roll - ver.trim.roll_deg.to_radians()).abs() < 2e-3,
        "roll {} vs trim {}",
        last.roll.to_degrees(),
        ver.trim.roll_deg
    );
    assert!((last.steer - ver.trim.steer_deg.to_radians()).abs() < 1e-4);
    assert!((last.yaw_rate - 0.075).abs() < 1e-3 && (last.speed - 15.0).abs() < 1e-2);
    let w = &ver.window;
    let (f, mo, p) = (
        w.force_n.unwrap().mean,
        w.moment_nm.unwrap().mean,
        w.power_w.unwrap().mean,
    );
    let weight = v.total_mass() * v.gravity;
    let (f_scale, m_scale) = (weight, weight * v.mass_centre_height());
    let p_scale = weight * last.speed;
    println!(
        "balances: |ΔF| {f:.2e} N ({:.1e} of m g), |ΔM| {mo:.2e} N m ({:.1e}), ΔP {p:.2e} W ({:.1e})",
        f / f_scale,
        mo / m_scale,
        p.abs() / p_scale
    );
    assert!(f <= BALANCE_REL * f_scale, "|ΔF| {f}");
    assert!(mo <= BALANCE_REL * m_scale, "|ΔM| {mo}");
    assert!(p.abs() <= BALANCE_REL * p_scale, "ΔP {p}");
}
