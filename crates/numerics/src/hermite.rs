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
