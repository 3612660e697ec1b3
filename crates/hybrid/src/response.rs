//! Torque histories and the exact response of the reduced assumed-modes equations.
//!
//! A torque history is piecewise constant, $T(t) = \sum_k\Delta T_k\,H(t - t_k)$. The
//! reduced equations $M\ddot x + Kx = e_\theta T$, $x = (\theta, \eta)$ (see
//! [`crate::matrices::HybridMatrices::reduced_system`]), are diagonalised by the
//! $M$-orthonormal eigenvectors $\psi_n$, $K\psi_n = \omega_n^2M\psi_n$, and each modal
//! coordinate is the exact Duhamel integral
//! $$p_n(t) = \psi_{n,\theta}\sum_k\Delta T_k\,\frac{1 - \cos\omega_n(t - t_k)}{\omega_n^2}
//!   \quad\bigl(\tfrac12(t-t_k)^2 \text{ for the rigid mode}\bigr),$$
//! evaluated as $2\sin^2(\omega\tau/2)/\omega^2$, which is free of cancellation for small
//! $\omega\tau$. The first equation of motion is
//! $\tfrac{d}{dt}(I^*\dot\theta - \delta^T\dot\eta) = T$: that angular momentum must equal
//! $\int_0^tT$, which the histories report as a check.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use serde::Serialize;

use crate::matrices::HybridMatrices;
use crate::modes::CantileverMode;
use crate::system::HubAppendage;
use crate::HybridError;

/// A piecewise-constant torque on the hub.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TorqueProfile {
    /// Jump times $t_k \ge 0$ \[s\], increasing.
    pub jump_times_s: Vec<f64>,
    /// Jumps $\Delta T_k$ [N m].
    pub jumps_n_m: Vec<f64>,
}

fn check(name: &str, v: f64, ok: bool, requirement: &'static str) -> Result<(), HybridError> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(HybridError::InvalidParameter {
            name: name.to_string(),
            value: v,
            requirement,
        })
    }
}

impl TorqueProfile {
    /// $T = T_0$ on $[0, \tau)$, zero after.
    pub fn pulse(torque_n_m: f64, duration_s: f64) -> Result<Self, HybridError> {
        check("torque_n_m", torque_n_m, true, "finite")?;
        check("duration_s", duration_s, duration_s > 0.0, "finite and > 0")?;
        Ok(TorqueProfile {
            jump_times_s: vec![0.0, duration_s],
            jumps_n_m: vec![torque_n_m, -torque_n_m],
        })
    }

    /// $T = T_0$ for $t \ge 0$.
    pub fn step(torque_n_m: f64) -> Result<Self, HybridError> {
        check("torque_n_m", torque_n_m, true, "finite")?;
        Ok(TorqueProfile {
            jump_times_s: vec![0.0],
            jumps_n_m: vec![torque_n_m],
        })
    }

    /// Rest-to-rest slew of the rigid system: $+T_0$ on $[0,\tau)$, $-T_0$ on
    /// $[\tau, 2\tau)$, zero after.
    pub fn bang_bang(torque_n_m: f64, half_duration_s: f64) -> Result<Self, HybridError> {
        check("torque_n_m", torque_n_m, true, "finite")?;
        check(
            "duration_s",
            half_duration_s,
            half_duration_s > 0.0,
            "finite and > 0",
        )?;
        check(
            "torque_n_m",
            torque_n_m,
            (2.0 * torque_n_m).is_finite(),
            "at most f64::MAX / 2 in magnitude",
        )?;
        check(
            "duration_s",
            half_duration_s,
            (2.0 * half_duration_s).is_finite(),
            "at most f64::MAX / 2",
        )?;
        Ok(TorqueProfile {
            jump_times_s: vec![0.0, half_duration_s, 2.0 * half_duration_s],
            jumps_n_m: vec![torque_n_m, -2.0 * torque_n_m, torque_n_m],
        })
    }

    /// $T(t)$ [N m] (right-continuous).
    pub fn torque_n_m(&self, t: f64) -> f64 {
        self.jump_times_s
            .iter()
            .zip(&self.jumps_n_m)
            .filter(|(tk, _)| t >= **tk)
            .map(|(_, d)| d)
            .sum()
    }

    /// $\int_0^tT$ [N m s].
    pub fn impulse_n_m_s(&self, t: f64) -> f64 {
        self.jump_times_s
            .iter()
            .zip(&self.jumps_n_m)
            .map(|(tk, d)| d * (t - tk).max(0.0))
            .sum()
    }
}

/// The reduced assumed-modes model, diagonalised.
#[derive(Debug, Clone, PartialEq)]
pub struct AssumedModesModel {
    /// The system.
    pub system: HubAppendage,
    /// The hybrid matrices.
    pub matrices: HybridMatrices,
    /// The assumed modes.
    pub modes: Vec<CantileverMode>,
    /// $\omega_n^2$ of the reduced system, ascending (the first is the rigid rotation).
    pub omega2: Vec<f64>,
    /// $M$-orthonormal eigenvectors in $(\theta, \eta)$, as columns.
    pub vectors: DMatrix<f64>,
}

/// Response histories of the assumed-modes model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Histories {
    /// Times \[s\].
    pub t_s: Vec<f64>,
    /// Torque [N m].
    pub torque_n_m: Vec<f64>,
    /// Hub attitude $\theta$ \[rad\].
    pub hub_angle_rad: Vec<f64>,
    /// Hub rate $\dot\theta$ [rad/s].
    pub hub_rate_rad_s: Vec<f64>,
    /// Tip deflection relative to the hub frame, $w(l) = \sum\phi_j(l)\eta_j$ \[m\].
    pub tip_deflection_m: Vec<f64>,
    /// Root bending moment $EI\,w''(0)$ [N m].
    pub root_moment_n_m: Vec<f64>,
    /// $I^*\dot\theta - \delta^T\dot\eta$ [N m s] (equals the impulse $\int T$).
    pub angular_momentum_n_m_s: Vec<f64>,
}

/// The largest modal phase $\omega_n t$ \[rad\] a history may reach: beyond it `sin` of the
/// phase has lost more than $10^{-6}$ rad to the rounding of $\omega_n t$ itself.
pub const MAX_PHASE_RAD: f64 = 1e10;

/// The largest hub angle, rate or momentum bound a history may reach (headroom below
/// `f64::MAX` for the modal sums).
pub const MAX_MAGNITUDE: f64 = 1e250;

impl AssumedModesModel {
    /// Checks that the histories up to `t_end_s` stay computable: the highest mode's phase
    /// within [`MAX_PHASE_RAD`], and the rigid response bounds $\sum|\Delta T|\,t^2/I^*$ and
    /// $\sum|\Delta T|\,t$ within [`MAX_MAGNITUDE`].
    pub fn check_horizon(&self, torque: &TorqueProfile, t_end_s: f64) -> Result<(), HybridError> {
        check("t_end_s", t_end_s, t_end_s >= 0.0, "finite and >= 0")?;
        let w_max = self.omega2.last().copied().unwrap_or(0.0).sqrt();
        check(
            "t_end_s",
            t_end_s,
            w_max * t_end_s <= MAX_PHASE_RAD,
            "at most 1e10 / (highest modal frequency in rad/s), for phase precision",
        )?;
        let jumps: f64 = torque.jumps_n_m.iter().map(|j| j.abs()).sum();
        let t = t_end_s.max(1.0);
        let inertia = self.matrices.inertia_star_kg_m2.min(1.0);
        let bound = (jumps * t / inertia) * t;
        let largest = torque.jumps_n_m.iter().map(|j| j.abs()).fold(0.0, f64::max);
        check(
            "torque_n_m",
            largest,
            bound <= MAX_MAGNITUDE && jumps * t <= MAX_MAGNITUDE,
            "such that |torque| x t_end^2 / I* stays below 1e250",
        )
    }

    /// The first `modes` cantilever modes of `system`, matrices and diagonalisation.
    pub fn new(system: &HubAppendage, modes: usize) -> Result<Self, HybridError> {
        let modes = CantileverMode::first(modes, system.appendage.length_m);
        let matrices = HybridMatrices::assumed_modes(system, &modes)?;
        let (m, k) = matrices.reduced_system();
        let l = m
            .clone()
            .cholesky()
            .ok_or(HybridError::SingularMass { which: "reduced" })?
            .l();
        let li = l
            .try_inverse()
            .ok_or(HybridError::SingularMass { which: "reduced" })?;
        let a = &li * &k * li.transpose();
        let eig = SymmetricEigen::new((&a + a.transpose()) * 0.5);
        let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let omega2 = order.iter().map(|&i| eig.eigenvalues[i].max(0.0)).collect();
        let v = DMatrix::from_fn(m.nrows(), m.nrows(), |r, c| eig.eigenvectors[(r, order[c])]);
        Ok(AssumedModesModel {
            system: *system,
            matrices,
            modes,
            omega2,
            vectors: li.transpose() * v,
        })
    }

    /// The state $(x, \dot x)$, $x = (\theta, \eta)$, at `t`.
    pub fn state(&self, torque: &TorqueProfile, t: f64) -> (DVector<f64>, DVector<f64>) {
        let n = self.omega2.len();
        let mut p = DVector::zeros(n);
        let mut pd = DVector::zeros(n);
        for (i, &w2) in self.omega2.iter().enumerate() {
            let w = w2.sqrt();
            let f = self.vectors[(0, i)];
            for (tk, d) in torque.jump_times_s.iter().zip(&torque.jumps_n_m) {
                let tau = t - tk;
                if tau <= 0.0 {
                    continue;
                }
                let (c, s) = if w * tau < 1e-4 {
                    (
                        0.5 * tau * tau * (1.0 - w2 * tau * tau / 12.0),
                        tau * (1.0 - w2 * tau * tau / 6.0),
                    )
                } else {
                    (
                        2.0 * (0.5 * w * tau).sin().powi(2) / w2,
                        (w * tau).sin() / w,
                    )
                };
                p[i] += f * d * c;
                pd[i] += f * d * s;
            }
        }
        (&self.vectors * p, &self.vectors * pd)
    }

    /// Histories at the times `t_s`.
    pub fn histories(&self, torque: &TorqueProfile, t_s: &[f64]) -> Histories {
        let l = self.system.appendage.length_m;
        let tip: Vec<f64> = self.modes.iter().map(|m| m.eval(l)[0]).collect();
        let curv: Vec<f64> = self.modes.iter().map(|m| m.eval(0.0)[2]).collect();
        let ei = self.system.appendage.ei_n_m2;
        let mut h = Histories {
            t_s: t_s.to_vec(),
            torque_n_m: vec![],
            hub_angle_rad: vec![],
            hub_rate_rad_s: vec![],
            tip_deflection_m: vec![],
            root_moment_n_m: vec![],
            angular_momentum_n_m_s: vec![],
        };
        for &t in t_s {
            let (x, v) = self.state(torque, t);
            let eta = x.rows(1, tip.len());
            h.torque_n_m.push(torque.torque_n_m(t));
            h.hub_angle_rad.push(x[0]);
            h.hub_rate_rad_s.push(v[0]);
            h.tip_deflection_m
                .push(tip.iter().zip(eta.iter()).map(|(a, b)| a * b).sum());
            h.root_moment_n_m
                .push(ei * curv.iter().zip(eta.iter()).map(|(a, b)| a * b).sum::<f64>());
            let hd = self.matrices.inertia_star_kg_m2 * v[0]
                - self.matrices.delta.dot(&v.rows(1, tip.len()));
            h.angular_momentum_n_m_s.push(hd);
        }
        h
    }
}
