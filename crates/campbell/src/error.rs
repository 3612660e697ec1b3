//! The error type of the root finder.

use gyrobeam_pde::PdeError;

/// Everything that can go wrong when finding natural frequencies.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CampbellError {
    /// The model or an argument was rejected by the continuum model.
    #[error(transparent)]
    Pde(#[from] PdeError),
    /// A spin specification could not be parsed or is empty.
    #[error("{spec:?} is not a spin specification: {reason} (expected W or START:STOP:COUNT)")]
    SpinSpec {
        /// The text that was given.
        spec: String,
        /// What is wrong with it.
        reason: String,
    },
    /// A spin rate is not finite.
    #[error("spin must be finite, got {}", gyrobeam_numerics::compact(.value))]
    InvalidSpin {
        /// The rejected value [rad/s].
        value: f64,
    },
    /// The number of requested modes is zero.
    #[error("the number of modes must be >= 1, got {value}")]
    InvalidModeCount {
        /// The rejected value.
        value: usize,
    },
    /// A frequency bound is not finite and positive.
    #[error("the frequency bound must be finite and > 0, got {}", gyrobeam_numerics::compact(.value))]
    InvalidBound {
        /// The rejected value [rad/s].
        value: f64,
    },
    /// The root count did not reach the requested number of modes below the largest
    /// representable frequency (should not happen for a valid model).
    #[error("found only {found} of {requested} natural frequencies below {} rad/s", gyrobeam_numerics::compact(.omega_max_rad_s))]
    TooFewRoots {
        /// Number requested.
        requested: usize,
        /// Number found.
        found: usize,
        /// Largest frequency tried [rad/s].
        omega_max_rad_s: f64,
    },
    /// A natural frequency lies below the smallest frequency the search represents with
    /// full precision (a nonzero spin so small that the nutation root is subnormal).
    #[error(
        "mode {index} at spin {spin_rad_s:e} rad/s lies below {bound_rad_s:e} rad/s, outside the \
         normal f64 range: the spin magnitude is too small for this model (0 is exact)"
    )]
    FrequencyUnderflow {
        /// Mode number, 1-based.
        index: usize,
        /// The spin rate [rad/s].
        spin_rad_s: f64,
        /// The smallest frequency searched [rad/s].
        bound_rad_s: f64,
    },
    /// A sweep would compute more frequencies than
    /// [`MAX_SWEEP_ENTRIES`](crate::sweep::MAX_SWEEP_ENTRIES).
    #[error("{spins} spins x {modes} modes exceeds the limit of {limit} frequencies per sweep")]
    TooLarge {
        /// Number of spins requested.
        spins: usize,
        /// Number of modes requested.
        modes: usize,
        /// The limit on their product.
        limit: usize,
    },
}
