//! The variable table of a model and everything generated from it.
//!
//! One table per model (built by `Model::description()`) is the single source
//! of truth: the runtime uses it to check value references, causality and
//! variability, and the same table is written out as modelDescription.xml.
//! The GUID is a hash of the generated XML (without the GUID attribute), so
//! the XML and the binary can never disagree. The XML itself is written
//! through `schema`, the serde types of modelDescription.xml that an
//! importer (the crate fmi2-master) reads with, and the FMI 3.0 one through
//! `schema3`, which shares its common elements.

pub mod log_categories;
pub mod schema;
pub mod schema3;
mod table;
pub mod units;
pub mod validate;
pub mod xml;
pub use schema::fmt_real;
pub mod xml3;
pub use table::*;
pub use xml::{generate, Generated};

#[cfg(test)]
mod tests {
    /// The description is the bottom of the layer: the runtime (`fmi2`)
    /// and the packager use it, never the other way round, so that the XML
    /// can be generated (and reasoned about) without the runtime. Only the
    /// tests may use the conformance model of `fmi2`.
    #[test]
    fn depends_on_nothing_else_in_the_crate() {
        let sources = [
            ("mod.rs", include_str!("mod.rs")),
            ("table.rs", include_str!("table.rs")),
            ("units.rs", include_str!("units.rs")),
            ("log_categories.rs", include_str!("log_categories.rs")),
            ("schema.rs", include_str!("schema.rs")),
            ("schema3.rs", include_str!("schema3.rs")),
            ("validate.rs", include_str!("validate.rs")),
            ("xml.rs", include_str!("xml.rs")),
            ("xml3.rs", include_str!("xml3.rs")),
        ];
        for (file, text) in sources {
            let code = text.split("#[cfg(test)]").next().unwrap_or(text);
            for forbidden in ["crate::fmi2", "crate::packaging", "super::super"] {
                assert!(
                    !code.contains(forbidden),
                    "description/{file} uses {forbidden} outside its tests"
                );
            }
        }
    }
}
