//! `gyrobeam.Model`: the continuum model (beam + tip rotor), built like a model file; its
//! Python methods (construction and analyses) are in `model_methods`.

use gyrobeam::pde::Model as RustModel;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};
use serde_json::{Map, Number, Value};

use crate::errors::value_error;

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
pub(crate) fn as_dict<'py>(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Bound<'py, PyDict>> {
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
pub(crate) fn section(d: &Bound<'_, PyDict>, what: &str) -> PyResult<(Value, Vec<(String, f64)>)> {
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

pub(crate) fn with_patches(model: RustModel, patches: &[(String, f64)]) -> PyResult<RustModel> {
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

pub(crate) fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}
