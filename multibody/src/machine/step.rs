//! Stepping the machine: an interval in steps of at most `dt_s` (more when
//! the tires are too stiff for it), one step (tire states, failure checks on
//! the tires, forces, the engine's step) and the failure checks on the
//! bodies; a failing interval is rolled back.

use vehicle::WheelId;

use crate::actuation::Inputs;
use crate::attitude::roll_of;
use crate::config::Suspension;
use crate::error::Failure;
use crate::machine::{BOTTOMING_MARGIN_M, DIVERGENCE_RATE_RADPS, DIVERGENCE_SPEED_MPS, Machine};
use crate::slip::relax;
use crate::wheel::evaluate;

impl Machine {
    /// Integrate over `dt` [s] with `inputs` held, in steps of at most
    /// `config.dt_s`. On failure the machine is left as it was before this
    /// interval and the failure names the time of the failing step.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), Failure> {
        if dt.is_nan() || dt <= 0.0 {
            return Ok(());
        }
        let nominal = (dt / self.desc.config.dt_s - 1e-9).ceil().max(1.0) as usize;
        let n = nominal.max(self.stiffness_substeps(dt, nominal));
        self.spend(n, nominal, self.state.t + dt)?;
        let h = dt / n as f64;
        // The snapshot is the state: the work just counted stays counted.
        let snapshot = self.state.clone();
        self.state.inputs = *inputs;
        for _ in 0..n {
            if let Err(f) = self.step(inputs, h) {
                self.state = snapshot;
                return Err(f);
            }
        }
        Ok(())
    }

    fn step(&mut self, inputs: &Inputs, h: f64) -> Result<(), Failure> {
        // Relaxed slips advance first with the current contact velocities
        // and the forces use the advanced state: a lagging state would act
        // as a negative damper (−k h) on the tread spring at low speed.
        let wheels = if self.desc.config.relaxation {
            WheelId::BOTH.map(|w| {
                let i = w as usize;
                let now = self.touch(w);
                let next = relax(
                    self.state.slips[i],
                    &now.kinematics,
                    self.desc.tires[i].relaxation,
                    h,
                );
                self.state.slips[i] = next;
                // The state has not moved: the contact found for the slips
                // is the one the forces act at.
                evaluate(&self.desc.config, &self.desc.tires[i], &now, next)
            })
        } else {
            let mut wheels = WheelId::BOTH.map(|w| self.wheel(w));
            if self.desc.config.implicit_slip
                && self.desc.config.tires_enabled
                && let Err(e) = self.implicit_slip_forces(inputs, &mut wheels, h)
            {
                return Err(Failure::Diverged {
                    t_s: self.state.t + h,
                    what: format!(
                        "the implicit tire step's end slips did not converge (residual {} m/s after {} Newton iterations, budget {})",
                        vehicle::fmt_value(e.residual),
                        e.iterations,
                        crate::machine::implicit::IMPLICIT_BUDGET
                    ),
                });
            }
            wheels
        };
        let t_end = self.state.t + h;
        if self.desc.config.tires_enabled {
            for (i, (w, e)) in WheelId::BOTH.iter().zip(&wheels).enumerate() {
                let name = if *w == WheelId::Rear { "rear" } else { "front" };
                if e.forces.sigma > self.desc.tires[i].params.slip_limit {
                    return Err(Failure::TireLost {
                        t_s: t_end,
                        wheel: name.into(),
                        sigma: e.forces.sigma,
                    });
                }
                if let Some(c) = self.state.chatter.push(i, e.forces.x, e.forces.y, e.load) {
                    return Err(Failure::Chatter {
                        t_s: t_end,
                        wheel: name.into(),
                        force: c.name().into(),
                    });
                }
                if e.contact.penetration > 0.0 {
                    self.state.airborne[i] = 0.0;
                } else {
                    self.state.airborne[i] += h;
                    if self.state.airborne[i] > self.desc.config.airborne_limit_s {
                        return Err(Failure::WheelLeftRoad {
                            t_s: t_end,
                            wheel: name.into(),
                            airborne_s: self.state.airborne[i],
                        });
                    }
                }
            }
        }
        self.apply_forces(inputs, &wheels);
        self.stepper.step(&mut self.state.sets, h);
        self.state.t = t_end;
        self.check(t_end)
    }

    fn check(&self, t_s: f64) -> Result<(), Failure> {
        for &(h, _, _) in &self.desc.inertias {
            let b = self.body(h);
            let (speed, rate) = (b.linvel.length(), b.angvel.length());
            let what = if !b.position.is_finite() {
                Some("position is not finite".to_string())
            } else if speed.is_nan() || speed > DIVERGENCE_SPEED_MPS {
                Some(format!(
                    "speed {} m/s is past the divergence limit {} m/s",
                    vehicle::fmt_value(speed),
                    vehicle::fmt_value(DIVERGENCE_SPEED_MPS)
                ))
            } else if rate.is_nan() || rate > DIVERGENCE_RATE_RADPS {
                Some(format!(
                    "angular rate {} rad/s is past the divergence limit {} rad/s",
                    vehicle::fmt_value(rate),
                    vehicle::fmt_value(DIVERGENCE_RATE_RADPS)
                ))
            } else {
                None
            };
            if let Some(what) = what {
                return Err(Failure::Diverged {
                    t_s,
                    what: format!("the {} {what}", possessive(self.desc.rig.body_name(h))),
                });
            }
        }
        if self.desc.config.tires_enabled {
            let roll = roll_of(self.body(self.desc.rig.main_frame).rotation);
            if roll.abs() > self.desc.config.capsize_roll_rad {
                return Err(Failure::Capsized {
                    t_s,
                    roll_rad: roll,
                });
            }
        }
        for (name, (x, _), law) in [
            ("fork", self.fork_state(), self.desc.susp.fork),
            ("swingarm", self.swingarm_state(), self.desc.susp.swingarm),
        ] {
            if self.desc.config.suspension == Suspension::Free
                && x >= law.travel - BOTTOMING_MARGIN_M
            {
                return Err(Failure::SuspensionBottomed {
                    t_s,
                    suspension: name.into(),
                    travel_m: law.travel,
                });
            }
        }
        Ok(())
    }

    /// Steps for an interval `dt` [s] that keep every tire's slip damper
    /// within [`crate::chatter::STIFFNESS_STEP_SAFETY`]: at least `n` (the `dt_s` rule), at
    /// most `n` × [`crate::chatter::MAX_STIFFNESS_SUBSTEPS`]. Applies with steady slips
    /// (relaxation off, as in the equivalence configuration); the relaxed
    /// slip states are integrated exactly.
    pub(crate) fn stiffness_substeps(&self, dt: f64, n: usize) -> usize {
        let c = &self.desc.config;
        if !c.stiffness_substeps || !c.tires_enabled || c.relaxation || c.implicit_slip {
            return n;
        }
        let Some(demand) = self.stiffness_demand() else {
            return n;
        };
        let need = (dt / demand.step_s).ceil();
        if need.is_finite() && need >= 1.0 {
            let cap = n.saturating_mul(crate::chatter::MAX_STIFFNESS_SUBSTEPS);
            (need.min(cap as f64) as usize).max(n)
        } else {
            n
        }
    }
}

/// `name`'s possessive: "rear wheel's", "fork sliders'".
fn possessive(name: &str) -> String {
    if name.ends_with('s') {
        format!("{name}'")
    } else {
        format!("{name}'s")
    }
}
