//! Roll-sweep probe (issue 19): the closed-loop steady turn at one
//! point-mass lean, printing the tires' loads, friction use and slips over
//! time, to see why a large-lean turn is lost (docs/overturning-width.md,
//! "The limit of the sweep").
//!
//! ```sh
//! cargo run -p compare --example roll_sweep_probe -- --lean 30 [--ramp 10] [--every 1] \
//!     [--duration 60] [--model multibody|symbolic_toroidal|...] [--kp 50 --ki 150] \
//!     [--kd K]            # a roll-rate damper added to the rider [N m s/rad]
//!     [--roll-target DEG] # a roll PID (--rkp, --rki, --rkd) instead of the yaw-rate loop
//!     [--rigid] [--norelax]
//!     [--cascade [--ckp K --cki K --ckd K --okp K --oki K]]  # the cascaded rider
//! cargo run -p compare --example roll_sweep_probe -- --sweep   # the suite's roll sweep
//! cargo run -p compare --example roll_sweep_probe -- --trims   # pitch solves and trims, 5°-45°
//! ```

use anyhow::Result;
use compare::ModelId;
use compare::plant::multibody_plant::MultibodyPlant;
use compare::run;
use compare::scenario::manoeuvre::Manoeuvre;
use compare::scenario::profile::Profile;
use vehicle::Vehicle;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str, d: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
            .unwrap_or_else(|| d.to_string())
    };
    if args.iter().any(|a| a == "--sweep") {
        let vehicle = Vehicle::from_file(arg("--vehicle", "fixtures/vehicles/paper_awd.toml"))?;
        let m = Manoeuvre::from_file("fixtures/manoeuvres/steady_turn.toml")?;
        let points = compare::analysis::roll_sweep::roll_sweep(
            &vehicle,
            &m,
            compare::suite::config::workbench_symbolic_options(),
        )
        .expect("steady turn has both loops");
        for p in &points {
            for r in &p.rows {
                let deg = |x: Option<compare::analysis::steady_family::Steady>| {
                    x.map_or("-".to_string(), |s| format!("{:.3}", s.mean.to_degrees()))
                };
                println!(
                    "{:>4} {:<18} roll {:>8} steer {:>7} {}",
                    p.lean_deg,
                    r.model,
                    deg(r.roll_rad),
                    deg(r.steer_rad),
                    r.status
                );
            }
            if let Some(d) = &p.diagnosis {
                println!("{:>4} diagnosis: {}", p.lean_deg, d.sentence());
            }
        }
        return Ok(());
    }
    if args.iter().any(|a| a == "--trims") {
        let vehicle = Vehicle::from_file(arg("--vehicle", "fixtures/vehicles/paper_awd.toml"))?;
        {
            let o = ModelId::SymbolicToroidal
                .symbolic_options(compare::suite::config::workbench_symbolic_options())
                .expect("symbolic");
            let model = symbolic::Model::new(&vehicle, o);
            for phi_deg in [
                30.0, 35.0, 38.0, 39.0, 40.0, 41.0, 42.0, 44.0, 46.0, 48.0, 50.0, 55.0_f64,
            ] {
                for d_deg in [0.0, 2.5, 5.0_f64] {
                    let r =
                        symbolic::pitch::solve(&model, phi_deg.to_radians(), d_deg.to_radians());
                    println!("pitch phi {phi_deg} delta {d_deg}: {r:?}");
                }
            }
        }
        for name in ["symbolic", "symbolic_thin_mx", "symbolic_toroidal"] {
            let o = ModelId::from_name(name)?
                .symbolic_options(compare::suite::config::workbench_symbolic_options())
                .expect("symbolic");
            let model = symbolic::Model::new(&vehicle, o);
            for lean in [
                5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 38.0, 40.0, 42.0, 45.0_f64,
            ] {
                let t = symbolic::trim::TrimTarget {
                    speed: 15.0,
                    yaw_rate: vehicle.gravity * lean.to_radians().tan() / 15.0,
                    front_split: vehicle.drive.front_split,
                };
                match symbolic::trim::solve(&model, &t) {
                    Ok(t) => println!(
                        "{name:<18} {lean:>4} roll {:>7.3} steer {:>6.3} it {:>2} Zf {:>6.0} Yf/Zf {:>6.3} Zr {:>6.0} Yr/Zr {:>6.3} camf {:>6.2}",
                        t.roll.to_degrees(),
                        t.steer.to_degrees(),
                        t.iterations,
                        t.front.fz,
                        t.front.fy / t.front.fz,
                        t.rear.fz,
                        t.rear.fy / t.rear.fz,
                        t.front.camber.to_degrees()
                    ),
                    Err(e) => println!("{name:<18} {lean:>4} {e}"),
                }
                if let Err(e) = symbolic::trim::solve_direct(&model, &t) {
                    println!("{name:<18} {lean:>4}   direct: {e}");
                }
            }
        }
        return Ok(());
    }
    let lean: f64 = arg("--lean", "30").parse()?;
    let ramp: f64 = arg("--ramp", "10").parse()?;
    let every: f64 = arg("--every", "1").parse()?;
    let dur: f64 = arg("--duration", "60").parse()?;
    let vehicle = Vehicle::from_file(arg("--vehicle", "fixtures/vehicles/paper_awd.toml"))?;
    let mut m = Manoeuvre::from_file("fixtures/manoeuvres/steady_turn.toml")?;
    m.duration_s = dur;
    let speed = 15.0;
    let yaw = vehicle.gravity * lean.to_radians().tan() / speed;
    if let Some(y) = m.rider.yaw_rate.as_mut() {
        y.target = Profile::Ramp {
            t0_s: 1.0,
            t1_s: 1.0 + ramp,
            from: 0.0,
            to: yaw,
        };
        y.kp = arg("--kp", &y.kp.to_string()).parse()?;
        y.ki = arg("--ki", &y.ki.to_string()).parse()?;
    }
    if args.iter().any(|a| a == "--cascade") {
        let y = m
            .rider
            .yaw_rate
            .take()
            .expect("steady turn has a yaw-rate loop");
        let mut c = compare::scenario::cascade::CascadeLoop::designed(y.target);
        c.roll.kp = arg("--ckp", &c.roll.kp.to_string()).parse()?;
        c.roll.ki = arg("--cki", &c.roll.ki.to_string()).parse()?;
        c.roll.kd = arg("--ckd", &c.roll.kd.to_string()).parse()?;
        c.yaw_rate.kp = arg("--okp", &c.yaw_rate.kp.to_string()).parse()?;
        c.yaw_rate.ki = arg("--oki", &c.yaw_rate.ki.to_string()).parse()?;
        m.rider.cascade = Some(c);
    }
    let kd: f64 = arg("--kd", "0").parse()?;
    if kd != 0.0 {
        m.rider.roll = Some(compare::scenario::manoeuvre::RollLoop {
            target: Profile::Constant { value: 0.0 },
            kp: 0.0,
            ki: 0.0,
            kd,
        });
    }
    let roll_target: f64 = arg("--roll-target", "0").parse()?;
    if roll_target != 0.0 {
        m.rider.yaw_rate = None;
        m.rider.roll = Some(compare::scenario::manoeuvre::RollLoop {
            target: Profile::Ramp {
                t0_s: 1.0,
                t1_s: 1.0 + ramp,
                from: 0.0,
                to: roll_target.to_radians(),
            },
            kp: arg("--rkp", "-20").parse()?,
            ki: arg("--rki", "-10").parse()?,
            kd: arg("--rkd", "-4").parse()?,
        });
    }
    let mut config = ModelId::Multibody.multibody_config().expect("machine");
    if args.iter().any(|a| a == "--rigid") {
        config.suspension = multibody::Suspension::Locked;
    }
    if args.iter().any(|a| a == "--norelax") {
        config.relaxation = false;
    }
    let model_name = arg("--model", "multibody");
    let r = if model_name == "multibody" {
        let mut plant = MultibodyPlant::new(&vehicle, &config, &m.initial)?;
        run::run(&mut plant, &m)
    } else {
        let id = ModelId::from_name(&model_name)?;
        let o = id
            .symbolic_options(compare::suite::config::workbench_symbolic_options())
            .expect("symbolic");
        let model = symbolic::Model::new(&vehicle, o);
        let mut plant =
            compare::symbolic_plant(&model, &m.initial, symbolic::sim::SimConfig::default());
        run::run(&mut plant, &m)
    };
    println!(
        "# lean {lean} deg, yaw {yaw:.4} rad/s, ramp {ramp} s: {} {:?}",
        r.status,
        r.failure.as_ref().map(|f| f.to_string())
    );
    println!(
        "{:>6} {:>7} {:>7} {:>7} {:>6} {:>7} | {:>6} {:>6} {:>6} {:>6} {:>6} | {:>6} {:>6} {:>6} {:>6} {:>6} {:>6}",
        "t",
        "roll",
        "steer",
        "psidot",
        "V",
        "tau",
        "Zr",
        "Yr/Zr",
        "ar_deg",
        "sig_r",
        "camr",
        "Zf",
        "Yf/Zf",
        "Xf/Zf",
        "af_deg",
        "sig_f",
        "camf"
    );
    let mut next = 0.0;
    let n = r.samples.len();
    for (k, s) in r.samples.iter().enumerate() {
        if s.t_s + 1e-9 < next && k + 3 < n {
            continue;
        }
        next = s.t_s + every;
        let o = &s.observation;
        println!(
            "{:>6.2} {:>7.2} {:>7.3} {:>7.4} {:>6.2} {:>7.2} | {:>6.0} {:>6.3} {:>6.2} {:>6.3} {:>6.2} | {:>6.0} {:>6.3} {:>6.3} {:>6.2} {:>6.3} {:>6.2}",
            s.t_s,
            o.roll.to_degrees(),
            o.steer.to_degrees(),
            o.yaw_rate,
            o.speed,
            s.inputs.tau_steer,
            o.rear.fz,
            o.rear.fy / o.rear.fz,
            o.rear.alpha.to_degrees(),
            o.rear.sigma,
            o.rear.camber.to_degrees(),
            o.front.fz,
            o.front.fy / o.front.fz,
            o.front.fx / o.front.fz,
            o.front.alpha.to_degrees(),
            o.front.sigma,
            o.front.camber.to_degrees(),
        );
    }
    Ok(())
}
