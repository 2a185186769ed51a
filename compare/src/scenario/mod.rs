//! What is asked of a run: the manoeuvre file, its profiles, the rider, the
//! road, drive-split sweeps, the documented ranges and the run budgets.
//! May use `observation` (the rider reads it), `vehicle`, `symbolic`'s option
//! enums and `multibody::road`; nothing else of the crate.

pub mod budget;
pub mod cascade;
pub mod check;
pub mod distribution;
pub mod drive_control;
pub mod expected;
pub mod manoeuvre;
pub mod pid;
pub mod profile;
pub mod ranges;
pub mod rider;
pub mod road_file;
pub mod sweep;
pub mod traction;
