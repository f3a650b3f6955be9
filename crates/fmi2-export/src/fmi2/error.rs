//! Why a model refused to initialize (`Model::initialize`, `Table::params`).
//!
//! The layer logs the error's Display with fmi2Error (fmi3Error), as the
//! reason a master reads; the variants let a caller in Rust (a model's own
//! tests, a tool that builds models without a master) tell one parameter
//! refused from a set refused together without reading the message. The
//! model's own error travels boxed as the `source`, so the layer needs to
//! know nothing of how a model checks its parameters: a caller that knows
//! the model downcasts it (`source().downcast_ref::<ItsError>()`).

use std::error::Error;
use std::fmt;

/// A model's own error, as the layer carries it.
pub type BoxError = Box<dyn Error + Send + Sync + 'static>;

/// Why `Model::initialize` (or a row of its table) refused the values.
#[derive(Debug)]
pub enum ModelError {
    /// One parameter's value is refused: the variable's name and the
    /// model's reason (whose message names the parameter itself, so the
    /// Display is the reason alone).
    Parameter { name: String, source: BoxError },
    /// The parameters are refused together: each is in its range, but a
    /// rule between them (a geometry, a curve's breakpoints, a rule table)
    /// does not hold.
    Parameters(BoxError),
    /// The parameters are accepted, but no initial state can be built
    /// from them.
    State(BoxError),
}

impl ModelError {
    /// One parameter, `name`, refused for `reason`.
    pub fn parameter(name: impl Into<String>, reason: impl Into<BoxError>) -> Self {
        ModelError::Parameter {
            name: name.into(),
            source: reason.into(),
        }
    }

    /// The parameters refused together for `reason`.
    pub fn parameters(reason: impl Into<BoxError>) -> Self {
        ModelError::Parameters(reason.into())
    }

    /// No initial state, for `reason`.
    pub fn state(reason: impl Into<BoxError>) -> Self {
        ModelError::State(reason.into())
    }

    /// The refused parameter's name, when one parameter alone is refused.
    pub fn parameter_name(&self) -> Option<&str> {
        match self {
            ModelError::Parameter { name, .. } => Some(name),
            ModelError::Parameters(_) | ModelError::State(_) => None,
        }
    }

    /// The model's own error.
    pub fn reason(&self) -> &(dyn Error + Send + Sync + 'static) {
        match self {
            ModelError::Parameter { source, .. }
            | ModelError::Parameters(source)
            | ModelError::State(source) => source.as_ref(),
        }
    }
}

/// The model's message, unchanged: it is what the FMU has always logged
/// ("initialization failed: {this}") and what tests and scripts read.
impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self.reason(), f)
    }
}

impl Error for ModelError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        Some(self.reason())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, PartialEq)]
    struct Refused(&'static str);
    impl fmt::Display for Refused {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            f.write_str(self.0)
        }
    }
    impl Error for Refused {}

    #[test]
    fn the_message_is_the_models_and_the_source_can_be_downcast() {
        let e = ModelError::parameter("k", Refused("k = -1 must be >= 0"));
        assert_eq!(e.to_string(), "k = -1 must be >= 0");
        assert_eq!(e.parameter_name(), Some("k"));
        let inner = e.source().and_then(|s| s.downcast_ref::<Refused>());
        assert_eq!(inner, Some(&Refused("k = -1 must be >= 0")));
    }

    #[test]
    fn a_message_alone_is_a_reason_too() {
        let e = ModelError::parameters(format!("lb = {} must exceed la", 0.5));
        assert_eq!(e.to_string(), "lb = 0.5 must exceed la");
        assert_eq!(e.parameter_name(), None);
        assert_eq!(
            ModelError::state("no room").to_string(),
            "no room",
            "a state error shows its reason alone"
        );
    }
}
