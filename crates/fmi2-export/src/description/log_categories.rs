//! The log categories every model declares: the layer's standard ones
//! (what the runtime in `fmi2::logging` logs under), then the model's own.
//! They live here because they are part of what modelDescription.xml says;
//! the runtime reads them from here.

use super::ModelDescription;

/// Categories the layer itself logs under, declared in every model's XML.
pub const LAYER_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Messages with status fmi2Warning"),
    (
        "logStatusDiscard",
        "Messages with status fmi2Discard (a step that could not be completed)",
    ),
    (
        "logStatusError",
        "Messages with status fmi2Error (always reported, whatever the settings)",
    ),
    (
        "logStatusFatal",
        "Messages with status fmi2Fatal (always reported, whatever the settings)",
    ),
    (
        "logCalls",
        "Every call of an fmi2 function, with its arguments",
    ),
    ("logAll", "Enables every category"),
];

pub const LOG_CALLS: &str = "logCalls";
pub const LOG_ALL: &str = "logAll";

/// The categories of a model as written to its modelDescription.xml: the
/// layer's, then the model's own (a model category repeating a layer name is
/// dropped).
pub fn categories(md: &ModelDescription) -> Vec<(String, String)> {
    let mut all: Vec<(String, String)> = LAYER_CATEGORIES
        .iter()
        .map(|(n, d)| (n.to_string(), d.to_string()))
        .collect();
    for (n, d) in &md.log_categories {
        if !all.iter().any(|(m, _)| m == n) {
            all.push((n.clone(), d.clone()));
        }
    }
    all
}
