//! The machine: build, set a state, advance, and the failure checks.

use rapier3d_f64::math::{Matrix, Rotation, Vector};
use rapier3d_f64::prelude::RigidBodyHandle;
use vehicle::pacmc::CombinedSlip;
use vehicle::tire::{Slip, TireForces};
use vehicle::{TireParams, Vehicle, WheelId};

use crate::actuation::{Inputs, drag, force_pair, torque_pair};
use crate::axes::{tensor_to_engine, to_engine, to_paper};
use crate::bodies::{Split, split};
use crate::config::{
    Config, EQUIVALENT_RADIAL_DAMPING_RATIO, EQUIVALENT_RADIAL_STIFFNESS_SCALE, ForcePoint,
    Suspension, TireLaw, TireLoads,
};
use crate::contact::{Contact, locate};
use crate::engine::Engine;
use crate::error::{BuildError, Failure};
use crate::joints::{Dof, Rig, build};
use crate::layout::Layout;
use crate::road::Ground;
use crate::slip::{Kinematics, SlipState, relax, steady};
use crate::suspension::{Suspensions, suspensions};

/// Largest body speed before a run counts as diverged [m/s].
pub const DIVERGENCE_SPEED_MPS: f64 = 300.0;
/// Largest body angular rate before a run counts as diverged [rad/s].
pub const DIVERGENCE_RATE_RADPS: f64 = 2000.0;
/// Compression within this of the travel counts as bottomed [m].
pub const BOTTOMING_MARGIN_M: f64 = 1e-4;

/// Pose and velocity of one body, engine axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BodyState {
    pub position: Vector,
    pub rotation: Rotation,
    pub linvel: Vector,
    pub angvel: Vector,
}

/// Tire data of one wheel as the machine uses it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TireSetup {
    pub params: TireParams,
    pub combined: CombinedSlip,
    pub radius: f64,
    pub crown: f64,
    pub radial_stiffness: f64,
    pub radial_damping: f64,
    pub relaxation: (f64, f64),
    pub static_load: f64,
}

/// Everything computed at one tire for the current state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct WheelEval {
    pub contact: Contact,
    pub kinematics: Kinematics,
    /// Radial spring-damper force, ≥ 0 [N].
    pub radial_force: f64,
    /// Load given to the tire law [N].
    pub load: f64,
    pub slip: SlipState,
    pub forces: TireForces<f64>,
    pub mu: f64,
    /// Spin rate relative to the wheel's carrier θ̇ [rad/s].
    pub spin_rate: f64,
}

/// The multibody motorcycle.
pub struct Machine {
    pub(crate) vehicle: Vehicle,
    pub(crate) config: Config,
    pub(crate) layout: Layout,
    pub(crate) split: Split,
    pub(crate) susp: Suspensions,
    pub(crate) ground: Ground,
    pub(crate) tires: [TireSetup; 2],
    pub(crate) engine: Engine,
    pub(crate) rig: Rig,
    /// Body-local inertia tensors (engine axes) and masses, for energy and momentum.
    pub(crate) inertias: Vec<(RigidBodyHandle, f64, Matrix)>,
    pub(crate) t: f64,
    pub(crate) slips: [SlipState; 2],
    pub(crate) airborne: [f64; 2],
    pub(crate) inputs: Inputs,
    pub(crate) external_torque: Vector,
    /// Sign-alternation counters of the tire forces.
    pub(crate) chatter: crate::chatter::Detector,
}

/// State that a failing interval rolls back.
struct Snapshot {
    sets: crate::engine::Sets,
    t: f64,
    slips: [SlipState; 2],
    airborne: [f64; 2],
    inputs: Inputs,
    chatter: crate::chatter::Detector,
}

fn config_error(field: &str, value: f64, rule: &str) -> BuildError {
    BuildError::Config {
        field: field.to_string(),
        value: format!("{value}"),
        rule: rule.to_string(),
    }
}

impl Machine {
    /// Build the machine of a validated vehicle (with a `[multibody]`
    /// section) for a configuration, standing still in its static
    /// configuration at t = 0.
    pub fn new(vehicle: &Vehicle, config: &Config) -> Result<Self, BuildError> {
        let spec = vehicle
            .multibody
            .clone()
            .ok_or_else(|| BuildError::MissingMultibody {
                vehicle: vehicle.name.clone(),
            })?;
        let mut config = config.clone();
        if !(config.dt_s.is_finite() && config.dt_s > 0.0) {
            return Err(config_error("dt_s", config.dt_s, "must be positive"));
        }
        if config.substeps == 0 {
            return Err(config_error("substeps", 0.0, "must be at least 1"));
        }
        if config.capsize_roll_rad.is_nan() || config.capsize_roll_rad <= 0.0 {
            return Err(config_error(
                "capsize_roll_rad",
                config.capsize_roll_rad,
                "must be positive",
            ));
        }
        if config.airborne_limit_s.is_nan() || config.airborne_limit_s < 0.0 {
            return Err(config_error(
                "airborne_limit_s",
                config.airborne_limit_s,
                "must not be negative",
            ));
        }
        if let Err((field, value, rule)) = config.road.check() {
            return Err(config_error(&field, value, &rule));
        }
        if config.equivalent {
            config.suspension = Suspension::Locked;
            config.relaxation = false;
            config.tire_law = TireLaw::Paper;
        }
        let loads = vehicle.static_loads();
        let g = &vehicle.geometry;
        let tires = WheelId::BOTH.map(|w| {
            let extra = spec.tires.get(w);
            let static_load = *loads.get(w);
            let (mut k, mut c) = (extra.radial_stiffness, extra.radial_damping);
            if config.equivalent {
                k *= EQUIVALENT_RADIAL_STIFFNESS_SCALE;
                let mass = static_load / vehicle.gravity;
                c = EQUIVALENT_RADIAL_DAMPING_RATIO * 2.0 * (k * mass).sqrt();
            }
            let crown = match (w, config.thin_tires) {
                (_, true) => 0.0,
                (WheelId::Rear, false) => g.rear_crown_radius,
                (WheelId::Front, false) => g.front_crown_radius,
            };
            TireSetup {
                params: vehicle.tires.get(w).clone(),
                combined: extra.combined,
                radius: vehicle.radius(w),
                crown,
                radial_stiffness: k,
                radial_damping: c,
                relaxation: (
                    extra.relaxation_length_longitudinal,
                    extra.relaxation_length_lateral,
                ),
                static_load,
            }
        });
        let layout = Layout::new(
            vehicle,
            &spec,
            [tires[0].radial_stiffness, tires[1].radial_stiffness],
        );
        let split = split(vehicle, &spec, &layout)?;
        crate::bodies::check_principal_frames(&split)?;
        let susp = suspensions(vehicle, &spec, &split, &layout);
        let ground = Ground::new(&config.road);
        let gravity = if config.gravity {
            -crate::axes::UP * vehicle.gravity
        } else {
            Vector::ZERO
        };
        let mut engine = Engine::new(gravity, config.substeps);
        let locked = config.suspension == Suspension::Locked;
        let rig = build(
            &mut engine,
            &split,
            &layout,
            &susp,
            locked,
            vehicle.flywheels.rear.ratio,
        );
        let mut inertias = vec![
            (rig.main_frame, split.main_frame),
            (rig.swingarm, split.swingarm),
            (rig.rear_wheel, split.rear_wheel),
            (rig.steering_head, split.steering_head),
            (rig.sliders, split.sliders),
            (rig.front_wheel, split.front_wheel),
        ];
        if let (Some(h), Some(p)) = (rig.rider, split.rider) {
            inertias.push((h, p));
        }
        if let (Some(h), Some(p)) = (rig.flywheel, split.flywheel) {
            inertias.push((h, p));
        }
        let inertias = inertias
            .into_iter()
            .map(|(h, p)| (h, p.mass, tensor_to_engine(p.inertia)))
            .collect();
        let mut m = Self {
            vehicle: vehicle.clone(),
            config,
            layout,
            split,
            susp,
            ground,
            tires,
            engine,
            rig,
            inertias,
            t: 0.0,
            slips: [SlipState::default(); 2],
            airborne: [0.0; 2],
            inputs: Inputs::default(),
            external_torque: Vector::ZERO,
            chatter: crate::chatter::Detector::default(),
        };
        m.set_straight_running(0.0);
        Ok(m)
    }

    /// The configuration in force (after the equivalence overrides).
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The mass split the machine was built from (paper axes).
    pub fn split(&self) -> &Split {
        &self.split
    }

    /// The static layout (paper axes, relative to A).
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The suspension laws and their static sags.
    pub fn suspensions(&self) -> &Suspensions {
        &self.susp
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Restart at t = 0: upright, straight, at `speed` [m/s] along the
    /// paper's x, wheels rolling without slip (θ̇ = −speed / R), suspension
    /// at its static sag (within its travel), tire states relaxed to zero.
    pub fn set_straight_running(&mut self, speed: f64) {
        let gravity = self.engine.gravity;
        let mut engine = Engine::new(gravity, self.config.substeps);
        let locked = self.config.suspension == Suspension::Locked;
        let rig = build(
            &mut engine,
            &self.split,
            &self.layout,
            &self.susp,
            locked,
            self.vehicle.flywheels.rear.ratio,
        );
        self.engine = engine;
        self.rig = rig;
        let fork = self.susp.fork.start() - self.susp.fork.sag;
        let swing = (self.susp.swingarm.start() - self.susp.swingarm.sag) / self.susp.lever;
        self.set_coords(&[(self.rig.fork_dof, fork), (self.rig.swingarm_dof, swing)]);
        let rear = -speed / self.tires[0].radius;
        let front = -speed / self.tires[1].radius;
        let ratio = self.vehicle.flywheels.rear.ratio;
        let (r, f) = (self.rig.rear_spin.index, self.rig.front_spin.index);
        let fly = self.rig.flywheel_dof.map(|d| d.index);
        let mut v = self.multibody_mut().generalized_velocity_mut();
        v.fill(0.0);
        // The free root's first generalized velocity is its mass centre's
        // velocity along the engine's x (the paper's x).
        v[0] = speed;
        v[r] = rear;
        v[f] = front;
        if let Some(i) = fly {
            v[i] = ratio * rear;
        }
        self.t = 0.0;
        self.slips = [SlipState::default(); 2];
        self.chatter = crate::chatter::Detector::default();
        self.airborne = [0.0; 2];
        self.inputs = Inputs::default();
    }

    /// Move the machine from its current configuration: lift it by
    /// `lift_m` [m] and set the suspension compressions to `fork_m` and
    /// `swingarm_m` [m] (clamped to the travel; ignored when locked). For
    /// settling and energy checks.
    pub fn displace(&mut self, lift_m: f64, fork_m: f64, swingarm_m: f64) {
        let fork = fork_m.clamp(0.0, self.susp.fork.travel) - self.susp.fork.sag;
        let swing = (swingarm_m.clamp(0.0, self.susp.swingarm.travel) - self.susp.swingarm.sag)
            / self.susp.lever;
        self.set_coords(&[(self.rig.fork_dof, fork), (self.rig.swingarm_dof, swing)]);
        let main = self.rig.main_frame;
        let mut pose = *self.engine.sets.bodies[main].position();
        pose.translation += crate::axes::UP * lift_m;
        self.engine.sets.bodies[main].set_position(pose, false);
        let mb_index = self.rig.multibody;
        let sets = &mut self.engine.sets;
        let mb = sets
            .multibody_joints
            .get_multibody_mut(mb_index)
            .expect("machine multibody");
        mb.forward_kinematics(&sets.bodies, true);
        mb.update_rigid_bodies(&mut sets.bodies, true);
    }

    /// Give the steering a rate `rate` [rad/s] (for energy checks).
    pub fn set_steer_rate(&mut self, rate: f64) {
        let i = self.rig.steer.index;
        self.multibody_mut().generalized_velocity_mut()[i] = rate;
    }

    /// Apply a constant external torque to the main frame, paper axes [N m]
    /// (for conservation checks; zero by default).
    pub fn set_external_torque(&mut self, torque: [f64; 3]) {
        self.external_torque = to_engine(torque);
    }

    pub(crate) fn multibody(&self) -> &rapier3d_f64::prelude::Multibody {
        self.engine
            .sets
            .multibody_joints
            .get_multibody(self.rig.multibody)
            .expect("machine multibody")
    }

    pub(crate) fn multibody_mut(&mut self) -> &mut rapier3d_f64::prelude::Multibody {
        self.engine
            .sets
            .multibody_joints
            .get_multibody_mut(self.rig.multibody)
            .expect("machine multibody")
    }

    /// Joint coordinate of a DOF.
    pub(crate) fn coord(&self, d: Dof) -> f64 {
        self.multibody()
            .link(d.link)
            .expect("link")
            .joint()
            .coords()[d.axis]
    }

    /// Generalized velocity of a DOF.
    pub(crate) fn rate(&self, d: Dof) -> f64 {
        self.multibody().generalized_velocity()[d.index]
    }

    pub(crate) fn set_coords(&mut self, targets: &[(Option<Dof>, f64)]) {
        let n = self.multibody().ndofs();
        let mut disp = vec![0.0; n];
        for &(d, q) in targets {
            if let Some(d) = d {
                disp[d.index] = q - self.coord(d);
            }
        }
        let mb_index = self.rig.multibody;
        let sets = &mut self.engine.sets;
        let mb = sets
            .multibody_joints
            .get_multibody_mut(mb_index)
            .expect("machine multibody");
        mb.apply_displacements(&disp);
        mb.forward_kinematics(&sets.bodies, false);
        mb.update_rigid_bodies(&mut sets.bodies, true);
    }

    /// Pose and velocity of a body from the multibody's generalized state.
    pub(crate) fn body(&self, h: RigidBodyHandle) -> BodyState {
        let rb = &self.engine.sets.bodies[h];
        let mbs = &self.engine.sets.multibody_joints;
        let link = mbs.rigid_body_link(h).expect("machine link").id;
        let mb = self.multibody();
        let v = mb.body_jacobian(link) * mb.generalized_velocity();
        BodyState {
            position: rb.position().translation,
            rotation: rb.position().rotation,
            linvel: Vector::new(v[0], v[1], v[2]),
            angvel: Vector::new(v[3], v[4], v[5]),
        }
    }

    /// Evaluate one tire at the current state, with the relaxed slips it
    /// carries (or, without relaxation, the steady slips of its kinematics).
    pub(crate) fn wheel(&self, w: WheelId) -> WheelEval {
        let i = w as usize;
        let relaxed = self.config.relaxation.then_some(self.slips[i]);
        self.wheel_with(w, relaxed)
    }

    /// Evaluate one tire at the current state with relaxed slips `relaxed`
    /// (None: the steady slips of its kinematics).
    pub(crate) fn wheel_with(&self, w: WheelId, relaxed: Option<SlipState>) -> WheelEval {
        let (wheel, spin_dof, i) = match w {
            WheelId::Rear => (self.rig.rear_wheel, self.rig.rear_spin, 0),
            WheelId::Front => (self.rig.front_wheel, self.rig.front_spin, 1),
        };
        let ts = &self.tires[i];
        let b = self.body(wheel);
        let right = b.rotation * to_engine([0.0, 1.0, 0.0]);
        let contact = locate(&self.ground, b.position, right, ts.radius, ts.crown);
        let spin_rate = self.rate(spin_dof);
        // Tread material at P, and the geometric contact point P (which
        // moves with the wheel centre and the axle's direction, not the spin).
        let tread = b.linvel + b.angvel.cross(contact.point - b.position);
        let carrier_rate = b.angvel - right * b.angvel.dot(right);
        let crown_arm = contact.point + contact.normal * ts.crown - b.position;
        let point_vel = b.linvel + carrier_rate.cross(crown_arm);
        let kinematics = Kinematics {
            vx: point_vel.dot(contact.heading),
            vsx: tread.dot(contact.heading),
            vsy: tread.dot(contact.lateral),
        };
        let in_contact = self.config.tires_enabled && contact.penetration > 0.0;
        let damping = if self.config.dampers {
            ts.radial_damping
        } else {
            0.0
        };
        let radial_force = if in_contact {
            let rate = -point_vel.dot(contact.normal);
            (ts.radial_stiffness * contact.penetration + damping * rate).max(0.0)
        } else {
            0.0
        };
        let load = match (self.config.tire_loads, in_contact) {
            (_, false) => 0.0,
            (TireLoads::Dynamic, true) => radial_force,
            (TireLoads::Static, true) => ts.static_load,
        };
        let slip = relaxed.unwrap_or_else(|| steady(&kinematics));
        let p = to_paper(contact.road_point);
        let mu = self.config.road.friction_scale(p[0], p[1]);
        let tire_slip = Slip {
            lambda: slip.lambda,
            alpha: slip.tan_alpha.atan(),
            camber: contact.camber,
        };
        let forces = crate::tire::evaluate(
            self.config.tire_law,
            &ts.params,
            &ts.combined,
            ts.radius,
            load,
            &tire_slip,
            mu,
        );
        WheelEval {
            contact,
            kinematics,
            radial_force,
            load,
            slip,
            forces,
            mu,
            spin_rate,
        }
    }

    /// Fork compression x [m] and its rate [m/s] (static sag when locked).
    pub(crate) fn fork_state(&self) -> (f64, f64) {
        match self.rig.fork_dof {
            Some(d) => (self.susp.fork.sag + self.coord(d), self.rate(d)),
            None => (self.susp.fork.sag, 0.0),
        }
    }

    /// Swingarm compression at the wheel x [m] and its rate [m/s].
    pub(crate) fn swingarm_state(&self) -> (f64, f64) {
        match self.rig.swingarm_dof {
            Some(d) => (
                self.susp.swingarm.sag + self.susp.lever * self.coord(d),
                self.susp.lever * self.rate(d),
            ),
            None => (self.susp.swingarm.sag, 0.0),
        }
    }

    pub(crate) fn apply_forces(&mut self, inputs: &Inputs, wheels: &[WheelEval; 2]) {
        let main = self.body(self.rig.main_frame);
        let head = self.body(self.rig.steering_head);
        let sliders = self.body(self.rig.sliders);
        let swingarm = self.body(self.rig.swingarm);
        let fork = self.fork_state();
        let swing = self.swingarm_state();
        let steer_rate = self.rate(self.rig.steer);
        let damped = self.config.dampers;
        let rig = self.rig;
        let bodies = &mut self.engine.sets.bodies;
        for h in [
            Some(rig.main_frame),
            rig.rider,
            Some(rig.swingarm),
            Some(rig.rear_wheel),
            rig.flywheel,
            Some(rig.steering_head),
            Some(rig.sliders),
            Some(rig.front_wheel),
        ]
        .into_iter()
        .flatten()
        {
            bodies[h].reset_forces(false);
            bodies[h].reset_torques(false);
        }
        // Tires: forces at the configured point, moments about the tire axes.
        for (w, e) in [rig.rear_wheel, rig.front_wheel].into_iter().zip(wheels) {
            let c = &e.contact;
            let f = c.heading * e.forces.x + c.lateral * e.forces.y + c.normal * e.radial_force;
            let m = c.heading * e.forces.mx - c.normal * e.forces.mz;
            let at = match self.config.force_point {
                ForcePoint::UndeformedBottom => c.point,
                ForcePoint::Road => c.road_point,
            };
            bodies[w].add_force_at_point(f, at, false);
            bodies[w].add_torque(m, false);
        }
        // Rider torques: drive pairs about the axles, steering pair about the axis.
        let right_sw = swingarm.rotation * to_engine([0.0, 1.0, 0.0]);
        let right_sl = sliders.rotation * to_engine([0.0, 1.0, 0.0]);
        let axis = main.rotation * to_engine(self.layout.steer_axis_down);
        torque_pair(
            bodies,
            rig.rear_wheel,
            rig.swingarm,
            -right_sw * inputs.tau_rear,
        );
        torque_pair(
            bodies,
            rig.front_wheel,
            rig.sliders,
            -right_sl * inputs.tau_front,
        );
        let damper = if damped {
            self.vehicle.steering.damper * steer_rate
        } else {
            0.0
        };
        torque_pair(
            bodies,
            rig.steering_head,
            rig.main_frame,
            axis * (inputs.tau_steer - damper),
        );
        // Suspensions.
        if rig.fork_dof.is_some() {
            let up = head.rotation * to_engine(self.layout.steer_axis_down) * -1.0;
            let f = self.susp.fork.force(fork.0, fork.1, damped);
            force_pair(
                bodies,
                rig.sliders,
                rig.steering_head,
                -up * f,
                sliders.position,
            );
        }
        if rig.swingarm_dof.is_some() {
            let left = main.rotation * to_engine([0.0, -1.0, 0.0]);
            let t = self.susp.swingarm.force(swing.0, swing.1, damped) * self.susp.lever;
            torque_pair(bodies, rig.swingarm, rig.main_frame, -left * t);
        }
        // Drag at the centre of pressure (a point of the main frame).
        if self.config.aero {
            let a = &self.vehicle.aero;
            let cp = main.position
                + main.rotation
                    * (to_engine(self.layout.centre_of_pressure)
                        - to_engine(self.split.main_frame.centre));
            let v = main.linvel + main.angvel.cross(cp - main.position);
            let f = drag(a.air_density, a.drag_area, v);
            let at = if self.config.drag_at_ground {
                self.ground.probe(cp).point
            } else {
                cp
            };
            bodies[rig.main_frame].add_force_at_point(f, at, false);
        }
        if self.external_torque != Vector::ZERO {
            bodies[rig.main_frame].add_torque(self.external_torque, false);
        }
    }

    /// Integrate over `dt` [s] with `inputs` held, in steps of at most
    /// `config.dt_s`. On failure the machine is left as it was before this
    /// interval and the failure names the time of the failing step.
    pub fn advance(&mut self, inputs: &Inputs, dt: f64) -> Result<(), Failure> {
        if dt.is_nan() || dt <= 0.0 {
            return Ok(());
        }
        let n = (dt / self.config.dt_s - 1e-9).ceil().max(1.0) as usize;
        let n = n.max(self.stiffness_substeps(dt, n));
        let h = dt / n as f64;
        let snapshot = Snapshot {
            sets: self.engine.sets.clone(),
            t: self.t,
            slips: self.slips,
            airborne: self.airborne,
            inputs: self.inputs,
            chatter: self.chatter,
        };
        self.inputs = *inputs;
        for _ in 0..n {
            if let Err(f) = self.step(inputs, h) {
                self.engine.sets = snapshot.sets;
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
                let now = self.wheel_with(w, Some(self.slips[i]));
                let next = relax(self.slips[i], &now.kinematics, self.tires[i].relaxation, h);
                self.slips[i] = next;
                self.wheel_with(w, Some(next))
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
            let finite = b.position.is_finite() && b.linvel.is_finite() && b.angvel.is_finite();
            if !finite
                || b.linvel.length() > DIVERGENCE_SPEED_MPS
                || b.angvel.length() > DIVERGENCE_RATE_RADPS
            {
                return Err(Failure::Diverged { t_s });
            }
        }
        if self.config.tires_enabled {
            let roll = crate::observe::roll_of(self.body(self.rig.main_frame).rotation);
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
}

impl Machine {
    /// For each body: |mass − split mass| [kg] and the largest entry of
    /// |inertia − split inertia| [kg m²] of what rapier actually carries.
    pub fn engine_mass_errors(&self) -> Vec<(f64, f64)> {
        self.inertias
            .iter()
            .map(|&(h, m, i)| {
                let mp = &self.engine.sets.bodies[h].mass_properties().local_mprops;
                let r = mp.reconstruct_inertia_matrix();
                let d = (r - i)
                    .to_cols_array()
                    .iter()
                    .fold(0.0f64, |a, x| a.max(x.abs()));
                ((mp.mass() - m).abs(), d)
            })
            .collect()
    }
}
