//! The Python methods of `gyrobeam.Structure`: construction from a model file, its text or
//! an example, and the analyses (Campbell diagram, modes, matrices, state space).

use gyrobeam::structure_request::{CampbellRequest, ModesRequest};
use gyrobeam::structure_solver::Method;
use gyrobeam_structure::{self as st};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::args::{self, bounds};
use crate::errors::read_file;
use crate::errors::structure_error;
use crate::structure::{keep_count, rotor_names, structure_spins, Solved, Structure};
use crate::structure_results::{StructureCampbellResult, StructureModesResult};
use crate::{interrupt, pool};

/// `method=` as the library's [`Method`] (`None`: the default choice).
fn parse_method(method: Option<&str>) -> PyResult<Option<Method>> {
    method
        .map(Method::parse)
        .transpose()
        .map_err(structure_error)
}

#[pymethods]
impl Structure {
    /// Reads a structure model file. `OSError` if it cannot be read; `ValueError("PATH:
    /// FIELD: ...")` naming the field if it is invalid (the command line's message after
    /// `--config `).
    #[staticmethod]
    fn from_json(path: std::path::PathBuf) -> PyResult<Self> {
        let shown = path.display().to_string();
        let text = read_file(&path)?;
        let dir = path.parent().unwrap_or(std::path::Path::new("."));
        Self::from_text(&text, Some(dir))
            .map(|m| Self::new(m, Some(dir)))
            .map_err(|e| PyValueError::new_err(format!("{shown}: {e}")))
    }

    /// Parses the text of a structure model file; its `imported` matrix files are read
    /// relative to `dir` (default: the working directory).
    #[staticmethod]
    #[pyo3(signature = (text, dir=None))]
    fn from_json_str(text: &str, dir: Option<std::path::PathBuf>) -> PyResult<Self> {
        Self::from_text(text, dir.as_deref())
            .map(|m| Self::new(m, dir.as_deref()))
            .map_err(PyValueError::new_err)
    }

    /// A ready model (`gyrobeam model --example NAME`): one of `example_names()`.
    #[staticmethod]
    fn example(name: &str) -> PyResult<Self> {
        let text = st::examples::example(name).ok_or_else(|| {
            PyValueError::new_err(format!(
                "example: unknown example \"{name}\" (one of: {})",
                st::examples::NAMES.join(", ")
            ))
        })?;
        Self::from_json_str(text, None)
    }

    /// The names `example` accepts.
    #[staticmethod]
    fn example_names() -> Vec<&'static str> {
        st::examples::NAMES.to_vec()
    }

    /// The model file (pretty JSON, as `gyrobeam model --config` prints it).
    fn to_json(&self) -> String {
        self.model.to_json_pretty()
    }

    /// The model file as a dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?
            .call_method1("loads", (self.model.to_json_pretty(),))
    }

    /// Node names, in file order.
    #[getter]
    fn nodes(&self) -> Vec<String> {
        self.model.nodes().iter().map(|n| n.name.clone()).collect()
    }

    /// Beam member names, in file order.
    #[getter]
    fn beams(&self) -> Vec<String> {
        self.model.beams().iter().map(|b| b.name.clone()).collect()
    }

    /// The spinning parts: rotors (file order), then CMGs; the names `rotor=` takes.
    #[getter]
    fn rotors(&self) -> Vec<String> {
        self.model
            .spinner_names()
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    /// The file spin of each spinning part [rad/s], in the order of `rotors`.
    #[getter]
    fn file_spins_rad_s(&self) -> Vec<f64> {
        self.model.file_spins_rad_s()
    }

    /// True if no degree of freedom is supported (fixed).
    #[getter]
    fn free_free(&self) -> bool {
        self.model.is_free_free()
    }

    /// The first `modes` natural frequencies at each spin of the driven parts (`rotor`:
    /// one name, several, or all if None; the others keep their file speed); the command
    /// line's `gyrobeam campbell --config FILE`. `method`: `"exact"`, `"fe"` or None (exact
    /// where every member is uniform and `keep` is not given, else finite elements).
    /// `keep`: frozen modes kept in the reduced finite-element problem (default 3 x modes,
    /// at least 60). `spins=None`: every rotor and CMG at its file speed (one row, no part
    /// driven, as the command line without `--spin`). Ctrl-C stops the sweep
    /// (`KeyboardInterrupt`).
    #[pyo3(signature = (spins=None, modes=10, rotor=None, keep=None, method=None))]
    fn campbell(
        slf: &Bound<'_, Self>,
        spins: Option<&Bound<'_, PyAny>>,
        modes: i64,
        rotor: Option<&Bound<'_, PyAny>>,
        keep: Option<i64>,
        method: Option<&str>,
    ) -> PyResult<StructureCampbellResult> {
        let py = slf.py();
        let me = slf.get();
        let names = rotor_names(rotor)?;
        let modes = args::count("modes", modes, 1, bounds::CAMPBELL_MODES)?;
        let keep = keep_count(keep)?;
        let method = parse_method(method)?;
        let mut req = CampbellRequest::new(modes)
            .parts(&names)
            .method(method)
            .keep(keep);
        if let Some(s) = spins {
            req = req.spins(&structure_spins(s)?);
        }
        let valid = req.validate(&me.model).map_err(structure_error)?;
        let solved = me.solver(py, method, modes, keep)?;
        match &solved {
            Solved::Fe(a) => valid.check_fe(a),
            Solved::Exact(e) => valid.check_exact(e),
        }
        .map_err(structure_error)?;
        let (sel, spins) = (valid.selection().clone(), valid.spins_rad_s());
        let report = interrupt::run(py, |cancel| {
            pool::install(|| {
                let progress = |_| cancel.check();
                match &solved {
                    Solved::Fe(a) => st::campbell_with_progress(a, &sel, spins, modes, &progress)
                        .map_err(|e| e.to_string()),
                    Solved::Exact(e) => e
                        .campbell_with_progress(&sel, spins, modes, &progress)
                        .map_err(|e| e.to_string()),
                }
            })
        })?
        .map_err(structure_error)?;
        StructureCampbellResult::build(py, slf.clone().unbind(), solved, sel, report)
    }

    /// The first `modes` complex modes with the driven parts at `spin` [rad/s]; the
    /// command line's `gyrobeam modes --config FILE`. `method` and `keep` as in
    /// `campbell`; `points`: samples along each member of the exact method's shapes
    /// (`member_points`). `spin=None`: every rotor and CMG at its file speed.
    #[pyo3(signature = (spin=None, modes=5, rotor=None, keep=None, method=None, points=21))]
    #[allow(clippy::too_many_arguments)]
    fn modes(
        slf: &Bound<'_, Self>,
        spin: Option<f64>,
        modes: i64,
        rotor: Option<&Bound<'_, PyAny>>,
        keep: Option<i64>,
        method: Option<&str>,
        points: i64,
    ) -> PyResult<StructureModesResult> {
        let py = slf.py();
        let me = slf.get();
        let names = rotor_names(rotor)?;
        if let Some(w) = spin.filter(|w| !w.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "spin must be finite, got {}",
                w
            )));
        }
        let modes = args::count("modes", modes, 1, bounds::MODES_MODES)?;
        let keep = keep_count(keep)?;
        let points = args::count("points", points, 2, bounds::POINTS)?;
        let method = parse_method(method)?;
        let mut req = ModesRequest::new(modes)
            .parts(&names)
            .method(method)
            .keep(keep)
            .points(points);
        if let Some(w) = spin {
            req = req.spin(w);
        }
        let valid = req.validate(&me.model).map_err(structure_error)?;
        let solved = me.solver(py, method, modes, keep)?;
        let (sel, spin) = (valid.selection().clone(), valid.spin_rad_s());
        let report = match &solved {
            Solved::Fe(a) => {
                valid.check_fe(a).map_err(structure_error)?;
                py.detach(|| pool::install(|| st::modes(a, &sel, spin, modes)))
                    .map(crate::structure_results::ModesReport::Fe)
                    .map_err(structure_error)?
            }
            Solved::Exact(e) => {
                valid.check_exact(e).map_err(structure_error)?;
                py.detach(|| pool::install(|| e.modes(&sel, spin, modes, points)))
                    .map(|r| crate::structure_results::ModesReport::Exact(Box::new(r)))
                    .map_err(structure_error)?
            }
        };
        StructureModesResult::build(py, &me.model, report)
    }

    /// The assembled matrices, as `gyrobeam matrices` writes them: `{"M": ..., "K": ...,
    /// "G": {part: ...}, "D": ... or None, "dofs": {...}}`; see the stubs.
    fn matrices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        crate::matrices::matrices(py, &self.model)
    }

    /// A state-space model A, B, C, D at `spin` of the driven parts; see the stubs.
    #[pyo3(signature = (spin, inputs, outputs, modes=None, damping=None, rayleigh_alpha=None, rayleigh_beta=None, rotor=None, static_correction=true))]
    #[allow(clippy::too_many_arguments)]
    fn statespace(
        &self,
        py: Python<'_>,
        spin: f64,
        inputs: Vec<String>,
        outputs: Vec<String>,
        modes: Option<i64>,
        damping: Option<f64>,
        rayleigh_alpha: Option<f64>,
        rayleigh_beta: Option<f64>,
        rotor: Option<&Bound<'_, PyAny>>,
        static_correction: bool,
    ) -> PyResult<crate::statespace::StateSpaceResult> {
        let opts = crate::statespace::Options {
            spin,
            modes,
            damping,
            rayleigh_alpha,
            rayleigh_beta,
            static_correction,
        };
        crate::statespace::structure(
            py,
            &self.model,
            &rotor_names(rotor)?,
            &inputs,
            &outputs,
            &opts,
        )
    }

    fn __repr__(&self) -> String {
        let m = &self.model;
        format!(
            "Structure({} nodes, {} beams, {} rigid bodies, {} rotors, {} CMGs)",
            m.nodes().len(),
            m.beams().len(),
            m.rigid_bodies().len(),
            m.rotors().len(),
            m.cmgs().len()
        )
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<Structure>()
            .is_ok_and(|o| o.get().model.spec() == self.model.spec())
    }

    /// Pickles as its model file and the absolute folder its `imported` files were read
    /// from (for process pools: an unpickled copy reads the same files, not those of its
    /// own working directory).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let ctor = py.get_type::<Structure>().getattr("from_json_str")?;
        let s = slf.get();
        let text = s.model.to_json_pretty().into_pyobject(py)?.into_any();
        let dir = s.dir.clone().into_pyobject(py)?.into_any();
        Ok((ctor, PyTuple::new(py, [text, dir])?))
    }
}
