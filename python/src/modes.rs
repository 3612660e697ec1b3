//! `ModesResult`: complex mode shapes, whirl and tip ellipses at one spin rate.

use gyrobeam::pde::Model as RustModel;
use gyrobeam::ModesReport;
use numpy::ndarray::{Array2, Array3};
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;

use crate::campbell::whirl_code;
use crate::errors::value_error;
use crate::model::Model;

/// The first modes at one spin rate, as `gyrobeam modes` gives them.
///
/// Real motion of mode k (time dependence e^{+i omega t}, eq. 5.68):
/// u1(z, t) = bending_m[k] cos(omega t), psi(z, t) = torsion_rad[k] sin(omega t); the
/// complex shapes (`complex_shapes()`) are f and -i g, so that motion = Re(shape e^{i omega t}).
/// Normalisation: see `normalisation`.
#[pyclass(frozen, module = "gyrobeam")]
pub struct ModesResult {
    /// Spin rate [rad/s].
    #[pyo3(get)]
    spin_rad_s: f64,
    /// Mode numbers, 1-based (1 = nutation branch), shape (modes,).
    #[pyo3(get)]
    index: Py<PyArray1<i64>>,
    /// Natural frequencies [Hz], shape (modes,).
    #[pyo3(get)]
    frequency_hz: Py<PyArray1<f64>>,
    /// Circular frequencies [rad/s], shape (modes,).
    #[pyo3(get)]
    omega_rad_s: Py<PyArray1<f64>>,
    /// Periods [s] (inf for the 0 Hz mode at zero spin), shape (modes,).
    #[pyo3(get)]
    period_s: Py<PyArray1<f64>>,
    /// Whirl codes: +1 forward, -1 backward, 0 none, shape (modes,).
    #[pyo3(get)]
    whirl: Py<PyArray1<i8>>,
    /// f'(L) [rad]: tip bending slope, the tip ellipse's semi-axis along b3, shape (modes,).
    #[pyo3(get)]
    tip_slope_rad: Py<PyArray1<f64>>,
    /// g(L) [rad]: tip twist, the tip ellipse's semi-axis along b2, shape (modes,).
    #[pyo3(get)]
    tip_twist_rad: Py<PyArray1<f64>>,
    /// Stations z [m] from the free end (0) to the rotor (L), shape (points,).
    #[pyo3(get)]
    z_m: Py<PyArray1<f64>>,
    /// f(z) [m], shape (modes, points).
    #[pyo3(get)]
    bending_m: Py<PyArray2<f64>>,
    /// g(z) [rad], shape (modes, points).
    #[pyo3(get)]
    torsion_rad: Py<PyArray2<f64>>,
    /// How the shapes are scaled.
    #[pyo3(get)]
    normalisation: &'static str,
    /// The model.
    #[pyo3(get)]
    model: Model,
    report: ModesReport,
}

fn column<T: numpy::Element>(
    py: Python<'_>,
    r: &ModesReport,
    f: impl Fn(&gyrobeam::ModeReport) -> T,
) -> Py<PyArray1<T>> {
    r.modes
        .iter()
        .map(f)
        .collect::<Vec<T>>()
        .into_pyarray(py)
        .unbind()
}

fn grid(
    py: Python<'_>,
    r: &ModesReport,
    points: usize,
    f: impl Fn(&gyrobeam::ModeReport) -> &[f64],
) -> PyResult<Py<PyArray2<f64>>> {
    let flat: Vec<f64> = r.modes.iter().flat_map(|m| f(m).iter().copied()).collect();
    let a = Array2::from_shape_vec((r.modes.len(), points), flat).map_err(value_error)?;
    Ok(a.into_pyarray(py).unbind())
}

/// A complex (modes, points) array.
type ComplexShape<'py> = Bound<'py, PyArray2<Complex64>>;

/// `gyrobeam modes`: the library's modes report, computed without the interpreter lock.
pub fn compute(
    py: Python<'_>,
    model: RustModel,
    spin: f64,
    modes: usize,
    points: usize,
) -> PyResult<ModesResult> {
    let report = py
        .detach(|| gyrobeam::modes_report(&model, spin, modes, points))
        .map_err(value_error)?;
    crate::errors::check_finite(&report)?;
    Ok(ModesResult {
        spin_rad_s: report.spin_rad_s,
        index: column(py, &report, |m| m.index as i64),
        frequency_hz: column(py, &report, |m| m.frequency_hz),
        omega_rad_s: column(py, &report, |m| m.omega_rad_s),
        period_s: column(py, &report, |m| m.period_s),
        whirl: column(py, &report, |m| whirl_code(m.whirl)),
        tip_slope_rad: column(py, &report, |m| m.tip.slope),
        tip_twist_rad: column(py, &report, |m| m.tip.twist),
        z_m: report
            .modes
            .first()
            .map_or_else(Vec::new, |m| m.z_m.clone())
            .into_pyarray(py)
            .unbind(),
        bending_m: grid(py, &report, points, |m| &m.bending)?,
        torsion_rad: grid(py, &report, points, |m| &m.torsion)?,
        normalisation: report.normalisation,
        model: Model { inner: model },
        report,
    })
}

#[pymethods]
impl ModesResult {
    /// `(bending, torsion)`, complex128 arrays of shape (modes, points): f(z) [m] and
    /// -i g(z) [rad], so that u1 = Re(bending e^{i omega t}), psi = Re(torsion e^{i omega t}).
    fn complex_shapes<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(ComplexShape<'py>, ComplexShape<'py>)> {
        let n = self.report.modes.len();
        let p = self.report.modes.first().map_or(0, |m| m.z_m.len());
        let b: Vec<Complex64> = self
            .report
            .modes
            .iter()
            .flat_map(|m| m.bending.iter().map(|&f| Complex64::new(f, 0.0)))
            .collect();
        let t: Vec<Complex64> = self
            .report
            .modes
            .iter()
            .flat_map(|m| m.torsion.iter().map(|&g| Complex64::new(0.0, -g)))
            .collect();
        let b = Array2::from_shape_vec((n, p), b).map_err(value_error)?;
        let t = Array2::from_shape_vec((n, p), t).map_err(value_error)?;
        Ok((b.into_pyarray(py), t.into_pyarray(py)))
    }

    /// The rotor-shaft tip's path over one period, shape (modes, samples, 2): its
    /// displacement (along b2, along b3) = (g(L) sin(omega t), -f'(L) cos(omega t)) per unit
    /// shaft length, at omega t = 2 pi i / (samples - 1). Forward whirl runs
    /// counter-clockwise seen from +b1 (b2 towards b3).
    #[pyo3(signature = (samples=65))]
    fn tip_ellipse<'py>(
        &self,
        py: Python<'py>,
        samples: i64,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let samples = crate::args::count("samples", samples, 2, 1_000_000)?;
        let n = self.report.modes.len();
        let mut a = Array3::<f64>::zeros((n, samples, 2));
        for (k, m) in self.report.modes.iter().enumerate() {
            for i in 0..samples {
                let th = std::f64::consts::TAU * i as f64 / (samples - 1) as f64;
                a[[k, i, 0]] = m.tip.twist * th.sin();
                a[[k, i, 1]] = -m.tip.slope * th.cos();
            }
        }
        Ok(a.into_pyarray(py))
    }

    /// The whirl labels: `"forward"`, `"backward"` or `"none"`, one per mode.
    fn whirl_names(&self) -> Vec<&'static str> {
        self.report.modes.iter().map(|m| m.whirl.as_str()).collect()
    }

    /// The JSON `gyrobeam modes --format json` prints for the same input.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(value_error)
    }

    /// Draws the shapes with matplotlib (bending and torsion against z, one line per mode);
    /// returns the two axes.
    #[pyo3(signature = (axes=None, **kwargs))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        axes: Option<Bound<'py, PyAny>>,
        kwargs: Option<&Bound<'py, pyo3::types::PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let plot = slf.py().import("gyrobeam._plot")?;
        plot.getattr("modes")?.call((slf, axes), kwargs)
    }

    fn __len__(&self) -> usize {
        self.report.modes.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "ModesResult({} modes at {:?} rad/s, {} points)",
            self.report.modes.len(),
            self.report.spin_rad_s,
            self.report.modes.first().map_or(0, |m| m.z_m.len())
        )
    }
}
