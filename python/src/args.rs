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

/// Bounds of the command line's flags, mirrored so that Python accepts what it accepts.
pub mod bounds {
    /// `gyrobeam campbell --modes`.
    pub const CAMPBELL_MODES: usize = 100_000;
    /// `gyrobeam modes --modes`.
    pub const MODES_MODES: usize = 2000;
    /// `gyrobeam modes --points`.
    pub const POINTS: usize = 1_000_000;
    /// `gyrobeam fe --elements`.
    pub const ELEMENTS: usize = 256;
    /// `gyrobeam fe --bodies`.
    pub const BODIES: usize = 100;
    /// `gyrobeam fe campbell --modes`.
    pub const FE_MODES: usize = 10_000;
}
