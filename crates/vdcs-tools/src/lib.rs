//! The tools on top of the vdcs_crash FMUs.
//!
//! - [`packaging`]: which FMUs the project ships and where they are written;
//! - [`master`]: the project's own FMI 2.0 importer and co-simulation master;
//! - [`study`]: the paper's study through the packed FMUs.
//!
//! The FMU library's modules are re-exported under their names; the export
//! layer is named by its crate, `fmi2_export`.
pub mod master;
pub mod packaging;
pub mod study;
pub use vdcs_crash::{control, models, physics};
