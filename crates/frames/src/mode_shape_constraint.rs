//! The Mode Shape Constraint for the hinge example (section 3.3, eqs. 3.24-3.29).
//!
//! Small transverse motion of the two bars is described by the hinge's transverse
//! displacement $y_h$ and the small rotations $\theta_2$, $\theta_1$ of bodies two and one,
//! $q = (y_h, \theta_2, \theta_1)$, so $\phi(x) = y_h + \theta_2 x$ for
//! $-l/\sqrt2 \le x < 0$ and $y_h + \theta_1 x$ for $0 \le x \le l$. A torsion spring
//! $k_h$ at the hinge gives the stiffness. With $\mathcal M = (1+\sqrt2)ml$,
//! $S_1 = -S_2 = ml^2/2$, $J_1 = ml^3/3$, $J_2 = ml^3/(3\sqrt2)$:
//! $$M = \begin{pmatrix}\mathcal M & S_2 & S_1\\ S_2 & J_2 & 0\\ S_1 & 0 & J_1\end{pmatrix},
//!   \qquad K = k_h\begin{pmatrix}0&0&0\\0&1&-1\\0&-1&1\end{pmatrix}.$$
//! The free-free modes are the solutions of $K\phi = \omega^2 M\phi$ (generalized symmetric
//! problem, reduced by Cholesky). Two have $\omega = 0$: translation $\phi = 1$ and
//! rotation $\phi^0 = x/l$ (eq. 3.26). The deformational mode, normalised to
//! $\alpha = \theta_1 - \theta_2 = 1$ as the thesis does, is (derived)
//! $$\phi^1 = -\kappa l + \theta_2 x\ (x<0),\quad -\kappa l + \theta_1 x\ (x>0),\quad
//!   \theta_1 = \tfrac{J_2}{J_1+J_2} = 0.4142,\ \theta_2 = -\tfrac{J_1}{J_1+J_2} = -0.5858,$$
//! with $\kappa = 0.2071$ where the thesis prints $l/4$ (see [`crate::hinge`]): with
//! $-l/4$ the mode is not orthogonal to the translation mode. Its frequency is
//! $\omega^2 = k_h/I_e$, $I_e = J_1J_2/(J_1+J_2) - S_1^2/\mathcal M$ (derived by
//! eliminating $y_h$ and $\theta_2$ with zero linear and angular momentum).
//!
//! The constraint coefficients are $\int\phi\,dm$ (centre of mass, eq. 3.5) and
//! $\int x\phi\,dm$ (planar Tisserand, eq. 3.25). Derived: $\int x\phi^0dm =
//! (J_1+J_2)/l = (1 + 1/\sqrt2)\,ml^2/3 = 0.5690\,ml^2$; **the thesis prints
//! $2.218\,ml^2$ (eq. 3.28)**, which matches no combination of these moments found here.

use nalgebra::{Cholesky, Matrix3, SymmetricEigen, Vector3};
use serde::Serialize;

use crate::hinge::HingeExample;
use crate::FramesError;

/// The free-free modes of the hinge example and their constraint coefficients.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreeFreeModes {
    /// Hinge torsion-spring stiffness $k_h$ [N m/rad].
    pub hinge_stiffness_n_m_rad: f64,
    /// Natural frequencies [rad/s]: translation, rigid rotation, deformational.
    pub frequency_rad_s: [f64; 3],
    /// Closed-form deformational frequency $\sqrt{k_h/I_e}$ [rad/s].
    pub frequency_closed_form_rad_s: f64,
    /// Mode coordinates $q = (y_h\,[\mathrm m], \theta_2, \theta_1)$: translation $\phi=1$.
    pub translation: [f64; 3],
    /// Rigid rotation $\phi^0 = x/l$ (eq. 3.26).
    pub rotation: [f64; 3],
    /// Deformational mode $\phi^1$ from the eigensolver, scaled to $\theta_1-\theta_2 = 1$.
    pub deformational: [f64; 3],
    /// Generalized mass matrix $\Phi^TM\Phi$ [kg, kg m, kg m^2 mixed] in the order above:
    /// off-diagonals vanish by orthogonality (eq. 3.27).
    pub modal_mass: [[f64; 3]; 3],
    /// $\int\phi\,dm$ for each mode [kg m] (eq. 3.5 coefficients).
    pub centre_of_mass_coefficients: [f64; 3],
    /// $\int x\,\phi\,dm$ for each mode [kg m^2] (eq. 3.25/3.28 coefficients).
    pub tisserand_coefficients: [f64; 3],
}

impl HingeExample {
    /// Mass matrix $M$ in $q = (y_h, \theta_2, \theta_1)$.
    pub fn mass_matrix(&self) -> Matrix3<f64> {
        let (l, m) = (self.length_m, self.mass_per_length_kg_m);
        let total = (1.0 + std::f64::consts::SQRT_2) * m * l;
        let s1 = 0.5 * m * l * l;
        let j1 = m * l.powi(3) / 3.0;
        let j2 = m * l.powi(3) / (3.0 * std::f64::consts::SQRT_2);
        Matrix3::new(total, -s1, s1, -s1, j2, 0.0, s1, 0.0, j1)
    }

    /// Mode shape $\phi(x)$ [m per unit coordinate] of coordinates `q` at station `x_m`.
    pub fn mode_value(&self, q: &[f64; 3], x_m: f64) -> f64 {
        q[0] + if x_m < 0.0 { q[1] } else { q[2] } * x_m
    }

    /// The free-free modes for hinge stiffness `k` [N m/rad] (> 0).
    pub fn free_free_modes(&self, k: f64) -> Result<FreeFreeModes, FramesError> {
        if !(k.is_finite() && k > 0.0) {
            return Err(FramesError::InvalidValue {
                field: "hinge_stiffness_n_m_rad".into(),
                value: k,
                requirement: "finite and > 0",
            });
        }
        let l = self.length_m;
        let mm = self.mass_matrix();
        let kk = Matrix3::new(0.0, 0.0, 0.0, 0.0, k, -k, 0.0, -k, k);
        let chol = Cholesky::new(mm).expect("mass matrix is positive definite");
        let lo = chol.l();
        let lo_inv = lo.try_inverse().expect("Cholesky factor is invertible");
        let a = lo_inv * kk * lo_inv.transpose();
        let eig = SymmetricEigen::new(0.5 * (a + a.transpose()));
        let top = (0..3)
            .max_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]))
            .expect("three eigenvalues");
        let q: Vector3<f64> = lo_inv.transpose() * eig.eigenvectors.column(top);
        let q = q / (q[2] - q[1]);
        let deformational = [q[0], q[1], q[2]];
        let translation = [1.0, 0.0, 0.0];
        let rotation = [0.0, 1.0 / l, 1.0 / l];
        let modes = [translation, rotation, deformational];
        let mut modal_mass = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                let (a, b) = (Vector3::from(modes[i]), Vector3::from(modes[j]));
                modal_mass[i][j] = a.dot(&(mm * b));
            }
        }
        // int phi dm = row 0 of M times q; int x phi dm = (S1 + S2) y_h + J2 th2 + J1 th1.
        let cm = |q: &[f64; 3]| (mm.row(0) * Vector3::from(*q))[0];
        let tis = |q: &[f64; 3]| mm[(1, 1)] * q[1] + mm[(2, 2)] * q[2];
        let (j1, j2, s1, total) = (mm[(2, 2)], mm[(1, 1)], mm[(0, 2)], mm[(0, 0)]);
        let ie = j1 * j2 / (j1 + j2) - s1 * s1 / total;
        let w2 = eig.eigenvalues[top];
        Ok(FreeFreeModes {
            hinge_stiffness_n_m_rad: k,
            frequency_rad_s: [0.0, 0.0, w2.sqrt()],
            frequency_closed_form_rad_s: (k / ie).sqrt(),
            translation,
            rotation,
            deformational,
            modal_mass,
            centre_of_mass_coefficients: [cm(&translation), cm(&rotation), cm(&deformational)],
            tisserand_coefficients: [tis(&translation), tis(&rotation), tis(&deformational)],
        })
    }
}
