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

#[cfg(test)]
mod tests {
    use super::*;

    /// Our zeroin against `roots::find_root_brent` on the Dottie number (the fixed point of
    /// cos, 0.7390851332151607, a standard high-precision value) with $|f| \sim 10^{-200}$,
    /// so only a relative bracket criterion can converge.
    ///
    /// Ours must reach the root to 4e-16 within 15 evaluations beyond the two ends (it
    /// converges superlinearly; bisection alone would need about 50). Upstream's behaviour
    /// is documented, not asserted: in roots 0.0.8 `find_root_brent` re-evaluates f at a
    /// bracket end in every iteration (two evaluations per step) and, when
    /// `is_converged(a, b)` fires, returns `c`, the previous iterate, instead of the
    /// bracketed estimate: here it returns 0.7363 (2.8e-3 away) after 98 evaluations. The
    /// comparison is printed, so a fixed upstream keeps this test green.
    #[test]
    fn zeroin_is_correct_where_roots_crate_brent_is_documented() {
        use std::cell::Cell;
        let dottie = 0.739_085_133_215_160_7;
        let n_roots = Cell::new(0usize);
        let f = |x: f64| {
            n_roots.set(n_roots.get() + 1);
            1e-200 * (x.cos() - x)
        };
        let mut conv = RelativeConvergency {
            rtol: 1e-15,
            max_iterations: 100,
        };
        let theirs = roots::find_root_brent(0.0, 1.0, f, &mut conv);
        let g = |x: f64| 1e-200 * (x.cos() - x);
        let ours = zeroin(g, 0.0, g(0.0), 1.0, g(1.0), 1e-15, 100).unwrap();
        assert!(ours.converged, "{ours:?}");
        assert!((ours.x - dottie).abs() <= 4e-16, "{ours:?}");
        assert!(
            ours.bracket.0 <= dottie && dottie <= ours.bracket.1,
            "{ours:?}"
        );
        assert!(ours.evaluations <= 15, "{ours:?}");
        eprintln!(
            "roots 0.0.8 find_root_brent: {theirs:?} (error {:e}) after {} evaluations; \
             zeroin: {} (error {:e}) after {} + 2",
            theirs
                .as_ref()
                .map(|t| (t - dottie).abs())
                .unwrap_or(f64::NAN),
            n_roots.get(),
            ours.x,
            (ours.x - dottie).abs(),
            ours.evaluations
        );
    }
}
