//! The sparse $LDL^T$ factor ([`SparseLdlt`]).

use crate::ordering::minimum_degree;
use crate::sparse::CsrMatrix;

/// The sparse $LDL^T$ factor of a symmetric matrix, $PAP^T = LDL^T$ with $L$ unit lower
/// triangular, $D$ diagonal and $P$ a minimum-degree ordering on the graph of the matrix
/// (coordinates with equal neighbourhoods, such as the six freedoms of a node, merged into
/// one supervariable; ties broken by the lowest index, so the ordering is deterministic).
///
/// One factor serves two purposes:
///
/// * solves with a positive definite $K + \sigma M$ (every pivot $d_k > 0$, so the factor
///   is the Cholesky factor $LD^{1/2}$ in another form, and as stable);
/// * the inertia count of an indefinite $K - \lambda M$: by Sylvester's law of inertia the
///   number of negative pivots is the number of eigenvalues of $K\phi = \mu M\phi$ below
///   $\lambda$ (for $M$ positive semidefinite and $K - \lambda M$ nonsingular), the Sturm
///   sequence check of finite-element eigen-solvers. No pivoting is done: a pivot that is
///   tiny against its row's diagonal entry signals a $\lambda$ close to an eigenvalue of a
///   leading block, and [`SparseLdlt::factor_indefinite`] reports it for the caller to move
///   $\lambda$.
///
/// The algorithm is the up-looking (row by row) factorisation of Davis' LDL package
/// (T. A. Davis, "Algorithm 849: A concise sparse Cholesky factorization package", ACM
/// TOMS 31, 2005): the elimination tree and the column counts of $L$ first, then each row
/// of $L$ from a sparse triangular solve whose pattern is the row's subtree of the
/// elimination tree. Work and storage are those of the factor's nonzeros, which the
/// ordering keeps small for frames (a star of spokes: no fill at all).
#[derive(Debug, Clone)]
pub struct SparseLdlt {
    n: usize,
    /// `perm[k]`: the coordinate eliminated k-th.
    perm: Vec<usize>,
    /// Column pointers of the strictly lower part of $L$ (by columns).
    lp: Vec<usize>,
    /// Row indices (in the permuted order) and values of $L$.
    li: Vec<usize>,
    lx: Vec<f64>,
    /// The pivots $d_k$ (permuted order).
    d: Vec<f64>,
}

/// Why a factorisation stopped: the coordinate (in the matrix's own order) whose pivot was
/// not above the tolerance times its diagonal entry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PivotBreakdown {
    /// The coordinate, in the matrix's own order.
    pub coordinate: usize,
}

impl SparseLdlt {
    /// The factor of the positive definite `a` (symmetric, both triangles stored). `None`
    /// if a pivot is not positive.
    pub fn factor(a: &CsrMatrix) -> Option<Self> {
        Self::factor_checked(a, 0.0).ok()
    }

    /// The factor of the positive definite `a`, or the first coordinate (in `a`'s order)
    /// whose pivot $d_k$ is not above `relative` times its diagonal entry $|A_{kk}|$: a
    /// matrix that is not positive definite, or numerically singular there.
    pub fn factor_checked(a: &CsrMatrix, relative: f64) -> Result<Self, usize> {
        Self::build(a, Some(relative)).map_err(|b| b.coordinate)
    }

    /// The factor of the symmetric, possibly indefinite `a`, stopping only at a pivot whose
    /// magnitude is not above `relative` times its diagonal entry (or not finite): with a
    /// positive `relative`, a pivot that small makes its sign, and so the inertia, doubtful.
    pub fn factor_indefinite(a: &CsrMatrix, relative: f64) -> Result<Self, PivotBreakdown> {
        Self::build(a, None).and_then(|f| {
            let diag: Vec<f64> = (0..f.n)
                .map(|k| a.get(f.perm[k], f.perm[k]).abs())
                .collect();
            match (0..f.n).find(|&k| !f.d[k].is_finite() || f.d[k].abs() <= relative * diag[k]) {
                Some(k) => Err(PivotBreakdown {
                    coordinate: f.perm[k],
                }),
                None => Ok(f),
            }
        })
    }

    /// The numbers of negative and positive pivots: the inertia of $A$ (no zero pivot is
    /// left in a factor that was returned with a positive tolerance).
    pub fn inertia(&self) -> (usize, usize) {
        let neg = self.d.iter().filter(|&&x| x < 0.0).count();
        (neg, self.n - neg)
    }

    /// The number of off-diagonal entries $L$ would have for `a` and the multiply-adds of
    /// its numeric factorisation, $\sum_k c_k^2$ over the column counts $c_k$ (the ordering
    /// and symbolic phase only, time proportional to the entries): the size check before a
    /// factor.
    pub fn factor_size(a: &CsrMatrix) -> (usize, f64) {
        let s = Symbolic::of(a);
        let work =
            s.lp.windows(2)
                .map(|w| ((w[1] - w[0]) as f64).powi(2))
                .sum();
        (s.lp[a.dim()], work)
    }

    /// Number of stored off-diagonal entries of $L$.
    pub fn factor_nonzeros(&self) -> usize {
        self.lx.len()
    }

    /// `positive`: `Some(relative)` stops at the first pivot not above `relative` times its
    /// diagonal entry (the positive definite test); `None` never stops but on a zero or
    /// non-finite pivot.
    fn build(a: &CsrMatrix, positive: Option<f64>) -> Result<Self, PivotBreakdown> {
        let n = a.dim();
        let Symbolic {
            perm,
            pinv,
            parent,
            lp,
        } = Symbolic::of(a);
        let nnz = lp[n];
        let mut li = vec![0usize; nnz];
        let mut lx = vec![0.0f64; nnz];
        let mut d = vec![0.0f64; n];
        // Numeric: row k of L by a sparse triangular solve (Davis' ldl_numeric).
        const NONE: usize = usize::MAX;
        let mut y = vec![0.0f64; n];
        let mut pattern = vec![0usize; n];
        let mut lnz = vec![0usize; n];
        let mut flag = vec![NONE; n];
        for k in 0..n {
            y[k] = 0.0;
            let mut top = n;
            flag[k] = k;
            let mut diag = 0.0;
            for (c, v) in a.row(perm[k]) {
                let i = pinv[c];
                if i == k {
                    diag += v;
                }
                if i <= k {
                    y[i] += v;
                    top = push_path(i, k, &parent, &mut flag, &mut pattern, top);
                }
            }
            d[k] = y[k];
            y[k] = 0.0;
            for &i in &pattern[top..n] {
                let yi = y[i];
                y[i] = 0.0;
                let (p0, p2) = (lp[i], lp[i] + lnz[i]);
                for p in p0..p2 {
                    y[li[p]] -= lx[p] * yi;
                }
                let l_ki = yi / d[i];
                d[k] -= l_ki * yi;
                li[p2] = k;
                lx[p2] = l_ki;
                lnz[i] += 1;
            }
            let dk = d[k];
            let stop = match positive {
                Some(rel) => dk.is_nan() || dk <= 0.0 || !dk.is_finite() || dk <= rel * diag.abs(),
                None => dk == 0.0 || !dk.is_finite(),
            };
            if stop {
                return Err(PivotBreakdown {
                    coordinate: perm[k],
                });
            }
        }
        Ok(SparseLdlt {
            n,
            perm,
            lp,
            li,
            lx,
            d,
        })
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Solves $A x = b$ in place.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        solve_ldu(
            Factors {
                perm: &self.perm,
                lp: &self.lp,
                li: &self.li,
                lx: &self.lx,
                ux: &self.lx,
                d: &self.d,
            },
            b,
        );
    }
}

/// The symbolic factor shared by [`SparseLdlt`] and [`crate::lu::SparseLu`]: the
/// elimination order, its inverse, the elimination tree and the column pointers of $L$.
pub(crate) struct Symbolic {
    /// `perm[k]`: the coordinate eliminated k-th.
    pub(crate) perm: Vec<usize>,
    /// `pinv[perm[k]] = k`.
    pub(crate) pinv: Vec<usize>,
    /// The elimination tree (`usize::MAX` at a root).
    pub(crate) parent: Vec<usize>,
    /// Column pointers of the strictly lower part of $L$.
    pub(crate) lp: Vec<usize>,
}

impl Symbolic {
    /// The minimum-degree order and the elimination tree and column counts of `a`'s
    /// pattern (rows read as the pattern's rows; Davis' ldl_symbolic).
    pub(crate) fn of(a: &CsrMatrix) -> Self {
        let n = a.dim();
        let perm = minimum_degree(a);
        let mut pinv = vec![0usize; n];
        for (k, &i) in perm.iter().enumerate() {
            pinv[i] = k;
        }
        // Symbolic: the elimination tree and the column counts (Davis' ldl_symbolic).
        const NONE: usize = usize::MAX;
        let mut parent = vec![NONE; n];
        let mut flag = vec![NONE; n];
        let mut lnz = vec![0usize; n];
        for k in 0..n {
            flag[k] = k;
            for (c, _) in a.row(perm[k]) {
                let mut i = pinv[c];
                if i < k {
                    while flag[i] != k {
                        if parent[i] == NONE {
                            parent[i] = k;
                        }
                        lnz[i] += 1;
                        flag[i] = k;
                        i = parent[i];
                    }
                }
            }
        }
        let mut lp = vec![0usize; n + 1];
        for k in 0..n {
            lp[k + 1] = lp[k] + lnz[k];
        }
        Symbolic {
            perm,
            pinv,
            parent,
            lp,
        }
    }
}

/// The arrays of $PAP^T = LDU$ stored by columns of $L$ (rows of $U$ on the same pattern;
/// $U = L^T$ for the symmetric factor).
pub(crate) struct Factors<'a> {
    pub(crate) perm: &'a [usize],
    pub(crate) lp: &'a [usize],
    pub(crate) li: &'a [usize],
    pub(crate) lx: &'a [f64],
    pub(crate) ux: &'a [f64],
    pub(crate) d: &'a [f64],
}

/// Solves $Ax = b$ in place with the factors of $PAP^T = LDU$: $Lz = Pb$ by columns,
/// $D$, then $U$ by rows, and the permutation undone.
pub(crate) fn solve_ldu(f: Factors<'_>, b: &mut [f64]) {
    let n = f.d.len();
    let mut z: Vec<f64> = f.perm.iter().map(|&i| b[i]).collect();
    for j in 0..n {
        let zj = z[j];
        if zj != 0.0 {
            for p in f.lp[j]..f.lp[j + 1] {
                z[f.li[p]] -= f.lx[p] * zj;
            }
        }
    }
    for (zj, dj) in z.iter_mut().zip(f.d) {
        *zj /= dj;
    }
    for j in (0..n).rev() {
        let mut s = z[j];
        for p in f.lp[j]..f.lp[j + 1] {
            s -= f.ux[p] * z[f.li[p]];
        }
        z[j] = s;
    }
    for (k, &i) in f.perm.iter().enumerate() {
        b[i] = z[k];
    }
}

/// Puts the path from `i` up the elimination tree `parent` to the first node already
/// flagged for row `k` on the top of `stack` (below `top`, in topological order), flagging
/// it; returns the new top. Davis' reach of one entry of row $k$.
pub(crate) fn push_path(
    mut i: usize,
    k: usize,
    parent: &[usize],
    flag: &mut [usize],
    stack: &mut [usize],
    mut top: usize,
) -> usize {
    let mut len = 0;
    while flag[i] != k {
        stack[len] = i;
        len += 1;
        flag[i] = k;
        i = parent[i];
    }
    while len > 0 {
        top -= 1;
        len -= 1;
        stack[top] = stack[len];
    }
    top
}
