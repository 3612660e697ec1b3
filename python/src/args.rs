//! Argument conversion and the command line's bounds, with its messages.

use numpy::{PyArray1, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Spin rates from a float, a 1-D float64 array (read without conversion) or anything
/// `numpy.asarray` turns into a 1-D float array.
pub fn spins(obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if let Ok(a) = obj.cast::<PyArray1<f64>>() {
        let r = a.readonly();
        if let Ok(s) = r.as_slice() {
            return Ok(s.to_vec());
        }
        return Ok(r.as_array().iter().copied().collect());
    }
    // A number (Python or NumPy scalar); arrays of other dtypes go through `asarray`, not
    // `float()` (which NumPy deprecates for one-element arrays).
    if obj.cast::<PyUntypedArray>().is_err() {
        if let Ok(x) = obj.extract::<f64>() {
            return Ok(vec![x]);
        }
    }
    let np = obj.py().import("numpy")?;
    let arr = np
        .getattr("asarray")?
        .call1((obj, np.getattr("float64")?))
        .map_err(|_| spins_error())?;
    let arr = arr
        .cast_into::<PyArray1<f64>>()
        .map_err(|_| spins_error())?;
    if arr.ndim() != 1 {
        return Err(spins_error());
    }
    let r = arr.readonly();
    Ok(r.as_array().iter().copied().collect())
}

fn spins_error() -> PyErr {
    PyValueError::new_err("spins must be a number or a 1-D sequence of spin rates [rad/s]")
}

/// `value` as a count in `lo..=hi`, or the command line's range message for `name`.
pub fn count(name: &str, value: i64, lo: usize, hi: usize) -> PyResult<usize> {
    match usize::try_from(value) {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(PyValueError::new_err(format!(
            "{name}: {value} is not in {lo}..={hi}"
        ))),
    }
}

/// Bounds of the command line's flags: the library's constants, which the command line's
/// argument parser uses too, so that Python accepts exactly what it accepts.
pub mod bounds {
    /// `gyrobeam campbell --modes` (beam and structure models).
    pub const CAMPBELL_MODES: usize = gyrobeam::campbell::MAX_MODES;
    /// `gyrobeam modes --modes` (beam and structure models).
    pub const MODES_MODES: usize = gyrobeam::MAX_SHAPE_MODES;
    /// `gyrobeam modes --points`.
    pub const POINTS: usize = gyrobeam::MAX_SHAPE_POINTS;
    /// `gyrobeam fe --elements`.
    pub const ELEMENTS: usize = gyrobeam::fe::MAX_ELEMENTS;
    /// `gyrobeam fe --bodies`, lower bound.
    pub const MIN_BODIES: usize = gyrobeam::fe::MIN_BODIES;
    /// `gyrobeam fe --bodies`.
    pub const BODIES: usize = gyrobeam::fe::MAX_BODIES;
    /// `gyrobeam fe campbell --modes`.
    pub const FE_MODES: usize = gyrobeam::fe::MAX_CAMPBELL_MODES;
    /// `gyrobeam validate --modes`.
    pub const VALIDATE_MODES: usize = gyrobeam::fe::validation::MAX_VALIDATE_MODES;
    /// `gyrobeam campbell|modes --keep` (structure models).
    pub const KEEP: usize = gyrobeam_structure::MAX_KEEP;
}
