//! The hybrid-coordinate matrices of appendix D and the reduced equations.
//!
//! Planar specialisation: the appendage deflects by $u = w(r)\,\hat b_2$ with
//! $w = \sum_j\phi_j(r)\eta_j$, $r$ measured from the root $Q$ along $\hat b_1$, and the hub
//! turns by $\theta$ about $\hat b_3$. Of the appendix' $3\times n$ matrices only one row
//! survives: $X_1$ has its $\hat b_2$ row, $X_3 = \int\tilde r\phi\,dm$ its $\hat b_3$ row
//! ($\tilde r\,\phi\hat b_2 = r\phi\,\hat b_3$), and $\tilde R X_1$ its $\hat b_3$ row
//! $R X_1$ ($R$ the root measured from the system's centre of mass $O$). So, as vectors,
//! $$X_1 = \int_0^l m\phi\,dr,\quad X_2 = \int_0^l m\phi^T\phi\,dr,\quad
//!   X_3 = \int_0^l m\,r\phi\,dr,\quad X_4 = \int_0^l EI\phi''^T\phi''\,dr,$$
//! $$\delta = X_1^T\tilde R - X_3^T \;\to\; \delta_j = -\int_0^l m\,(R + r)\phi_j\,dr.$$
//! (The appendix prints $X_4 = \int EI\phi''^T\phi''\,dm$; the strain energy
//! $\tfrac12\int EI u''^2\,dr$ it starts from says $dr$.) See the crate docs for the
//! derivation of the equations
//! $$I^*\ddot\theta - \delta^T\ddot\eta = T,\qquad
//!   \Bigl(X_2 - \tfrac1{\mathcal M}X_1^TX_1\Bigr)\ddot\eta + X_4\eta = \delta\,\ddot\theta.$$

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use serde::Serialize;

use crate::modes::CantileverMode;
use crate::system::HubAppendage;
use crate::HybridError;
use gyrobeam_numerics::composite_rule;

/// The matrices of the reduced hybrid equations, whatever produced them (the continuum
/// with assumed modes, [`HybridMatrices::assumed_modes`], or a finite-element model
/// projected on the same modes, [`crate::lumped::FeModel::project`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HybridMatrices {
    /// $\mathcal M$ \[kg\].
    pub total_mass_kg: f64,
    /// $I^*$ about the system's centre of mass [kg m^2].
    pub inertia_star_kg_m2: f64,
    /// $X_1$ [kg per unit $\eta$].
    pub x1: DVector<f64>,
    /// $X_2$.
    pub x2: DMatrix<f64>,
    /// $X_3$ ($\hat b_3$ row) [kg m].
    pub x3: DVector<f64>,
    /// $X_4$ [N/m per unit $\eta^2$].
    pub x4: DMatrix<f64>,
    /// $\delta$ [kg m].
    pub delta: DVector<f64>,
}

/// Natural frequencies \[Hz\] of $K x = \omega^2 M x$, $M$ symmetric positive definite,
/// $K$ symmetric, ascending.
pub fn generalized_frequencies_hz(
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
    which: &'static str,
) -> Result<Vec<f64>, HybridError> {
    let l = m
        .clone()
        .cholesky()
        .ok_or(HybridError::SingularMass { which })?
        .l();
    let li = l
        .clone()
        .try_inverse()
        .ok_or(HybridError::SingularMass { which })?;
    let a = &li * k * li.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut w: Vec<f64> = SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        .map(|v| v.max(0.0).sqrt() / std::f64::consts::TAU)
        .collect();
    w.sort_by(f64::total_cmp);
    Ok(w)
}

impl HybridMatrices {
    /// The continuum matrices for the given assumed modes, by Gauss quadrature with
    /// enough panels for the highest mode (relative error at round-off).
    pub fn assumed_modes(
        sys: &HubAppendage,
        modes: &[CantileverMode],
    ) -> Result<Self, HybridError> {
        sys.validate()?;
        if modes.is_empty() {
            return Err(HybridError::InvalidParameter {
                name: "modes".into(),
                value: 0.0,
                requirement: ">= 1",
            });
        }
        let a = &sys.appendage;
        let (l, m, ei) = (a.length_m, a.mass_per_length_kg_m, a.ei_n_m2);
        let r0 = sys.root_from_centre_m();
        let n = modes.len();
        let top = modes.iter().map(|p| p.beta_l).fold(0.0, f64::max);
        let panels = 2 * (top / std::f64::consts::PI).ceil() as usize + 8;
        let (mut x1, mut x3, mut delta) = (DVector::zeros(n), DVector::zeros(n), DVector::zeros(n));
        let (mut x2, mut x4) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        for (r, w) in composite_rule(0.0, l, panels) {
            let v: Vec<[f64; 4]> = modes.iter().map(|p| p.eval(r)).collect();
            for i in 0..n {
                x1[i] += w * m * v[i][0];
                x3[i] += w * m * r * v[i][0];
                delta[i] -= w * m * (r0 + r) * v[i][0];
                for j in 0..n {
                    x2[(i, j)] += w * m * v[i][0] * v[j][0];
                    x4[(i, j)] += w * ei * v[i][2] * v[j][2];
                }
            }
        }
        Ok(HybridMatrices {
            total_mass_kg: sys.total_mass_kg(),
            inertia_star_kg_m2: sys.inertia_star_kg_m2(),
            x1,
            x2,
            x3,
            x4,
            delta,
        })
    }

    /// Number of modal coordinates.
    pub fn modes(&self) -> usize {
        self.x1.len()
    }

    /// The vibration equation's mass $X_2 - X_1^TX_1/\mathcal M$ (translation eliminated).
    pub fn reduced_mass(&self) -> DMatrix<f64> {
        &self.x2 - &self.x1 * self.x1.transpose() / self.total_mass_kg
    }

    /// Mass and stiffness of the reduced equations in $(\theta, \eta)$:
    /// $\begin{pmatrix} I^* & -\delta^T\\ -\delta & X_2 - X_1^TX_1/\mathcal M\end{pmatrix}$
    /// and $\mathrm{diag}(0, X_4)$; the torque acts on $\theta$.
    pub fn reduced_system(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.modes();
        let mut m = DMatrix::zeros(n + 1, n + 1);
        let mut k = DMatrix::zeros(n + 1, n + 1);
        m[(0, 0)] = self.inertia_star_kg_m2;
        let mr = self.reduced_mass();
        for i in 0..n {
            m[(0, i + 1)] = -self.delta[i];
            m[(i + 1, 0)] = -self.delta[i];
            for j in 0..n {
                m[(i + 1, j + 1)] = mr[(i, j)];
                k[(i + 1, j + 1)] = self.x4[(i, j)];
            }
        }
        (m, k)
    }

    /// The free-free system's elastic frequencies \[Hz\]: with $T = 0$ the first equation
    /// gives $\ddot\theta = \delta^T\ddot\eta/I^*$, so
    /// $\bigl(X_2 - X_1^TX_1/\mathcal M - \delta\delta^T/I^*\bigr)\ddot\eta + X_4\eta = 0$.
    pub fn free_free_frequencies_hz(&self) -> Result<Vec<f64>, HybridError> {
        let m =
            self.reduced_mass() - &self.delta * self.delta.transpose() / self.inertia_star_kg_m2;
        generalized_frequencies_hz(&self.x4, &m, "free-free modal")
    }

    /// The frequencies \[Hz\] with the hub held fixed: $X_2\ddot\eta + X_4\eta = 0$ (the
    /// cantilever frequencies when the modes are the cantilever modes).
    pub fn clamped_frequencies_hz(&self) -> Result<Vec<f64>, HybridError> {
        generalized_frequencies_hz(&self.x4, &self.x2, "clamped modal")
    }
}

/// One comparison of two sets of hybrid matrices.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MatrixErrors {
    /// $|\mathcal M_a - \mathcal M_b| / \mathcal M_b$.
    pub total_mass: f64,
    /// $|I^*_a - I^*_b| / I^*_b$.
    pub inertia_star: f64,
    /// $\|X_{1a} - X_{1b}\| / \|X_{1b}\|$ (Frobenius norm, likewise below).
    pub x1: f64,
    /// Relative error of $X_2$.
    pub x2: f64,
    /// Relative error of $X_3$.
    pub x3: f64,
    /// Relative error of $X_4$.
    pub x4: f64,
    /// Relative error of $\delta$.
    pub delta: f64,
}

impl MatrixErrors {
    /// Errors of `a` relative to the reference `b`.
    pub fn between(a: &HybridMatrices, b: &HybridMatrices) -> Self {
        MatrixErrors {
            total_mass: ((a.total_mass_kg - b.total_mass_kg) / b.total_mass_kg).abs(),
            inertia_star: ((a.inertia_star_kg_m2 - b.inertia_star_kg_m2) / b.inertia_star_kg_m2)
                .abs(),
            x1: (&a.x1 - &b.x1).norm() / b.x1.norm(),
            x2: (&a.x2 - &b.x2).norm() / b.x2.norm(),
            x3: (&a.x3 - &b.x3).norm() / b.x3.norm(),
            x4: (&a.x4 - &b.x4).norm() / b.x4.norm(),
            delta: (&a.delta - &b.delta).norm() / b.delta.norm(),
        }
    }
}
