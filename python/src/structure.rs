//! `gyrobeam.Structure`: a structure model file (3-D frames, rigid bodies, rotors, CMGs),
//! validated, with its finite-element analyses cached per request size; its Python methods
//! are in `structure_methods`.

use std::sync::{Arc, Mutex, OnceLock};

use gyrobeam::exact::{ExactError, ExactStructure};
use gyrobeam::structure_solver::{self as solver, Method};
use gyrobeam_structure::{self as st, StructureAnalysis, StructureModel};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::args::{self, bounds};
use crate::errors::structure_error;
use crate::pool;

/// A structure model file, validated (the schema of `gyrobeam model --example NAME`).
///
/// Build with `Structure.from_json(path)`, `Structure.from_json_str(text)` or
/// `Structure.example(name)`. Analyses (`campbell`, `modes`) choose their solver as the
/// command line does (`method=None`: exact where every member is uniform, else finite
/// elements); the exact model is prepared once, the assembled, reduced finite-element
/// model once per (modes, keep), and both are reused.
#[pyclass(frozen, module = "gyrobeam")]
pub struct Structure {
    pub(crate) model: StructureModel,
    /// The absolute folder its `imported` paths were resolved against (`None`: the working
    /// directory at parse time, or no imported matrices); a pickle carries it, so that an
    /// unpickled copy reads the same files wherever it is unpickled.
    pub(crate) dir: Option<std::path::PathBuf>,
    cache: Mutex<Vec<(Key, Arc<StructureAnalysis>)>>,
    exact: OnceLock<Result<Arc<ExactStructure>, ExactError>>,
}

/// The solver of one request, prepared.
#[derive(Clone)]
pub enum Solved {
    /// Finite elements: the reduced model.
    Fe(Arc<StructureAnalysis>),
    /// The exact method.
    Exact(Arc<ExactStructure>),
}

/// What a cached analysis was built for: the modes requested and the frozen modes kept.
type Key = (usize, Option<usize>);

/// How many analyses one structure keeps.
const CACHE: usize = 4;

impl Structure {
    pub(crate) fn new(model: StructureModel, dir: Option<&std::path::Path>) -> Self {
        let dir = if model.imported().is_some() {
            std::path::absolute(dir.unwrap_or(std::path::Path::new("."))).ok()
        } else {
            None
        };
        Structure {
            model,
            dir,
            cache: Mutex::new(Vec::new()),
            exact: OnceLock::new(),
        }
    }

    /// The model prepared for the exact method (built once, without the interpreter lock).
    pub(crate) fn exact(&self, py: Python<'_>) -> Result<Arc<ExactStructure>, ExactError> {
        let model = &self.model;
        py.detach(|| {
            self.exact
                .get_or_init(|| ExactStructure::new(model).map(Arc::new))
                .clone()
        })
    }

    /// The solver of `method` (`None`: the command line's default) for `modes` frequencies
    /// and `keep` frozen modes.
    pub(crate) fn solver(
        &self,
        py: Python<'_>,
        method: Option<Method>,
        modes: usize,
        keep: Option<usize>,
    ) -> PyResult<Solved> {
        let exact =
            solver::choose(method, keep.is_some(), || self.exact(py)).map_err(structure_error)?;
        Ok(match exact {
            Some(e) => Solved::Exact(e),
            None => Solved::Fe(self.analysis(py, modes, keep)?),
        })
    }

    /// The analysis for `modes` frequencies and `keep` frozen modes (the command line's
    /// `--keep`; `None` is its default), built without the interpreter lock.
    pub(crate) fn analysis(
        &self,
        py: Python<'_>,
        modes: usize,
        keep: Option<usize>,
    ) -> PyResult<Arc<StructureAnalysis>> {
        let key = (modes, keep);
        let cached = {
            let c = self.cache.lock().unwrap_or_else(|p| p.into_inner());
            c.iter().find(|(k, _)| *k == key).map(|(_, a)| a.clone())
        };
        if let Some(a) = cached {
            return Ok(a);
        }
        let model = &self.model;
        let a = py
            .detach(|| {
                pool::install(|| {
                    let mut opts = st::FeOptions::default();
                    if let Some(k) = keep {
                        opts = opts.keep(k);
                    }
                    StructureAnalysis::new(model, modes, &opts)
                })
            })
            .map_err(structure_error)?;
        let a = Arc::new(a);
        let mut c = self.cache.lock().unwrap_or_else(|p| p.into_inner());
        if c.len() >= CACHE {
            c.remove(0);
        }
        c.push((key, a.clone()));
        Ok(a)
    }

    /// Parses a model file's text; `imported` paths are relative to `dir` (the file's
    /// directory, as for the command line's `--config`) or to the working directory.
    pub(crate) fn from_text(
        text: &str,
        dir: Option<&std::path::Path>,
    ) -> Result<StructureModel, String> {
        if st::detect_kind(text).ok() == Some(st::ModelKind::Beam) {
            return Err("a beam model file (read it with gyrobeam.Model)".into());
        }
        match dir {
            Some(d) => StructureModel::from_json_str_in(text, d),
            None => StructureModel::from_json_str(text),
        }
        .map_err(|e| e.to_string())
    }
}

/// The driven parts: `None` (all), one name, or a sequence of names.
pub fn rotor_names(rotor: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<String>> {
    let Some(r) = rotor else {
        return Ok(Vec::new());
    };
    if let Ok(s) = r.extract::<String>() {
        return Ok(vec![s]);
    }
    r.extract::<Vec<String>>()
        .map_err(|_| PyTypeError::new_err("rotor must be None, a name or a sequence of names"))
}

/// `keep` with the command line's bounds.
pub fn keep_count(keep: Option<i64>) -> PyResult<Option<usize>> {
    keep.map(|k| args::count("keep", k, 1, bounds::KEEP))
        .transpose()
}

/// Spins for a structure sweep: finite, at most the command line's spin count.
pub(crate) fn structure_spins(obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let spins = args::spins(obj)?;
    if let Some(bad) = spins.iter().find(|s| !s.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "spin must be finite, got {}",
            bad
        )));
    }
    let max = gyrobeam::campbell::sweep::MAX_SPIN_COUNT;
    if spins.len() > max {
        return Err(PyValueError::new_err(format!(
            "spins: {} spin rates exceed the limit of {max}",
            spins.len()
        )));
    }
    Ok(spins)
}
