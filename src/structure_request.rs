//! Requests of a structure model's Campbell diagram and complex modes: the problem, kept
//! apart from any solver's state, with every limit the command line and the Python package
//! apply ([`CampbellRequest::validate`], [`ModesRequest::validate`]). Both front ends build
//! the same request and so refuse the same things with the same words; only the rendering
//! of the parameter's name ([`gyrobeam_structure::Param`]) differs.
//!
//! Validation runs in two steps: against the model (counts, speeds and their limits, the
//! parts named), then against the solver the front end prepared (the exact method's work
//! from the model's sizes, the finite-element sweep's from its reduced coordinates),
//! before the work starts.

use gyrobeam_structure::{
    limits, FeOptions, Param, SpinSelection, StructureAnalysis, StructureError, StructureModel,
};

use crate::structure_solver::{check_exact_samples, Method, SolverError};
use gyrobeam_exact::ExactStructure;

/// `value` in `lo..=hi`, else refused naming `param` (the words of the command line's and
/// Python's range checks).
fn count(param: Param, value: usize, lo: usize, hi: usize) -> Result<usize, StructureError> {
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(StructureError::request(
            param,
            format!("{value} is not in {lo}..={hi}"),
        ))
    }
}

/// The speeds of a request: `spins` (finite, at most
/// [`MAX_SPIN_COUNT`](gyrobeam_campbell::sweep::MAX_SPIN_COUNT), within the driven parts'
/// limits) driving `parts` (all if empty), or without spins every part at its file speed
/// (then naming parts is refused). Returns the speeds, whether they are the file speeds,
/// and the selection.
fn speeds(
    model: &StructureModel,
    spins: Option<&[f64]>,
    parts: &[String],
) -> Result<(Vec<f64>, bool, SpinSelection), SolverError> {
    let (spins, file) = match spins {
        Some(v) => {
            let max = gyrobeam_campbell::sweep::MAX_SPIN_COUNT;
            if v.len() > max {
                return Err(StructureError::request(
                    Param::Spin,
                    format!("{} spin rates exceed the limit of {max}", v.len()),
                )
                .into());
            }
            if let Some(w) = v.iter().find(|w| !w.is_finite()) {
                return Err(StructureError::request(
                    Param::Spin,
                    format!("must be finite, got {w}"),
                )
                .into());
            }
            let top = v.iter().fold(0.0f64, |a, w| a.max(w.abs()));
            model.check_spin(Param::Spin, parts, top)?;
            (v.to_vec(), false)
        }
        None if !parts.is_empty() => return Err(SolverError::PartsWithoutSpins),
        None => (vec![model.first_file_spin_rad_s()], true),
    };
    let sel = SpinSelection::named(model, parts)?.or_file_speeds(file);
    Ok((spins, file, sel))
}

/// The solver options of a request: `method` and `keep` (1 to
/// [`MAX_KEEP`](gyrobeam_structure::MAX_KEEP); frozen modes with the exact method are refused).
fn solver_options(method: Option<Method>, keep: Option<usize>) -> Result<(), SolverError> {
    if let Some(k) = keep {
        count(Param::Keep, k, 1, gyrobeam_structure::MAX_KEEP)?;
        if method == Some(Method::Exact) {
            return Err(SolverError::KeepWithExact);
        }
    }
    Ok(())
}

/// A Campbell diagram of a structure (`gyrobeam campbell --config FILE`,
/// `Structure.campbell`): the first `modes` frequencies at each speed of the driven parts.
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct CampbellRequest {
    /// The driven parts' speeds \[rad/s\]; `None`: every part at its file speed (one row).
    pub spins_rad_s: Option<Vec<f64>>,
    /// Frequencies listed at each speed.
    pub modes: usize,
    /// The parts the speeds drive (all if empty); the others keep their file speed.
    pub parts: Vec<String>,
    /// The solver; `None`: exact where the model allows it and `keep` is not given.
    pub method: Option<Method>,
    /// Frozen modes of the finite-element reduction (default 3 x modes, at least 60).
    pub keep: Option<usize>,
    /// Evaluations per speed beyond the sweep (a critical-speed search on the branches:
    /// about 3 passes); 1 for a plain sweep.
    pub passes: usize,
}

impl CampbellRequest {
    /// `modes` frequencies at the file speeds, the default solver.
    pub fn new(modes: usize) -> Self {
        CampbellRequest {
            modes,
            passes: 1,
            ..Default::default()
        }
    }

    /// At these speeds of the driven parts.
    pub fn spins(mut self, spins_rad_s: &[f64]) -> Self {
        self.spins_rad_s = Some(spins_rad_s.to_vec());
        self
    }

    /// Driving these parts.
    pub fn parts(mut self, names: &[String]) -> Self {
        self.parts = names.to_vec();
        self
    }

    /// With this solver.
    pub fn method(mut self, method: Option<Method>) -> Self {
        self.method = method;
        self
    }

    /// Keeping this many frozen modes.
    pub fn keep(mut self, keep: Option<usize>) -> Self {
        self.keep = keep;
        self
    }

    /// With a critical-speed search on the branches (3 passes over the speeds).
    pub fn with_orders(mut self, orders: bool) -> Self {
        self.passes = if orders { 3 } else { 1 };
        self
    }

    /// The request checked against `model`: counts, speeds, parts and solver options.
    pub fn validate(&self, model: &StructureModel) -> Result<ValidCampbell, SolverError> {
        count(Param::Modes, self.modes, 1, gyrobeam_campbell::MAX_MODES)?;
        solver_options(self.method, self.keep)?;
        let (spins, file, selection) = speeds(model, self.spins_rad_s.as_deref(), &self.parts)?;
        Ok(ValidCampbell {
            request: self.clone(),
            spins,
            file,
            selection,
        })
    }
}

/// A [`CampbellRequest`] that passed [`CampbellRequest::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValidCampbell {
    request: CampbellRequest,
    spins: Vec<f64>,
    file: bool,
    selection: SpinSelection,
}

impl ValidCampbell {
    /// The request.
    pub fn request(&self) -> &CampbellRequest {
        &self.request
    }

    /// The speeds of the rows \[rad/s\] (the first part's file speed without spins).
    pub fn spins_rad_s(&self) -> &[f64] {
        &self.spins
    }

    /// True without spins: every part at its file speed.
    pub fn file_speeds(&self) -> bool {
        self.file
    }

    /// The parts driven (none at the file speeds).
    pub fn selection(&self) -> &SpinSelection {
        &self.selection
    }

    /// The finite-element options (`keep`).
    pub fn fe_options(&self) -> FeOptions {
        fe_options(self.request.keep)
    }

    /// Refuses the exact method's work on `model` above its limit.
    pub fn check_exact(&self, exact: &ExactStructure) -> Result<(), SolverError> {
        let r = &self.request;
        Ok(limits::check_exact_work(
            exact.exact().evaluation_work(),
            self.spins.len(),
            r.passes,
            r.modes,
        )?)
    }

    /// Refuses the finite-element sweep's work on `analysis` above its limit.
    pub fn check_fe(&self, analysis: &StructureAnalysis) -> Result<(), SolverError> {
        Ok(limits::check_sweep_work(
            analysis,
            self.spins.len(),
            self.request.passes,
        )?)
    }
}

fn fe_options(keep: Option<usize>) -> FeOptions {
    let opts = FeOptions::default();
    match keep {
        Some(k) => opts.keep(k),
        None => opts,
    }
}

/// Complex modes of a structure at one speed (`gyrobeam modes --config FILE`,
/// `Structure.modes`).
#[derive(Debug, Clone, PartialEq, Default)]
#[non_exhaustive]
pub struct ModesRequest {
    /// The driven parts' speed \[rad/s\]; `None`: every part at its file speed.
    pub spin_rad_s: Option<f64>,
    /// Modes reported.
    pub modes: usize,
    /// The parts the speed drives (all if empty).
    pub parts: Vec<String>,
    /// The solver, as for [`CampbellRequest::method`].
    pub method: Option<Method>,
    /// Frozen modes, as for [`CampbellRequest::keep`].
    pub keep: Option<usize>,
    /// Shape samples along each member (the exact method's shapes).
    pub points: usize,
}

impl ModesRequest {
    /// `modes` modes at the file speeds, 21 samples a member, the default solver.
    pub fn new(modes: usize) -> Self {
        ModesRequest {
            modes,
            points: 21,
            ..Default::default()
        }
    }

    /// At this speed of the driven parts.
    pub fn spin(mut self, spin_rad_s: f64) -> Self {
        self.spin_rad_s = Some(spin_rad_s);
        self
    }

    /// Driving these parts.
    pub fn parts(mut self, names: &[String]) -> Self {
        self.parts = names.to_vec();
        self
    }

    /// With this solver.
    pub fn method(mut self, method: Option<Method>) -> Self {
        self.method = method;
        self
    }

    /// Keeping this many frozen modes.
    pub fn keep(mut self, keep: Option<usize>) -> Self {
        self.keep = keep;
        self
    }

    /// Sampling each member's shape at this many points.
    pub fn points(mut self, points: usize) -> Self {
        self.points = points;
        self
    }

    /// The request checked against `model`: counts, the speed, parts and solver options.
    pub fn validate(&self, model: &StructureModel) -> Result<ValidModes, SolverError> {
        count(Param::Modes, self.modes, 1, crate::MAX_SHAPE_MODES)?;
        count(Param::Points, self.points, 2, crate::MAX_SHAPE_POINTS)?;
        solver_options(self.method, self.keep)?;
        let spins = self.spin_rad_s.map(|w| [w]);
        let (spins, file, selection) = speeds(model, spins.as_ref().map(|s| &s[..]), &self.parts)?;
        Ok(ValidModes {
            request: self.clone(),
            spin: spins[0],
            file,
            selection,
        })
    }
}

/// A [`ModesRequest`] that passed [`ModesRequest::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValidModes {
    request: ModesRequest,
    spin: f64,
    file: bool,
    selection: SpinSelection,
}

impl ValidModes {
    /// The request.
    pub fn request(&self) -> &ModesRequest {
        &self.request
    }

    /// The speed \[rad/s\] (the first part's file speed without a spin).
    pub fn spin_rad_s(&self) -> f64 {
        self.spin
    }

    /// True without a spin: every part at its file speed.
    pub fn file_speeds(&self) -> bool {
        self.file
    }

    /// The parts driven (none at the file speeds).
    pub fn selection(&self) -> &SpinSelection {
        &self.selection
    }

    /// The finite-element options (`keep`).
    pub fn fe_options(&self) -> FeOptions {
        fe_options(self.request.keep)
    }

    /// Refuses the exact method's work and shape samples on `model` above their limits.
    pub fn check_exact(&self, exact: &ExactStructure) -> Result<(), SolverError> {
        let r = &self.request;
        limits::check_exact_work(exact.exact().evaluation_work(), 1, 1, r.modes)?;
        check_exact_samples(exact.structure(), r.modes, r.points)
    }

    /// Refuses the finite-element solve's work on `analysis` above its limit.
    pub fn check_fe(&self, analysis: &StructureAnalysis) -> Result<(), SolverError> {
        Ok(limits::check_sweep_work(analysis, 1, 1)?)
    }
}
