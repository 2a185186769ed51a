//! Closed-form equations of motion, generated: the scalar-generic
//! [`crate::dynamics::evaluate_ad`] (T, V, their dual-number derivatives, M,
//! the Lagrangian terms and the contact kinematics) is run once with the
//! expression scalar [`expr::Expr`], which records it as a hash-consed
//! graph (common subexpressions merged as they appear), and the graph is
//! emitted as straight-line Rust ([`emit`]) into `src/generated/`.
//!
//! The derivatives are the forward-mode dual numbers of the AD path run on
//! the tape, so the generated code performs the AD path's own floating-point
//! operations, minus the ones folded away (x·0, x·1, x + 0, repeated
//! subexpressions). The vehicle's numbers are not baked in: every constant
//! other than 0 and 1 is a parameter `k[i]`, and [`params`] records the
//! model at hand and hands out its constants when its structure (the tape's
//! signature) is the one the file was generated from; otherwise the AD path
//! runs.
//!
//! The right-hand side the simulator integrates is recorded whole the same
//! way ([`record_rhs`]: with the tire law, the drag and the Cholesky solve
//! of M q̈ = f) into `generated/thin_rhs.rs`.
//!
//! `cargo test -p symbolic --test generated` regenerates the files and fails
//! on any difference (`AWD_REGENERATE=1` writes them).

pub mod expr;
pub mod fields;
pub mod scalar;

use std::fmt::Write;

use crate::coords::N_DOF;
use crate::dynamics::{evaluate_ad, rhs_with_input_forces};
use crate::generated::{thin, thin_rhs};
use crate::model::{FrontContact, Model, TireShape};
use expr::{Expr, Op, Tape, Un};

/// One recording: the tape and, for every scalar of the evaluation, its
/// place name and node.
#[derive(Debug, Clone)]
pub struct Recording {
    pub tape: Tape,
    pub outputs: Vec<(String, u32)>,
}

impl Recording {
    /// Structure hash of the tape and its outputs.
    pub fn signature(&self) -> u64 {
        let ids: Vec<u32> = self.outputs.iter().map(|o| o.1).collect();
        self.tape.signature(&ids)
    }
}

/// Record the evaluation of model `m` with the inputs q (ids 0..7) and q̇
/// (ids 7..14). The recording point q = q̇ = 0 only sets the values the
/// nodes carry; the thin-disc kinematics has no branch on them.
pub fn record(m: &Model) -> Recording {
    expr::reset();
    let x = inputs::<{ 2 * N_DOF }>();
    let (q, qd) = (part(&x, 0), part(&x, 1));
    let ev = evaluate_ad(m, &q, &qd);
    let mut outputs = Vec::new();
    fields::visit(&ev, &mut |name, e: Expr| outputs.push((name, e.id)));
    Recording {
        tape: expr::take(),
        outputs,
    }
}

/// Record the right-hand side [`rhs_with_input_forces`] of model `m`
/// (evaluation, tire and drag forces, Cholesky solve) with the inputs q,
/// q̇ and the inputs' generalized forces (ids 0..7, 7..14, 14..21).
pub fn record_rhs(m: &Model) -> Recording {
    expr::reset();
    let x = inputs::<{ 3 * N_DOF }>();
    let r = rhs_with_input_forces(m, &part(&x, 0), &part(&x, 1), &part(&x, 2));
    let mut outputs = Vec::new();
    fields::visit_rhs(&r, &mut |name, e: Expr| outputs.push((name, e.id)));
    Recording {
        tape: expr::take(),
        outputs,
    }
}

/// N recording inputs `x[i]`.
fn inputs<const N: usize>() -> [Expr; N] {
    std::array::from_fn(|i| Expr::var(i as u32, 0.0))
}

/// The `j`-th block of N_DOF inputs.
fn part<const N: usize>(x: &[Expr; N], j: usize) -> [Expr; N_DOF] {
    std::array::from_fn(|i| x[j * N_DOF + i])
}

/// Whether the options are those the generated thin-disc file covers
/// (structure permitting): thin discs without the pitch constraint.
pub fn covers(m: &Model) -> bool {
    m.options.tire_shape == TireShape::Thin && m.options.front_contact == FrontContact::Free
}

/// The parameters `k` of the generated thin-disc evaluation for model `m`,
/// or `None` when its recording does not have the generated structure.
pub fn params(m: &Model) -> Option<Box<[f64; thin::N_PARAMS]>> {
    checked(covers(m).then(|| record(m))?, thin::SIGNATURE)
}

/// The parameters `k` of the generated thin-disc right-hand side for model
/// `m`, or `None` when its recording does not have the generated structure.
pub fn rhs_params(m: &Model) -> Option<Box<[f64; thin_rhs::N_PARAMS]>> {
    checked(covers(m).then(|| record_rhs(m))?, thin_rhs::SIGNATURE)
}

/// The recording's parameters if its signature is `signature`.
fn checked<const N: usize>(rec: Recording, signature: u64) -> Option<Box<[f64; N]>> {
    if rec.signature() != signature {
        return None;
    }
    let k: Box<[f64]> = rec.tape.consts.into_boxed_slice();
    k.try_into().ok()
}

/// Straight-line Rust for a recording: `pub fn evaluate(k, x, out)`
/// writing every output into `out: &mut {out_type}`, with the signature and
/// the parameter and input counts as constants. `regenerate` is the command
/// named in the file's header.
pub fn emit(rec: &Recording, out_type: &str, what: &str, regenerate: &str) -> String {
    emit_outputs(rec, &rec.outputs, out_type, what, regenerate)
}

fn emit_outputs(
    rec: &Recording,
    outputs: &[(String, u32)],
    out_type: &str,
    what: &str,
    regenerate: &str,
) -> String {
    let nodes = &rec.tape.nodes;
    // Live nodes, from the outputs back.
    let mut live = vec![false; nodes.len()];
    for o in outputs {
        live[o.1 as usize] = true;
    }
    for id in (0..nodes.len()).rev() {
        if !live[id] {
            continue;
        }
        match nodes[id] {
            Op::Un(_, a) | Op::Powi(a, _) => live[a as usize] = true,
            Op::Bin(_, a, b) => {
                live[a as usize] = true;
                live[b as usize] = true;
            }
            _ => {}
        }
    }
    // sin and cos of one operand, both live, are one sin_cos call.
    let mut cos_of = std::collections::HashMap::new();
    for (id, op) in nodes.iter().enumerate() {
        if let Op::Un(Un::Cos, a) = *op
            && live[id]
        {
            cos_of.insert(a, id);
        }
    }
    // Operand names: literals, inputs, parameters, or numbered temporaries.
    let mut name = vec![String::new(); nodes.len()];
    let mut body = String::new();
    let mut temps = 0usize;
    for (id, op) in nodes.iter().enumerate() {
        if let Some(l) = leaf(op) {
            name[id] = l;
            continue;
        }
        if !live[id] || !name[id].is_empty() {
            continue;
        }
        if let Op::Un(Un::Sin, a) = *op
            && let Some(&c) = cos_of.get(&a)
            && c > id
        {
            name[id] = format!("v{temps}");
            name[c] = format!("v{}", temps + 1);
            temps += 2;
            let _ = writeln!(
                body,
                "    let ({}, {}) = {}.sin_cos();",
                name[id], name[c], name[a as usize]
            );
            continue;
        }
        let rhs = expression(op, &name);
        name[id] = format!("v{temps}");
        temps += 1;
        let _ = writeln!(body, "    let {} = {rhs};", name[id]);
    }
    for (place, id) in outputs {
        let _ = writeln!(body, "    out.{place} = {};", name[*id as usize]);
    }
    let n_inputs = nodes
        .iter()
        .filter_map(|op| match op {
            Op::Var(i) => Some(*i as usize + 1),
            _ => None,
        })
        .max()
        .unwrap_or(0);
    let (out_path, out_name) = match out_type.rsplit_once("::") {
        Some((_, n)) => (out_type.split('<').next().unwrap_or(out_type), n),
        None => (out_type, out_type),
    };
    let mut out = String::new();
    let _ = write!(
        out,
        "// @generated by {regenerate} (symbolic/src/codegen) — do not edit.\n\
         //\n\
         // {what}\n\
         // {temps} operations, {} parameters, {} outputs.\n\
         \n\
         use {out_path};\n\
         \n\
         /// Structure hash of the recording this file was generated from (all\n\
         /// its outputs).\n\
         pub const SIGNATURE: u64 = {:#018x};\n\
         /// Number of parameters `k`.\n\
         pub const N_PARAMS: usize = {};\n\
         /// Number of inputs `x`.\n\
         pub const N_INPUTS: usize = {n_inputs};\n\
         \n\
         /// Every output at the inputs `x` with parameters `k`.\n\
         #[rustfmt::skip]\n\
         #[allow(clippy::all, clippy::pedantic)]\n\
         pub fn evaluate(k: &[f64; N_PARAMS], x: &[f64; N_INPUTS], out: &mut {out_name}) {{\n\
         {body}}}\n",
        rec.tape.consts.len(),
        outputs.len(),
        rec.signature(),
        rec.tape.consts.len(),
    );
    out
}

/// The right-hand side of an operation node, on its operands' names.
fn expression(op: &Op, name: &[String]) -> String {
    use expr::Bin::*;
    let n = |i: u32| name[i as usize].as_str();
    match *op {
        Op::Un(Un::Neg, a) => format!("-{}", n(a)),
        Op::Un(u, a) => format!("{}.{}()", n(a), u.method()),
        Op::Powi(a, p) => format!("{}.powi({p})", n(a)),
        Op::Bin(b, x, y) => match b {
            Add => format!("{} + {}", n(x), n(y)),
            Sub => format!("{} - {}", n(x), n(y)),
            Mul => format!("{} * {}", n(x), n(y)),
            Div => format!("{} / {}", n(x), n(y)),
            Rem => format!("{} % {}", n(x), n(y)),
            Atan2 => format!("{}.atan2({})", n(x), n(y)),
            Powf => format!("{}.powf({})", n(x), n(y)),
            Log => format!("{}.log({})", n(x), n(y)),
        },
        Op::Zero | Op::One | Op::Var(_) | Op::Const(_) => leaf(op).unwrap_or_default(),
    }
}

/// The name of a literal, input or parameter node.
fn leaf(op: &Op) -> Option<String> {
    match *op {
        Op::Zero => Some("0.0".to_string()),
        Op::One => Some("1.0".to_string()),
        Op::Var(i) => Some(format!("x[{i}]")),
        Op::Const(i) => Some(format!("k[{i}]")),
        _ => None,
    }
}
