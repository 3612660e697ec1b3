//! The crate's error type.

/// Everything that can go wrong in `gyrobeam-fe`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FeError {
    /// The continuum model failed validation.
    #[error(transparent)]
    Pde(#[from] gyrobeam_pde::PdeError),
    /// An argument is out of its domain.
    #[error("{name} must be {requirement}, got {value}")]
    InvalidArgument {
        /// The argument's name (a CLI flag or a field).
        name: &'static str,
        /// The offending value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// A mass matrix is not positive definite (e.g. the lumped model without rotor
    /// transverse inertia has a massless rotation).
    #[error("the {which} mass matrix is not positive definite")]
    SingularMass {
        /// `"bending"` or `"torsion"`.
        which: &'static str,
    },
    /// A root search failed to bracket a frequency.
    #[error("could not bracket mode {mode} below {omega_max_rad_s} rad/s")]
    NoBracket {
        /// The 1-based mode number.
        mode: usize,
        /// The largest frequency tried [rad/s].
        omega_max_rad_s: f64,
    },
    /// An integration went non-finite (an unstable step).
    #[error("integration diverged at t = {time_s} s with step {step_s} s")]
    Diverged {
        /// Time reached \[s\].
        time_s: f64,
        /// Step used \[s\].
        step_s: f64,
    },
}

/// Checks that a mesh has at least one element.
pub(crate) fn require_elements(elements: usize) -> Result<(), FeError> {
    if elements == 0 {
        Err(FeError::InvalidArgument {
            name: "elements",
            value: 0.0,
            requirement: ">= 1",
        })
    } else {
        Ok(())
    }
}
