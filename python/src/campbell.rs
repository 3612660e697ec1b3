//! `CampbellResult` and `Event`: Campbell diagrams as NumPy arrays.

use gyrobeam::campbell::BranchEvent;
use gyrobeam::pde::{Model as RustModel, Whirl};
use gyrobeam::CampbellReport;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::critical::CriticalSpeed;
use crate::errors::value_error;
use crate::model::Model;
use crate::{critical, interrupt, pool};
use pyo3::exceptions::PyValueError;

/// Sweeps at least this long run on a worker thread that Ctrl-C can stop; shorter ones
/// (well under a millisecond) run in the calling thread, still without the interpreter lock.
const INTERRUPTIBLE_SPINS: usize = 64;

/// The integer code of a whirl direction in the `whirl` arrays.
pub fn whirl_code(w: Whirl) -> i8 {
    match w.as_str() {
        "forward" => 1,
        "backward" => -1,
        _ => 0,
    }
}

/// A veering or crossing of modes `lower` and `lower + 1` along a sweep.
#[pyclass(frozen, get_all, module = "gyrobeam")]
#[derive(Clone)]
pub struct Event {
    /// `"veering"` (the gap has a local minimum below 2 %) or `"crossing"` (a double root).
    kind: String,
    /// The lower mode number (1-based); the other is `lower + 1`.
    lower: usize,
    /// Spin rate of the closest approach on the sweep grid [rad/s].
    spin_rad_s: f64,
    /// The gap there [Hz].
    gap_hz: f64,
    /// The gap relative to the upper frequency.
    relative_gap: f64,
}

impl Event {
    /// The Python event of a library event.
    pub(crate) fn from_rust(e: &BranchEvent) -> Self {
        let kind = serde_json::to_value(e.kind)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default();
        Event {
            kind,
            lower: e.lower,
            spin_rad_s: e.spin_rad_s,
            gap_hz: e.gap_hz,
            relative_gap: e.relative_gap,
        }
    }
}

#[pymethods]
impl Event {
    /// The upper mode number, `lower + 1`.
    #[getter]
    fn upper(&self) -> usize {
        self.lower + 1
    }

    fn __repr__(&self) -> String {
        format!(
            "Event(kind={:?}, lower={}, spin_rad_s={}, gap_hz={:e}, relative_gap={:e})",
            self.kind, self.lower, self.spin_rad_s, self.gap_hz, self.relative_gap
        )
    }
}

/// A Campbell diagram: the first `modes` natural frequencies at each spin rate.
///
/// Arrays (NumPy, owned by the result): `spin_rad_s` (n,) float64, `frequency_hz` (n, modes)
/// float64 with `frequency_hz[j, k]` mode k + 1 at spin j, `whirl` (n, modes) int8 with
/// +1 forward, -1 backward, 0 none (`whirl_names()` gives the strings). `events`: veerings
/// and crossings.
#[pyclass(frozen, module = "gyrobeam")]
pub struct CampbellResult {
    /// Spin rates [rad/s], shape (n,).
    #[pyo3(get)]
    spin_rad_s: Py<PyArray1<f64>>,
    /// Natural frequencies [Hz], shape (n, modes).
    #[pyo3(get)]
    frequency_hz: Py<PyArray2<f64>>,
    /// Whirl codes, shape (n, modes): +1 forward, -1 backward, 0 none.
    #[pyo3(get)]
    whirl: Py<PyArray2<i8>>,
    /// Veerings and crossings (list of `Event`).
    #[pyo3(get)]
    events: Py<PyAny>,
    /// The model the diagram belongs to.
    #[pyo3(get)]
    model: Model,
    /// `None` for the closed form; `{"consistent": {"elements": N}}` or
    /// `{"lumped": {"bodies": N}}` for FE results.
    #[pyo3(get)]
    discretisation: Py<PyAny>,
    report: CampbellReport,
    fe: bool,
}

/// Flattens `rows[j][k]` (every row `modes` long) into an (n, modes) array.
pub(crate) fn table<T: Copy, U: numpy::Element>(
    py: Python<'_>,
    rows: &[Vec<T>],
    modes: usize,
    f: impl Fn(T) -> U,
) -> PyResult<Py<PyArray2<U>>> {
    let flat: Vec<U> = rows.iter().flat_map(|r| r.iter().map(|&x| f(x))).collect();
    let a = Array2::from_shape_vec((rows.len(), modes), flat).map_err(value_error)?;
    Ok(a.into_pyarray(py).unbind())
}

/// The whirl labels of whirl codes: `"forward"`, `"backward"` or `"none"`, same shape.
pub(crate) fn whirl_names<'py>(
    py: Python<'py>,
    codes: &Py<PyArray2<i8>>,
) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let names = np.call_method1("array", (["none", "forward", "backward"],))?;
    // code 0 -> 0, +1 -> 1, -1 -> 2 (negative index -1 would pick the last entry).
    let codes = codes.bind(py);
    let idx = np.call_method1("where", (codes.call_method1("__lt__", (0,))?, 2, codes))?;
    names.call_method1("__getitem__", (idx,))
}

/// Refuses excitation orders that are not finite and positive.
pub(crate) fn check_orders(orders: &[f64]) -> PyResult<()> {
    match orders.iter().find(|o| !(o.is_finite() && **o > 0.0)) {
        Some(bad) => Err(PyValueError::new_err(format!(
            "orders must be finite and > 0, got {bad}"
        ))),
        None => Ok(()),
    }
}

/// `{"order", "mode", "spin_rad_s", "frequency_hz", "whirl"}`: 1-D arrays, one entry per
/// critical speed.
pub(crate) fn critical_dict<'py>(
    py: Python<'py>,
    found: &[CriticalSpeed],
) -> PyResult<Bound<'py, PyDict>> {
    let f64s = |f: fn(&CriticalSpeed) -> f64| found.iter().map(f).collect::<Vec<f64>>();
    let d = PyDict::new(py);
    d.set_item("order", f64s(|c| c.order).into_pyarray(py))?;
    let mode: Vec<i64> = found.iter().map(|c| c.mode as i64).collect();
    d.set_item("mode", mode.into_pyarray(py))?;
    d.set_item("spin_rad_s", f64s(|c| c.spin_rad_s).into_pyarray(py))?;
    d.set_item("frequency_hz", f64s(|c| c.frequency_hz).into_pyarray(py))?;
    let whirl: Vec<i8> = found.iter().map(|c| whirl_code(c.whirl)).collect();
    d.set_item("whirl", whirl.into_pyarray(py))?;
    Ok(d)
}

/// Draws a Campbell result with `gyrobeam._plot.campbell`; returns the axes.
pub(crate) fn plot<'py>(
    result: &Bound<'py, PyAny>,
    ax: Option<Bound<'py, PyAny>>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let plot = result.py().import("gyrobeam._plot")?;
    plot.getattr("campbell")?.call((result, ax), kwargs)
}

impl CampbellResult {
    /// The arrays and lists of a report; the report is kept for `to_json`.
    pub fn build(
        py: Python<'_>,
        report: CampbellReport,
        discretisation: Option<gyrobeam_fe::Discretisation>,
    ) -> PyResult<Self> {
        crate::errors::check_finite(&report)?;
        let modes = report.frequency_hz.first().map_or(0, Vec::len);
        let items: Vec<Event> = report.events.iter().map(Event::from_rust).collect();
        let events = PyList::new(py, items)?.into_any().unbind();
        let disc = match discretisation {
            Some(d) => {
                let text = serde_json::to_string(&d).map_err(value_error)?;
                py.import("json")?.call_method1("loads", (text,))?.unbind()
            }
            None => py.None(),
        };
        Ok(CampbellResult {
            spin_rad_s: report.spin_rad_s.clone().into_pyarray(py).unbind(),
            frequency_hz: table(py, &report.frequency_hz, modes, |x| x)?,
            whirl: table(py, &report.whirl, modes, whirl_code)?,
            events,
            model: Model {
                inner: report.model,
            },
            discretisation: disc,
            fe: discretisation.is_some(),
            report,
        })
    }
}

/// The closed-form sweep of `gyrobeam campbell`, interruptible when long.
pub fn closed_form(
    py: Python<'_>,
    model: RustModel,
    spins: Vec<f64>,
    modes: usize,
) -> PyResult<CampbellResult> {
    let report = if spins.len() >= INTERRUPTIBLE_SPINS {
        interrupt::run(py, |cancel| {
            pool::install(|| {
                gyrobeam::campbell_report_with_progress(&model, &spins, modes, &|_| cancel.check())
            })
        })?
    } else {
        py.detach(|| gyrobeam::campbell_report(&model, &spins, modes))
    }
    .map_err(value_error)?;
    CampbellResult::build(py, report, None)
}

#[pymethods]
impl CampbellResult {
    /// The whirl labels as strings: `"forward"`, `"backward"` or `"none"`, shape (n, modes).
    fn whirl_names<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        whirl_names(py, &self.whirl)
    }

    /// The JSON the command line prints for the same diagram (`gyrobeam campbell --format
    /// json`, or `gyrobeam fe campbell --format json` for FE results).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(value_error)
    }

    /// Draws the diagram with matplotlib (frequency against spin, one line per mode, forward
    /// whirl solid, backward dashed) on `ax`, or a new figure; returns the axes.
    #[pyo3(signature = (ax=None, **kwargs))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<Bound<'py, PyAny>>,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        plot(slf.as_any(), ax, kwargs)
    }

    /// Critical speeds: spins where mode k's frequency equals `order` times the spin rate,
    /// omega_k(spin) = order |spin| (an excitation `order` times per revolution, 1 for
    /// unbalance). Crossings are found as sign changes on this diagram's spin grid (two
    /// within one grid step can be missed; spin 0 is skipped) and solved by Brent's zeroin
    /// on the closed form. Returns `{"order", "mode", "spin_rad_s", "frequency_hz",
    /// "whirl"}`, 1-D arrays, one entry per crossing, ordered by order, mode, spin.
    /// Closed-form diagrams only.
    #[pyo3(signature = (orders=vec![1.0]))]
    fn critical_speeds<'py>(
        &self,
        py: Python<'py>,
        orders: Vec<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if self.fe {
            return Err(PyValueError::new_err(
                "critical speeds need a closed-form diagram (Model.campbell)",
            ));
        }
        check_orders(&orders)?;
        let (model, r) = (self.model.inner, &self.report);
        let found = py
            .detach(|| critical::speeds(&model, r, &orders))
            .map_err(value_error)?;
        critical_dict(py, &found)
    }

    fn __len__(&self, py: Python<'_>) -> usize {
        self.spin_rad_s.bind(py).len()
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let shape: Vec<usize> = self.frequency_hz.bind(py).getattr("shape")?.extract()?;
        Ok(format!(
            "CampbellResult({} spins x {} modes{})",
            shape.first().copied().unwrap_or(0),
            shape.get(1).copied().unwrap_or(0),
            if self.fe {
                ", finite elements"
            } else {
                ", closed form"
            }
        ))
    }
}
