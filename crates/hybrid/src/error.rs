//! The crate's error type.

/// Everything that can go wrong in `gyrobeam-hybrid`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum HybridError {
    /// A parameter or argument is out of its domain.
    #[error("{name} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidParameter {
        /// Dotted field name (`hub.mass_kg`) or argument name (`modes`).
        name: String,
        /// The offending value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The configuration file is not valid JSON or does not match the schema.
    #[error("line {line}, column {column}: {message}")]
    Config {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The parser's description.
        message: String,
    },
    /// A mass matrix that must be positive definite is not.
    #[error("the {which} mass matrix is not positive definite")]
    SingularMass {
        /// Which matrix.
        which: &'static str,
    },
    /// From the numerics crate (time integration).
    #[error(transparent)]
    Numerics(#[from] gyrobeam_numerics::NumericsError),
}
