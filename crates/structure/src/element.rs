//! The 12-dof Euler-Bernoulli space-frame element (consistent mass).
//!
//! Local dofs $(u_1, v_1, w_1, \theta_{x1}, \theta_{y1}, \theta_{z1}, u_2, \dots, \theta_{z2})$
//! along the member's local axes (x from node 1 to node 2). Axial and torsion fields are
//! linear, bending fields cubic Hermite with $\theta_z = v'$ and $\theta_y = -w'$. Mass is
//! consistent: $mL/6$ (2 1; 1 2) axial, $I_P L/6$ (2 1; 1 2) torsion, $mL/420$ (156, 22L,
//! 54, -13L; ...) in bending (no section rotary inertia, no shear).

use nalgebra::SMatrix;

/// A 12 x 12 element matrix.
pub type Matrix12 = SMatrix<f64, 12, 12>;

/// Local stiffness and mass of a member element of length `l` \[m\].
#[allow(clippy::too_many_arguments)]
pub(crate) fn local_matrices(
    l: f64,
    m: f64,
    ea: f64,
    ei_y: f64,
    ei_z: f64,
    gj: f64,
    ip: f64,
) -> (Matrix12, Matrix12) {
    let mut k = Matrix12::zeros();
    let mut mm = Matrix12::zeros();
    let put = |a: &mut Matrix12, idx: &[usize], vals: &[f64], s: f64| {
        let n = idx.len();
        for r in 0..n {
            for c in 0..n {
                a[(idx[r], idx[c])] += s * vals[r * n + c];
            }
        }
    };
    // Axial and torsion: two-node linear elements.
    put(&mut k, &[0, 6], &[1.0, -1.0, -1.0, 1.0], ea / l);
    put(&mut mm, &[0, 6], &[2.0, 1.0, 1.0, 2.0], m * l / 6.0);
    put(&mut k, &[3, 9], &[1.0, -1.0, -1.0, 1.0], gj / l);
    put(&mut mm, &[3, 9], &[2.0, 1.0, 1.0, 2.0], ip * l / 6.0);
    // Bending with deflection v along local y (rigidity ei_y), theta_z = v'.
    let l2 = l * l;
    let kb = |s: f64| {
        [
            12.0,
            6.0 * l * s,
            -12.0,
            6.0 * l * s, //
            6.0 * l * s,
            4.0 * l2,
            -6.0 * l * s,
            2.0 * l2, //
            -12.0,
            -6.0 * l * s,
            12.0,
            -6.0 * l * s, //
            6.0 * l * s,
            2.0 * l2,
            -6.0 * l * s,
            4.0 * l2,
        ]
    };
    let mb = |s: f64| {
        [
            156.0,
            22.0 * l * s,
            54.0,
            -13.0 * l * s, //
            22.0 * l * s,
            4.0 * l2,
            13.0 * l * s,
            -3.0 * l2, //
            54.0,
            13.0 * l * s,
            156.0,
            -22.0 * l * s, //
            -13.0 * l * s,
            -3.0 * l2,
            -22.0 * l * s,
            4.0 * l2,
        ]
    };
    put(&mut k, &[1, 5, 7, 11], &kb(1.0), ei_y / (l2 * l));
    put(&mut mm, &[1, 5, 7, 11], &mb(1.0), m * l / 420.0);
    // Deflection w along local z (rigidity ei_z), theta_y = -w': the same with L -> -L.
    put(&mut k, &[2, 4, 8, 10], &kb(-1.0), ei_z / (l2 * l));
    put(&mut mm, &[2, 4, 8, 10], &mb(-1.0), m * l / 420.0);
    (k, mm)
}

/// $T$ with local = $T$ global: the rows of `axes` on each of the four 3-blocks.
pub(crate) fn rotation(axes: &[[f64; 3]; 3]) -> Matrix12 {
    let mut t = Matrix12::zeros();
    for b in 0..4 {
        for r in 0..3 {
            for c in 0..3 {
                t[(3 * b + r, 3 * b + c)] = axes[r][c];
            }
        }
    }
    t
}
