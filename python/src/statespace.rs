//! `statespace(...)`: A, B, C, D with labels (`gyrobeam_response::state_space`), for the
//! thesis beam's FE model (`Model.statespace`, the command line's `gyrobeam statespace`)
//! and for structure models (`Structure.statespace`).

use gyrobeam_response::frf::input_load;
use gyrobeam_response::request::{check_value, DampingRequest};
use gyrobeam_response::Param;
use gyrobeam_response::{
    state_space, thesis_beam_system, Damping, ModalModel, ResponseError, StateSpace, StructureParts,
};
use gyrobeam_structure::StructureModel;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyImportError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::args::{self, bounds};
use crate::errors::structure_error;
use crate::errors::value_error;

/// The options both models share.
pub struct Options {
    /// Wheel speed [rad/s].
    pub spin: f64,
    /// Elastic modes kept (all if `None`).
    pub modes: Option<i64>,
    /// Modal damping ratio (`None` with both Rayleigh terms `None`: a structure keeps its
    /// model file's damping; the beam has none).
    pub damping: Option<f64>,
    /// Rayleigh alpha [1/s].
    pub rayleigh_alpha: Option<f64>,
    /// Rayleigh beta [s].
    pub rayleigh_beta: Option<f64>,
    /// Static residual of the modes not kept in D.
    pub static_correction: bool,
}

impl Options {
    /// The damping arguments as the library's request.
    fn damping_request(&self) -> DampingRequest {
        DampingRequest::new(self.damping, self.rayleigh_alpha, self.rayleigh_beta)
    }

    /// Whether any damping argument was given.
    fn damping_given(&self) -> bool {
        self.damping_request().given()
    }

    /// The damping the arguments give (checked by [`check`]).
    fn damping(&self) -> Damping {
        self.damping_request().validate().unwrap_or_default()
    }
}

/// The checks of `gyrobeam statespace`: the library's, so the same words apart from the
/// parameter's name (`damping` for `--damping`).
fn check(o: &Options) -> PyResult<Option<usize>> {
    o.damping_request().validate().map_err(structure_error)?;
    check_value(Param::Spin, o.spin, true, "finite").map_err(structure_error)?;
    o.modes
        .map(|m| args::count("modes", m, 1, bounds::FE_MODES))
        .transpose()
}

/// The state space of `modal` at `spins` after checking the names.
fn export(
    modal: &ModalModel,
    spins: &[f64],
    inputs: &[String],
    outputs: &[String],
    static_correction: bool,
) -> Result<StateSpace, ResponseError> {
    for i in inputs {
        input_load(&modal.system, "inputs", i, &[1.0])?;
    }
    for out in outputs {
        modal.system.output("outputs", out)?;
    }
    state_space(modal, spins, inputs, outputs, static_correction)
}

/// `Model.statespace`: the thesis beam's consistent FE model (`elements`) at `spin`.
pub fn beam(
    py: Python<'_>,
    model: &gyrobeam::pde::Model,
    elements: i64,
    inputs: &[String],
    outputs: &[String],
    o: &Options,
) -> PyResult<StateSpaceResult> {
    let modes = check(o)?;
    let elements = args::count("elements", elements, 1, bounds::ELEMENTS)?;
    let ss = py
        .detach(|| {
            let mut sys = thesis_beam_system(model, elements, o.spin)?;
            sys.damping = o.damping();
            let modal = ModalModel::new(&sys, modes)?;
            export(&modal, &[o.spin], inputs, outputs, o.static_correction)
        })
        .map_err(structure_error)?;
    StateSpaceResult::new(py, ss)
}

/// `Structure.statespace`: the driven parts (`rotor`; all if empty) at `spin`, the others
/// at their file speed.
pub fn structure(
    py: Python<'_>,
    model: &StructureModel,
    rotor: &[String],
    inputs: &[String],
    outputs: &[String],
    o: &Options,
) -> PyResult<StateSpaceResult> {
    let modes = check(o)?;
    model
        .check_spin(Param::Spin, rotor, o.spin)
        .map_err(structure_error)?;
    // As `gyrobeam statespace`: assembled once, the sparse reduction, the arguments'
    // damping (if any) carried onto the reduced model.
    let ss = py
        .detach(|| {
            let parts = StructureParts::new(model)?;
            let modes = parts.modes_to_keep(modes)?;
            let mut sys = parts.system.clone();
            let mut spins: Vec<f64> = sys.rotors().iter().map(|r| r.spin_rad_s).collect();
            if rotor.is_empty() {
                spins.iter_mut().for_each(|s| *s = o.spin);
            }
            for name in rotor {
                spins[sys.rotor_index("rotor", name)?] = o.spin;
            }
            let mut modal = parts.modal_model(model, modes)?;
            if o.damping_given() {
                sys.damping = o.damping();
                modal = modal.with_system(&sys)?;
            }
            export(&modal, &spins, inputs, outputs, o.static_correction)
        })
        .map_err(structure_error)?;
    StateSpaceResult::new(py, ss)
}

/// A labelled state-space model x' = A x + B u, y = C x + D u.
///
/// States: the rigid frame coordinates and their rates (`rigid.<label>`,
/// `rigid.<label>.rate`), then the kept elastic modal coordinates (`mode<j>.q`,
/// `mode<j>.v`, unit modal mass). Inputs are real load patterns [N or N m]; a rotating
/// load has two (`.u`, `.v`). Outputs: node dofs [m or rad] or lines of sight.
#[pyclass(frozen, module = "gyrobeam")]
pub struct StateSpaceResult {
    /// A, shape (states, states) [1/s and 1/s^2 blocks].
    #[pyo3(get, name = "A")]
    a: Py<PyArray2<f64>>,
    /// B, shape (states, inputs).
    #[pyo3(get, name = "B")]
    b: Py<PyArray2<f64>>,
    /// C, shape (outputs, states).
    #[pyo3(get, name = "C")]
    c: Py<PyArray2<f64>>,
    /// D, shape (outputs, inputs): the static residual of the modes not kept.
    #[pyo3(get, name = "D")]
    d: Py<PyArray2<f64>>,
    /// State labels.
    #[pyo3(get)]
    states: Vec<String>,
    /// Input labels.
    #[pyo3(get)]
    inputs: Vec<String>,
    /// Output labels.
    #[pyo3(get)]
    outputs: Vec<String>,
    /// Rotor speeds [rad/s], one per rotor / CMG.
    #[pyo3(get)]
    spins_rad_s: Py<PyArray1<f64>>,
    /// Elastic mode frequencies (frozen) [Hz], shape (modes,).
    #[pyo3(get)]
    mode_frequency_hz: Py<PyArray1<f64>>,
    ss: StateSpace,
}

fn array(py: Python<'_>, rows: &[Vec<f64>], cols: usize) -> PyResult<Py<PyArray2<f64>>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Ok(Array2::from_shape_vec((rows.len(), cols), flat)
        .map_err(value_error)?
        .into_pyarray(py)
        .unbind())
}

impl StateSpaceResult {
    fn new(py: Python<'_>, ss: StateSpace) -> PyResult<Self> {
        crate::errors::check_finite(&ss)?;
        let (n, m) = (ss.states.len(), ss.inputs.len());
        Ok(StateSpaceResult {
            a: array(py, &ss.a, n)?,
            b: array(py, &ss.b, m)?,
            c: array(py, &ss.c, n)?,
            d: array(py, &ss.d, m)?,
            states: ss.states.clone(),
            inputs: ss.inputs.clone(),
            outputs: ss.outputs.clone(),
            spins_rad_s: ss.spins_rad_s.clone().into_pyarray(py).unbind(),
            mode_frequency_hz: ss
                .modes
                .iter()
                .map(|r| r.frequency_hz)
                .collect::<Vec<f64>>()
                .into_pyarray(py)
                .unbind(),
            ss,
        })
    }
}

#[pymethods]
impl StateSpaceResult {
    /// The JSON `gyrobeam statespace --format json` prints for the same input.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string_pretty(&self.ss).map_err(value_error)
    }

    /// Per elastic mode: `{"mode", "frequency_hz", "controllability" (modes, inputs),
    /// "observability" (modes, outputs), "gyroscopic_coupling"}` as arrays.
    fn mode_ranking<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = &self.ss.modes;
        let d = PyDict::new(py);
        d.set_item(
            "mode",
            r.iter()
                .map(|m| m.mode as i64)
                .collect::<Vec<i64>>()
                .into_pyarray(py),
        )?;
        d.set_item(
            "frequency_hz",
            r.iter()
                .map(|m| m.frequency_hz)
                .collect::<Vec<f64>>()
                .into_pyarray(py),
        )?;
        let ctrl: Vec<Vec<f64>> = r.iter().map(|m| m.controllability.clone()).collect();
        let obs: Vec<Vec<f64>> = r.iter().map(|m| m.observability.clone()).collect();
        d.set_item("controllability", array(py, &ctrl, self.ss.inputs.len())?)?;
        d.set_item("observability", array(py, &obs, self.ss.outputs.len())?)?;
        d.set_item(
            "gyroscopic_coupling",
            r.iter()
                .map(|m| m.gyroscopic_coupling)
                .collect::<Vec<f64>>()
                .into_pyarray(py),
        )?;
        Ok(d)
    }

    /// The model as a python-control `StateSpace`, the labels as its signal names with
    /// `.` written `_` (python-control refuses dots in names); `ImportError` if
    /// python-control is not installed.
    fn to_control<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let control = py.import("control").map_err(|e| {
            PyImportError::new_err(format!(
                "to_control() needs python-control, which is not installed: pip install \
                 control (or pip install 'gyrobeam[control]') ({e})"
            ))
        })?;
        let names =
            |v: &[String]| -> Vec<String> { v.iter().map(|s| s.replace('.', "_")).collect() };
        let kw = PyDict::new(py);
        kw.set_item("states", names(&self.states))?;
        kw.set_item("inputs", names(&self.inputs))?;
        kw.set_item("outputs", names(&self.outputs))?;
        control.getattr("ss")?.call(
            (
                self.a.bind(py),
                self.b.bind(py),
                self.c.bind(py),
                self.d.bind(py),
            ),
            Some(&kw),
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "StateSpaceResult({} states, {} inputs, {} outputs)",
            self.ss.states.len(),
            self.ss.inputs.len(),
            self.ss.outputs.len()
        )
    }
}
