//! The joint matrices' parts: the structural pattern's cliques and the $6\times6$ mass
//! blocks of rigid bodies, rotors and CMGs.

use super::PreparedMember;
use crate::frame::{norm, Cmg, Frame, RigidBody, Rotor};
use crate::pattern::FreePattern;
use crate::rigid::skew_rows;

/// The cliques of the structural pattern: each member's free end freedoms, each node that
/// carries a rigid body, rotor or CMG, and each CMG's gimbal with its node's freedoms.
pub(super) fn cliques(
    frame: &Frame,
    dof: &[Option<usize>],
    members: &[PreparedMember],
) -> Vec<Vec<usize>> {
    let node = |j: usize| -> Vec<usize> { (0..6).filter_map(|d| dof[6 * j + d]).collect() };
    let mut out: Vec<Vec<usize>> = members
        .iter()
        .map(|m| m.dofs.iter().filter_map(|d| *d).collect())
        .collect();
    out.extend(frame.rigid_bodies.iter().map(|b| node(b.joint)));
    out.extend(frame.rotors.iter().map(|r| node(r.joint)));
    let nj = frame.joints.len();
    for (ci, c) in frame.cmgs.iter().enumerate() {
        let mut v = node(c.joint);
        v.extend(dof[6 * nj + ci]);
        out.push(v);
    }
    out
}

pub(super) fn unit(a: &[f64; 3]) -> [f64; 3] {
    let n = norm(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

/// The $6\times6$ joint mass block of a rigid body (offset centre of mass).
pub(crate) fn rigid_body_block(b: &RigidBody) -> [[f64; 6]; 6] {
    let c = skew_rows(&b.offset_m);
    let mut blk = [[0.0; 6]; 6];
    for p in 0..3 {
        blk[p][p] = b.mass_kg;
        for q in 0..3 {
            blk[p][3 + q] = -b.mass_kg * c[p][q];
            blk[3 + p][q] = b.mass_kg * c[p][q];
            // I - m [c]x [c]x
            let mut cc = 0.0;
            for k in 0..3 {
                cc += c[p][k] * c[k][q];
            }
            blk[3 + p][3 + q] = b.inertia_kg_m2[p][q] - b.mass_kg * cc;
        }
    }
    blk
}

/// The $6\times6$ joint mass block of a rotor.
pub(crate) fn rotor_block(r: &Rotor) -> [[f64; 6]; 6] {
    let a = unit(&r.axis);
    let mut blk = [[0.0; 6]; 6];
    for p in 0..3 {
        blk[p][p] = r.mass_kg;
        for q in 0..3 {
            let delta = if p == q { 1.0 } else { 0.0 };
            blk[3 + p][3 + q] = r.transverse_inertia_kg_m2 * (delta - a[p] * a[q])
                + r.spin_inertia_kg_m2 * a[p] * a[q];
        }
    }
    blk
}

/// The $6\times6$ joint mass block of a CMG, its gimbal coupling $I_T + J_g$ and unit
/// gimbal axis ($M_{\theta\delta} = (I_T + J_g)g$, $M_{\delta\delta} = I_T + J_g$).
pub(crate) fn cmg_block(c: &Cmg) -> ([[f64; 6]; 6], f64, [f64; 3]) {
    let (gax, s0, _) = c.axes();
    let mut blk = [[0.0; 6]; 6];
    for p in 0..3 {
        blk[p][p] = c.mass_kg;
        for q in 0..3 {
            let delta = if p == q { 1.0 } else { 0.0 };
            blk[3 + p][3 + q] = c.transverse_inertia_kg_m2 * (delta - s0[p] * s0[q])
                + c.spin_inertia_kg_m2 * s0[p] * s0[q]
                + c.gimbal_inertia_kg_m2 * gax[p] * gax[q];
        }
    }
    (
        blk,
        c.transverse_inertia_kg_m2 + c.gimbal_inertia_kg_m2,
        gax,
    )
}

/// Joint mass matrix on the pattern: rigid bodies with offsets, rotor masses and inertias.
pub(super) fn joint_mass(frame: &Frame, dof: &[Option<usize>], pat: &FreePattern) -> Vec<f64> {
    let mut m = vec![0.0; pat.nnz()];
    let add = |m: &mut Vec<f64>, joint: usize, blk: &[[f64; 6]; 6]| {
        for p in 0..6 {
            for q in 0..6 {
                if let (Some(i), Some(j)) = (dof[6 * joint + p], dof[6 * joint + q]) {
                    m[pat.index(i, j)] += blk[p][q];
                }
            }
        }
    };
    for b in &frame.rigid_bodies {
        add(&mut m, b.joint, &rigid_body_block(b));
    }
    for r in &frame.rotors {
        add(&mut m, r.joint, &rotor_block(r));
    }
    let nj = frame.joints.len();
    for (ci, c) in frame.cmgs.iter().enumerate() {
        let (blk, coupling, gax) = cmg_block(c);
        add(&mut m, c.joint, &blk);
        if let Some(d) = dof[6 * nj + ci] {
            m[pat.index(d, d)] += coupling;
            for p in 0..3 {
                if let Some(i) = dof[6 * c.joint + 3 + p] {
                    m[pat.index(i, d)] += coupling * gax[p];
                    m[pat.index(d, i)] += coupling * gax[p];
                }
            }
        }
    }
    m
}
