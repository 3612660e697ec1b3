//! Banded Hermitian $LDL^H$ factorisation with inertia.
//!
//! $H = LDL^H$ with $L$ unit lower triangular of the same half-bandwidth $b$ as $H$ and $D$
//! real diagonal, computed without pivoting (row by row,
//! $L_{ij} = (H_{ij} - \sum_{k<j} L_{ik}\bar L_{jk}d_k)/d_j$,
//! $d_i = H_{ii} - \sum_{k<i}|L_{ik}|^2d_k$), in $O(nb^2)$ operations. By Sylvester's law
//! of inertia the number of negative pivots is the number of negative eigenvalues of $H$,
//! the Sturm count that certifies eigenvalue and natural-frequency counts
//! (Wittrick-Williams). Without pivoting the factorisation exists whenever every leading
//! minor is nonzero; an exactly zero pivot is replaced by the smallest positive normal
//! number (a perturbation of one rounding, counted as positive), so the count is that of
//! the eigenvalues below zero. Accuracy of the count needs no more than the backward
//! stability of the pivots away from zero eigenvalues, which the count's callers
//! guarantee by deflating exact null spaces beforehand.

use num_complex::Complex64;

/// A Hermitian matrix stored by its lower band: entry `(i, d)` is $H_{i,i-d}$,
/// $0 \le d \le b$ (the imaginary part of a diagonal entry is ignored).
#[derive(Debug, Clone, PartialEq)]
pub struct BandedHermitian {
    bandwidth: usize,
    lower: Vec<Complex64>,
}

impl BandedHermitian {
    /// The zero matrix of dimension `n` and half-bandwidth `bandwidth`.
    pub fn zeros(n: usize, bandwidth: usize) -> Self {
        BandedHermitian {
            bandwidth,
            lower: vec![Complex64::new(0.0, 0.0); n * (bandwidth + 1)],
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.lower.len() / (self.bandwidth + 1)
    }

    /// Half-bandwidth $b$.
    pub fn bandwidth(&self) -> usize {
        self.bandwidth
    }

    /// $H_{i,i-d}$ for `d <= bandwidth`.
    pub fn lower(&self, i: usize, d: usize) -> Complex64 {
        self.lower[i * (self.bandwidth + 1) + d]
    }

    /// Mutable $H_{i,i-d}$ for `d <= bandwidth`.
    pub fn lower_mut(&mut self, i: usize, d: usize) -> &mut Complex64 {
        &mut self.lower[i * (self.bandwidth + 1) + d]
    }

    /// $H_{ij}$ (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> Complex64 {
        let (hi, lo) = if i >= j { (i, j) } else { (j, i) };
        if hi - lo > self.bandwidth {
            return Complex64::new(0.0, 0.0);
        }
        let v = self.lower(hi, hi - lo);
        if hi == lo {
            Complex64::new(v.re, 0.0)
        } else if i >= j {
            v
        } else {
            v.conj()
        }
    }

    /// Factors $H = LDL^H$ (module docs).
    pub fn factor(self) -> BandedLdlh {
        let bw = self.bandwidth;
        let w = bw + 1;
        let ne = self.dim();
        let mut l = self.lower;
        let mut negative = 0;
        let mut dvec = vec![0.0; ne];
        for i in 0..ne {
            let j0 = i.saturating_sub(bw);
            for j in j0..i {
                let mut s = l[i * w + i - j];
                let k0 = j0.max(j.saturating_sub(bw));
                for kk in k0..j {
                    s -= l[i * w + i - kk] * l[j * w + j - kk].conj() * dvec[kk];
                }
                l[i * w + i - j] = s / dvec[j];
            }
            let mut d = l[i * w].re;
            for kk in j0..i {
                d -= l[i * w + i - kk].norm_sqr() * dvec[kk];
            }
            if d == 0.0 {
                d = f64::MIN_POSITIVE;
            }
            dvec[i] = d;
            if d < 0.0 {
                negative += 1;
            }
        }
        BandedLdlh {
            bandwidth: bw,
            l,
            d: dvec,
            negative,
        }
    }
}

/// The factors of [`BandedHermitian::factor`].
#[derive(Debug, Clone, PartialEq)]
pub struct BandedLdlh {
    bandwidth: usize,
    /// Unit lower band of $L$ in the layout of [`BandedHermitian`] (the diagonal slots hold
    /// the original diagonal and are not used).
    l: Vec<Complex64>,
    d: Vec<f64>,
    negative: usize,
}

impl BandedLdlh {
    /// The pivots $D$.
    pub fn pivots(&self) -> &[f64] {
        &self.d
    }

    /// Number of negative pivots = number of negative eigenvalues of $H$.
    pub fn negative_pivots(&self) -> usize {
        self.negative
    }

    /// $L_{i,i-d}$ for $1 \le d \le b$.
    pub fn l(&self, i: usize, d: usize) -> Complex64 {
        self.l[i * (self.bandwidth + 1) + d]
    }

    /// $x \leftarrow H^{-1}x$ for `C` right-hand sides at once: forward substitution with
    /// $L$, division by $D$, backward substitution with $L^H$.
    pub fn solve_in_place<const C: usize>(&self, x: &mut [[Complex64; C]]) {
        let ne = self.d.len();
        let bw = self.bandwidth;
        let w = bw + 1;
        let l = &self.l;
        for i in 0..ne {
            let j0 = i.saturating_sub(bw);
            for j in j0..i {
                let lij = l[i * w + i - j];
                for c in 0..C {
                    let v = x[j][c];
                    x[i][c] -= lij * v;
                }
            }
        }
        for i in 0..ne {
            for c in 0..C {
                x[i][c] /= self.d[i];
            }
        }
        for i in (0..ne).rev() {
            for j in i + 1..(i + bw + 1).min(ne) {
                let lji = l[j * w + j - i].conj();
                for c in 0..C {
                    let v = x[j][c];
                    x[i][c] -= lji * v;
                }
            }
        }
    }
}
