//! Rayleigh-Ritz of the frozen problem $K\phi = \lambda M\phi$ on a reduction basis, in the
//! energy inner product of $A = K + \sigma M$, and the attachment vectors that enrich it.
//!
//! # Why the energy inner product
//! A structure may carry freedoms of almost no mass (a light shaft under a heavy disk, the
//! interior of a member whose section inertia is tiny) or of enormous stiffness (a locked
//! servo). Then $M$ is nearly singular and $\lambda$ spans twenty decades. Orthonormalising
//! in the $M$ inner product and diagonalising $\Phi^TK\Phi$ puts the largest eigenvalue in
//! the same matrix as the smallest: a symmetric eigen-solver's absolute error
//! $\varepsilon\lambda_{max}$ then swamps $\lambda_1$ (it lost 4e-3 of the light-shaft
//! frequencies, and split their degenerate pair). Here the basis is orthonormalised in
//! the $A$ inner product instead ($A$ is positive definite when the rigid motions are the
//! only null space of $K$, and no more ill-conditioned than the energies it measures), and
//! the small symmetric problem is $W^TMW\,y = \nu y$ with $\nu = 1/(\lambda + \sigma)$: its
//! eigenvalues lie in $(0, 1/\sigma]$, the wanted ones at the top, a massless direction at
//! $\nu \approx 0$ harmlessly. Each Ritz vector's eigenvalue is then its own Rayleigh
//! quotient $u^TKu/u^TMu$ (error quadratic in the vector's), so no eigenvalue inherits the
//! rounding of another.
//!
//! # Numerically massless directions
//! A Ritz value $\nu_j \le q\varepsilon\nu_{max}$ ($q$ the basis size) is below the
//! rounding of the small eigen-solve: the direction carries no kinetic energy to working
//! precision, its frequency is above $(q\varepsilon)^{-1/2}$ times the lowest and not one
//! digit of it is resolved. Such directions are condensed statically, i.e. left out of the
//! reduced problem (exact for every motion in which they are in static equilibrium; their
//! gyroscopic coupling is bounded by their vanishing share of the rotor rotations, which
//! carry the rotors' inertia).

use nalgebra::{DMatrix, DVector};

use crate::gram::dot;
use crate::rigid::RigidModes;
use crate::sparse::CsrMatrix;
use crate::StructureError;

/// A column is kept in the basis if its $A$-norm after orthogonalisation against the
/// columns before it is above this fraction of its $A$-norm before.
const NEW_DIRECTION: f64 = 1e-8;

/// $A = K + \sigma M$ applied with $Kx$ summed in compensated arithmetic: for a smooth
/// shape the rows of $Kx$ are small differences of terms of order $K_{ii}|x|$, and the
/// plain sum would lose about $\varepsilon\max_i(K_{ii}/M_{ii})/\lambda$ of them.
pub(crate) struct Shifted<'a> {
    m: &'a CsrMatrix,
    k: &'a CsrMatrix,
    sigma: f64,
}

impl<'a> Shifted<'a> {
    pub(crate) fn new(m: &'a CsrMatrix, k: &'a CsrMatrix, sigma: f64) -> Self {
        Shifted { m, k, sigma }
    }

    /// $Kx$ (compensated).
    fn k_times(&self, x: &[f64]) -> Vec<f64> {
        let n = x.len();
        let (mut hi, mut lo) = (vec![0.0; n], vec![0.0; n]);
        self.k.accumulate_compensated(1.0, x, &mut hi, &mut lo);
        hi.iter_mut().zip(&lo).for_each(|(h, l)| *h += l);
        hi
    }

    /// $Mx$.
    fn m_times(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; x.len()];
        self.m.mul_vec(x, &mut y);
        y
    }

    /// $Ax$.
    fn a_times(&self, x: &[f64]) -> Vec<f64> {
        let mut y = self.k_times(x);
        let mx = self.m_times(x);
        y.iter_mut()
            .zip(&mx)
            .for_each(|(a, b)| *a += self.sigma * b);
        y
    }
}

/// $MR$ for the rigid motions.
fn mass_rigid(m: &CsrMatrix, rigid: &RigidModes) -> DMatrix<f64> {
    crate::rigid::mass_times(m, &rigid.vectors)
}

/// Attachment vectors: the static responses of the elastic structure to unit loads $e_i$
/// at the coordinates `attach`, $x_i \approx K^+(e_i - MRR^Te_i)$, from `solve` (which
/// overwrites its argument $b$ with $A^{-1}b$, $A = K + \sigma M$).
///
/// The load is made M-orthogonal to the rigid motions, so that no rigid response
/// $1/\sigma$ swamps the elastic one, and the Neumann series
/// $K^+ = A^{-1}\sum_j(\sigma MA^{-1})^j$ is summed to three terms: each weighs mode $k$'s
/// share by a further $\sigma/(\lambda_k + \sigma)$, so with $\sigma$ near $\lambda_1$ the
/// modes left out of the basis get their static weight $1/\lambda_k$ to
/// $(\lambda_1/\lambda_k)^3$ (one term alone moved the high-spin modes of a supported rotor
/// by 5e-10 relative; a shift far above $\lambda_1$ left a 30,006-dof sweep 3.8e-4 off at
/// 3000 rad/s).
pub(crate) fn attachment_vectors(
    m: &CsrMatrix,
    rigid: &RigidModes,
    sigma: f64,
    solve: &dyn Fn(&mut [f64]),
    attach: &[usize],
) -> Vec<DVector<f64>> {
    let n = m.dim();
    let r = &rigid.vectors;
    let mr = mass_rigid(m, rigid);
    let mut tmp = vec![0.0; n];
    attach
        .iter()
        .map(|&i| {
            let mut f = DVector::zeros(n);
            f[i] = 1.0;
            // f - M R R^T f (R is M-orthonormal).
            let c = r.row(i).transpose();
            f -= &mr * c;
            let mut term = f;
            solve(term.as_mut_slice());
            let mut x = term.clone();
            for _ in 1..3 {
                m.mul_vec(term.as_slice(), &mut tmp);
                term.as_mut_slice()
                    .iter_mut()
                    .zip(&tmp)
                    .for_each(|(t, v)| *t = sigma * v);
                solve(term.as_mut_slice());
                x += &term;
            }
            x
        })
        .collect()
}

/// The columns of `basis` (modes first, then attachment vectors), made M-orthogonal to the
/// rigid motions and orthonormal in the $A$ inner product, classical Gram-Schmidt twice;
/// a column that adds no direction ([`NEW_DIRECTION`]) is dropped.
fn energy_orthonormal(
    a: &Shifted<'_>,
    rigid: &RigidModes,
    basis: &[DVector<f64>],
) -> Vec<Vec<f64>> {
    let r = &rigid.vectors;
    let mr = mass_rigid(a.m, rigid);
    let mut cols: Vec<Vec<f64>> = Vec::with_capacity(basis.len());
    let mut a_cols: Vec<Vec<f64>> = Vec::with_capacity(basis.len());
    for x in basis {
        let mut v = x.clone();
        for _ in 0..2 {
            let c = mr.transpose() * &v;
            v -= r * c;
        }
        let mut v: Vec<f64> = v.as_slice().to_vec();
        let before = dot(&v, &a.a_times(&v)).sqrt();
        for _ in 0..2 {
            let c: Vec<f64> = a_cols.iter().map(|aw| dot(aw, &v)).collect();
            for (w, cj) in cols.iter().zip(&c) {
                v.iter_mut().zip(w).for_each(|(y, x)| *y -= cj * x);
            }
        }
        let av = a.a_times(&v);
        let after = dot(&v, &av).sqrt();
        if after.is_finite() && after > NEW_DIRECTION * before {
            cols.push(v.iter().map(|x| x / after).collect());
            a_cols.push(av.iter().map(|x| x / after).collect());
        }
    }
    cols
}

/// Rayleigh-Ritz of $K\phi = \lambda M\phi$ on `basis` (module docs): the Ritz pairs,
/// ascending, unit modal mass, M-orthogonal to the rigid motions, numerically massless
/// directions left out. `sigma` is the shift of the energy inner product (positive, at or
/// near the lowest elastic eigenvalue for the best accuracy).
pub(crate) fn rayleigh_ritz(
    m: &CsrMatrix,
    k: &CsrMatrix,
    rigid: &RigidModes,
    sigma: f64,
    basis: &[DVector<f64>],
) -> Result<(Vec<f64>, DMatrix<f64>), StructureError> {
    let n = m.dim();
    let a = Shifted::new(m, k, sigma);
    let w = energy_orthonormal(&a, rigid, basis);
    let q = w.len();
    if q == 0 {
        // Nothing left of the basis (nalgebra's eigen-solver takes no empty matrix).
        return Ok((Vec::new(), DMatrix::zeros(n, 0)));
    }
    let mw: Vec<Vec<f64>> = w.iter().map(|c| a.m_times(c)).collect();
    let s = DMatrix::from_fn(q, q, |i, j| dot(&w[i], &mw[j]));
    let s = (&s + s.transpose()) * 0.5;
    let eig = s.symmetric_eigen();
    let mut idx: Vec<usize> = (0..q).collect();
    idx.sort_by(|&x, &y| eig.eigenvalues[y].total_cmp(&eig.eigenvalues[x]));
    let top = idx.first().map_or(0.0, |&i| eig.eigenvalues[i]);
    let floor = q as f64 * f64::EPSILON * top;
    idx.retain(|&i| eig.eigenvalues[i] > floor);
    let mut pairs: Vec<(f64, Vec<f64>)> = Vec::with_capacity(idx.len());
    for &j in &idx {
        let y = eig.eigenvectors.column(j);
        let mut u = vec![0.0; n];
        for (c, yc) in w.iter().zip(y.iter()) {
            u.iter_mut().zip(c).for_each(|(a, b)| *a += yc * b);
        }
        let mass = dot(&u, &a.m_times(&u));
        let lambda = dot(&u, &a.k_times(&u)) / mass;
        let scale = mass.sqrt();
        u.iter_mut().for_each(|x| *x /= scale);
        pairs.push((lambda, u));
    }
    pairs.sort_by(|x, y| x.0.total_cmp(&y.0));
    if let Some((bad, _)) = pairs.iter().find(|(l, _)| l.is_nan() || *l <= 0.0) {
        return Err(StructureError::Numerical {
            what: "frozen modes".into(),
            reason: format!("an elastic eigenvalue {bad:e} is not positive (a mechanism: the structure is not connected stiffly)"),
        });
    }
    let vectors = DMatrix::from_fn(n, pairs.len(), |r, c| pairs[c].1[r]);
    Ok((pairs.into_iter().map(|(l, _)| l).collect(), vectors))
}
