//! The names of the machine's modes (weave, wobble, capsize, bounce, …).

use serde::{Deserialize, Serialize};

/// Name of a mode, from its eigenvector and frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Low-frequency roll–yaw–steer oscillation.
    Weave,
    /// Steer-led oscillation above the naming rules' wobble threshold (`WOBBLE_MIN_HZ`).
    Wobble,
    /// Slow roll-led real mode.
    Capsize,
    /// In-plane mode whose kinetic energy is mostly the sprung body's heave
    /// (its mass centre's vertical motion).
    Bounce,
    /// In-plane mode whose kinetic energy is mostly the main frame's pitch.
    Pitch,
    /// Oscillation whose kinetic energy is mostly a suspension travel (the
    /// unsprung masses on the tires).
    WheelHop,
    /// Real mode whose kinetic energy is mostly a suspension travel.
    Suspension,
    /// Tire lag: a lateral mode led by the relaxed slips, or an in-plane
    /// mode whose energy is mostly the wheels' spin and the treads' (the
    /// spin oscillating against the tread, or the tread relaxing).
    Relaxation,
    /// Real in-plane mode led by the wheels, with more energy in their spin
    /// than in their treads.
    WheelSpin,
    /// In-plane mode whose kinetic energy is mostly surge (the forward speed).
    Longitudinal,
    /// Anything else.
    Other,
}
