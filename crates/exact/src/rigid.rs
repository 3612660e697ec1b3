//! Rigid motions from geometry, and the inertia of the dynamic matrix at $\omega \to 0^+$.
//!
//! The static stiffness of a connected frame vanishes exactly on the rigid motions
//! compatible with the supports, $u_j = t + \theta\times(x_j - x_0)$, $r_j = \theta$. Their
//! basis $R$ is built from the joint positions and the fixed degrees of freedom (a null
//! space of a small matrix of geometry, never an eigenvalue cutoff of the stiffness).
//!
//! # The count at $0^+$
//!
//! With $P$ the remaining coordinates, the Schur complement of the dynamic matrix on the
//! rigid block is, as $\omega \to 0^+$ (with $K_{PP}$ positive definite and
//! $iG$ Hermitian),
//! $$S(\omega) = -\omega^2\left(M_{RR} + G_{RP}K_{PP}^{-1}G_{RP}^T\right) + i\omega\,G_{RR}
//!   \;+\; O(\omega^3),$$
//! where $M_{RR}$ is the rigid-body mass matrix of the whole frame (members included) and
//! $G_{RR} = \Theta^T(-\[h\]_\times)\Theta$ with $h = \sum I_S\Omega\,a$ the rotors' total
//! relative angular momentum and $\Theta$ the rotation part of $R$. $S/\omega$ tends to the
//! Hermitian $iG_{RR}$, whose nonzero eigenvalues come in $\pm$ pairs ($2r$ of them); on its
//! null space the positive definite mass term makes the remaining $n_R - 2r$ eigenvalues
//! negative. Hence (Sylvester, the rest of the matrix being positive definite)
//! $$s\{D(0^+)\} = n_R - r,$$
//! with $r = 1$ if the allowed rigid rotations span a plane or all of space and $h$ couples
//! them ($h \ne 0$; in the plane case $h\cdot n \ne 0$, $n$ the plane's normal), else
//! $r = 0$. The gyroscopic pair is the rigid nutation branch: at $h = 0$ (or $h \perp$ the
//! plane) it sits at $0$ Hz and is listed there, so the listed count is
//! $N(\omega) = J_0 + s\{D(\omega)\} - s\{D(0^+)\} + z_0$, $z_0 = r_{\rm generic} - r$ the
//! number of listed zero frequencies. The other rigid motions (translations, the rotation
//! about $h$) are never listed. Free-free: $n_R = 6$ and $s\{D(0^+)\} - z_0 = 5$ at every
//! spin.

use nalgebra::{DMatrix, Matrix3, Matrix6, SymmetricEigen};

use crate::frame::{dot, norm, Frame};

/// The rigid-motion basis over the free degrees of freedom and the count at $0^+$.
#[derive(Debug, Clone)]
pub(crate) struct RigidBasis {
    /// $R$, $n_{free}\times n_R$, column-major.
    pub r: Vec<f64>,
    /// Number of rigid motions.
    pub n_r: usize,
    /// Free-dof indices other than the reference coordinates (where $R$ is inverted),
    /// ascending.
    pub others: Vec<usize>,
    /// Dimension of the allowed rigid rotations, and the normal of their plane if 2.
    pub rot_dim: usize,
    pub rot_normal: [f64; 3],
}

/// Signed counts at $0^+$: $s\{D(0^+)\}$ and the number of listed zero frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ZeroFrequencyRule {
    /// Number of rigid motions compatible with the supports.
    pub rigid_motions: usize,
    /// Negative eigenvalues of the dynamic matrix as $\omega \to 0^+$.
    pub negative_at_zero: usize,
    /// Frequencies listed at exactly 0 Hz (the nutation branch at zero coupling).
    pub listed_zeros: usize,
}

fn skew(c: &[f64; 3]) -> Matrix3<f64> {
    Matrix3::new(0.0, -c[2], c[1], c[2], 0.0, -c[0], -c[1], c[0], 0.0)
}

impl RigidBasis {
    /// Builds the basis for `frame` with free-dof map `dof` (6 per joint).
    pub(crate) fn new(frame: &Frame, dof: &[Option<usize>], n_free: usize) -> Self {
        let nj = frame.joints.len();
        let mut x0 = [0.0; 3];
        for j in &frame.joints {
            for k in 0..3 {
                x0[k] += j.position_m[k] / nj as f64;
            }
        }
        let mut ell: f64 = 0.0;
        for j in &frame.joints {
            ell = ell.max(norm(&[
                j.position_m[0] - x0[0],
                j.position_m[1] - x0[1],
                j.position_m[2] - x0[2],
            ]));
        }
        if ell == 0.0 {
            ell = 1.0;
        }
        // Rigid map of joint j: (t, theta * ell) -> (u, r).
        let block = |j: usize| -> Matrix6<f64> {
            let p = frame.joints[j].position_m;
            let d = [
                (p[0] - x0[0]) / ell,
                (p[1] - x0[1]) / ell,
                (p[2] - x0[2]) / ell,
            ];
            let mut b = Matrix6::zeros();
            b.fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&Matrix3::identity());
            b.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(&d)));
            b.fixed_view_mut::<3, 3>(3, 3)
                .copy_from(&(Matrix3::identity() / ell));
            b
        };
        let mut fixed_rows: Vec<[f64; 6]> = Vec::new();
        for j in 0..nj {
            let b = block(j);
            for d in 0..6 {
                if dof[6 * j + d].is_none() {
                    let mut row = [0.0; 6];
                    for c in 0..6 {
                        // rotation rows scaled back to O(1)
                        row[c] = b[(d, c)] * if d >= 3 { ell } else { 1.0 };
                    }
                    fixed_rows.push(row);
                }
            }
        }
        // Null space of the constraint rows, from the eigenvectors of C^T C.
        let null: Vec<[f64; 6]> = if fixed_rows.is_empty() {
            (0..6)
                .map(|c| {
                    let mut e = [0.0; 6];
                    e[c] = 1.0;
                    e
                })
                .collect()
        } else {
            let c = DMatrix::from_fn(fixed_rows.len(), 6, |i, j| fixed_rows[i][j]);
            let ctc = c.transpose() * &c;
            let eig = SymmetricEigen::new(ctc);
            (0..6)
                .filter(|&i| eig.eigenvalues[i] <= 1e-14 * fixed_rows.len() as f64)
                .map(|i| {
                    let v = eig.eigenvectors.column(i);
                    [v[0], v[1], v[2], v[3], v[4], v[5]]
                })
                .collect()
        };
        let n_r = null.len();
        let mut r = vec![0.0; n_free * n_r];
        for j in 0..nj {
            let b = block(j);
            for d in 0..6 {
                if let Some(i) = dof[6 * j + d] {
                    for (c, nv) in null.iter().enumerate() {
                        let mut acc = 0.0;
                        for k in 0..6 {
                            acc += b[(d, k)] * nv[k];
                        }
                        r[i + c * n_free] = acc;
                    }
                }
            }
        }
        // Dimension of the rotation space (rows of Theta * ell are O(1)).
        let (rot_dim, rot_normal) = if n_r == 0 {
            (0, [0.0; 3])
        } else {
            let th = DMatrix::from_fn(3, n_r, |i, c| null[c][3 + i]);
            let tt = &th * th.transpose();
            let eig = SymmetricEigen::new(tt);
            let dim = (0..3).filter(|&i| eig.eigenvalues[i] > 1e-14).count();
            let mut normal = [0.0; 3];
            if dim == 2 {
                let i = (0..3)
                    .min_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]))
                    .unwrap_or(0);
                let v = eig.eigenvectors.column(i);
                normal = [v[0], v[1], v[2]];
            }
            (dim, normal)
        };
        // Reference coordinates: complete pivoting on R.
        let mut work = r.clone();
        let mut pivots = Vec::with_capacity(n_r);
        let mut used_cols = vec![false; n_r];
        for _ in 0..n_r {
            let (mut bi, mut bc, mut bv) = (0, 0, -1.0);
            for c in (0..n_r).filter(|&c| !used_cols[c]) {
                for i in 0..n_free {
                    let v = work[i + c * n_free].abs();
                    if v > bv && !pivots.contains(&i) {
                        (bi, bc, bv) = (i, c, v);
                    }
                }
            }
            pivots.push(bi);
            used_cols[bc] = true;
            let p = work[bi + bc * n_free];
            for c in (0..n_r).filter(|&c| !used_cols[c]) {
                let f = work[bi + c * n_free] / p;
                for i in 0..n_free {
                    work[i + c * n_free] -= f * work[i + bc * n_free];
                }
            }
        }
        let others = (0..n_free).filter(|i| !pivots.contains(i)).collect();
        RigidBasis {
            r,
            n_r,
            others,
            rot_dim,
            rot_normal,
        }
    }

    /// The count rule at $0^+$ for total rotor momentum `h`.
    pub(crate) fn rule(&self, h: &[f64; 3]) -> ZeroFrequencyRule {
        let generic = usize::from(self.rot_dim >= 2);
        let coupled = norm(h) > 0.0
            && match self.rot_dim {
                3 => true,
                2 => dot(h, &self.rot_normal).abs() > 1e-12 * norm(h),
                _ => false,
            };
        let r = usize::from(coupled);
        ZeroFrequencyRule {
            rigid_motions: self.n_r,
            negative_at_zero: self.n_r - r,
            listed_zeros: generic - r,
        }
    }
}

/// $\[c\]_\times$ as rows: $\[c\]_\times v = c \times v$.
pub(crate) fn skew_rows(c: &[f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -c[2], c[1]], [c[2], 0.0, -c[0]], [-c[1], c[0], 0.0]]
}
