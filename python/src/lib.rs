//! Python bindings of gyrobeam: the extension module `gyrobeam._gyrobeam`.
//!
//! A thin layer over the public Rust API: every number comes from the same library call the
//! `gyrobeam` command line makes, and every error is a `ValueError` carrying the message the
//! command line prints for the same input (its flag prefix replaced by the Python argument).
//! Long computations run with the interpreter released and stop on Ctrl-C.
#![deny(clippy::float_cmp)]

mod args;
mod campbell;
mod critical;
mod errors;
mod fe;
mod interrupt;
mod matrices;
mod model;
mod model_methods;
mod modes;
mod pool;
mod statespace;
mod structure;
mod structure_methods;
mod structure_results;

use pyo3::prelude::*;

/// Vibration of a free-free beam with a spinning tip rotor (Canavin 1976), from Rust.
#[pymodule]
mod _gyrobeam {
    #[pymodule_export]
    use crate::campbell::{CampbellResult, Event};
    #[pymodule_export]
    use crate::fe::{FeModel, ValidationResult};
    #[pymodule_export]
    use crate::model::Model;
    #[pymodule_export]
    use crate::modes::ModesResult;
    #[pymodule_export]
    use crate::spin_spec;
    #[pymodule_export]
    use crate::statespace::StateSpaceResult;
    #[pymodule_export]
    use crate::structure::Structure;
    #[pymodule_export]
    use crate::structure_results::{StructureCampbellResult, StructureModesResult};

    /// Whirl codes of the `whirl` arrays: +1 forward, -1 backward, 0 none.
    #[pymodule_export]
    const WHIRL_FORWARD: i8 = 1;
    /// See `WHIRL_FORWARD`.
    #[pymodule_export]
    const WHIRL_BACKWARD: i8 = -1;
    /// See `WHIRL_FORWARD`.
    #[pymodule_export]
    const WHIRL_NONE: i8 = 0;
}

/// The spin rates of a command-line spin specification, `"W"` or `"START:STOP:COUNT"`
/// (COUNT evenly spaced values, STOP included): exactly the values `--spin` gives.
#[pyfunction]
fn spin_spec<'py>(py: Python<'py>, spec: &str) -> PyResult<Bound<'py, numpy::PyArray1<f64>>> {
    use numpy::IntoPyArray;
    let s = gyrobeam::campbell::SpinSpec::parse(spec).map_err(errors::value_error)?;
    Ok(s.values().to_vec().into_pyarray(py))
}
