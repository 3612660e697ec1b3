//! Rigid-body motions from geometry and mass, never from an eigenvalue cutoff.
//!
//! Free-free: the three translations ($u = e_j$, $\theta = 0$) and the three rotations
//! about the origin ($u = e_j \times x$, $\theta = e_j$) at every mesh point, gimbal angles
//! zero; $K$ annihilates them exactly because every element's shape functions contain the
//! rigid motions. With supports, the rigid motions that survive are the intersection of
//! that 6-D space with the constraints: the null space of the small matrix $C$ (one row
//! per fixed dof, six columns), found by its SVD. A free gimbal ($k_g = 0$) adds its angle
//! as a rigid coordinate. The basis is M-orthonormalised (translations first, so the
//! rotations become rotations about the centre of mass).

use nalgebra::{DMatrix, DVector};

use crate::assembly::{AssembledSystem, Coordinate};
use crate::model::{cross, StructureModel};

/// The rigid-body motions of an assembled structure.
#[derive(Debug, Clone)]
pub struct RigidModes {
    /// M-orthonormal columns ($R^T M R = 1$), one per rigid motion.
    pub vectors: DMatrix<f64>,
    /// How many of them move rotations or gimbal angles (the rest are pure translations).
    pub rotational: usize,
}

/// M-orthonormalises the columns of `v` in order (modified Gram-Schmidt, twice), dropping
/// none: the columns are independent by construction.
pub(crate) fn m_orthonormalise(m: &crate::CsrMatrix, v: &mut DMatrix<f64>) {
    let (n, k) = v.shape();
    // M times each finished column, so that every projection is one dot product.
    let mut mv: Vec<Vec<f64>> = Vec::with_capacity(k);
    let mut mb = vec![0.0; n];
    for j in 0..k {
        let (done, rest) = v.as_mut_slice().split_at_mut(j * n);
        let col = &mut rest[..n];
        for _ in 0..2 {
            for i in 0..j {
                let a = &done[i * n..(i + 1) * n];
                let c: f64 = mv[i].iter().zip(col.iter()).map(|(x, y)| x * y).sum();
                for (y, x) in col.iter_mut().zip(a) {
                    *y -= c * x;
                }
            }
        }
        m.mul_vec(col, &mut mb);
        let nrm = mb
            .iter()
            .zip(col.iter())
            .map(|(x, y)| x * y)
            .sum::<f64>()
            .sqrt();
        col.iter_mut().for_each(|x| *x /= nrm);
        mv.push(mb.iter().map(|x| x / nrm).collect());
    }
}

impl RigidModes {
    /// The rigid motions of `sys` (assembled from `model`).
    pub fn new(model: &StructureModel, sys: &AssembledSystem) -> Self {
        let n = sys.dim();
        let npts = sys.points.len();
        // The six rigid motions on every mesh-point dof (fixed ones included).
        let full = |p: usize, k: usize, j: usize| -> f64 {
            let x = sys.points[p].position_m;
            let mut e = [0.0; 3];
            if j < 3 {
                e[j] = 1.0;
                if k < 3 {
                    e[k]
                } else {
                    0.0
                }
            } else {
                e[j - 3] = 1.0;
                if k < 3 {
                    cross(e, x)[k]
                } else {
                    e[k - 3]
                }
            }
        };
        let extent = sys
            .points
            .iter()
            .flat_map(|p| p.position_m)
            .fold(0.0f64, |a, x| a.max(x.abs()))
            .max(1.0);
        // Constraint rows (rotation columns scaled by 1/extent to balance the SVD).
        let mut rows = Vec::new();
        for s in model.supports() {
            for k in 0..6 {
                if s.fixed[k] {
                    rows.push(
                        (0..6)
                            .map(|j| full(s.node, k, j) / if j < 3 { 1.0 } else { extent })
                            .collect::<Vec<_>>(),
                    );
                }
            }
        }
        let combos: DMatrix<f64> = if rows.is_empty() {
            DMatrix::identity(6, 6)
        } else {
            let c = DMatrix::from_fn(rows.len(), 6, |r, j| rows[r][j]);
            let ctc = c.transpose() * &c;
            let eig = ctc.symmetric_eigen();
            let top = eig.eigenvalues.iter().fold(0.0f64, |a, &x| a.max(x));
            let keep: Vec<usize> = (0..6)
                .filter(|&i| eig.eigenvalues[i] <= 1e-20 * top)
                .collect();
            DMatrix::from_fn(6, keep.len(), |j, c| {
                eig.eigenvectors[(j, keep[c])] / if j < 3 { 1.0 } else { extent }
            })
        };
        // Translations first: split the surviving space into pure translations (null space of
        // its rotation rows) and the rest.
        let k6 = combos.ncols();
        if k6 == 0 {
            return Self::finish(model, sys, Vec::new(), 0);
        }
        let rot = DMatrix::from_fn(3, k6, |r, c| combos[(3 + r, c)]);
        let eig = (rot.transpose() * &rot).symmetric_eigen();
        let top = eig.eigenvalues.iter().fold(0.0f64, |a, &x| a.max(x));
        let mut order: Vec<usize> = (0..k6).collect();
        order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
        let mut trans_cols = 0;
        let mut basis = Vec::new();
        for i in order {
            if eig.eigenvalues[i] <= 1e-20 * top.max(f64::MIN_POSITIVE) || top == 0.0 {
                trans_cols += 1;
            }
            basis.push(&combos * eig.eigenvectors.column(i));
        }
        let mut cols: Vec<DVector<f64>> = Vec::new();
        for c in basis {
            let mut v = DVector::zeros(n);
            for p in 0..npts {
                for k in 0..6 {
                    if let Some(i) = sys.index[p][k] {
                        v[i] = (0..6).map(|j| full(p, k, j) * c[j]).sum();
                    }
                }
            }
            cols.push(v);
        }
        Self::finish(model, sys, cols, trans_cols)
    }

    fn finish(
        model: &StructureModel,
        sys: &AssembledSystem,
        mut cols: Vec<DVector<f64>>,
        trans_cols: usize,
    ) -> Self {
        let n = sys.dim();
        for (ci, c) in model.cmgs().iter().enumerate() {
            if c.gimbal_stiffness_n_m_rad == 0.0 {
                let mut v = DVector::zeros(n);
                v[sys.gimbal_index[ci]] = 1.0;
                cols.push(v);
            }
        }
        let k = cols.len();
        let mut vectors = DMatrix::from_fn(n, k, |r, c| cols[c][r]);
        m_orthonormalise(&sys.mass, &mut vectors);
        debug_assert!(
            sys.coordinates
                .iter()
                .filter(|c| matches!(c, Coordinate::Gimbal { .. }))
                .count()
                == model.cmgs().len()
        );
        RigidModes {
            vectors,
            rotational: k - trans_cols,
        }
    }

    /// Number of rigid motions.
    pub fn count(&self) -> usize {
        self.vectors.ncols()
    }
}
