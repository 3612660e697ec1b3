//! The error type of the structure crate.

/// Everything that can go wrong when reading, validating or solving a structure model.
///
/// The `Display` form is one line that starts with the dotted path of the offending field,
/// e.g. `beams[2].section_y: parallel to the beam axis`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum StructureError {
    /// The text is not JSON.
    #[error("line {line} column {column}: {message}")]
    Json {
        /// Line of the error (1-based).
        line: usize,
        /// Column of the error (1-based).
        column: usize,
        /// The parser's description.
        message: String,
    },
    /// A field of the model file is invalid.
    #[error("{field}: {reason}")]
    Invalid {
        /// Dotted path of the field, e.g. `beams[2].section_y`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A file the model points at could not be read.
    #[error("{field}: {path}: {message}")]
    Io {
        /// The model key that names the file.
        field: String,
        /// The file.
        path: String,
        /// The operating system's description.
        message: String,
    },
    /// A solver option or request is invalid (not a model field).
    #[error("{option}: {reason}")]
    Request {
        /// The option, e.g. `modes`.
        option: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A numerical step failed (a matrix that must be positive definite is not, ...).
    #[error("{what}: {reason}")]
    Numerical {
        /// The step.
        what: String,
        /// What happened.
        reason: String,
    },
}

impl StructureError {
    /// An invalid field.
    pub(crate) fn invalid(field: impl Into<String>, reason: impl Into<String>) -> Self {
        StructureError::Invalid {
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// The same error with `parent.` before its field path (an error of a nested list).
    pub(crate) fn under(self, parent: &str) -> Self {
        match self {
            StructureError::Invalid { field, reason } => StructureError::Invalid {
                field: format!("{parent}.{field}"),
                reason,
            },
            other => other,
        }
    }
}
