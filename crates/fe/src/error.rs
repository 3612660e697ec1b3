//! The crate's error type.

/// Everything that can go wrong in `gyrobeam-fe`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FeError {
    /// The continuum model failed validation.
    #[error(transparent)]
    Pde(#[from] gyrobeam_pde::PdeError),
    /// The closed form (a reference or an initial state) failed.
    #[error(transparent)]
    Campbell(#[from] gyrobeam_campbell::CampbellError),
    /// A results file could not be read.
    #[error("{}{message}", if *line > 0 { format!("line {line}: ") } else { String::new() })]
    Csv {
        /// 1-based line number in the file (0 for the file as a whole).
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// More modes were requested than the discretisation has.
    #[error("modes {requested}: this model has only {available} modes (nutation, {bending} bending, {torsion} torsion, from its {dofs} degrees of freedom)")]
    TooManyModes {
        /// Modes requested.
        requested: usize,
        /// Natural frequencies the model has at nonzero spin.
        available: usize,
        /// Elastic bending modes.
        bending: usize,
        /// Elastic torsion modes.
        torsion: usize,
        /// Degrees of freedom (bending plus torsion).
        dofs: usize,
    },
    /// An argument is out of its domain.
    #[error("{name} must be {requirement}, got {}", gyrobeam_numerics::compact(.value))]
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
    /// The lumped chain's rotor tilt inertia is too small against the beam to be resolved
    /// ([`crate::lumped::MIN_ROTOR_TILT_RATIO`]).
    #[error("rotor.transverse_inertia_kg_m2 {transverse_inertia_kg_m2:e} is {ratio:.3e} x beam.mass_per_length_kg_m beam.length_m^3, below the lumped model's limit {limit:e} (its tip rotation is lost to rounding): use 0 (condensed exactly) or the consistent model")]
    RotorTiltUnresolved {
        /// $I_T$ \[kg m^2\].
        transverse_inertia_kg_m2: f64,
        /// $I_T / (mL^3)$.
        ratio: f64,
        /// The smallest ratio resolved.
        limit: f64,
    },
    /// A root search failed to bracket a frequency.
    #[error("could not bracket mode {mode} below {} rad/s", gyrobeam_numerics::compact(.omega_max_rad_s))]
    NoBracket {
        /// The 1-based mode number.
        mode: usize,
        /// The largest frequency tried [rad/s].
        omega_max_rad_s: f64,
    },
    /// A time step longer than the run: no step would be taken.
    #[error("dt_s {} must not exceed t_end_s {} (no step would be taken)", gyrobeam_numerics::compact(.dt_s), gyrobeam_numerics::compact(.t_end_s))]
    StepTooLong {
        /// The step \[s\].
        dt_s: f64,
        /// The run length \[s\].
        t_end_s: f64,
    },
    /// A time step so small that the run would take too many steps.
    #[error("dt_s {dt_s:e} is too small: t_end_s {} would take more than {max_steps:e} steps", gyrobeam_numerics::compact(.t_end_s))]
    TooManySteps {
        /// The step \[s\].
        dt_s: f64,
        /// The run length \[s\].
        t_end_s: f64,
        /// The limit.
        max_steps: f64,
    },
    /// A damping ratio so large that the most damped mode decays faster than the step can
    /// follow ([`crate::experiment::check_damping`]).
    #[error(
        "damping ratio {} is too large for the {integrator} step {} s: mode {} rad/s would decay at {} rad/s, beyond {} / dt = {} rad/s (damping ratio {})",
        gyrobeam_numerics::compact(.damping_ratio),
        gyrobeam_numerics::compact(.dt_s),
        four_digits(*.omega_rad_s),
        four_digits(*.rate_rad_s),
        four_digits(*.bound),
        four_digits(.bound / .dt_s),
        if *.max_damping_ratio > 1.0 { format!("at most {}", four_digits(*.max_damping_ratio)) } else { "below 1 at this step".to_string() }
    )]
    DampingTooLarge {
        /// The damping ratio asked for.
        damping_ratio: f64,
        /// The step \[s\].
        dt_s: f64,
        /// The integrator's name (`rk4` or `midpoint`).
        integrator: &'static str,
        /// Natural frequency of the most damped kept mode \[rad/s\].
        omega_rad_s: f64,
        /// Its fast decay rate $\omega(\zeta + \sqrt{\zeta^2 - 1})$ \[rad/s\].
        rate_rad_s: f64,
        /// The largest decay rate times step the integrator follows.
        bound: f64,
        /// The largest damping ratio the step follows (1 when only underdamped ratios do).
        max_damping_ratio: f64,
    },
    /// An integration went non-finite (an unstable step).
    #[error("integration diverged at t = {} s with step {} s", gyrobeam_numerics::compact(.time_s), gyrobeam_numerics::compact(.step_s))]
    Diverged {
        /// Time reached \[s\].
        time_s: f64,
        /// Step used \[s\].
        step_s: f64,
    },
}

/// `x` (finite, > 0) cut to four significant digits toward zero, written compactly: a
/// limit so written is never above the exact one.
fn four_digits(x: f64) -> String {
    if !(x.is_finite() && x > 0.0) {
        return gyrobeam_numerics::compact(x).to_string();
    }
    let unit = 10f64.powf(x.log10().floor() - 3.0);
    let cut: f64 = format!("{:.3e}", (x / unit).floor() * unit)
        .parse()
        .unwrap_or(x);
    gyrobeam_numerics::compact(cut).to_string()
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
