//! The crate's error type.

/// Everything that can go wrong in `gyrobeam-numerics`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NumericsError {
    /// An argument is out of its domain.
    #[error("{name} must be {requirement}, got {}", crate::compact(.value))]
    InvalidArgument {
        /// The argument's name.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// A counting function never reached the requested root below a finite bound.
    #[error("could not bracket root {root} below {}", crate::compact(.x_max))]
    NoBracket {
        /// The 1-based root number.
        root: usize,
        /// The largest abscissa tried.
        x_max: f64,
    },
    /// A time integration went non-finite or grew by more than $10^{12}$ (an unstable step).
    #[error("integration diverged at t = {} s with step {} s", crate::compact(.time_s), crate::compact(.step_s))]
    Diverged {
        /// Time reached \[s\].
        time_s: f64,
        /// Step used \[s\].
        step_s: f64,
    },
}
