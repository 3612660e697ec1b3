//! The Python methods of `gyrobeam.Model`: construction from keyword arguments or a model
//! file, and the analyses (closed-form Campbell diagram and modes, finite elements,
//! validation, state space), each handing its work to the module that owns it.

use gyrobeam::pde::{Model as RustModel, Rotor};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use serde_json::{Map, Value};

use crate::args::{self, bounds};
use crate::campbell::{self, CampbellResult};
use crate::errors::read_file;
use crate::errors::value_error;
use crate::fe::{FeModel, ValidationResult};
use crate::model::{as_dict, json_loads, section, with_patches, Model};
use crate::modes::{self, ModesResult};

/// A model file's text as `gyrobeam::read_model_file` checks it: parsed and validated, and
/// its characteristic function at rest computable.
fn parsed(text: &str) -> Result<Model, String> {
    let inner = RustModel::from_json_str(text).map_err(|e| e.to_string())?;
    gyrobeam::pde::Characteristic::new(&inner, 0.0).map_err(|e| e.to_string())?;
    Ok(Model { inner })
}

#[pymethods]
impl Model {
    /// `Model(beam, rotor=None)`: `beam` and `rotor` are dicts with the model file's keys
    /// (or `gyrobeam.Beam` / `gyrobeam.Rotor`); `rotor=None` is no rotor (all zero).
    #[new]
    #[pyo3(signature = (beam, rotor=None))]
    fn new(beam: &Bound<'_, PyAny>, rotor: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let (bv, mut patches) = section(&as_dict(beam, "beam")?, "beam")?;
        let rv = match rotor {
            Some(r) => {
                let (rv, p) = section(&as_dict(r, "rotor")?, "rotor")?;
                patches.extend(p);
                rv
            }
            None => serde_json::to_value(Rotor::none()).map_err(value_error)?,
        };
        let mut top = Map::new();
        top.insert("beam".into(), bv);
        top.insert("rotor".into(), rv);
        let parsed = RustModel::from_json_value(&Value::Object(top)).map_err(value_error)?;
        let inner = with_patches(parsed, &patches)?;
        // The check a model file gets when read (`gyrobeam::read_model_file`).
        gyrobeam::pde::Characteristic::new(&inner, 0.0).map_err(value_error)?;
        Ok(Model { inner })
    }

    /// The thesis' section 5.4 example (the command line's default model): L = 10 m,
    /// 150 kg beam, EI = 11820 N m^2, GJ = 25000 N m^2, I_P = 2.5 kg m, rotor 5.236 kg,
    /// I_S = 0.2909 kg m^2, I_T = 0.5818 kg m^2.
    #[staticmethod]
    fn thesis() -> Self {
        Model {
            inner: RustModel::thesis(),
        }
    }

    /// Reads a model file (JSON, as `gyrobeam --config` takes). `OSError` if it cannot be
    /// read; `ValueError("PATH: FIELD ...")` naming the field if it is invalid, with the
    /// checks of `gyrobeam::read_model_file` (the model's characteristic function at rest
    /// must be computable), as the command line reads it.
    #[staticmethod]
    fn from_json(path: std::path::PathBuf) -> PyResult<Self> {
        let shown = path.display().to_string();
        let text = read_file(&path)?;
        parsed(&text).map_err(|e| PyValueError::new_err(format!("{shown}: {e}")))
    }

    /// Parses the text of a model file (the checks of `from_json`).
    #[staticmethod]
    fn from_json_str(text: &str) -> PyResult<Self> {
        parsed(text).map_err(value_error)
    }

    /// The model file (pretty JSON, as `gyrobeam model` prints it).
    fn to_json(&self) -> String {
        self.inner.to_json_pretty()
    }

    /// `{"beam": {...}, "rotor": {...}}` with the model file's keys.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &self.inner.to_json_pretty())
    }

    /// The beam's parameters (model file keys, SI units in the names).
    #[getter]
    fn beam<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.to_dict(py)?.get_item("beam")
    }

    /// The rotor's parameters (model file keys, SI units in the names).
    #[getter]
    fn rotor<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.to_dict(py)?.get_item("rotor")
    }

    fn __repr__(&self) -> String {
        let b = self.inner.beam();
        let r = self.inner.rotor();
        format!(
            "Model(beam={{length_m: {}, mass_per_length_kg_m: {}, ei_in_plane_n_m2: {}, ei_out_of_plane_n_m2: {}, gj_n_m2: {}, polar_inertia_per_length_kg_m: {}}}, rotor={{mass_kg: {}, spin_inertia_kg_m2: {}, transverse_inertia_kg_m2: {}}})",
            b.length_m,
            b.mass_per_length_kg_m,
            b.ei_in_plane_n_m2,
            b.ei_out_of_plane_n_m2,
            b.gj_n_m2,
            b.polar_inertia_per_length_kg_m,
            r.mass_kg,
            r.spin_inertia_kg_m2,
            r.transverse_inertia_kg_m2
        )
    }

    /// Pickles as its model file (for process pools).
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let ctor = py.get_type::<Model>().getattr("from_json_str")?;
        let text = slf.get().inner.to_json_pretty();
        Ok((ctor, PyTuple::new(py, [text])?))
    }

    /// The first `modes` natural frequencies at each spin rate (a Campbell diagram), by the
    /// closed form with a guaranteed root count; the command line's `gyrobeam campbell`.
    #[pyo3(signature = (spins, modes=10))]
    fn campbell(
        &self,
        py: Python<'_>,
        spins: &Bound<'_, PyAny>,
        modes: i64,
    ) -> PyResult<CampbellResult> {
        let spins = args::spins(spins)?;
        let modes = args::count("modes", modes, 1, bounds::CAMPBELL_MODES)?;
        campbell::closed_form(py, self.inner, spins, modes)
    }

    /// The first `modes` complex mode shapes at one spin rate, sampled at `points` stations
    /// from z = 0 to L; the command line's `gyrobeam modes`.
    #[pyo3(signature = (spin, modes=5, points=21))]
    fn modes(&self, py: Python<'_>, spin: f64, modes: i64, points: i64) -> PyResult<ModesResult> {
        let modes = args::count("modes", modes, 1, bounds::MODES_MODES)?;
        let points = args::count("points", points, 2, bounds::POINTS)?;
        modes::compute(py, self.inner, spin, modes, points)
    }

    /// A finite-element model of this beam: `elements=N` consistent Hermite elements or
    /// `bodies=N` rigid bodies (the thesis' lumped chain); the 15-body chain if neither.
    #[pyo3(signature = (elements=None, bodies=None))]
    fn fe(&self, py: Python<'_>, elements: Option<i64>, bodies: Option<i64>) -> PyResult<FeModel> {
        FeModel::build(py, self.inner, elements, bodies)
    }

    /// FE frequencies (`elements` consistent elements) against the closed form at `spins`,
    /// modes 1..=`modes`; the command line's `gyrobeam validate`.
    #[pyo3(signature = (elements=200, spins=None, modes=6, tol=None))]
    fn validate(
        &self,
        py: Python<'_>,
        elements: i64,
        spins: Option<&Bound<'_, PyAny>>,
        modes: i64,
        tol: Option<f64>,
    ) -> PyResult<ValidationResult> {
        let fe = FeModel::build(py, self.inner, Some(elements), None)?;
        fe.validate_impl(py, spins, modes, tol)
    }

    /// A state-space model A, B, C, D of this beam's consistent FE model (`elements`
    /// elements) at wheel speed `spin` [rad/s]; the command line's `gyrobeam statespace`.
    /// See the stubs for inputs, outputs and states.
    #[pyo3(signature = (spin, inputs, outputs, elements=20, modes=None, damping=0.0, rayleigh_alpha=0.0, rayleigh_beta=0.0, static_correction=true))]
    #[allow(clippy::too_many_arguments)]
    fn statespace(
        &self,
        py: Python<'_>,
        spin: f64,
        inputs: Vec<String>,
        outputs: Vec<String>,
        elements: i64,
        modes: Option<i64>,
        damping: f64,
        rayleigh_alpha: f64,
        rayleigh_beta: f64,
        static_correction: bool,
    ) -> PyResult<crate::statespace::StateSpaceResult> {
        let opts = crate::statespace::Options {
            spin,
            modes,
            damping: Some(damping),
            rayleigh_alpha: Some(rayleigh_alpha),
            rayleigh_beta: Some(rayleigh_beta),
            static_correction,
        };
        crate::statespace::beam(py, &self.inner, elements, &inputs, &outputs, &opts)
    }
}
