//! A driver for instruction-count profiles of one generated right-hand
//! side, and the operation counts of its recording.
//!
//! `rhs_profile ops` prints the live operations of the generated RHS by
//! kind (what the emitted code computes per call). `rhs_profile [N]` runs N
//! generated right-hand sides (default 10,000) in [`one_rhs`], a function
//! that is never inlined, so that
//!
//! ```text
//! cargo build --release -p symbolic --example rhs_profile
//! valgrind --tool=callgrind --toggle-collect='*one_rhs*' \
//!     ./target/release/examples/rhs_profile 10000
//! callgrind_annotate --inclusive=yes callgrind.out.<pid>
//! ```
//!
//! counts only the right-hand sides (divide by N): the instructions, and
//! the calls into libm per function. `rhs_profile time` prints the wall time
//! of one right-hand side, minimum over many short repetitions (the ones
//! that other sessions' load did not slow down). `rhs_profile bits` prints a
//! hash of the bits of every output of the generated right-hand side at
//! states scattered about the turn: equal hashes of two builds mean the
//! same results bit for bit.

use std::collections::BTreeMap;
use std::hint::black_box;
use std::time::Instant;

use symbolic::ad;
use symbolic::codegen::{
    self,
    expr::{self, Expr, Op},
};
use symbolic::dynamics::{rhs, state_derivative};
use symbolic::trim::{TrimTarget, solve};
use symbolic::{Evaluator, Inputs, Model, N_DOF, Options};
use vehicle::Vehicle;

/// Right-hand sides of a profile run unless given [-].
const DEFAULT_CALLS: usize = 10_000;
/// States of the bit hash [-].
const HASHED_STATES: usize = 10_000;
/// Half-widths of the scatter of those states about the turn, per
/// coordinate and rate (q [m, rad], q̇ [m/s, rad/s]).
const SCATTER: [f64; 14] = [
    50.0, 50.0, 3.0, 0.9, 0.6, 9.0, 9.0, 5.0, 5.0, 1.0, 2.0, 3.0, 20.0, 20.0,
];
/// Half-width of the scatter of the input torques [N m].
const TORQUE_SCATTER_NM: f64 = 100.0;

/// FNV-1a of the bits of every output of the generated right-hand side at
/// scattered states.
fn bit_hash(m: &Model, x0: &[f64; 14]) -> u64 {
    let mut seed = 1u64;
    let mut uniform = move || {
        seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        2.0 * ((seed >> 11) as f64 / (1u64 << 53) as f64) - 1.0
    };
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    for _ in 0..HASHED_STATES {
        let x: [f64; 14] = std::array::from_fn(|i| x0[i] + SCATTER[i] * uniform());
        let q: [f64; N_DOF] = std::array::from_fn(|i| x[i]);
        let qd: [f64; N_DOF] = std::array::from_fn(|i| x[N_DOF + i]);
        let u = Inputs {
            tau_rear: TORQUE_SCATTER_NM * uniform(),
            tau_front: TORQUE_SCATTER_NM * uniform(),
            tau_steer: TORQUE_SCATTER_NM * uniform(),
        };
        let r = rhs(m, &q, &qd, &u);
        codegen::fields::visit_rhs(&r, &mut |_, v: f64| {
            for b in v.to_bits().to_le_bytes() {
                h ^= b as u64;
                h = h.wrapping_mul(0x0000_0100_0000_01b3);
            }
        });
    }
    h
}

/// Right-hand sides per timed repetition [-].
const TIMED_CALLS: usize = 5_000;
/// Timed repetitions; the minimum is reported [-].
const REPEATS: usize = 400;
/// The state of the runs: the trimmed steady turn of `rhs_timing`, speed
/// [m/s] and yaw rate [rad/s].
const SPEED_M_S: f64 = 15.0;
const YAW_RATE_RAD_S: f64 = 0.075;

/// One generated right-hand side, never inlined (the profile's scope).
#[inline(never)]
fn one_rhs(m: &Model, x: &[f64; 14], u: &Inputs) -> [f64; 14] {
    state_derivative(m, x, u)
}

/// Stages of the right-hand side, in recording order.
const STAGES: [&str; 3] = [
    "evaluation (M, Lagrangian terms, kinematics)",
    "forces (tires, drag)",
    "Cholesky solve",
];

/// The recording of [`codegen::record_rhs`], stage by stage: the tape and
/// the first node id of each stage after the first.
fn record_in_stages(m: &Model) -> (codegen::Recording, [usize; 2]) {
    expr::reset();
    let x: [Expr; 3 * N_DOF] = std::array::from_fn(|i| Expr::var(i as u32, 0.0));
    let part = |j: usize| -> [Expr; N_DOF] { std::array::from_fn(|i| x[j * N_DOF + i]) };
    let (q, qd, qi) = (part(0), part(1), part(2));
    let ev = ad::evaluate_ad(m, &q, &qd);
    let forces_start = expr::len();
    let (mut f, _) = ad::passive_forces(m, &q, &ev);
    // As rhs_from_evaluation adds them: the inputs' forces, then the
    // Lagrangian terms.
    for (a, b) in f.iter_mut().zip(qi) {
        *a += b;
    }
    for (a, l) in f.iter_mut().zip(ev.lagrange) {
        *a += l;
    }
    let solve_start = expr::len();
    let r = ad::rhs_from_evaluation(m, &q, &ev, &qi);
    let mut outputs = Vec::new();
    codegen::fields::visit_rhs(&r, &mut |name, e: Expr| outputs.push((name, e.id)));
    let rec = codegen::Recording {
        tape: expr::take(),
        outputs,
    };
    (rec, [forces_start, solve_start])
}

/// Live operations of the generated right-hand side, by kind and stage.
fn print_ops(m: &Model) {
    let (rec, starts) = record_in_stages(m);
    let whole = codegen::record_rhs(m);
    let first_difference = rec
        .tape
        .nodes
        .iter()
        .zip(&whole.tape.nodes)
        .position(|(a, b)| a != b);
    assert!(
        first_difference.is_none() && rec.tape.nodes.len() == whole.tape.nodes.len(),
        "the staged recording is not the recording: node {first_difference:?}, lengths {} and {}",
        rec.tape.nodes.len(),
        whole.tape.nodes.len()
    );
    let nodes = &rec.tape.nodes;
    let mut live = vec![false; nodes.len()];
    for o in &rec.outputs {
        live[o.1 as usize] = true;
    }
    for id in (0..nodes.len()).rev() {
        if live[id] {
            match nodes[id] {
                Op::Un(_, a) | Op::Powi(a, _) => live[a as usize] = true,
                Op::Bin(_, a, b) => {
                    live[a as usize] = true;
                    live[b as usize] = true;
                }
                _ => {}
            }
        }
    }
    let mut kinds: BTreeMap<String, [usize; 3]> = BTreeMap::new();
    for (id, op) in nodes.iter().enumerate() {
        if !live[id] {
            continue;
        }
        let kind = match op {
            Op::Un(u, _) => format!("{u:?}"),
            Op::Bin(b, _, _) => format!("{b:?}"),
            Op::Powi(_, n) => format!("Powi({n})"),
            Op::Zero | Op::One | Op::Var(_) | Op::Const(_) => continue,
        };
        let stage = starts.iter().filter(|&&s| id >= s).count();
        kinds.entry(kind).or_default()[stage] += 1;
    }
    println!(
        "| operation | {} | {} | {} | all |",
        STAGES[0], STAGES[1], STAGES[2]
    );
    println!("|---|---|---|---|---|");
    let mut totals = [0; 3];
    for (k, n) in &kinds {
        println!(
            "| {k} | {} | {} | {} | {} |",
            n[0],
            n[1],
            n[2],
            n.iter().sum::<usize>()
        );
        for (t, x) in totals.iter_mut().zip(n) {
            *t += x;
        }
    }
    println!(
        "| all | {} | {} | {} | {} |",
        totals[0],
        totals[1],
        totals[2],
        totals.iter().sum::<usize>()
    );
    println!(
        "({} tape nodes, {} parameters, {} outputs)",
        nodes.len(),
        rec.tape.consts.len(),
        rec.outputs.len()
    );
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let v = Vehicle::from_file(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/vehicles/paper_awd.toml"
    ))?;
    let m = Model::new(
        &v,
        Options {
            evaluation: Evaluator::Generated,
            ..Options::default()
        },
    );
    let arg = std::env::args().nth(1);
    if arg.as_deref() == Some("ops") {
        print_ops(&m);
        return Ok(());
    }
    let (timed, bits) = (
        arg.as_deref() == Some("time"),
        arg.as_deref() == Some("bits"),
    );
    let calls = match arg {
        Some(a) if !timed && !bits => a.parse()?,
        _ => DEFAULT_CALLS,
    };
    assert!(m.uses_generated_evaluation());
    let target = TrimTarget {
        speed: SPEED_M_S,
        yaw_rate: YAW_RATE_RAD_S,
        front_split: 0.0,
    };
    let trim = solve(&m, &target)?;
    let x: [f64; 14] = std::array::from_fn(|i| {
        if i < 7 {
            trim.state.q[i]
        } else {
            trim.state.qd[i - 7]
        }
    });
    let u = trim.inputs;
    if bits {
        println!(
            "bit hash of the generated RHS at {HASHED_STATES} states: {:#018x}",
            bit_hash(&m, &x)
        );
        return Ok(());
    }
    if timed {
        let mut best = f64::INFINITY;
        for _ in 0..REPEATS {
            let t0 = Instant::now();
            for _ in 0..TIMED_CALLS {
                black_box(one_rhs(&m, black_box(&x), black_box(&u)));
            }
            best = best.min(t0.elapsed().as_secs_f64());
        }
        println!(
            "one generated RHS: {:.3} µs wall (min of {REPEATS} × {TIMED_CALLS})",
            best / TIMED_CALLS as f64 * 1e6
        );
        return Ok(());
    }
    let mut acc = 0.0;
    for _ in 0..calls {
        acc += one_rhs(&m, black_box(&x), black_box(&u))[13];
    }
    println!("{calls} right-hand sides, sum of the last q̈: {acc:e}");
    Ok(())
}
