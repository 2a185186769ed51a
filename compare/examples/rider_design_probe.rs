//! Scratch: closed-loop poles of riders on the linearized models.
use compare::ModelId;
use compare::analysis::closed_loop::slowest_poles;
use compare::scenario::cascade::CascadeLoop;
use compare::scenario::manoeuvre::Manoeuvre;
use compare::scenario::profile::Profile;
use vehicle::Vehicle;

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let arg = |name: &str, d: &str| {
        args.iter()
            .position(|a| a == name)
            .and_then(|i| args.get(i + 1).cloned())
            .unwrap_or_else(|| d.to_string())
    };
    let v = Vehicle::from_file("fixtures/vehicles/paper_awd.toml")?;
    let m = Manoeuvre::from_file("fixtures/manoeuvres/steady_turn.toml")?;
    let dt = m.control_period_s();
    let id = ModelId::from_name(&arg("--model", "symbolic_toroidal"))?;
    let o = id.symbolic_options(compare::suite::config::workbench_symbolic_options()).unwrap();
    let model = symbolic::Model::new(&v, o);
    let leans = [5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0];
    let mut paper = m.rider.clone();
    if args.iter().any(|a| a == "--paper") {
        for p in slowest_poles(&model, &paper, 15.0, &leans, dt) {
            println!("paper {p:?}");
        }
    }
    let mut c = CascadeLoop::designed(Profile::Constant { value: 0.0 });
    c.roll.kp = arg("--kp", "60").parse()?;
    c.roll.ki = arg("--ki", "0").parse()?;
    c.roll.kd = arg("--kd", "12").parse()?;
    c.yaw_rate.kp = arg("--okp", "0").parse()?;
    c.yaw_rate.ki = arg("--oki", "1").parse()?;
    paper.yaw_rate = None;
    paper.cascade = Some(c);
    if args.iter().any(|a| a == "--grid") {
        if args.iter().any(|a| a == "--nospeed") { paper.speed = None; }
        let turns: Vec<_> = leans.iter().map(|l: &f64| compare::analysis::closed_loop::linear_turn(&model, 15.0, 9.81 * l.to_radians().tan() / 15.0).unwrap()).collect();
        let fast: f64 = arg("--fast", "2").parse()?;
        for kp in [20.0, 40.0, 60.0, 80.0, 100.0, 150.0, 200.0, 300.0, 500.0] {
            for kd in [0.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 40.0] {
                for oki in [0.3, 1.0, 2.0, 3.0, 5.0] {
                  for okp in [0.0, 0.3, 1.0] {
                    let mut r = paper.clone();
                    let cc = r.cascade.as_mut().unwrap();
                    cc.roll.kp = kp; cc.roll.kd = kd; cc.yaw_rate.ki = oki; cc.yaw_rate.kp = okp;
                    let mut worst_fast = f64::NEG_INFINITY;
                    let mut worst = f64::NEG_INFINITY;
                    for t in &turns {
                        let l = compare::analysis::closed_loop::closed_loop_eigenvalues(t, &r, dt).unwrap();
                        worst = worst.max(l[0].re);
                        worst_fast = worst_fast.max(l.iter().filter(|c| c.norm() > fast).map(|c| c.re).fold(f64::NEG_INFINITY, f64::max));
                    }
                    println!("kp {kp:>5} kd {kd:>4} oki {oki:>4} okp {okp:>4} worst {worst:.4} fast {worst_fast:.4}");
                  }
                }
            }
        }
        return Ok(());
    }
    if args.iter().any(|a| a == "--nospeed") { paper.speed = None; }
    if args.iter().any(|a| a == "--all") {
        for lean in [5.0, 30.0, 45.0f64] {
            let t = compare::analysis::closed_loop::linear_turn(&model, 15.0, 9.81 * lean.to_radians().tan() / 15.0)?;
            let l = compare::analysis::closed_loop::closed_loop_eigenvalues(&t, &paper, dt)?;
            println!("{lean}: {:?}", l.iter().filter(|c| c.im >= 0.0).map(|c| format!("{:.3}{:+.3}i", c.re, c.im)).collect::<Vec<_>>());
        }
        return Ok(());
    }
    for p in slowest_poles(&model, &paper, 15.0, &leans, dt) {
        println!("cascade {p:?}");
    }
    Ok(())
}
#[allow(dead_code)]
fn dump() {}
