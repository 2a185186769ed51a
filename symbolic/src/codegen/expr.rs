//! An expression scalar: every arithmetic operation on an [`Expr`] appends a
//! node to a thread-local tape (in the spirit of Drake's `Expression` and
//! CasADi's `SX`), so running the scalar-generic kinematics and energies once
//! with `Expr` records them as a graph.
//!
//! The tape is hash-consed: a node equal to an existing one (same operation,
//! same operands) is that node, which eliminates common subexpressions as
//! they are recorded; commutative operands are put in a canonical order, and
//! the identities x + 0, x · 1, x · 0, x − x, −(−x) and operations on
//! constants are folded. Every node also carries its value at the recording
//! point, so comparisons behave as for `f64`.
//!
//! Constants other than 0 and 1 become parameters `k[i]` of the generated
//! code (numbered by first appearance), so one generated function serves
//! every vehicle whose recording has the same structure; the tape's
//! [`Tape::signature`] is that structure.

use std::cell::RefCell;
use std::collections::HashMap;

/// Unary operations, named as the `f64` methods they emit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Un {
    /// −x (emitted as a prefix minus).
    Neg,
    /// |x|.
    Abs,
    /// Sign of x as `f64::signum`: 1 for +0, −1 for −0, NaN for NaN.
    Signum,
    /// 1/x.
    Recip,
    /// √x.
    Sqrt,
    /// ∛x.
    Cbrt,
    /// eˣ.
    Exp,
    /// 2ˣ.
    Exp2,
    /// eˣ − 1, accurate near x = 0.
    ExpM1,
    /// Natural logarithm ln x.
    Ln,
    /// ln(1 + x), accurate near x = 0.
    Ln1p,
    /// Base-2 logarithm log₂ x.
    Log2,
    /// Base-10 logarithm log₁₀ x.
    Log10,
    /// sin x (x in radians).
    Sin,
    /// cos x (x in radians).
    Cos,
    /// tan x (x in radians).
    Tan,
    /// Arcsine, in [−π/2, π/2] [rad].
    Asin,
    /// Arccosine, in [0, π] [rad].
    Acos,
    /// Arctangent, in (−π/2, π/2) [rad].
    Atan,
    /// Hyperbolic sine.
    Sinh,
    /// Hyperbolic cosine.
    Cosh,
    /// Hyperbolic tangent.
    Tanh,
    /// Inverse hyperbolic sine.
    Asinh,
    /// Inverse hyperbolic cosine.
    Acosh,
    /// Inverse hyperbolic tangent.
    Atanh,
}

impl Un {
    /// The operation on an `f64`.
    pub fn eval(self, x: f64) -> f64 {
        use Un::*;
        match self {
            Neg => -x,
            Abs => x.abs(),
            Signum => x.signum(),
            Recip => x.recip(),
            Sqrt => x.sqrt(),
            Cbrt => x.cbrt(),
            Exp => x.exp(),
            Exp2 => x.exp2(),
            ExpM1 => x.exp_m1(),
            Ln => x.ln(),
            Ln1p => x.ln_1p(),
            Log2 => x.log2(),
            Log10 => x.log10(),
            Sin => x.sin(),
            Cos => x.cos(),
            Tan => x.tan(),
            Asin => x.asin(),
            Acos => x.acos(),
            Atan => x.atan(),
            Sinh => x.sinh(),
            Cosh => x.cosh(),
            Tanh => x.tanh(),
            Asinh => x.asinh(),
            Acosh => x.acosh(),
            Atanh => x.atanh(),
        }
    }

    /// The `f64` method name (`Neg` is emitted as a prefix minus).
    pub fn method(self) -> &'static str {
        use Un::*;
        match self {
            Neg => "neg",
            Abs => "abs",
            Signum => "signum",
            Recip => "recip",
            Sqrt => "sqrt",
            Cbrt => "cbrt",
            Exp => "exp",
            Exp2 => "exp2",
            ExpM1 => "exp_m1",
            Ln => "ln",
            Ln1p => "ln_1p",
            Log2 => "log2",
            Log10 => "log10",
            Sin => "sin",
            Cos => "cos",
            Tan => "tan",
            Asin => "asin",
            Acos => "acos",
            Atan => "atan",
            Sinh => "sinh",
            Cosh => "cosh",
            Tanh => "tanh",
            Asinh => "asinh",
            Acosh => "acosh",
            Atanh => "atanh",
        }
    }
}

/// Binary operations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Bin {
    /// a + b.
    Add,
    /// a − b.
    Sub,
    /// a · b.
    Mul,
    /// a / b.
    Div,
    /// a % b: the remainder of truncated division, with the sign of a.
    Rem,
    /// `a.atan2(b)`: the four-quadrant angle of the point (b, a), in [−π, π] [rad].
    Atan2,
    /// a raised to the real power b.
    Powf,
    /// `a.log(b)`: the logarithm of a in base b.
    Log,
}

impl Bin {
    /// The operation on `f64`s.
    pub fn eval(self, a: f64, b: f64) -> f64 {
        match self {
            Bin::Add => a + b,
            Bin::Sub => a - b,
            Bin::Mul => a * b,
            Bin::Div => a / b,
            Bin::Rem => a % b,
            Bin::Atan2 => a.atan2(b),
            Bin::Powf => a.powf(b),
            Bin::Log => a.log(b),
        }
    }
}

/// One node of the tape; operands are node ids (always smaller than the
/// node's own id, so the tape is in evaluation order).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Op {
    /// The literal 0.
    Zero,
    /// The literal 1.
    One,
    /// Input `i` of the recording.
    Var(u32),
    /// Parameter `k[i]`.
    Const(u32),
    /// A unary operation on a node.
    Un(Un, u32),
    /// A binary operation on two nodes (a, b), in that order.
    Bin(Bin, u32, u32),
    /// A node raised to an integer power (`f64::powi`).
    Powi(u32, i32),
}

/// Id of the `Zero` node, present in every tape.
pub const ZERO: u32 = 0;
/// Id of the `One` node.
pub const ONE: u32 = 1;

/// The recorded graph.
#[derive(Debug, Clone, Default)]
pub struct Tape {
    /// Nodes in evaluation order.
    pub nodes: Vec<Op>,
    /// Values of the parameters `k[i]` at recording.
    pub consts: Vec<f64>,
    index: HashMap<Op, u32>,
    const_index: HashMap<u64, u32>,
}

impl Tape {
    fn new() -> Self {
        let mut t = Self::default();
        t.push(Op::Zero);
        t.push(Op::One);
        t
    }

    fn push(&mut self, op: Op) -> u32 {
        if let Some(&id) = self.index.get(&op) {
            return id;
        }
        let id = self.nodes.len() as u32;
        self.nodes.push(op);
        self.index.insert(op, id);
        id
    }

    fn is_const(&self, id: u32) -> bool {
        matches!(self.nodes[id as usize], Op::Zero | Op::One | Op::Const(_))
    }

    /// FNV-1a hash of the structure (operations and operands, not the
    /// parameter values) and of the given output ids.
    pub fn signature(&self, outputs: &[u32]) -> u64 {
        let mut h = Fnv::new();
        for op in &self.nodes {
            match *op {
                Op::Zero => h.word(0),
                Op::One => h.word(1),
                Op::Var(i) => h.words(&[2, i as u64]),
                Op::Const(i) => h.words(&[3, i as u64]),
                Op::Un(u, a) => h.words(&[4, u as u64, a as u64]),
                Op::Bin(b, x, y) => h.words(&[5, b as u64, x as u64, y as u64]),
                Op::Powi(a, n) => h.words(&[6, a as u64, n as u32 as u64]),
            }
        }
        h.word(u64::MAX);
        for &o in outputs {
            h.word(o as u64);
        }
        h.0
    }
}

/// One recording: the tape and, for every scalar of the evaluation, its
/// place name and node.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The recorded graph.
    pub tape: Tape,
    /// Every output scalar: its place in the output struct (e.g.
    /// `mass[0][1]`, as written after `out.`) and its node.
    pub outputs: Vec<(String, u32)>,
}

impl Recording {
    /// Structure hash of the tape and its outputs.
    pub fn signature(&self) -> u64 {
        let ids: Vec<u32> = self.outputs.iter().map(|o| o.1).collect();
        self.tape.signature(&ids)
    }
}

/// 64-bit FNV-1a (stable across platforms and compiler versions).
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn words(&mut self, ws: &[u64]) {
        for &w in ws {
            self.word(w);
        }
    }
}

thread_local! {
    static TAPE: RefCell<Tape> = RefCell::new(Tape::new());
}

/// Start a fresh recording on this thread.
pub fn reset() {
    TAPE.with(|t| *t.borrow_mut() = Tape::new());
}

/// End the recording: the tape, leaving a fresh one in its place.
pub fn take() -> Tape {
    TAPE.with(|t| std::mem::replace(&mut *t.borrow_mut(), Tape::new()))
}

/// Number of nodes recorded so far on this thread (the id the next new
/// node gets).
pub fn len() -> usize {
    TAPE.with(|t| t.borrow().nodes.len())
}

fn with<R>(f: impl FnOnce(&mut Tape) -> R) -> R {
    TAPE.with(|t| f(&mut t.borrow_mut()))
}

/// A recorded scalar: its node on this thread's tape and its value.
#[derive(Debug, Clone, Copy)]
pub struct Expr {
    /// Node id on this thread's tape.
    pub id: u32,
    /// Value at the recording point (same unit as the quantity it stands for).
    pub val: f64,
}

impl Expr {
    /// Input `i` of the recording, with value `val` at the recording point.
    pub fn var(i: u32, val: f64) -> Self {
        Self {
            id: with(|t| t.push(Op::Var(i))),
            val,
        }
    }

    /// A constant: the literal 0 or 1, otherwise a parameter `k[i]`.
    pub fn konst(val: f64) -> Self {
        let id = if val == 0.0 {
            ZERO
        } else if val == 1.0 {
            ONE
        } else {
            with(|t| {
                let bits = val.to_bits();
                let k = match t.const_index.get(&bits) {
                    Some(&k) => k,
                    None => {
                        let k = t.consts.len() as u32;
                        t.consts.push(val);
                        t.const_index.insert(bits, k);
                        k
                    }
                };
                t.push(Op::Const(k))
            })
        };
        Self { id, val }
    }

    /// `op(self)`, recorded (folded on a constant, −(−x) = x).
    pub fn unary(self, op: Un) -> Self {
        let val = op.eval(self.val);
        let folded = with(|t| {
            if t.is_const(self.id) {
                return None;
            }
            if let (Un::Neg, Op::Un(Un::Neg, inner)) = (op, t.nodes[self.id as usize]) {
                return Some(inner);
            }
            Some(t.push(Op::Un(op, self.id)))
        });
        match folded {
            Some(id) => Self { id, val },
            None => Self::konst(val),
        }
    }

    /// `self op other`, recorded (identities and constants folded,
    /// commutative operands ordered).
    pub fn binary(self, op: Bin, other: Self) -> Self {
        let val = op.eval(self.val, other.val);
        let (a, b) = (self.id, other.id);
        if op == Bin::Sub && a == ZERO {
            return other.unary(Un::Neg);
        }
        if let Some(r) = self.without_negation(op, other) {
            return r;
        }
        let folded = with(|t| {
            if t.is_const(a) && t.is_const(b) {
                return None;
            }
            let id = match op {
                Bin::Add if a == ZERO => b,
                Bin::Add if b == ZERO => a,
                Bin::Sub if b == ZERO => a,
                Bin::Sub if a == b => ZERO,
                Bin::Mul if a == ZERO || b == ZERO => ZERO,
                Bin::Mul if a == ONE => b,
                Bin::Mul if b == ONE => a,
                Bin::Div if a == ZERO => ZERO,
                Bin::Div if b == ONE => a,
                Bin::Add | Bin::Mul => t.push(Op::Bin(op, a.min(b), a.max(b))),
                _ => t.push(Op::Bin(op, a, b)),
            };
            Some(id)
        });
        match folded {
            // A node folded to the literal 0 has the value 0 (not, say,
            // 0 · inf at the recording point).
            Some(ZERO) => Self::zero_literal(),
            Some(id) => Self { id, val },
            None => Self::konst(val),
        }
    }

    /// `self op other` with a negated operand −y taken out of it, by
    /// identities that hold bit for bit in IEEE arithmetic (x − y is defined
    /// as x + (−y), and rounding is symmetric about zero):
    /// x + (−y) = x − y, (−x) + y = y − x, x − (−y) = x + y,
    /// (−x)·(−y) = x·y, (−x)·y = −(x·y), x·(−y) = −(x·y), and the same for
    /// the quotient. The negation node becomes dead where it had no other
    /// use, and a negation moved out of a product can be absorbed by the sum
    /// it enters. `None` when no operand is a negation.
    fn without_negation(self, op: Bin, other: Self) -> Option<Self> {
        let negated = |e: Self| match with(|t| t.nodes[e.id as usize]) {
            Op::Un(Un::Neg, inner) => Some(Self {
                id: inner,
                val: -e.val,
            }),
            _ => None,
        };
        let (x, y) = (negated(self), negated(other));
        Some(match (op, x, y) {
            (Bin::Add, _, Some(y)) => self.binary(Bin::Sub, y),
            (Bin::Add, Some(x), None) => other.binary(Bin::Sub, x),
            (Bin::Sub, _, Some(y)) => self.binary(Bin::Add, y),
            (Bin::Mul | Bin::Div, Some(x), Some(y)) => x.binary(op, y),
            (Bin::Mul | Bin::Div, Some(x), None) => x.binary(op, other).unary(Un::Neg),
            (Bin::Mul | Bin::Div, None, Some(y)) => self.binary(op, y).unary(Un::Neg),
            _ => return None,
        })
    }

    fn zero_literal() -> Self {
        Self { id: ZERO, val: 0.0 }
    }

    /// `self^n`, recorded.
    pub fn powi_expr(self, n: i32) -> Self {
        match n {
            0 => Self::konst(1.0),
            1 => self,
            _ => {
                let val = self.val.powi(n);
                let id = with(|t| (!t.is_const(self.id)).then(|| t.push(Op::Powi(self.id, n))));
                match id {
                    Some(id) => Self { id, val },
                    None => Self::konst(val),
                }
            }
        }
    }
}
