//! Rigid-body motions from geometry and mass, never from an eigenvalue cutoff.
//!
//! Free-free: the three translations ($u = e_j$, $\theta = 0$) and the three rotations
//! about the origin ($u = e_j \times x$, $\theta = e_j$) at every mesh point, gimbal angles
//! zero; $K$ annihilates them exactly because every element's shape functions contain the
//! rigid motions. With supports, the rigid motions that survive are the intersection of
//! that 6-D space with the constraints: the null space of the small matrix $C$ (one row
//! per fixed dof, six columns, entries of order one; see [`surviving_motions`]). A free gimbal ($k_g = 0$) adds its angle
//! as a rigid coordinate. The basis is M-orthonormalised (translations first, so the
//! rotations become rotations about the centre of mass).

use nalgebra::{DMatrix, DVector};

use crate::assembly::{AssembledSystem, Coordinate};
use crate::geometry::cross;
use crate::model::StructureModel;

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

/// Tolerance of the geometric rank decisions on the supports' constraint matrix: an
/// eigenvalue of $C^TC$ (rows of order one) at or below `1e-14` times the number of
/// rows is zero. The exact method's rigid basis uses the same matrix and rule, so both
/// methods find the same rigid motions.
const CONSTRAINT_RANK_TOLERANCE: f64 = 1e-14;

/// The rigid motions the supports leave free, as columns $(t, \theta)$ (translation and
/// small rotation about the origin, the parameters of [`RigidModes::new`]'s motions), the
/// pure translations first, and how many of them are pure translations.
///
/// With the model nodes' centroid $x_0$ and their largest distance $\ell$ from it, a motion
/// is $u = t_0 + \phi\times d$, $r = \phi/\ell$ with $d = (x - x_0)/\ell$, so every entry of
/// the constraint matrix $C$ (a row $e_k^T(1, -\[d\]_\times)$ per fixed translation, $e_k^T(0, 1)$
/// per fixed rotation) is of order one whatever the units and the placement. The free
/// motions are the null space of $C^TC$ ([`CONSTRAINT_RANK_TOLERANCE`]); their rotation
/// parts $\Phi$ split them into pure translations (the null space of $\Phi^T\Phi$, same
/// tolerance) and the rest. A structure without supports keeps all six unit motions.
fn surviving_motions(model: &StructureModel, sys: &AssembledSystem) -> (DMatrix<f64>, usize) {
    if model.supports().is_empty() {
        return (DMatrix::identity(6, 6), 3);
    }
    let nodes = model.nodes().len().max(1);
    let mut x0 = [0.0; 3];
    for p in sys.points.iter().take(nodes) {
        for k in 0..3 {
            x0[k] += p.position_m[k] / nodes as f64;
        }
    }
    let ell = sys
        .points
        .iter()
        .take(nodes)
        .map(|p| {
            let d = [0, 1, 2].map(|k| p.position_m[k] - x0[k]);
            (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
        })
        .fold(0.0f64, f64::max);
    let ell = if ell > 0.0 { ell } else { 1.0 };
    let mut rows: Vec<[f64; 6]> = Vec::new();
    for s in model.supports() {
        let x = sys.points[s.node].position_m;
        let d = [0, 1, 2].map(|k| (x[k] - x0[k]) / ell);
        for k in 0..6 {
            if !s.fixed[k] {
                continue;
            }
            let mut row = [0.0; 6];
            if k < 3 {
                row[k] = 1.0;
                // (phi x d)_k = -([d]x phi)_k: the row of -[d]x.
                for j in 0..3 {
                    let mut e = [0.0; 3];
                    e[j] = 1.0;
                    row[3 + j] = cross(e, d)[k];
                }
            } else {
                row[k] = 1.0;
            }
            rows.push(row);
        }
    }
    let tol = CONSTRAINT_RANK_TOLERANCE * rows.len() as f64;
    let c = DMatrix::from_fn(rows.len(), 6, |r, j| rows[r][j]);
    let eig = (c.transpose() * &c).symmetric_eigen();
    let null: Vec<usize> = (0..6).filter(|&i| eig.eigenvalues[i] <= tol).collect();
    let z = DMatrix::from_fn(6, null.len(), |j, c| eig.eigenvectors[(j, null[c])]);
    if z.ncols() == 0 {
        return (z, 0);
    }
    // Pure translations first: the null space of the rotation parts.
    let phi = z.rows(3, 3).into_owned();
    let split = (phi.transpose() * &phi).symmetric_eigen();
    let mut order: Vec<usize> = (0..z.ncols()).collect();
    order.sort_by(|&a, &b| split.eigenvalues[a].total_cmp(&split.eigenvalues[b]));
    let translations = order
        .iter()
        .filter(|&&i| split.eigenvalues[i] <= CONSTRAINT_RANK_TOLERANCE)
        .count();
    // Back to (t, theta) about the origin: theta = phi / ell, t = t0 - theta x x0.
    let combos = DMatrix::from_fn(6, z.ncols(), |j, c| {
        let v = &z * split.eigenvectors.column(order[c]);
        let theta = [v[3] / ell, v[4] / ell, v[5] / ell];
        if j < 3 {
            v[j] - cross(theta, x0)[j]
        } else {
            theta[j - 3]
        }
    });
    (combos, translations)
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
        let (combos, trans_cols) = surviving_motions(model, sys);
        let k6 = combos.ncols();
        if k6 == 0 {
            return Self::finish(model, sys, Vec::new(), 0);
        }
        let basis: Vec<DVector<f64>> = (0..k6).map(|c| combos.column(c).into_owned()).collect();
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

/// The rigid motions of a free structure (no supports) in physical units: the frame of the
/// Tisserand (mean) axes, linearised.
///
/// Columns of [`MeanAxes::motions`] $R_g$: the unit translations along $x, y, z$ (\[m\]),
/// the unit small rotations about $x, y, z$ through the centre of mass (\[rad\]: $u = e_j
/// \times (x - x_c)$, $\theta = e_j$ at every mesh point, gimbal angles zero), then one unit
/// angle per free gimbal ($k_g = 0$, CMG order), the same space as [`RigidModes`] spans.
/// The frame coordinates of a displacement $q$ are $a = (R_g^TMR_g)^{-1}R_g^TMq$
/// ([`MeanAxes::coordinates`]): the displacement less $R_ga$ has no linear momentum and no
/// angular momentum about the centre of mass (first order), which is the Tisserand
/// constraint; a rigid motion $q = R_ga$ gives back $a$ exactly. Built from the mesh
/// points' positions and the assembled mass only, never from an eigenvalue.
#[derive(Debug, Clone)]
pub struct MeanAxes {
    /// $R_g$ ($n\times(6 + $ free gimbals$)$).
    pub motions: DMatrix<f64>,
    /// Centre of mass \[m\].
    pub centre_of_mass_m: [f64; 3],
    /// Total mass \[kg\] (the translation block of $R_g^TMR_g$).
    pub mass_kg: f64,
    /// Inertia about the centre of mass \[kg m^2\] (the rotation block of $R_g^TMR_g$:
    /// members, rigid bodies, rotors and CMGs with their gimbals held).
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// The CMGs whose gimbal angle is a rigid coordinate (indices into
    /// [`StructureModel::cmgs`]), in column order after the six motions.
    pub free_gimbals: Vec<usize>,
    /// $R_g^TMR_g$.
    gram: DMatrix<f64>,
}

/// The six unit rigid motions about `centre` on the coordinates of `sys`.
pub(crate) fn unit_motions(sys: &AssembledSystem, centre: [f64; 3]) -> DMatrix<f64> {
    let mut b = DMatrix::zeros(sys.dim(), 6);
    for (i, c) in sys.coordinates.iter().enumerate() {
        if let Coordinate::Node { point, dof } = *c {
            let p = sys.points[point].position_m;
            let x = [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]];
            let k = dof.index();
            for j in 0..3 {
                let mut e = [0.0; 3];
                e[j] = 1.0;
                if k < 3 {
                    b[(i, j)] = e[k];
                    b[(i, 3 + j)] = cross(e, x)[k];
                } else {
                    b[(i, 3 + j)] = e[k - 3];
                }
            }
        }
    }
    b
}

/// The six unit rigid motions of `sys` about its centre of mass, and the centre \[m\]
/// (the origin when the structure has no free translation, e.g. no mass off its supports).
pub(crate) fn motions_about_centre(sys: &AssembledSystem) -> (DMatrix<f64>, [f64; 3]) {
    let b0 = unit_motions(sys, [0.0; 3]);
    let g0 = b0.transpose() * mass_times(&sys.mass, &b0);
    let m = g0[(0, 0)];
    let centre = if m > 0.0 && g0[(1, 1)] > 0.0 && g0[(2, 2)] > 0.0 {
        // Rotation j against translation k: sum m_p (e_j x x_p) . e_k = m [x_c]x_{jk}.
        let s = g0.view((3, 0), (3, 3)) / m;
        [s[(2, 1)], s[(0, 2)], s[(1, 0)]]
    } else {
        [0.0; 3]
    };
    (unit_motions(sys, centre), centre)
}

/// $MB$ for the columns of `b`.
pub(crate) fn mass_times(m: &crate::CsrMatrix, b: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(b.nrows(), b.ncols());
    let mut y = vec![0.0; b.nrows()];
    for j in 0..b.ncols() {
        m.mul_vec(b.column(j).as_slice(), &mut y);
        out.column_mut(j).copy_from_slice(&y);
    }
    out
}

impl MeanAxes {
    /// The mean axes of `sys` (assembled from `model`); `None` when the model has supports
    /// (its rigid motions, if any survive, are not those of a free body).
    pub fn new(model: &StructureModel, sys: &AssembledSystem) -> Option<Self> {
        if !model.supports().is_empty() {
            return None;
        }
        let (six, centre) = motions_about_centre(sys);
        let free_gimbals: Vec<usize> = model
            .cmgs()
            .iter()
            .enumerate()
            .filter(|(_, c)| c.gimbal_stiffness_n_m_rad == 0.0)
            .map(|(i, _)| i)
            .collect();
        let mut motions = DMatrix::zeros(sys.dim(), 6 + free_gimbals.len());
        motions.columns_mut(0, 6).copy_from(&six);
        for (k, &c) in free_gimbals.iter().enumerate() {
            motions[(sys.gimbal_index[c], 6 + k)] = 1.0;
        }
        let gram = motions.transpose() * mass_times(&sys.mass, &motions);
        let gram = (&gram + gram.transpose()) * 0.5;
        let inertia_kg_m2 = [0, 1, 2].map(|r| [0, 1, 2].map(|c| gram[(3 + r, 3 + c)]));
        Some(MeanAxes {
            motions,
            centre_of_mass_m: centre,
            mass_kg: gram[(0, 0)],
            inertia_kg_m2,
            free_gimbals,
            gram,
        })
    }

    /// Number of frame coordinates ($6 +$ free gimbals).
    pub fn count(&self) -> usize {
        self.motions.ncols()
    }

    /// $R_g^TMR_g$: the rigid-body mass matrix of the structure in these coordinates.
    pub fn gram(&self) -> &DMatrix<f64> {
        &self.gram
    }

    /// The frame coordinates $(R_g^TMR_g)^{-1}R_g^TMq$ of each column $q$ of `q` (one
    /// column of the result per column of `q`); `mass` is the assembled $M$. `None` if
    /// $R_g^TMR_g$ is not positive definite (no mass off a line).
    pub fn coordinates(&self, mass: &crate::CsrMatrix, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let rhs = self.motions.transpose() * mass_times(mass, q);
        Some(self.gram.clone().cholesky()?.solve(&rhs))
    }
}
