//! Suspension springs and dampers: laws, static sag, locking.
//!
//! Both suspensions are measured by a compression x from full extension:
//! - fork: the slider's travel up the steering axis [m];
//! - swingarm: the vertical wheel travel at the static position, x = L θ,
//!   θ the swingarm's rotation (axle up) from full extension and L the
//!   horizontal pivot-to-axle lever there. The shock is a torsional spring
//!   at the pivot with the file's rates at the wheel: k L², c L², preload
//!   torque F₀ L (exact at the static position, linear in θ).
//!
//! Force (fork) or force at the wheel (swingarm): F = F₀ + k x + c ẋ for x ≥ 0;
//! the travel ends are joint limits, and reaching full compression ends a
//! run as `suspension_bottomed`. The static sag follows from the static
//! loads: the part of Z not carried by the unsprung weight, along the fork
//! (times cos ε) or about the pivot.

use vehicle::Vehicle;
use vehicle::multibody_spec::MultibodySpec;

use crate::bodies::Split;
use crate::layout::Layout;

/// One suspension's law in its compression coordinate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Law {
    /// Stiffness k [N/m].
    pub stiffness: f64,
    /// Damping c [N s/m].
    pub damping: f64,
    /// Preload F₀ at full extension [N].
    pub preload: f64,
    /// Travel from full extension to bottoming [m].
    pub travel: f64,
    /// Static compression (sag) that balances the static load [m]; may lie
    /// outside [0, travel] when the spring cannot hold the machine.
    pub sag: f64,
}

impl Law {
    /// Force (or force at the wheel) at compression `x` [m] and rate `rate`
    /// [m/s], damping on or off [N].
    pub fn force(&self, x: f64, rate: f64, damped: bool) -> f64 {
        let damping = if damped { self.damping * rate } else { 0.0 };
        self.preload + self.stiffness * x + damping
    }
    /// Spring energy at compression `x` relative to full extension [J].
    pub fn energy(&self, x: f64) -> f64 {
        self.preload * x + 0.5 * self.stiffness * x * x
    }
    /// Compression the machine starts from: the sag within the travel [m].
    pub fn start(&self) -> f64 {
        self.sag.clamp(0.0, self.travel)
    }
}

/// The two suspensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Suspensions {
    /// Fork, along the steering axis.
    pub fork: Law,
    /// Swingarm, at the wheel.
    pub swingarm: Law,
    /// Horizontal pivot-to-axle lever L [m].
    pub lever: f64,
}

/// The suspension laws and their static sags.
pub fn suspensions(
    v: &Vehicle,
    spec: &MultibodySpec,
    split: &Split,
    layout: &Layout,
) -> Suspensions {
    let g = v.gravity;
    let loads = v.static_loads();
    let f = &spec.fork;
    let unsprung_front = split.sliders.mass + split.front_wheel.mass;
    let along_fork = (loads.front - unsprung_front * g) * layout.caster.cos();
    let fork = Law {
        stiffness: f.stiffness,
        damping: f.damping,
        preload: f.preload,
        travel: f.travel,
        sag: (along_fork - f.preload) / f.stiffness,
    };
    let s = &spec.swingarm;
    let lever = layout.swingarm_lever;
    let torque = loads.rear * lever
        - split.rear_wheel.mass * g * lever
        - split.swingarm.mass * g * s.mass_centre_fraction * lever;
    let at_wheel = torque / lever;
    let swingarm = Law {
        stiffness: s.stiffness,
        damping: s.damping,
        preload: s.preload,
        travel: s.travel,
        sag: (at_wheel - s.preload) / s.stiffness,
    };
    Suspensions {
        fork,
        swingarm,
        lever,
    }
}
