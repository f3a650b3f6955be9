//! The tools on top of the vdcs_crash FMUs.
//!
//! - [`packaging`]: which FMUs the project ships and where they are written;
//! - [`master`]: the project's own FMI 2.0 importer and co-simulation master;
//! - [`study`]: the paper's study through the packed FMUs.
//!
//! The FMU library (`vdcs_crash`) and the export layer (`fmi2_export`) are
//! re-exported under their module names, so the tools name them as before.
pub mod master;
pub mod packaging;
pub mod study;
pub use fmi2_export::{description, fmi2};
pub use vdcs_crash::{control, models, physics};
