//! Band LU factorisation without pivoting, for the step matrix of `simulate` (a symmetric
//! positive definite part plus a skew part, so no pivot vanishes).

use crate::sparse::CsrMatrix;

/// Band LU without pivoting of a matrix whose symmetric part is positive definite.
pub(crate) struct BandLu {
    n: usize,
    w: usize,
    a: Vec<f64>, // row i, column j at i * (2w+1) + (j + w - i)
}

impl BandLu {
    pub(crate) fn factor(m: &CsrMatrix) -> Option<Self> {
        let n = m.dim();
        let w = m.half_bandwidth();
        let s = 2 * w + 1;
        let mut a = vec![0.0; n * s];
        for (r, c, v) in m.triplets() {
            a[r * s + (c + w - r)] += v;
        }
        for k in 0..n {
            let p = a[k * s + w];
            if !p.is_normal() {
                return None;
            }
            for i in (k + 1)..n.min(k + w + 1) {
                let l = a[i * s + (k + w - i)] / p;
                a[i * s + (k + w - i)] = l;
                if l != 0.0 {
                    for j in (k + 1)..n.min(k + w + 1) {
                        a[i * s + (j + w - i)] -= l * a[k * s + (j + w - k)];
                    }
                }
            }
        }
        Some(BandLu { n, w, a })
    }
    pub(crate) fn solve(&self, b: &mut [f64]) {
        let (n, w, s) = (self.n, self.w, 2 * self.w + 1);
        for i in 0..n {
            let mut x = b[i];
            for k in i.saturating_sub(w)..i {
                x -= self.a[i * s + (k + w - i)] * b[k];
            }
            b[i] = x;
        }
        for i in (0..n).rev() {
            let mut x = b[i];
            for j in (i + 1)..n.min(i + w + 1) {
                x -= self.a[i * s + (j + w - i)] * b[j];
            }
            b[i] = x / self.a[i * s + w];
        }
    }
}
