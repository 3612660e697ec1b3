//! Dense Hermitian $PAP^T = LDL^H$ with Bunch-Kaufman diagonal pivoting, and its inertia.
//!
//! $D$ is block diagonal with $1\times1$ and $2\times2$ Hermitian blocks; by Sylvester's law
//! the numbers of negative, zero and positive eigenvalues of $A$ are those of $D$, read off
//! block by block. The factorisation is backward stable (Bunch & Kaufman 1977, growth
//! bounded with $\alpha = (1 + \sqrt{17})/8$; the pivot search measures entries by
//! $|\mathrm{Re}| + |\mathrm{Im}|$ as LAPACK's `zhetrf` does), so the inertia is exact for a matrix within
//! a few ulps of $A$. The type stands alone so that a banded factorisation with the same
//! interface can replace it for large frames.

use num_complex::Complex64 as C64;

/// Numbers of negative, zero and positive eigenvalues.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Inertia {
    /// Negative eigenvalues.
    pub negative: usize,
    /// Zero eigenvalues (exactly zero pivots).
    pub zero: usize,
    /// Positive eigenvalues.
    pub positive: usize,
}

/// A dense Hermitian matrix in full column-major storage.
#[derive(Debug, Clone, PartialEq)]
pub struct HermitianMatrix {
    n: usize,
    a: Vec<C64>,
}

impl HermitianMatrix {
    /// The $n\times n$ zero matrix.
    pub fn zeros(n: usize) -> Self {
        HermitianMatrix {
            n,
            a: vec![C64::new(0.0, 0.0); n * n],
        }
    }

    /// Order $n$.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Entry $(i, j)$.
    pub fn get(&self, i: usize, j: usize) -> C64 {
        self.a[i + j * self.n]
    }

    /// Sets entry $(i, j)$ and its mirror $(j, i)$ to the conjugate (the diagonal to its
    /// real part).
    pub fn set(&mut self, i: usize, j: usize, v: C64) {
        let n = self.n;
        if i == j {
            self.a[i + i * n] = C64::new(v.re, 0.0);
        } else {
            self.a[i + j * n] = v;
            self.a[j + i * n] = v.conj();
        }
    }

    /// $y = Ax$.
    pub fn mul_vec(&self, x: &[C64]) -> Vec<C64> {
        let n = self.n;
        let mut y = vec![C64::new(0.0, 0.0); n];
        for j in 0..n {
            let xj = x[j];
            for i in 0..n {
                y[i] += self.a[i + j * n] * xj;
            }
        }
        y
    }
}

#[derive(Debug, Clone, Copy)]
struct Pivot {
    k: usize,
    size: usize,
    /// Row interchanged with `k + size - 1` before elimination.
    swap: usize,
}

/// The factorisation $PAP^T = LDL^H$.
#[derive(Debug, Clone)]
pub struct HermitianLdl {
    n: usize,
    /// L below the block diagonal, D on it (lower triangle used).
    a: Vec<C64>,
    pivots: Vec<Pivot>,
    inertia: Inertia,
    ln_abs_det: f64,
}

const ALPHA: f64 = 0.640_388_203_202_208; // (1 + sqrt 17)/8

/// $|\mathrm{Re}\,z| + |\mathrm{Im}\,z|$, the pivot-search size of LAPACK's `zhetrf`: within
/// $\sqrt2$ of $|z|$ (the growth bound changes by that constant) and free of the `hypot`
/// call that took a tenth of a Campbell sweep's time.
#[inline]
fn cabs1(z: C64) -> f64 {
    z.re.abs() + z.im.abs()
}

impl HermitianLdl {
    /// Factorises `m` (consumed). Never fails: exactly singular pivots are recorded as zero
    /// eigenvalues.
    pub fn factor(m: HermitianMatrix) -> Self {
        let n = m.n;
        let mut a = m.a;
        let idx = |i: usize, j: usize| i + j * n;
        let mut pivots = Vec::with_capacity(n);
        let mut inertia = Inertia::default();
        let mut ln_abs_det = 0.0;
        let mut k = 0;
        while k < n {
            let absakk = a[idx(k, k)].re.abs();
            let (mut imax, mut colmax) = (k, 0.0);
            for i in k + 1..n {
                let v = cabs1(a[idx(i, k)]);
                if v > colmax {
                    colmax = v;
                    imax = i;
                }
            }
            let (size, kp);
            if absakk.max(colmax) == 0.0 || absakk >= ALPHA * colmax {
                size = 1;
                kp = k;
            } else {
                let mut rowmax: f64 = 0.0;
                for j in k..imax {
                    rowmax = rowmax.max(cabs1(a[idx(imax, j)]));
                }
                for j in imax + 1..n {
                    rowmax = rowmax.max(cabs1(a[idx(j, imax)]));
                }
                if absakk >= ALPHA * colmax * (colmax / rowmax) {
                    size = 1;
                    kp = k;
                } else if a[idx(imax, imax)].re.abs() >= ALPHA * rowmax {
                    size = 1;
                    kp = imax;
                } else {
                    size = 2;
                    kp = imax;
                }
            }
            let kk = k + size - 1;
            if kp != kk {
                // Rows kk <-> kp of the columns already passed (and of column k for a 2x2).
                for j in 0..kk {
                    a.swap(idx(kk, j), idx(kp, j));
                }
                a.swap(idx(kk, kk), idx(kp, kp));
                for i in kk + 1..kp {
                    let t = a[idx(i, kk)];
                    a[idx(i, kk)] = a[idx(kp, i)].conj();
                    a[idx(kp, i)] = t.conj();
                }
                a[idx(kp, kk)] = a[idx(kp, kk)].conj();
                for i in kp + 1..n {
                    a.swap(idx(i, kk), idx(i, kp));
                }
            }
            if size == 1 {
                let d = a[idx(k, k)].re;
                a[idx(k, k)] = C64::new(d, 0.0);
                if d == 0.0 {
                    inertia.zero += 1;
                    ln_abs_det = f64::NEG_INFINITY;
                } else {
                    if d < 0.0 {
                        inertia.negative += 1;
                    } else {
                        inertia.positive += 1;
                    }
                    ln_abs_det += d.abs().ln();
                    let dinv = 1.0 / d;
                    for j in k + 1..n {
                        let ajk = a[idx(j, k)];
                        if ajk == C64::new(0.0, 0.0) {
                            continue;
                        }
                        let c = ajk.conj() * dinv;
                        // Column k (left of j) updates column j below the diagonal.
                        let (left, right) = a.split_at_mut(j * n);
                        let src = &left[k * n + j..k * n + n];
                        for (t, &aik) in right[j..n].iter_mut().zip(src) {
                            *t -= aik * c;
                        }
                    }
                    for i in k + 1..n {
                        a[idx(i, k)] *= dinv;
                    }
                }
            } else {
                let d11 = a[idx(k, k)].re;
                let d22 = a[idx(k + 1, k + 1)].re;
                let d21 = a[idx(k + 1, k)];
                let det = d11 * d22 - d21.norm_sqr();
                match det.partial_cmp(&0.0) {
                    Some(std::cmp::Ordering::Less) => {
                        inertia.negative += 1;
                        inertia.positive += 1;
                    }
                    Some(std::cmp::Ordering::Greater) => {
                        if d11 + d22 < 0.0 {
                            inertia.negative += 2;
                        } else {
                            inertia.positive += 2;
                        }
                    }
                    _ => {
                        inertia.zero += 1;
                        if d11 + d22 < 0.0 {
                            inertia.negative += 1;
                        } else {
                            inertia.positive += 1;
                        }
                    }
                }
                ln_abs_det += det.abs().ln();
                // L = W D^{-1} for the rows below, then the update column by column (the
                // same terms per entry as row by row).
                let m = n - (k + 2);
                let mut l0 = Vec::with_capacity(m);
                let mut l1 = Vec::with_capacity(m);
                for i in k + 2..n {
                    let w0 = a[idx(i, k)];
                    let w1 = a[idx(i, k + 1)];
                    l0.push((w0 * d22 - w1 * d21) / det);
                    l1.push((w1 * d11 - w0 * d21.conj()) / det);
                }
                for j in k + 2..n {
                    let v0 = a[idx(j, k)].conj();
                    let v1 = a[idx(j, k + 1)].conj();
                    let col = &mut a[j * n + j..j * n + n];
                    let r = j - (k + 2);
                    for ((t, &x0), &x1) in col.iter_mut().zip(&l0[r..]).zip(&l1[r..]) {
                        *t -= x0 * v0 + x1 * v1;
                    }
                }
                // The updates read W = (A_ik, A_i,k+1); only now replace it by L = W D^{-1}.
                for (r, i) in (k + 2..n).enumerate() {
                    a[idx(i, k)] = l0[r];
                    a[idx(i, k + 1)] = l1[r];
                }
            }
            pivots.push(Pivot { k, size, swap: kp });
            k += size;
        }
        HermitianLdl {
            n,
            a,
            pivots,
            inertia,
            ln_abs_det,
        }
    }

    /// Order of the factorised matrix.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The inertia of the factorised matrix.
    pub fn inertia(&self) -> Inertia {
        self.inertia
    }

    /// $\ln|\det A|$ ($-\infty$ if a pivot is exactly zero).
    pub fn ln_abs_det(&self) -> f64 {
        self.ln_abs_det
    }

    /// Solves $Ax = b$ in place. A zero pivot is replaced by the smallest normal number
    /// times the matrix scale (the solution then points along the null vector, which is
    /// what inverse iteration wants).
    pub fn solve(&self, b: &mut [C64]) {
        let n = self.n;
        let a = &self.a;
        let idx = |i: usize, j: usize| i + j * n;
        for p in &self.pivots {
            b.swap(p.k + p.size - 1, p.swap);
        }
        for p in &self.pivots {
            for c in p.k..p.k + p.size {
                let bc = b[c];
                for i in p.k + p.size..n {
                    b[i] -= a[idx(i, c)] * bc;
                }
            }
        }
        let tiny = f64::MIN_POSITIVE.sqrt();
        for p in &self.pivots {
            let k = p.k;
            if p.size == 1 {
                let d = a[idx(k, k)].re;
                b[k] /= if d == 0.0 { tiny } else { d };
            } else {
                let d11 = a[idx(k, k)].re;
                let d22 = a[idx(k + 1, k + 1)].re;
                let d21 = a[idx(k + 1, k)];
                let mut det = d11 * d22 - d21.norm_sqr();
                if det == 0.0 {
                    det = tiny;
                }
                let (b0, b1) = (b[k], b[k + 1]);
                b[k] = (b0 * d22 - b1 * d21.conj()) / det;
                b[k + 1] = (b1 * d11 - b0 * d21) / det;
            }
        }
        for p in self.pivots.iter().rev() {
            for c in p.k..p.k + p.size {
                let mut acc = b[c];
                for i in p.k + p.size..n {
                    acc -= a[idx(i, c)].conj() * b[i];
                }
                b[c] = acc;
            }
        }
        for p in self.pivots.iter().rev() {
            b.swap(p.k + p.size - 1, p.swap);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
    }

    fn random(n: usize, seed: &mut u64) -> HermitianMatrix {
        let mut m = HermitianMatrix::zeros(n);
        for j in 0..n {
            for i in j..n {
                let v = if i == j {
                    C64::new(lcg(seed) * 0.1, 0.0)
                } else {
                    C64::new(lcg(seed), lcg(seed))
                };
                m.set(i, j, v);
            }
        }
        m
    }

    #[test]
    fn solve_inverts_indefinite_matrices_with_two_by_two_pivots() {
        let mut seed = 7;
        for n in [1usize, 2, 3, 7, 20] {
            let m = random(n, &mut seed);
            let x: Vec<C64> = (0..n)
                .map(|_| C64::new(lcg(&mut seed), lcg(&mut seed)))
                .collect();
            let b = m.mul_vec(&x);
            let f = HermitianLdl::factor(m.clone());
            let mut y = b.clone();
            f.solve(&mut y);
            let err: f64 = x
                .iter()
                .zip(&y)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max);
            assert!(err < 1e-10, "n = {n}: {err}");
        }
    }

    #[test]
    fn inertia_matches_a_known_spectrum() {
        // Q diag(lambda) Q^H with Q a product of complex Givens rotations.
        let lambda = [-3.0, -1e-3, 2.0, 5.0, -7.0, 1e-2];
        let n = lambda.len();
        let mut m = vec![vec![C64::new(0.0, 0.0); n]; n];
        for i in 0..n {
            m[i][i] = C64::new(lambda[i], 0.0);
        }
        let mut seed = 3;
        for _ in 0..30 {
            let p = ((lcg(&mut seed) + 0.5) * n as f64) as usize % n;
            let q = (p + 1 + ((lcg(&mut seed) + 0.5) * (n - 1) as f64) as usize % (n - 1)) % n;
            let th = lcg(&mut seed) * 3.0;
            let ph = lcg(&mut seed) * 3.0;
            let (c, s) = (th.cos(), C64::from_polar(th.sin(), ph));
            // M <- G M G^H on rows/cols p, q.
            for j in 0..n {
                let (a, b) = (m[p][j], m[q][j]);
                m[p][j] = a * c + b * s;
                m[q][j] = -a * s.conj() + b * c;
            }
            for i in 0..n {
                let (a, b) = (m[i][p], m[i][q]);
                m[i][p] = a * c + b * s.conj();
                m[i][q] = -a * s + b * c;
            }
        }
        let mut h = HermitianMatrix::zeros(n);
        for i in 0..n {
            for j in 0..=i {
                h.set(i, j, m[i][j]);
            }
        }
        let f = HermitianLdl::factor(h);
        assert_eq!(
            f.inertia(),
            Inertia {
                negative: 3,
                zero: 0,
                positive: 3
            }
        );
        let det: f64 = lambda.iter().product::<f64>().abs();
        assert!((f.ln_abs_det() - det.ln()).abs() < 1e-10);
    }
}
