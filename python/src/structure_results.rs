//! `StructureCampbellResult` and `StructureModesResult`: a structure's Campbell diagram and
//! complex modes as NumPy arrays.

use std::collections::BTreeMap;

use gyrobeam::campbell::{crossings, CriticalSpeed, ExcitationLine};
use gyrobeam::exact::ExactStructureModes;
use gyrobeam::pde::Whirl;
use gyrobeam_structure as st;
use numpy::ndarray::Array3;
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2, PyArray3, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::campbell::{check_orders, critical_dict, plot, table, whirl_code, whirl_names, Event};
use crate::errors::structure_error;
use crate::errors::value_error;
use crate::pool;
use crate::structure::{Solved, Structure};

/// Relative tolerance of a critical spin.
const CRITICAL_RTOL: f64 = 1e-12;

/// A structure's Campbell diagram (`gyrobeam campbell --config FILE`).
#[pyclass(frozen, module = "gyrobeam")]
pub struct StructureCampbellResult {
    /// Spin rates of the driven parts [rad/s], shape (n,).
    #[pyo3(get)]
    spin_rad_s: Py<PyArray1<f64>>,
    /// Natural frequencies [Hz], shape (n, modes), ascending in each row.
    #[pyo3(get)]
    frequency_hz: Py<PyArray2<f64>>,
    /// Whirl codes about the first driven part's axis, shape (n, modes).
    #[pyo3(get)]
    whirl: Py<PyArray2<i8>>,
    /// `{part: whirl codes (n, modes)}` about each part's own axis.
    #[pyo3(get)]
    whirl_by_rotor: Py<PyDict>,
    /// Mode identity carried across spins by shape correlation, shape (n, modes).
    #[pyo3(get)]
    branch: Py<PyArray2<i64>>,
    /// Veerings and crossings (list of `Event`).
    #[pyo3(get)]
    events: Py<PyAny>,
    /// The driven parts.
    #[pyo3(get)]
    driven: Vec<String>,
    /// Frozen elastic modes kept in the reduced problem.
    #[pyo3(get)]
    frozen_modes: usize,
    /// The solver, `"exact"` or `"fe"`.
    #[pyo3(get)]
    method: &'static str,
    /// The structure.
    #[pyo3(get)]
    structure: Py<Structure>,
    solved: Solved,
    selection: st::SpinSelection,
    report: st::StructureCampbell,
}

impl StructureCampbellResult {
    /// The arrays of a report; the report is kept for `to_json`.
    pub fn build(
        py: Python<'_>,
        structure: Py<Structure>,
        solved: Solved,
        selection: st::SpinSelection,
        report: st::StructureCampbell,
    ) -> PyResult<Self> {
        crate::errors::check_finite(&report)?;
        let modes = report.frequency_hz.first().map_or(0, Vec::len);
        let by_rotor = PyDict::new(py);
        for (name, w) in &report.whirl_by_rotor {
            by_rotor.set_item(name, table(py, w, modes, whirl_code)?)?;
        }
        let items: Vec<Event> = report.events.iter().map(Event::from_rust).collect();
        Ok(StructureCampbellResult {
            spin_rad_s: report.spin_rad_s.clone().into_pyarray(py).unbind(),
            frequency_hz: table(py, &report.frequency_hz, modes, |x| x)?,
            whirl: table(py, &report.whirl, modes, whirl_code)?,
            whirl_by_rotor: by_rotor.unbind(),
            branch: table(py, &report.branch, modes, |b| b as i64)?,
            events: PyList::new(py, items)?.into_any().unbind(),
            driven: report.driven.clone(),
            frozen_modes: report.frozen_modes,
            method: report.method,
            structure,
            solved,
            selection,
            report,
        })
    }
}

/// Frequency [Hz] and whirl of mode `k` (0-based) at one spin of the driven parts, by the
/// solver of the diagram.
fn mode_at(
    solved: &Solved,
    sel: &st::SpinSelection,
    spin: f64,
    k: usize,
) -> Result<(f64, Whirl), String> {
    let r = match solved {
        Solved::Fe(a) => st::campbell(a, sel, &[spin], k + 1).map_err(|e| e.to_string())?,
        Solved::Exact(e) => e.campbell(sel, &[spin], k + 1).map_err(|e| e.to_string())?,
    };
    Ok((r.frequency_hz[0][k], r.whirl[0][k]))
}

#[pymethods]
impl StructureCampbellResult {
    /// The whirl labels as strings, shape (n, modes).
    fn whirl_names<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        whirl_names(py, &self.whirl)
    }

    /// The JSON `gyrobeam campbell --config FILE --format json` prints for the same input.
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(value_error)
    }

    /// Draws the diagram with matplotlib (as `CampbellResult.plot`); returns the axes.
    #[pyo3(signature = (ax=None, **kwargs))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<Bound<'py, PyAny>>,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        plot(slf.as_any(), ax, kwargs)
    }

    /// Critical speeds: spins of the driven parts where mode k's frequency equals `order`
    /// times the spin, omega_k = order |spin| (mode k by ascending frequency). Bracketed by
    /// sign changes on this diagram's spin grid (two within one grid step can be missed;
    /// spin 0 is skipped) and solved by Brent's zeroin, each evaluation a certified
    /// spectrum by the diagram's solver (the same reduced model for `"fe"`). Returns `{"order", "mode", "spin_rad_s",
    /// "frequency_hz", "whirl"}`, 1-D arrays, one entry per crossing.
    #[pyo3(signature = (orders=vec![1.0]))]
    fn critical_speeds<'py>(
        &self,
        py: Python<'py>,
        orders: Vec<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        check_orders(&orders)?;
        let r = &self.report;
        let (solved, sel) = (&self.solved, &self.selection);
        let modes = r.frequency_hz.first().map_or(0, Vec::len);
        let found = py
            .detach(|| {
                pool::install(|| {
                    let tau = std::f64::consts::TAU;
                    let mut order: Vec<usize> = (0..r.spin_rad_s.len()).collect();
                    order.sort_by(|&i, &j| r.spin_rad_s[i].total_cmp(&r.spin_rad_s[j]));
                    let grid: Vec<f64> = order.iter().map(|&i| r.spin_rad_s[i]).collect();
                    let samples: Vec<Vec<f64>> = order
                        .iter()
                        .map(|&i| r.frequency_hz[i].iter().map(|f| tau * f).collect())
                        .collect();
                    let found = crossings(
                        &grid,
                        &samples,
                        &orders,
                        modes,
                        ExcitationLine::Magnitude,
                        CRITICAL_RTOL,
                        |s, k| mode_at(solved, sel, s, k).map(|(f, _)| Some(tau * f)),
                    )?;
                    found
                        .into_iter()
                        .map(|c| {
                            let (f, w) = mode_at(solved, sel, c.spin_rad_s, c.mode - 1)?;
                            Ok(CriticalSpeed {
                                order: c.order,
                                mode: c.mode,
                                spin_rad_s: c.spin_rad_s,
                                frequency_hz: f,
                                whirl: w,
                            })
                        })
                        .collect::<Result<Vec<_>, String>>()
                })
            })
            .map_err(structure_error)?;
        critical_dict(py, &found)
    }

    fn __len__(&self, py: Python<'_>) -> usize {
        self.spin_rad_s.bind(py).len()
    }

    fn __repr__(&self) -> String {
        format!(
            "StructureCampbellResult({} spins x {} modes, driven: {})",
            self.report.spin_rad_s.len(),
            self.report.frequency_hz.first().map_or(0, Vec::len),
            self.report.driven.join(", ")
        )
    }
}

/// A structure's complex modes at one spin (`gyrobeam modes --config FILE`).
///
/// Shapes: motion = Re(x e^{i omega t}), x^H M x = 1 (`normalisation`).
#[pyclass(frozen, module = "gyrobeam")]
pub struct StructureModesResult {
    /// Spin of the driven parts [rad/s].
    #[pyo3(get)]
    spin_rad_s: f64,
    /// `{part: spin [rad/s]}` of every spinning part.
    #[pyo3(get)]
    spins_rad_s: BTreeMap<String, f64>,
    /// Mode numbers, 1-based, shape (modes,).
    #[pyo3(get)]
    index: Py<PyArray1<i64>>,
    /// Natural frequencies [Hz], shape (modes,).
    #[pyo3(get)]
    frequency_hz: Py<PyArray1<f64>>,
    /// Circular frequencies [rad/s], shape (modes,).
    #[pyo3(get)]
    omega_rad_s: Py<PyArray1<f64>>,
    /// Periods [s] (inf for a 0 Hz entry), shape (modes,).
    #[pyo3(get)]
    period_s: Py<PyArray1<f64>>,
    /// Whirl codes about the first driven part's axis, shape (modes,).
    #[pyo3(get)]
    whirl: Py<PyArray1<i8>>,
    /// `{part: whirl codes (modes,)}` about each part's own axis.
    #[pyo3(get)]
    whirl_by_rotor: Py<PyDict>,
    /// `{part: semi-major axis [rad] (modes,)}` of each shaft-tip ellipse.
    #[pyo3(get)]
    ellipse_major_rad: Py<PyDict>,
    /// `{part: semi-minor axis [rad] (modes,)}` of each shaft-tip ellipse.
    #[pyo3(get)]
    ellipse_minor_rad: Py<PyDict>,
    /// `{cmg: complex gimbal angle amplitude [rad] (modes,)}`.
    #[pyo3(get)]
    gimbal_rad: Py<PyDict>,
    /// Model node names, the second axis of the shape arrays.
    #[pyo3(get)]
    nodes: Vec<String>,
    /// Complex node displacements [m], shape (modes, nodes, 3), global x, y, z.
    #[pyo3(get)]
    displacement_m: Py<PyArray3<Complex64>>,
    /// Complex node rotations [rad], shape (modes, nodes, 3), global x, y, z.
    #[pyo3(get)]
    rotation_rad: Py<PyArray3<Complex64>>,
    /// `{"by_member" | "by_rigid_body" | "by_rotor": {name: share (modes,)}}`, fractions
    /// of the kinetic energy x^H M x (each mode's shares sum to 1).
    #[pyo3(get)]
    kinetic_energy_share: Py<PyDict>,
    /// How the shapes are scaled.
    #[pyo3(get)]
    normalisation: &'static str,
    /// The solver, `"exact"` or `"fe"`.
    #[pyo3(get)]
    method: &'static str,
    /// `{member: {"s": fractions of the length (points,), "displacement_m": (modes, points,
    /// 3) complex, "rotation_rad": (modes, points, 3) complex}}`: the motion inside each
    /// member, global axes, same scaling (exact method; empty for `"fe"`).
    #[pyo3(get)]
    member_points: Py<PyDict>,
    report: ModesReport,
}

/// The report of one modes request, by solver.
pub enum ModesReport {
    /// Finite elements.
    Fe(st::StructureModes),
    /// The exact method, with the motion inside the members.
    Exact(Box<ExactStructureModes>),
}

impl ModesReport {
    /// The keys both solvers give.
    fn modes(&self) -> &st::StructureModes {
        match self {
            ModesReport::Fe(r) => r,
            ModesReport::Exact(x) => &x.report,
        }
    }
}

/// `member_points` of exact modes.
fn member_points<'py>(py: Python<'py>, x: &ExactStructureModes) -> PyResult<Py<PyDict>> {
    let d = PyDict::new(py);
    if let Some(first) = x.member_points.first() {
        for (name, shape) in first {
            let pts = shape.s.len();
            let m = x.member_points.len();
            let mut u = Array3::<Complex64>::zeros((m, pts, 3));
            let mut r = Array3::<Complex64>::zeros((m, pts, 3));
            for (k, mode) in x.member_points.iter().enumerate() {
                let sh = &mode[name];
                for j in 0..pts {
                    for c in 0..3 {
                        let (a, b) = (sh.displacement_m[j][c], sh.rotation_rad[j][c]);
                        u[[k, j, c]] = Complex64::new(a.re, a.im);
                        r[[k, j, c]] = Complex64::new(b.re, b.im);
                    }
                }
            }
            let e = PyDict::new(py);
            e.set_item("s", shape.s.clone().into_pyarray(py))?;
            e.set_item("displacement_m", u.into_pyarray(py))?;
            e.set_item("rotation_rad", r.into_pyarray(py))?;
            d.set_item(name, e)?;
        }
    }
    Ok(d.unbind())
}

/// `{name: (modes,) array}` of a per-mode map.
fn per_mode<'py, T: Copy + numpy::Element, V>(
    py: Python<'py>,
    modes: &[st::StructureMode],
    map: impl Fn(&st::StructureMode) -> &BTreeMap<String, V>,
    value: impl Fn(&V) -> T,
) -> PyResult<Py<PyDict>> {
    let d = PyDict::new(py);
    if let Some(first) = modes.first() {
        for name in map(first).keys() {
            let v: Vec<T> = modes.iter().map(|m| value(&map(m)[name])).collect();
            d.set_item(name, v.into_pyarray(py))?;
        }
    }
    Ok(d.unbind())
}

impl StructureModesResult {
    /// The arrays of a report.
    pub fn build(
        py: Python<'_>,
        model: &st::StructureModel,
        report: ModesReport,
    ) -> PyResult<Self> {
        match &report {
            ModesReport::Fe(r) => crate::errors::check_finite(r)?,
            ModesReport::Exact(x) => crate::errors::check_finite(x)?,
        }
        let (method, points) = match &report {
            ModesReport::Fe(_) => ("fe", PyDict::new(py).unbind()),
            ModesReport::Exact(x) => ("exact", member_points(py, x)?),
        };
        let modes = report.modes();
        let m = &modes.modes;
        let col = |f: &dyn Fn(&st::StructureMode) -> f64| {
            m.iter()
                .map(f)
                .collect::<Vec<f64>>()
                .into_pyarray(py)
                .unbind()
        };
        let nodes: Vec<String> = model.nodes().iter().map(|n| n.name.clone()).collect();
        let shape = |f: &dyn Fn(&st::NodeMotion) -> [Complex64; 3]| {
            let mut a = Array3::<Complex64>::zeros((m.len(), nodes.len(), 3));
            for (k, mode) in m.iter().enumerate() {
                for (i, n) in mode.nodes.iter().enumerate() {
                    for (d, z) in f(n).iter().enumerate() {
                        a[[k, i, d]] = *z;
                    }
                }
            }
            a.into_pyarray(py).unbind()
        };
        let energy = PyDict::new(py);
        energy.set_item(
            "by_member",
            per_mode(py, m, |x| &x.kinetic_energy_share.by_member, |v| *v)?,
        )?;
        energy.set_item(
            "by_rigid_body",
            per_mode(py, m, |x| &x.kinetic_energy_share.by_rigid_body, |v| *v)?,
        )?;
        energy.set_item(
            "by_rotor",
            per_mode(py, m, |x| &x.kinetic_energy_share.by_rotor, |v| *v)?,
        )?;
        let c = |z: &st::Complex64| Complex64::new(z.re, z.im);
        Ok(StructureModesResult {
            spin_rad_s: modes.spin_rad_s,
            spins_rad_s: modes.spins_rad_s.clone(),
            index: m
                .iter()
                .map(|x| x.index as i64)
                .collect::<Vec<i64>>()
                .into_pyarray(py)
                .unbind(),
            frequency_hz: col(&|x| x.frequency_hz),
            omega_rad_s: col(&|x| x.omega_rad_s),
            period_s: col(&|x| x.period_s),
            whirl: m
                .iter()
                .map(|x| whirl_code(x.whirl))
                .collect::<Vec<i8>>()
                .into_pyarray(py)
                .unbind(),
            whirl_by_rotor: per_mode(py, m, |x| &x.whirl_by_rotor, |w| whirl_code(*w))?,
            ellipse_major_rad: per_mode(py, m, |x| &x.ellipses, |e| e.semi_major_rad)?,
            ellipse_minor_rad: per_mode(py, m, |x| &x.ellipses, |e| e.semi_minor_rad)?,
            gimbal_rad: per_mode(py, m, |x| &x.gimbal_rad, c)?,
            displacement_m: shape(&|n| n.displacement_m.map(|z| c(&z))),
            rotation_rad: shape(&|n| n.rotation_rad.map(|z| c(&z))),
            nodes,
            kinetic_energy_share: energy.unbind(),
            normalisation: modes.normalisation,
            method,
            member_points: points,
            report,
        })
    }
}

#[pymethods]
impl StructureModesResult {
    /// The whirl labels, one per mode.
    fn whirl_names(&self) -> Vec<&'static str> {
        let r = self.report.modes();
        r.modes.iter().map(|m| m.whirl.as_str()).collect()
    }

    /// The JSON `gyrobeam modes --config FILE --format json` prints for the same input.
    fn to_json(&self) -> PyResult<String> {
        match &self.report {
            ModesReport::Fe(r) => serde_json::to_string(r),
            ModesReport::Exact(x) => serde_json::to_string(x),
        }
        .map_err(value_error)
    }

    fn __len__(&self) -> usize {
        self.report.modes().modes.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "StructureModesResult({} modes at {:?} rad/s, {} nodes)",
            self.report.modes().modes.len(),
            self.report.modes().spin_rad_s,
            self.nodes.len()
        )
    }
}
