//! The error type of the exact method.

/// Everything that can go wrong when building or solving an exact frame model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ExactError {
    /// A field of the frame description is out of its domain.
    #[error("{field}: {reason}")]
    InvalidField {
        /// Dotted path of the field, e.g. `members[2].section_y`.
        field: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The model uses a feature the exact method cannot take.
    #[error("{field}: {reason} (not supported by the exact method)")]
    Unsupported {
        /// The field that carries the feature.
        field: String,
        /// What is not supported.
        reason: String,
    },
    /// An argument of a solver call is out of its domain.
    #[error("{name} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidArgument {
        /// Argument name.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The domain.
        requirement: &'static str,
    },
    /// A request the structure crate's rules refuse (an unknown rotor, a speed above its
    /// limit), with its typed parameter.
    #[error(transparent)]
    Structure(#[from] gyrobeam_structure::StructureError),
    /// The count did not reach the requested number of frequencies below the largest
    /// frequency tried.
    #[error("found only {found} of {requested} natural frequencies below {} rad/s", gyrobeam_numerics::compact(.omega_max_rad_s))]
    TooFewRoots {
        /// Number requested.
        requested: usize,
        /// Number found.
        found: usize,
        /// Largest frequency tried [rad/s].
        omega_max_rad_s: f64,
    },
}

impl gyrobeam_structure::ParamError for ExactError {
    fn param(&self) -> Option<&gyrobeam_structure::Param> {
        match self {
            ExactError::Structure(e) => e.param(),
            _ => None,
        }
    }
}

pub(crate) fn invalid(field: impl Into<String>, reason: impl Into<String>) -> ExactError {
    ExactError::InvalidField {
        field: field.into(),
        reason: reason.into(),
    }
}
