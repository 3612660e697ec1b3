//! The crate's error type.

pub use gyrobeam_structure::{Param, ParamError};

/// Everything that can go wrong in `gyrobeam-response`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ResponseError {
    /// The closed-form beam model failed validation.
    #[error(transparent)]
    Pde(#[from] gyrobeam_pde::PdeError),
    /// The finite-element model could not be built.
    #[error(transparent)]
    Fe(#[from] gyrobeam_fe::FeError),
    /// The closed-form spectrum could not be computed.
    #[error(transparent)]
    Campbell(#[from] gyrobeam_campbell::CampbellError),
    /// The structure model could not be reduced.
    #[error(transparent)]
    Structure(#[from] gyrobeam_structure::StructureError),
    /// A numeric argument is out of its domain.
    #[error("{name}: must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
    InvalidArgument {
        /// The argument (a request parameter or a field).
        name: Param,
        /// The offending value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// A spin above the beam model's limit ([`crate::thesis::beam_spin_limit_rad_s`]).
    #[error(
        "{option}: |{}| rad/s exceeds the limit of {limit_rad_s:.3e} rad/s for the beam model \
         ({:e} x min(L sqrt(EI m), sqrt(GJ I_P)) / I_S; README: Input domain)",
        gyrobeam_numerics::compact(.spin_rad_s.abs()),
        .ratio
    )]
    SpinAboveLimit {
        /// The parameter that gave the speed.
        option: Param,
        /// The speed \[rad/s\].
        spin_rad_s: f64,
        /// Its limit \[rad/s\].
        limit_rad_s: f64,
        /// The gyroscopic ratio the limit allows (`MAX_BEAM_GYROSCOPIC_RATIO`).
        ratio: f64,
    },
    /// A named input, output, rotor or node does not exist.
    #[error("{field}: unknown {what} `{name}` (known: {known})")]
    UnknownName {
        /// The field or parameter that named it.
        field: Param,
        /// What kind of thing (`output`, `rotor`, `node`, ...).
        what: &'static str,
        /// The name given.
        name: String,
        /// The names that exist, comma separated.
        known: String,
    },
    /// A line of sight has no terms.
    #[error("{field}: a line of sight needs at least one term")]
    EmptyLineOfSight {
        /// The field or parameter naming it.
        field: Param,
    },
    /// Matrix dimensions do not agree.
    #[error("{what}: expected {expected} rows/columns, got {got}")]
    DimensionMismatch {
        /// Which matrix or vector.
        what: String,
        /// The size it must have.
        expected: usize,
        /// The size it has.
        got: usize,
    },
    /// A request whose work exceeds its limit ([`crate::limits`]).
    #[error(
        "{option}: {what} = {work:.2e} exceeds the limit of {limit:.1e} (README: Input domain)"
    )]
    TooMuchWork {
        /// The parameter whose value sets the work.
        option: Param,
        /// What was counted, e.g. `2000 frequencies x 1 transfer functions x 228^2`.
        what: String,
        /// The work.
        work: f64,
        /// Its limit.
        limit: f64,
    },
    /// A `START:STOP:COUNT` grid with more points than [`crate::limits::MAX_GRID_POINTS`].
    #[error("{option}: COUNT must be at most {limit}, got {count}")]
    GridTooLarge {
        /// The parameter giving the grid.
        option: Param,
        /// Its COUNT, as written.
        count: String,
        /// The limit.
        limit: usize,
    },
    /// A request refused for a reason of its own (an unordered grid, a load that is not
    /// finite at the top speed, too many roots).
    #[error("{param}: {reason}")]
    Refused {
        /// The parameter.
        param: Param,
        /// Why.
        reason: String,
    },
    /// More elastic modes were asked for than the model has.
    #[error("modes {requested}: this model has only {available} elastic modes (its {dofs} degrees of freedom less {rigid} rigid motions)")]
    TooManyModes {
        /// Elastic modes asked for.
        requested: usize,
        /// Elastic modes the model has.
        available: usize,
        /// Its degrees of freedom.
        dofs: usize,
        /// Its rigid motions.
        rigid: usize,
    },
    /// The mass matrix is not positive definite.
    #[error("the mass matrix is not positive definite")]
    SingularMass,
    /// A supplied rigid-body motion is not a null vector of the stiffness.
    #[error("rigid motion {index}: K r / (|K| |r|) = {residual:e}, not a rigid motion")]
    NotRigid {
        /// Its column.
        index: usize,
        /// The relative residual.
        residual: f64,
    },
    /// A linear solve met a singular matrix (a frequency at an undamped resonance).
    #[error("singular dynamic stiffness at {} rad/s (an undamped resonance)", gyrobeam_numerics::compact(.omega_rad_s))]
    Singular {
        /// The frequency \[rad/s\].
        omega_rad_s: f64,
    },
    /// A root search did not converge.
    #[error("critical-speed search for mode {mode} did not converge near {} rad/s", gyrobeam_numerics::compact(.speed_rad_s))]
    NoConvergence {
        /// The mode number (1-based).
        mode: usize,
        /// Where \[rad/s\].
        speed_rad_s: f64,
    },
    /// Writing an export failed.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
}

impl ParamError for ResponseError {
    fn param(&self) -> Option<&Param> {
        const MODES: &Param = &Param::Modes;
        match self {
            ResponseError::Structure(e) => e.param(),
            ResponseError::InvalidArgument { name: p, .. }
            | ResponseError::SpinAboveLimit { option: p, .. }
            | ResponseError::UnknownName { field: p, .. }
            | ResponseError::EmptyLineOfSight { field: p }
            | ResponseError::TooMuchWork { option: p, .. }
            | ResponseError::GridTooLarge { option: p, .. }
            | ResponseError::Refused { param: p, .. } => Some(p),
            ResponseError::TooManyModes { .. } => Some(MODES),
            _ => None,
        }
    }
}

/// Checks a number is finite and inside `[lo, hi)` (`hi` exclusive when `open_hi`).
pub(crate) fn check_range(
    name: impl Into<Param>,
    value: f64,
    lo: f64,
    hi: f64,
    requirement: &'static str,
) -> Result<(), ResponseError> {
    if value.is_finite() && value >= lo && value < hi {
        Ok(())
    } else {
        Err(ResponseError::InvalidArgument {
            name: name.into(),
            value,
            requirement,
        })
    }
}
