//! `gyrobeam.Model`: the continuum model (beam + tip rotor), built like a model file.

use gyrobeam::pde::{Model as RustModel, Rotor};
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyTuple};
use serde_json::{Map, Number, Value};

use crate::args::{self, bounds};
use crate::campbell::{self, CampbellResult};
use crate::fe::{FeModel, ValidationResult};
use crate::modes::{self, ModesResult};
use crate::value_error;

/// A free-free beam with a spinning rotor at its tip (thesis chapter 5), validated.
///
/// Build with `Model.thesis()`, `Model.from_json(path)` (a model file, as `--config`
/// takes), or `Model(beam={...}, rotor={...})` with the model file's keys (dicts or
/// `gyrobeam.Beam` / `gyrobeam.Rotor`). Invalid input raises `ValueError` naming the field,
/// e.g. `beam.gj_n_m2 must be > 0, got -1`.
#[pyclass(frozen, eq, module = "gyrobeam")]
#[derive(Clone, PartialEq)]
pub struct Model {
    pub(crate) inner: RustModel,
}

/// A mapping of the model file's keys, from a dict or an object with `to_dict()`.
fn as_dict<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyDict>> {
    if let Ok(d) = obj.cast::<PyDict>() {
        return Ok(d.clone());
    }
    if obj.hasattr("to_dict")? {
        if let Ok(d) = obj.call_method0("to_dict")?.cast_into::<PyDict>() {
            return Ok(d);
        }
    }
    Err(PyTypeError::new_err(format!(
        "{what} must be a dict or a gyrobeam.{}, got {}",
        if what == "beam" { "Beam" } else { "Rotor" },
        obj.get_type().name()?
    )))
}

/// The JSON object of one model-file section. Non-finite numbers, which JSON cannot hold,
/// are replaced by a valid placeholder and returned, so that the library parses the
/// structure (names, types) and then validates the real values with its own messages.
fn section(d: &Bound<'_, PyDict>, what: &str) -> PyResult<(Value, Vec<(String, f64)>)> {
    let mut map = Map::new();
    let mut patches = Vec::new();
    for (k, v) in d.iter() {
        let key: String = k
            .extract()
            .map_err(|_| PyValueError::new_err(format!("{what}: keys must be strings")))?;
        let value = if let Ok(b) = v.cast::<PyBool>() {
            Value::Bool(b.is_true())
        } else if let Ok(x) = v.extract::<f64>() {
            match Number::from_f64(x) {
                Some(n) => Value::Number(n),
                None => {
                    patches.push((format!("{what}.{key}"), x));
                    Value::from(1.0)
                }
            }
        } else if let Ok(text) = v.extract::<String>() {
            Value::String(text)
        } else {
            Value::String(v.repr()?.to_string())
        };
        map.insert(key, value);
    }
    Ok((Value::Object(map), patches))
}

fn with_patches(model: RustModel, patches: &[(String, f64)]) -> PyResult<RustModel> {
    let (mut b, mut r) = (*model.beam(), *model.rotor());
    for (field, x) in patches {
        let slot = match field.as_str() {
            "beam.length_m" => &mut b.length_m,
            "beam.mass_per_length_kg_m" => &mut b.mass_per_length_kg_m,
            "beam.ei_in_plane_n_m2" => &mut b.ei_in_plane_n_m2,
            "beam.ei_out_of_plane_n_m2" => &mut b.ei_out_of_plane_n_m2,
            "beam.gj_n_m2" => &mut b.gj_n_m2,
            "beam.polar_inertia_per_length_kg_m" => &mut b.polar_inertia_per_length_kg_m,
            "rotor.mass_kg" => &mut r.mass_kg,
            "rotor.spin_inertia_kg_m2" => &mut r.spin_inertia_kg_m2,
            "rotor.transverse_inertia_kg_m2" => &mut r.transverse_inertia_kg_m2,
            // The library accepted the key, so it is one of the above.
            other => return Err(PyValueError::new_err(format!("{other}: unknown field"))),
        };
        *slot = *x;
    }
    RustModel::new(b, r).map_err(value_error)
}

fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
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
        Ok(Model {
            inner: with_patches(parsed, &patches)?,
        })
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
    /// read; `ValueError("PATH: FIELD ...")` naming the field if it is invalid.
    #[staticmethod]
    fn from_json(path: std::path::PathBuf) -> PyResult<Self> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(&path).map_err(|e| {
            let msg = format!("{shown}: {e}");
            if e.kind() == std::io::ErrorKind::NotFound {
                PyFileNotFoundError::new_err(msg)
            } else {
                PyOSError::new_err(msg)
            }
        })?;
        RustModel::from_json_str(&text)
            .map(|inner| Model { inner })
            .map_err(|e| PyValueError::new_err(format!("{shown}: {e}")))
    }

    /// Parses the text of a model file.
    #[staticmethod]
    fn from_json_str(text: &str) -> PyResult<Self> {
        RustModel::from_json_str(text)
            .map(|inner| Model { inner })
            .map_err(value_error)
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
            damping,
            rayleigh_alpha,
            rayleigh_beta,
            static_correction,
        };
        crate::statespace::beam(py, &self.inner, elements, &inputs, &outputs, &opts)
    }
}
