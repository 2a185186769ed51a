//! Probe: steady-turn wheel signals of the symbolic toroidal trim against the
//! torus-equivalent multibody (diagnostic, not part of the suite).
use compare::Manoeuvre;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run::run;
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Model, Options};
use vehicle::Vehicle;

fn main() {
    let v = Vehicle::from_file("fixtures/vehicles/paper_awd.toml").unwrap();
    for (name, opts) in [
        (
            "thin exact",
            Options {
                front_contact: symbolic::FrontContact::Exact,
                ..Options::default()
            },
        ),
        ("toroidal exact", Options::toroidal()),
        (
            "toroidal exact quasi-static loads",
            Options {
                loads: symbolic::LoadModel::QuasiStaticTransfer,
                ..Options::toroidal()
            },
        ),
        (
            "toroidal free",
            Options {
                front_contact: symbolic::FrontContact::Free,
                ..Options::toroidal()
            },
        ),
    ] {
        let m = Model::new(&v, opts);
        let t = solve(
            &m,
            &TrimTarget {
                speed: 15.0,
                yaw_rate: 0.075,
                front_split: 0.0,
            },
        )
        .unwrap();
        println!(
            "{name}: roll {:.4} steer {:.4} tau {:.4}",
            t.roll.to_degrees(),
            t.steer.to_degrees(),
            t.inputs.tau_steer
        );
        for (w, s) in [("rear", t.rear), ("front", t.front)] {
            println!(
                "  {w}: fx {:.2} fy {:.2} fz {:.2} mx {:.3} mz {:.3} alpha {:.5} camber {:.5} lambda {:.6}",
                s.fx, s.fy, s.fz, s.mx, s.mz, s.alpha, s.camber, s.lambda
            );
        }
    }
    let mut man = Manoeuvre::from_file("fixtures/manoeuvres/steady_turn.toml").unwrap();
    man.duration_s = 60.0;
    let cfg = multibody::Config {
        drag_at_ground: std::env::args().nth(1).as_deref() != Some("cp"),
        ..multibody::Config::equivalent_torus()
    };
    println!("drag_at_ground {}", cfg.drag_at_ground);
    let mut plant = MultibodyPlant::new(&v, &cfg, &man.initial).unwrap();
    let r = run(&mut plant, &man);
    let last: Vec<_> = r.samples.iter().filter(|s| s.t_s > 40.0).collect();
    let n = last.len() as f64;
    let avg = |f: &dyn Fn(&compare::run::Sample) -> f64| last.iter().map(|s| f(s)).sum::<f64>() / n;
    println!(
        "multibody torus-equivalent: roll {:.4} steer {:.4} tau {:.4}",
        avg(&|s| s.observation.roll).to_degrees(),
        avg(&|s| s.observation.steer).to_degrees(),
        avg(&|s| s.inputs.tau_steer)
    );
    type W = fn(&compare::run::Sample) -> compare::WheelSignals;
    let wheels: [(&str, W); 2] = [
        ("rear", |s| s.observation.rear),
        ("front", |s| s.observation.front),
    ];
    for (w, f) in wheels {
        println!(
            "  {w}: fx {:.2} fy {:.2} fz {:.2} mx {:.3} mz {:.3} alpha {:.5} camber {:.5} lambda {:.6}",
            avg(&|s| f(s).fx),
            avg(&|s| f(s).fy),
            avg(&|s| f(s).fz),
            avg(&|s| f(s).mx),
            avg(&|s| f(s).mz),
            avg(&|s| f(s).alpha),
            avg(&|s| f(s).camber),
            avg(&|s| f(s).lambda)
        );
    }
}
