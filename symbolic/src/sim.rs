//! Time integration of the model with inputs held over each interval
//! (zero-order hold).
//!
//! By default ([`Stepping::Continuous`]) a control update does not restart
//! the adaptive integrator: the step size is kept, and so is the derivative
//! at the update instant, corrected exactly for the new inputs. The inputs
//! enter the equations linearly, M q̈ = f(q, q̇) + Q_u(q̇, u), so the new
//! derivative is the old one plus M⁻¹ ΔQ_u, with M from the evaluation that
//! ended the last interval (a 7×7 Cholesky, not a new right-hand side). The
//! observation at the tick comes from that same evaluation too. Every update
//! instant is still a step boundary, so the hold stays exact.
//! [`Stepping::RestartEachInterval`] is the former path (fresh derivative and
//! fresh observation every interval), kept to measure against.
//!
//! Choice and numbers: with inputs that change at every tick (the rider's PI
//! does), every tick is a discontinuity of q̈, so an exact hold needs a step
//! boundary at every tick; Dormand–Prince then costs 6 evaluations per tick
//! instead of 9 before (7 in the integrator, 1 for the tire-slip check, 1 for
//! the run loop's observation). At ≈ 3 µs per evaluation that is ≈ 0.54 s
//! for 30 s at 1 kHz (≈ 55× real time) and the 1,000× target is out of reach
//! without changing the hold's meaning or a cheaper right-hand side (issue
//! 10, item 1); at 100 Hz the natural step (≈ 6 ms) rarely spans a tick, so
//! the run approaches the cost of one uninterrupted integration. Fixed-step
//! RK4 aligned to the tick (3 new evaluations with the carried derivative)
//! would still be ≈ 110× at 1 kHz (estimate, not measured) and gives up the
//! error control. Criterion: `cargo bench -p symbolic --bench rhs`.
//!
//! Measured (30 s steady turn, 1 kHz proportional rider, generated RHS,
//! load ≈ 1.5 on the 2-core machine): `Continuous` spends 180,001
//! evaluations on 30,000 ticks (6 per millisecond), 208 ms per run (144×
//! real time); [`Stepping::AdamsBashforth`] (opt-in) spends 30,016 (one per
//! tick), 54 ms (555×), but its 30 s trajectory is 6.6e4 integrator
//! tolerances from a 10⁴ times tighter reference where the default's is 0.07
//! (test `integration_speed`): each tick's input change kinks the trajectory
//! and the fixed-step extrapolation cannot follow the fast wheel-slip mode
//! through it. [`Stepping::ExponentialAdams`] (opt-in) integrates the
//! linear part exactly and is 554 tolerances off at 1.6× AB3's time (see
//! [`crate::exponential`]). None meets 1,000× at 1 kHz with the default
//! accuracy.

use std::borrow::Cow;
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use vehicle::friction::FrictionMap;

use crate::coords::{DELTA, N_DOF, PHI, PSI, THETA_F, THETA_R, X, Y};
use crate::divergence::non_finite_reason;
use crate::dynamics;
use crate::exponential::{ExponentialAdams, Tolerance};
pub use crate::failure::{Failure, StepLimit};
use crate::forces::{self, Contact};
use crate::integrate::{self, Carry, Integrator, StepBudget, StepError};
use crate::multistep::History;
use crate::road_friction::{FrictionModels, RoadFriction, contact_positions, friction_under};
pub use crate::signals::{Observation, WheelSignals};
use crate::{Inputs, Model, State};

/// How a run integrates and when it gives up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// Integration scheme, with its step or its tolerances.
    pub integrator: Integrator,
    /// |φ| beyond which the machine has capsized [rad].
    pub capsize_roll: f64,
    /// Smallest step and most steps of the adaptive integrator.
    #[serde(default)]
    pub budget: StepBudget,
    /// What a control update does to the integrator.
    #[serde(default)]
    pub stepping: Stepping,
}

/// What the integrator does at an interval boundary (a control update).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stepping {
    /// Keep the step size and the derivative (corrected for the new inputs);
    /// take the observation from the interval's last evaluation.
    #[default]
    Continuous,
    /// Evaluate the derivative and the observation afresh at every interval
    /// (the path before the continuous one; same step-size carry-over).
    RestartEachInterval,
    /// Opt-in: an interval of at most [`crate::multistep::MAX_INTERVAL_S`] is
    /// one fixed Adams–Bashforth step (order [`crate::multistep::ORDER`], one
    /// right-hand side per interval, no error control) once as many equal
    /// intervals have passed; otherwise as `Continuous` ([`crate::multistep`]).
    AdamsBashforth,
    /// Opt-in: an interval of at most [`crate::multistep::MAX_INTERVAL_S`] is
    /// one exponential Adams–Bashforth step (order
    /// [`crate::exponential::ORDER`], one right-hand side per interval, the
    /// linear part e^{hA} exact) when its error estimate meets the
    /// integrator's tolerance; otherwise as `Continuous`
    /// ([`crate::exponential`]).
    ExponentialAdams,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            integrator: Integrator::default(),
            capsize_roll: 1.2,
            budget: StepBudget::default(),
            stepping: Stepping::default(),
        }
    }
}

/// A model being integrated: the mutable counterpart of [`Model`].
#[derive(Debug, Clone)]
pub struct Simulator<'m> {
    /// The model, borrowed ([`Simulator::new`]) or owned ([`Simulator::owning`]).
    model: Cow<'m, Model>,
    config: SimConfig,
    state: State,
    t: f64,
    inputs: Inputs,
    /// Step size, derivative and work carried between intervals.
    carry: Carry<{ 2 * N_DOF }>,
    /// The observation of the current state under `inputs`, when known.
    observed: Option<Observation>,
    /// M(q) of the current state, when known [kg, kg m, kg m²].
    mass: Option<[[f64; N_DOF]; N_DOF]>,
    /// Past derivatives for [`Stepping::AdamsBashforth`].
    history: History,
    /// Past states, derivatives and the frozen Jacobian for [`Stepping::ExponentialAdams`].
    exponential: ExponentialAdams,
    /// The road's friction and the model on it, when the road has any.
    road: Option<Box<RoadFriction>>,
}

/// What one right-hand-side evaluation leaves behind for the observation.
#[derive(Debug, Clone, Copy)]
struct LastEvaluation {
    x: [f64; 2 * N_DOF],
    mass: [[f64; N_DOF]; N_DOF],
    v_a: [f64; 3],
    contacts: [Contact<f64>; 2],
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

impl Simulator<'static> {
    /// Start at `initial`, time zero, owning `model`: a simulator that can be
    /// kept and stepped on its own (a step-by-step plant, a Python object).
    pub fn owning(model: Model, initial: State, config: SimConfig) -> Self {
        Self::with_model(Cow::Owned(model), initial, config)
    }
}

impl<'m> Simulator<'m> {
    /// Start at `initial`, time zero.
    pub fn new(model: &'m Model, initial: State, config: SimConfig) -> Self {
        Self::with_model(Cow::Borrowed(model), initial, config)
    }

    fn with_model(model: Cow<'m, Model>, initial: State, config: SimConfig) -> Self {
        Self {
            model,
            config,
            state: initial,
            t: 0.0,
            inputs: Inputs::default(),
            carry: Carry::default(),
            observed: None,
            mass: None,
            history: History::default(),
            exponential: ExponentialAdams::default(),
            road: None,
        }
    }
    /// The same simulator on a road of friction `map`: from now on each
    /// interval runs the model on the friction under each contact at its
    /// start ([`crate::road_friction`]). An empty map is the dry road and
    /// changes nothing.
    pub fn on_road(mut self, map: FrictionMap) -> Self {
        if !map.is_empty() {
            self.road = Some(Box::new(RoadFriction {
                map,
                models: FrictionModels::default(),
                current: None,
            }));
            self.look_up_friction();
        }
        self
    }
    /// Whether the simulator runs on a road friction map (not the dry road).
    pub fn on_friction_map(&self) -> bool {
        self.road.is_some()
    }
    /// The model on the road's friction under the contacts now (the model
    /// itself on a dry road).
    pub fn model_on_road(&self) -> &Model {
        self.road
            .as_ref()
            .and_then(|r| r.current.as_deref())
            .unwrap_or(&self.model)
    }
    /// The model in force, shared (`None`: the model itself).
    fn current(&self) -> Option<Arc<Model>> {
        self.road.as_ref().and_then(|r| r.current.clone())
    }
    /// Look the friction under the contacts of the current state up; when
    /// it changed, switch to the model on it and drop what belongs to the
    /// old one (the carried derivative, the observation, the multistep
    /// histories; M(q) does not depend on the tires and stays).
    fn look_up_friction(&mut self) {
        let Some(road) = self.road.as_mut() else {
            return;
        };
        let positions = match &self.observed {
            Some(o) => [o.rear.contact, o.front.contact],
            None => contact_positions(&self.model, &self.state.q),
        };
        let mu = friction_under(&road.map, &positions);
        let now = road.current.as_deref().unwrap_or(&self.model).friction();
        if mu != now {
            road.current = road.models.get(&self.model, mu);
            self.carry.derivative = None;
            self.observed = None;
            self.history.clear();
            self.exponential.clear();
        }
    }

    /// Whether a run can start from the present state: |roll| within the
    /// capsize limit, the state and its derivative under the present inputs
    /// finite (a toroidal front contact with no pitch solution is named).
    pub fn check_start(&self) -> Result<(), Failure> {
        let roll = self.state.q[PHI];
        if roll.is_nan() || roll.abs() > self.config.capsize_roll {
            return Err(Failure::Capsized {
                t_s: self.t,
                roll_rad: roll,
            });
        }
        let x = flatten(&self.state);
        let model = self.model_on_road();
        let d = dynamics::state_derivative(model, &x, &self.inputs);
        if x.iter().chain(d.iter()).all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(Failure::Diverged {
                t_s: self.t,
                what: non_finite_reason(model, &x, &self.inputs),
            })
        }
    }
    /// The model being integrated.
    pub fn model(&self) -> &Model {
        &self.model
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
    /// Step attempts and right-hand-side evaluations so far [-].
    pub fn work(&self) -> (u64, u64) {
        (self.carry.steps, self.carry.evaluations)
    }
    /// The derivative to start the next interval from under `inputs`: the
    /// carried one, plus M⁻¹ ΔQ_u when the inputs changed (exact, since Q_u
    /// is linear in u and the tire forces do not depend on u); `None` when
    /// nothing is carried.
    fn carried_derivative(&self, inputs: &Inputs) -> Option<[f64; 2 * N_DOF]> {
        let d = self.carry.derivative?;
        if *inputs == self.inputs {
            return Some(d);
        }
        let mass = self.mass?;
        let qd = &self.state.qd;
        let new = forces::inputs(&self.model, qd, inputs);
        let old = forces::inputs(&self.model, qd, &self.inputs);
        let dq: [f64; N_DOF] = std::array::from_fn(|i| new[i] - old[i]);
        let dqdd = dynamics::solve_spd(&mass, &dq);
        Some(std::array::from_fn(|i| {
            if i < N_DOF {
                d[i]
            } else {
                d[i] + dqdd[i - N_DOF]
            }
        }))
    }
    /// Integrate over `dt` [s] with `inputs` held constant. On failure the
    /// state stays at the start of the interval.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), Failure> {
        let current = self.current();
        let model: &Model = current.as_deref().unwrap_or(&self.model);
        let config = self.config;
        let continuous = config.stepping != Stepping::RestartEachInterval;
        let mut carry = self.carry;
        carry.derivative = if continuous {
            self.carried_derivative(inputs)
        } else {
            None
        };
        let mut last: Option<LastEvaluation> = None;
        let mut f = |x: &[f64; 2 * N_DOF]| {
            let q: [f64; N_DOF] = std::array::from_fn(|i| x[i]);
            let qd: [f64; N_DOF] = std::array::from_fn(|i| x[N_DOF + i]);
            let r = dynamics::rhs(model, &q, &qd, inputs);
            let qdd = r.qdd;
            if continuous {
                last = Some(LastEvaluation {
                    x: *x,
                    mass: r.mass,
                    v_a: r.v_a,
                    contacts: r.contacts,
                });
            }
            std::array::from_fn(|i| if i < N_DOF { qd[i] } else { qdd[i - N_DOF] })
        };
        let x0 = flatten(&self.state);
        let fixed = match (config.stepping, config.integrator) {
            (Stepping::AdamsBashforth, _) => self.history.step(&x0, inputs, dt),
            (Stepping::ExponentialAdams, Integrator::DormandPrince { rtol, atol, .. }) => self
                .exponential
                .step(&x0, inputs, dt, Tolerance { rtol, atol }),
            _ => None,
        };
        let result = match fixed {
            Some(x1) => {
                let d = f(&x1);
                carry.steps += 1;
                carry.evaluations += 1;
                carry.derivative = Some(d);
                Ok(x1)
            }
            None => integrate::advance(
                &config.integrator,
                &config.budget,
                &mut f,
                &x0,
                self.t,
                dt,
                &mut carry,
            ),
        };
        // The work is counted even when the interval fails.
        self.carry.steps = carry.steps;
        self.carry.evaluations = carry.evaluations;
        let x1 = result.map_err(|e| match e {
            StepError::NonFinite { t } => Failure::Diverged {
                t_s: t,
                what: non_finite_reason(model, &x0, inputs),
            },
            StepError::StepTooSmall { t, h } => Failure::StepFailure {
                t_s: t,
                reason: StepLimit::StepTooSmall {
                    step_s: h,
                    min_step_s: config.budget.min_step_s,
                },
            },
            StepError::TooManySteps { t, steps } => Failure::StepFailure {
                t_s: t,
                reason: StepLimit::TooManySteps { steps },
            },
        })?;
        let t1 = self.t + dt;
        let next = unflatten(&x1);
        if !x1.iter().all(|v| v.is_finite()) {
            return Err(Failure::Diverged {
                t_s: t1,
                what: non_finite_reason(model, &x1, inputs),
            });
        }
        let roll = next.q[PHI];
        if roll.abs() > self.config.capsize_roll {
            return Err(Failure::Capsized {
                t_s: t1,
                roll_rad: roll,
            });
        }
        // The last evaluation is at the result when the scheme ends on one
        // (Dormand–Prince does): its kinematics and contacts are the observation's.
        let at_end = last.filter(|l| l.x.map(f64::to_bits) == x1.map(f64::to_bits));
        let observed = at_end.map(|l| observation(model, t1, &next, inputs, l.v_a, &l.contacts));
        if model.options().tires {
            let obs = observed.unwrap_or_else(|| observe(model, t1, &next, inputs));
            for (name, w, limit) in [
                ("rear", &obs.rear, model.vehicle().tires.rear.slip_limit),
                ("front", &obs.front, model.vehicle().tires.front.slip_limit),
            ] {
                let sigma = w.sigma;
                // Lock (λ = −1) and beyond are within the law's domain
                // (vehicle::tire::theoretical_slip); only the file's limit stops a run.
                let within = sigma <= limit;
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
        self.carry = carry;
        self.inputs = *inputs;
        self.observed = observed;
        self.mass = at_end.map(|l| l.mass);
        match (config.stepping, self.mass, self.carry.derivative) {
            (Stepping::AdamsBashforth, Some(mass), Some(d)) => {
                self.history.push(&d, &mass, inputs, dt)
            }
            (Stepping::ExponentialAdams, Some(mass), Some(d)) => {
                self.exponential.push(model, &x1, &d, &mass, inputs, dt, t1)
            }
            _ => {
                self.history.clear();
                self.exponential.clear();
            }
        }
        self.look_up_friction();
        Ok(())
    }
    /// Where the parts are now, under the last inputs ([`crate::scene`]).
    pub fn scene(&self) -> interface::Scene {
        crate::scene::scene(self.model_on_road(), &self.state, &self.inputs)
    }
    /// Signals of the current state under the last inputs.
    pub fn observe(&self) -> Observation {
        self.observed
            .unwrap_or_else(|| observe(self.model_on_road(), self.t, &self.state, &self.inputs))
    }
}

/// Signals of a state under inputs at time `t` [s].
pub fn observe(model: &Model, t: f64, state: &State, inputs: &Inputs) -> Observation {
    let ev = dynamics::evaluate(model, &state.q, &state.qd);
    let (_, c) = dynamics::generalized_forces(model, &state.q, &state.qd, &ev, inputs);
    observation(model, t, state, inputs, ev.rates.v_a.into(), &c)
}

/// The observation from an evaluation's velocity of A `va` [m/s] and
/// contacts; the contact positions from the pose, μ the model's.
fn observation(
    model: &Model,
    t: f64,
    state: &State,
    inputs: &Inputs,
    va: [f64; 3],
    c: &[Contact<f64>; 2],
) -> Observation {
    let positions = contact_positions(model, &state.q);
    let mu = model.friction();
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
            contact: positions[k],
            mu: mu[k],
        }
    };
    let (q, qd) = (&state.q, &state.qd);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Options;

    /// Reference: the full right-hand side evaluated afresh under the new
    /// inputs. The carried derivative corrected by M⁻¹ ΔQ_u must equal it to
    /// rounding. Catches a sign error or a wrong column in the input
    /// correction, and a correction skipped when the inputs change.
    #[test]
    fn corrected_derivative_equals_a_fresh_evaluation() {
        let v = vehicle::Vehicle::from_file(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../fixtures/vehicles/paper_awd.toml"
        ))
        .expect("fixture");
        let m = Model::new(&v, Options::default());
        let mut s = m.straight_running(12.0);
        s.q[PHI] = 0.1;
        s.qd[DELTA] = 0.3;
        let mut sim = Simulator::new(&m, s, SimConfig::default());
        let u1 = Inputs {
            tau_rear: 20.0,
            tau_front: 5.0,
            tau_steer: 1.0,
        };
        sim.advance(&u1, 1e-3).expect("one millisecond");
        let u2 = Inputs {
            tau_rear: -30.0,
            tau_front: 12.0,
            tau_steer: -2.5,
        };
        for u in [u1, u2] {
            let carried = sim.carried_derivative(&u).expect("carried");
            let fresh = dynamics::state_derivative(&m, &flatten(sim.state()), &u);
            for i in 0..2 * N_DOF {
                let tol = 1e-12 * (1.0 + fresh[i].abs());
                assert!(
                    (carried[i] - fresh[i]).abs() < tol,
                    "{i}: {carried:?} vs {fresh:?}"
                );
            }
        }
    }
}
