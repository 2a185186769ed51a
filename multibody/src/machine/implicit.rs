//! The tires' slip damper stepped implicitly (issue 23, item 3). With steady
//! slips the tire law is a damper c = K/|Vx| on each contact's slip velocity,
//! which the explicit step takes only below h = 2 m|Vx|/K. Here a step's Fx,
//! Fy are the law's at the step's *end* slip velocities (backward Euler on
//! the slip damper): a trial step with the present forces F₀ gives the end
//! slip velocities v_trial, and four more trial steps the contacts'
//! mobility A (slip-velocity change per unit impulse): how other forces
//! would move them, so the end slips solve v = v_trial + h A (F(v) − F₀),
//! by Newton's method on the tire law alone (no more rapier steps).
//!
//! F: the four forces (rear, front × heading, lateral); v: the slip
//! velocities. A steady state (v_trial = v now) keeps its forces exactly;
//! the mobility only shapes how a transient decays, and as K → ∞ the step
//! enforces rolling without slip, as the Whipple model does.

use rapier3d_f64::na::{Matrix2, Matrix4, Vector4};
use vehicle::WheelId;

use crate::actuation::Inputs;
use crate::chatter::STIFFNESS_PROBE_SLIP;
use crate::machine::Machine;
use crate::slip::{Kinematics, MIN_SLIP_SPEED_MPS, steady};
use crate::wheel::{TireSetup, WheelEval};

/// The end slips' equation not solved within its budget.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ImplicitError {
    /// Newton iterations taken [-].
    pub iterations: usize,
    /// Residual left, largest component [m/s].
    pub residual: f64,
}

/// Impulse probe of the mobility: a force this fraction of the tire's load
/// (at least 1 N) held over the trial step [-].
const MOBILITY_PROBE_LOAD_FRACTION: f64 = 1e-3;
/// Newton iterations the end slips may take [-].
pub(crate) const IMPLICIT_BUDGET: usize = 50;
/// Halvings of a Newton step its line search may take [-].
const LINE_SEARCH_HALVINGS: usize = 30;
/// Residual of the end slips' equation that ends the iteration: this plus
/// [`IMPLICIT_RELATIVE_TOLERANCE`] of the trial's largest slip velocity
/// [m/s]. Near round-off, because the step map's finite differences
/// (perturbations of 1e-6 of a 5 m/s state) see the residual as noise: at
/// 1e-10 m/s it mixed the capsize and surge eigenvectors where their
/// eigenvalues meet.
pub(crate) const IMPLICIT_TOLERANCE_MPS: f64 = 1e-14;
/// Relative part of the residual that ends the iteration [-].
pub(crate) const IMPLICIT_RELATIVE_TOLERANCE: f64 = 1e-12;

impl Machine {
    /// Replace `wheels`' Fx, Fy by the implicit step's for a step of `h` [s]
    /// under `inputs`; the queued forces are left as the trial set them.
    pub(crate) fn implicit_slip_forces(
        &mut self,
        inputs: &Inputs,
        wheels: &mut [WheelEval; 2],
        h: f64,
    ) -> Result<(), ImplicitError> {
        let delta = self.implicit_correction(inputs, wheels, h)?;
        for (i, e) in wheels.iter_mut().enumerate() {
            e.forces.x += delta[2 * i];
            e.forces.y += delta[2 * i + 1];
        }
        Ok(())
    }

    /// The correction ΔF of `wheels`' forces (rear Fx, Fy, front Fx, Fy) for
    /// a step of `h` [s] (module doc) [N].
    fn implicit_correction(
        &mut self,
        inputs: &Inputs,
        wheels: &[WheelEval; 2],
        h: f64,
    ) -> Result<Vector4<f64>, ImplicitError> {
        let slip_trial = self.trial_end_slip(inputs, wheels, h);
        // The mobility, column by column: the end slips' response to an
        // impulse at each contact, from a trial step each (the step is
        // linear in the applied forces). Measured, not assembled from the
        // mass matrix: rapier's step treats the gyroscopic terms implicitly,
        // and at K = 1e7 the stiff damper needs A to better than 1/(h A C).
        let mut mobility = Matrix4::zeros();
        for col in 0..4 {
            let (i, k) = (col / 2, col % 2);
            let push = MOBILITY_PROBE_LOAD_FRACTION * wheels[i].load.abs().max(1.0);
            let mut pushed = *wheels;
            if k == 0 {
                pushed[i].forces.x += push;
            } else {
                pushed[i].forces.y += push;
            }
            let end = self.trial_end_slip(inputs, &pushed, h);
            mobility.set_column(col, &((end - slip_trial) / (push * h)));
        }
        let laws = [0, 1].map(|i| Law {
            setup: &self.desc.tires[i],
            eval: &wheels[i],
            config: &self.desc.config,
        });
        let forces_now = Vector4::new(
            wheels[0].forces.x,
            wheels[0].forces.y,
            wheels[1].forces.x,
            wheels[1].forces.y,
        );
        let end = solve_end_slip(&laws, &mobility, h, &slip_trial, &forces_now)?;
        Ok(force_of(&laws, &end) - forces_now)
    }

    /// Slip velocities at the end of a trial step of `h` [s] from the
    /// present state with `wheels`' forces under `inputs`; the state is kept.
    fn trial_end_slip(&mut self, inputs: &Inputs, wheels: &[WheelEval; 2], h: f64) -> Vector4<f64> {
        self.apply_forces(inputs, wheels);
        let mut trial = self.state.sets.clone();
        self.stepper.step(&mut trial, h);
        let now = std::mem::replace(&mut self.state.sets, trial);
        let ends = WheelId::BOTH.map(|w| self.touch(w).kinematics);
        self.state.sets = now;
        slip_vector(ends.map(|k| (k.vsx, k.vsy)))
    }
}

/// One tire's law at the present contact, as a function of its slip
/// velocities (the forward speed, load, camber and μ held over the step).
struct Law<'a> {
    setup: &'a TireSetup,
    eval: &'a WheelEval,
    config: &'a crate::config::Config,
}

impl Law<'_> {
    /// (Fx, Fy) at slip velocities (vₛx, vₛy) [N]; zero off the road.
    fn force(&self, vsx: f64, vsy: f64) -> (f64, f64) {
        let e = self.eval;
        if !self.config.tires_enabled || e.load <= 0.0 {
            return (0.0, 0.0);
        }
        let s = steady(&Kinematics {
            vx: e.kinematics.vx,
            vsx,
            vsy,
        });
        let slip = vehicle::tire::Slip {
            lambda: s.lambda,
            alpha: s.tan_alpha.atan(),
            camber: e.contact.camber,
        };
        let f = crate::tire::evaluate(
            self.config.tire_law,
            &self.setup.params,
            &self.setup.combined,
            self.setup.radius,
            e.load,
            &slip,
            e.mu,
        );
        (f.x, f.y)
    }

    /// ∂(Fx, Fy)/∂(vₛx, vₛy) at (vₛx, vₛy) by central differences of
    /// [`STIFFNESS_PROBE_SLIP`] of slip [N per m/s].
    fn slope(&self, vsx: f64, vsy: f64) -> Matrix2<f64> {
        let d = STIFFNESS_PROBE_SLIP * self.eval.kinematics.vx.abs().max(MIN_SLIP_SPEED_MPS);
        let (xp, xm) = (self.force(vsx + d, vsy), self.force(vsx - d, vsy));
        let (yp, ym) = (self.force(vsx, vsy + d), self.force(vsx, vsy - d));
        Matrix2::new(xp.0 - xm.0, yp.0 - ym.0, xp.1 - xm.1, yp.1 - ym.1) / (2.0 * d)
    }
}

/// Forces of both tires at slip velocities `v` [N].
fn force_of(laws: &[Law<'_>; 2], v: &Vector4<f64>) -> Vector4<f64> {
    let (r, f) = (laws[0].force(v[0], v[1]), laws[1].force(v[2], v[3]));
    Vector4::new(r.0, r.1, f.0, f.1)
}

/// The law's slope C of both tires at `v`, block-diagonal [N per m/s].
fn slope_of(laws: &[Law<'_>; 2], v: &Vector4<f64>) -> Matrix4<f64> {
    let mut c = Matrix4::zeros();
    for (i, law) in laws.iter().enumerate() {
        c.fixed_view_mut::<2, 2>(2 * i, 2 * i)
            .copy_from(&law.slope(v[2 * i], v[2 * i + 1]));
    }
    c
}

/// The end slip velocities v of the implicit step: v = v_trial + h A (F(v) − F_now),
/// by Newton's method from v_trial with a halving line search on the
/// residual, within [`IMPLICIT_BUDGET`] iterations.
fn solve_end_slip(
    laws: &[Law<'_>; 2],
    mobility: &Matrix4<f64>,
    h: f64,
    trial: &Vector4<f64>,
    forces_now: &Vector4<f64>,
) -> Result<Vector4<f64>, ImplicitError> {
    let residual = |v: &Vector4<f64>| v - trial - mobility * (force_of(laws, v) - forces_now) * h;
    let tolerance = IMPLICIT_TOLERANCE_MPS + IMPLICIT_RELATIVE_TOLERANCE * trial.amax();
    let mut v = *trial;
    let mut g = residual(&v);
    for iterations in 0..IMPLICIT_BUDGET {
        if g.amax() <= tolerance {
            return Ok(v);
        }
        let jacobian = Matrix4::identity() - mobility * slope_of(laws, &v) * h;
        let Some(step) = jacobian.lu().solve(&g) else {
            return Err(ImplicitError {
                iterations,
                residual: g.amax(),
            });
        };
        let mut scale = 1.0;
        for _ in 0..LINE_SEARCH_HALVINGS {
            let next = v - step * scale;
            let gn = residual(&next);
            if gn.amax() < g.amax() {
                (v, g) = (next, gn);
                break;
            }
            scale *= 0.5;
        }
        if scale < 0.5f64.powi(LINE_SEARCH_HALVINGS as i32 - 1) {
            break;
        }
    }
    if g.amax() <= tolerance {
        Ok(v)
    } else {
        Err(ImplicitError {
            iterations: IMPLICIT_BUDGET,
            residual: g.amax(),
        })
    }
}

/// Rear (x, y), front (x, y) as one vector.
fn slip_vector(v: [(f64, f64); 2]) -> Vector4<f64> {
    Vector4::new(v[0].0, v[0].1, v[1].0, v[1].1)
}
