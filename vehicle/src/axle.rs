//! Pairs of rear and front items ([`Axle`]) and the wheel names ([`WheelId`]).

use serde::{Deserialize, Serialize};

/// A pair of rear and front items.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle<T> {
    pub rear: T,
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
    Rear,
    Front,
}

impl WheelId {
    /// Both wheels, rear first.
    pub const BOTH: [WheelId; 2] = [WheelId::Rear, WheelId::Front];
}
