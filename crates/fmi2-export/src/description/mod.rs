//! The variable table of a model and everything generated from it.
//!
//! One table per model (built by `Model::description()`) is the single source
//! of truth: the runtime uses it to check value references, causality and
//! variability, and the same table is written out as modelDescription.xml.
//! The GUID is a hash of the generated XML (without the GUID attribute), so
//! the XML and the binary can never disagree.

mod table;
pub mod units;
pub mod validate;
pub mod xml;
pub use table::*;
pub use xml::{fmt_real, generate, Generated};
