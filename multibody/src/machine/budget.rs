//! The work budget on the machine (issue 24, item 1; the types in
//! [`crate::work`]): where the tires need the smallest step, the refusal of a
//! start that needs too many substeps, and the count of a run's steps.

use vehicle::WheelId;

use crate::chatter::{Component, slip_stiffness, stable_step};
use crate::error::{BuildError, Failure};
use crate::machine::{Machine, Work};
use crate::slip::MIN_SLIP_SPEED_MPS;
use crate::work::{StepLimit, StiffnessDemand};

impl Machine {
    /// Where the tires need the smallest step now, if a loaded tire needs any.
    pub fn stiffness_demand(&self) -> Option<StiffnessDemand> {
        let c = &self.desc.config;
        let mut worst: Option<StiffnessDemand> = None;
        for w in WheelId::BOTH {
            let e = self.wheel(w);
            if e.load <= 0.0 {
                continue;
            }
            let ts = &self.desc.tires[w as usize];
            let part = self.wheel_part(w);
            let (kx, ky) = slip_stiffness(c.tire_law, ts, &e);
            let speed = e.kinematics.vx.abs().max(MIN_SLIP_SPEED_MPS);
            // Slip velocity R θ̇ on the spin inertia: mass I/R²; laterally
            // the wheel's own mass bounds the effective mass from below.
            let spin_mass = part.inertia[1][1] / (ts.radius * ts.radius);
            for (component, stiffness, mass) in [
                (Component::Longitudinal, kx, spin_mass),
                (Component::Lateral, ky, part.mass),
            ] {
                let step_s = stable_step(stiffness, speed, mass);
                if worst.is_none_or(|d| step_s < d.step_s) {
                    worst = Some(StiffnessDemand {
                        step_s,
                        wheel: w,
                        component,
                        stiffness,
                        speed,
                        mass,
                    });
                }
            }
        }
        worst
    }

    /// Refuse a machine whose present state (the running start) already
    /// needs more than the budget's substeps per step, naming the
    /// field with the bound it implies at this speed and step. Only where
    /// the steady slips are stepped (relaxation off, as in the equivalence
    /// configuration); relaxed slips are integrated exactly.
    pub fn check_step_cost(&self) -> Result<(), BuildError> {
        let c = &self.desc.config;
        if !c.stiffness_substeps || !c.tires_enabled || c.relaxation || c.implicit_slip {
            return Ok(());
        }
        let Some(d) = self.stiffness_demand() else {
            return Ok(());
        };
        let need = c.dt_s / d.step_s;
        let budget = c.max_substeps_per_step;
        if need.is_nan() || need <= budget {
            return Ok(());
        }
        let w = if d.wheel == WheelId::Rear {
            "rear"
        } else {
            "front"
        };
        let fmt = vehicle::fmt_value;
        // The bound on the mass that would bring the demand to the budget.
        let min_mass = d.mass * need / budget;
        let (field, value, bound, coefficients) = match d.component {
            Component::Longitudinal => {
                let r = self.desc.tires[d.wheel as usize].radius;
                (
                    format!("wheels.{w}.spin_inertia"),
                    self.wheel_part(d.wheel).inertia[1][1],
                    format!("spin_inertia ≥ {} kg m²", fmt(min_mass * r * r)),
                    "bx, cx, dx",
                )
            }
            Component::Lateral => (
                format!("wheels.{w}.mass"),
                d.mass,
                format!("mass ≥ {} kg", fmt(min_mass)),
                "by, cy, dy",
            ),
        };
        // The step's stability limit on the slip damper c = K/|vx| over the
        // mass m (explicit: c h / m < 2, kept at STIFFNESS_STEP_SAFETY):
        // the stiffness this step takes within the budget, and the step
        // this stiffness needs (issue 23, item 3).
        let limit = StepLimit::of(&d, c.dt_s, budget);
        Err(BuildError::Config {
            field,
            value: vehicle::fmt_exact(value),
            rule: format!(
                "with the {w} tire's {} slip stiffness {} N (tires.{w}.{{{coefficients}}}) at {} m/s the slip mode needs steps of {} s, {} substeps of the {} s step, more than the {} a multibody step may take: needs {bound} at this speed and step, or a softer tire: at dt_s = {} s the machine takes a slip stiffness of at most {} N here (the explicit step is stable on the slip damper K/|vx| over {} kg below 2 m |vx| / K = {} s), or this stiffness needs dt_s ≤ {} s, or step the slip damper implicitly (implicit_slip, `awd linearize --implicit-slip`), which takes any stiffness",
                if d.component == Component::Longitudinal {
                    "longitudinal"
                } else {
                    "lateral"
                },
                fmt(d.stiffness),
                fmt(d.speed),
                fmt(d.step_s),
                fmt(need.ceil()),
                fmt(c.dt_s),
                fmt(budget),
                fmt(c.dt_s),
                fmt(limit.max_stiffness),
                fmt(d.mass),
                fmt(limit.stability_step_s),
                fmt(limit.max_dt_s),
            ),
        })
    }

    /// Count an interval of `substeps` engine steps that unsplit would be
    /// `steps`; past the budget, the `over_budget` failure at `t_s` [s] and
    /// nothing counted (the interval is not taken).
    pub(crate) fn spend(&mut self, substeps: usize, steps: usize, t_s: f64) -> Result<(), Failure> {
        let next = Work {
            substeps: self.state.work.substeps + substeps as u64,
            steps: self.state.work.steps + steps as u64,
        };
        let budget = (self.desc.config.max_substeps_per_step * next.steps as f64) as u64;
        if next.substeps > budget {
            let what = self.stiffness_demand().map_or_else(String::new, |d| {
                format!(
                    ": the {} tire's {} needed steps of {} s",
                    if d.wheel == WheelId::Rear {
                        "rear"
                    } else {
                        "front"
                    },
                    d.component.name(),
                    vehicle::fmt_value(d.step_s)
                )
            });
            return Err(Failure::OverBudget {
                t_s,
                substeps: next.substeps,
                budget,
                what,
            });
        }
        self.state.work = next;
        Ok(())
    }

    /// The split's body of wheel `w`.
    fn wheel_part(&self, w: WheelId) -> &crate::bodies::Part {
        match w {
            WheelId::Rear => &self.desc.split.rear_wheel,
            WheelId::Front => &self.desc.split.front_wheel,
        }
    }

    /// The work of the run so far.
    pub fn work(&self) -> Work {
        self.state.work
    }
}
