//! Undamped natural frequencies from a Hermitian eigenvalue problem.
//!
//! In the scaled state $s = (u, \Lambda^{1/2}\eta, \dot\eta)$ the undamped matrix
//!
//! $$A = \begin{pmatrix}-G_{RR} & 0 & -G_{Re}\\ 0 & 0 & \Lambda^{1/2}\\ -G_{eR} & -\Lambda^{1/2} & -G_{ee}\end{pmatrix}$$
//!
//! is real and skew ($\hat G$ is skew), so $-iA$ is Hermitian with eigenvalues $\pm\omega$.
//! Its null space is $\{(u, -\Lambda^{-1/2}G_{eR}u, 0) : G_{RR}u = 0\}$ (decided on the small
//! $G_{RR}$ as in [`crate::state`]); on its orthogonal complement (invariant: the range of a
//! skew matrix) the nonzero eigenvalues come in $\pm$ pairs, and the listed frequencies are
//! the upper half, taken by position. Requires $\Lambda > 0$ (a structure).

use nalgebra::DMatrix;
use num_complex::Complex64;

use crate::eigen::{complement, null_space};
use crate::modal::ModalModel;
use crate::ResponseError;

/// Listed undamped frequencies \[rad/s\], ascending, and the number of exact zero
/// eigenvalues deflated.
pub fn undamped_frequencies(
    modal: &ModalModel,
    spins_rad_s: &[f64],
) -> Result<(Vec<f64>, usize), ResponseError> {
    let (nr, ne) = (modal.rigid(), modal.elastic());
    if let Some((j, &l)) = modal
        .eigenvalues
        .iter()
        .enumerate()
        .find(|(_, &l)| l.is_nan() || l <= 0.0)
    {
        return Err(ResponseError::InvalidArgument {
            name: format!("elastic eigenvalue {j}").into(),
            value: l,
            requirement: "> 0 for the Hermitian frequency solve",
        });
    }
    let m = nr + ne;
    let mut g = DMatrix::zeros(m, m);
    let mut scale = 0.0;
    for (gr, &w) in modal.gyroscopic.iter().zip(spins_rad_s) {
        g += gr * w;
        scale += w.abs() * gr.view((0, 0), (nr, nr)).norm();
    }
    let n = nr + 2 * ne;
    let sq: Vec<f64> = modal.eigenvalues.iter().map(|l| l.sqrt()).collect();
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((0, 0), (nr, nr))
        .copy_from(&(-g.view((0, 0), (nr, nr))));
    a.view_mut((0, nr + ne), (nr, ne))
        .copy_from(&(-g.view((0, nr), (nr, ne))));
    a.view_mut((nr + ne, 0), (ne, nr))
        .copy_from(&(-g.view((nr, 0), (ne, nr))));
    a.view_mut((nr + ne, nr + ne), (ne, ne))
        .copy_from(&(-g.view((nr, nr), (ne, ne))));
    for j in 0..ne {
        a[(nr + j, nr + ne + j)] = sq[j];
        a[(nr + ne + j, nr + j)] = -sq[j];
    }
    let grr = g.view((0, 0), (nr, nr)).into_owned();
    let null = null_space(&grr, 1e-10 * scale);
    let nz = null.ncols();
    let mut x0 = DMatrix::zeros(n, nz);
    for k in 0..nz {
        let u = null.column(k);
        x0.view_mut((0, k), (nr, 1)).copy_from(&u);
        let gu = g.view((nr, 0), (ne, nr)) * u;
        for j in 0..ne {
            x0[(nr + j, k)] = -gu[j] / sq[j];
        }
    }
    // Orthonormalise the null vectors before taking the complement.
    let q0 = if nz > 0 {
        nalgebra::linalg::QR::new(x0).q()
    } else {
        DMatrix::zeros(n, 0)
    };
    let w = complement(&q0);
    let ac = w.transpose() * &a * &w;
    let h = ac.map(|x| Complex64::new(0.0, -x));
    let h = (&h + h.adjoint()) * Complex64::new(0.5, 0.0);
    // A model whose every state is a rigid null vector (a lone free rigid body) has no
    // elastic frequency: the empty spectrum (nalgebra refuses an empty matrix).
    let mut ev: Vec<f64> = if h.nrows() == 0 {
        Vec::new()
    } else {
        h.symmetric_eigenvalues().iter().copied().collect()
    };
    ev.sort_by(f64::total_cmp);
    let half = ev.len() / 2;
    Ok((ev[ev.len() - half..].to_vec(), nz))
}
