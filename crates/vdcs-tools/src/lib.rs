//! The tools on top of the vdcs_crash FMUs.
//!
//! - [`packaging`]: which FMUs the project ships and where they are written;
//! - [`master`]: the FMI 2.0 importer and co-simulation master, the crate
//!   `fmi2_master` (re-exported: the study is written against it);
//! - [`study`]: the paper's study through the packed FMUs;
//! - [`coupled`]: the plant and controllers coupled in pure Rust (no FMI).
//!
//! The FMU library and the export layer are named by their crates,
//! `vdcs_crash` and `fmi2_export`: the tools depend on them, never the
//! other way round.
pub mod coupled;
pub use fmi2_master as master;
pub mod packaging;
pub mod study;
