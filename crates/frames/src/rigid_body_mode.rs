//! The rigid-body-mode frame (sections 2.3, 3.2): the frame relative to which the
//! deformation has no rotational rigid-body modal coordinate.
//!
//! The rotational rigid-body mode of a planar body is $\phi^0 = \hat e_3\times\bar\rho$
//! (eq. 3.8). Expanding the displacement measured in a trial frame at angle $\beta$,
//! $u_f = R(-\beta)\rho - \bar\rho$, its modal coordinate is the mass-weighted projection
//! $$\eta_0(\beta) = \frac{\sum m\,\phi^0\cdot u_f}{\sum m\,|\phi^0|^2}
//!   = \frac{\sum m\,\bar\rho\times u_f}{\sum m|\bar\rho|^2},$$
//! and the frame is the root $\eta_0(\beta) = 0$ (eq. 3.23), found here by the secant
//! method from the previous path point. Since $\bar\rho\times\bar\rho = 0$ the condition
//! equals the integrated Buckens condition, so this frame coincides with
//! [`crate::buckens`] at every deformation, and with the Tisserand frame to first order;
//! computing it from the modal definition is an independent check of both.

use crate::body::{mass_properties, DeformationPath, PlanarBody};
use crate::FramesError;

/// The rotational rigid-body modal coordinate $\eta_0$ \[rad\] of the deformation at path
/// parameter `s` seen from a frame at angle `beta` (eq. 3.25 with $\phi^0$ of eq. 3.8).
pub fn modal_coordinate(body: &PlanarBody, path: &dyn DeformationPath, s: f64, beta: f64) -> f64 {
    let n = body.len();
    let mut u = vec![[0.0; 2]; n];
    path.displacement(s, &mut u);
    let r = body.positions(&u);
    let rb = body.stations();
    let m = body.masses();
    let c = mass_properties(&m, &r).centre_m;
    let cb = mass_properties(&m, &rb).centre_m;
    let (cs, sn) = (beta.cos(), beta.sin());
    let (mut num, mut den) = (0.0, 0.0);
    for k in 0..n {
        let (px, py) = (r[k][0] - c[0], r[k][1] - c[1]);
        // Components of rho in the trial frame.
        let (fx, fy) = (cs * px + sn * py, -sn * px + cs * py);
        let (bx, by) = (rb[k][0] - cb[0], rb[k][1] - cb[1]);
        let (ux, uy) = (fx - bx, fy - by);
        num += m[k] * (bx * uy - by * ux);
        den += m[k] * (bx * bx + by * by);
    }
    num / den
}

/// Rigid-body-mode angles \[rad\] at each of `at`, by continuation along the path.
pub fn angles(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    at: &[f64],
) -> Result<Vec<f64>, FramesError> {
    let mut order: Vec<usize> = (0..at.len()).collect();
    order.sort_by(|&i, &j| at[i].total_cmp(&at[j]));
    let mut out = vec![0.0; at.len()];
    let (mut s0, mut beta) = (0.0_f64, 0.0_f64);
    for i in order {
        for k in 1..=16 {
            let s = s0 + (at[i] - s0) * k as f64 / 16.0;
            // Secant iteration on eta_0(beta) = 0 from the previous root.
            let (mut b0, mut b1) = (beta, beta + 1e-3);
            let (mut f0, mut f1) = (
                modal_coordinate(body, path, s, b0),
                modal_coordinate(body, path, s, b1),
            );
            for _ in 0..60 {
                if f1.abs() < 1e-15 || (f1 - f0).abs() < 1e-300 {
                    break;
                }
                let b2 = b1 - f1 * (b1 - b0) / (f1 - f0);
                b0 = b1;
                f0 = f1;
                b1 = b2;
                f1 = modal_coordinate(body, path, s, b1);
                if (b1 - b0).abs() < 1e-15 {
                    break;
                }
            }
            if !b1.is_finite() {
                return Err(FramesError::DegenerateInertia {
                    polar_kg_m2: 0.0,
                    parameter: s,
                });
            }
            beta = b1;
        }
        s0 = at[i];
        out[i] = beta;
    }
    Ok(out)
}
