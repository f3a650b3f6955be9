//! The tools on top of the vdcs_crash FMUs.
//!
//! - [`packaging`]: which FMUs the project ships and where they are written;
//! - [`master`]: the project's own FMI 2.0 importer and co-simulation master;
//! - [`study`]: the paper's study through the packed FMUs.
//!
//! The FMU library and the export layer are named by their crates,
//! `vdcs_crash` and `fmi2_export`: the tools depend on them, never the
//! other way round.
pub mod master;
pub mod packaging;
pub mod study;
