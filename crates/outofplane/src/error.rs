//! The error type of the out-of-plane response.

/// Everything that can go wrong building or solving the out-of-plane problem.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum OutOfPlaneError {
    /// From the continuum model (invalid parameters).
    #[error(transparent)]
    Model(#[from] gyrobeam_pde::PdeError),
    /// A numerical argument violates its requirement.
    #[error("{name} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidArgument {
        /// Name of the argument, e.g. `duration_s`.
        name: String,
        /// The rejected value.
        value: f64,
        /// The requirement.
        requirement: &'static str,
    },
    /// A spin-history file is malformed.
    #[error("line {line}: {message}")]
    Csv {
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The eigenvalue scan did not find the requested number of modes.
    #[error("found only {found} of {requested} elastic modes below beta L = {}", gyrobeam_numerics::compact(.limit))]
    ModesNotFound {
        /// Modes found.
        found: usize,
        /// Modes requested.
        requested: usize,
        /// Upper end of the scan.
        limit: f64,
    },
}
