//! Finite-element assembly.

use nalgebra::Matrix6;

use crate::model::StructureModel;

fn skew(v: [f64; 3]) -> nalgebra::Matrix3<f64> {
    nalgebra::Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

/// The 6x6 mass of everything attached to node `node` (rigid bodies, rotors, CMGs with
/// their gimbal frames), on the node's (ux, uy, uz, rx, ry, rz), global axes.
///
/// A rigid body of mass $m$ and inertia $J$ with centre of mass at offset $d$ contributes
/// $\begin{pmatrix} m 1 & -m[d]_\times \\ m[d]_\times & J + m[d]_\times^T[d]_\times\end{pmatrix}$;
/// a rotor $m 1$ and $I_T(1 - aa^T) + I_S aa^T$; a CMG in addition $J_g g g^T$.
pub fn node_lumped_mass(model: &StructureModel, node: usize) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    let eye = nalgebra::Matrix3::identity();
    for b in model.rigid_bodies().iter().filter(|b| b.node == node) {
        let d = skew(b.offset_m);
        let j = nalgebra::Matrix3::from_fn(|r, c| b.inertia_kg_m2[r][c]);
        let mm = b.mass_kg;
        m.fixed_view_mut::<3, 3>(0, 0).add_assign(&(eye * mm));
        m.fixed_view_mut::<3, 3>(0, 3).add_assign(&(-d * mm));
        m.fixed_view_mut::<3, 3>(3, 0).add_assign(&(d * mm));
        m.fixed_view_mut::<3, 3>(3, 3)
            .add_assign(&(j + d.transpose() * d * mm));
    }
    let spinning = |axis: [f64; 3], mass: f64, is: f64, it: f64, m: &mut Matrix6<f64>| {
        let a = nalgebra::Vector3::from(axis);
        let aa = a * a.transpose();
        m.fixed_view_mut::<3, 3>(0, 0).add_assign(&(eye * mass));
        m.fixed_view_mut::<3, 3>(3, 3)
            .add_assign(&((eye - aa) * it + aa * is));
    };
    for r in model.rotors().iter().filter(|r| r.node == node) {
        spinning(
            r.axis,
            r.mass_kg,
            r.spin_inertia_kg_m2,
            r.transverse_inertia_kg_m2,
            &mut m,
        );
    }
    for c in model.cmgs().iter().filter(|c| c.node == node) {
        spinning(
            c.spin_axis,
            c.mass_kg,
            c.spin_inertia_kg_m2,
            c.transverse_inertia_kg_m2,
            &mut m,
        );
        let g = nalgebra::Vector3::from(c.gimbal_axis);
        m.fixed_view_mut::<3, 3>(3, 3)
            .add_assign(&(g * g.transpose() * c.gimbal_inertia_kg_m2));
    }
    m
}

use std::ops::AddAssign;
