//! The first-order form of the modal model with its exact zero eigenvalues deflated, and
//! the damped complex modes.
//!
//! # State and deflation
//!
//! With rigid rates $u = \dot\rho$ the state $s = (u, S\eta, \dot\eta)$, $S = \Lambda^{1/2}$
//! (entries 1 where $\lambda_j \le 0$), obeys $\dot s = As + b$,
//!
//! $$A = \begin{pmatrix}-B_{RR} & 0 & -B_{Re}\\ 0 & 0 & S\\ -B_{eR} & -\Lambda S^{-1} & -B_{ee}\end{pmatrix},
//!   \qquad b = (R^Tf, 0, \Phi^Tf).$$
//!
//! The scaling balances $A$ (entries of order $\omega$ rather than $\omega^2$), which keeps the
//! eigenvectors of stiff models (axial modes at $10^4$ rad/s) accurate.
//!
//! The rigid positions $\rho$ do not enter (no stiffness acts on them), which removes the
//! defective double zero of each free rigid motion. The remaining exact zeros are known in
//! closed form: $As = 0$ iff $\dot\eta = 0$, $B_{RR}u = 0$, $S\eta = -S\Lambda^{-1}B_{eR}u$ (right
//! null vectors $X_0$), and $y^TA = 0$ iff $y = (y_1, S^{-1}B_{Re}^Ty_1, 0)$ with $y_1^TB_{RR} = 0$
//! (left, $Y_0$: the conserved momenta). The null space of the small $n_r\times n_r$ matrix
//! $B_{RR}$ is taken with the scale-relative tolerance $10^{-10}(\|C_{RR}\| +
//! \sum_r|\Omega_r|\|\hat G_{r,RR}\|)$, so it is exact at zero speed and at $10^{-9}$ rad/s
//! alike. $\mathrm{range}(A) = Y_0^\perp$ is invariant; with $W$ an orthonormal basis of it,
//! $A_c = W^TAW$ carries every nonzero eigenvalue, and
//!
//! $$(i\omega - A)^{-1} = \frac{P_0}{i\omega} + W(i\omega - A_c)^{-1}W^T(1 - P_0),\qquad
//!   P_0 = X_0(Y_0^TX_0)^{-1}Y_0^T,$$
//!
//! the exact resolvent used by [`crate::frf`].
//!
//! # Complex modes
//!
//! Eigenvalues $\lambda = -\zeta\omega_n + i\omega_n\sqrt{1 - \zeta^2}$: listed are those with
//! $\mathrm{Im}\,\lambda > 10^{-9}|\lambda|$, ascending in $|\lambda|$; real eigenvalues are
//! overdamped (or rigid decay under $\alpha M$) and counted apart. Whirl about each rotor's
//! axis $a$: with the node rotation amplitude $\Theta = X + iY$, the shaft tip $\theta\times a$
//! travels forward (counter-clockwise about $+a$, the sense of a positive spin, as
//! `gyrobeam_pde::Whirl`) iff $(X\times Y)\cdot a < 0$; it is no whirl by the project's one
//! rule ([`gyrobeam_numerics::tilt_ellipse`]) when nothing spins, when the rotor tilts at
//! most $10^{-4}$ of the mode's largest node rotation, or when the ellipse's minor axis is
//! at most $10^{-8}$ of it. Unstable: $\mathrm{Re}\,\lambda >
//! 10^{-9}\max|\lambda|$.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::eigen::{complement, decompose, null_space, EigenDecomposition};
use crate::modal::ModalModel;
use crate::ResponseError;
use gyrobeam_pde::Whirl;

/// The deflated first-order model at one set of rotor speeds.
#[derive(Debug, Clone)]
pub struct StateModel {
    /// Rotor speeds \[rad/s\].
    pub spins_rad_s: Vec<f64>,
    /// $A$ ($N\times N$, $N = n_r + 2n_e$).
    pub a: DMatrix<f64>,
    /// $W$ (orthonormal basis of the range of $A$).
    pub w: DMatrix<f64>,
    /// $X_0$ (right null vectors).
    pub x0: DMatrix<f64>,
    /// $P_0$.
    pub p0: DMatrix<f64>,
    /// Eigen-decomposition of $A_c = W^TAW$.
    pub eigen: EigenDecomposition,
    /// The diagonal of $S$.
    pub scale: Vec<f64>,
}

/// One complex mode.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct DampedMode {
    /// 1-based, ascending in $|\lambda|$.
    pub index: usize,
    /// $\mathrm{Re}\,\lambda$ \[1/s\].
    pub real_per_s: f64,
    /// $\mathrm{Im}\,\lambda$ \[rad/s\].
    pub imag_rad_s: f64,
    /// Damped frequency $\mathrm{Im}\,\lambda/2\pi$ \[Hz\].
    pub frequency_hz: f64,
    /// $|\lambda|/2\pi$ \[Hz\].
    pub natural_frequency_hz: f64,
    /// $\zeta = -\mathrm{Re}\,\lambda/|\lambda|$.
    pub damping_ratio: f64,
    /// Whirl about each rotor's axis (rotor order).
    pub whirl_by_rotor: Vec<Whirl>,
}

/// The complex modes at one speed and the stability verdict.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ComplexModes {
    /// Rotor speeds \[rad/s\].
    pub spins_rad_s: Vec<f64>,
    /// Oscillatory modes.
    pub modes: Vec<DampedMode>,
    /// Real (non-oscillatory) nonzero eigenvalues \[1/s\].
    pub real_eigenvalues_per_s: Vec<f64>,
    /// Exact zero eigenvalues deflated (free rigid motions and conserved momenta).
    pub zero_eigenvalues: usize,
    /// Largest real part \[1/s\].
    pub max_real_per_s: f64,
    /// Whether some eigenvalue has a positive real part beyond rounding.
    pub unstable: bool,
}

impl StateModel {
    /// Builds and decomposes the state model of `modal` at `spins_rad_s`.
    pub fn new(modal: &ModalModel, spins_rad_s: &[f64]) -> Result<Self, ResponseError> {
        Self::with_velocity(modal, spins_rad_s, modal.velocity_matrix(spins_rad_s))
    }

    /// The same without damping (the Campbell branches).
    pub fn undamped(modal: &ModalModel, spins_rad_s: &[f64]) -> Result<Self, ResponseError> {
        let mut b = DMatrix::zeros(modal.size(), modal.size());
        for (g, &w) in modal.gyroscopic.iter().zip(spins_rad_s) {
            b += g * w;
        }
        Self::with_velocity(modal, spins_rad_s, b)
    }

    fn with_velocity(
        modal: &ModalModel,
        spins_rad_s: &[f64],
        b: DMatrix<f64>,
    ) -> Result<Self, ResponseError> {
        let (nr, ne) = (modal.rigid(), modal.elastic());
        let n = nr + 2 * ne;
        let mut a = DMatrix::zeros(n, n);
        let brr = b.view((0, 0), (nr, nr)).into_owned();
        let bre = b.view((0, nr), (nr, ne)).into_owned();
        let ber = b.view((nr, 0), (ne, nr)).into_owned();
        a.view_mut((0, 0), (nr, nr)).copy_from(&(-&brr));
        a.view_mut((0, nr + ne), (nr, ne)).copy_from(&(-&bre));
        a.view_mut((nr + ne, 0), (ne, nr)).copy_from(&(-&ber));
        let sv: Vec<f64> = modal
            .eigenvalues
            .iter()
            .map(|&l| if l > 0.0 { l.sqrt() } else { 1.0 })
            .collect();
        for j in 0..ne {
            a[(nr + j, nr + ne + j)] = sv[j];
            a[(nr + ne + j, nr + j)] = -modal.eigenvalues[j] / sv[j];
        }
        a.view_mut((nr + ne, nr + ne), (ne, ne))
            .copy_from(&(-b.view((nr, nr), (ne, ne))));
        // Scale of B_RR for the null-space decision.
        let mut scale = 0.0;
        for i in 0..nr {
            scale += modal.damping[i].abs();
        }
        for (g, &w) in modal.gyroscopic.iter().zip(spins_rad_s) {
            scale += w.abs() * g.view((0, 0), (nr, nr)).norm();
        }
        let tol = 1e-10 * scale;
        let right = null_space(&brr, tol);
        let left = null_space(&brr.transpose(), tol);
        let nz = right.ncols().min(left.ncols());
        let mut x0 = DMatrix::zeros(n, nz);
        let mut y0 = DMatrix::zeros(n, nz);
        for k in 0..nz {
            let u = right.column(k);
            x0.view_mut((0, k), (nr, 1)).copy_from(&u);
            let bu = &ber * u;
            for j in 0..ne {
                x0[(nr + j, k)] = -sv[j] * bu[j] / modal.eigenvalues[j];
            }
            let y1 = left.column(k);
            y0.view_mut((0, k), (nr, 1)).copy_from(&y1);
            let y2 = bre.transpose() * y1;
            for j in 0..ne {
                y0[(nr + j, k)] = y2[j] / sv[j];
            }
        }
        let w = complement(&y0);
        let p0 = if nz > 0 {
            let m = y0.transpose() * &x0;
            let inv = m
                .try_inverse()
                .ok_or(ResponseError::Singular { omega_rad_s: 0.0 })?;
            &x0 * inv * y0.transpose()
        } else {
            DMatrix::zeros(n, n)
        };
        let ac = w.transpose() * &a * &w;
        let eigen =
            decompose(&ac.map(|x| Complex64::new(x, 0.0))).ok_or(ResponseError::Singular {
                omega_rad_s: f64::NAN,
            })?;
        Ok(StateModel {
            spins_rad_s: spins_rad_s.to_vec(),
            a,
            w,
            x0,
            p0,
            eigen,
            scale: sv,
        })
    }

    /// Number of exact zero eigenvalues deflated.
    pub fn zeros(&self) -> usize {
        self.x0.ncols()
    }

    /// Right eigenvector $k$ in the full state $(u, S\eta, \dot\eta)$.
    pub fn right_vector(&self, k: usize) -> DVector<Complex64> {
        self.w.map(|x| Complex64::new(x, 0.0)) * self.eigen.right.column(k)
    }

    /// The eigenvalue numbers of the listed complex modes ($\mathrm{Im}\,\lambda >
    /// 10^{-9}|\lambda|$), ascending in $|\lambda|$: mode $k$ of
    /// [`StateModel::complex_modes`] is eigenvalue `listed()[k - 1]`.
    pub fn listed(&self) -> Vec<usize> {
        let vals = &self.eigen.values;
        let mut listed: Vec<usize> = (0..vals.len())
            .filter(|&k| vals[k].im > 1e-9 * vals[k].norm())
            .collect();
        listed.sort_by(|&i, &j| vals[i].norm().total_cmp(&vals[j].norm()));
        listed
    }

    /// The complex modes of `modal` at these speeds.
    pub fn complex_modes(&self, modal: &ModalModel) -> ComplexModes {
        let vals = &self.eigen.values;
        let top = vals.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let listed = self.listed();
        let mut real: Vec<f64> = vals
            .iter()
            .filter(|z| z.im.abs() <= 1e-9 * z.norm())
            .map(|z| z.re)
            .collect();
        real.sort_by(f64::total_cmp);
        let modes = listed
            .iter()
            .enumerate()
            .map(|(i, &k)| {
                let z = vals[k];
                DampedMode {
                    index: i + 1,
                    real_per_s: z.re,
                    imag_rad_s: z.im,
                    frequency_hz: z.im / std::f64::consts::TAU,
                    natural_frequency_hz: z.norm() / std::f64::consts::TAU,
                    damping_ratio: -z.re / z.norm(),
                    whirl_by_rotor: self.whirl(modal, k),
                }
            })
            .collect();
        let max_real = vals.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        ComplexModes {
            spins_rad_s: self.spins_rad_s.clone(),
            modes,
            real_eigenvalues_per_s: real,
            zero_eigenvalues: self.zeros(),
            max_real_per_s: if vals.is_empty() { 0.0 } else { max_real },
            unstable: max_real > 1e-9 * top,
        }
    }

    /// The second-order amplitudes $z = (\rho, \eta)$ of eigenvector `k` in the modal
    /// coordinates ($\rho = u/\lambda$, $\eta = (S\eta)/S$): the shape is $q = [R\ \Phi]z$.
    pub fn modal_amplitudes(&self, modal: &ModalModel, k: usize) -> DVector<Complex64> {
        let v = self.right_vector(k);
        let lambda = self.eigen.values[k];
        let (nr, ne) = (modal.rigid(), modal.elastic());
        DVector::from_fn(nr + ne, |j, _| {
            if j < nr {
                v[j] / lambda
            } else {
                v[j] / self.scale[j - nr]
            }
        })
    }

    /// Whirl of eigenvector `k` about each rotor's axis by the project's one rule
    /// ([`gyrobeam_numerics::tilt_ellipse`]: none when nothing spins, when the rotor tilts
    /// at most $10^{-4}$ of the mode's largest rotation over all nodes, or when its minor
    /// axis is at most $10^{-8}$ of it).
    pub fn whirl(&self, modal: &ModalModel, k: usize) -> Vec<Whirl> {
        let z = self.modal_amplitudes(modal, k);
        let q = modal.basis().map(|x| Complex64::new(x, 0.0)) * z;
        let lambda = self.eigen.values[k];
        let spinning = self.spins_rad_s.iter().any(|&w| w != 0.0);
        whirl_by_rotor(&modal.system, &q, lambda.im, spinning)
    }
}

/// The whirl about each rotor's axis of a full shape `q` (the system's coordinates) at
/// frequency sign `omega` ([`whirl_of`]; the scale is the largest rotation over every node
/// with a rotation coordinate).
pub(crate) fn whirl_by_rotor(
    sys: &crate::system::LinearGyroscopicSystem,
    q: &DVector<Complex64>,
    omega: f64,
    spinning: bool,
) -> Vec<Whirl> {
    let rotation = |d: &crate::system::NodeDofs| {
        d.rotation
            .map(|i| i.map_or(Complex64::new(0.0, 0.0), |i| q[i]))
    };
    let largest = gyrobeam_numerics::largest_rotation(node_rotations(sys).iter().map(rotation));
    sys.rotors()
        .iter()
        .map(|r| match sys.node_dofs("rotor", &r.node) {
            Ok(d) => whirl_of(&rotation(&d), r.axis, omega, largest, spinning),
            Err(_) => Whirl::None,
        })
        .collect()
}

/// The rotation coordinates of every node that has one (in the order nodes first appear).
pub(crate) fn node_rotations(
    sys: &crate::system::LinearGyroscopicSystem,
) -> Vec<crate::system::NodeDofs> {
    let mut order: Vec<&str> = Vec::new();
    let mut by_node: std::collections::HashMap<&str, crate::system::NodeDofs> =
        std::collections::HashMap::new();
    for (i, d) in sys.dofs().iter().enumerate() {
        let c = match d.kind.as_str() {
            "rx" => 0,
            "ry" => 1,
            "rz" => 2,
            _ => continue,
        };
        let e = by_node.entry(d.node.as_str()).or_insert_with(|| {
            order.push(d.node.as_str());
            crate::system::NodeDofs::default()
        });
        e.rotation[c] = Some(i);
    }
    order.iter().map(|n| by_node[n]).collect()
}

/// Whirl of a rotation amplitude $\Theta$ about axis $a$ at frequency sign `omega`, in a
/// mode whose largest rotation is `largest_rad`, by the project's one rule
/// ([`gyrobeam_numerics::tilt_ellipse`]); a negative frequency runs the orbit backwards.
pub(crate) fn whirl_of(
    theta: &[Complex64; 3],
    a: [f64; 3],
    omega: f64,
    largest_rad: f64,
    spinning: bool,
) -> Whirl {
    let t = gyrobeam_numerics::tilt_ellipse(*theta, a, largest_rad, spinning);
    let w = Whirl::from(t.sense);
    match (w, omega < 0.0) {
        (Whirl::Forward, true) => Whirl::Backward,
        (Whirl::Backward, true) => Whirl::Forward,
        (w, _) => w,
    }
}
