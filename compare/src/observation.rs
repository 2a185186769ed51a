//! The signals every plant reports at one instant ([`Observation`], with a
//! [`WheelSignals`] per tire): what the rider, the run, the analyses and the
//! outputs read. A leaf: it uses nothing of the crate.

pub use symbolic::sim::{Observation, WheelSignals};
