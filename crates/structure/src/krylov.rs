//! The Krylov process of the frozen modes ([`crate::FrozenModes`]): shift-invert Lanczos in
//! the $M$ inner product on $S = (K + \sigma M)^{-1}M$, restricted to the $M$-orthogonal
//! complement of the rigid motions, with full reorthogonalisation, and a Sturm-count
//! certificate that every eigenvalue below the kept ones was found.
//!
//! # Repeated eigenvalues
//!
//! A Krylov space of one start vector holds one vector of each eigenspace: a frequency
//! repeated $r$ times (the $n - 3$ copies of a spoke's frequency in a star of $n$ identical
//! spokes, the pairs of an axisymmetric rotor) is found once, and the other copies only as
//! rounding feeds them in, slowly and not reliably (a 100-spoke star kept 25 of its 97
//! copies and listed the next frequency in the place of the missing ones). The process here
//! is a band (block) Lanczos process: any number of start vectors, each processed vector
//! $q_j$ giving $w = SMq_j$, which is orthogonalised against the whole basis and appended.
//! With $p$ start vectors the space holds up to $p$ copies of each eigenvalue.
//!
//! After the wanted Ritz pairs converge, the inertia of $K - bM$ (sparse $LDL^T$,
//! [`crate::SparseLdlt`]) counts the eigenvalues below $b = \lambda_{keep}(1 - \delta)$,
//! $\delta =$ [`STURM_MARGIN`], rigid motions included. The Ritz values are upper bounds of
//! the eigenvalues of their index (Cauchy interlacing), so fewer Ritz values than the count
//! below $b$ means eigenvalues were missed: as many new start vectors as are missing (at
//! most the number kept) are added and the process continues, until the count holds. The
//! modes kept are then the lowest ones, up to a cluster cut at the last kept frequency
//! (where any copies are as good as any other) and up to eigenvalues within $\delta$ below
//! it.
//!
//! The projected matrix $T_{ij} = (Mq_i)^T S M q_j$ is formed from each $w$ before it is
//! orthogonalised, so the Ritz values are those of the basis, whatever the process's
//! rounding (no three-term recurrence is trusted).

use nalgebra::DMatrix;

use crate::gram::{append_direction, dot, project, project_first, splitmix};
use crate::ldlt::SparseLdlt;
use crate::rigid::RigidModes;
use crate::sparse::CsrMatrix;
use crate::sturm::{count_below, fill_clusters};
use crate::StructureError;

/// The Sturm-count bound lies this far (relative) below the last kept eigenvalue.
pub const STURM_MARGIN: f64 = 1e-6;
/// Rounds of new start vectors after which the count is no longer enforced (each round adds
/// every missing copy at once, so one or two suffice for any symmetry).
const STURM_ROUNDS: usize = 8;
/// The band Lanczos process in the M inner product on $S = (K + \sigma M)^{-1} M$,
/// restricted to the M-orthogonal complement of the rigid motions ([module docs](self)).
///
/// The basis is flat: the rigid motions first, then the Krylov vectors, with M times
/// each. Full reorthogonalisation keeps it M-orthonormal, so a longer run extends a
/// shorter one and a retry continues where the last stopped.
pub(crate) struct Run<'a> {
    m: &'a CsrMatrix,
    /// The factor of $K + \sigma M$.
    pub(crate) factor: SparseLdlt,
    /// The shift $\sigma$ [rad^2/s^2].
    pub(crate) sigma: f64,
    n: usize,
    kr: usize,
    q: Vec<f64>,
    mq: Vec<f64>,
    /// `coef[j][i]` $= (Mq_i)^T SMq_j$ for the basis vectors $i$ present when $q_j$ was
    /// processed.
    coef: Vec<Vec<f64>>,
    /// Start vectors made so far.
    seeds: usize,
    /// No new direction could be found (the space is exhausted).
    pub(crate) broke: bool,
}

impl<'a> Run<'a> {
    /// A run of one start vector.
    pub(crate) fn new(
        m: &'a CsrMatrix,
        rigid: &RigidModes,
        factor: SparseLdlt,
        sigma: f64,
    ) -> Self {
        let n = m.dim();
        let r = &rigid.vectors;
        let kr = r.ncols();
        let mut q: Vec<f64> = Vec::with_capacity(n * (kr + 1));
        let mut mq: Vec<f64> = Vec::with_capacity(n * (kr + 1));
        q.extend_from_slice(r.as_slice());
        let mut mv = vec![0.0; n];
        for j in 0..kr {
            m.mul_vec(&r.as_slice()[j * n..(j + 1) * n], &mut mv);
            mq.extend_from_slice(&mv);
        }
        let mut run = Run {
            m,
            factor,
            sigma,
            n,
            kr,
            q,
            mq,
            coef: Vec::new(),
            seeds: 0,
            broke: false,
        };
        run.augment(1);
        run
    }

    /// Number of processed Krylov vectors (the size of the projected problem).
    pub(crate) fn len(&self) -> usize {
        self.coef.len()
    }

    /// Number of start vectors made (the block size of the process).
    pub(crate) fn starts(&self) -> usize {
        self.seeds
    }

    /// Number of Krylov vectors in the basis, processed or not.
    fn basis(&self) -> usize {
        self.q.len() / self.n.max(1) - self.kr
    }

    /// M-orthogonalises `v` against the basis and appends it if a direction is left (its M
    /// norm above $10^{-10}$ of what it was). Returns whether it was appended.
    fn append(&mut self, mut v: Vec<f64>) -> bool {
        let n = self.n;
        let mut mv = vec![0.0; n];
        self.m.mul_vec(&v, &mut mv);
        let before = dot(&mv, &v).max(0.0).sqrt();
        project(&mut v, &self.q, &self.mq, n);
        self.append_projected(v, before)
    }

    /// [`Run::append`] of a `v` already projected, whose M norm was `before`.
    fn append_projected(&mut self, v: Vec<f64>, before: f64) -> bool {
        append_direction(self.m, &mut self.q, &mut self.mq, v, before)
    }

    /// Adds `count` start vectors: the first is $1 + \{i\varphi\}$ (every component
    /// nonzero, $\varphi$ the golden ratio), the others pseudo-random.
    pub(crate) fn augment(&mut self, count: usize) {
        let n = self.n;
        for _ in 0..count {
            let mut added = false;
            for _attempt in 0..3 {
                let seed = self.seeds;
                self.seeds += 1;
                let v: Vec<f64> = if seed == 0 {
                    (0..n)
                        .map(|i| 1.0 + ((i as f64) * 0.618_033_988_749_895).fract())
                        .collect()
                } else {
                    let mut state = seed as u64;
                    (0..n).map(|_| splitmix(&mut state)).collect()
                };
                if self.append(v) {
                    added = true;
                    break;
                }
            }
            if !added {
                self.broke = true;
                return;
            }
        }
    }

    /// Processes basis vectors until `steps` are processed (or the space is exhausted).
    pub(crate) fn extend(&mut self, steps: usize) {
        let n = self.n;
        while self.len() < steps && !self.broke {
            if self.len() == self.basis() {
                // Every direction found so far is processed: the Krylov space is invariant.
                self.augment(1);
                if self.broke {
                    break;
                }
            }
            let j = self.kr + self.len();
            let mut w = self.mq[j * n..(j + 1) * n].to_vec();
            self.factor.solve_in_place(&mut w);
            let mut mw = vec![0.0; n];
            self.m.mul_vec(&w, &mut mw);
            let before = dot(&mw, &w).max(0.0).sqrt();
            // The first pass's coefficients against the Krylov vectors are the column
            // (Mq_i)^T S M q_j of the projected matrix.
            let c = project_first(&mut w, &self.q, &self.mq, n);
            self.coef.push(c[self.kr..].to_vec());
            // A dependent w (deflation in the band process) is dropped: the next processed
            // vector is already in the basis, or a new start vector is made.
            self.append_projected(w, before);
        }
    }

    /// The `want` largest Ritz values $\theta$ of $S$, descending, with their coefficient
    /// vectors in the processed part of the basis (columns).
    pub(crate) fn ritz(&self, want: usize) -> (Vec<f64>, DMatrix<f64>) {
        let s = self.len();
        if s == 0 {
            return (Vec::new(), DMatrix::zeros(0, 0));
        }
        let entry = |i: usize, j: usize| -> f64 {
            match (self.coef[j].get(i), self.coef[i].get(j)) {
                (Some(a), Some(b)) => 0.5 * (a + b),
                (Some(a), None) | (None, Some(a)) => *a,
                (None, None) => 0.0,
            }
        };
        let t = DMatrix::from_fn(s, s, entry);
        let eig = t.symmetric_eigen();
        let mut idx: Vec<usize> = (0..s).collect();
        idx.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
        idx.truncate(want.min(s));
        let theta = idx.iter().map(|&i| eig.eigenvalues[i]).collect();
        let y = DMatrix::from_fn(s, idx.len(), |i, j| eig.eigenvectors[(i, idx[j])]);
        (theta, y)
    }

    /// The Ritz vectors of coefficient columns `y`.
    pub(crate) fn vectors(&self, y: &DMatrix<f64>) -> DMatrix<f64> {
        let start = self.kr * self.n;
        let qm = nalgebra::DMatrixView::from_slice(
            &self.q[start..start + self.len() * self.n],
            self.n,
            self.len(),
        );
        qm * y
    }
}

/// The lowest `keep` elastic modes (Ritz vectors of the run, columns), converged on their
/// true residuals and certified by the Sturm count ([module docs](self)).
pub(crate) fn lanczos(
    m: &CsrMatrix,
    k: &CsrMatrix,
    rigid: &RigidModes,
    keep: usize,
    run: &mut Run<'_>,
) -> Result<DMatrix<f64>, StructureError> {
    let n = m.dim();
    let avail = n - rigid.count();
    let mut steps = (2 * keep + 40).min(avail);
    let mu = run.sigma;
    let debug = std::env::var_os("GYROBEAM_LANCZOS_DEBUG").is_some();
    let check = Residuals::new(k, m, debug);
    let mut rounds = 0;
    loop {
        run.extend(steps);
        let s = run.len();
        let want = keep.min(s);
        let (theta, y) = run.ritz(want);
        let phi = run.vectors(&y);
        // Ascending eigenvalues of the wanted Ritz pairs.
        let lam: Vec<f64> = theta.iter().map(|t| 1.0 / t - mu).collect();
        let ok = check.converged(&lam, &phi, s);
        if ok && want > 0 && rounds < STURM_ROUNDS && s < avail && !run.broke {
            let top = lam[want - 1];
            if let Some((count, b)) = count_below(k, m, top * (1.0 - STURM_MARGIN)) {
                let below = lam.iter().filter(|&&l| l < b).count();
                let found = rigid.count() + below;
                if debug {
                    eprintln!("lanczos sturm count {count} below {b:e}, found {found}");
                }
                if count > found {
                    rounds += 1;
                    // The missing ones are copies of repeated values: inverse iteration
                    // at each finds them (crate::sturm); the result is checked as the Ritz
                    // pairs were.
                    if let Some((lam2, phi2)) =
                        fill_clusters(m, k, rigid, &phi, &lam, (below, count), keep)
                    {
                        let top2 = lam2[lam2.len() - 1];
                        let certified = check.converged(&lam2, &phi2, s)
                            && count_below(k, m, top2 * (1.0 - STURM_MARGIN)).is_some_and(
                                |(c, b2)| {
                                    c <= rigid.count() + lam2.iter().filter(|&&l| l < b2).count()
                                },
                            );
                        if debug {
                            eprintln!(
                                "lanczos clusters filled: {} pairs, certified {certified}",
                                lam2.len()
                            );
                        }
                        if certified {
                            return Ok(phi2);
                        }
                    }
                    let missing = (count - found).min(keep);
                    run.augment(missing);
                    // Each new start vector needs its own Krylov steps.
                    steps = (run.len() + 2 * missing + 40).min(avail);
                    continue;
                }
            }
        }
        if ok || steps >= avail || run.broke {
            return Ok(phi);
        }
        // A run of one start vector grows by half; a block run by two of its block steps
        // at a time, so that it stops soon after converging.
        let block = run.starts();
        steps = if block > 1 {
            steps + 2 * block
        } else {
            steps + steps / 2
        }
        .min(avail);
    }
}

/// The convergence test of the wanted pairs on their true residuals.
struct Residuals<'a> {
    k: &'a CsrMatrix,
    m: &'a CsrMatrix,
    k_norm: f64,
    m_norm: f64,
    debug: bool,
}

impl<'a> Residuals<'a> {
    fn new(k: &'a CsrMatrix, m: &'a CsrMatrix, debug: bool) -> Self {
        let row_sum = |a: &CsrMatrix| {
            (0..a.dim())
                .map(|i| a.row(i).map(|(_, v)| v.abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        Residuals {
            k,
            m,
            k_norm: row_sum(k),
            m_norm: row_sum(m),
            debug,
        }
    }

    /// Whether the pairs (`lam[j]`, column `j` of `phi`) are converged: the low half to
    /// working accuracy, the rest (which only spans the reduction basis: Rayleigh-Ritz on it
    /// is exact whatever its quality) to $10^{-7}$, in the backward-error form
    /// $\|K\phi - \lambda M\phi\| / ((\|K\| + |\lambda|\|M\|)\|\phi\|)$ (relative to the
    /// matrices' norms, not to $\|K\phi\|$, which cancels for smooth shapes). `s` is the
    /// size of the Krylov basis, for the debug trace.
    fn converged(&self, lam: &[f64], phi: &DMatrix<f64>, s: usize) -> bool {
        let n = self.m.dim();
        let want = lam.len();
        let mut ok = true;
        let (mut kx, mut mx) = (vec![0.0; n], vec![0.0; n]);
        for (j, &l) in lam.iter().enumerate() {
            let x = phi.column(j);
            let x = x.as_slice();
            self.k.mul_vec(x, &mut kx);
            self.m.mul_vec(x, &mut mx);
            let xn = x.iter().map(|a| a * a).sum::<f64>().sqrt();
            let rn = kx
                .iter()
                .zip(&mx)
                .map(|(a, b)| (a - b * l) * (a - b * l))
                .sum::<f64>()
                .sqrt();
            let res = rn / ((self.k_norm + l.abs() * self.m_norm) * xn);
            let tol = if 2 * j < want { 1e-11 } else { 1e-7 };
            if self.debug {
                eprintln!("lanczos steps {s} mode {j} lambda {l:e} residual {res:e}");
            }
            if res.is_nan() || res >= tol {
                ok = false;
                if !self.debug {
                    break;
                }
            }
        }
        ok
    }
}
