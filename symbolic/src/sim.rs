//! Time integration of the model with inputs held over each interval.

use serde::{Deserialize, Serialize};

use crate::coords::{DELTA, N_DOF, PHI, PSI, THETA_F, THETA_R, X, Y};
use crate::dynamics;
use crate::integrate::{self, Integrator, StepError};
use crate::{Inputs, Model, State};

/// How a run integrates and when it gives up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    pub integrator: Integrator,
    /// |φ| beyond which the machine has capsized [rad].
    pub capsize_roll: f64,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            integrator: Integrator::default(),
            capsize_roll: 1.2,
        }
    }
}

/// Why a run stopped early. The state before the failing interval is kept.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, thiserror::Error)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Failure {
    /// The state became non-finite.
    #[error("diverged at t = {t_s_} s", t_s_ = vehicle::fmt_value(*.t_s))]
    Diverged { t_s: f64 },
    /// |roll| passed the capsize limit.
    #[error("capsized at t = {t_s_} s (roll {roll_rad_} rad)", t_s_ = vehicle::fmt_value(*.t_s), roll_rad_ = vehicle::fmt_value(*.roll_rad))]
    Capsized { t_s: f64, roll_rad: f64 },
    /// A tire's slip left the range its law is valid for.
    #[error("lost the {wheel} tire at t = {t_s_} s (theoretical slip {sigma_})", t_s_ = vehicle::fmt_value(*.t_s), sigma_ = vehicle::fmt_value(*.sigma))]
    TireLost { t_s: f64, wheel: String, sigma: f64 },
    /// The adaptive integrator could not meet its tolerance.
    #[error("step size underflow at t = {t_s_} s", t_s_ = vehicle::fmt_value(*.t_s))]
    StepFailure { t_s: f64 },
}

impl Failure {
    /// Short status word: `diverged`, `capsized`, `tire_lost`, `step_failure`.
    pub fn status(&self) -> &'static str {
        match self {
            Failure::Diverged { .. } => "diverged",
            Failure::Capsized { .. } => "capsized",
            Failure::TireLost { .. } => "tire_lost",
            Failure::StepFailure { .. } => "step_failure",
        }
    }
}

/// Per-wheel signals of one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelSignals {
    /// Practical longitudinal slip λ [-].
    pub lambda: f64,
    /// Slip angle α [rad].
    pub alpha: f64,
    /// Camber φ* [rad].
    pub camber: f64,
    /// Total theoretical slip σ [-].
    pub sigma: f64,
    /// Longitudinal force X [N].
    pub fx: f64,
    /// Lateral force Y [N].
    pub fy: f64,
    /// Vertical load Z [N].
    pub fz: f64,
    /// Overturning moment Mx [N m].
    pub mx: f64,
    /// Aligning moment Mz [N m].
    pub mz: f64,
    /// Wheel spin rate relative to its frame θ̇ [rad/s].
    pub spin_rate: f64,
}

/// Everything observable at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Time [s].
    pub t: f64,
    /// Position of A, inertial x [m].
    pub x: f64,
    /// Position of A, inertial y [m].
    pub y: f64,
    /// Yaw ψ [rad].
    pub yaw: f64,
    /// Roll φ [rad].
    pub roll: f64,
    /// Steer δ [rad].
    pub steer: f64,
    /// Horizontal speed of A [m/s].
    pub speed: f64,
    /// Forward velocity of A in Σ1 [m/s].
    pub u: f64,
    /// Lateral velocity of A in Σ1 [m/s].
    pub v: f64,
    /// Yaw rate ψ̇ [rad/s].
    pub yaw_rate: f64,
    /// Roll rate φ̇ [rad/s].
    pub roll_rate: f64,
    /// Steer rate δ̇ [rad/s].
    pub steer_rate: f64,
    pub rear: WheelSignals,
    pub front: WheelSignals,
    /// Power delivered by the two drive torques [W].
    pub drive_power: f64,
}

/// A model being integrated: the mutable counterpart of [`Model`].
#[derive(Debug, Clone)]
pub struct Simulator<'m> {
    model: &'m Model,
    config: SimConfig,
    state: State,
    t: f64,
    inputs: Inputs,
    /// Step size carried between intervals by the adaptive integrator [s].
    h: f64,
}

fn flatten(s: &State) -> [f64; 2 * N_DOF] {
    std::array::from_fn(|i| if i < N_DOF { s.q[i] } else { s.qd[i - N_DOF] })
}

fn unflatten(x: &[f64; 2 * N_DOF]) -> State {
    State {
        q: std::array::from_fn(|i| x[i]),
        qd: std::array::from_fn(|i| x[N_DOF + i]),
    }
}

impl<'m> Simulator<'m> {
    /// Start at `initial`, time zero.
    pub fn new(model: &'m Model, initial: State, config: SimConfig) -> Self {
        Self {
            model,
            config,
            state: initial,
            t: 0.0,
            inputs: Inputs::default(),
            h: 0.0,
        }
    }
    /// The model being integrated.
    pub fn model(&self) -> &'m Model {
        self.model
    }
    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }
    /// Current state.
    pub fn state(&self) -> &State {
        &self.state
    }
    /// Inputs of the last interval.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }
    /// Integrate over `dt` [s] with `inputs` held constant. On failure the
    /// state stays at the start of the interval.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), Failure> {
        let model = self.model;
        let mut f = |x: &[f64; 2 * N_DOF]| dynamics::state_derivative(model, x, inputs);
        let x0 = flatten(&self.state);
        let mut h = self.h;
        let x1 = integrate::advance(&self.config.integrator, &mut f, &x0, self.t, dt, &mut h)
            .map_err(|e| match e {
                StepError::NonFinite { t } => Failure::Diverged { t_s: t },
                StepError::StepUnderflow { t } => Failure::StepFailure { t_s: t },
            })?;
        let t1 = self.t + dt;
        let next = unflatten(&x1);
        if !x1.iter().all(|v| v.is_finite()) {
            return Err(Failure::Diverged { t_s: t1 });
        }
        let roll = next.q[PHI];
        if roll.abs() > self.config.capsize_roll {
            return Err(Failure::Capsized {
                t_s: t1,
                roll_rad: roll,
            });
        }
        if model.options().tires {
            let obs = observe(model, t1, &next, inputs);
            for (name, w, limit) in [
                ("rear", &obs.rear, model.vehicle().tires.rear.slip_limit),
                ("front", &obs.front, model.vehicle().tires.front.slip_limit),
            ] {
                let sigma = w.sigma;
                let within = sigma <= limit && w.lambda > -1.0;
                if !within {
                    return Err(Failure::TireLost {
                        t_s: t1,
                        wheel: name.to_string(),
                        sigma,
                    });
                }
            }
        }
        self.state = next;
        self.t = t1;
        self.h = h;
        self.inputs = *inputs;
        Ok(())
    }
    /// Signals of the current state under the last inputs.
    pub fn observe(&self) -> Observation {
        observe(self.model, self.t, &self.state, &self.inputs)
    }
}

/// Signals of a state under inputs at time `t` [s].
pub fn observe(model: &Model, t: f64, state: &State, inputs: &Inputs) -> Observation {
    let ev = dynamics::evaluate(model, &state.q, &state.qd);
    let (_, c) = dynamics::generalized_forces(model, &state.q, &state.qd, &ev, inputs);
    let wheel = |k: usize, spin: f64| {
        let f = &c[k].forces;
        WheelSignals {
            lambda: c[k].slip.lambda,
            alpha: c[k].slip.alpha,
            camber: c[k].slip.camber,
            sigma: f.sigma,
            fx: f.x,
            fy: f.y,
            fz: c[k].load,
            mx: f.mx,
            mz: f.mz,
            spin_rate: spin,
        }
    };
    let (q, qd) = (&state.q, &state.qd);
    let va = ev.rates.v_a;
    Observation {
        t,
        x: q[X],
        y: q[Y],
        yaw: q[PSI],
        roll: q[PHI],
        steer: q[DELTA],
        speed: va[0].hypot(va[1]),
        u: va[0],
        v: va[1],
        yaw_rate: qd[PSI],
        roll_rate: qd[PHI],
        steer_rate: qd[DELTA],
        rear: wheel(0, qd[THETA_R]),
        front: wheel(1, qd[THETA_F]),
        drive_power: -inputs.tau_rear * qd[THETA_R] - inputs.tau_front * qd[THETA_F],
    }
}
