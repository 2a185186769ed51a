//! Stepping the machine: an interval in steps of at most `dt_s` (more when
//! the tires are too stiff for it), one step (tire states, failure checks on
//! the tires, forces, the engine's step) and the failure checks on the
//! bodies; a failing interval is rolled back.

use rapier3d_f64::prelude::{MultibodyJointSet, RigidBodySet};
use vehicle::WheelId;

use crate::actuation::Inputs;
use crate::attitude::roll_of;
use crate::config::Suspension;
use crate::error::Failure;
use crate::machine::{BOTTOMING_MARGIN_M, DIVERGENCE_RATE_RADPS, DIVERGENCE_SPEED_MPS, Machine};
use crate::slip::{SlipState, relax};
use crate::wheel::evaluate;

/// State that a failing interval rolls back: of the world only the parts a
/// step of the machine changes (its bodies and its multibody); the machine
/// has no colliders, impulse joints or soft bodies, and nothing sleeps.
struct Snapshot {
    bodies: RigidBodySet,
    multibody_joints: MultibodyJointSet,
    t: f64,
    slips: [SlipState; 2],
    airborne: [f64; 2],
    inputs: Inputs,
    chatter: crate::chatter::Detector,
}

impl Machine {
    /// Integrate over `dt` [s] with `inputs` held, in steps of at most
    /// `config.dt_s`. On failure the machine is left as it was before this
    /// interval and the failure names the time of the failing step.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), Failure> {
        if dt.is_nan() || dt <= 0.0 {
            return Ok(());
        }
        let nominal = (dt / self.config.dt_s - 1e-9).ceil().max(1.0) as usize;
        let n = nominal.max(self.stiffness_substeps(dt, nominal));
        self.spend(n, nominal, self.t + dt)?;
        let h = dt / n as f64;
        let snapshot = Snapshot {
            bodies: self.engine.sets.bodies.clone(),
            multibody_joints: self.engine.sets.multibody_joints.clone(),
            t: self.t,
            slips: self.slips,
            airborne: self.airborne,
            inputs: self.inputs,
            chatter: self.chatter,
        };
        self.inputs = *inputs;
        for _ in 0..n {
            if let Err(f) = self.step(inputs, h) {
                self.engine.sets.bodies = snapshot.bodies;
                self.engine.sets.multibody_joints = snapshot.multibody_joints;
                self.t = snapshot.t;
                self.slips = snapshot.slips;
                self.airborne = snapshot.airborne;
                self.inputs = snapshot.inputs;
                self.chatter = snapshot.chatter;
                return Err(f);
            }
        }
        Ok(())
    }

    fn step(&mut self, inputs: &Inputs, h: f64) -> Result<(), Failure> {
        // Relaxed slips advance first with the current contact velocities
        // and the forces use the advanced state: a lagging state would act
        // as a negative damper (−k h) on the tread spring at low speed.
        let wheels = if self.config.relaxation {
            WheelId::BOTH.map(|w| {
                let i = w as usize;
                let now = self.touch(w);
                let next = relax(self.slips[i], &now.kinematics, self.tires[i].relaxation, h);
                self.slips[i] = next;
                // The state has not moved: the contact found for the slips
                // is the one the forces act at.
                evaluate(&self.config, &self.tires[i], &now, next)
            })
        } else {
            WheelId::BOTH.map(|w| self.wheel(w))
        };
        let t_end = self.t + h;
        if self.config.tires_enabled {
            for (i, (w, e)) in WheelId::BOTH.iter().zip(&wheels).enumerate() {
                let name = if *w == WheelId::Rear { "rear" } else { "front" };
                if e.forces.sigma > self.tires[i].params.slip_limit {
                    return Err(Failure::TireLost {
                        t_s: t_end,
                        wheel: name.into(),
                        sigma: e.forces.sigma,
                    });
                }
                if let Some(c) = self.chatter.push(i, e.forces.x, e.forces.y, e.load) {
                    return Err(Failure::Chatter {
                        t_s: t_end,
                        wheel: name.into(),
                        force: c.name().into(),
                    });
                }
                if e.contact.penetration > 0.0 {
                    self.airborne[i] = 0.0;
                } else {
                    self.airborne[i] += h;
                    if self.airborne[i] > self.config.airborne_limit_s {
                        return Err(Failure::WheelLeftRoad {
                            t_s: t_end,
                            wheel: name.into(),
                            airborne_s: self.airborne[i],
                        });
                    }
                }
            }
        }
        self.apply_forces(inputs, &wheels);
        self.engine.step(h);
        self.t = t_end;
        self.check(t_end)
    }

    fn check(&self, t_s: f64) -> Result<(), Failure> {
        for &(h, _, _) in &self.inertias {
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
                    what: format!("the {} {what}", possessive(self.rig.body_name(h))),
                });
            }
        }
        if self.config.tires_enabled {
            let roll = roll_of(self.body(self.rig.main_frame).rotation);
            if roll.abs() > self.config.capsize_roll_rad {
                return Err(Failure::Capsized {
                    t_s,
                    roll_rad: roll,
                });
            }
        }
        for (name, (x, _), law) in [
            ("fork", self.fork_state(), self.susp.fork),
            ("swingarm", self.swingarm_state(), self.susp.swingarm),
        ] {
            if self.config.suspension == Suspension::Free && x >= law.travel - BOTTOMING_MARGIN_M {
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
        let c = &self.config;
        if !c.stiffness_substeps || !c.tires_enabled || c.relaxation {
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
