//! Where a mode's energy sits: the machine's kinetic energy, split over
//! the motions that name the in-plane modes, and the energy its tire treads
//! store.
//!
//! The kinetic energy of a mode with velocity components v (the reduced
//! state's rates) is T = ½ vᴴ M v, M = Σ_b J_bᵀ diag(m_b, I_b) J_b over the
//! machine's bodies, J_b their velocity Jacobians, read from the machine by
//! setting each rate in turn (the body velocities are linear in the
//! generalized velocities, so unit rates are exact). It is split over the
//! coordinates w = S v by co-energy, T_k = ½ Re(w_k* p_k) with the conjugate
//! momenta p = S⁻ᵀ M v, which sums to T. S replaces the main frame's forward
//! and vertical velocity by the sprung body's mass centre's (main frame,
//! rider, steering head, flywheel: König, no cross term with the pitch) and
//! the spins relative to the carriers by the wheels' absolute spins, so that
//! a wheel rolling on while its swingarm swings carries no spin energy.
//! Each tread stores C σ s² / 2 per relaxed slip s (slip stiffness C of the
//! machine's tire law at the operating point, relaxation length σ).
//!
//! Displacements and rates need no relative weight: in a mode the rates are
//! λ times the displacements, and energy is what makes mass, inertia and
//! slip commensurate. The springs' potential energy is not used: a spring
//! between the sprung body and a wheel names neither (in bounce it is the
//! suspension that deflects while the sprung body moves).

use rapier3d_f64::na::{Complex, DMatrix, DVector};
use rapier3d_f64::prelude::RigidBodyHandle;

use crate::engine::Sets;
use crate::machine::Machine;
use crate::modes::state::{self, Component};
use crate::observe::{BodyMass, View};

/// Where energy sits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    /// Fore-aft motion of the sprung body's mass centre.
    Surge,
    /// Vertical motion of the sprung body's mass centre.
    Heave,
    /// Pitch of the main frame.
    Pitch,
    /// Fork travel (sliders and front wheel).
    FrontTravel,
    /// Swingarm travel (swingarm and rear wheel).
    RearTravel,
    /// Absolute spin of the wheels (and the flywheel geared to the rear).
    Spin,
    /// Relaxed longitudinal slips (tread deflection).
    Tread,
    /// Lateral (mirror-odd) motion: lateral velocity, roll, yaw, steer and
    /// the relaxed lateral slips.
    Lateral,
}

/// The groups, in the order of [`Shares`]' array.
pub const GROUPS: [Group; 8] = [
    Group::Surge,
    Group::Heave,
    Group::Pitch,
    Group::FrontTravel,
    Group::RearTravel,
    Group::Spin,
    Group::Tread,
    Group::Lateral,
];

/// A mode's energy fractions, one per [`GROUPS`] entry, summing to one [-].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Shares(pub [f64; GROUPS.len()]);

impl Shares {
    /// The share of group `g` [-].
    pub fn get(&self, g: Group) -> f64 {
        let i = GROUPS.iter().position(|&k| k == g);
        i.map_or(0.0, |i| self.0[i])
    }
}

/// The group of a rate component (in the coordinates w).
fn group(c: Component) -> Option<Group> {
    use Component::*;
    match c {
        U => Some(Group::Surge),
        W => Some(Group::Heave),
        PitchRate => Some(Group::Pitch),
        ForkRate => Some(Group::FrontTravel),
        SwingarmRate => Some(Group::RearTravel),
        RearSpin | FrontSpin => Some(Group::Spin),
        V | RollRate | YawRate | SteerRate => Some(Group::Lateral),
        _ => None,
    }
}

/// The machine's kinetic energy and tread energy as quadratic forms on its
/// reduced state, in the coordinates of the groups.
#[derive(Debug, Clone, PartialEq)]
pub struct ModalEnergy {
    /// State index and group of each rate component.
    rates: Vec<(usize, Group)>,
    /// S: the rates to the group coordinates w [-, m, rad].
    to_groups: DMatrix<f64>,
    /// S⁻ᵀ M: the rates to the momenta conjugate to w [kg, kg m, kg m²].
    momenta: DMatrix<f64>,
    /// State index, group and tread energy per squared slip, C σ / 2 [J].
    treads: Vec<(usize, Group, f64)>,
}

/// Rows of one body in the velocity Jacobian: linear, then angular velocity,
/// engine axes (x forward, y left, z up).
const BODY_ROWS: usize = 6;
/// Row of the forward velocity in a body's rows (engine x).
const FORWARD: usize = 0;
/// Row of the upward velocity in a body's rows (engine z).
const UP: usize = 2;
/// Row of the angular velocity about engine y, a wheel's axle in straight
/// running, in a body's rows.
const SPIN_AXIS: usize = 4;

/// One body's velocity (linear, angular; engine axes) at the machine's state.
fn velocity(b: &BodyMass) -> [f64; BODY_ROWS] {
    let (l, a) = (b.state.linvel, b.state.angvel);
    [l.x, l.y, l.z, a.x, a.y, a.z]
}

impl ModalEnergy {
    /// The forms of machine `m` about its operating point: the reduced
    /// state `z` in `layout` on the settled world `sets` (a
    /// `jacobian::Nominal`'s); the machine is left set to it.
    pub fn of(m: &mut Machine, sets: &Sets, layout: &state::StateLayout, z: &[f64]) -> Self {
        let rates: Vec<(usize, Group)> = layout
            .components
            .iter()
            .enumerate()
            .filter_map(|(i, &c)| group(c).map(|g| (i, g)))
            .collect();
        let n = rates.len();
        state::set(m, sets, layout, z);
        let base: Vec<[f64; BODY_ROWS]> = m.masses().iter().map(velocity).collect();
        // Velocity Jacobian of every body: 6 rows per body, one column per rate.
        let mut jac = DMatrix::zeros(BODY_ROWS * base.len(), n);
        for (col, &(i, _)) in rates.iter().enumerate() {
            let mut zi = z.to_vec();
            zi[i] += 1.0;
            state::set(m, sets, layout, &zi);
            for (b, body) in m.masses().iter().enumerate() {
                for (r, (x, x0)) in velocity(body).iter().zip(&base[b]).enumerate() {
                    jac[(BODY_ROWS * b + r, col)] = x - x0;
                }
            }
        }
        state::set(m, sets, layout, z);
        let bodies = m.masses();
        let mut mass = DMatrix::zeros(n, n);
        for (b, body) in bodies.iter().enumerate() {
            let r = rapier3d_f64::math::Matrix::from_quat(body.state.rotation);
            let inertia = r * body.inertia * r.transpose();
            let mut d = DMatrix::zeros(BODY_ROWS, BODY_ROWS);
            for k in 0..3 {
                d[(k, k)] = body.mass;
                for l in 0..3 {
                    d[(3 + k, 3 + l)] = inertia.col(l)[k];
                }
            }
            let jb = jac.rows(BODY_ROWS * b, BODY_ROWS);
            mass += jb.transpose() * d * jb;
        }
        let to_groups = Self::coordinates(m, &rates, layout, &jac);
        let momenta = to_groups
            .clone()
            .try_inverse()
            .expect("group coordinates independent")
            .transpose()
            * mass;
        Self {
            rates,
            to_groups,
            momenta,
            treads: Self::treads(m, layout),
        }
    }

    /// S: identity, but the forward and vertical rates are the sprung body's
    /// mass centre's and the spins the wheels' absolute spins (their angular
    /// velocity about the axle, engine y at straight running).
    fn coordinates(
        m: &Machine,
        rates: &[(usize, Group)],
        layout: &state::StateLayout,
        jac: &DMatrix<f64>,
    ) -> DMatrix<f64> {
        let n = rates.len();
        // `Machine::masses` lists the bodies in the order of `inertias`.
        let handles: Vec<RigidBodyHandle> = m.desc.inertias.iter().map(|&(h, _, _)| h).collect();
        let row_of = |h: RigidBodyHandle| {
            handles
                .iter()
                .position(|&k| k == h)
                .expect("a body of the machine")
        };
        let r = &m.desc.rig;
        let sprung: Vec<usize> = [
            Some(r.main_frame),
            r.rider,
            Some(r.steering_head),
            r.flywheel,
        ]
        .into_iter()
        .flatten()
        .map(row_of)
        .collect();
        let sprung_mass: f64 = sprung.iter().map(|&b| m.desc.inertias[b].1).sum();
        let centre = |axis: usize| {
            let mut row = DMatrix::zeros(1, n);
            for &b in &sprung {
                row += jac.rows(BODY_ROWS * b + axis, 1) * (m.desc.inertias[b].1 / sprung_mass);
            }
            row
        };
        let mut s = DMatrix::identity(n, n);
        for (k, &(i, _)) in rates.iter().enumerate() {
            let row = match layout.components[i] {
                Component::U => centre(FORWARD),
                Component::W => centre(UP),
                Component::RearSpin => jac
                    .rows(BODY_ROWS * row_of(r.rear_wheel) + SPIN_AXIS, 1)
                    .into(),
                Component::FrontSpin => jac
                    .rows(BODY_ROWS * row_of(r.front_wheel) + SPIN_AXIS, 1)
                    .into(),
                _ => continue,
            };
            s.row_mut(k).copy_from(&row);
        }
        s
    }

    /// The treads' energy per squared relaxed slip at the operating point
    /// (the machine set to it): C σ / 2 for each relaxed slip component.
    fn treads(m: &Machine, layout: &state::StateLayout) -> Vec<(usize, Group, f64)> {
        use Component::*;
        let wheels = m.wheels();
        let law = m.desc.config.tire_law;
        layout
            .components
            .iter()
            .enumerate()
            .filter_map(|(i, &c)| {
                let (w, lateral) = match c {
                    RearLambda => (0, false),
                    RearTanAlpha => (0, true),
                    FrontLambda => (1, false),
                    FrontTanAlpha => (1, true),
                    _ => return None,
                };
                let ts = &m.desc.tires[w];
                let (kx, ky) = crate::chatter::slip_stiffness(law, ts, &wheels[w]);
                let (sx, sy) = ts.relaxation;
                Some(if lateral {
                    (i, Group::Lateral, 0.5 * ky.abs() * sy)
                } else {
                    (i, Group::Tread, 0.5 * kx.abs() * sx)
                })
            })
            .collect()
    }

    /// Where the energy of the mode with state eigenvector `x` sits.
    pub fn shares(&self, x: &DVector<Complex<f64>>) -> Shares {
        let v = DVector::from_iterator(self.rates.len(), self.rates.iter().map(|&(i, _)| x[i]));
        let cx = |a: &DMatrix<f64>| a.map(|e| Complex::new(e, 0.0));
        let w = cx(&self.to_groups) * &v;
        let p = cx(&self.momenta) * &v;
        let mut e = [0.0; GROUPS.len()];
        let slot = |g: Group| GROUPS.iter().position(|&k| k == g).expect("a group");
        for (k, &(_, g)) in self.rates.iter().enumerate() {
            e[slot(g)] += 0.5 * (w[k].conj() * p[k]).re;
        }
        for &(i, g, c) in &self.treads {
            e[slot(g)] += c * x[i].norm_sqr();
        }
        let total: f64 = e.iter().sum();
        if total > 0.0 && total.is_finite() {
            Shares(e.map(|x| x / total))
        } else {
            Shares::default()
        }
    }
}
