//! The frozen-rotor modal model with the rigid-body motions deflated exactly.
//!
//! $q = R\rho + \Phi\eta$: $R$ holds the rigid motions of the system (from geometry),
//! M-orthonormalised by Gram-Schmidt, $R = R_gT$ with $R_g$ the given motions and $T$ upper
//! triangular (a reduction done elsewhere brings its own $R$ and the exact $T$ of
//! [`rigid_scale_of`]), so the physical rigid amplitudes are $a = T\rho$: metres and
//! radians, the Tisserand frame coordinates of eq. 4.54 when $R_g$ are unit translations
//! and rotations about the centre of mass (a free structure's, [`crate::structure`]); $\Phi$ the unit-modal-mass elastic modes, $\Phi^TMR = 0$ (the
//! mode-shape constraint, eq. 4.52), $\Phi^TK\Phi = \Lambda$. The elastic modes come from a
//! dense Cholesky-reduced symmetric eigen-solve of which the $n_r$ lowest vectors are
//! replaced by $R$ (their number is known from geometry, never from a cutoff) and the rest
//! have their rigid components projected out.
//!
//! In these coordinates, with $B(\Omega) = C + \sum_r\Omega_r\hat G_r$ ($C$ the diagonal of
//! [`crate::damping`], $\hat G_r = [R\ \Phi]^TG_r[R\ \Phi]$), the equations are
//! $\ddot\rho + B_{RR}\dot\rho + B_{Re}\dot\eta = R^Tf$,
//! $\ddot\eta + B_{eR}\dot\rho + B_{ee}\dot\eta + \Lambda\eta = \Phi^Tf$.
//!
//! # Static correction of the truncated modes
//!
//! The elastic flexibility $F_e = \sum_{all\ j}\phi_j\phi_j^T/\lambda_j$ applied to a load is
//! $x = (K + MRR^TM)^{-1}(f - MRR^Tf)$ (the shifted matrix is positive definite, and the
//! inertia-relief load has no rigid part, so $x$ has none either). The residual of the
//! modes not kept is $F_ef - \Phi\Lambda^{-1}\Phi^Tf$ ([`ModalModel::residual_response`]).
//! A dense reduction ([`ModalModel::new`]) knows every mode and sums the modes not kept
//! directly instead (no subtraction, so no cancellation when kept eigenvalues are tiny);
//! with every mode kept there is no residual.

use nalgebra::{Cholesky, DMatrix, DVector, SymmetricEigen};
use num_complex::Complex64;

use crate::system::LinearGyroscopicSystem;
use crate::ResponseError;

/// The reduced model.
#[derive(Debug, Clone)]
pub struct ModalModel {
    /// The system it reduces.
    pub system: LinearGyroscopicSystem,
    /// $R$, M-orthonormal rigid motions ($n\times n_r$).
    pub rigid_basis: DMatrix<f64>,
    /// $T$ with $a = T\rho$ the physical rigid amplitudes.
    pub rigid_scale: DMatrix<f64>,
    /// Kept elastic modes $\Phi$ ($n\times n_e$), ascending.
    pub shapes: DMatrix<f64>,
    /// Their $\lambda_j = \omega_j^2$ \[rad^2/s^2\].
    pub eigenvalues: Vec<f64>,
    /// Per rotor, $\hat G_r$ ($m\times m$, $m = n_r + n_e$), rigid coordinates first.
    pub gyroscopic: Vec<DMatrix<f64>>,
    /// Diagonal modal damping $c$ ($m$).
    pub damping: Vec<f64>,
    all_modes: Option<(DMatrix<f64>, Vec<f64>)>,
    flexibility: Option<Flexibility>,
}

/// How the elastic flexibility $F_e$ is applied to a load.
#[derive(Debug, Clone)]
pub enum Flexibility {
    /// Dense Cholesky factor of $K + MRR^TM$.
    Dense(Cholesky<f64, nalgebra::Dyn>),
    /// Inertia relief on a sparse model: $K$ with the coordinates `fixed` held (a
    /// statically determinate set, one per rigid motion, chosen so that the rigid motions
    /// restricted to them are independent) is positive definite; for a load $g$ with
    /// $R^Tg = 0$ its solution solves $Kx = g$ (the reactions vanish by equilibrium) and
    /// $x - RR^TMx$ is $F_eg$.
    InertiaRelief {
        /// Sparse $LDL^T$ factor of $K$ with the held coordinates replaced by unit rows.
        factor: gyrobeam_structure::SparseLdlt,
        /// The sparse mass matrix.
        mass: gyrobeam_structure::CsrMatrix,
        /// The held coordinates.
        fixed: Vec<usize>,
    },
    /// The modes not kept themselves (a dense reduction knows every mode): the residual is
    /// $\sum_{j\ not\ kept}\phi_j\phi_j^Tf/\lambda_j$ directly, with no cancellation
    /// between $F_ef$ and the kept modes' part (which loses every digit when a kept
    /// family's eigenvalues are tiny: $1/\lambda$ of a torsion of GJ 1e-12 N m^2).
    Truncated {
        /// M-orthonormal shapes of the modes not kept.
        shapes: DMatrix<f64>,
        /// Their eigenvalues $\lambda_j = \omega_j^2$ [rad^2/s^2].
        eigenvalues: Vec<f64>,
    },
}

fn m_dot(m: &DMatrix<f64>, a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    (a.transpose() * m * b)[(0, 0)]
}

/// Gram-Schmidt in the $M$ inner product (twice): returns $R$ and $T$ with $R = R_gT$.
fn m_orthonormalise(
    mass: &DMatrix<f64>,
    given: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, DMatrix<f64>), ResponseError> {
    let (n, k) = given.shape();
    let mut r = DMatrix::zeros(n, k);
    // coefficients: r_j = sum_i given_i * tinv... track T directly: r_j = given * t_j.
    let mut t = DMatrix::<f64>::zeros(k, k);
    for j in 0..k {
        let mut w = given.column(j).into_owned();
        let mut tj = DVector::zeros(k);
        tj[j] = 1.0;
        for _ in 0..2 {
            for i in 0..j {
                let ri = r.column(i).into_owned();
                let c = m_dot(mass, &ri, &w);
                w -= &ri * c;
                tj -= t.column(i) * c;
            }
        }
        let nrm = m_dot(mass, &w, &w).sqrt();
        if nrm.is_nan() || nrm <= 0.0 {
            return Err(ResponseError::NotRigid {
                index: j,
                residual: f64::NAN,
            });
        }
        r.set_column(j, &(w / nrm));
        t.set_column(j, &(tj / nrm));
    }
    // r = given * t: physical amplitudes a = t * rho.
    Ok((r, t))
}

/// $T$ with $R = R_gT$, for M-orthonormal rigid motions `rigid` $R$ that span the system's
/// rigid motions $R_g$ ([`LinearGyroscopicSystem::rigid_motions`], physical units):
/// $T = (R_g^TMR_g)^{-1}R_g^TMR$, so that the physical amplitudes are $a = T\rho$ (for a
/// free structure the Tisserand frame coordinates). Exact: $R$ lies in the span of $R_g$
/// (checked, `NotRigid` with the column and its relative residual otherwise). When $R$
/// is $R_g$ itself $T$ is the identity. Uses $M$ as stored (no dense copy of a sparse $M$).
pub fn rigid_scale_of(
    system: &LinearGyroscopicSystem,
    rigid: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ResponseError> {
    let given = system.rigid_motions();
    let k = rigid.ncols();
    if given.shape() != rigid.shape() {
        return Err(ResponseError::DimensionMismatch {
            what: "rigid motions".into(),
            expected: given.ncols(),
            got: k,
        });
    }
    if given == rigid {
        return Ok(DMatrix::identity(k, k));
    }
    let mg = system.mass_matrix().mul_mat(given);
    let gram = given.transpose() * &mg;
    let gram = (&gram + gram.transpose()) * 0.5;
    let t = Cholesky::new(gram)
        .ok_or(ResponseError::SingularMass)?
        .solve(&(mg.transpose() * rigid));
    let back = given * &t;
    for j in 0..k {
        let col = rigid.column(j);
        let residual = (back.column(j) - col).amax() / col.amax().max(f64::MIN_POSITIVE);
        if residual.is_nan() || residual > 1e-8 {
            return Err(ResponseError::NotRigid { index: j, residual });
        }
    }
    Ok(t)
}

/// Refuses `keep` elastic modes above the `dofs - rigid` a model has.
pub(crate) fn check_mode_count(
    keep: Option<usize>,
    dofs: usize,
    rigid: usize,
) -> Result<(), ResponseError> {
    let available = dofs.saturating_sub(rigid);
    match keep {
        Some(requested) if requested > available => Err(ResponseError::TooManyModes {
            requested,
            available,
            dofs,
            rigid,
        }),
        _ => Ok(()),
    }
}

impl ModalModel {
    /// Dense frozen-mode reduction keeping the lowest `keep` elastic modes (all if `None`).
    pub fn new(
        system: &LinearGyroscopicSystem,
        keep: Option<usize>,
    ) -> Result<Self, ResponseError> {
        system.damping.validate("damping")?;
        let mass = system.mass();
        let n = system.dim();
        let (r, t) = m_orthonormalise(mass, system.rigid_motions())?;
        let nr = r.ncols();
        check_mode_count(keep, n, nr)?;
        let chol = Cholesky::new(mass.clone()).ok_or(ResponseError::SingularMass)?;
        let l = chol.l();
        let lk = l
            .solve_lower_triangular(system.stiffness())
            .ok_or(ResponseError::SingularMass)?;
        let a = l
            .solve_lower_triangular(&lk.transpose())
            .ok_or(ResponseError::SingularMass)?;
        let a = (&a + a.transpose()) * 0.5;
        let lt = l.transpose();
        let ne = n - nr;
        // Deflate the rigid motions exactly, from geometry and mass, never by an eigenvalue
        // cutoff: in y = L^T x they are the orthonormal columns U = L^T R; V completes them
        // to an orthonormal basis, and the elastic problem is V^T A V (a family of elastic
        // modes far below the others, e.g. a torsion of GJ 1e-9 N m^2 under a bending of EI
        // 1e4 N m^2, is then never confused with the rigid zeros).
        let v = if nr > 0 {
            let qr = (&lt * &r).qr();
            let mut q_t = DMatrix::<f64>::identity(n, n);
            qr.q_tr_mul(&mut q_t);
            q_t.rows(nr, ne).transpose()
        } else {
            DMatrix::identity(n, n)
        };
        let ae = v.transpose() * &a * &v;
        // No elastic coordinate (a lone free rigid body): an empty spectrum (nalgebra
        // refuses an empty matrix).
        let eig = if ne == 0 {
            SymmetricEigen {
                eigenvectors: DMatrix::zeros(0, 0),
                eigenvalues: DVector::zeros(0),
            }
        } else {
            SymmetricEigen::new((&ae + ae.transpose()) * 0.5)
        };
        let mut order: Vec<usize> = (0..ne).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let mut shapes = DMatrix::zeros(n, ne);
        let mut eigenvalues = Vec::with_capacity(ne);
        for (j, &k) in order.iter().enumerate() {
            let y = &v * eig.eigenvectors.column(k);
            let mut phi = lt
                .solve_upper_triangular(&y)
                .ok_or(ResponseError::SingularMass)?;
            for i in 0..nr {
                let ri = r.column(i).into_owned();
                let c = m_dot(mass, &ri, &phi);
                phi -= ri * c;
            }
            let nm = m_dot(mass, &phi, &phi).sqrt();
            phi /= nm;
            let imax = phi.iamax();
            if phi[imax] < 0.0 {
                phi = -phi;
            }
            shapes.set_column(j, &phi);
            eigenvalues.push(eig.eigenvalues[k]);
        }
        let all = (shapes.clone(), eigenvalues.clone());
        let keep = keep.unwrap_or(ne).min(ne);
        let mut model = Self::from_parts(
            system,
            r,
            t,
            shapes.columns(0, keep).into_owned(),
            eigenvalues[..keep].to_vec(),
        )?;
        // The residual of the modes not kept, from those modes (none when all are kept).
        model.flexibility = (keep < ne).then(|| Flexibility::Truncated {
            shapes: all.0.columns(keep, ne - keep).into_owned(),
            eigenvalues: all.1[keep..].to_vec(),
        });
        model.all_modes = Some(all);
        Ok(model)
    }

    /// A modal model from a reduction done elsewhere: reduced gyroscopic matrices per rotor
    /// `gyroscopic` ($[R\ \Phi]^TG_r[R\ \Phi]$, skew) and the flexibility of the truncated
    /// modes (`None`: no static correction). No $n\times n$ dense product is formed.
    pub fn from_reduction(
        system: &LinearGyroscopicSystem,
        rigid: DMatrix<f64>,
        rigid_scale: DMatrix<f64>,
        shapes: DMatrix<f64>,
        eigenvalues: Vec<f64>,
        gyroscopic: Vec<DMatrix<f64>>,
        flexibility: Option<Flexibility>,
    ) -> Result<Self, ResponseError> {
        system.damping.validate("damping")?;
        let n = system.dim();
        let m = rigid.ncols() + shapes.ncols();
        if shapes.nrows() != n || rigid.nrows() != n || eigenvalues.len() != shapes.ncols() {
            return Err(ResponseError::DimensionMismatch {
                what: "mode shapes".into(),
                expected: n,
                got: shapes.nrows(),
            });
        }
        if gyroscopic.len() != system.rotors().len()
            || gyroscopic.iter().any(|g| g.shape() != (m, m))
        {
            return Err(ResponseError::DimensionMismatch {
                what: "reduced gyroscopic matrices".into(),
                expected: m,
                got: gyroscopic.first().map_or(0, |g| g.nrows()),
            });
        }
        let nr = rigid.ncols();
        let damping = system.damping.modal_coefficients(nr, &eigenvalues);
        Ok(ModalModel {
            system: system.clone(),
            rigid_basis: rigid,
            rigid_scale,
            shapes,
            eigenvalues,
            gyroscopic,
            damping,
            all_modes: None,
            flexibility,
        })
    }

    /// A modal model from modes computed elsewhere (e.g. a sparse eigen-solver): `rigid`
    /// M-orthonormal with `rigid_scale` $T$, `shapes` unit modal mass and M-orthogonal to
    /// `rigid`, `eigenvalues` their $\omega_j^2$. The static correction is available when the
    /// system is small enough for a dense factorisation (always attempted).
    pub fn from_parts(
        system: &LinearGyroscopicSystem,
        rigid: DMatrix<f64>,
        rigid_scale: DMatrix<f64>,
        shapes: DMatrix<f64>,
        eigenvalues: Vec<f64>,
    ) -> Result<Self, ResponseError> {
        system.damping.validate("damping")?;
        let n = system.dim();
        if shapes.nrows() != n || rigid.nrows() != n {
            return Err(ResponseError::DimensionMismatch {
                what: "mode shapes".into(),
                expected: n,
                got: shapes.nrows(),
            });
        }
        let nr = rigid.ncols();
        let basis = {
            let mut b = DMatrix::zeros(n, nr + shapes.ncols());
            b.columns_mut(0, nr).copy_from(&rigid);
            b.columns_mut(nr, shapes.ncols()).copy_from(&shapes);
            b
        };
        let gyroscopic = system
            .rotors()
            .iter()
            .map(|r| {
                let g = basis.transpose() * r.gyroscopic_per_unit_speed.mul_mat(&basis);
                (&g - g.transpose()) * 0.5
            })
            .collect();
        let damping = system.damping.modal_coefficients(nr, &eigenvalues);
        let shifted =
            system.stiffness() + system.mass() * &rigid * rigid.transpose() * system.mass();
        let flexibility = Cholesky::new(shifted).map(Flexibility::Dense);
        Ok(ModalModel {
            system: system.clone(),
            rigid_basis: rigid,
            rigid_scale,
            shapes,
            eigenvalues,
            gyroscopic,
            damping,
            all_modes: None,
            flexibility,
        })
    }

    /// The same reduction on `system` (the same matrices, with other damping or more
    /// outputs): the modal damping is recomputed from its [`crate::Damping`].
    pub fn with_system(mut self, system: &LinearGyroscopicSystem) -> Result<Self, ResponseError> {
        system.damping.validate("damping")?;
        if system.dim() != self.system.dim() {
            return Err(ResponseError::DimensionMismatch {
                what: "system".into(),
                expected: self.system.dim(),
                got: system.dim(),
            });
        }
        self.damping = system
            .damping
            .modal_coefficients(self.rigid(), &self.eigenvalues);
        self.system = system.clone();
        Ok(self)
    }

    /// Number of rigid coordinates $n_r$.
    pub fn rigid(&self) -> usize {
        self.rigid_basis.ncols()
    }
    /// Number of kept elastic modes $n_e$.
    pub fn elastic(&self) -> usize {
        self.shapes.ncols()
    }
    /// $m = n_r + n_e$.
    pub fn size(&self) -> usize {
        self.rigid() + self.elastic()
    }

    /// $[R\ \Phi]$ ($n\times m$).
    pub fn basis(&self) -> DMatrix<f64> {
        let (n, nr, ne) = (self.system.dim(), self.rigid(), self.elastic());
        let mut b = DMatrix::zeros(n, nr + ne);
        b.columns_mut(0, nr).copy_from(&self.rigid_basis);
        b.columns_mut(nr, ne).copy_from(&self.shapes);
        b
    }

    /// Modal load $[R\ \Phi]^Tf$.
    pub fn project_load(&self, f: &DVector<Complex64>) -> DVector<Complex64> {
        let b = self.basis().map(|x| Complex64::new(x, 0.0));
        b.transpose() * f
    }

    /// Modal output row $c^T[R\ \Phi]$ (as a column).
    pub fn project_output(&self, row: &DVector<f64>) -> DVector<f64> {
        self.basis().transpose() * row
    }

    /// $B(\Omega) = C + \sum_r\Omega_r\hat G_r$.
    pub fn velocity_matrix(&self, spins_rad_s: &[f64]) -> DMatrix<f64> {
        let m = self.size();
        let mut b = DMatrix::from_diagonal(&DVector::from_vec(self.damping.clone()));
        for (g, &w) in self.gyroscopic.iter().zip(spins_rad_s) {
            b += g * w;
        }
        debug_assert_eq!(b.nrows(), m);
        b
    }

    /// $Z(\omega) = -\omega^2E + i\omega B(\Omega) + \mathrm{diag}(0, \Lambda)$.
    pub fn dynamic_stiffness(&self, omega_rad_s: f64, spins_rad_s: &[f64]) -> DMatrix<Complex64> {
        let b = self.velocity_matrix(spins_rad_s);
        let w = omega_rad_s;
        let nr = self.rigid();
        let mut z = b.map(|x| Complex64::new(0.0, w * x));
        for i in 0..self.size() {
            let lam = if i < nr {
                0.0
            } else {
                self.eigenvalues[i - nr]
            };
            z[(i, i)] += Complex64::new(lam - w * w, 0.0);
        }
        z
    }

    /// The static response of the elastic modes not kept to the load `f`, or `None` when
    /// the dense factorisation of the shifted stiffness is not available.
    pub fn residual_response(&self, f: &DVector<Complex64>) -> Option<DVector<Complex64>> {
        let flex = self.flexibility.as_ref()?;
        let r = &self.rigid_basis;
        // Relief load g = f - M R R^T f, by real and imaginary parts.
        let parts = [f.map(|z| z.re), f.map(|z| z.im)];
        let mut solved = Vec::with_capacity(2);
        for p in &parts {
            let x = match flex {
                Flexibility::Dense(chol) => {
                    let g = p - self.system.mass() * (r * (r.transpose() * p));
                    chol.solve(&g)
                }
                Flexibility::InertiaRelief {
                    factor,
                    mass,
                    fixed,
                } => {
                    let n = p.len();
                    let mut mr = DVector::zeros(n);
                    let rc = r * (r.transpose() * p);
                    mass.mul_vec(rc.as_slice(), mr.as_mut_slice());
                    let mut g = p - mr;
                    for &i in fixed {
                        g[i] = 0.0;
                    }
                    factor.solve_in_place(g.as_mut_slice());
                    let mut mx = DVector::zeros(n);
                    mass.mul_vec(g.as_slice(), mx.as_mut_slice());
                    let c = r.transpose() * mx;
                    g - r * c
                }
                Flexibility::Truncated {
                    shapes,
                    eigenvalues,
                } => {
                    let mut c = shapes.transpose() * p;
                    for (cj, l) in c.iter_mut().zip(eigenvalues) {
                        *cj /= *l;
                    }
                    shapes * c
                }
            };
            solved.push(x);
        }
        let mut x = DVector::from_iterator(
            solved[0].len(),
            solved[0]
                .iter()
                .zip(solved[1].iter())
                .map(|(a, b)| Complex64::new(*a, *b)),
        );
        if matches!(flex, Flexibility::Truncated { .. }) {
            return Some(x);
        }
        let phi = self.shapes.map(|v| Complex64::new(v, 0.0));
        let coef = phi.transpose() * f;
        let scaled = DVector::from_iterator(
            coef.len(),
            coef.iter().zip(&self.eigenvalues).map(|(c, l)| *c / *l),
        );
        x -= phi * scaled;
        Some(x)
    }

    /// The physical damping matrix with this model's modal form (all elastic modes of a
    /// dense reduction), for a direct solve of the full system; `None` for a model built
    /// with [`ModalModel::from_parts`].
    pub fn physical_damping(&self) -> Option<DMatrix<f64>> {
        let (phi, lam) = self.all_modes.as_ref()?;
        let sys = &self.system;
        let d = &sys.damping;
        let mut out = sys.mass() * d.rayleigh_alpha_per_s + sys.stiffness() * d.rayleigh_beta_s;
        let mphi = sys.mass() * phi;
        let c = DVector::from_iterator(
            lam.len(),
            lam.iter()
                .enumerate()
                .map(|(j, &l)| 2.0 * d.ratio(j) * l.max(0.0).sqrt()),
        );
        out += &mphi * DMatrix::from_diagonal(&c) * mphi.transpose();
        Some(out)
    }

    /// Largest $|\phi_j^TMr|$ over kept modes and rigid motions (eq. 4.52; zero exactly).
    pub fn mode_shape_constraint_residual(&self) -> f64 {
        let x = self.rigid_basis.transpose() * self.system.mass() * &self.shapes;
        x.amax()
    }
}
