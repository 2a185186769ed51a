//! The FMU instance (the state machine the C functions wrap) against the
//! catalogue's `StepPlant`, and its refusals.

use std::path::Path;

use awd_fmu::instance::{Instance, Phase};
use awd_fmu::log::Status;
use awd_fmu::settings::FmuSettings;
use awd_fmu::variables::{INPUTS, Param, VR_INPUT0, VR_OUTPUT0, VR_TIME, last_vr};
use compare::plant::Inputs;
use compare::scenario::manoeuvre::Initial;
use compare::signals::{SIGNALS, vector};
use compare::{ModelId, StepPlant};

const VEHICLE: &str = "../fixtures/vehicles/paper_awd.toml";
/// The paper's manoeuvres' start speed [m/s].
const SPEED_MPS: f64 = 15.0;
/// The default control period [s].
const STEP_S: f64 = 0.01;
/// Steps compared: 1 s at 100 Hz [-].
const STEPS: usize = 100;

fn initial() -> Initial {
    Initial {
        speed_mps: SPEED_MPS,
        roll_rad: 0.0,
        steer_rad: 0.0,
        yaw_rate_radps: 0.0,
    }
}

fn instance(model: ModelId) -> Instance {
    let text = std::fs::read_to_string(VEHICLE).unwrap();
    let s = FmuSettings::new(model, initial(), STEP_S, &text);
    Instance::new(&text, &s.to_toml(), &s.instantiation_token).unwrap()
}

fn outputs(i: &mut Instance) -> Vec<f64> {
    (0..SIGNALS.len())
        .map(|k| i.get_float64(VR_OUTPUT0 + k as u32).unwrap())
        .collect()
}

/// Reference: the catalogue's `StepPlant` stepped with the same torques
/// (the one way a model is built and stepped). Bug caught: the FMU mapping
/// an input to the wrong torque, stepping by the importer's rounded step
/// (fmpy's `(n+1) h - n h`), or an output to the wrong signal.
#[test]
fn the_instance_steps_bit_for_bit_as_the_catalogue_plant() {
    let vehicle = vehicle::Vehicle::from_file(Path::new(VEHICLE)).unwrap();
    let mut plant = StepPlant::at_speed(ModelId::Symbolic, &vehicle, SPEED_MPS).unwrap();
    let mut fmu = instance(ModelId::Symbolic);
    fmu.enter_initialization(0.0).unwrap();
    fmu.exit_initialization().unwrap();
    assert_eq!(outputs(&mut fmu), vector(&plant.observe()).to_vec());
    for n in 0..STEPS {
        let t = n as f64 * 0.37e-3;
        let u = Inputs {
            tau_rear: 40.0 + t,
            tau_front: 10.0 - t,
            tau_steer: -2.0 * t,
        };
        for (k, v) in [u.tau_rear, u.tau_front, u.tau_steer]
            .into_iter()
            .enumerate()
        {
            fmu.set_float64(VR_INPUT0 + k as u32, v).unwrap();
        }
        // The importer's communication point and step, as fmpy computes them.
        let (t0, t1) = (n as f64 * STEP_S, (n + 1) as f64 * STEP_S);
        fmu.do_step(t0, t1 - t0).unwrap();
        plant.advance(&u, STEP_S).unwrap();
        assert_eq!(
            outputs(&mut fmu),
            vector(&plant.observe()).to_vec(),
            "step {n}"
        );
    }
    assert_eq!(
        fmu.get_float64(VR_TIME).unwrap(),
        STEPS as f64 * STEP_S,
        "time is the start plus the steps"
    );
}

/// Reference: FMI 3.0 §4.2 (the co-simulation state machine). Bug caught:
/// a step before initialization, a parameter changed after it, an unknown
/// value reference or a wrong token accepted.
#[test]
fn calls_out_of_order_or_out_of_range_are_errors() {
    let text = std::fs::read_to_string(VEHICLE).unwrap();
    let s = FmuSettings::new(ModelId::Symbolic, initial(), STEP_S, &text);
    let wrong = Instance::new(&text, &s.to_toml(), "{not-this}");
    assert!(wrong.is_err_and(|e| e.message.contains("instantiation token")));

    let mut fmu = instance(ModelId::Symbolic);
    let refused = |r: Result<(), awd_fmu::instance::FmuError>, what: &str| {
        let e = r.expect_err(what);
        assert_eq!(e.status, Status::Error, "{what}");
        e.message
    };
    refused(fmu.do_step(0.0, STEP_S), "step before initialization");
    assert!(
        fmu.get_float64(VR_OUTPUT0).is_err(),
        "output before initialization"
    );
    assert!(fmu.get_float64(last_vr() + 1).is_err());
    fmu.set_float64(Param::SpeedMps.vr(), 12.0).unwrap();
    fmu.enter_initialization(0.0).unwrap();
    // Outputs in initialization mode already show the start set.
    let speed = SIGNALS.iter().position(|s| s.name == "speed_mps").unwrap();
    let v = fmu.get_float64(VR_OUTPUT0 + speed as u32).unwrap();
    assert!((v - 12.0).abs() < 1e-9, "{v}");
    fmu.exit_initialization().unwrap();
    assert_eq!(fmu.phase(), Phase::Step);
    let m = refused(
        fmu.set_float64(Param::SpeedMps.vr(), 10.0),
        "parameter in step mode",
    );
    assert!(m.contains("initial_speed_mps"), "{m}");
    let m = refused(fmu.set_float64(VR_INPUT0, f64::INFINITY), "infinite torque");
    assert!(m.contains(INPUTS[0].name), "{m}");
    let m = refused(fmu.do_step(0.5, STEP_S), "a point not the FMU's time");
    assert!(m.contains("currentCommunicationPoint"), "{m}");
    refused(fmu.do_step(0.0, f64::NAN), "NaN step");
    let m = refused(
        fmu.set_string(awd_fmu::variables::VR_MODEL, "bicycle"),
        "model later",
    );
    assert!(m.contains("not allowed"), "{m}");
    fmu.reset();
    let m = refused(
        fmu.set_string(awd_fmu::variables::VR_MODEL, "bicycle"),
        "unknown model",
    );
    assert!(m.contains("unknown model"), "{m}");
}
