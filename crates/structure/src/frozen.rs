//! Frozen-rotor elastic modes: $K\phi = \lambda M\phi$ on the M-orthogonal complement of
//! the rigid motions $R$, so that no rigid motion is ever mistaken for (or mixed into) an
//! elastic one.
//!
//! Nothing here inverts $M$: a structure may have freedoms of almost no mass (a light
//! shaft under a heavy disk) or of enormous stiffness (a locked servo), and both paths
//! work on the shift-invert operator of $A = K + \sigma M$, positive definite when the
//! rigid motions are the only null space of $K$, with eigenvalues
//! $\nu = 1/(\lambda + \sigma)$ bounded by $1/\sigma$ (a massless freedom has $\nu = 0$).
//!
//! * A short Lanczos probe places the shift at or below the lowest elastic eigenvalue
//!   ([`placed_run`]).
//! * Small systems (up to [`DENSE_LIMIT`] coordinates): dense, with $\sigma$ at the probe's
//!   estimate of $\lambda_1$. With $A = LL^T$ the problem is $Sz = \nu z$,
//!   $S = L^{-1}ML^{-T}$, $\psi = L^{-T}z$; the complement of the rigid space is
//!   $z \perp L^TR$, spanned by the last columns of the Householder reflector that maps
//!   $L^TR$ to the leading unit vectors.
//! * Larger systems: shift-invert Lanczos in the $M$ inner product with the operator
//!   $(K + \sigma M)^{-1} M$ (the sparse $LDL^T$ of [`crate::SparseLdlt`], in
//!   minimum-degree order), full reorthogonalisation against the rigid motions and the
//!   Lanczos basis, Ritz vectors accepted on their true residual $\|K\phi - \lambda
//!   M\phi\|$, and a Sturm count that every eigenvalue below the kept ones was found, the
//!   missing copies of repeated frequencies completed ([`crate::krylov`],
//!   [`crate::sturm`]).
//! * Both end in Rayleigh-Ritz on the modes and the attachment vectors in the energy inner
//!   product of $A$, each eigenvalue its Ritz vector's own Rayleigh quotient with $K\phi$
//!   summed in compensated arithmetic ([`crate::ritz`]).

use nalgebra::{DMatrix, DVector};

use crate::krylov::{lanczos, Run};
use crate::ldlt::SparseLdlt;
use crate::rigid::RigidModes;
use crate::ritz::{attachment_vectors, rayleigh_ritz};
use crate::sparse::CsrMatrix;
use crate::StructureError;

/// Systems up to this many coordinates are solved densely.
pub const DENSE_LIMIT: usize = 400;

/// Frozen-rotor elastic modes, ascending.
#[derive(Debug, Clone)]
pub struct FrozenModes {
    /// Eigenvalues $\lambda = \omega^2$ [rad^2/s^2], ascending, all > 0.
    pub eigenvalues: Vec<f64>,
    /// Unit modal mass columns, M-orthogonal to each other and to the rigid motions.
    pub vectors: DMatrix<f64>,
}

/// Householder vectors mapping the columns of `z` (n x m, independent) to the first m
/// unit vectors: returns the reflectors so that $H = H_m \cdots H_1$ and $H^T$'s last
/// `n - m` columns span the orthogonal complement of the columns.
pub(crate) fn householder_complement(z: &DMatrix<f64>) -> DMatrix<f64> {
    let (n, m) = z.shape();
    let mut a = z.clone();
    let mut q = DMatrix::<f64>::identity(n, n);
    for j in 0..m {
        let x = a.view((j, j), (n - j, 1)).clone_owned();
        let alpha = -x[0].signum() * x.norm();
        let mut v = x;
        v[0] -= alpha;
        let vn = v.norm();
        if vn == 0.0 {
            continue;
        }
        v /= vn;
        // a <- H a, q <- q H (H symmetric).
        let mut sub = a.view_mut((j, 0), (n - j, m));
        let w = v.transpose() * &sub;
        sub -= &v * w * 2.0;
        let mut qs = q.view_mut((0, j), (n, n - j));
        let w = &qs * &v;
        qs -= w * v.transpose() * 2.0;
    }
    q.columns(m, n - m).into_owned()
}

/// Dense modes $\psi$ with the Cholesky factor of $K + \sigma M$.
type DenseModes = (Vec<DVector<f64>>, nalgebra::Cholesky<f64, nalgebra::Dyn>);

/// The lowest `keep` elastic modes, dense, in the energy form: with $K + \sigma M = LL^T$
/// the problem is $Sz = \nu z$, $S = L^{-1}ML^{-T}$, $\nu = 1/(\lambda + \sigma)$,
/// $\psi = L^{-T}z$ ($\psi^T(K + \sigma M)\psi = 1$). The rigid motions span the invariant
/// subspace $L^TR$ of $S$ ($SL^TR = L^TR/\sigma$, as $KR = 0$), deflated exactly as
/// $z \perp L^TR$. The eigenvalues of $S$ lie in $[0, 1/\sigma]$, so its rounding,
/// $\varepsilon/\sigma$, is small against the wanted $\nu$ for a shift near $\lambda_1$,
/// however light or stiff some freedoms are (a massless one has $\nu = 0$). Returns the
/// columns $\psi$ and the factor (`None` if $K + \sigma M$ is not positive definite).
fn dense(
    m: &CsrMatrix,
    k: &CsrMatrix,
    rigid: &RigidModes,
    keep: usize,
    sigma: f64,
) -> Option<DenseModes> {
    let n = m.dim();
    let md = DMatrix::from_fn(n, n, |r, c| m.get(r, c));
    let ad = DMatrix::from_fn(n, n, |r, c| k.get(r, c) + sigma * m.get(r, c));
    let chol = ad.cholesky()?;
    let l = chol.l();
    let linv_m = l.solve_lower_triangular(&md)?;
    let s = l.solve_lower_triangular(&linv_m.transpose())?;
    let s = (&s + s.transpose()) * 0.5;
    let ltr = l.transpose() * &rigid.vectors;
    let q = householder_complement(&ltr);
    let sd = q.transpose() * &s * &q;
    let eig = sd.symmetric_eigen();
    let mut idx: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    idx.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    idx.truncate(keep);
    let z = DMatrix::from_fn(q.ncols(), idx.len(), |r, j| eig.eigenvectors[(r, idx[j])]);
    let psi = l.transpose().solve_upper_triangular(&(q * z))?;
    let cols = (0..psi.ncols())
        .map(|j| psi.column(j).into_owned())
        .collect();
    Some((cols, chol))
}

/// Largest finite $K_{ii}/M_{ii}$: the scale of the mesh's highest frequency squared.
fn diagonal_ratio(m: &CsrMatrix, k: &CsrMatrix) -> f64 {
    (0..m.dim())
        .map(|i| k.get(i, i) / m.get(i, i))
        .filter(|x| x.is_finite())
        .fold(0.0f64, f64::max)
}

/// The sparse $LDL^T$ factor of $K + \mu M$, $\mu$ starting at `mu` (raised tenfold
/// until positive definite), with the $\mu$ used.
fn factor_at(
    m: &CsrMatrix,
    k: &CsrMatrix,
    mu: f64,
    ratio: f64,
) -> Result<(SparseLdlt, f64), StructureError> {
    let mut mu = mu.max(f64::MIN_POSITIVE);
    loop {
        if let Some(f) = SparseLdlt::factor(&k.combine(1.0, m, mu)) {
            return Ok((f, mu));
        }
        mu *= 10.0;
        if mu > ratio.max(1.0) * 1e3 {
            return Err(StructureError::Numerical {
                what: "K + mu M".into(),
                reason: "not positive definite".into(),
            });
        }
    }
}

/// The first shift, $\mu_0 = 10^{-8}\max_i K_{ii}/M_{ii}$: far below the mesh's highest
/// eigenvalue, so $K + \mu_0 M$ keeps eight digits of condition in hand, and below the
/// lowest elastic eigenvalue on coarse meshes. On fine meshes (the ratio grows as
/// $h^{-4}$ with the bending elements' length $h$) it can lie above the wanted
/// eigenvalues; [`placed_run`] then lowers it.
fn first_shift(ratio: f64) -> f64 {
    1e-8 * ratio
}

/// Lanczos steps of the short run that checks the shift against the low end of the
/// spectrum.
const PROBE_STEPS: usize = 20;
/// The shift is lowered at most this many times.
const SHIFT_MOVES: usize = 8;

/// A Lanczos run whose shift lies at or below the low end of the elastic spectrum.
///
/// Shift-invert separates the wanted eigenvalues only if the shift $\sigma$ is not far above
/// them: $\theta = 1/(\lambda + \sigma)$ crowds near $1/\sigma$ for every $\lambda \ll
/// \sigma$, and the run needs many more steps. Nor may $\sigma$ be far below them: the rigid
/// motions are deflated, but $K + \sigma M$ has the eigenvalue $\sigma$ on them, so each
/// solve's rounding lands on the rigid space amplified by $\lambda_1/\sigma$. A short run
/// ([`PROBE_STEPS`]) estimates the lowest elastic eigenvalue $\hat\lambda_1 = 1/\theta_1 -
/// \sigma$ (a Ritz value: an upper bound); while $\hat\lambda_1 < \sigma/2$ the shift moves
/// to $\hat\lambda_1$ (at most a millionfold at a time, so that the estimate's rounding,
/// $\varepsilon\sigma/\hat\lambda_1$ relative, stays small), $K + \sigma M$ is factored
/// again and the probe repeats. On coarse meshes the first shift already lies below
/// $\lambda_1$ and the probe is the first part of the run itself, which then continues.
fn placed_run<'a>(
    m: &'a CsrMatrix,
    k: &CsrMatrix,
    rigid: &RigidModes,
    factor: SparseLdlt,
    mu: f64,
    ratio: f64,
) -> Result<Run<'a>, StructureError> {
    let mut run = Run::new(m, rigid, factor, mu);
    let probe = PROBE_STEPS.min(m.dim() - rigid.count());
    for _ in 0..SHIFT_MOVES {
        run.extend(probe);
        let (theta, _) = run.ritz(1);
        let Some(&t) = theta.first() else { break };
        let lam = 1.0 / t - run.sigma;
        if !lam.is_finite() || lam >= 0.5 * run.sigma {
            break;
        }
        let next = lam.max(1e-6 * run.sigma);
        if std::env::var_os("GYROBEAM_LANCZOS_DEBUG").is_some() {
            eprintln!(
                "lanczos shift {:e} -> {next:e} (estimate {lam:e})",
                run.sigma
            );
        }
        let (factor, mu) = factor_at(m, k, next, ratio)?;
        run = Run::new(m, rigid, factor, mu);
    }
    Ok(run)
}

impl FrozenModes {
    /// From the eigenvalues and unit-modal-mass columns of a Rayleigh-Ritz solve.
    fn from_pairs((eigenvalues, vectors): (Vec<f64>, DMatrix<f64>)) -> Self {
        FrozenModes {
            eigenvalues,
            vectors,
        }
    }

    /// The lowest `keep` elastic modes of $K\phi = \lambda M\phi$ outside the rigid space.
    pub fn new(
        m: &CsrMatrix,
        k: &CsrMatrix,
        rigid: &RigidModes,
        keep: usize,
    ) -> Result<Self, StructureError> {
        Self::with_attachments(m, k, rigid, keep, &[])
    }

    /// [`FrozenModes::new`] with the basis enriched by attachment vectors: the elastic
    /// static responses $x_i \approx K^+(e_i - MRR^Te_i)$ to unit loads at the
    /// coordinates `attach` (the rotor node rotations and gimbal angles, where the
    /// gyroscopic forces act), followed by Rayleigh-Ritz on the whole basis in the energy
    /// inner product of $K + \sigma M$: the low eigenpairs are unchanged, the high-spin
    /// response (where the rotors stiffen their nodes) converges with far fewer modes. The
    /// extra Ritz pairs are kept with the modes; a Ritz direction whose mass is below the
    /// rounding of the small eigen-solve (numerically massless) is left out.
    pub fn with_attachments(
        m: &CsrMatrix,
        k: &CsrMatrix,
        rigid: &RigidModes,
        keep: usize,
        attach: &[usize],
    ) -> Result<Self, StructureError> {
        let avail = m.dim() - rigid.count();
        let keep = keep.min(avail);
        if keep == 0 {
            return Ok(FrozenModes {
                eigenvalues: Vec::new(),
                vectors: DMatrix::zeros(m.dim(), 0),
            });
        }
        let ratio = diagonal_ratio(m, k);
        let (factor, mu) = factor_at(m, k, first_shift(ratio), ratio)?;
        let mut run = placed_run(m, k, rigid, factor, mu, ratio)?;
        if m.dim() <= DENSE_LIMIT {
            // The probe's estimate of lambda_1 (a Ritz value: an upper bound) as the shift.
            if run.len() == 0 {
                run.extend(PROBE_STEPS.min(avail));
            }
            let estimate = run
                .ritz(1)
                .0
                .first()
                .map_or(f64::NAN, |t| 1.0 / t - run.sigma);
            let placed = [estimate, run.sigma]
                .into_iter()
                .filter(|s| s.is_finite() && *s > 0.0)
                .find_map(|s| dense(m, k, rigid, keep, s).map(|d| (s, d)));
            let Some((sigma, (phi, chol))) = placed else {
                return Err(StructureError::Numerical {
                    what: "K + mu M".into(),
                    reason: "not positive definite".into(),
                });
            };
            let solve = |b: &mut [f64]| {
                let x = chol.solve(&DVector::from_column_slice(b));
                b.copy_from_slice(x.as_slice());
            };
            let extra = attachment_vectors(m, rigid, sigma, &solve, attach);
            let basis: Vec<DVector<f64>> = phi.into_iter().chain(extra).collect();
            return rayleigh_ritz(m, k, rigid, sigma, &basis).map(FrozenModes::from_pairs);
        }
        let phi = lanczos(m, k, rigid, keep, &mut run)?;
        let sigma = run.sigma;
        let factor = &run.factor;
        let solve = |b: &mut [f64]| factor.solve_in_place(b);
        let extra = attachment_vectors(m, rigid, sigma, &solve, attach);
        let basis: Vec<DVector<f64>> = (0..phi.ncols())
            .map(|j| phi.column(j).into_owned())
            .chain(extra)
            .collect();
        rayleigh_ritz(m, k, rigid, sigma, &basis).map(FrozenModes::from_pairs)
    }

    /// Number of modes.
    pub fn count(&self) -> usize {
        self.eigenvalues.len()
    }
}
