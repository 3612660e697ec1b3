//! The truncated equations of motion in the Modified Tisserand frame (eq. 4.54), constant
//! spin.
//!
//! # Derivation (signs from the kinetic energy 4.15)
//!
//! Write the motion as $q = r_2\theta_2 + r_3\theta_3 + \Phi\eta$ with $r_2$ the rigid
//! rotation about the centre of mass ($u_1 = z - z_c$, slope 1), $r_3$ the rigid twist and
//! $\Phi$ the elastic frozen modes; the Mode Shape Constraint $L^T\Phi = 0$ (4.52) makes the
//! frame the Modified Tisserand frame: the elastic modes carry no momentum, and the mass
//! matrix is block diagonal, $\mathrm{diag}(I_2, I_3, E)$. The rotor term of the kinetic
//! energy, $h\,\psi_R\dot\theta_R$ with $h = I_S\Omega$, $\theta_R = \theta_2 + a^T\eta$ (tip
//! slope) and $\psi_R = \theta_3 + b^T\eta$ (tip twist), gives by Lagrange's equations
//!
//! $$I_2\ddot\theta_2 + h\dot\theta_3 = -h\,b^T\dot\eta,\qquad
//!   I_3\ddot\theta_3 - h\dot\theta_2 = h\,a^T\dot\eta,$$
//! $$\ddot\eta + 2\zeta\omega_n\dot\eta + \omega_n^2\eta = -h(ab^T - ba^T)\dot\eta + \Delta\dot\theta,
//!   \qquad \Delta = [\,h\,b\;\; -h\,a\,],$$
//!
//! which is eq. (4.54) with $\[I\]\ddot\theta - (I_R\dot s)^\sim\dot\theta = -\Delta^T\dot\eta$,
//! $(I_R\dot s)^\sim\dot\theta = h\hat b_1\times\dot\theta$, $\phi^TG\phi = h(ab^T - ba^T)$ and
//! $\Delta = \phi^TR$ (4.55). (Out-of-plane bending and $\theta_1$ are not excited at constant
//! spin and are omitted.) In the mass-normalised coordinates $x = (\sqrt{I_2}\theta_2,
//! \sqrt{I_3}\theta_3, \eta)$ this is $\ddot x + (\hat G + D)\dot x + \Lambda x = 0$, the modal
//! model of [`crate::spinning`] with the rigid rotations kept.
//!
//! # Invariants
//!
//! Without damping the energy $E = \tfrac12\dot x^T\dot x + \tfrac12x^T\Lambda x$ is conserved
//! (the gyroscopic force does no work), and so are the angular momenta
//! $H_2 = I_2\dot\theta_2 + h\psi_R$ and $H_3 = I_3\dot\theta_3 - h\theta_R$ (the rotor's
//! momentum $h\hat b_1$ tilted by the tip rotations), exactly also for any truncation.

use nalgebra::{DMatrix, DVector};

use crate::frozen::FrozenModes;
use crate::spinning::Keep;
use crate::structure::StructuralModel;

/// The truncated system (4.54) as a first-order linear system $\dot y = Ay$,
/// $y = (x, \dot x)$.
#[derive(Debug, Clone, PartialEq)]
pub struct TisserandSystem {
    /// Kept bending modes: indices into [`FrozenModes::bending`] (1 = rigid rotation first).
    pub bending_modes: Vec<usize>,
    /// Kept torsion modes: indices into [`FrozenModes::torsion`] (0 = rigid twist first).
    pub torsion_modes: Vec<usize>,
    /// $\lambda = \omega_n^2$ of the coordinates $x$ [rad^2/s^2].
    pub eigenvalues: Vec<f64>,
    /// Tip slope $a$ of each coordinate.
    pub tip_slope: Vec<f64>,
    /// Tip twist $b$ of each coordinate.
    pub tip_twist: Vec<f64>,
    /// $h = I_S\Omega$ [kg m^2/s].
    pub rotor_momentum_kg_m2_s: f64,
    /// Modal damping ratio $\zeta$ of the elastic coordinates.
    pub damping_ratio: f64,
    /// System inertias $(I_2, I_3)$ [kg m^2].
    pub inertia_kg_m2: [f64; 2],
    /// The state matrix $A$.
    pub state_matrix: DMatrix<f64>,
}

impl TisserandSystem {
    /// Keeps the rigid rotations plus the lowest `keep` elastic modes, spin
    /// `spin_rad_s`, damping ratio `zeta` on every elastic mode.
    pub fn new(
        s: &StructuralModel,
        frozen: &FrozenModes,
        spin_rad_s: f64,
        keep: Keep,
        zeta: f64,
    ) -> Self {
        let nb = frozen.bending.eigenvalues.len();
        let nt = frozen.torsion.eigenvalues.len();
        let bending_modes: Vec<usize> = (2..nb).take(keep.bending).collect();
        let torsion_modes: Vec<usize> = (1..nt).take(keep.torsion).collect();
        Self::with_modes(s, frozen, spin_rad_s, &bending_modes, &torsion_modes, zeta)
    }

    /// Keeps the rigid rotations plus the elastic modes listed (indices into
    /// [`FrozenModes::bending`], `>= 2`, and [`FrozenModes::torsion`], `>= 1`; rigid
    /// indices, out-of-range indices and duplicates are skipped, the order is kept).
    pub fn with_modes(
        s: &StructuralModel,
        frozen: &FrozenModes,
        spin_rad_s: f64,
        bending: &[usize],
        torsion: &[usize],
        zeta: f64,
    ) -> Self {
        let nb = frozen.bending.eigenvalues.len();
        let nt = frozen.torsion.eigenvalues.len();
        let mut bending_modes = vec![1];
        for &j in bending {
            if j >= frozen.bending.rigid && j < nb && !bending_modes.contains(&j) {
                bending_modes.push(j);
            }
        }
        let mut torsion_modes = vec![0];
        for &j in torsion {
            if j >= frozen.torsion.rigid && j < nt && !torsion_modes.contains(&j) {
                torsion_modes.push(j);
            }
        }
        let mut eigenvalues = Vec::new();
        let mut tip_slope = Vec::new();
        let mut tip_twist = Vec::new();
        for &j in &bending_modes {
            eigenvalues.push(frozen.bending.eigenvalues[j]);
            tip_slope.push(frozen.tip_slope[j]);
            tip_twist.push(0.0);
        }
        for &j in &torsion_modes {
            eigenvalues.push(frozen.torsion.eigenvalues[j]);
            tip_slope.push(0.0);
            tip_twist.push(frozen.tip_twist[j]);
        }
        let h = s.model.rotor().spin_inertia_kg_m2 * spin_rad_s;
        let n = eigenvalues.len();
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            a[(n + i, i)] = -eigenvalues[i];
            let w = eigenvalues[i].max(0.0).sqrt();
            a[(n + i, n + i)] -= 2.0 * zeta * w;
            for j in 0..n {
                let g = h * (tip_slope[i] * tip_twist[j] - tip_twist[i] * tip_slope[j]);
                a[(n + i, n + j)] -= g;
            }
        }
        let i = s.system_inertia_kg_m2();
        TisserandSystem {
            bending_modes,
            torsion_modes,
            eigenvalues,
            tip_slope,
            tip_twist,
            rotor_momentum_kg_m2_s: h,
            damping_ratio: zeta,
            inertia_kg_m2: [i[1], i[2]],
            state_matrix: a,
        }
    }

    /// Number of second-order coordinates $x$.
    pub fn coordinates(&self) -> usize {
        self.eigenvalues.len()
    }

    /// Index of $\sqrt{I_3}\theta_3$ in $x$ (that of $\sqrt{I_2}\theta_2$ is 0).
    pub fn twist_index(&self) -> usize {
        self.bending_modes.len()
    }

    /// $\dot y = Ay$.
    pub fn derivative(&self, y: &DVector<f64>) -> DVector<f64> {
        &self.state_matrix * y
    }

    /// The energy $E$ \[J\].
    pub fn energy_j(&self, y: &DVector<f64>) -> f64 {
        let n = self.coordinates();
        (0..n)
            .map(|i| 0.5 * y[n + i] * y[n + i] + 0.5 * self.eigenvalues[i] * y[i] * y[i])
            .sum()
    }

    /// Tip slope $\theta_R$ and tip twist $\psi_R$ \[rad\] (rigid parts included).
    pub fn tip_rotations_rad(&self, y: &DVector<f64>) -> (f64, f64) {
        let n = self.coordinates();
        let th = (0..n).map(|i| self.tip_slope[i] * y[i]).sum();
        let ps = (0..n).map(|i| self.tip_twist[i] * y[i]).sum();
        (th, ps)
    }

    /// Angular momenta $(H_2, H_3)$ [kg m^2/s] about the centre of mass.
    pub fn angular_momentum(&self, y: &DVector<f64>) -> [f64; 2] {
        let n = self.coordinates();
        let (th, ps) = self.tip_rotations_rad(y);
        let k = self.twist_index();
        let h = self.rotor_momentum_kg_m2_s;
        [
            self.inertia_kg_m2[0].sqrt() * y[n] + h * ps,
            self.inertia_kg_m2[1].sqrt() * y[n + k] - h * th,
        ]
    }

    /// The Tisserand angles $(\theta_2, \theta_3)$ \[rad\] and rates [rad/s].
    pub fn frame(&self, y: &DVector<f64>) -> [f64; 4] {
        let n = self.coordinates();
        let k = self.twist_index();
        let (s2, s3) = (self.inertia_kg_m2[0].sqrt(), self.inertia_kg_m2[1].sqrt());
        [y[0] / s2, y[k] / s3, y[n] / s2, y[n + k] / s3]
    }

    /// Physical bending coordinates $q_b$ and torsion coordinates $q_t$ of a state,
    /// the rigid parts included only if `inertial` is set (otherwise relative to the
    /// floating frame).
    pub fn physical(
        &self,
        frozen: &FrozenModes,
        y: &DVector<f64>,
        velocity: bool,
        inertial: bool,
    ) -> (DVector<f64>, DVector<f64>) {
        let n = self.coordinates();
        let off = if velocity { n } else { 0 };
        let mut qb = DVector::zeros(frozen.bending.shapes.nrows());
        let mut qt = DVector::zeros(frozen.torsion.shapes.nrows());
        for (i, &j) in self.bending_modes.iter().enumerate() {
            if inertial || j >= frozen.bending.rigid {
                qb += frozen.bending.shapes.column(j) * y[off + i];
            }
        }
        let k = self.twist_index();
        for (i, &j) in self.torsion_modes.iter().enumerate() {
            if inertial || j >= frozen.torsion.rigid {
                qt += frozen.torsion.shapes.column(j) * y[off + k + i];
            }
        }
        (qb, qt)
    }
}
