//! Gram-Schmidt against a flat M-orthonormal basis and the deterministic start vectors
//! of the frozen-mode eigen-solvers ([`crate::krylov`], [`crate::sturm`]).

use crate::sparse::CsrMatrix;

/// Classical Gram-Schmidt, twice, of `v` against the M-orthonormal columns `basis` (flat,
/// `n` per column) with `m_basis` their products with M: $v \leftarrow v - B(MB)^Tv$.
///
/// Each coefficient is the plain sum $\sum_i (MB)_{ij}v_i$ in index order and each update
/// subtracts the columns in order, as a column-at-a-time loop would; four columns are
/// taken per pass over `v` so that four independent sums run side by side (a single
/// running sum waits on each addition's latency) and `v` is read and written a quarter as
/// often. The results are the same to the bit.
pub(crate) fn project(v: &mut [f64], basis: &[f64], m_basis: &[f64], n: usize) {
    project_first(v, basis, m_basis, n);
}

/// [`project`], returning the coefficients of the first pass, $(MB)^Tv$ of the `v` given.
pub(crate) fn project_first(v: &mut [f64], basis: &[f64], m_basis: &[f64], n: usize) -> Vec<f64> {
    if n == 0 {
        return Vec::new();
    }
    let v = &mut v[..n];
    let mut c = Vec::with_capacity(basis.len() / n);
    let mut first = Vec::new();
    for pass in 0..2 {
        c.clear();
        let mut blocks = m_basis.chunks_exact(4 * n);
        for blk in &mut blocks {
            let (a, rest) = blk.split_at(n);
            let (b, rest) = rest.split_at(n);
            let (d, e) = rest.split_at(n);
            let (a, b, d, e) = (&a[..n], &b[..n], &d[..n], &e[..n]);
            // -0.0: the neutral element that `Iterator::sum` starts from.
            let mut s = [-0.0f64; 4];
            for i in 0..n {
                let x = v[i];
                s[0] += a[i] * x;
                s[1] += b[i] * x;
                s[2] += d[i] * x;
                s[3] += e[i] * x;
            }
            c.extend_from_slice(&s);
        }
        for mb in blocks.remainder().chunks_exact(n) {
            c.push(mb.iter().zip(v.iter()).map(|(x, y)| x * y).sum::<f64>());
        }
        let mut blocks = basis.chunks_exact(4 * n);
        let mut k = 0;
        for blk in &mut blocks {
            let (a, rest) = blk.split_at(n);
            let (b, rest) = rest.split_at(n);
            let (d, e) = rest.split_at(n);
            let (a, b, d, e) = (&a[..n], &b[..n], &d[..n], &e[..n]);
            let [ca, cb, cd, ce] = [c[k], c[k + 1], c[k + 2], c[k + 3]];
            for i in 0..n {
                let mut x = v[i];
                x -= ca * a[i];
                x -= cb * b[i];
                x -= cd * d[i];
                x -= ce * e[i];
                v[i] = x;
            }
            k += 4;
        }
        for (b, &cj) in blocks.remainder().chunks_exact(n).zip(&c[k..]) {
            for (x, y) in v.iter_mut().zip(b) {
                *x -= cj * y;
            }
        }
        if pass == 0 {
            first = c.clone();
        }
    }
    first
}

/// Deterministic pseudo-random numbers in $[-1, 1)$ (SplitMix64).
pub(crate) fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// $x^Ty$.
pub(crate) fn dot(x: &[f64], y: &[f64]) -> f64 {
    x.iter().zip(y).map(|(a, b)| a * b).sum()
}

/// Appends the projected `v` (whose M norm was `before` its projection), M-normalised, to
/// the flat basis `q` with its product in `mq`, if a direction is left: its M norm above
/// $10^{-10}$ of `before` (otherwise `v` lay in the basis to rounding). Returns whether it
/// was appended.
pub(crate) fn append_direction(
    m: &CsrMatrix,
    q: &mut Vec<f64>,
    mq: &mut Vec<f64>,
    mut v: Vec<f64>,
    before: f64,
) -> bool {
    let mut mv = vec![0.0; v.len()];
    m.mul_vec(&v, &mut mv);
    let nrm = dot(&mv, &v).max(0.0).sqrt();
    if !nrm.is_finite() || nrm <= 1e-10 * before || nrm <= 0.0 {
        return false;
    }
    v.iter_mut().for_each(|x| *x /= nrm);
    mv.iter_mut().for_each(|x| *x /= nrm);
    q.extend_from_slice(&v);
    mq.extend_from_slice(&mv);
    true
}
