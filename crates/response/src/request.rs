//! The limits of each response request, checked by the library before the work starts so
//! that every front end (the command line's `frf`, `jitter`, `statespace`,
//! `critical-speeds`, `complex-modes`; Python's `statespace`) refuses the same requests
//! with the same words, naming a typed [`Param`]. The work formulas and their limits are
//! those of [`crate::limits`].

use crate::limits::{
    check_work, MAX_DIRECT_WORK, MAX_EIGEN_WORK, MAX_SCAN_ROOTS, MAX_SCAN_WORK, MAX_SWEEP_WORK,
};
use crate::{Damping, ModalModel, Param, ResponseError, WheelDisturbance};

/// The damping a request gives: the modal ratio and the Rayleigh terms, each `None` where
/// not given (then a structure keeps its model file's damping).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub struct DampingRequest {
    /// Modal damping ratio of every elastic mode, in \[0, 1).
    pub ratio: Option<f64>,
    /// Rayleigh mass coefficient $\alpha$ \[1/s\], >= 0.
    pub rayleigh_alpha_per_s: Option<f64>,
    /// Rayleigh stiffness coefficient $\beta$ \[s\], >= 0.
    pub rayleigh_beta_s: Option<f64>,
}

impl DampingRequest {
    /// The three terms (each `None` where not given).
    pub fn new(ratio: Option<f64>, alpha_per_s: Option<f64>, beta_s: Option<f64>) -> Self {
        DampingRequest {
            ratio,
            rayleigh_alpha_per_s: alpha_per_s,
            rayleigh_beta_s: beta_s,
        }
    }

    /// Whether any term was given.
    pub fn given(&self) -> bool {
        self.ratio.is_some()
            || self.rayleigh_alpha_per_s.is_some()
            || self.rayleigh_beta_s.is_some()
    }

    /// The damping the terms give (0 where not given), each term checked: the ratio in
    /// \[0, 1), the Rayleigh terms finite and >= 0.
    pub fn validate(&self) -> Result<Damping, ResponseError> {
        let terms = [
            (Param::Damping, self.ratio, "in [0, 1)"),
            (Param::RayleighAlpha, self.rayleigh_alpha_per_s, ">= 0"),
            (Param::RayleighBeta, self.rayleigh_beta_s, ">= 0"),
        ];
        for (param, v, requirement) in terms {
            if let Some(v) = v {
                let ok = v >= 0.0 && (param != Param::Damping || v < 1.0);
                check_value(param, v, ok, requirement)?;
            }
        }
        Ok(Damping::modal(self.ratio.unwrap_or(0.0)).with_rayleigh(
            self.rayleigh_alpha_per_s.unwrap_or(0.0),
            self.rayleigh_beta_s.unwrap_or(0.0),
        ))
    }
}

/// `value` refused naming `param` unless `ok` and finite.
pub fn check_value(
    param: Param,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<(), ResponseError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(ResponseError::InvalidArgument {
            name: param,
            value,
            requirement,
        })
    }
}

/// A transfer-function sweep of `modal` at `frequencies` points for `inputs` x `outputs`
/// transfer functions: the direct solve's frequencies x N^3 within
/// [`MAX_DIRECT_WORK`], the modal superposition's points x functions x n^2 within
/// [`MAX_SWEEP_WORK`]. Refused naming [`Param::Freq`].
pub fn check_frf(
    modal: &ModalModel,
    frequencies: usize,
    inputs: usize,
    outputs: usize,
    direct: bool,
) -> Result<(), ResponseError> {
    let cols = (inputs * outputs).max(1) as f64;
    if direct {
        let big = modal.system.dim();
        check_work(
            Param::Freq,
            format!("{frequencies} frequencies x {big}^3 coordinates"),
            frequencies as f64 * (big as f64).powi(3),
            MAX_DIRECT_WORK,
        )
    } else {
        let n = modal.size();
        check_work(
            Param::Freq,
            format!("{frequencies} frequencies x {cols} transfer functions x {n}^2"),
            frequencies as f64 * cols * (n as f64).powi(2),
            MAX_SWEEP_WORK,
        )
    }
}

/// A jitter sweep of `modal` at `speeds` for `harmonics` wheel harmonics (plus the
/// imbalance) and `outputs` outputs: speeds x terms x n^2 within [`MAX_SWEEP_WORK`]
/// (naming [`Param::Spin`]); and each load of `dist`, its coefficient times the squared
/// top speed, finite (naming the imbalance or harmonic).
pub fn check_jitter(
    modal: &ModalModel,
    speeds: &[f64],
    dist: &WheelDisturbance,
    outputs: usize,
) -> Result<(), ResponseError> {
    let n = modal.size();
    let terms = (dist.harmonics.len() + 1) * outputs.max(1);
    check_work(
        Param::Spin,
        format!(
            "{} speeds x {terms} (harmonics + 1) x outputs x {n}^2",
            speeds.len()
        ),
        speeds.len() as f64 * terms as f64 * (n as f64).powi(2),
        MAX_SWEEP_WORK,
    )?;
    let top = speeds.iter().fold(0.0f64, |a, w| a.max(w.abs()));
    let w2 = top.powi(2);
    let mut loads = vec![
        (Param::StaticImbalance, dist.static_imbalance_kg_m),
        (Param::DynamicImbalance, dist.dynamic_imbalance_kg_m2),
    ];
    for (k, h) in dist.harmonics.iter().enumerate() {
        let c = h.radial_force_n_s2.abs().max(h.radial_torque_n_m_s2.abs());
        loads.push((Param::Harmonic(k), c.max(h.axial_force_n_s2.abs())));
    }
    for (param, x) in loads {
        check_value(param.clone(), x, true, "finite")?;
        if !(x * w2).is_finite() {
            return Err(ResponseError::Refused {
                param,
                reason: format!(
                    "{} x ({} rad/s)^2 is not a finite load",
                    gyrobeam_numerics::compact(x),
                    gyrobeam_numerics::compact(top)
                ),
            });
        }
    }
    Ok(())
}

/// A critical-speed scan on the ascending `grid`: of a modal model of `modal_size`
/// coordinates, grid points x (2n)^3 within [`MAX_SCAN_WORK`]; of the closed form
/// (`modal_size` `None`), grid points x `branches` within [`MAX_SCAN_ROOTS`].
pub fn check_scan(
    grid: &[f64],
    modal_size: Option<usize>,
    branches: usize,
) -> Result<(), ResponseError> {
    check_scan_grid(grid)?;
    match modal_size {
        Some(size) => {
            let n = 2 * size;
            check_work(
                Param::Spin,
                format!("{} grid points x {n}^3 (states)", grid.len()),
                grid.len() as f64 * (n as f64).powi(3),
                MAX_SCAN_WORK,
            )
        }
        None if grid.len().saturating_mul(branches) > MAX_SCAN_ROOTS => {
            Err(ResponseError::Refused {
                param: Param::both(Param::Spin, Param::Branches),
                reason: format!(
                    "{} grid points x {branches} branches exceeds the limit of {MAX_SCAN_ROOTS} roots (README: Input domain)",
                    grid.len()
                ),
            })
        }
        None => Ok(()),
    }
}

/// A critical-speed scan grid: ascending, naming [`Param::Spin`].
pub fn check_scan_grid(grid: &[f64]) -> Result<(), ResponseError> {
    if grid.windows(2).any(|w| w[1] <= w[0]) {
        return Err(ResponseError::Refused {
            param: Param::Spin,
            reason: "the scan grid must ascend".into(),
        });
    }
    Ok(())
}

/// The complex modes of `modal`: a dense eigenproblem of (2n)^3 within
/// [`MAX_EIGEN_WORK`], naming [`Param::Modes`].
pub fn check_complex_modes(modal: &ModalModel) -> Result<(), ResponseError> {
    let n = 2 * modal.size();
    check_work(
        Param::Modes,
        format!("{n}^3 (states of the complex eigenproblem)"),
        (n as f64).powi(3),
        MAX_EIGEN_WORK,
    )
}
