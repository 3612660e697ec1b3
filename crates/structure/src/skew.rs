//! Eigenpairs of a real skew-symmetric matrix $A$ ($-iA$ Hermitian), lowest positive first.
//!
//! 1. Householder reduction $A = P T P^T$ to skew-tridiagonal $T$ ($T_{k+1,k} = e_k$) with
//!    rank-2 skew updates $B \leftarrow B + 2vp^T - 2pv^T$, $p = Bv$ (real arithmetic, on the
//!    strictly lower triangle only: $4m^2$ operations per step of an $m$-block).
//! 2. With $D = \mathrm{diag}(i^k)$, $D^H(-iT)D = S$ is real symmetric tridiagonal with zero
//!    diagonal and off-diagonal $-e_k$; its eigenvalues are those of $-iA$ and an
//!    eigenvector $z$ of $S$ gives $P D z$ for $-iA$.
//! 3. The wanted eigenvalues of $S$ by Sturm bisection (exact index: the $j$-th positive
//!    one is number $N/2 + j$ ascending, as the spectrum is symmetric and $A$ nonsingular
//!    after deflation), the vectors by inverse iteration with partial pivoting,
//!    reorthogonalised within clusters.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// Householder reflectors $I - 2vv^T$ acting on the trailing indices from `start`.
#[derive(Debug, Clone)]
pub(crate) struct Reflectors {
    list: Vec<(usize, DVector<f64>)>,
}

impl Reflectors {
    /// Applies $H_0 H_1 \cdots$ to each length-`n` column of the flat buffer `x`.
    fn apply_real(&self, x: &mut [f64], n: usize) {
        for (start, v) in self.list.iter().rev() {
            let v = v.as_slice();
            for col in x.chunks_exact_mut(n) {
                let seg = &mut col[*start..*start + v.len()];
                let d: f64 = seg.iter().zip(v).map(|(a, b)| a * b).sum();
                let f = 2.0 * d;
                for (a, b) in seg.iter_mut().zip(v) {
                    *a -= f * b;
                }
            }
        }
    }

    /// Applies $H_0 H_1 \cdots$ (the product in stored order) to a complex vector.
    pub(crate) fn apply(&self, x: &mut DVector<Complex64>) {
        for (start, v) in self.list.iter().rev() {
            let m = v.len();
            let mut d = Complex64::new(0.0, 0.0);
            for i in 0..m {
                d += x[start + i] * v[i];
            }
            for i in 0..m {
                x[start + i] -= d * (2.0 * v[i]);
            }
        }
    }
}

/// Reflector taking `x` to $\alpha e_1$: returns (v, alpha), v unit, or None if x is zero.
fn reflector(x: &[f64]) -> Option<(DVector<f64>, f64)> {
    let nrm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if nrm == 0.0 {
        return None;
    }
    let alpha = if x[0] >= 0.0 { -nrm } else { nrm };
    let mut v = DVector::from_column_slice(x);
    v[0] -= alpha;
    let vn = v.norm();
    if vn == 0.0 {
        return None;
    }
    Some((v / vn, alpha))
}

/// $A \leftarrow HAH$ for a skew $A$ and $H = I - 2vv^T$ on indices `start..`.
fn two_sided(a: &mut DMatrix<f64>, start: usize, v: &DVector<f64>) {
    let n = a.nrows();
    let m = v.len();
    // p = A v over the columns start.. (all rows), q = v^T A over the rows start.. .
    let mut p = DVector::<f64>::zeros(n);
    for c in 0..m {
        let vc = v[c];
        if vc != 0.0 {
            for r in 0..n {
                p[r] += a[(r, start + c)] * vc;
            }
        }
    }
    // A <- A - 2 p v^T (right multiplication by H).
    for c in 0..m {
        let f = 2.0 * v[c];
        for r in 0..n {
            a[(r, start + c)] -= p[r] * f;
        }
    }
    // A <- A - 2 v (v^T A) (left multiplication by H).
    let mut q = DVector::<f64>::zeros(n);
    for r in 0..m {
        let vr = v[r];
        if vr != 0.0 {
            for c in 0..n {
                q[c] += vr * a[(start + r, c)];
            }
        }
    }
    for r in 0..m {
        let f = 2.0 * v[r];
        for c in 0..n {
            a[(start + r, c)] -= f * q[c];
        }
    }
}

/// $B \leftarrow HBH$ for the trailing skew block $B$ = `a[start.., start..]` of the flat
/// column-major `n` x `n` buffer `a`, strictly lower triangle only (the upper is its
/// negative, the diagonal zero): with $p = Bv$ and $v^TB = -p^T$,
/// $HBH = B + 2vp^T - 2pv^T$ (as $v^TBv = 0$). `p` is scratch of length `n - start`.
fn trailing(a: &mut [f64], n: usize, start: usize, v: &[f64], p: &mut [f64]) {
    let m = n - start;
    p.iter_mut().for_each(|x| *x = 0.0);
    // p_r = sum_{c<r} L_rc v_c - sum_{c>r} L_cr v_c, column by column of L.
    for c in 0..m {
        let col = &a[(start + c) * n + start + c + 1..(start + c + 1) * n];
        let (vc, vt, pt) = (v[c], &v[c + 1..], &mut p[c + 1..]);
        let mut dot = 0.0;
        for ((l, &vr), pr) in col.iter().zip(vt).zip(pt.iter_mut()) {
            *pr += l * vc;
            dot += l * vr;
        }
        p[c] -= dot;
    }
    for c in 0..m {
        let (vc, pc) = (2.0 * v[c], 2.0 * p[c]);
        let col = &mut a[(start + c) * n + start + c + 1..(start + c + 1) * n];
        for ((l, &vr), &pr) in col.iter_mut().zip(&v[c + 1..]).zip(&p[c + 1..]) {
            *l += vr * pc - pr * vc;
        }
    }
}

/// Deflates the null space spanned by the columns of `z` (independent) from the skew `a`:
/// returns the reflectors $H$ with $HZ$ upper triangular and the trailing block of
/// $HAH$ (skew, the restriction of $A$ to the orthogonal complement).
pub(crate) fn deflate(a: &DMatrix<f64>, z: &DMatrix<f64>) -> (Reflectors, DMatrix<f64>) {
    let (n, m) = z.shape();
    let mut a = a.clone();
    let mut z = z.clone();
    let mut list = Vec::new();
    for j in 0..m {
        let x: Vec<f64> = (j..n).map(|r| z[(r, j)]).collect();
        if let Some((v, _)) = reflector(&x) {
            // Z <- H Z on the rows j.. .
            for c in 0..m {
                let d: f64 = (0..n - j).map(|i| v[i] * z[(j + i, c)]).sum();
                for i in 0..n - j {
                    z[(j + i, c)] -= 2.0 * d * v[i];
                }
            }
            two_sided(&mut a, j, &v);
            list.push((j, v));
        }
    }
    let ad = a.view((m, m), (n - m, n - m)).into_owned();
    (Reflectors { list }, ad)
}

/// The lowest `count` positive eigenvalues $w$ of $-iA$ (skew `a` of even size, nonsingular)
/// with unit eigenvectors ($-iAs = ws$).
pub(crate) fn lowest_positive(
    a: &DMatrix<f64>,
    count: usize,
) -> (Vec<f64>, Vec<DVector<Complex64>>) {
    let n = a.nrows();
    if n == 0 || count == 0 {
        return (Vec::new(), Vec::new());
    }
    // 1. Tridiagonalise (strictly lower triangle of a flat column-major copy).
    let mut t: Vec<f64> = a.as_slice().to_vec();
    let mut refl = Vec::with_capacity(n.saturating_sub(2));
    let mut e = vec![0.0; n - 1];
    let mut scratch = vec![0.0; n];
    for j in 0..n - 1 {
        let x = &t[j * n + j + 1..(j + 1) * n];
        if x.len() > 1 {
            if let Some((v, alpha)) = reflector(x) {
                trailing(&mut t, n, j + 1, v.as_slice(), &mut scratch[..n - j - 1]);
                refl.push((j + 1, v));
                e[j] = alpha;
                continue;
            }
        }
        e[j] = x[0];
    }
    // 2. S: zero diagonal, off-diagonal s_k = -e_k.
    let s: Vec<f64> = e.iter().map(|x| -x).collect();
    let norm = (0..n)
        .map(|k| {
            let l = if k > 0 { s[k - 1].abs() } else { 0.0 };
            let r = if k + 1 < n { s[k].abs() } else { 0.0 };
            l + r
        })
        .fold(0.0f64, f64::max)
        .max(f64::MIN_POSITIVE);
    let pivmin = f64::MIN_POSITIVE.max(norm * f64::EPSILON * f64::EPSILON);
    let below = |x: f64| -> usize {
        let mut c = 0;
        let mut d = -x;
        if d < 0.0 {
            c += 1;
        }
        for k in 1..n {
            if d.abs() < pivmin {
                d = -pivmin;
            }
            d = -x - s[k - 1] * s[k - 1] / d;
            if d < 0.0 {
                c += 1;
            }
        }
        c
    };
    let half = n / 2;
    let count = count.min(n - half);
    // Bisection to 1e-9 relative, every count evaluation narrowing every later target's
    // bracket; the Rayleigh quotient of the inverse-iteration vector finishes the value.
    let mut probes: Vec<(f64, usize)> = vec![(0.0, half), (norm * (1.0 + 4.0 * f64::EPSILON), n)];
    let mut values = Vec::with_capacity(count);
    let mut brackets = Vec::with_capacity(count);
    for j in 0..count {
        let target = half + j; // number of eigenvalues strictly below it
        let mut lo = probes
            .iter()
            .filter(|p| p.1 <= target)
            .map(|p| p.0)
            .fold(0.0, f64::max);
        let mut hi = probes
            .iter()
            .filter(|p| p.1 > target)
            .map(|p| p.0)
            .fold(f64::INFINITY, f64::min);
        for _ in 0..200 {
            if hi - lo <= 1e-9 * hi.abs() + pivmin {
                break;
            }
            let mid = 0.5 * (lo + hi);
            let c = below(mid);
            probes.push((mid, c));
            if c > target {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        values.push(0.5 * (lo + hi));
        brackets.push((lo, hi));
    }
    // 4. Inverse iteration on S - w 1 (Gaussian elimination with row interchanges).
    let mut vectors: Vec<DVector<f64>> = Vec::with_capacity(count);
    let mut rayleigh = Vec::with_capacity(count);
    let cluster = 1e-7 * norm;
    for (j, &w) in values.iter().enumerate() {
        let mut x = DVector::from_fn(n, |i, _| {
            1.0 + ((i * 7 + j * 3) as f64 * 0.618_033_988_749_895).fract()
        });
        for _ in 0..3 {
            solve_shifted(&s, w, pivmin.max(f64::EPSILON * norm), x.as_mut_slice());
            for (i, u) in vectors.iter().enumerate() {
                if (values[i] - w).abs() < cluster {
                    let d = u.dot(&x);
                    x.axpy(-d, u, 1.0);
                }
            }
            let nx = x.norm();
            x /= nx;
        }
        // Rayleigh quotient z^T S z (error quadratic in the vector's), kept inside the
        // bisection bracket.
        let sz: f64 = (0..n.saturating_sub(1))
            .map(|k| 2.0 * s[k] * x[k] * x[k + 1])
            .sum();
        let (lo, hi) = brackets[j];
        if sz >= lo && sz <= hi {
            rayleigh.push(sz);
        } else {
            rayleigh.push(w);
        }
        vectors.push(x);
    }
    let values = rayleigh;
    // 5. Back to -iA: y = D z, then P y. P is real, so P is applied to the real and the
    //    imaginary parts of all the vectors together (one pass over each reflector).
    let refl = Reflectors { list: refl };
    let count = vectors.len();
    let mut parts = vec![0.0; n * 2 * count];
    for (j, z) in vectors.iter().enumerate() {
        let (re, im) = parts[2 * j * n..(2 * j + 2) * n].split_at_mut(n);
        for k in 0..n {
            let sign = if k % 4 < 2 { 1.0 } else { -1.0 };
            if k % 2 == 0 {
                re[k] = sign * z[k];
            } else {
                im[k] = sign * z[k];
            }
        }
    }
    refl.apply_real(&mut parts, n);
    let out = (0..count)
        .map(|j| {
            let (re, im) = parts[2 * j * n..(2 * j + 2) * n].split_at(n);
            DVector::from_fn(n, |k, _| Complex64::new(re[k], im[k]))
        })
        .collect();
    (values, out)
}

/// Solves $(S - w1)x = b$ in place for the symmetric tridiagonal $S$ (zero diagonal,
/// off-diagonal `s`) by elimination with row interchanges; tiny pivots are replaced by
/// `tiny` (the solution is only needed up to scale, for inverse iteration).
fn solve_shifted(s: &[f64], w: f64, tiny: f64, b: &mut [f64]) {
    let n = b.len();
    // Rows as (diag, super, super2) of U after elimination.
    let mut d: Vec<f64> = vec![-w; n];
    let mut u1: Vec<f64> = (0..n).map(|k| if k + 1 < n { s[k] } else { 0.0 }).collect();
    let mut u2 = vec![0.0; n];
    let mut l = vec![0.0; n];
    let mut swap = vec![false; n];
    let mut sub: Vec<f64> = (0..n).map(|k| if k + 1 < n { s[k] } else { 0.0 }).collect();
    for k in 0..n.saturating_sub(1) {
        // Candidates: row k (d[k], u1[k], u2[k]) and row k+1 (sub[k], d[k+1], u1[k+1]).
        if sub[k].abs() > d[k].abs() {
            swap[k] = true;
            let (a0, a1, a2) = (d[k], u1[k], u2[k]);
            d[k] = sub[k];
            u1[k] = d[k + 1];
            u2[k] = u1[k + 1];
            sub[k] = a0;
            d[k + 1] = a1;
            u1[k + 1] = a2;
        }
        if d[k].abs() < tiny {
            d[k] = tiny;
        }
        let m = sub[k] / d[k];
        l[k] = m;
        d[k + 1] -= m * u1[k];
        u1[k + 1] -= m * u2[k];
    }
    if d[n - 1].abs() < tiny {
        d[n - 1] = tiny;
    }
    for k in 0..n.saturating_sub(1) {
        if swap[k] {
            b.swap(k, k + 1);
        }
        b[k + 1] -= l[k] * b[k];
    }
    for k in (0..n).rev() {
        let mut v = b[k];
        if k + 1 < n {
            v -= u1[k] * b[k + 1];
        }
        if k + 2 < n {
            v -= u2[k] * b[k + 2];
        }
        b[k] = v / d[k];
    }
}
