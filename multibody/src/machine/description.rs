//! The machine's description: everything fixed once it is built (the
//! vehicle, the configuration in force, the layout, mass split, suspension
//! laws, ground, tire set-ups, the rig's handles and the body inertias).
//! Shared, never changed: machines built from one description differ only
//! in their [`crate::machine::State`].

use rapier3d_f64::math::{Matrix, Vector};
use rapier3d_f64::prelude::RigidBodyHandle;
use vehicle::{Vehicle, WheelId};

use crate::axes::tensor_to_engine;
use crate::bodies::{Split, check_principal_frames, split, split_welded};
use crate::config::{
    Config, EQUIVALENT_RADIAL_DAMPING_RATIO, EQUIVALENT_RADIAL_STIFFNESS_SCALE, Suspension, TireLaw,
};
use crate::engine::Engine;
use crate::error::BuildError;
use crate::joints::{Rig, build};
use crate::layout::Layout;
use crate::road::{Ground, Road};
use crate::suspension::{Suspensions, suspensions};
use crate::wheel::TireSetup;

/// What a machine is built from and never changes while it runs.
#[derive(Debug, Clone)]
pub struct Description {
    pub(crate) vehicle: Vehicle,
    /// The configuration in force (after the equivalence overrides).
    pub(crate) config: Config,
    pub(crate) layout: Layout,
    pub(crate) split: Split,
    pub(crate) susp: Suspensions,
    pub(crate) ground: Ground,
    pub(crate) tires: [TireSetup; 2],
    /// Handles of the bodies and DOFs; every world built from this
    /// description ([`Description::world`]) has exactly these.
    pub(crate) rig: Rig,
    /// Body-local inertia tensors (engine axes) and masses, for energy and momentum.
    pub(crate) inertias: Vec<(RigidBodyHandle, f64, Matrix)>,
    /// Gravity, engine axes [m/s²] (zero when the configuration turns it off).
    pub(crate) gravity: Vector,
}

fn config_error(field: &str, value: f64, rule: &str) -> BuildError {
    BuildError::Config {
        field: field.to_string(),
        value: format!("{value}"),
        rule: rule.to_string(),
    }
}

impl Description {
    /// Describe the machine of a validated vehicle (with a `[multibody]`
    /// section) under a configuration, checking the configuration.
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
        if config.implicit_slip && config.relaxation {
            return Err(config_error(
                "implicit_slip",
                1.0,
                "needs relaxation off: it steps the steady slips' damper, and relaxed slips are already integrated exactly",
            ));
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
        // The free cut is checked whatever the suspension, so that a file
        // is refused by both machines alike (a frame of 1e30 kg has no
        // principal frame as cut for the free machine).
        let free = split(vehicle, &spec, &layout)?;
        check_principal_frames(&free)?;
        // Welded on request only (`Config::weld_locked_parts`): rapier's
        // linearization of a spinning child's Coriolis term costs in
        // proportion to the axle's offset from its parent's mass centre,
        // which the weld moves away (`tests/conservation.rs`: dL/dt = τ to
        // 4.5e-4 of |L| at 1 ms with 7 links, 1.49e-3 welded;
        // `tests/composite_momentum.rs`, docs/multibody-performance.md).
        let split = if config.weld_locked_parts {
            if config.suspension != Suspension::Locked {
                return Err(config_error(
                    "weld_locked_parts",
                    1.0,
                    "needs the suspension locked: a free swingarm or fork cannot be welded",
                ));
            }
            let welded = split_welded(vehicle, &spec, &layout)?;
            check_principal_frames(&welded)?;
            welded
        } else {
            free
        };
        let susp = suspensions(vehicle, &spec, &split, &layout);
        let ground = Ground::new(&config.road);
        let gravity = if config.gravity {
            -crate::axes::UP * vehicle.gravity
        } else {
            Vector::ZERO
        };
        let (_, rig) = world(vehicle, &config, &split, &layout, &susp, gravity);
        let mut inertias = vec![(rig.main_frame, split.main_frame)];
        if let Some(h) = rig.swingarm {
            inertias.push((h, split.swingarm));
        }
        inertias.push((rig.rear_wheel, split.rear_wheel));
        inertias.push((rig.steering_head, split.steering_head));
        if let Some(h) = rig.sliders {
            inertias.push((h, split.sliders));
        }
        inertias.push((rig.front_wheel, split.front_wheel));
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
        Ok(Self {
            vehicle: vehicle.clone(),
            config,
            layout,
            split,
            susp,
            ground,
            tires,
            rig,
            inertias,
            gravity,
        })
    }

    /// The same machine on `road`: only the ground and the configuration's
    /// road change (nothing else of the description depends on the road).
    pub fn on_road(&self, road: &Road) -> Result<Self, BuildError> {
        if let Err((field, value, rule)) = road.check() {
            return Err(config_error(&field, value, &rule));
        }
        let mut d = self.clone();
        d.config.road = road.clone();
        d.ground = Ground::new(road);
        Ok(d)
    }

    /// The configuration in force (after the equivalence overrides).
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The vehicle the machine was built from.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// A fresh world of this machine in its build configuration (a fresh
    /// pipeline too), with its rig's handles.
    pub(crate) fn world(&self) -> (Engine, Rig) {
        world(
            &self.vehicle,
            &self.config,
            &self.split,
            &self.layout,
            &self.susp,
            self.gravity,
        )
    }
}

/// Build the bodies and joints of the machine in a fresh world.
fn world(
    vehicle: &Vehicle,
    config: &Config,
    split: &Split,
    layout: &Layout,
    susp: &Suspensions,
    gravity: Vector,
) -> (Engine, Rig) {
    let mut engine = Engine::new(gravity, config.substeps);
    let locked = config.suspension == Suspension::Locked;
    let rig = build(
        &mut engine,
        split,
        layout,
        susp,
        locked,
        vehicle.flywheels.rear.ratio,
    );
    (engine, rig)
}
