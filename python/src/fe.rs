//! `FeModel` and `ValidationResult`: the finite-element models of thesis chapters 4 and 6.

use gyrobeam::campbell::SpinSpec;
use gyrobeam::campbell::{CampbellReport, NaturalFrequency};
use gyrobeam::pde::Model as RustModel;
use gyrobeam_fe::{
    consistent_model, lumped_model, FrozenModes, GyroscopicModalModel, Keep, StructuralModel,
};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::Serialize;

use crate::args::{self, bounds};
use crate::campbell::CampbellResult;
use crate::errors::value_error;
use crate::model::Model;

/// Spins solved between two looks for Ctrl-C (a few milliseconds at 200 elements).
const SPINS_PER_CHUNK: usize = 16;

/// A discretised beam: consistent Hermite elements or the thesis' chain of rigid bodies,
/// with its frozen-rotor modes computed once (one generalised eigen-solve per family).
///
/// `campbell` then costs one exact rank-2 root count per spin (modal reduction over all
/// frozen modes), as `gyrobeam fe campbell` does.
#[pyclass(frozen, module = "gyrobeam")]
pub struct FeModel {
    model: RustModel,
    structure: StructuralModel,
    frozen: FrozenModes,
    modal: GyroscopicModalModel,
}

fn dense(py: Python<'_>, m: &nalgebra::DMatrix<f64>) -> Py<PyArray2<f64>> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)])
        .into_pyarray(py)
        .unbind()
}

impl FeModel {
    /// `elements` xor `bodies` (the 15-body chain if neither), with the command line's bounds.
    pub fn build(
        py: Python<'_>,
        model: RustModel,
        elements: Option<i64>,
        bodies: Option<i64>,
    ) -> PyResult<Self> {
        let mesh = match (elements, bodies) {
            (Some(_), Some(_)) => {
                return Err(PyValueError::new_err(
                    "elements and bodies cannot be used together: give one",
                ))
            }
            (Some(e), None) => Mesh::Elements(args::count("elements", e, 1, bounds::ELEMENTS)?),
            (None, b) => Mesh::Bodies(args::count(
                "bodies",
                b.unwrap_or(15),
                bounds::MIN_BODIES,
                bounds::BODIES,
            )?),
        };
        py.detach(|| {
            let structure = match mesh {
                Mesh::Elements(n) => consistent_model(&model, n)?,
                Mesh::Bodies(n) => lumped_model(&model, n)?,
            };
            let frozen = FrozenModes::new(&structure)?;
            let modal = GyroscopicModalModel::new(
                &frozen,
                structure.model.rotor().spin_inertia_kg_m2,
                Keep::ALL,
            );
            Ok::<_, gyrobeam_fe::FeError>(FeModel {
                model,
                structure,
                frozen,
                modal,
            })
        })
        .map_err(value_error)
    }

    /// `gyrobeam fe campbell`: the library's FE Campbell sweep (`gyrobeam_fe::campbell_of`:
    /// its mode-count check, the full modal model, one root count per spin, branch events),
    /// run in chunks of spins between looks for Ctrl-C.
    fn sweep(&self, py: Python<'_>, spins: &[f64], modes: usize) -> PyResult<CampbellReport> {
        let gm = gyrobeam_fe::full_modal_model_of(&self.structure, &self.frozen, modes)
            .map_err(value_error)?;
        let mut rows: Vec<Vec<NaturalFrequency>> = Vec::with_capacity(spins.len());
        for chunk in spins.chunks(SPINS_PER_CHUNK) {
            py.detach(|| {
                for &spin in chunk {
                    rows.push(gyrobeam_fe::campbell_row(&gm, spin, modes)?);
                }
                Ok::<_, gyrobeam_fe::FeError>(())
            })
            .map_err(value_error)?;
            py.check_signals()?;
        }
        Ok(CampbellReport::from_rows(&self.model, spins, &rows))
    }

    /// [`FeModel::validate`] for `Model.validate` too.
    pub fn validate_impl(
        &self,
        py: Python<'_>,
        spins: Option<&Bound<'_, PyAny>>,
        modes: i64,
        tol: Option<f64>,
    ) -> PyResult<ValidationResult> {
        if let Some(t) = tol {
            if !(t.is_finite() && t >= 0.0) {
                return Err(PyValueError::new_err(format!(
                    "tol must be finite and >= 0, got {t}"
                )));
            }
        }
        let modes = args::count("modes", modes, 1, bounds::VALIDATE_MODES)?;
        let spins = match spins {
            Some(s) => args::spins(s)?,
            // `gyrobeam validate`'s default, --spin 10:3000:5.
            None => SpinSpec::linspace(10.0, 3000.0, 5).values().to_vec(),
        };
        let f = self.sweep(py, &spins, modes)?.frequency_hz;
        let model = self.model;
        let closed = py
            .detach(|| {
                spins
                    .iter()
                    .map(|&s| gyrobeam::campbell::natural_frequencies(&model, s, modes))
                    .collect::<Result<Vec<_>, _>>()
            })
            .map_err(value_error)?;
        let mut rows = Vec::with_capacity(spins.len() * modes);
        for (j, &spin) in spins.iter().enumerate() {
            for k in 0..modes {
                let (fe, cf) = (f[j][k], closed[j][k].frequency_hz);
                rows.push(ValidateRow {
                    spin_rad_s: spin,
                    mode: k + 1,
                    fe_hz: fe,
                    closed_form_hz: cf,
                    rel_error: if cf > 0.0 {
                        (fe - cf).abs() / cf
                    } else {
                        fe.abs()
                    },
                });
            }
        }
        let max = rows.iter().map(|r| r.rel_error).fold(0.0, f64::max);
        let pass = tol.is_none_or(|t| max <= t);
        ValidationResult::new(
            py,
            ValidateJson {
                rows,
                max_rel_error: max,
                tol,
                pass,
            },
        )
    }
}

enum Mesh {
    Elements(usize),
    Bodies(usize),
}

#[pymethods]
impl FeModel {
    /// The first `modes` natural frequencies at each spin rate; the command line's
    /// `gyrobeam fe campbell`, with branch events found by the closed form's rule.
    #[pyo3(signature = (spins, modes=10))]
    fn campbell(
        &self,
        py: Python<'_>,
        spins: &Bound<'_, PyAny>,
        modes: i64,
    ) -> PyResult<CampbellResult> {
        let spins = args::spins(spins)?;
        let modes = args::count("modes", modes, 1, bounds::FE_MODES)?;
        let report = self.sweep(py, &spins, modes)?;
        CampbellResult::build(py, report, Some(self.structure.discretisation))
    }

    /// FE frequencies against the closed form at `spins` (default 5 spins from 10 to
    /// 3000 rad/s), modes 1..=`modes`; the command line's `gyrobeam validate`.
    #[pyo3(signature = (spins=None, modes=6, tol=None))]
    fn validate(
        &self,
        py: Python<'_>,
        spins: Option<&Bound<'_, PyAny>>,
        modes: i64,
        tol: Option<f64>,
    ) -> PyResult<ValidationResult> {
        self.validate_impl(py, spins, modes, tol)
    }

    /// The continuum model discretised.
    #[getter]
    fn model(&self) -> Model {
        Model { inner: self.model }
    }

    /// `{"consistent": {"elements": N}}` or `{"lumped": {"bodies": N}}`.
    #[getter]
    fn discretisation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = serde_json::to_string(&self.structure.discretisation).map_err(value_error)?;
        py.import("json")?.call_method1("loads", (text,))
    }

    /// Elastic frozen-rotor (zero-spin) bending frequencies [Hz], ascending.
    #[getter]
    fn bending_hz<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.frozen
            .bending
            .elastic_frequencies_hz()
            .into_pyarray(py)
    }

    /// Elastic frozen-rotor torsion frequencies [Hz], ascending.
    #[getter]
    fn torsion_hz<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.frozen
            .torsion
            .elastic_frequencies_hz()
            .into_pyarray(py)
    }

    /// System moments of inertia (I1, I2, I3) about the centre of mass [kg m^2].
    #[getter]
    fn system_inertia_kg_m2(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.frozen.system_inertia_kg_m2;
        (a, b, c)
    }

    /// How many natural frequencies the discretisation has (nutation + elastic modes).
    #[getter]
    fn mode_count(&self) -> usize {
        self.modal.frequency_count()
    }

    /// The dense mass and stiffness matrices, `{"bending": (M, K), "torsion": (M, K)}`, as
    /// float64 arrays in the structural model's coordinates (SI units).
    fn matrices<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let s = &self.structure;
        d.set_item(
            "bending",
            (dense(py, &s.bending.mass), dense(py, &s.bending.stiffness)),
        )?;
        d.set_item(
            "torsion",
            (dense(py, &s.torsion.mass), dense(py, &s.torsion.stiffness)),
        )?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!("FeModel({:?})", self.structure.discretisation)
    }
}

/// One row of a validation.
#[derive(Serialize)]
struct ValidateRow {
    spin_rad_s: f64,
    mode: usize,
    fe_hz: f64,
    closed_form_hz: f64,
    rel_error: f64,
}

/// The JSON contract of `gyrobeam validate --format json`.
#[derive(Serialize)]
struct ValidateJson {
    rows: Vec<ValidateRow>,
    max_rel_error: f64,
    tol: Option<f64>,
    pass: bool,
}

/// FE frequencies against the closed form, one row per (spin, mode).
#[pyclass(frozen, module = "gyrobeam")]
pub struct ValidationResult {
    /// Spin rate of each row [rad/s], shape (rows,).
    #[pyo3(get)]
    spin_rad_s: Py<PyArray1<f64>>,
    /// Mode number of each row (1-based), shape (rows,).
    #[pyo3(get)]
    mode: Py<PyArray1<i64>>,
    /// FE frequency [Hz], shape (rows,).
    #[pyo3(get)]
    fe_hz: Py<PyArray1<f64>>,
    /// Closed-form frequency [Hz], shape (rows,).
    #[pyo3(get)]
    closed_form_hz: Py<PyArray1<f64>>,
    /// |fe - closed| / closed (absolute for a 0 Hz closed form), shape (rows,).
    #[pyo3(get)]
    rel_error: Py<PyArray1<f64>>,
    /// The largest relative error.
    #[pyo3(get)]
    max_rel_error: f64,
    /// The tolerance checked, if any.
    #[pyo3(get)]
    tol: Option<f64>,
    /// Whether `max_rel_error <= tol` (true without a tolerance).
    #[pyo3(get)]
    passed: bool,
    json: ValidateJson,
}

impl ValidationResult {
    fn new(py: Python<'_>, json: ValidateJson) -> PyResult<Self> {
        let col = |f: &dyn Fn(&ValidateRow) -> f64| {
            json.rows
                .iter()
                .map(f)
                .collect::<Vec<f64>>()
                .into_pyarray(py)
                .unbind()
        };
        Ok(ValidationResult {
            spin_rad_s: col(&|r| r.spin_rad_s),
            mode: json
                .rows
                .iter()
                .map(|r| r.mode as i64)
                .collect::<Vec<i64>>()
                .into_pyarray(py)
                .unbind(),
            fe_hz: col(&|r| r.fe_hz),
            closed_form_hz: col(&|r| r.closed_form_hz),
            rel_error: col(&|r| r.rel_error),
            max_rel_error: json.max_rel_error,
            tol: json.tol,
            passed: json.pass,
            json,
        })
    }
}

#[pymethods]
impl ValidationResult {
    /// The JSON `gyrobeam validate --format json` prints for the same input.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.json).map_err(value_error)
    }

    fn __repr__(&self) -> String {
        format!(
            "ValidationResult({} rows, max_rel_error={:e}, passed={})",
            self.json.rows.len(),
            self.max_rel_error,
            self.passed
        )
    }
}
