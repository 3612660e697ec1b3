//! The solver of a structure model file's Campbell diagram or complex modes: the exact
//! dynamic-stiffness method ([`crate::exact::ExactStructure`]) where the model allows it,
//! else finite elements ([`gyrobeam_structure::StructureAnalysis`]). One rule for the
//! command line (`--method`, `--keep`) and the Python package (`method=`, `keep=`).

use gyrobeam_exact::{ExactError, ExactStructure};
use gyrobeam_structure::{Param, ParamError, StructureModel};

/// A solver of structure models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Exact dynamic stiffness of uniform members (every root certified by the count).
    Exact,
    /// Finite elements (frozen modes of the mesh, reduced).
    Fe,
}

impl Method {
    /// The names [`Method::parse`] accepts.
    pub const NAMES: [&'static str; 2] = ["exact", "fe"];

    /// `"exact"` or `"fe"`.
    pub fn parse(text: &str) -> Result<Method, SolverError> {
        match text {
            "exact" => Ok(Method::Exact),
            "fe" => Ok(Method::Fe),
            _ => Err(SolverError::UnknownMethod {
                given: text.to_string(),
            }),
        }
    }
}

/// Why no solver was chosen.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SolverError {
    /// Frozen modes kept (`keep`) with the exact method, which has none.
    #[error("keep: only for method fe (the exact method has no frozen modes)")]
    KeepWithExact,
    /// The exact method was asked for a model it cannot take.
    #[error("method exact: {reason}")]
    ExactRefused {
        /// Why (the field that carries the feature).
        reason: ExactError,
    },
    /// The model could not be prepared for the exact method (not a missing feature).
    #[error(transparent)]
    Exact(#[from] ExactError),
    /// A method name that is not one of [`Method::NAMES`].
    #[error("method: unknown method \"{given}\" (one of: exact, fe)")]
    UnknownMethod {
        /// The name given.
        given: String,
    },
    /// A request the structure crate refuses (a count or speed out of range, an unknown
    /// part, work above its limit), with its typed parameter.
    #[error(transparent)]
    Request(#[from] gyrobeam_structure::StructureError),
    /// Parts named to drive without speeds to drive them at.
    #[error("rotor: names the parts that spin drives; give spin too (without it every rotor and CMG runs at its file speed)")]
    PartsWithoutSpins,
    /// Too many shape samples along the members for one exact modes report.
    #[error("modes {modes} x points {points} x {beams} beams = {samples} shape samples exceeds the limit of {limit}")]
    TooManySamples {
        /// Modes requested.
        modes: usize,
        /// Points per member.
        points: usize,
        /// Members of the model.
        beams: usize,
        /// Their product.
        samples: usize,
        /// [`crate::MAX_MODE_SAMPLES`].
        limit: usize,
    },
}

impl ParamError for SolverError {
    fn param(&self) -> Option<&Param> {
        match self {
            SolverError::KeepWithExact => Some(&Param::Keep),
            SolverError::ExactRefused { .. } | SolverError::UnknownMethod { .. } => {
                Some(&Param::Method)
            }
            SolverError::Exact(e) => e.param(),
            SolverError::Request(e) => e.param(),
            SolverError::PartsWithoutSpins => Some(&Param::Rotor),
            SolverError::TooManySamples { .. } => Some(&Param::Modes),
        }
    }

    fn render(&self, name: &dyn Fn(&Param) -> String) -> String {
        match self {
            SolverError::KeepWithExact => format!(
                "{}: only for {} fe (the exact method has no frozen modes)",
                name(&Param::Keep),
                name(&Param::Method)
            ),
            SolverError::TooManySamples {
                modes,
                points,
                beams,
                samples,
                limit,
            } => format!(
                "{} {modes} x {} {points} x {beams} beams = {samples} shape samples exceeds the limit of {limit}",
                name(&Param::Modes),
                name(&Param::Points)
            ),
            SolverError::Exact(e) => e.render(name),
            SolverError::Request(e) => e.render(name),
            SolverError::PartsWithoutSpins => format!(
                "{}: names the parts that {spin} drives; give {spin} too (without it every rotor \
                 and CMG runs at its file speed)",
                name(&Param::Rotor),
                spin = name(&Param::Spin)
            ),
            _ => gyrobeam_structure::render_leading(self.to_string(), self.param(), name),
        }
    }
}

/// The solver chosen for a request: `method` if given, else exact where the model allows
/// it and no finite-element option (`keep`) is given. `exact` prepares the model for the
/// exact method (called only if that method is chosen or tried); its result is returned
/// as `Some`, `None` meaning finite elements.
pub fn choose<E>(
    method: Option<Method>,
    keep: bool,
    exact: impl FnOnce() -> Result<E, ExactError>,
) -> Result<Option<E>, SolverError> {
    match method {
        Some(Method::Fe) => Ok(None),
        Some(Method::Exact) if keep => Err(SolverError::KeepWithExact),
        Some(Method::Exact) => exact()
            .map(Some)
            .map_err(|reason| SolverError::ExactRefused { reason }),
        None if keep => Ok(None),
        None => match exact() {
            Ok(e) => Ok(Some(e)),
            Err(ExactError::Unsupported { .. }) => Ok(None),
            Err(e) => Err(e.into()),
        },
    }
}

/// [`choose`] with the model prepared by [`ExactStructure::new`].
pub fn choose_for(
    model: &StructureModel,
    method: Option<Method>,
    keep: bool,
) -> Result<Option<Box<ExactStructure>>, SolverError> {
    choose(method, keep, || ExactStructure::new(model).map(Box::new))
}

/// Refuses exact modes of `model` sampled at `points` along each member whose samples
/// (modes x points x members) exceed [`crate::MAX_MODE_SAMPLES`].
pub fn check_exact_samples(
    model: &StructureModel,
    modes: usize,
    points: usize,
) -> Result<(), SolverError> {
    let beams = model.beams().len();
    let samples = modes.saturating_mul(points).saturating_mul(beams.max(1));
    if samples > crate::MAX_MODE_SAMPLES {
        return Err(SolverError::TooManySamples {
            modes,
            points,
            beams,
            samples,
            limit: crate::MAX_MODE_SAMPLES,
        });
    }
    Ok(())
}

/// Why critical speeds on a structure's branches could not be found.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OrdersError<E: std::error::Error + 'static> {
    /// The solver failed at one speed of the scan.
    #[error(transparent)]
    Solver(E),
    /// The orders or the scan grid were refused, or a polish failed.
    #[error(transparent)]
    Search(#[from] gyrobeam_response::ResponseError),
}

impl<E: ParamError + 'static> ParamError for OrdersError<E> {
    fn param(&self) -> Option<&Param> {
        match self {
            OrdersError::Solver(e) => e.param(),
            OrdersError::Search(e) => e.param(),
        }
    }

    fn render(&self, name: &dyn Fn(&Param) -> String) -> String {
        match self {
            OrdersError::Solver(e) => e.render(name),
            OrdersError::Search(e) => e.render(name),
        }
    }
}

/// Critical speeds on the Campbell branches of a structure (`gyrobeam campbell --orders`):
/// every crossing of a listed mode $\omega_k(\Omega)$ with an order line $h|\Omega|$, found
/// by [`gyrobeam_response::find_critical_speeds`] (sign changes on the ascending grid
/// `speeds_rad_s`, then root finding on the branch). `at(Ω)` is the solver's Campbell
/// report at the one speed Ω of the driven part, exact or finite elements as [`choose_for`]
/// chose; `rotor` names that part in the rows.
pub fn structure_critical_speeds<E: std::error::Error + 'static>(
    at: impl FnMut(f64) -> Result<gyrobeam_structure::StructureCampbell, E>,
    rotor: &str,
    orders: &[f64],
    speeds_rad_s: &[f64],
    modes: usize,
) -> Result<Vec<gyrobeam_response::CriticalSpeed>, OrdersError<E>> {
    use std::cell::RefCell;
    let at = RefCell::new(at);
    let failed: RefCell<Option<E>> = RefCell::new(None);
    // The report at one speed, or the solver's error kept aside (the search only sees
    // that the evaluation failed).
    let report = |s: f64| -> Result<
        gyrobeam_structure::StructureCampbell,
        gyrobeam_response::ResponseError,
    > {
        (at.borrow_mut())(s).map_err(|e| {
            failed.borrow_mut().get_or_insert(e);
            gyrobeam_response::ResponseError::InvalidArgument {
                name: Param::Spin,
                requirement: "a speed the solver can take",
                value: s,
            }
        })
    };
    let found = gyrobeam_response::find_critical_speeds(
        |s| {
            let r = report(s)?;
            Ok(r.frequency_hz[0]
                .iter()
                .map(|f| f * std::f64::consts::TAU)
                .collect())
        },
        |s, k| Ok((report(s)?.whirl[0][k], None)),
        rotor,
        orders,
        speeds_rad_s,
        modes,
    );
    match (found, failed.into_inner()) {
        (_, Some(e)) => Err(OrdersError::Solver(e)),
        (r, None) => Ok(r?),
    }
}
