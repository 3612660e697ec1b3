//! The sparsity pattern of the joint matrices over the free freedoms: the static stiffness,
//! the joint mass, the gyroscopic matrix and each evaluation's member terms are stored as
//! values over one structural pattern (both triangles, compressed columns, rows ascending),
//! so a frame of thousands of joints needs memory in proportion to its members.

/// The structural pattern: every pair of freedoms of one member, of one node carrying a
/// part, of a CMG's gimbal with its node's rotations, and every diagonal.
#[derive(Debug, Clone)]
pub(crate) struct FreePattern {
    n: usize,
    col_ptr: Vec<usize>,
    rows: Vec<usize>,
}

impl FreePattern {
    /// The pattern of order `n` in which the freedoms of each clique are coupled.
    pub(crate) fn new(n: usize, cliques: &[Vec<usize>]) -> Self {
        let mut pairs: Vec<(usize, usize)> = (0..n).map(|i| (i, i)).collect();
        for c in cliques {
            for &j in c {
                for &i in c {
                    pairs.push((j, i));
                }
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        let mut col_ptr = vec![0; n + 1];
        let mut rows = Vec::with_capacity(pairs.len());
        for (j, i) in pairs {
            col_ptr[j + 1] += 1;
            rows.push(i);
        }
        for j in 0..n {
            col_ptr[j + 1] += col_ptr[j];
        }
        FreePattern { n, col_ptr, rows }
    }

    /// Number of stored entries.
    pub(crate) fn nnz(&self) -> usize {
        self.rows.len()
    }

    /// Rows of column `j` and the index of its first entry.
    pub(crate) fn column(&self, j: usize) -> (&[usize], usize) {
        let (a, b) = (self.col_ptr[j], self.col_ptr[j + 1]);
        (&self.rows[a..b], a)
    }

    /// Index of entry $(i, j)$, which must be in the pattern.
    pub(crate) fn index(&self, i: usize, j: usize) -> usize {
        let (rows, start) = self.column(j);
        start
            + rows
                .binary_search(&i)
                .expect("every assembled entry is in the structural pattern")
    }

    /// The entry index of each pair $(a, b)$ of a member's twelve end freedoms `dofs`
    /// (row-major; `usize::MAX` where either is supported).
    pub(crate) fn slots(&self, dofs: &[Option<usize>; 12]) -> Vec<usize> {
        let mut out = vec![usize::MAX; 144];
        for a in 0..12 {
            for b in 0..12 {
                if let (Some(i), Some(j)) = (dofs[a], dofs[b]) {
                    out[12 * a + b] = self.index(i, j);
                }
            }
        }
        out
    }

    /// $R^TA$ ($n_R\times n$, column-major) for $A$ given by `values` on this pattern and
    /// $R$ given by the nonzeros $(c, R_{ic})$ of each of its rows $i$ (`rows_nz`): each entry
    /// the sum over the nonzeros of its column of $R$ of $A_{ij}R_{ic}$, in ascending $i$.
    pub(crate) fn project(
        &self,
        rows_nz: &[Vec<(usize, f64)>],
        nr: usize,
        values: &[f64],
    ) -> Vec<f64> {
        let n = self.n;
        let mut out = vec![0.0; nr * n];
        for j in 0..n {
            let (rows, start) = self.column(j);
            let acc = &mut out[j * nr..(j + 1) * nr];
            for (&i, &v) in rows.iter().zip(&values[start..start + rows.len()]) {
                for &(c, rv) in &rows_nz[i] {
                    acc[c] += v * rv;
                }
            }
        }
        out
    }
}
