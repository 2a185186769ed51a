//! Generated straight-line equations (see [`crate::codegen`]); the files
//! here are written by the generator and checked by a test, never edited.

pub mod thin;
pub mod thin_rhs;
pub mod toroidal;
pub mod toroidal_rhs;
pub mod toroidal_transfer_rhs;
