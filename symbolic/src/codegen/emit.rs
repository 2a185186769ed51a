//! The emitter: a [`Recording`] as straight-line Rust, split into parts of
//! at most [`PART_LINES`] statements so that no generated file is long.
//!
//! A recording becomes a folder: `mod.rs` (the entry point `evaluate`, which
//! calls the parts in order), `sizes.rs` (signature and counts, the only
//! thing the parts name besides the output type) and `part1.rs`, `part2.rs`,
//! … (the statements in `calls_first` order). A value a later part uses lives in the
//! carry array `c` (slots numbered by node order); every other value is a
//! local `let`. Each output is written in the part that computes it (outputs
//! that are literals, inputs or parameters in the last part). The parts are
//! `#[inline(always)]`, so the compiler sees the one straight line of before
//! and keeps the carry array in registers or on the stack as it likes.
//! `evaluate` runs that line compiled for AVX where the processor has it
//! (runtime detection; the VEX three-operand forms save the register copies
//! of SSE2, about 14 % of the instructions of the RHS) and for the baseline
//! target elsewhere: the same IEEE operations in the same order, so the same
//! bits.

use std::fmt::Write;

use super::expr::{Op, Recording, Un};

/// Most statements (definitions plus output assignments) of one part file
/// [-]; with the file's header a part stays well under 600 lines.
pub const PART_LINES: usize = 520;

/// The parent-module keyword the parts' `use` names (kept out of this
/// file's own paths, which the import-cycle check reads).
const SUPER: &str = "super";

/// One file of the emitted folder: its name inside the folder and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct File {
    /// File name inside the folder (`mod.rs`, `sizes.rs`, `part1.rs`, …).
    pub name: String,
    /// The file's full Rust source.
    pub text: String,
}

/// One statement: the nodes it defines (two for a `sin_cos`), the node whose
/// expression it evaluates and the outputs written right after it.
struct Stmt {
    defs: Vec<u32>,
    node: u32,
    outputs: Vec<usize>,
}

/// The folder for a recording: `evaluate(k, x, out)` writing every output
/// into `out: &mut {out_type}`, with the signature and the parameter, input
/// and carry counts as constants. `regenerate` is the command named in each
/// file's header.
pub fn emit(rec: &Recording, out_type: &str, what: &str, regenerate: &str) -> Vec<File> {
    let nodes = &rec.tape.nodes;
    let outputs = &rec.outputs;
    let live = live_nodes(nodes, outputs);
    // sin and cos of one operand, both live, are one sin_cos call.
    let mut cos_of = std::collections::HashMap::new();
    for (id, op) in nodes.iter().enumerate() {
        if let Op::Un(Un::Cos, a) = *op
            && live[id]
        {
            cos_of.insert(a, id as u32);
        }
    }
    // Statements, libm calls first; temporaries numbered as they are defined.
    let mut temp = vec![None::<usize>; nodes.len()];
    let mut stmts = Vec::new();
    let mut stmt_of = vec![usize::MAX; nodes.len()];
    let mut temps = 0usize;
    for id in calls_first(nodes, &live) {
        let op = &nodes[id];
        if leaf(op).is_some() || !live[id] || temp[id].is_some() {
            continue;
        }
        let mut defs = vec![id as u32];
        if let Op::Un(Un::Sin, a) = *op
            && let Some(&c) = cos_of.get(&a)
            && c as usize > id
        {
            defs.push(c);
        }
        for &d in &defs {
            temp[d as usize] = Some(temps);
            stmt_of[d as usize] = stmts.len();
            temps += 1;
        }
        stmts.push(Stmt {
            defs,
            node: id as u32,
            outputs: Vec::new(),
        });
    }
    // Each output right after the statement that computes it; literal,
    // input and parameter outputs at the very end.
    let mut tail = Vec::new();
    for (i, o) in outputs.iter().enumerate() {
        match stmt_of[o.1 as usize] {
            usize::MAX => tail.push(i),
            s => stmts[s].outputs.push(i),
        }
    }
    // Parts: consecutive statements, at most PART_LINES lines each.
    let mut part_of_stmt = Vec::with_capacity(stmts.len());
    let (mut part, mut lines) = (0usize, 0usize);
    for s in &stmts {
        let n = 1 + s.outputs.len();
        if lines > 0 && lines + n > PART_LINES {
            part += 1;
            lines = 0;
        }
        part_of_stmt.push(part);
        lines += n;
    }
    if lines > 0 && lines + tail.len() > PART_LINES {
        part += 1;
    }
    let n_parts = part + 1;
    // A value used by a later part is carried; so is its sin_cos partner.
    let part_of = |id: u32| part_of_stmt[stmt_of[id as usize]];
    let mut carried = vec![false; nodes.len()];
    for (s, st) in stmts.iter().enumerate() {
        for a in operands(&nodes[st.node as usize]) {
            if temp[a as usize].is_some() && part_of(a) < part_of_stmt[s] {
                carried[a as usize] = true;
            }
        }
    }
    for st in &stmts {
        if st.defs.iter().any(|&d| carried[d as usize]) {
            for &d in &st.defs {
                carried[d as usize] = true;
            }
        }
    }
    let mut n_carried = 0usize;
    let mut name = vec![String::new(); nodes.len()];
    for (id, op) in nodes.iter().enumerate() {
        name[id] = match (leaf(op), temp[id]) {
            (Some(l), _) => l,
            (None, Some(_)) if carried[id] => {
                n_carried += 1;
                format!("c[{}]", n_carried - 1)
            }
            (None, Some(t)) => format!("v{t}"),
            (None, None) => String::new(),
        };
    }
    // The parts' bodies.
    let mut bodies = vec![String::new(); n_parts];
    for (s, st) in stmts.iter().enumerate() {
        let body = &mut bodies[part_of_stmt[s]];
        let op = &nodes[st.node as usize];
        let bind = if carried[st.node as usize] {
            ""
        } else {
            "let "
        };
        if let [sin, cos] = st.defs[..] {
            let Op::Un(_, a) = *op else { unreachable!() };
            let _ = writeln!(
                body,
                "    {bind}({}, {}) = {}.sin_cos();",
                name[sin as usize], name[cos as usize], name[a as usize]
            );
        } else {
            let _ = writeln!(
                body,
                "    {bind}{} = {};",
                name[st.node as usize],
                expression(op, &name)
            );
        }
        for &i in &st.outputs {
            let (place, id) = &outputs[i];
            let _ = writeln!(body, "    out.{place} = {};", name[*id as usize]);
        }
    }
    for &i in &tail {
        let (place, id) = &outputs[i];
        let _ = writeln!(
            bodies[n_parts - 1],
            "    out.{place} = {};",
            name[*id as usize]
        );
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
    let header = format!(
        "// @generated by {regenerate} (symbolic/src/codegen) — do not edit.\n\
         //\n\
         // {what}\n"
    );
    let mut files = Vec::new();
    // mod.rs: the parts in order.
    let mut text = format!(
        "{header}\
         // {temps} operations, {} parameters, {} outputs, in {n_parts} parts \
         ({n_carried} values carried between them).\n\
         \n",
        rec.tape.consts.len(),
        outputs.len(),
    );
    for p in part_names(n_parts) {
        let _ = writeln!(text, "mod {p};");
    }
    let _ = write!(
        text,
        "pub mod sizes;\n\
         \n\
         use {out_path};\n\
         pub use sizes::{{N_CARRIED, N_INPUTS, N_PARAMS, SIGNATURE}};\n\
         \n\
         /// Every output at the inputs `x` with parameters `k`. On an x86-64\n\
         /// processor with AVX, by the same statements compiled for AVX: the same\n\
         /// IEEE operations in the same order (Rust fuses no multiply-add), so the\n\
         /// same bits, with fewer register copies.\n\
         pub fn evaluate(k: &[f64; N_PARAMS], x: &[f64; N_INPUTS], out: &mut {out_name}) {{\n\
         \x20   #[cfg(target_arch = \"x86_64\")]\n\
         \x20   if std::arch::is_x86_feature_detected!(\"avx\") {{\n\
         \x20       // SAFETY: the processor has AVX, the one requirement of `with_avx`.\n\
         \x20       unsafe {{ with_avx(k, x, out) }};\n\
         \x20       return;\n\
         \x20   }}\n\
         \x20   parts(k, x, out);\n\
         }}\n\
         \n\
         /// [`parts`] compiled for AVX.\n\
         #[cfg(target_arch = \"x86_64\")]\n\
         #[target_feature(enable = \"avx\")]\n\
         fn with_avx(k: &[f64; N_PARAMS], x: &[f64; N_INPUTS], out: &mut {out_name}) {{\n\
         \x20   parts(k, x, out);\n\
         }}\n\
         \n\
         /// The parts in order, inlined into each caller.\n\
         #[inline(always)]\n\
         fn parts(k: &[f64; N_PARAMS], x: &[f64; N_INPUTS], out: &mut {out_name}) {{\n\
         \x20   let mut c = [0.0; N_CARRIED];\n"
    );
    for p in part_names(n_parts) {
        let _ = writeln!(text, "    {p}::evaluate(k, x, &mut c, out);");
    }
    text.push_str("}\n");
    files.push(File {
        name: "mod.rs".into(),
        text,
    });
    files.push(File {
        name: "sizes.rs".into(),
        text: format!(
            "{header}\
             \n\
             /// Structure hash of the recording this folder was generated from (all\n\
             /// its outputs).\n\
             pub const SIGNATURE: u64 = {:#018x};\n\
             /// Number of parameters `k`.\n\
             pub const N_PARAMS: usize = {};\n\
             /// Number of inputs `x`.\n\
             pub const N_INPUTS: usize = {n_inputs};\n\
             /// Number of values one part computes for a later one.\n\
             pub const N_CARRIED: usize = {n_carried};\n",
            rec.signature(),
            rec.tape.consts.len(),
        ),
    });
    for (p, (pname, body)) in part_names(n_parts).zip(&bodies).enumerate() {
        files.push(File {
            name: format!("{pname}.rs"),
            text: format!(
                "{header}\
                 // Part {} of {n_parts}.\n\
                 \n\
                 use {parent}::sizes::{{N_CARRIED, N_INPUTS, N_PARAMS}};\n\
                 use {out_path};\n\
                 \n\
                 /// Part {} of the evaluation: reads `c` from the parts before, writes it\n\
                 /// for the parts after.\n\
                 #[rustfmt::skip]\n\
                 #[inline(always)]\n\
                 #[allow(unused_variables, clippy::all, clippy::pedantic)]\n\
                 pub(super) fn evaluate(k: &[f64; N_PARAMS], x: &[f64; N_INPUTS], c: &mut [f64; N_CARRIED], out: &mut {out_name}) {{\n\
                 {body}}}\n",
                p + 1,
                p + 1,
                parent = SUPER,
            ),
        });
    }
    files
}

/// Names of the part modules, in order; numbered with as many digits as
/// the last one (`part01` … `part11`), so that their alphabetical order,
/// which rustfmt gives the `mod` lines, is the order of evaluation.
fn part_names(n: usize) -> impl Iterator<Item = String> {
    let width = n.to_string().len();
    (1..=n).map(move |p| format!("part{p:0width$}"))
}

/// Whether a node is a call into libm (which clobbers every vector
/// register).
fn is_call(op: &Op) -> bool {
    use super::expr::Bin;
    match *op {
        Op::Un(u, _) => !matches!(u, Un::Neg | Un::Abs | Un::Sqrt | Un::Recip | Un::Signum),
        Op::Bin(b, _, _) => matches!(b, Bin::Atan2 | Bin::Powf | Bin::Log | Bin::Rem),
        _ => false,
    }
}

/// The nodes in an evaluation order that makes the libm calls early: the
/// calls and everything they depend on, in tape order, then the rest in
/// tape order. Values live across a call are spilled; computed after the
/// last call, the bulk of the arithmetic keeps its registers.
fn calls_first(nodes: &[Op], live: &[bool]) -> Vec<usize> {
    let mut before = vec![false; nodes.len()];
    for id in (0..nodes.len()).rev() {
        if live[id] && (before[id] || is_call(&nodes[id])) {
            before[id] = true;
            for a in operands(&nodes[id]) {
                before[a as usize] = true;
            }
        }
    }
    let first = (0..nodes.len()).filter(|&id| before[id]);
    first
        .chain((0..nodes.len()).filter(|&id| !before[id]))
        .collect()
}

/// Nodes the outputs depend on.
fn live_nodes(nodes: &[Op], outputs: &[(String, u32)]) -> Vec<bool> {
    let mut live = vec![false; nodes.len()];
    for o in outputs {
        live[o.1 as usize] = true;
    }
    for id in (0..nodes.len()).rev() {
        if live[id] {
            for a in operands(&nodes[id]) {
                live[a as usize] = true;
            }
        }
    }
    live
}

/// The operand ids of a node.
fn operands(op: &Op) -> Vec<u32> {
    match *op {
        Op::Un(_, a) | Op::Powi(a, _) => vec![a],
        Op::Bin(_, a, b) => vec![a, b],
        Op::Zero | Op::One | Op::Var(_) | Op::Const(_) => Vec::new(),
    }
}

/// The right-hand side of an operation node, on its operands' names.
fn expression(op: &Op, name: &[String]) -> String {
    use super::expr::Bin::*;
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
