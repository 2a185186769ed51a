//! Cross-crate: the closed-loop run of `fixtures/manoeuvres/steady_turn.toml`
//! (rider PI loops with the paper's gains) settles on the Newton trim of the
//! same turn, and its balances over 15–25 s are at or below the paper's.

use compare::Manoeuvre;
use compare::steady_turn::{PAPER, verify};
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::Vehicle;

#[test]
fn the_closed_loop_turn_settles_on_the_trim_with_balances_below_the_papers() {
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
    assert!(f <= PAPER.force_residual_n, "|ΔF| {f}");
    assert!(mo <= PAPER.moment_residual_nm, "|ΔM| {mo}");
    assert!(p.abs() <= PAPER.power_residual_w, "ΔP {p}");
}
