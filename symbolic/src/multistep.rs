//! Fixed-step Adams–Bashforth across zero-order-hold control updates
//! ([`crate::sim::Stepping::AdamsBashforth`], opt-in).
//!
//! With inputs that change at every tick, an exact hold needs a step
//! boundary at every tick; at a 1 kHz tick the adaptive Dormand–Prince path
//! then spends 6 right-hand sides per millisecond although the solution is
//! smooth on that scale. An explicit multistep method of order
//! [`ORDER`] with the tick as its step needs one: f at the new state, which
//! the observation and the tire check need anyway.
//!
//! The history the method extrapolates must be f along the trajectory under
//! the *new* inputs, f(x_j, u_n), not the f(x_j, u_j) each tick evaluated.
//! The inputs enter linearly, M q̈ = F(q, q̇) + E ũ with ũ = (τ, −τwr, −τwf)
//! on (δ, θr, θf), so each entry keeps C_j = M(q_j)⁻¹ E and is corrected
//! exactly: f(x_j, u_n) = f(x_j, u_j) + (0, C_j (ũ_n − ũ_j)). The history
//! is dropped whenever the interval length changes or exceeds
//! [`MAX_INTERVAL_S`]; the simulator then runs Dormand–Prince and refills it.
//! No error control: the accuracy is that of the fixed step (test
//! `integration_speed`).

use crate::Inputs;
use crate::coords::{DELTA, N_DOF, THETA_F, THETA_R};
use crate::dynamics::solve_spd;

/// Order of the Adams–Bashforth method (and number of entries it uses) [-].
pub const ORDER: usize = 3;
/// Adams–Bashforth weights of f_n, f_{n−1}, f_{n−2} [-].
const WEIGHTS: [f64; ORDER] = [23.0 / 12.0, -16.0 / 12.0, 5.0 / 12.0];
/// Longest control interval taken as one fixed step [s]: 2 ms, twice the
/// 1 kHz tick and a fraction of the adaptive path's own step (≈ 6 ms on the
/// steady turn); longer intervals run Dormand–Prince.
pub const MAX_INTERVAL_S: f64 = 2e-3;
/// Generalized coordinates the input torques act on, in the order of ũ.
const INPUT_DOFS: [usize; 3] = [DELTA, THETA_R, THETA_F];

/// ũ: the input torques as they enter the generalized forces [N m].
pub(crate) fn input_vector(u: &Inputs) -> [f64; 3] {
    [u.tau_steer, -u.tau_rear, -u.tau_front]
}

/// f at one past state under the inputs it was evaluated with, and what
/// changes it under others.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Entry {
    pub(crate) f: [f64; 2 * N_DOF],
    /// C = M⁻¹ E, row i for q̈_i, column k for ũ_k [(m/s² or rad/s²) per N m].
    c: [[f64; 3]; N_DOF],
    u: [f64; 3],
}

impl Entry {
    /// The entry for f = `derivative` evaluated under `inputs` with mass
    /// matrix `mass`.
    pub(crate) fn new(
        derivative: &[f64; 2 * N_DOF],
        mass: &[[f64; N_DOF]; N_DOF],
        inputs: &Inputs,
    ) -> Self {
        let cols: [[f64; N_DOF]; 3] = std::array::from_fn(|k| {
            let mut e = [0.0; N_DOF];
            e[INPUT_DOFS[k]] = 1.0;
            solve_spd(mass, &e)
        });
        Entry {
            f: *derivative,
            c: std::array::from_fn(|i| [cols[0][i], cols[1][i], cols[2][i]]),
            u: input_vector(inputs),
        }
    }

    /// f(x_j, u) for other inputs `u` (ũ).
    pub(crate) fn under(&self, u: &[f64; 3]) -> [f64; 2 * N_DOF] {
        let du = [u[0] - self.u[0], u[1] - self.u[1], u[2] - self.u[2]];
        std::array::from_fn(|i| {
            if i < N_DOF {
                self.f[i]
            } else {
                let c = &self.c[i - N_DOF];
                self.f[i] + c[0] * du[0] + c[1] * du[1] + c[2] * du[2]
            }
        })
    }
}

/// The last [`ORDER`] derivatives, newest first, one interval apart.
#[derive(Debug, Clone, Default)]
pub struct History {
    entries: Vec<Entry>,
    /// Interval between consecutive entries [s].
    h: f64,
}

impl History {
    /// Forget every entry.
    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// Record f = `derivative` at the state an interval of `dt` [s] ended
    /// on, evaluated under `inputs` with mass matrix `mass`.
    pub fn push(
        &mut self,
        derivative: &[f64; 2 * N_DOF],
        mass: &[[f64; N_DOF]; N_DOF],
        inputs: &Inputs,
        dt: f64,
    ) {
        if dt.to_bits() != self.h.to_bits() || dt > MAX_INTERVAL_S {
            self.entries.clear();
            self.h = dt;
        }
        if dt > MAX_INTERVAL_S {
            return;
        }
        self.entries.insert(0, Entry::new(derivative, mass, inputs));
        self.entries.truncate(ORDER);
    }

    /// One Adams–Bashforth step of `dt` [s] from `x` (the state of the
    /// newest entry) under `inputs`, if the history is full and `dt` is its
    /// interval.
    pub fn step(&self, x: &[f64; 2 * N_DOF], inputs: &Inputs, dt: f64) -> Option<[f64; 2 * N_DOF]> {
        if self.entries.len() < ORDER || dt.to_bits() != self.h.to_bits() {
            return None;
        }
        let u = input_vector(inputs);
        let mut x1 = *x;
        for (w, e) in WEIGHTS.iter().zip(&self.entries) {
            let f = e.under(&u);
            for (xi, fi) in x1.iter_mut().zip(f) {
                *xi += dt * w * fi;
            }
        }
        Some(x1)
    }
}
