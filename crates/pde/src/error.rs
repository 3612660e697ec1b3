//! The error type of the continuum model.

/// Everything that can go wrong when building or evaluating the continuum model.
///
/// Every variant carries structured fields so that a caller (the CLI in particular)
/// can name the offending input without parsing a message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PdeError {
    /// A physical parameter violates its requirement (finite, positive, ...).
    #[error("{field} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidParameter {
        /// Dotted path of the parameter, e.g. `beam.gj_n_m2`.
        field: String,
        /// The rejected value.
        value: f64,
        /// The requirement, e.g. `> 0` or `finite and >= 0`.
        requirement: &'static str,
    },
    /// A required parameter is absent from a model file.
    #[error("{field} is missing")]
    MissingField {
        /// Dotted path of the missing parameter.
        field: String,
    },
    /// A model file contains a key this version does not know (usually a typo).
    #[error("{field} is not a known field (expected one of: {expected})")]
    UnknownField {
        /// Dotted path of the unknown key.
        field: String,
        /// The keys that are accepted at that level.
        expected: &'static str,
    },
    /// A key appears twice in one object of a model file (a JSON parser would keep the
    /// last one silently).
    #[error("{field} is given twice (each key may appear once)")]
    DuplicateKey {
        /// Dotted path of the repeated key.
        field: String,
    },
    /// A parameter is present but is not a JSON number.
    #[error("{field} must be a number, got {found}")]
    NotANumber {
        /// Dotted path of the parameter.
        field: String,
        /// The JSON text that was found instead.
        found: String,
    },
    /// The model file is not valid JSON.
    #[error("malformed JSON at line {line}, column {column}: {message}")]
    Json {
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        column: usize,
        /// The parser's description.
        message: String,
    },
    /// A frequency or spin argument is unusable (not finite, or negative where it must not be).
    #[error("{name} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidArgument {
        /// Name of the argument, e.g. `omega_rad_s`.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The requirement.
        requirement: &'static str,
    },
    /// The null vector of the boundary matrix could not be determined (the frequency
    /// passed is not a natural frequency, or two modes coincide).
    #[error("no unique mode shape at {} rad/s: smallest singular value ratio {ratio:e}", gyrobeam_numerics::compact(.omega_rad_s))]
    NotAnEigenvalue {
        /// The frequency that was passed.
        omega_rad_s: f64,
        /// Ratio of the smallest to the second smallest singular value of the boundary matrix.
        ratio: f64,
    },
}
