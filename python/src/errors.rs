//! The Python exceptions of library errors: one-line messages as `ValueError`.

use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::PyErr;

/// The `ValueError` of a library error (its one-line message).
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The `ValueError` of a structure or response error: its one-line message, whose request
/// parameter (`gyrobeam_structure::Param`) the library already names as the Python
/// argument (`rotor: ...`, `rayleigh_alpha: ...`).
pub(crate) fn structure_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// `ValueError` if a result holds a NaN or an infinity, naming where
/// (`gyrobeam_numerics::first_non_finite`): the command line's last guard, so that Python
/// never hands out NaN arrays the command line would refuse to print.
pub(crate) fn check_finite<T: serde::Serialize + ?Sized>(report: &T) -> Result<(), PyErr> {
    match gyrobeam::numerics::first_non_finite(report) {
        None => Ok(()),
        Some(path) => Err(PyValueError::new_err(format!(
            "the result is not finite ({path}): an input lies outside the range this method \
             computes (README: Input domain)"
        ))),
    }
}

/// The text of a model file; `FileNotFoundError` or `OSError("PATH: ...")` if it cannot be
/// read.
pub(crate) fn read_file(path: &std::path::Path) -> Result<String, PyErr> {
    if !path.exists() {
        return Err(PyFileNotFoundError::new_err(format!(
            "{}: No such file or directory (os error 2)",
            path.display()
        )));
    }
    // Bounded as the command line reads it (an endless file such as /dev/zero is refused
    // after gyrobeam_structure::limits::MAX_FILE_BYTES, not read until memory runs out).
    gyrobeam_structure::limits::read_text(path)
        .map_err(|e| PyOSError::new_err(format!("{}: {e}", path.display())))
}
