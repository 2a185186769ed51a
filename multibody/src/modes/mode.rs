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
    /// Vertical motion of the main frame (on the tires / the suspension).
    Bounce,
    /// Pitch of the main frame.
    Pitch,
    /// Oscillation led by the suspension travel (unsprung masses on the tires).
    WheelHop,
    /// Real mode led by the suspension travel.
    Suspension,
    /// Mode led by the relaxed tire slips (tire lag).
    Relaxation,
    /// Fast real mode led by the wheel spin rates.
    WheelSpin,
    /// Slow mode led by the forward speed.
    Longitudinal,
    /// Anything else.
    Other,
}
