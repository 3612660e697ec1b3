//! The finite-element model of the same hub + appendage, built from first principles in
//! hub-centre coordinates, independently of the appendix' matrices.
//!
//! The appendage is cut into $N$ Hermite-cubic elements of length $h = l/N$
//! (`gyrobeam_numerics`' Hermite element), nodal coordinates $(w_k, w_k')$ at $r_k = kh$ relative to
//! the hub frame, the root node clamped ($w_0 = w_0' = 0$). Two mass models:
//!
//! * [`MassModel::Lumped`]: the appendix' finite-element model (section V, after the
//!   thesis' eqs. 287-289): rigid point bodies of mass $m_k$ at the nodes, no rotary
//!   inertia ("no rotations of the finite elements will be allowed"), trapezoidal weights
//!   $m_k = mh$, $mh/2$ at the tip and $mh/2$ at the root (which moves with the hub). The
//!   slopes are then massless and are condensed statically (exact for massless DOFs).
//! * [`MassModel::Consistent`]: the consistent element mass $\int m N_iN_j$.
//!
//! With the hub centre's translation $y_B$ and rotation $\theta$, the inertial nodal
//! displacements are $a\,y_B + b\,\theta + q$, $a = (1, 0, 1, 0, \dots)$,
//! $b = (R_{hub} + r_k, 1)_k$, so with the beam's nodal mass $M_b$
//! $$T = \tfrac12 M_{hub}\dot y_B^2 + \tfrac12 I_{hub}\dot\theta^2 +
//!   \tfrac12(a\dot y_B + b\dot\theta + \dot q)^TM_b(a\dot y_B + b\dot\theta + \dot q),
//!   \qquad U = \tfrac12 q^TKq.$$
//! No centre of mass, $I^*$ or $\delta$ enters the construction. Projected on assumed
//! modes, $q = \Phi\eta$ with $\Phi$ the nodal values and slopes of the $\phi_j$, it yields
//! the finite-element counterparts of the appendix' matrices ([`FeModel::project`]):
//! $X_1 = a^TM_b\Phi$, $X_2 = \Phi^TM_b\Phi$, $X_3 = b_Q^TM_b\Phi$, $X_4 = \Phi^TK\Phi$,
//! $\delta = -(b - c\,a)^TM_b\Phi$ with $c = a^TM_bb/\mathcal M$ and $b_Q = (r_k, 1)_k$.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use gyrobeam_numerics::{
    assemble_line, bending_stiffness, consistent_mass, integrate_linear, LinearIntegrator,
};

use crate::matrices::{generalized_frequencies_hz, HybridMatrices};
use crate::modes::CantileverMode;
use crate::response::TorqueProfile;
use crate::system::HubAppendage;
use crate::HybridError;

/// How the appendage's mass is discretised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MassModel {
    /// Point masses at the nodes, trapezoidal weights, no rotary inertia (appendix D).
    Lumped,
    /// Consistent Hermite-cubic element mass.
    Consistent,
}

/// The finite-element hub + appendage.
#[derive(Debug, Clone, PartialEq)]
pub struct FeModel {
    /// The system.
    pub system: HubAppendage,
    /// Number of elements $N$.
    pub elements: usize,
    /// Mass model.
    pub mass_model: MassModel,
    /// Beam nodal mass over all $2(N+1)$ nodal DOFs, root included.
    pub beam_mass: DMatrix<f64>,
    /// Beam stiffness over all $2(N+1)$ nodal DOFs.
    pub beam_stiffness: DMatrix<f64>,
    /// Node radii $r_k$ from the root \[m\].
    pub nodes_m: Vec<f64>,
}

/// A time history from the finite-element model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FeHistory {
    /// Times \[s\].
    pub t_s: Vec<f64>,
    /// Hub attitude $\theta$ \[rad\].
    pub hub_angle_rad: Vec<f64>,
    /// Hub rate [rad/s].
    pub hub_rate_rad_s: Vec<f64>,
    /// Tip deflection relative to the hub frame $w(l)$ \[m\].
    pub tip_deflection_m: Vec<f64>,
}

impl FeModel {
    /// Builds the model with `elements >= 1` elements.
    pub fn new(
        system: &HubAppendage,
        elements: usize,
        mass_model: MassModel,
    ) -> Result<Self, HybridError> {
        system.validate()?;
        if elements == 0 {
            return Err(HybridError::InvalidParameter {
                name: "elements".into(),
                value: 0.0,
                requirement: ">= 1",
            });
        }
        let a = &system.appendage;
        let n = elements;
        let h = a.length_m / n as f64;
        let dofs = 2 * (n + 1);
        let kb = assemble_line(n, &bending_stiffness(a.ei_n_m2, h));
        let mb = match mass_model {
            MassModel::Consistent => assemble_line(n, &consistent_mass(a.mass_per_length_kg_m, h)),
            MassModel::Lumped => {
                let mut mb = DMatrix::zeros(dofs, dofs);
                for e in 0..n {
                    mb[(2 * e, 2 * e)] += 0.5 * a.mass_per_length_kg_m * h;
                    mb[(2 * e + 2, 2 * e + 2)] += 0.5 * a.mass_per_length_kg_m * h;
                }
                mb
            }
        };
        Ok(FeModel {
            system: *system,
            elements: n,
            mass_model,
            beam_mass: mb,
            beam_stiffness: kb,
            nodes_m: (0..=n).map(|k| k as f64 * h).collect(),
        })
    }

    fn rigid_vectors(&self) -> (DVector<f64>, DVector<f64>, DVector<f64>) {
        let dofs = self.beam_mass.nrows();
        let r = self.system.hub.attachment_radius_m;
        let (mut a, mut b, mut bq) = (
            DVector::zeros(dofs),
            DVector::zeros(dofs),
            DVector::zeros(dofs),
        );
        for (k, rk) in self.nodes_m.iter().enumerate() {
            a[2 * k] = 1.0;
            b[2 * k] = r + rk;
            b[2 * k + 1] = 1.0;
            bq[2 * k] = *rk;
            bq[2 * k + 1] = 1.0;
        }
        (a, b, bq)
    }

    /// Mass and stiffness in $(y_B, \theta, q)$, $q$ the $2N$ free nodal DOFs.
    pub fn system_matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let (a, b, _) = self.rigid_vectors();
        let mb = &self.beam_mass;
        let free = mb.nrows() - 2;
        let dim = free + 2;
        let (ma, mbv) = (mb * &a, mb * &b);
        let mut m = DMatrix::zeros(dim, dim);
        let mut k = DMatrix::zeros(dim, dim);
        m[(0, 0)] = self.system.hub.mass_kg + a.dot(&ma);
        m[(0, 1)] = a.dot(&mbv);
        m[(1, 0)] = m[(0, 1)];
        m[(1, 1)] = self.system.hub.inertia_kg_m2 + b.dot(&mbv);
        for i in 0..free {
            m[(0, i + 2)] = ma[i + 2];
            m[(i + 2, 0)] = ma[i + 2];
            m[(1, i + 2)] = mbv[i + 2];
            m[(i + 2, 1)] = mbv[i + 2];
            for j in 0..free {
                m[(i + 2, j + 2)] = mb[(i + 2, j + 2)];
                k[(i + 2, j + 2)] = self.beam_stiffness[(i + 2, j + 2)];
            }
        }
        (m, k)
    }

    /// The finite-element counterparts of the appendix' matrices on the assumed `modes`.
    pub fn project(&self, modes: &[CantileverMode]) -> HybridMatrices {
        let (a, b, bq) = self.rigid_vectors();
        let mb = &self.beam_mass;
        let n = modes.len();
        let dofs = mb.nrows();
        let phi = DMatrix::from_fn(dofs, n, |i, j| modes[j].eval(self.nodes_m[i / 2])[i % 2]);
        let total = self.system.hub.mass_kg + (a.transpose() * mb * &a)[(0, 0)];
        let c = (a.transpose() * mb * &b)[(0, 0)] / total;
        let inertia =
            self.system.hub.inertia_kg_m2 + (b.transpose() * mb * &b)[(0, 0)] - total * c * c;
        let mphi = mb * &phi;
        let bo = &b - &a * c;
        HybridMatrices {
            total_mass_kg: total,
            inertia_star_kg_m2: inertia,
            x1: (a.transpose() * &mphi).transpose(),
            x2: phi.transpose() * &mphi,
            x3: (bq.transpose() * &mphi).transpose(),
            x4: phi.transpose() * &self.beam_stiffness * &phi,
            delta: -(bo.transpose() * &mphi).transpose(),
        }
    }

    /// Mass and stiffness with $y_B$ eliminated (no force on it), massless slopes
    /// condensed (lumped model), and, unless `keep_theta`, $\theta$ eliminated as well
    /// (no torque). Returns the matrices and the position of the tip deflection $w_N$.
    pub fn reduced(&self, keep_theta: bool) -> (DMatrix<f64>, DMatrix<f64>, usize) {
        let (m, k) = self.system_matrices();
        let dim = m.nrows();
        // Retained DOFs: theta (1), then w_k and (consistent only) w_k'.
        let keep: Vec<usize> = (1..dim)
            .filter(|&i| i < 2 || self.mass_model == MassModel::Consistent || i % 2 == 0)
            .collect();
        let drop: Vec<usize> = (2..dim).filter(|i| !keep.contains(i)).collect();
        let sub = |a: &DMatrix<f64>, r: &[usize], c: &[usize]| {
            DMatrix::from_fn(r.len(), c.len(), |i, j| a[(r[i], c[j])])
        };
        let mut kc = sub(&k, &keep, &keep);
        if !drop.is_empty() {
            let kbb = sub(&k, &drop, &drop);
            let kab = sub(&k, &keep, &drop);
            let x = kbb
                .lu()
                .solve(&kab.transpose())
                .expect("the clamped slope stiffness is nonsingular");
            kc -= &kab * x;
        }
        // Schur complement of y_B in the mass (y_B carries no force and no stiffness).
        let mut mc = sub(&m, &keep, &keep);
        let my = DVector::from_iterator(keep.len(), keep.iter().map(|&i| m[(0, i)]));
        mc -= &my * my.transpose() / m[(0, 0)];
        let tip = keep
            .iter()
            .position(|&i| i == dim - 2)
            .expect("tip deflection retained");
        if keep_theta {
            return (mc, kc, tip);
        }
        let mt = mc.column(0).into_owned();
        let mut me = mc
            .view((1, 1), (keep.len() - 1, keep.len() - 1))
            .into_owned();
        let row = mt.rows(1, keep.len() - 1).into_owned();
        me -= &row * row.transpose() / mt[0];
        let ke = kc
            .view((1, 1), (keep.len() - 1, keep.len() - 1))
            .into_owned();
        (me, ke, tip - 1)
    }

    /// The free-free elastic frequencies \[Hz\], ascending.
    pub fn free_free_frequencies_hz(&self) -> Result<Vec<f64>, HybridError> {
        let (m, k, _) = self.reduced(false);
        generalized_frequencies_hz(&k, &m, "finite-element free-free")
    }

    /// Integrates the response to `torque` over `steps` steps of `dt_s` with the implicit
    /// midpoint rule (`gyrobeam_numerics::integrate_linear`). The piecewise-constant torque is carried
    /// as an extra constant state, so within each segment the integration is that of a
    /// homogeneous linear system; torque jumps are moved to the nearest step.
    pub fn integrate_response(
        &self,
        torque: &TorqueProfile,
        dt_s: f64,
        steps: usize,
    ) -> Result<FeHistory, HybridError> {
        let (m, k, tip) = self.reduced(true);
        let n = m.nrows();
        let minv = m
            .clone()
            .cholesky()
            .ok_or(HybridError::SingularMass {
                which: "finite-element reduced",
            })?
            .inverse();
        let mut a = DMatrix::zeros(2 * n + 1, 2 * n + 1);
        let mk = -&minv * &k;
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = mk[(i, j)];
            }
            a[(n + i, 2 * n)] = minv[(i, 0)];
        }
        let mut state = DVector::zeros(2 * n + 1);
        let mut out = FeHistory {
            t_s: vec![0.0],
            hub_angle_rad: vec![0.0],
            hub_rate_rad_s: vec![0.0],
            tip_deflection_m: vec![0.0],
        };
        let mut breaks: Vec<usize> = torque
            .jump_times_s
            .iter()
            .map(|t| (t / dt_s).round() as usize)
            .filter(|&s| s < steps)
            .collect();
        breaks.push(steps);
        let mut done = 0;
        for &b in &breaks {
            state[2 * n] = torque.torque_n_m(done as f64 * dt_s + 0.5 * dt_s);
            if b > done {
                let ys = integrate_linear(
                    &a,
                    &state,
                    dt_s,
                    b - done,
                    LinearIntegrator::ImplicitMidpoint,
                )?;
                for (i, y) in ys.iter().enumerate().skip(1) {
                    out.t_s.push((done + i) as f64 * dt_s);
                    out.hub_angle_rad.push(y[0]);
                    out.hub_rate_rad_s.push(y[n]);
                    out.tip_deflection_m.push(y[tip]);
                }
                state = ys[ys.len() - 1].clone();
                done = b;
            }
        }
        Ok(out)
    }
}
