//! Sparse storage: compressed rows assembled from triplets, and the reverse Cuthill-McKee
//! ordering of the assembled coordinates (neighbours numbered near each other, which keeps
//! the matrix products local). The factors are [`crate::SparseLdlt`] and, for `simulate`,
//! a sparse LU, each in its own minimum-degree order.

/// A square sparse matrix in compressed-row form (both triangles stored).
#[derive(Debug, Clone, PartialEq)]
pub struct CsrMatrix {
    n: usize,
    row_ptr: Vec<usize>,
    col: Vec<usize>,
    val: Vec<f64>,
}

impl CsrMatrix {
    /// Builds an `n` x `n` matrix from `(row, col, value)` triplets, summing duplicates.
    pub fn from_triplets(n: usize, mut t: Vec<(usize, usize, f64)>) -> Self {
        t.sort_unstable_by_key(|&(r, c, _)| (r, c));
        let mut row_ptr = vec![0usize; n + 1];
        let mut col = Vec::with_capacity(t.len());
        let mut val: Vec<f64> = Vec::with_capacity(t.len());
        let mut last: Option<(usize, usize)> = None;
        for (r, c, v) in t {
            if last == Some((r, c)) {
                *val.last_mut().expect("a previous entry") += v;
            } else {
                col.push(c);
                val.push(v);
                row_ptr[r + 1] += 1;
                last = Some((r, c));
            }
        }
        for i in 0..n {
            row_ptr[i + 1] += row_ptr[i];
        }
        CsrMatrix {
            n,
            row_ptr,
            col,
            val,
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.val.len()
    }

    /// The stored entries of row `r` as `(col, value)`.
    pub fn row(&self, r: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let s = self.row_ptr[r]..self.row_ptr[r + 1];
        self.col[s.clone()]
            .iter()
            .copied()
            .zip(self.val[s].iter().copied())
    }

    /// All stored entries `(row, col, value)`.
    pub fn triplets(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        (0..self.n).flat_map(move |r| self.row(r).map(move |(c, v)| (r, c, v)))
    }

    /// $y = A x$.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        for (r, yr) in y.iter_mut().enumerate().take(self.n) {
            *yr = self.row(r).map(|(c, v)| v * x[c]).sum();
        }
    }

    /// Entry $(r, c)$ (zero if not stored).
    pub fn get(&self, r: usize, c: usize) -> f64 {
        self.row(r).filter(|&(j, _)| j == c).map(|(_, v)| v).sum()
    }

    /// Largest $|i - j|$ over the stored entries.
    pub fn half_bandwidth(&self) -> usize {
        self.triplets()
            .map(|(r, c, _)| r.abs_diff(c))
            .max()
            .unwrap_or(0)
    }

    /// $a A + b B$ (same dimension).
    pub fn combine(&self, a: f64, other: &CsrMatrix, b: f64) -> CsrMatrix {
        let t = self
            .triplets()
            .map(|(r, c, v)| (r, c, a * v))
            .chain(other.triplets().map(|(r, c, v)| (r, c, b * v)))
            .collect();
        CsrMatrix::from_triplets(self.n, t)
    }
}

impl CsrMatrix {
    /// Adds $s A x$ to the unevaluated sums `hi + lo`, row by row, with the products and
    /// sums carried to about twice the working precision (the compensated dot product of
    /// Ogita, Rump & Oishi 2005): a residual $b - Ax$ that is a small difference of large
    /// terms keeps its digits.
    pub(crate) fn accumulate_compensated(&self, s: f64, x: &[f64], hi: &mut [f64], lo: &mut [f64]) {
        for r in 0..self.n {
            let (mut sum, mut err) = (hi[r], lo[r]);
            for (c, v) in self.row(r) {
                let (p, pe) = gyrobeam_numerics::eft::two_prod(s * v, x[c]);
                let (t, te) = gyrobeam_numerics::eft::two_sum(sum, p);
                sum = t;
                err += pe + te;
            }
            let (h, l) = gyrobeam_numerics::eft::two_sum(sum, err);
            hi[r] = h;
            lo[r] = l;
        }
    }
}

/// Reverse Cuthill-McKee ordering of a graph given as adjacency lists: `order[k]` is the
/// vertex placed k-th. Every connected component is ordered from a low-degree vertex.
pub fn reverse_cuthill_mckee(adjacency: &[Vec<usize>]) -> Vec<usize> {
    let n = adjacency.len();
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut by_degree: Vec<usize> = (0..n).collect();
    by_degree.sort_by_key(|&v| adjacency[v].len());
    for &start in &by_degree {
        if seen[start] {
            continue;
        }
        // A pseudo-peripheral start: the last vertex of a breadth-first sweep.
        let mut s = start;
        for _ in 0..2 {
            let mut level = vec![usize::MAX; n];
            let mut queue = std::collections::VecDeque::from([s]);
            level[s] = 0;
            let mut last = s;
            while let Some(v) = queue.pop_front() {
                last = v;
                for &u in &adjacency[v] {
                    if level[u] == usize::MAX && !seen[u] {
                        level[u] = level[v] + 1;
                        queue.push_back(u);
                    }
                }
            }
            s = last;
        }
        let first = order.len();
        seen[s] = true;
        order.push(s);
        let mut head = first;
        while head < order.len() {
            let v = order[head];
            head += 1;
            let mut next: Vec<usize> = adjacency[v].iter().copied().filter(|&u| !seen[u]).collect();
            next.sort_by_key(|&u| adjacency[u].len());
            next.dedup();
            for u in next {
                if !seen[u] {
                    seen[u] = true;
                    order.push(u);
                }
            }
        }
    }
    order.reverse();
    order
}
