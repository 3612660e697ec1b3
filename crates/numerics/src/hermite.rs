//! The uniform Hermite-cubic beam element of length $h$ and its assembly on a line.
//!
//! The shape functions are those of the thesis' eqs. (6.10)-(6.13),
//! $N_1 = 3\xi'^2 - 2\xi'^3$, $N_2 = x\,\xi'^2$, $N_3 = 3\xi^2 - 2\xi^3$,
//! $N_4 = (x - h)\xi^2$ with $\xi = x/h$, $\xi' = 1 - \xi$, acting on the end values
//! $(w_1, w_1', w_2, w_2')$. All matrices below are the exact integrals (checked in the unit
//! tests by Gauss quadrature of the shape functions, an independent route). They serve
//! bending in either plane and, with [`derivative_gram`], Hermite-cubic torsion.

use nalgebra::DMatrix;

/// A $4\times4$ element matrix.
pub type ElementMatrix = [[f64; 4]; 4];

/// Bending stiffness $k_{ij} = \int_0^h EI N_i'' N_j''\,dx$ (the thesis' eq. 6.14; its
/// eq. 6.9 prints first derivatives, which would be the matrix of [`derivative_gram`]).
pub fn bending_stiffness(ei_n_m2: f64, h_m: f64) -> ElementMatrix {
    let c = ei_n_m2 / h_m.powi(3);
    let h = h_m;
    [
        [12.0 * c, 6.0 * h * c, -12.0 * c, 6.0 * h * c],
        [6.0 * h * c, 4.0 * h * h * c, -6.0 * h * c, 2.0 * h * h * c],
        [-12.0 * c, -6.0 * h * c, 12.0 * c, -6.0 * h * c],
        [6.0 * h * c, 2.0 * h * h * c, -6.0 * h * c, 4.0 * h * h * c],
    ]
}

/// Consistent mass $\int_0^h \rho N_i N_j\,dx$ for a line density $\rho$ (kg/m for bending,
/// kg m for torsion with $\rho = I_P$).
pub fn consistent_mass(rho: f64, h_m: f64) -> ElementMatrix {
    let c = rho * h_m / 420.0;
    let h = h_m;
    [
        [156.0 * c, 22.0 * h * c, 54.0 * c, -13.0 * h * c],
        [
            22.0 * h * c,
            4.0 * h * h * c,
            13.0 * h * c,
            -3.0 * h * h * c,
        ],
        [54.0 * c, 13.0 * h * c, 156.0 * c, -22.0 * h * c],
        [
            -13.0 * h * c,
            -3.0 * h * h * c,
            -22.0 * h * c,
            4.0 * h * h * c,
        ],
    ]
}

/// $\int_0^h k\, N_i' N_j'\,dx$: the stiffness of a Hermite-cubic torsion element with
/// $k = GJ$ (end values $\psi_1, \psi_1', \psi_2, \psi_2'$).
pub fn derivative_gram(k: f64, h_m: f64) -> ElementMatrix {
    let c = k / (30.0 * h_m);
    let h = h_m;
    [
        [36.0 * c, 3.0 * h * c, -36.0 * c, 3.0 * h * c],
        [3.0 * h * c, 4.0 * h * h * c, -3.0 * h * c, -h * h * c],
        [-36.0 * c, -3.0 * h * c, 36.0 * c, -3.0 * h * c],
        [3.0 * h * c, -h * h * c, -3.0 * h * c, 4.0 * h * h * c],
    ]
}

/// The Hermite shape functions and their first two derivatives at $x \in [0, h]$:
/// `[N, N', N'']` each of four entries.
pub fn shape_functions(x: f64, h: f64) -> [[f64; 4]; 3] {
    let s = x / h;
    let n = [
        1.0 - 3.0 * s * s + 2.0 * s.powi(3),
        x * (1.0 - s).powi(2),
        3.0 * s * s - 2.0 * s.powi(3),
        (x - h) * s * s,
    ];
    let d1 = [
        (-6.0 * s + 6.0 * s * s) / h,
        (1.0 - s).powi(2) - 2.0 * s * (1.0 - s),
        (6.0 * s - 6.0 * s * s) / h,
        2.0 * s * (x - h) / h + s * s,
    ];
    let d2 = [
        (-6.0 + 12.0 * s) / (h * h),
        (-4.0 + 6.0 * s) / h,
        (6.0 - 12.0 * s) / (h * h),
        (6.0 * s - 2.0) / h,
    ];
    [n, d1, d2]
}

/// Adds the element matrix `ke` of each of `elements` elements into a global matrix
/// through `dof_map(e)`, the global indices of element `e`'s four end values:
/// `add(p, q, ke[i][j])` for every entry, in element order.
pub fn scatter_elements(
    elements: usize,
    ke: &ElementMatrix,
    dof_map: impl Fn(usize) -> [usize; 4],
    mut add: impl FnMut(usize, usize, f64),
) {
    for e in 0..elements {
        let dofs = dof_map(e);
        for i in 0..4 {
            for j in 0..4 {
                add(dofs[i], dofs[j], ke[i][j]);
            }
        }
    }
}

/// The global matrix of `elements` equal elements in a line, coordinates
/// $(w_0, w_0', w_1, w_1', \dots)$ at the $N + 1$ nodes: a $2(N+1)$ square matrix.
pub fn assemble_line(elements: usize, ke: &ElementMatrix) -> DMatrix<f64> {
    let dofs = 2 * (elements + 1);
    let mut k = DMatrix::zeros(dofs, dofs);
    scatter_elements(
        elements,
        ke,
        |e| [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3],
        |p, q, v| k[(p, q)] += v,
    );
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 5-point Gauss-Legendre on [0, h]: exact for the degree-6 products here.
    fn gauss(h: f64, f: impl Fn(f64) -> f64) -> f64 {
        crate::integrate_gauss_n(f, 0.0, h, 1, 5)
    }

    #[test]
    fn closed_form_matrices_equal_quadrature_of_shape_functions() {
        let h = 0.7;
        let (km, mm, gm) = (
            bending_stiffness(3.0, h),
            consistent_mass(2.0, h),
            derivative_gram(5.0, h),
        );
        for i in 0..4 {
            for j in 0..4 {
                let k = gauss(h, |x| {
                    let s = shape_functions(x, h);
                    3.0 * s[2][i] * s[2][j]
                });
                let m = gauss(h, |x| {
                    let s = shape_functions(x, h);
                    2.0 * s[0][i] * s[0][j]
                });
                let g = gauss(h, |x| {
                    let s = shape_functions(x, h);
                    5.0 * s[1][i] * s[1][j]
                });
                assert!((k - km[i][j]).abs() < 1e-10 * km[0][0].abs(), "K {i}{j}");
                assert!((m - mm[i][j]).abs() < 1e-12 * mm[0][0].abs(), "M {i}{j}");
                assert!((g - gm[i][j]).abs() < 1e-12 * gm[0][0].abs(), "G {i}{j}");
            }
        }
    }

    #[test]
    fn assembly_sums_overlapping_corners() {
        let ke = bending_stiffness(2.0, 0.5);
        let k = assemble_line(3, &ke);
        assert_eq!(k.nrows(), 8);
        // Interior node: sum of the (2,2) corner of one element and the (0,0) of the next.
        assert_eq!(k[(2, 2)].to_bits(), (ke[2][2] + ke[0][0]).to_bits());
        assert_eq!(k[(0, 0)].to_bits(), ke[0][0].to_bits());
        assert_eq!(k[(7, 7)].to_bits(), ke[3][3].to_bits());
        assert_eq!(k[(0, 4)].to_bits(), 0f64.to_bits());
        // Rigid motions w = 1 and w = z cost no strain energy.
        let z: Vec<f64> = (0..8)
            .map(|i| if i % 2 == 0 { 0.25 * i as f64 } else { 1.0 })
            .collect();
        let one: Vec<f64> = (0..8).map(|i| if i % 2 == 0 { 1.0 } else { 0.0 }).collect();
        for v in [z, one] {
            let kv = &k * nalgebra::DVector::from_vec(v);
            assert!(kv.amax() < 1e-12 * ke[0][0], "{kv}");
        }
    }

    #[test]
    fn shape_function_derivatives_match_finite_differences() {
        let (h, x, e) = (1.3, 0.41, 1e-6);
        let s = shape_functions(x, h);
        let (p, m) = (shape_functions(x + e, h), shape_functions(x - e, h));
        for i in 0..4 {
            assert!((s[1][i] - (p[0][i] - m[0][i]) / (2.0 * e)).abs() < 1e-8);
            assert!((s[2][i] - (p[1][i] - m[1][i]) / (2.0 * e)).abs() < 1e-7);
        }
    }
}
