//! The error type of the floating-frame computations.

/// Everything that can go wrong when describing a body or computing its frames.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FramesError {
    /// A body needs at least two mass elements with positive total mass.
    #[error("a body needs at least {required} mass elements, got {found}")]
    TooFewElements {
        /// Minimum number of elements.
        required: usize,
        /// Number given.
        found: usize,
    },
    /// A numerical input violates its requirement.
    #[error("{field} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidValue {
        /// Dotted path of the value, e.g. `elements[3].mass_kg`.
        field: String,
        /// The rejected value.
        value: f64,
        /// The requirement, e.g. `finite and > 0`.
        requirement: &'static str,
    },
    /// A deformation sample does not have one displacement per element.
    #[error("{field} has {found} displacements, expected {expected} (one per element)")]
    LengthMismatch {
        /// Dotted path of the array.
        field: String,
        /// Number found.
        found: usize,
        /// Number of elements.
        expected: usize,
    },
    /// The undeformed body has equal in-plane principal moments, so the principal-axis
    /// frame is undefined.
    #[error("principal axes undefined: in-plane second moments are equal ({} kg m^2 each) and the product of inertia is zero", gyrobeam_numerics::compact(.moment_kg_m2))]
    IsotropicInertia {
        /// The common second moment.
        moment_kg_m2: f64,
    },
    /// The inertia about the centre of mass vanished (all mass at one point).
    #[error("polar moment of inertia about the centre of mass is {} kg m^2 at path parameter {}", gyrobeam_numerics::compact(.polar_kg_m2), gyrobeam_numerics::compact(.parameter))]
    DegenerateInertia {
        /// The polar moment.
        polar_kg_m2: f64,
        /// Where along the path.
        parameter: f64,
    },
    /// A body file could not be parsed.
    #[error("{field}: {message}")]
    Parse {
        /// Where in the file (dotted path), or `body` for malformed JSON.
        field: String,
        /// What is wrong.
        message: String,
    },
}
