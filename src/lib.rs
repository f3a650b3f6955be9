//! 6-DOF vehicle crash model of Elkady & Elmarakbi (2012) with its vehicle
//! dynamics control systems, exported as FMI 2.0 Co-Simulation FMUs.
//!
//! - [`physics`]: the crash plant, pure Rust;
//! - [`control`]: ABS and fuzzy active suspension, pure Rust;
//! - [`models`]: one file per FMU, mapping FMI variables to the above;
//! - [`fmi2`]: the generic FMI 2.0 export layer (knows nothing about crashes);
//! - [`description`]: the variable table and the modelDescription.xml made from it;
//! - [`packaging`]: writes the .fmu archives;
//! - [`master`]: the project's own FMI 2.0 importer and co-simulation master;
//! - [`study`]: the paper's study through the packed FMUs.
pub mod control;
pub mod description;
pub mod fmi2;
pub mod master;
pub mod models;
pub mod packaging;
pub mod physics;
pub mod study;
