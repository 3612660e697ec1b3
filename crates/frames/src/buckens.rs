//! The Buckens frame: the first-order Tisserand constraint (eq. 2.19),
//! $\int\bar\rho\times\mathring u\,dm = 0$, integrated exactly.
//!
//! Because $\bar\rho$ is fixed in the frame, $\int\bar\rho\times\mathring\rho\,dm$ is the
//! frame-relative derivative of $\int\bar\rho\times\rho\,dm$, so the Pfaffian (2.21) always
//! integrates (the thesis' remark after 2.21) to the holonomic condition
//! $$\sum_k m_k\,\bar\rho_k\times\rho_k = 0\quad(\text{components in } f),$$
//! i.e. in body axes, with $C = \sum m\,\bar\rho\times\rho$ and $D = \sum m\,\bar\rho\cdot\rho$
//! ($\bar\rho$ from the undeformed, $\rho$ from the current centre of mass):
//! $$\tan\beta_B = C/D.$$
//! This is also the stationarity condition of the mass-weighted least-squares fit
//! $\min_\beta\sum m|\rho - R(\beta)\bar\rho|^2$: the Buckens frame is the best-fit frame.

use crate::body::{mass_properties, DeformationPath, PlanarBody};
use crate::track::tracked;
use crate::FramesError;

/// The best-fit angle of the elements `subset` at path parameter `s`, modulo $2\pi$:
/// $\operatorname{atan2}(C, D)$ with the sums over `subset` about its own centroid.
pub fn fit_angle(body: &PlanarBody, path: &dyn DeformationPath, subset: &[usize], s: f64) -> f64 {
    let mut u = vec![[0.0; 2]; body.len()];
    path.displacement(s, &mut u);
    let r = body.positions(&u);
    let rb = body.stations();
    let m: Vec<f64> = subset.iter().map(|&i| body.elements[i].mass_kg).collect();
    let rs: Vec<[f64; 2]> = subset.iter().map(|&i| r[i]).collect();
    let rbs: Vec<[f64; 2]> = subset.iter().map(|&i| rb[i]).collect();
    let c = mass_properties(&m, &rs).centre_m;
    let cb = mass_properties(&m, &rbs).centre_m;
    let (mut cross, mut dot) = (0.0, 0.0);
    for k in 0..m.len() {
        let (px, py) = (rs[k][0] - c[0], rs[k][1] - c[1]);
        let (bx, by) = (rbs[k][0] - cb[0], rbs[k][1] - cb[1]);
        cross += m[k] * (bx * py - by * px);
        dot += m[k] * (bx * px + by * py);
    }
    cross.atan2(dot)
}

/// Buckens angles $\beta_B(s)$ \[rad\] at each of `at`, continuous from $\beta_B(0) = 0$.
pub fn angles(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    at: &[f64],
) -> Result<Vec<f64>, FramesError> {
    let all: Vec<usize> = (0..body.len()).collect();
    tracked(
        &|s| Ok(fit_angle(body, path, &all, s)),
        at,
        std::f64::consts::TAU,
        16,
    )
}
