//! The consistent discretisation: $N$ Hermite-cubic elements with consistent mass for
//! bending and for torsion, the rotor exactly at $z = L$.
//!
//! Bending coordinates are $(u_1(z_i), u_1'(z_i))_{i=0..N}$, torsion coordinates
//! $(\psi(z_i), \psi'(z_i))_{i=0..N}$ at the nodes $z_i = iL/N$. The element matrices are
//! `gyrobeam_numerics`' Hermite element ([`gyrobeam_numerics::consistent_mass`],
//! [`gyrobeam_numerics::bending_stiffness`], [`gyrobeam_numerics::derivative_gram`]); the
//! rotor adds $M_R$ to $u_1(L)$, $I_T$ to $u_1'(L)$ and to $\psi(L)$ (kinetic energy 5.18
//! with the spin frozen). Hermite cubics are conforming for both the fourth-order bending
//! and the second-order torsion operator, and they reproduce rigid motions exactly, so the
//! frequencies converge from above, at
//! $O(h^4)$ for bending and $O(h^6)$ for torsion (energy-norm rates $h^2$ and $h^3$,
//! squared); the convergence study in [`crate::convergence`] measures the rates.

use nalgebra::{DMatrix, DVector};

use gyrobeam_numerics::assemble_line;

use crate::structure::{Discretisation, MatrixPair, StructuralModel};
use crate::FeError;
use gyrobeam_numerics::{bending_stiffness, consistent_mass, derivative_gram};

/// The most consistent elements the command line (`--elements`) and the Python package
/// accept: every analysis of the mesh makes dense eigensolves of its whole order.
pub const MAX_ELEMENTS: usize = 256;

/// Builds the consistent model with `elements >= 1` elements.
pub fn consistent_model(
    model: &gyrobeam_pde::Model,
    elements: usize,
) -> Result<StructuralModel, FeError> {
    crate::error::require_elements(elements)?;
    let b = &model.beam();
    let r = &model.rotor();
    let n = elements;
    let h = b.length_m / n as f64;
    let dofs = 2 * (n + 1);
    let assemble = |ke: [[f64; 4]; 4]| assemble_line(n, &ke);
    let mut mb = assemble(consistent_mass(b.mass_per_length_kg_m, h));
    let kb = assemble(bending_stiffness(b.ei_in_plane_n_m2, h));
    let mut mt = assemble(consistent_mass(b.polar_inertia_per_length_kg_m, h));
    let kt = assemble(derivative_gram(b.gj_n_m2, h));
    mb[(2 * n, 2 * n)] += r.mass_kg;
    mb[(2 * n + 1, 2 * n + 1)] += r.transverse_inertia_kg_m2;
    mt[(2 * n, 2 * n)] += r.transverse_inertia_kg_m2;
    let stations: Vec<f64> = (0..=n).map(|i| i as f64 * h).collect();
    let select = |offset: usize| {
        let mut s = DMatrix::zeros(n + 1, dofs);
        for i in 0..=n {
            s[(i, 2 * i + offset)] = 1.0;
        }
        s
    };
    let mut translation = DVector::zeros(dofs);
    let mut rotation = DVector::zeros(dofs);
    let mut twist = DVector::zeros(dofs);
    for i in 0..=n {
        translation[2 * i] = 1.0;
        rotation[2 * i] = stations[i];
        rotation[2 * i + 1] = 1.0;
        twist[2 * i] = 1.0;
    }
    Ok(StructuralModel {
        model: *model,
        discretisation: Discretisation::Consistent { elements: n },
        bending_projection: mb.clone(),
        torsion_projection: mt.clone(),
        torsion_slopes: true,
        bending: MatrixPair {
            mass: mb,
            stiffness: kb,
        },
        torsion: MatrixPair {
            mass: mt,
            stiffness: kt,
        },
        tip_slope_dof: 2 * n + 1,
        tip_twist_dof: 2 * n,
        displacement_map: select(0),
        slope_map: select(1),
        twist_map: select(0),
        stations_m: stations,
        rigid_translation: translation,
        rigid_rotation: rotation,
        rigid_twist: twist,
        rotor_position_m: b.length_m,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::quad;

    #[test]
    fn rigid_motions_cost_no_strain_energy_and_carry_the_right_mass() {
        let m = gyrobeam_pde::Model::thesis();
        let s = consistent_model(&m, 7).unwrap();
        for v in [&s.rigid_translation, &s.rigid_rotation] {
            assert!((&s.bending.stiffness * v).norm() < 1e-9);
        }
        assert!((&s.torsion.stiffness * &s.rigid_twist).norm() < 1e-9);
        // Total mass m L + M_R, exactly (consistent mass integrates constants exactly).
        assert!((s.total_mass_kg() - (150.0 + 5.236)).abs() < 1e-10);
        // I_3 = I_P L + I_T.
        let i3 = quad(&s.torsion.mass, &s.rigid_twist);
        assert!((i3 - (25.0 + 0.5818)).abs() < 1e-10);
    }
}
