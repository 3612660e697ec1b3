//! All five frames of section 2.3 along one deformation path, and their first-order rates.

use serde::Serialize;

use crate::body::{mass_properties, DeformationPath, PlanarBody};
use crate::{attached, buckens, principal, rigid_body_mode, tisserand, FramesError};

/// First-order frame rates $d\beta/ds$ at the undeformed state (for the hinge example
/// $s = \alpha$, so these are the $\beta/\alpha$ of eqs. 2.31, 2.36, 2.40).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FirstOrderRates {
    /// Tisserand, eq. 2.17 at $s=0$: $\sum m\,\bar\rho\times u'/\sum m|\bar\rho|^2$.
    pub tisserand: f64,
    /// Buckens, eq. 2.21 (the same expression; listed separately as the thesis does).
    pub buckens: f64,
    /// Principal axes: $(J_{12}'\Delta - J_{12}\Delta')/(\Delta^2+4J_{12}^2)$,
    /// $\Delta = J_{11}-J_{22}$.
    pub principal_axis: f64,
    /// Locally attached frame (best fit of the attached elements).
    pub locally_attached: f64,
    /// Rigid-body-mode frame (zero rotational modal coordinate; equals Buckens).
    pub rigid_body_mode: f64,
}

/// Frame angles along a path, each relative to $\hat b$ and zero at $s = 0$.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameHistory {
    /// Path parameters $s$ (for the hinge example, $\alpha$ \[rad\]).
    pub parameter: Vec<f64>,
    /// Tisserand angle \[rad\] (Pfaffian 2.16 integrated along the path).
    pub tisserand_beta_rad: Vec<f64>,
    /// Buckens angle \[rad\] (2.19, integrated exactly).
    pub buckens_beta_rad: Vec<f64>,
    /// Principal-axis angle \[rad\] (2.7).
    pub principal_axis_beta_rad: Vec<f64>,
    /// Locally attached frame angle \[rad\].
    pub locally_attached_beta_rad: Vec<f64>,
    /// Rigid-body-mode frame angle \[rad\] (3.23, from the modal projection).
    pub rigid_body_mode_beta_rad: Vec<f64>,
}

/// First-order rates of every frame for `path` at $s = 0$; `subset` defines the locally
/// attached frame.
pub fn first_order_rates(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    subset: &[usize],
) -> Result<FirstOrderRates, FramesError> {
    let n = body.len();
    let mut du = vec![[0.0; 2]; n];
    path.tangent(0.0, &mut du);
    let rb = body.stations();
    let m = body.masses();
    let p = mass_properties(&m, &rb);
    let c = p.centre_m;
    let [xx, yy, xy] = p.second_moments_kg_m2;
    let (mut dxx, mut dyy, mut dxy) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let (x, y) = (rb[k][0] - c[0], rb[k][1] - c[1]);
        dxx += 2.0 * m[k] * x * du[k][0];
        dyy += 2.0 * m[k] * y * du[k][1];
        dxy += m[k] * (x * du[k][1] + y * du[k][0]);
    }
    let delta = xx - yy;
    let principal_axis = (dxy * delta - xy * (dxx - dyy)) / (delta * delta + 4.0 * xy * xy);
    let ms: Vec<f64> = subset.iter().map(|&i| m[i]).collect();
    let rs: Vec<[f64; 2]> = subset.iter().map(|&i| rb[i]).collect();
    let cs = mass_properties(&ms, &rs).centre_m;
    let (mut num, mut den) = (0.0, 0.0);
    for (j, &i) in subset.iter().enumerate() {
        let (x, y) = (rs[j][0] - cs[0], rs[j][1] - cs[1]);
        num += ms[j] * (x * du[i][1] - y * du[i][0]);
        den += ms[j] * (x * x + y * y);
    }
    let t = tisserand::first_order_rate(body, path)?;
    Ok(FirstOrderRates {
        tisserand: t,
        buckens: t,
        principal_axis,
        locally_attached: num / den,
        rigid_body_mode: t,
    })
}

/// Every frame's angle at each of `at`.
pub fn frame_history(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    subset: &[usize],
    at: &[f64],
) -> Result<FrameHistory, FramesError> {
    for (i, &s) in at.iter().enumerate() {
        if !(s.is_finite() && (0.0..=path.end()).contains(&s)) {
            return Err(FramesError::InvalidValue {
                field: format!("parameter[{i}]"),
                value: s,
                requirement: "inside the path",
            });
        }
    }
    Ok(FrameHistory {
        parameter: at.to_vec(),
        tisserand_beta_rad: tisserand::angles(body, path, at, 16)?,
        buckens_beta_rad: buckens::angles(body, path, at)?,
        principal_axis_beta_rad: principal::angles(body, path, at)?,
        locally_attached_beta_rad: attached::angles(body, path, subset, at)?,
        rigid_body_mode_beta_rad: rigid_body_mode::angles(body, path, at)?,
    })
}
