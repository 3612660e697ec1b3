//! The Python exceptions of library errors: one-line messages as `ValueError`.

use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::PyErr;

/// The `ValueError` of a library error (its one-line message).
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The `ValueError` of a structure or response error: its one-line message with the
/// command line's `--flag` written as the Python argument (`--rotor: ...` -> `rotor: ...`).
pub(crate) fn structure_error(e: impl std::fmt::Display) -> PyErr {
    let text = e.to_string();
    PyValueError::new_err(text.strip_prefix("--").unwrap_or(&text).to_string())
}

/// The text of a model file; `FileNotFoundError` or `OSError("PATH: ...")` if it cannot be
/// read.
pub(crate) fn read_file(path: &std::path::Path) -> Result<String, PyErr> {
    std::fs::read_to_string(path).map_err(|e| {
        let msg = format!("{}: {e}", path.display());
        if e.kind() == std::io::ErrorKind::NotFound {
            PyFileNotFoundError::new_err(msg)
        } else {
            PyOSError::new_err(msg)
        }
    })
}
