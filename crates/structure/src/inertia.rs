//! Inertia (number of negative eigenvalues) of a Hermitian matrix by the Bunch-Kaufman
//! factorisation $P^T W P = LDL^H$ with $1\times1$ and $2\times2$ pivots (Sylvester: $W$ and
//! $D$ have the same inertia). Backward stable: the count is exact for a matrix within a
//! small multiple of $\varepsilon\|W\|$ of $W$. Cost $n^3/3$ complex operations, a sixth of
//! a Hermitian tridiagonalisation and far less than an eigenvalue solve.
//!
//! The pivots may be confined to the leading `first` indices until those are eliminated
//! (the trailing block then holds the Schur complement onto the last indices), so that the
//! count splits as $\mathrm{neg}\,W_{11} + \mathrm{neg}(W/W_{11})$ exactly as Haynsworth's
//! formula does; a zero column in the leading block lifts the restriction for that step.

use num_complex::Complex64;

/// Growth bound of Bunch and Kaufman, $(1 + \sqrt{17})/8$.
const ALPHA: f64 = 0.640_388_203_202_208_4;

/// A dense Hermitian matrix stored column-major (only the lower triangle is read).
pub(crate) struct Hermitian {
    n: usize,
    a: Vec<Complex64>,
}

impl Hermitian {
    /// A zero `n` x `n` matrix.
    pub(crate) fn zeros(n: usize) -> Self {
        Hermitian {
            n,
            a: vec![Complex64::new(0.0, 0.0); n * n],
        }
    }

    /// Entry $(r, c)$ for $r \ge c$ (lower triangle).
    pub(crate) fn set(&mut self, r: usize, c: usize, v: Complex64) {
        debug_assert!(r >= c);
        self.a[c * self.n + r] = v;
    }

    fn at(&self, r: usize, c: usize) -> Complex64 {
        // Lower triangle; the upper is the conjugate.
        if r >= c {
            self.a[c * self.n + r]
        } else {
            self.a[r * self.n + c].conj()
        }
    }

    fn swap_sym(&mut self, i: usize, j: usize, from: usize) {
        // Symmetric interchange of indices i < j in the trailing block from `from` (lower
        // triangle kept consistent).
        if i == j {
            return;
        }
        let n = self.n;
        let (i, j) = (i.min(j), i.max(j));
        let mut col_i = Vec::with_capacity(n - from);
        let mut col_j = Vec::with_capacity(n - from);
        for r in from..n {
            col_i.push(self.at(r, i));
            col_j.push(self.at(r, j));
        }
        let (dii, djj) = (col_i[i - from], col_j[j - from]);
        for (t, r) in (from..n).enumerate() {
            if r == i || r == j {
                continue;
            }
            // Row r of column i becomes row r of column j and back.
            let (a, b) = (col_j[t], col_i[t]);
            if r >= i {
                self.a[i * n + r] = a;
            } else {
                self.a[r * n + i] = a.conj();
            }
            if r >= j {
                self.a[j * n + r] = b;
            } else {
                self.a[r * n + j] = b.conj();
            }
        }
        self.a[i * n + i] = djj;
        self.a[j * n + j] = dii;
        // The (j, i) entry maps to itself conjugated.
        self.a[i * n + j] = self.a[i * n + j].conj();
    }

    /// Number of negative eigenvalues, pivoting within the leading `first` indices until
    /// they are eliminated. Consumes the matrix.
    pub(crate) fn negative_count(mut self, first: usize) -> usize {
        let n = self.n;
        let mut neg = 0;
        let mut k = 0;
        while k < n {
            let mut lim = if k < first { first } else { n };
            let colmax = |s: &Self, lim: usize| -> (usize, f64) {
                let mut best = (k, 0.0);
                for i in k + 1..lim {
                    let v = s.a[k * n + i].norm();
                    if v > best.1 {
                        best = (i, v);
                    }
                }
                best
            };
            let absakk = self.a[k * n + k].re.abs();
            let (mut imax, mut cmax) = colmax(&self, lim);
            if absakk == 0.0 && cmax == 0.0 && lim < n {
                lim = n;
                (imax, cmax) = colmax(&self, lim);
            }
            if absakk == 0.0 && cmax == 0.0 {
                // A zero column: a zero eigenvalue, nothing to eliminate.
                k += 1;
                continue;
            }
            let two = if absakk >= ALPHA * cmax {
                false
            } else {
                // Largest off-diagonal of row/column imax within the candidates.
                let mut rowmax = 0.0f64;
                for j in k..lim {
                    if j != imax {
                        rowmax = rowmax.max(self.at(imax, j).norm());
                    }
                }
                if absakk >= ALPHA * cmax * (cmax / rowmax) {
                    false
                } else if self.a[imax * n + imax].re.abs() >= ALPHA * rowmax {
                    self.swap_sym(k, imax, k);
                    false
                } else {
                    self.swap_sym(k + 1, imax, k);
                    true
                }
            };
            if !two {
                let d = self.a[k * n + k].re;
                if d < 0.0 {
                    neg += 1;
                }
                // Trailing update A22 -= l d l^H with l = a21 / d.
                for c in k + 1..n {
                    let f = self.a[k * n + c].conj() / d;
                    if f == Complex64::new(0.0, 0.0) {
                        continue;
                    }
                    for r in c..n {
                        let x = self.a[k * n + r];
                        self.a[c * n + r] -= x * f;
                    }
                }
                k += 1;
            } else {
                let a = self.a[k * n + k].re;
                let b = self.a[k * n + k + 1];
                let c = self.a[(k + 1) * n + k + 1].re;
                let det = a * c - b.norm_sqr();
                // Eigenvalues of D: product det, sum a + c.
                neg += if det < 0.0 {
                    1
                } else if a + c >= 0.0 {
                    0
                } else if det > 0.0 {
                    2
                } else {
                    1
                };
                // D^{-1} = [[c, -conj(b)], [-b, a]] / det, D = [[a, conj(b)], [b, c]].
                let (i11, i21, i22) = (c / det, -b / det, a / det);
                let i12 = i21.conj();
                for cc in k + 2..n {
                    // Column cc of W21: (conj(w_cc,k), conj(w_cc,k+1)); row vector of
                    // the update: W21 D^{-1} W21^H restricted to rows r >= cc.
                    let (x0, x1) = (self.a[k * n + cc], self.a[(k + 1) * n + cc]);
                    // u = D^{-1} (conj(x0), conj(x1))^T
                    let u0 = i11 * x0.conj() + i12 * x1.conj();
                    let u1 = i21 * x0.conj() + i22 * x1.conj();
                    for r in cc..n {
                        let (y0, y1) = (self.a[k * n + r], self.a[(k + 1) * n + r]);
                        self.a[cc * n + r] -= y0 * u0 + y1 * u1;
                    }
                }
                k += 2;
            }
        }
        neg
    }
}

// The crate has no test harness of its own: the integration binary compiles this file as a
// module of its own (tests/unit/structure.rs), these tests included.
#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    }

    // Reference: the eigenvalues of the Hermitian matrix (nalgebra's solver, an
    // independent method).
    #[test]
    fn counts_match_eigenvalues() {
        let mut seed = 7u64;
        for n in [1usize, 2, 3, 5, 8, 17, 40] {
            for trial in 0..20 {
                let mut m = DMatrix::<Complex64>::zeros(n, n);
                for c in 0..n {
                    for r in c..n {
                        let re = lcg(&mut seed);
                        let im = if r == c { 0.0 } else { lcg(&mut seed) };
                        // Small diagonals force 2 x 2 pivots on some trials.
                        let scale = if r == c && trial % 2 == 0 { 1e-3 } else { 1.0 };
                        m[(r, c)] = Complex64::new(re * scale, im);
                        m[(c, r)] = m[(r, c)].conj();
                    }
                }
                let expected = m
                    .clone()
                    .symmetric_eigenvalues()
                    .iter()
                    .filter(|&&x| x < 0.0)
                    .count();
                for first in [0, n / 2, n] {
                    let mut h = Hermitian::zeros(n);
                    for c in 0..n {
                        for r in c..n {
                            h.set(r, c, m[(r, c)]);
                        }
                    }
                    assert_eq!(h.negative_count(first), expected, "n {n} trial {trial}");
                }
            }
        }
    }

    // Zero diagonal with a coupling: eigenvalues +-|b| (one negative); the zero matrix has
    // none.
    #[test]
    fn two_by_two_pivot_and_zero_columns() {
        let mut h = Hermitian::zeros(2);
        h.set(1, 0, Complex64::new(0.0, 3.0));
        assert_eq!(h.negative_count(2), 1);
        let h = Hermitian::zeros(3);
        assert_eq!(h.negative_count(1), 0);
    }
}
