//! Fixed-step time integrators for the linear system $\dot y = Ay$.
//!
//! * [`LinearIntegrator::Rk4`]: the classical fourth-order Runge-Kutta (the thesis'
//!   section 6.3). Conditionally stable: for an undamped mode of circular frequency
//!   $\omega$ it needs $\omega\,\Delta t < 2\sqrt2$.
//! * [`LinearIntegrator::ImplicitMidpoint`]: the implicit midpoint rule, for a linear
//!   system the Cayley map $y_{n+1} = (I - \tfrac{\Delta t}2A)^{-1}(I + \tfrac{\Delta t}2A)y_n$.
//!   Symplectic, second order, A-stable, and it conserves every quadratic invariant of the
//!   undamped system exactly (energy, angular momentum).
//!
//! The exact propagator $e^{A\Delta t}$ is [`crate::expm`]; the tests use it as the
//! independent reference for both methods and their orders.

use nalgebra::{DMatrix, DVector};

use crate::NumericsError;

/// Which integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LinearIntegrator {
    /// Classical fourth-order Runge-Kutta, fixed step.
    Rk4,
    /// Implicit midpoint (Cayley) rule, fixed step.
    ImplicitMidpoint,
}

/// The propagator of one step: $y_{n+1} = P y_n$ (exact algebra of the method for a linear
/// system; for RK4 $P = \sum_{k=0}^4 (\Delta tA)^k/k!$). `None` if
/// $I - \tfrac{\Delta t}2A$ is singular (midpoint).
pub fn step_matrix(a: &DMatrix<f64>, dt_s: f64, method: LinearIntegrator) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let id = DMatrix::<f64>::identity(n, n);
    match method {
        LinearIntegrator::Rk4 => {
            let ha = a * dt_s;
            let mut term = id.clone();
            let mut p = id.clone();
            for k in 1..=4 {
                term = &term * &ha / k as f64;
                p += &term;
            }
            Some(p)
        }
        LinearIntegrator::ImplicitMidpoint => {
            let lhs = &id - a * (0.5 * dt_s);
            let rhs = &id + a * (0.5 * dt_s);
            lhs.lu().solve(&rhs)
        }
    }
}

/// Integrates $\dot y = Ay$ from `y0` over `steps` steps of `dt_s`, returning every state
/// (`steps + 1`). RK4 evaluates its four stages literally; the midpoint rule applies the
/// precomputed Cayley matrix. Fails on a non-positive step, a singular Cayley matrix, or
/// when the state goes non-finite or grows past $10^{12}$ times its initial size.
pub fn integrate_linear(
    a: &DMatrix<f64>,
    y0: &DVector<f64>,
    dt_s: f64,
    steps: usize,
    method: LinearIntegrator,
) -> Result<Vec<DVector<f64>>, NumericsError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(NumericsError::InvalidArgument {
            name: "dt",
            value: dt_s,
            requirement: "finite and > 0",
        });
    }
    let mut out = Vec::with_capacity(steps + 1);
    out.push(y0.clone());
    let cayley = match method {
        LinearIntegrator::ImplicitMidpoint => Some(step_matrix(a, dt_s, method).ok_or(
            NumericsError::InvalidArgument {
                name: "dt",
                value: dt_s,
                requirement: "such that I - dt A / 2 is nonsingular",
            },
        )?),
        LinearIntegrator::Rk4 => None,
    };
    let scale = y0.amax().max(f64::MIN_POSITIVE);
    for k in 0..steps {
        let y = &out[k];
        let next = match &cayley {
            Some(p) => p * y,
            None => {
                let k1 = a * y;
                let k2 = a * (y + &k1 * (0.5 * dt_s));
                let k3 = a * (y + &k2 * (0.5 * dt_s));
                let k4 = a * (y + &k3 * dt_s);
                y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt_s / 6.0)
            }
        };
        if !next.iter().all(|v| v.is_finite()) || next.amax() > 1e12 * scale {
            return Err(NumericsError::Diverged {
                time_s: (k + 1) as f64 * dt_s,
                step_s: dt_s,
            });
        }
        out.push(next);
    }
    Ok(out)
}
