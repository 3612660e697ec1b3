//! The Tisserand frame: zero internal angular momentum (eqs. 2.8, 2.16-2.18), integrated
//! along the deformation path.
//!
//! With $\rho$ measured from the centre of mass and its rate taken in the body axes
//! $\hat b$, the internal angular momentum relative to a frame turning at $\dot\beta$ from
//! $\hat b$ is $\int\rho\times\dot\rho\,dm - I_{33}\dot\beta$ (eq. 2.2-2.3 in the plane).
//! Setting it to zero gives the Pfaffian form (eq. 2.17)
//! $$\frac{d\beta}{ds} = \frac{a(s)}{I_{33}(s)},\qquad
//!   a(s) = \sum_k m_k\,(\rho_k - c)\times\frac{du_k}{ds},$$
//! which is integrated by composite Gauss-Legendre quadrature (the right side is known
//! in closed form at every $s$, so no ODE solver is needed in the plane).

use crate::body::{mass_properties, DeformationPath, PlanarBody};
use crate::FramesError;
use gyrobeam_numerics::gauss_legendre;

/// The Pfaffian coefficient ratio $a(s)/I_{33}(s)$ of eq. 2.17 at one path point.
pub fn rate(body: &PlanarBody, path: &dyn DeformationPath, s: f64) -> Result<f64, FramesError> {
    let n = body.len();
    let mut u = vec![[0.0; 2]; n];
    let mut du = vec![[0.0; 2]; n];
    path.displacement(s, &mut u);
    path.tangent(s, &mut du);
    let r = body.positions(&u);
    let m = body.masses();
    let p = mass_properties(&m, &r);
    let polar = p.polar_kg_m2();
    if polar.is_nan() || polar <= 0.0 {
        return Err(FramesError::DegenerateInertia {
            polar_kg_m2: polar,
            parameter: s,
        });
    }
    let c = p.centre_m;
    let a: f64 = (0..n)
        .map(|k| m[k] * ((r[k][0] - c[0]) * du[k][1] - (r[k][1] - c[1]) * du[k][0]))
        .sum();
    Ok(a / polar)
}

/// Tisserand angles $\beta_T(s)$ \[rad\] at each of `at` (any order, inside $[0, s_{end}]$),
/// with $\beta_T(0) = 0$.
///
/// Each stretch between consecutive sorted targets and path breakpoints is integrated
/// with `panels` panels of 8-point Gauss-Legendre; the error is far below 1e-12 for the
/// smooth paths of this crate at the default of 16 (tested by refinement).
pub fn angles(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    at: &[f64],
    panels: usize,
) -> Result<Vec<f64>, FramesError> {
    let mut knots: Vec<f64> = at.to_vec();
    knots.extend(path.breakpoints());
    knots.push(0.0);
    knots.retain(|v| v.is_finite());
    knots.sort_by(f64::total_cmp);
    knots.dedup_by(|a, b| (*a - *b).abs() <= 0.0);
    let (x, w) = gauss_legendre(8);
    let mut cumulative = vec![(0.0, 0.0)];
    let mut beta = 0.0;
    for pair in knots.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let h = (b - a) / panels as f64;
        for p in 0..panels {
            let mid = a + (p as f64 + 0.5) * h;
            for (xi, wi) in x.iter().zip(&w) {
                beta += 0.5 * h * wi * rate(body, path, mid + 0.5 * h * xi)?;
            }
        }
        cumulative.push((b, beta));
    }
    Ok(at
        .iter()
        .map(|s| {
            cumulative
                .iter()
                .find(|(k, _)| (k - s).abs() <= 0.0)
                .map_or(0.0, |(_, v)| *v)
        })
        .collect())
}

/// First-order (Buckens, eq. 2.19/2.21) Tisserand rate $d\beta/ds$ at $s = 0$:
/// $\sum m\,\bar\rho\times u'(0) / \sum m|\bar\rho|^2$. Identical to [`rate`] at $s=0$.
pub fn first_order_rate(body: &PlanarBody, path: &dyn DeformationPath) -> Result<f64, FramesError> {
    rate(body, path, 0.0)
}
