//! The Python exceptions of library errors: one-line messages as `ValueError`.

use pyo3::exceptions::PyValueError;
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
