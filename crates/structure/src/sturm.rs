//! The Sturm-count certificate of the frozen modes and the completion of repeated
//! eigenvalues that the Krylov process missed ([`crate::krylov`]).
//!
//! The inertia of $K - bM$ (sparse $LDL^T$) counts the eigenvalues of $K\phi = \lambda
//! M\phi$ below $b$, the rigid motions included. When it exceeds the converged Ritz values
//! below $b$, the missing eigenvalues are, almost surely, further copies of repeated ones
//! (a Krylov space of one start vector holds one vector of each eigenspace; an eigenspace
//! the start vector misses entirely has probability zero). They are found without growing
//! the Krylov basis:
//!
//! 1. the converged values are grouped (relative spread [`CLUSTER_RTOL`]); counts at bounds
//!    between groups, by bisection over the groups, locate each group whose interval holds
//!    more eigenvalues than were found there;
//! 2. for each such group of value $v$ with $d$ missing, block inverse iteration with the
//!    shift $\tau = v(1 + \eta)$, $\eta =$ [`INVERSE_SHIFT`], on $d + 2$ start vectors kept
//!    $M$-orthogonal to the rigid motions and to every vector found: each iteration reduces
//!    the other components by $|\lambda - \tau|/|\lambda' - \tau|$, the copies at $v$ coming
//!    out within $\eta$ (relative) of the shift;
//! 3. Rayleigh-Ritz on all the vectors found, the lowest `keep` pairs kept.
//!
//! The caller checks the result's residuals and counts again; if anything is still missing
//! it falls back to new start vectors in the Krylov process.

use nalgebra::DMatrix;

use crate::gram::{append_direction, dot, project, splitmix};
use crate::ldlt::SparseLdlt;
use crate::rigid::RigidModes;
use crate::sparse::CsrMatrix;

/// Converged eigenvalues within this relative spread are one group (one repeated value).
pub const CLUSTER_RTOL: f64 = 1e-8;
/// The relative offset of the inverse-iteration shift from the repeated value.
pub const INVERSE_SHIFT: f64 = 1e-6;
/// Block inverse iterations per repeated value.
const INVERSE_STEPS: usize = 4;
/// A pivot of $K - bM$ smaller than this times its diagonal entry makes its sign doubtful:
/// the bound is moved.
const STURM_PIVOT: f64 = 1e-12;

/// The number of eigenvalues of $K\phi = \lambda M\phi$ below `bound` (rigid motions
/// included), from the inertia of $K - bM$, with the bound $b$ used: lowered by
/// $10^{-9}$ relative (at most four times) while a pivot is too small for its sign to be
/// trusted. `None` if no bound tried gives a trustworthy count.
pub(crate) fn count_below(k: &CsrMatrix, m: &CsrMatrix, bound: f64) -> Option<(usize, f64)> {
    let mut b = bound;
    for _ in 0..4 {
        if let Ok(f) = SparseLdlt::factor_indefinite(&k.combine(1.0, m, -b), STURM_PIVOT) {
            return Some((f.inertia().0, b));
        }
        b *= 1.0 - 1e-9;
    }
    None
}

/// Groups of the ascending `lam`: `(first index, length)`, each within [`CLUSTER_RTOL`] of
/// its first value.
fn groups(lam: &[f64]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < lam.len() {
        let mut j = i + 1;
        while j < lam.len() && lam[j] - lam[i] <= CLUSTER_RTOL * lam[j].abs() {
            j += 1;
        }
        out.push((i, j - i));
        i = j;
    }
    out
}

/// The groups `g[a..b]` (of the ascending `lam`) whose intervals hold more eigenvalues
/// than were found, with how many more (at most as many as can be among the lowest `keep`
/// past the `skip` rigid motions), by bisection: `lo` is the count below group `a`, `hi`
/// the count below the bound above group `b - 1`. A failed count leaves its range's
/// deficit on the range's first group.
fn deficits(
    (k, m): (&CsrMatrix, &CsrMatrix),
    lam: &[f64],
    g: &[(usize, usize)],
    (a, b): (usize, usize),
    (lo, hi): (usize, usize),
    (skip, keep): (usize, usize),
    out: &mut Vec<(usize, usize)>,
) {
    let found: usize = g[a..b].iter().map(|x| x.1).sum();
    if hi <= lo + found || lo >= skip + keep {
        // Nothing missing here, or only above the lowest `keep` (which are all below).
        return;
    }
    if b - a == 1 {
        // Only the copies that can be among the lowest `keep` are wanted.
        let wanted = (skip + keep).saturating_sub(lo + found);
        out.push((a, (hi - lo - found).min(wanted)));
        return;
    }
    let mid = (a + b) / 2;
    let below = lam[g[mid - 1].0 + g[mid - 1].1 - 1];
    let bound = 0.5 * (below + lam[g[mid].0]);
    match count_below(k, m, bound) {
        Some((c, _)) => {
            deficits((k, m), lam, g, (a, mid), (lo, c), (skip, keep), out);
            deficits((k, m), lam, g, (mid, b), (c, hi), (skip, keep), out);
        }
        None => out.push((a, (hi - lo - found).min(keep))),
    }
}

/// The lowest `keep` eigenpairs (ascending values, M-orthonormal columns) of the span of the
/// converged vectors `phi` (M-orthonormal, values `lam` ascending, the first `below` of
/// them below the bound with `count` eigenvalues under it) and of the copies found by
/// inverse iteration at each group there short of its count ([module docs](self)). `None`
/// if nothing was short or no shifted matrix could be factored.
pub(crate) fn fill_clusters(
    m: &CsrMatrix,
    k: &CsrMatrix,
    rigid: &RigidModes,
    phi: &DMatrix<f64>,
    lam: &[f64],
    (below, count): (usize, usize),
    keep: usize,
) -> Option<(Vec<f64>, DMatrix<f64>)> {
    let n = m.dim();
    let g = groups(&lam[..below]);
    let mut short = Vec::new();
    deficits(
        (k, m),
        &lam[..below],
        &g,
        (0, g.len()),
        (rigid.count(), count),
        (rigid.count(), keep),
        &mut short,
    );
    short.retain(|&(_, d)| d > 0);
    if short.is_empty() {
        return None;
    }
    // The flat basis: rigid motions, the converged vectors, then each group's new ones.
    let mut q: Vec<f64> = rigid.vectors.as_slice().to_vec();
    q.extend_from_slice(phi.as_slice());
    let mut mq = vec![0.0; q.len()];
    for (c, mc) in q.chunks_exact(n).zip(mq.chunks_exact_mut(n)) {
        m.mul_vec(c, mc);
    }
    let mut seed = 0x5EED_u64;
    let mut added = 0;
    for (gi, d) in short {
        let v = lam[g[gi].0];
        let tau = v * (1.0 + INVERSE_SHIFT);
        let Ok(f) = SparseLdlt::factor_indefinite(&k.combine(1.0, m, -tau), 0.0) else {
            continue;
        };
        let width = d + 2;
        let mut block: Vec<Vec<f64>> = (0..width)
            .map(|_| (0..n).map(|_| splitmix(&mut seed)).collect())
            .collect();
        for _ in 0..INVERSE_STEPS {
            for x in &mut block {
                let mut y = vec![0.0; n];
                m.mul_vec(x, &mut y);
                f.solve_in_place(&mut y);
                *x = y;
            }
            orthonormalise(m, &q, &mq, n, &mut block);
        }
        for x in block {
            let mut mx = vec![0.0; n];
            m.mul_vec(&x, &mut mx);
            q.extend_from_slice(&x);
            mq.extend_from_slice(&mx);
            added += 1;
        }
    }
    if added == 0 {
        return None;
    }
    // Rayleigh-Ritz on the M-orthonormal basis past the rigid motions.
    let kr = rigid.count();
    let cols = q.len() / n - kr;
    let basis = DMatrix::from_column_slice(n, cols, &q[kr * n..]);
    let mut kb = DMatrix::zeros(n, cols);
    for j in 0..cols {
        let mut y = vec![0.0; n];
        k.mul_vec(basis.column(j).as_slice(), &mut y);
        kb.column_mut(j).copy_from_slice(&y);
    }
    let a = basis.transpose() * &kb;
    let a = (&a + a.transpose()) * 0.5;
    let eig = a.symmetric_eigen();
    let mut idx: Vec<usize> = (0..cols).collect();
    idx.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    idx.truncate(keep.min(cols));
    let values = idx.iter().map(|&i| eig.eigenvalues[i]).collect();
    let y = DMatrix::from_fn(cols, idx.len(), |r, c| eig.eigenvectors[(r, idx[c])]);
    Some((values, basis * y))
}

/// M-orthonormalises the columns of `block` against the flat basis `q` (with `mq` its
/// products with M) and among themselves, dropping a column with no direction left.
fn orthonormalise(m: &CsrMatrix, q: &[f64], mq: &[f64], n: usize, block: &mut Vec<Vec<f64>>) {
    let (mut done, mut mdone) = (q.to_vec(), mq.to_vec());
    let mut out = Vec::with_capacity(block.len());
    for mut x in block.drain(..) {
        let mut mx = vec![0.0; n];
        m.mul_vec(&x, &mut mx);
        let before = dot(&mx, &x).max(0.0).sqrt();
        project(&mut x, &done, &mdone, n);
        if append_direction(m, &mut done, &mut mdone, x, before) {
            out.push(done[done.len() - n..].to_vec());
        }
    }
    *block = out;
}
