//! Frozen-rotor modal analysis (eqs. 4.46-4.47, 6.24-6.27, 6.34-6.35).
//!
//! Solves $K\phi = \omega^2 M\phi$ for bending and for torsion by Cholesky reduction,
//! $M = LL^T$, $L^{-1}KL^{-T}y = \omega^2 y$, $\phi = L^{-T}y$, normalised to
//! $\phi^T M\phi = E$ (6.26). The rigid-body modes are not taken from the eigen-solver
//! (which returns them as an arbitrary basis of a numerically near-null space): the
//! exact rigid motions of the [`StructuralModel`] are $M$-orthonormalised (translation,
//! then rotation about the centre of mass, then twist) and given $\omega = 0$; the elastic
//! modes are the remaining eigenvectors with their rigid components projected out, so the
//! Mode Shape Constraint of chapter 3 (eq. 4.52, $L^T\phi = 0$: elastic modes carry no
//! linear or angular momentum) holds to rounding; [`FrozenModes::mode_shape_constraint_residual`]
//! measures it.
//!
//! A massless bending direction (the lumped chain without rotor transverse inertia,
//! [`StructuralModel::massless_bending`]) has no finite frequency: it is eliminated exactly
//! by static condensation before the solve, and the modes are returned in the full
//! coordinates, one fewer than the coordinates.

use nalgebra::{Cholesky, DMatrix, DVector, SymmetricEigen};

use crate::structure::{quad, MatrixPair, StructuralModel};
use crate::FeError;

/// Real modes of one decoupled (bending or torsion) problem.
#[derive(Debug, Clone, PartialEq)]
pub struct RealModes {
    /// $\omega_j^2$ [rad^2/s^2], ascending; the rigid modes first, exactly 0.
    pub eigenvalues: Vec<f64>,
    /// Mass-normalised mode shapes as columns, $\phi^T M\phi = E$.
    pub shapes: DMatrix<f64>,
    /// How many leading columns are rigid-body modes.
    pub rigid: usize,
    /// The eigenvalues the solver returned for the rigid modes, relative to the largest
    /// eigenvalue (a measure of how singular $K$ is numerically).
    pub discarded_relative: Vec<f64>,
}

impl RealModes {
    /// Elastic natural frequencies \[Hz\], ascending.
    pub fn elastic_frequencies_hz(&self) -> Vec<f64> {
        self.eigenvalues[self.rigid..]
            .iter()
            .map(|l| l.max(0.0).sqrt() / std::f64::consts::TAU)
            .collect()
    }
}

/// Frozen-rotor modes of a [`StructuralModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct FrozenModes {
    /// In-plane bending: rigid translation, rigid rotation about the centre of mass, then
    /// the elastic modes.
    pub bending: RealModes,
    /// Torsion: the rigid twist, then the elastic modes.
    pub torsion: RealModes,
    /// Rotor tip slope $\phi_j(\theta_{tip})$ of each bending mode [rad / (kg^{1/2} m)].
    pub tip_slope: Vec<f64>,
    /// Rotor twist $\phi_j(\psi_{tip})$ of each torsion mode.
    pub tip_twist: Vec<f64>,
    /// System moments of inertia $(I_1, I_2, I_3)$ about the centre of mass [kg m^2].
    pub system_inertia_kg_m2: [f64; 3],
    /// The stations $z_k$ \[m\] of [`StructuralModel::stations_m`].
    pub stations_m: Vec<f64>,
    /// `bending_at_stations[(k, j)]`: $u_1$ of bending mode $j$ at station $k$.
    pub bending_at_stations: DMatrix<f64>,
    /// `torsion_at_stations[(k, j)]`: $\psi$ of torsion mode $j$ at station $k$.
    pub torsion_at_stations: DMatrix<f64>,
}

fn m_orthonormalise(mass: &DMatrix<f64>, vectors: &[DVector<f64>]) -> Vec<DVector<f64>> {
    let mut out: Vec<DVector<f64>> = Vec::new();
    for v in vectors {
        let mut w = v.clone();
        for _ in 0..2 {
            for u in &out {
                let c = (u.transpose() * mass * &w)[(0, 0)];
                w -= u * c;
            }
        }
        let n = quad(mass, &w).sqrt();
        out.push(w / n);
    }
    out
}

/// Coordinates of `q` in the condensed `basis` of [`StructuralModel::bending_basis`]:
/// $p_i = q_i - z_i q_j / z_j$ ($i \ne j$), exact for any $q$ in the basis' span.
fn reduced_coordinates(q: &DVector<f64>, z: &DVector<f64>) -> DVector<f64> {
    let j = z.iamax();
    let s = q[j] / z[j];
    DVector::from_iterator(
        q.len() - 1,
        (0..q.len()).filter(|&i| i != j).map(|i| q[i] - z[i] * s),
    )
}

/// Solves the frozen problem of `pair`, first condensing the massless direction `massless`
/// (see [`StructuralModel::bending_basis`]) when there is one; the shapes are returned in
/// the full coordinates, one fewer than the coordinates then.
fn solve_condensed(
    pair: &MatrixPair,
    rigid: &[DVector<f64>],
    which: &'static str,
    massless: Option<(&DVector<f64>, &DMatrix<f64>)>,
) -> Result<RealModes, FeError> {
    let Some((z, basis)) = massless else {
        return solve(pair, rigid, which);
    };
    let reduced = MatrixPair {
        mass: basis.transpose() * &pair.mass * basis,
        stiffness: basis.transpose() * &pair.stiffness * basis,
    };
    let rigid: Vec<DVector<f64>> = rigid.iter().map(|r| reduced_coordinates(r, z)).collect();
    let mut modes = solve(&reduced, &rigid, which)?;
    let mut shapes = basis * &modes.shapes;
    for j in modes.rigid..shapes.ncols() {
        // The sign rule on the full shape.
        let imax = shapes.column(j).iamax();
        if shapes[(imax, j)] < 0.0 {
            shapes.column_mut(j).neg_mut();
        }
    }
    modes.shapes = shapes;
    Ok(modes)
}

fn solve(
    pair: &MatrixPair,
    rigid: &[DVector<f64>],
    which: &'static str,
) -> Result<RealModes, FeError> {
    let n = pair.mass.nrows();
    let chol = Cholesky::new(pair.mass.clone()).ok_or(FeError::SingularMass { which })?;
    let l = chol.l();
    let lk = l
        .solve_lower_triangular(&pair.stiffness)
        .ok_or(FeError::SingularMass { which })?;
    let a = l
        .solve_lower_triangular(&lk.transpose())
        .ok_or(FeError::SingularMass { which })?;
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let lt = l.transpose();
    let r = m_orthonormalise(&pair.mass, rigid);
    let nr = r.len();
    let top = eig.eigenvalues[order[n - 1]].abs().max(f64::MIN_POSITIVE);
    let mut shapes = DMatrix::zeros(n, n);
    let mut eigenvalues = vec![0.0; n];
    for (j, v) in r.iter().enumerate() {
        shapes.set_column(j, v);
    }
    for (j, &k) in order.iter().enumerate().skip(nr) {
        let y = eig.eigenvectors.column(k).into_owned();
        let mut phi = lt
            .solve_upper_triangular(&y)
            .ok_or(FeError::SingularMass { which })?;
        for u in &r {
            let c = (u.transpose() * &pair.mass * &phi)[(0, 0)];
            phi -= u * c;
        }
        let nm = quad(&pair.mass, &phi).sqrt();
        phi /= nm;
        // Sign: largest-magnitude entry of the shape positive (a reproducible choice).
        let imax = phi.iamax();
        if phi[imax] < 0.0 {
            phi = -phi;
        }
        shapes.set_column(j, &phi);
        eigenvalues[j] = eig.eigenvalues[k];
    }
    Ok(RealModes {
        eigenvalues,
        shapes,
        rigid: nr,
        discarded_relative: order[..nr]
            .iter()
            .map(|&k| eig.eigenvalues[k] / top)
            .collect(),
    })
}

/// `map * shapes` over the nonzero entries of `map` only: the station maps are selections
/// (consistent model) or banded (lumped model), so this costs O(stations x modes) instead
/// of a dense O(stations x dofs x modes) product.
fn sparse_product(map: &DMatrix<f64>, shapes: &DMatrix<f64>) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(map.nrows(), shapes.ncols());
    for r in 0..map.nrows() {
        for c in 0..map.ncols() {
            let v = map[(r, c)];
            if v != 0.0 {
                for j in 0..shapes.ncols() {
                    out[(r, j)] += v * shapes[(c, j)];
                }
            }
        }
    }
    out
}

impl FrozenModes {
    /// Solves both frozen problems of `s`.
    pub fn new(s: &StructuralModel) -> Result<Self, FeError> {
        let massless = s.massless_bending();
        let basis = massless.as_ref().map(|_| s.bending_basis());
        let bending = solve_condensed(
            &s.bending,
            &[s.rigid_translation.clone(), s.rigid_rotation.clone()],
            "bending",
            massless.as_ref().zip(basis.as_ref()),
        )?;
        let torsion = solve(&s.torsion, std::slice::from_ref(&s.rigid_twist), "torsion")?;
        let tip_slope = bending
            .shapes
            .row(s.tip_slope_dof)
            .iter()
            .copied()
            .collect();
        let tip_twist = torsion
            .shapes
            .row(s.tip_twist_dof)
            .iter()
            .copied()
            .collect();
        let bending_at_stations = sparse_product(&s.displacement_map, &bending.shapes);
        let torsion_at_stations = sparse_product(&s.twist_map, &torsion.shapes);
        Ok(FrozenModes {
            bending,
            torsion,
            tip_slope,
            tip_twist,
            system_inertia_kg_m2: s.system_inertia_kg_m2(),
            stations_m: s.stations_m.clone(),
            bending_at_stations,
            torsion_at_stations,
        })
    }

    /// The largest $|L^T\phi_j|$ over the elastic modes, where the columns of $L$ are the
    /// momenta $M r$ of the rigid motions $r$ scaled to unit modal mass (eq. 4.52).
    /// Dimensionless (a cosine in the mass metric); zero in exact arithmetic.
    pub fn mode_shape_constraint_residual(&self, s: &StructuralModel) -> f64 {
        let mut worst = 0.0_f64;
        for (modes, pair) in [(&self.bending, &s.bending), (&self.torsion, &s.torsion)] {
            for r in 0..modes.rigid {
                let lr = &pair.mass * modes.shapes.column(r);
                for j in modes.rigid..modes.shapes.ncols() {
                    worst = worst.max((lr.transpose() * modes.shapes.column(j))[(0, 0)].abs());
                }
            }
        }
        worst
    }
}
