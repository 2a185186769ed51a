//! The machine read as an observation (through the [`View`] the observer
//! uses), its energies, momentum and mass centre, and the check of the mass
//! properties rapier carries against the split's.

use vehicle::WheelId;

use crate::actuation::Inputs;
use crate::axes::to_engine;
use crate::config::Suspension;
use crate::engine::BodyState;
use crate::machine::Machine;
use crate::observe::{
    BodyMass, Constants, DragSetup, Energy, Joints, Observation, View, angular_momentum, energy,
    mass_centre, observe,
};
use crate::wheel::WheelEval;

impl Machine {
    /// For each body: |mass − split mass| [kg] and the largest entry of
    /// |inertia − split inertia| [kg m²] of what rapier actually carries.
    pub fn engine_mass_errors(&self) -> Vec<(f64, f64)> {
        self.desc
            .inertias
            .iter()
            .map(|&(h, m, i)| {
                let mp = &self.state.sets.bodies[h].mass_properties().local_mprops;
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

impl Machine {
    /// Everything observable now, under the last inputs.
    pub fn observe(&self) -> Observation {
        observe(self)
    }

    /// Mechanical energy now [J].
    pub fn energy(&self) -> Energy {
        energy(self)
    }

    /// Total angular momentum about the machine's mass centre, paper axes [N m s].
    pub fn angular_momentum(&self) -> [f64; 3] {
        angular_momentum(self)
    }

    /// Mass centre of the whole machine (every body), paper axes [m].
    pub fn mass_centre(&self) -> [f64; 3] {
        mass_centre(self)
    }
}

impl View for Machine {
    fn time(&self) -> f64 {
        self.state.t
    }

    fn inputs(&self) -> Inputs {
        self.state.inputs
    }

    fn main_frame(&self) -> BodyState {
        self.body(self.desc.rig.main_frame)
    }

    fn masses(&self) -> Vec<BodyMass> {
        let r = &self.desc.rig;
        let rear = [
            Some(r.main_frame),
            r.rider,
            r.swingarm,
            Some(r.rear_wheel),
            r.flywheel,
        ];
        self.desc
            .inertias
            .iter()
            .map(|&(h, mass, inertia)| BodyMass {
                state: self.body(h),
                mass,
                inertia,
                rear_frame: rear.contains(&Some(h)),
            })
            .collect()
    }

    fn wheels(&self) -> [WheelEval; 2] {
        WheelId::BOTH.map(|w| self.wheel(w))
    }

    fn joints(&self) -> Joints {
        Joints {
            steer: self.coord(self.desc.rig.steer),
            steer_rate: self.rate(self.desc.rig.steer),
            fork_travel: self.fork_state().0,
            swingarm_travel: self.swingarm_state().0,
            flywheel_rate: self.desc.rig.flywheel_dof.map_or(0.0, |d| self.rate(d)),
        }
    }

    fn constants(&self) -> Constants {
        let d = &*self.desc;
        let c = &d.config;
        Constants {
            h: d.vehicle.geometry.h,
            gravity: -d.gravity.z,
            drag: c.aero.then(|| DragSetup {
                air_density: d.vehicle.aero.air_density,
                drag_area: d.vehicle.aero.drag_area,
                centre_of_pressure: to_engine(d.layout.centre_of_pressure)
                    - to_engine(d.split.main_frame.centre),
            }),
            springs: (c.suspension == Suspension::Free).then_some((d.susp.fork, d.susp.swingarm)),
            tires: c
                .tires_enabled
                .then(|| [d.tires[0].radial_stiffness, d.tires[1].radial_stiffness]),
        }
    }
}
