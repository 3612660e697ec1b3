//! Sparse LU without pivoting of a structurally symmetric matrix whose symmetric part is
//! positive definite: the step matrix of `simulate` (a positive definite
//! $2M/h + hK/2 + D$ plus the skew gyroscopic part), so that no pivot vanishes
//! ($x^TAx = x^TA_{sym}x > 0$ on every leading block).
//!
//! $PAP^T = LDU$ with $L$ and $U^T$ unit lower triangular of the pattern of the symmetric
//! factor ([`crate::SparseLdlt`]'s symbolic phase on the pattern of $A + A^T$), row $k$ of
//! $L$ and column $k$ of $U$ each from a sparse triangular solve over the same subtree of
//! the elimination tree (the up-looking algorithm of Davis' LDL, carried to the
//! unsymmetric values). It replaced a band LU that asked a 5,000-spoke star for 14 GB.

use crate::ldlt::{push_path, solve_ldu, Factors, Symbolic};
use crate::sparse::CsrMatrix;

/// $PAP^T = LDU$ of a structurally symmetric sparse matrix ([module docs](self)).
pub(crate) struct SparseLu {
    perm: Vec<usize>,
    lp: Vec<usize>,
    li: Vec<usize>,
    /// $L_{ji}$ for the entries `li` of column $i$.
    lx: Vec<f64>,
    /// $U_{ij}$ for the same entries (row $i$ of $U$).
    ux: Vec<f64>,
    d: Vec<f64>,
}

impl SparseLu {
    /// The factor of `a`; `None` at a pivot that is not a normal number.
    pub(crate) fn factor(a: &CsrMatrix) -> Option<Self> {
        let n = a.dim();
        let at = CsrMatrix::from_triplets(n, a.triplets().map(|(r, c, v)| (c, r, v)).collect());
        let pattern = a.combine(1.0, &at, 0.0);
        let Symbolic {
            perm,
            pinv,
            parent,
            lp,
        } = Symbolic::of(&pattern);
        const NONE: usize = usize::MAX;
        let nnz = lp[n];
        let mut li = vec![0usize; nnz];
        let mut lx = vec![0.0f64; nnz];
        let mut ux = vec![0.0f64; nnz];
        let mut d = vec![0.0f64; n];
        // x: column k of A above the diagonal (becoming (DU)_{ik}); y: row k of A left of
        // it (becoming (LD)_{ki}).
        let mut x = vec![0.0f64; n];
        let mut y = vec![0.0f64; n];
        let mut stack = vec![0usize; n];
        let mut lnz = vec![0usize; n];
        let mut flag = vec![NONE; n];
        for k in 0..n {
            let mut top = n;
            flag[k] = k;
            let mut diag = 0.0;
            for (c, _) in pattern.row(perm[k]) {
                let i = pinv[c];
                if i < k {
                    top = push_path(i, k, &parent, &mut flag, &mut stack, top);
                }
            }
            for (c, v) in a.row(perm[k]) {
                let i = pinv[c];
                if i < k {
                    y[i] += v;
                } else if i == k {
                    diag += v;
                }
            }
            for (c, v) in at.row(perm[k]) {
                let i = pinv[c];
                if i < k {
                    x[i] += v;
                }
            }
            let mut dk = diag;
            for &i in &stack[top..n] {
                let (xi, yi) = (x[i], y[i]);
                x[i] = 0.0;
                y[i] = 0.0;
                let (p0, p2) = (lp[i], lp[i] + lnz[i]);
                for p in p0..p2 {
                    x[li[p]] -= lx[p] * xi;
                    y[li[p]] -= ux[p] * yi;
                }
                let l_ki = yi / d[i];
                let u_ik = xi / d[i];
                dk -= l_ki * xi;
                li[p2] = k;
                lx[p2] = l_ki;
                ux[p2] = u_ik;
                lnz[i] += 1;
            }
            if !dk.is_normal() {
                return None;
            }
            d[k] = dk;
        }
        Some(SparseLu {
            perm,
            lp,
            li,
            lx,
            ux,
            d,
        })
    }

    /// Solves $Ax = b$ in place.
    pub(crate) fn solve(&self, b: &mut [f64]) {
        solve_ldu(
            Factors {
                perm: &self.perm,
                lp: &self.lp,
                li: &self.li,
                lx: &self.lx,
                ux: &self.ux,
                d: &self.d,
            },
            b,
        );
    }
}
