//! Eigen-decomposition of a general (non-Hermitian) complex matrix: complex Schur form
//! $A = QTQ^H$ (nalgebra), eigenvectors of the triangular $T$ by back substitution, and the
//! left eigenvectors as the rows of $V^{-1}$ (so $A = V\,\mathrm{diag}(\lambda)V^{-1}$ exactly
//! in the algebra, whatever the normalisation).

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// $A = V\,\mathrm{diag}(\lambda)\,V^{-1}$.
#[derive(Debug, Clone)]
pub struct EigenDecomposition {
    /// Eigenvalues.
    pub values: Vec<Complex64>,
    /// Right eigenvectors (columns, unit 2-norm).
    pub right: DMatrix<Complex64>,
    /// $V^{-1}$: row $k$ is the left eigenvector of $\lambda_k$ with $w_k^Tv_k = 1$.
    pub left: DMatrix<Complex64>,
}

/// Decomposes `a`; `None` if the Schur iteration fails or the eigenvectors are linearly
/// dependent (a defective matrix).
pub fn decompose(a: &DMatrix<Complex64>) -> Option<EigenDecomposition> {
    let n = a.nrows();
    if n == 0 {
        return Some(EigenDecomposition {
            values: vec![],
            right: DMatrix::zeros(0, 0),
            left: DMatrix::zeros(0, 0),
        });
    }
    let schur = nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 10_000)?;
    let (q, t) = schur.unpack();
    let scale = t
        .iter()
        .map(|z| z.norm())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let tiny = f64::EPSILON * scale;
    let mut x = DMatrix::<Complex64>::zeros(n, n);
    for k in 0..n {
        let lk = t[(k, k)];
        x[(k, k)] = Complex64::new(1.0, 0.0);
        for i in (0..k).rev() {
            let mut s = Complex64::new(0.0, 0.0);
            for j in i + 1..=k {
                s += t[(i, j)] * x[(j, k)];
            }
            let mut d = t[(i, i)] - lk;
            if d.norm() < tiny {
                d = Complex64::new(tiny, 0.0);
            }
            x[(i, k)] = -s / d;
        }
    }
    let mut v = q * x;
    for mut c in v.column_iter_mut() {
        let nrm = c.norm();
        c /= Complex64::new(nrm, 0.0);
    }
    let left = v.clone().lu().try_inverse()?;
    let values = (0..n).map(|k| t[(k, k)]).collect();
    Some(EigenDecomposition {
        values,
        right: v,
        left,
    })
}

/// Orthonormal basis of the orthogonal complement of the columns of `y` (full column rank),
/// from a Householder QR of $[Y\ I]$: the first columns of $Q$ span $Y$, the rest its
/// complement.
pub fn complement(y: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, k) = y.shape();
    if k == 0 {
        return DMatrix::identity(n, n);
    }
    let mut a = DMatrix::zeros(n, n + k);
    a.columns_mut(0, k).copy_from(y);
    a.columns_mut(k, n).fill_with_identity();
    // QR of an n x (n+k) matrix: Householder on the first n columns gives the full Q.
    let qr = nalgebra::linalg::QR::new(a.columns(0, n).into_owned());
    let q = qr.q();
    q.columns(k, n - k).into_owned()
}

/// The null space of a small real matrix $A$ (orthonormal columns): right singular vectors
/// with singular value at most `tol` (absolute).
pub fn null_space(a: &DMatrix<f64>, tol: f64) -> DMatrix<f64> {
    let n = a.ncols();
    if n == 0 {
        return DMatrix::zeros(0, 0);
    }
    // Pad to square so the SVD returns a full V.
    let rows = a.nrows().max(n);
    let mut sq = DMatrix::zeros(rows, n);
    sq.rows_mut(0, a.nrows()).copy_from(a);
    let svd = sq.svd(false, true);
    let vt = svd.v_t.expect("requested");
    let cols: Vec<DVector<f64>> = (0..n)
        .filter(|&i| svd.singular_values[i] <= tol)
        .map(|i| vt.row(i).transpose())
        .collect();
    if cols.is_empty() {
        DMatrix::zeros(n, 0)
    } else {
        DMatrix::from_columns(&cols)
    }
}
