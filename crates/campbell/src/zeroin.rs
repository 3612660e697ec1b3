//! Brent's zeroin with a relative tolerance: the implementation lives in
//! `gyrobeam_numerics` ([`zeroin()`], [`Bracketed`]) and is re-exported here. This module
//! keeps the adapter that gives the `roots` crate's Brent the same relative criterion
//! ([`RelativeConvergency`]), for the comparison benchmark `campbell/root_polish`.

pub use gyrobeam_numerics::{zeroin, Bracketed};

/// A [`roots::Convergency`] that declares convergence on the relative bracket width only
/// (never on $|f|$, which is meaningless for the scaled characteristic function).
#[derive(Debug, Clone, Copy)]
pub struct RelativeConvergency {
    /// Relative tolerance on the bracket width.
    pub rtol: f64,
    /// Iteration limit.
    pub max_iterations: usize,
}

impl roots::Convergency<f64> for RelativeConvergency {
    fn is_root_found(&mut self, y: f64) -> bool {
        y == 0.0
    }
    fn is_converged(&mut self, x1: f64, x2: f64) -> bool {
        (x1 - x2).abs() <= (self.rtol + 2.0 * f64::EPSILON) * x1.abs().max(x2.abs())
    }
    fn is_iteration_limit_reached(&mut self, iter: usize) -> bool {
        iter >= self.max_iterations
    }
}
