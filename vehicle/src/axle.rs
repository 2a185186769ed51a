//! Pairs of rear and front items ([`Axle`]) and the wheel names ([`WheelId`]).

use serde::{Deserialize, Serialize};

/// A pair of rear and front items.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle<T> {
    /// The rear wheel's item.
    pub rear: T,
    /// The front wheel's item.
    pub front: T,
}

impl<T> Axle<T> {
    /// The item of one wheel.
    pub fn get(&self, w: WheelId) -> &T {
        match w {
            WheelId::Rear => &self.rear,
            WheelId::Front => &self.front,
        }
    }
}

/// Which wheel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WheelId {
    /// The rear wheel (contact P).
    Rear,
    /// The front wheel (contact S), on the steered front frame.
    Front,
}

impl WheelId {
    /// Both wheels, rear first.
    pub const BOTH: [WheelId; 2] = [WheelId::Rear, WheelId::Front];
}
