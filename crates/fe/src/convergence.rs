//! Convergence of the discretisations to the closed form.
//!
//! For each mesh the first modes at a spin are computed (consistent model: the banded
//! physical-coordinate count of [`crate::full`]; lumped model: the modal count of
//! [`crate::spinning`] over all frozen modes) and compared with reference frequencies
//! supplied by the caller (the closed form of `gyrobeam-campbell`). The observed order
//! between meshes $n_1 < n_2$ is $p = \ln(e_1/e_2)/\ln(n_2/n_1)$.

use crate::frozen::FrozenModes;
use crate::full::BandedGyroscopicModel;
use crate::lumped::lumped_model;
use crate::spinning::{GyroscopicModalModel, Keep};
use crate::FeError;

/// Which discretisation a study refines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// Hermite elements with consistent mass ([`crate::consistent`]).
    Consistent,
    /// The thesis' rigid-body chain ([`crate::lumped`]).
    Lumped,
}

/// One mesh of a convergence study.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ConvergenceRow {
    /// Elements (consistent) or bodies (lumped).
    pub size: usize,
    /// Frequencies [rad/s], mode 1 first.
    pub omega_rad_s: Vec<f64>,
    /// Relative errors against the reference, $|\omega - \omega_{ref}|/\omega_{ref}$.
    pub relative_error: Vec<f64>,
    /// Observed order against the previous row (`None` for the first row, or where an
    /// error is at rounding level, below $10^{-11}$).
    pub observed_order: Vec<Option<f64>>,
}

/// The first `reference.len()` frequencies of one discretisation.
pub fn frequencies(
    model: &gyrobeam_pde::Model,
    family: Family,
    size: usize,
    spin_rad_s: f64,
    n: usize,
) -> Result<Vec<f64>, FeError> {
    match family {
        Family::Consistent => {
            BandedGyroscopicModel::new(model, size)?.frequencies_rad_s(spin_rad_s, n)
        }
        Family::Lumped => {
            let s = lumped_model(model, size)?;
            let fm = FrozenModes::new(&s)?;
            let gm = GyroscopicModalModel::new(&fm, model.rotor().spin_inertia_kg_m2, Keep::ALL);
            Ok(gm
                .modes(spin_rad_s, n)?
                .iter()
                .map(|m| m.omega_rad_s)
                .collect())
        }
    }
}

/// Refines `family` over `sizes` at `spin_rad_s` against `reference_rad_s`
/// (mode 1 first; a zero reference, the 0 Hz mode at zero spin, gets error 0).
pub fn study(
    model: &gyrobeam_pde::Model,
    family: Family,
    sizes: &[usize],
    spin_rad_s: f64,
    reference_rad_s: &[f64],
) -> Result<Vec<ConvergenceRow>, FeError> {
    let n = reference_rad_s.len();
    let mut rows: Vec<ConvergenceRow> = Vec::with_capacity(sizes.len());
    for &size in sizes {
        let omega = frequencies(model, family, size, spin_rad_s, n)?;
        let relative_error: Vec<f64> = omega
            .iter()
            .zip(reference_rad_s)
            .map(|(w, r)| if *r > 0.0 { (w - r).abs() / r } else { w.abs() })
            .collect();
        let observed_order = match rows.last() {
            None => vec![None; n],
            Some(prev) => (0..n)
                .map(|k| {
                    let (e1, e2) = (prev.relative_error[k], relative_error[k]);
                    (e1 > 1e-11 && e2 > 1e-11)
                        .then(|| (e1 / e2).ln() / (size as f64 / prev.size as f64).ln())
                })
                .collect(),
        };
        rows.push(ConvergenceRow {
            size,
            omega_rad_s: omega,
            relative_error,
            observed_order,
        });
    }
    Ok(rows)
}
