//! Out-of-plane bending ($u_2$, rigidity $EI_2$) of the free-free beam with the rotor as a
//! tip mass $M_R$ and tip rotary inertia $I_S$ (about the bending axis, which is the spin
//! axis), loaded by the reaction moment $I_S\dot\Omega$ of a spin-rate change (thesis
//! section 5.3, eqs. 5.26-5.27): the finite-element counterpart of
//! `gyrobeam_outofplane`'s full model, for the cross-check of the two.
//!
//! $N$ Hermite-cubic elements ([`gyrobeam_numerics::shape_functions`], plane-agnostic) with consistent mass,
//! coordinates $(u_2(z_i), u_2'(z_i))$; $M_R$ is added on $u_2(L)$, $I_S$ on $u_2'(L)$,
//! and the moment does virtual work $I_S\dot\Omega\,\delta u_2'(L)$, so
//! $M\ddot q + Kq = I_S\dot\Omega(t)\,e_{u_2'(L)}$. The reported rotations follow the
//! thesis' sign ($\theta = -u_2'$): tip rotation $-u_2'(L)$, and the structure rotation is
//! the rigid-rotation (Tisserand) component, $-\,r^TMq / r^TMr$ with $r$ the rigid
//! rotation $u_2 = z - z_c$ about the centre of mass.

use nalgebra::{DMatrix, DVector};

use gyrobeam_numerics::assemble_line;

use crate::integrate::{integrate, Integrator};
use crate::FeError;
use gyrobeam_numerics::{bending_stiffness, consistent_mass};

/// The out-of-plane FE model.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfPlaneModel {
    /// Mass matrix (beam, $M_R$, $I_S$).
    pub mass: DMatrix<f64>,
    /// Stiffness matrix ($EI_2$).
    pub stiffness: DMatrix<f64>,
    /// The spin inertia $I_S$ [kg m^2] (tip rotary inertia and forcing).
    pub spin_inertia_kg_m2: f64,
    /// Number of elements.
    pub elements: usize,
    /// Rigid rotation about the centre of mass in these coordinates.
    pub rigid_rotation: DVector<f64>,
}

/// Histories of the out-of-plane response.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfPlaneHistory {
    /// Times \[s\].
    pub t_s: Vec<f64>,
    /// $u_2(L)$ \[m\].
    pub tip_deflection_m: Vec<f64>,
    /// $-u_2'(L)$ \[rad\].
    pub tip_rotation_rad: Vec<f64>,
    /// Rigid-rotation (Tisserand) angle \[rad\].
    pub structure_rotation_rad: Vec<f64>,
}

impl OutOfPlaneModel {
    /// Builds the model of `model` with `elements >= 1` elements.
    pub fn new(model: &gyrobeam_pde::Model, elements: usize) -> Result<Self, FeError> {
        crate::error::require_elements(elements)?;
        let (b, r) = (&model.beam(), &model.rotor());
        let n = elements;
        let h = b.length_m / n as f64;
        let dofs = 2 * (n + 1);
        let mut m = assemble_line(n, &consistent_mass(b.mass_per_length_kg_m, h));
        let k = assemble_line(n, &bending_stiffness(b.ei_out_of_plane_n_m2, h));
        m[(2 * n, 2 * n)] += r.mass_kg;
        m[(2 * n + 1, 2 * n + 1)] += r.spin_inertia_kg_m2;
        let (mut t, mut rot) = (DVector::zeros(dofs), DVector::zeros(dofs));
        for i in 0..=n {
            t[2 * i] = 1.0;
            rot[2 * i] = i as f64 * h;
            rot[2 * i + 1] = 1.0;
        }
        let zc = (t.transpose() * &m * &rot)[(0, 0)] / (t.transpose() * &m * &t)[(0, 0)];
        Ok(OutOfPlaneModel {
            mass: m,
            stiffness: k,
            spin_inertia_kg_m2: r.spin_inertia_kg_m2,
            elements: n,
            rigid_rotation: rot - t * zc,
        })
    }

    /// The response from rest to the spin acceleration
    /// $\dot\Omega = \sum_k\Delta a_k H(t - t_k)$ (jumps moved to the nearest step), by
    /// the implicit midpoint rule with the piecewise-constant forcing as an extra
    /// constant state; every step is returned.
    pub fn response(
        &self,
        jump_times_s: &[f64],
        jumps_rad_s2: &[f64],
        dt_s: f64,
        steps: usize,
    ) -> Result<OutOfPlaneHistory, FeError> {
        let n = self.mass.nrows();
        let minv = self
            .mass
            .clone()
            .cholesky()
            .ok_or(FeError::SingularMass {
                which: "out-of-plane",
            })?
            .inverse();
        let mk = -&minv * &self.stiffness;
        let mut a = DMatrix::zeros(2 * n + 1, 2 * n + 1);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = mk[(i, j)];
            }
            // Unit forcing state = I_S dOmega/dt on u2'(L).
            a[(n + i, 2 * n)] = minv[(i, n - 1)];
        }
        let mr = &self.mass * &self.rigid_rotation;
        let rr = self.rigid_rotation.dot(&mr);
        let mut out = OutOfPlaneHistory {
            t_s: vec![],
            tip_deflection_m: vec![],
            tip_rotation_rad: vec![],
            structure_rotation_rad: vec![],
        };
        let mut push = |k: usize, y: &DVector<f64>| {
            out.t_s.push(k as f64 * dt_s);
            out.tip_deflection_m.push(y[n - 2]);
            out.tip_rotation_rad.push(-y[n - 1]);
            out.structure_rotation_rad.push(-mr.dot(&y.rows(0, n)) / rr);
        };
        let mut state = DVector::zeros(2 * n + 1);
        push(0, &state);
        let mut breaks: Vec<(usize, f64)> = jump_times_s
            .iter()
            .zip(jumps_rad_s2)
            .map(|(t, d)| ((t / dt_s).round() as usize, *d))
            .collect();
        breaks.push((steps, 0.0));
        let mut done = 0;
        for (b, jump) in breaks {
            let b = b.min(steps);
            if b > done {
                let ys = integrate(&a, &state, dt_s, b - done, Integrator::ImplicitMidpoint)?;
                for (i, y) in ys.iter().enumerate().skip(1) {
                    push(done + i, y);
                }
                state = ys[ys.len() - 1].clone();
                done = b;
            }
            state[2 * n] += self.spin_inertia_kg_m2 * jump;
        }
        Ok(out)
    }
}
