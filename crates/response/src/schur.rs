//! Many shifted solves with one matrix: $(sI - A)^{-1}b$ for many $s$ by a Schur form.
//!
//! $A = UTU^H$ (complex Schur: $U$ unitary, $T$ upper triangular, backward stable) once;
//! then each shift costs one triangular back substitution, $(sI - T)z = U^Hb$, $N^2/2$
//! complex multiply-adds, and an output $c^TUz$ is a dot product with the precomputed
//! $U^Tc$. Unlike a sum over eigenvectors, no ill-conditioned eigenvector basis enters, so
//! close or crossing modes cost no accuracy: the result is as accurate as a direct solve.
//!
//! A real $A$ (the modal state matrix of an FRF) is reduced by the real Schur form
//! $A = QSQ^T$ ($S$ quasi-triangular, a $2\times2$ block per complex pair), about a sixth of
//! the work of a complex QR iteration, and each $2\times2$ block is then triangularised by
//! one complex plane rotation (the `rsf2csf` step: $O(N)$ per block), giving the same kind
//! of complex Schur form $A = UTU^H$, as backward stable.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::ResponseError;

/// The Schur form of a square complex matrix, ready for shifted solves.
#[derive(Debug, Clone)]
pub struct ShiftedSchur {
    n: usize,
    /// Strict upper triangle of $T$ by rows (row `i` holds columns `i+1..n`).
    upper: Vec<Complex64>,
    /// Row starts in `upper`.
    start: Vec<usize>,
    /// Diagonal of $T$ (the eigenvalues of $A$).
    diagonal: Vec<Complex64>,
    /// $U$.
    unitary: DMatrix<Complex64>,
}

fn not_converged(n: usize) -> ResponseError {
    ResponseError::DimensionMismatch {
        what: "Schur form (QR iteration did not converge)".into(),
        expected: n,
        got: 0,
    }
}

impl ShiftedSchur {
    /// Schur form of `a`.
    pub fn new(a: DMatrix<Complex64>) -> Result<Self, ResponseError> {
        let n = a.nrows();
        let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 100 * n.max(10))
            .ok_or_else(|| not_converged(n))?;
        let (u, t) = schur.unpack();
        Ok(Self::from_triangular(u, t))
    }

    /// Schur form of a real `a`: the real Schur form, its $2\times2$ blocks triangularised
    /// by complex rotations (module docs).
    pub fn from_real(a: DMatrix<f64>) -> Result<Self, ResponseError> {
        let n = a.nrows();
        let schur = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 100 * n.max(10))
            .ok_or_else(|| not_converged(n))?;
        let (q, s) = schur.unpack();
        let mut u = q.map(|x| Complex64::new(x, 0.0));
        let mut t = s.map(|x| Complex64::new(x, 0.0));
        // Bottom up, as the block above a treated one is still real (Golub & Van Loan
        // 7.4.1; MATLAB's rsf2csf): nalgebra leaves exact zeros below the diagonal except
        // inside the blocks of complex pairs.
        for m in (1..n).rev() {
            let sub = t[(m, m - 1)].re;
            if sub == 0.0 {
                continue;
            }
            let k = m - 1;
            // An eigenvalue of the block, less T[m][m].
            let (a11, a12, a21, a22) = (t[(k, k)].re, t[(k, m)].re, sub, t[(m, m)].re);
            let half = 0.5 * (a11 - a22);
            let disc = half * half + a12 * a21;
            let root = if disc < 0.0 {
                Complex64::new(0.0, (-disc).sqrt())
            } else {
                Complex64::new(disc.sqrt(), 0.0)
            };
            let mu = Complex64::new(half, 0.0) + root;
            let r = mu.norm().hypot(sub);
            let (c, sn) = (mu / r, sub / r);
            // G = [conj(c) s; -s c]: rows k, m of T from column k on, then columns k, m of
            // T (rows 0..=m) and U by G^H.
            for j in k..n {
                let (x, y) = (t[(k, j)], t[(m, j)]);
                t[(k, j)] = c.conj() * x + y * sn;
                t[(m, j)] = c * y - x * sn;
            }
            let rotate_columns = |mat: &mut DMatrix<Complex64>, rows: usize| {
                for i in 0..rows {
                    let (x, y) = (mat[(i, k)], mat[(i, m)]);
                    mat[(i, k)] = x * c + y * sn;
                    mat[(i, m)] = y * c.conj() - x * sn;
                }
            };
            rotate_columns(&mut t, m + 1);
            rotate_columns(&mut u, n);
            // The rotation leaves rounding below the diagonal (a block of an unconverged
            // or non-standard form would leave more): refuse rather than drop it.
            let block = a11.abs() + a12.abs() + a21.abs() + a22.abs();
            if t[(m, k)].norm() > 1e-12 * block {
                return Err(not_converged(n));
            }
            t[(m, k)] = Complex64::new(0.0, 0.0);
        }
        Ok(Self::from_triangular(u, t))
    }

    /// From $U$ and the upper triangle of $T$.
    fn from_triangular(u: DMatrix<Complex64>, t: DMatrix<Complex64>) -> Self {
        let n = t.nrows();
        let mut upper = Vec::with_capacity(n * n.saturating_sub(1) / 2);
        let mut start = Vec::with_capacity(n + 1);
        for i in 0..n {
            start.push(upper.len());
            for j in i + 1..n {
                upper.push(t[(i, j)]);
            }
        }
        start.push(upper.len());
        let diagonal = (0..n).map(|i| t[(i, i)]).collect();
        ShiftedSchur {
            n,
            upper,
            start,
            diagonal,
            unitary: u,
        }
    }

    /// The eigenvalues of $A$ (diagonal of $T$).
    pub fn eigenvalues(&self) -> &[Complex64] {
        &self.diagonal
    }

    /// $U^Hb$.
    pub fn input(&self, b: &DVector<Complex64>) -> Vec<Complex64> {
        (self.unitary.adjoint() * b).as_slice().to_vec()
    }

    /// $U^Tc$, so that $c^Tx = (U^Tc)\cdot z$ for $x = Uz$.
    pub fn output(&self, c: &DVector<Complex64>) -> Vec<Complex64> {
        (self.unitary.transpose() * c).as_slice().to_vec()
    }

    /// $z = (sI - T)^{-1}r$ into `z` (length $N$); an exact singularity gives infinities.
    pub fn solve(&self, s: Complex64, r: &[Complex64], z: &mut [Complex64]) {
        let n = self.n;
        for i in (0..n).rev() {
            let row = &self.upper[self.start[i]..self.start[i + 1]];
            let mut acc = r[i];
            for (t, x) in row.iter().zip(&z[i + 1..n]) {
                acc += *t * *x;
            }
            z[i] = acc / (s - self.diagonal[i]);
        }
    }

    /// [`ShiftedSchur::solve`] for `K` right-hand sides at once: $z_k = (s_kI - T)^{-1}r_k$,
    /// its real and imaginary parts into `re` and `im` by rows (`re[i][k]` is the real
    /// part of entry `i` of solution `k`; at least $N$ rows). Every entry is computed with
    /// the same operations in the same order as `solve` (so the same bits); the `K` back
    /// substitutions run side by side, each row of $T$ read once for all of them, the parts
    /// kept apart so that the `K` products of an entry are one vector operation.
    pub fn solve_block<const K: usize>(
        &self,
        s: [Complex64; K],
        r: [&[Complex64]; K],
        re: &mut [[f64; K]],
        im: &mut [[f64; K]],
    ) {
        let n = self.n;
        let (re, im) = (&mut re[..n], &mut im[..n]);
        for i in (0..n).rev() {
            let row = &self.upper[self.start[i]..self.start[i + 1]];
            let mut ar: [f64; K] = std::array::from_fn(|k| r[k][i].re);
            let mut ai: [f64; K] = std::array::from_fn(|k| r[k][i].im);
            let (re_head, re_tail) = re.split_at_mut(i + 1);
            let (im_head, im_tail) = im.split_at_mut(i + 1);
            for ((t, xr), xi) in row.iter().zip(re_tail.iter()).zip(im_tail.iter()) {
                // acc += t * x, as Complex64's `*` and `+=` compute it.
                for k in 0..K {
                    ar[k] += t.re * xr[k] - t.im * xi[k];
                    ai[k] += t.re * xi[k] + t.im * xr[k];
                }
            }
            let d = self.diagonal[i];
            for k in 0..K {
                let z = Complex64::new(ar[k], ai[k]) / (s[k] - d);
                re_head[i][k] = z.re;
                im_head[i][k] = z.im;
            }
        }
    }

    /// $c'\cdot(sI - T)^{-1}r$ for the projected output `c_proj` and input `r`, using `work`.
    pub fn transfer(
        &self,
        s: Complex64,
        c_proj: &[Complex64],
        r: &[Complex64],
        work: &mut [Complex64],
    ) -> Complex64 {
        self.solve(s, r, work);
        c_proj.iter().zip(work.iter()).map(|(a, b)| *a * *b).sum()
    }
}
