//! The workbench's models as FMI 3.0 co-simulation FMUs (docs/fmu.md).
//!
//! Built as a cdylib, this crate is the FMU's binary: the FMI 3.0 C
//! functions ([`abi`], [`unsupported`]) over one [`instance::Instance`],
//! which steps the catalogue's `StepPlant` (the one way a model is built).
//! As an rlib it makes the FMU file ([`package`]): the model description
//! from the signal table ([`description`], [`variables`]), the vehicle and
//! the [`settings`] as resources. Rooms: `variables` and `log` use nothing
//! here; `settings` nothing; `description` uses `variables`, `settings`,
//! `log`; `instance` uses `variables`, `settings`, `log`; `abi` uses
//! `instance`, `log`, `settings`, `variables`; `unsupported` uses `abi`,
//! `instance`, `log`; `package` uses `description`, `settings`.

pub mod abi;
pub mod description;
pub mod instance;
pub mod log;
pub mod package;
pub mod settings;
pub mod unsupported;
pub mod variables;

pub use package::{FmuSpec, PackageError, binary_beside, write_fmu};
