//! Time integrators for $\dot y = Ay$ (the algorithms are `gyrobeam_numerics`'
//! [`integrate_linear`](gyrobeam_numerics::integrate_linear); this module keeps the
//! serialisable method name and the crate's error type).
//!
//! * [`Integrator::Rk4`]: the thesis' fixed-step classical fourth-order Runge-Kutta
//!   (section 6.3). Conditionally stable: for an undamped mode of circular frequency
//!   $\omega$ it needs $\omega\,\Delta t < 2\sqrt2$; the 15-body model's highest bending
//!   mode (722 Hz, $\omega\Delta t = 45$ at 0.01 s) makes the full set explode.
//! * [`Integrator::ImplicitMidpoint`]: the implicit midpoint rule, for a linear system the
//!   Cayley map $y_{n+1} = (I - \tfrac{\Delta t}2A)^{-1}(I + \tfrac{\Delta t}2A)y_n$.
//!   Symplectic, second order, A-stable, and it conserves every quadratic invariant of the
//!   undamped system exactly (energy, angular momentum), so it suits long runs and the
//!   full mode set at any step.

use nalgebra::{DMatrix, DVector};

use gyrobeam_numerics::{LinearIntegrator, NumericsError};

use crate::FeError;

/// Which integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Classical fourth-order Runge-Kutta, fixed step.
    Rk4,
    /// Implicit midpoint (Cayley) rule, fixed step.
    ImplicitMidpoint,
}

impl From<Integrator> for LinearIntegrator {
    fn from(m: Integrator) -> Self {
        match m {
            Integrator::Rk4 => LinearIntegrator::Rk4,
            Integrator::ImplicitMidpoint => LinearIntegrator::ImplicitMidpoint,
        }
    }
}

/// The crate's error for a numerics error (same fields).
pub(crate) fn from_numerics(e: NumericsError) -> FeError {
    match e {
        NumericsError::InvalidArgument {
            name,
            value,
            requirement,
        } => FeError::InvalidArgument {
            name,
            value,
            requirement,
        },
        NumericsError::NoBracket { root, x_max } => FeError::NoBracket {
            mode: root,
            omega_max_rad_s: x_max,
        },
        NumericsError::Diverged { time_s, step_s } => FeError::Diverged { time_s, step_s },
        _ => FeError::InvalidArgument {
            name: "numerics",
            value: f64::NAN,
            requirement: "a well-posed numerical problem",
        },
    }
}

/// The propagator of one step: $y_{n+1} = P y_n$ (exact algebra of the method for a linear
/// system; for RK4 $P = \sum_{k=0}^4 (\Delta tA)^k/k!$).
pub fn step_matrix(a: &DMatrix<f64>, dt_s: f64, method: Integrator) -> DMatrix<f64> {
    gyrobeam_numerics::step_matrix(a, dt_s, method.into())
        .expect("I - dt A / 2 is nonsingular for dt > 0")
}

/// Integrates from `y0` over `steps` steps of `dt_s`, returning every state (`steps + 1`).
/// The RK4 path evaluates the four stages literally (as the thesis does), the midpoint
/// path applies the precomputed Cayley matrix.
pub fn integrate(
    a: &DMatrix<f64>,
    y0: &DVector<f64>,
    dt_s: f64,
    steps: usize,
    method: Integrator,
) -> Result<Vec<DVector<f64>>, FeError> {
    gyrobeam_numerics::integrate_linear(a, y0, dt_s, steps, method.into()).map_err(from_numerics)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Harmonic oscillator $\ddot x = -\omega^2 x$: exact solution $\cos\omega t$.
    fn oscillator(w: f64) -> DMatrix<f64> {
        DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0])
    }

    #[test]
    fn rk4_error_falls_sixteenfold_when_the_step_halves() {
        let a = oscillator(6.0);
        let y0 = DVector::from_vec(vec![1.0, 0.0]);
        let err = |dt: f64| {
            let n = (1.0 / dt).round() as usize;
            let y = integrate(&a, &y0, dt, n, Integrator::Rk4).unwrap();
            // Phase-plane error (x, v / w): a single component can sit near a zero of
            // the oscillating error and give an irregular ratio.
            let (x, v) = ((6.0_f64).cos(), -(6.0_f64).sin());
            (y[n][0] - x).hypot((y[n][1] / 6.0) - v)
        };
        let (e1, e2, e3) = (err(0.02), err(0.01), err(0.005));
        for r in [e1 / e2, e2 / e3] {
            assert!((r - 16.0).abs() < 1.0, "ratio {r}");
        }
    }

    #[test]
    fn midpoint_is_second_order_and_conserves_energy() {
        let w = 6.0;
        let a = oscillator(w);
        let y0 = DVector::from_vec(vec![1.0, 0.0]);
        let run = |dt: f64| {
            let n = (1.0 / dt).round() as usize;
            integrate(&a, &y0, dt, n, Integrator::ImplicitMidpoint).unwrap()
        };
        let (y1, y2) = (run(0.01), run(0.005));
        let r = (y1[100][0] - w.cos()).abs() / (y2[200][0] - w.cos()).abs();
        assert!((r - 4.0).abs() < 0.2, "ratio {r}");
        for y in &y1 {
            let e = 0.5 * y[1] * y[1] + 0.5 * w * w * y[0] * y[0];
            assert!((e - 0.5 * w * w).abs() < 1e-12 * w * w);
        }
        // Stable far beyond RK4's limit.
        let big = integrate(
            &oscillator(1e4),
            &y0,
            0.01,
            1000,
            Integrator::ImplicitMidpoint,
        );
        assert!(big.is_ok());
        let rk = integrate(&oscillator(1e4), &y0, 0.01, 1000, Integrator::Rk4);
        assert!(matches!(rk, Err(FeError::Diverged { .. })));
    }
}
