//! The two independent implementations agree where their physics is the
//! same: the multibody machine in its equivalence configuration (suspension
//! locked, radially stiff thin tires, relaxation off, the paper's tire law
//! at the constant static loads, drag without pitch moment) against the
//! symbolic model (exact forces, static loads), on the minor steering-torque
//! manoeuvre with identical inputs (the same open-loop steering torque and
//! the same rider speed loop, from the same cruising start).
//!
//! Floors (issue): roll RMS difference ≤ 2 % of peak roll, steer ≤ 5 % of
//! peak steer, trajectory ≤ 1 % of the distance travelled.

use compare::Manoeuvre;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::{RunResult, STATUS_OK, run};
use compare::symbolic_plant;
use symbolic::sim::SimConfig;
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn fixture(p: &str) -> String {
    format!("{}/fixtures/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn runs(dt_s: f64) -> (RunResult, RunResult) {
    let v = Vehicle::from_file(fixture("vehicles/paper_awd.toml")).unwrap();
    let m = Manoeuvre::from_file(fixture("manoeuvres/minor_steer_torque.toml")).unwrap();
    let model = Model::new(&v, Options::default());
    let mut sym = symbolic_plant(&model, &m.initial, SimConfig::default());
    let rs = run(&mut sym, &m);
    let cfg = multibody::Config {
        dt_s,
        ..multibody::Config::equivalent()
    };
    let mut mb = MultibodyPlant::new(&v, &cfg, &m.initial).unwrap();
    let rm = run(&mut mb, &m);
    (rs, rm)
}

#[test]
fn symbolic_and_multibody_agree_on_the_minor_steering_torque_manoeuvre() {
    // AWD_EQUIVALENCE_STEP_S measures the step-size trade-off (default: 1 ms).
    let dt = std::env::var("AWD_EQUIVALENCE_STEP_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(multibody::config::DEFAULT_STEP_S);
    let (rs, rm) = runs(dt);
    assert_eq!(rs.status, STATUS_OK);
    assert_eq!(rm.status, STATUS_OK);
    assert_eq!(rs.samples.len(), rm.samples.len());
    let n = rs.samples.len() as f64;
    let (mut roll2, mut steer2, mut peak_roll, mut peak_steer, mut worst_path) =
        (0.0, 0.0, 0.0_f64, 0.0_f64, 0.0_f64);
    let mut travelled = 0.0;
    for (i, (a, b)) in rs.samples.iter().zip(&rm.samples).enumerate() {
        assert_eq!(a.t_s, b.t_s);
        let (a, b) = (&a.observation, &b.observation);
        roll2 += (a.roll - b.roll).powi(2);
        steer2 += (a.steer - b.steer).powi(2);
        peak_roll = peak_roll.max(a.roll.abs());
        peak_steer = peak_steer.max(a.steer.abs());
        worst_path = worst_path.max((a.x - b.x).hypot(a.y - b.y));
        if i > 0 {
            let p = &rs.samples[i - 1].observation;
            travelled += (a.x - p.x).hypot(a.y - p.y);
        }
    }
    let roll = (roll2 / n).sqrt() / peak_roll;
    let steer = (steer2 / n).sqrt() / peak_steer;
    let path = worst_path / travelled;
    eprintln!(
        "equivalence on mS: roll RMS {:.3} % of peak {:.2} deg, steer RMS {:.3} % of peak, trajectory {:.3} % of {:.0} m",
        100.0 * roll,
        peak_roll.to_degrees(),
        100.0 * steer,
        100.0 * path,
        travelled
    );
    assert!(
        peak_roll.to_degrees() > 2.0,
        "the manoeuvre must lean the machine: {}",
        peak_roll.to_degrees()
    );
    assert!(
        roll <= 0.02,
        "roll RMS difference {:.2} % of peak",
        100.0 * roll
    );
    assert!(
        steer <= 0.05,
        "steer RMS difference {:.2} % of peak",
        100.0 * steer
    );
    assert!(
        path <= 0.01,
        "trajectory difference {:.3} % of the distance",
        100.0 * path
    );
}
