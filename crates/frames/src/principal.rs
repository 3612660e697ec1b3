//! The principal-axis frame: zero product of inertia (eq. 2.7, 2.37).
//!
//! In the plane, with second moments $J_{ij} = \int\rho_i\rho_j\,dm$ about the centre of
//! mass in body axes, the frame turned by $\beta$ has product
//! $J_{12}\cos2\beta - \tfrac12(J_{11}-J_{22})\sin2\beta$, which vanishes at
//! $$\beta_P = \tfrac12\operatorname{atan2}(2J_{12},\,J_{11}-J_{22})\pmod{\pi/2}.$$
//! The angle is tracked continuously along the path and reported relative to the
//! undeformed principal axes, so $\beta_P(0) = 0$ like the other frames.
//!
//! To first order for a body whose undeformed stations lie on a line (a slender beam, the
//! section 2.4 example), $J_{12}\approx\int x\,u_2\,dm$ and $J_{11}-J_{22}\approx\int x^2dm$,
//! so $\beta_P \approx \int x u_2\,dm/\int x^2dm$: the Buckens (first-order Tisserand)
//! angle. The two frames separate only at second order for such bodies.

use crate::body::{DeformationPath, PlanarBody};
use crate::track::tracked;
use crate::FramesError;

/// $\tfrac12\operatorname{atan2}(2J_{12}, J_{11}-J_{22})$ at path parameter `s`.
pub fn axis_angle(body: &PlanarBody, path: &dyn DeformationPath, s: f64) -> f64 {
    let mut u = vec![[0.0; 2]; body.len()];
    path.displacement(s, &mut u);
    let p = body.mass_properties(&body.positions(&u));
    let [xx, yy, xy] = p.second_moments_kg_m2;
    0.5 * (2.0 * xy).atan2(xx - yy)
}

/// Principal-axis angles $\beta_P(s)$ \[rad\] at each of `at`, relative to the undeformed
/// principal axes. Fails if the undeformed body is isotropic in the plane.
pub fn angles(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    at: &[f64],
) -> Result<Vec<f64>, FramesError> {
    let p = body.mass_properties(&body.stations());
    let [xx, yy, xy] = p.second_moments_kg_m2;
    let scale = xx + yy;
    if ((xx - yy).abs() + 2.0 * xy.abs()) <= 1e-12 * scale {
        return Err(FramesError::IsotropicInertia {
            moment_kg_m2: 0.5 * scale,
        });
    }
    tracked(
        &|s| Ok(axis_angle(body, path, s)),
        at,
        std::f64::consts::PI,
        16,
    )
}
