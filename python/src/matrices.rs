//! `Structure.matrices()`: the assembled M, K, D and G per spinning part as SciPy sparse
//! matrices, and the coordinate table, exactly as `gyrobeam matrices` writes them.

use gyrobeam_structure::{self as st, AssembledSystem, CsrMatrix, StructureModel};
use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::exceptions::PyImportError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// `scipy.sparse`, imported on first use (SciPy is optional).
fn scipy_sparse(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("scipy.sparse").map_err(|e| {
        PyImportError::new_err(format!(
            "Structure.matrices() returns SciPy sparse matrices and needs SciPy, which is not \
             installed: pip install scipy (or pip install 'gyrobeam[sparse]') ({e})"
        ))
    })
}

/// A `scipy.sparse.csr_array`-compatible `csr_matrix` of `a` (every stored entry, both
/// triangles, explicit zeros dropped as the Matrix Market export drops them).
fn csr<'py>(sp: &Bound<'py, PyModule>, a: &CsrMatrix) -> PyResult<Bound<'py, PyAny>> {
    let py = sp.py();
    let n = a.dim();
    let mut indptr = Vec::with_capacity(n + 1);
    let mut indices: Vec<i64> = Vec::with_capacity(a.nnz());
    let mut data = Vec::with_capacity(a.nnz());
    indptr.push(0i64);
    for r in 0..n {
        for (c, v) in a.row(r) {
            if v != 0.0 {
                indices.push(c as i64);
                data.push(v);
            }
        }
        indptr.push(indices.len() as i64);
    }
    let parts = (
        data.into_pyarray(py),
        indices.into_pyarray(py),
        indptr.into_pyarray(py),
    );
    sp.getattr("csr_matrix")?.call1((parts, (n, n)))
}

/// The rows of the library's `dofs.csv` (`node,dof,x_m,y_m,z_m`): names and positions.
fn dof_rows(text: &str) -> (Vec<String>, Vec<String>, Vec<[f64; 3]>) {
    let (mut node, mut dof, mut pos) = (Vec::new(), Vec::new(), Vec::new());
    for line in text.lines().skip(1).filter(|l| !l.is_empty()) {
        // Names may hold commas; the four fields after the name do not.
        let f: Vec<&str> = line.rsplitn(5, ',').collect();
        let num = |s: &str| s.parse::<f64>().unwrap_or(f64::NAN);
        if f.len() == 5 {
            node.push(f[4].to_string());
            dof.push(f[3].to_string());
            pos.push([num(f[2]), num(f[1]), num(f[0])]);
        }
    }
    (node, dof, pos)
}

/// The dict `Structure.matrices()` returns.
pub fn matrices<'py>(py: Python<'py>, model: &StructureModel) -> PyResult<Bound<'py, PyDict>> {
    let sp = scipy_sparse(py)?;
    let sys = py.detach(|| AssembledSystem::new(model));
    let d = PyDict::new(py);
    d.set_item("M", csr(&sp, &sys.mass)?)?;
    d.set_item("K", csr(&sp, &sys.stiffness)?)?;
    let g = PyDict::new(py);
    for (name, m) in model.spinner_names().iter().zip(&sys.gyroscopic) {
        g.set_item(*name, csr(&sp, m)?)?;
    }
    d.set_item("G", g)?;
    let damped = sys.damping.triplets().any(|(_, _, v)| v != 0.0);
    d.set_item(
        "D",
        if damped {
            csr(&sp, &sys.damping)?
        } else {
            py.None().into_bound(py)
        },
    )?;
    let (node, dof, pos) = dof_rows(&st::dof_table(model, &sys));
    let t = PyDict::new(py);
    t.set_item("node", node)?;
    t.set_item("dof", dof)?;
    let flat: Vec<f64> = pos.iter().flatten().copied().collect();
    let p = Array2::from_shape_vec((pos.len(), 3), flat).map_err(crate::errors::value_error)?;
    t.set_item("position_m", p.into_pyarray(py))?;
    d.set_item("dofs", t)?;
    Ok(d)
}
