//! Gauss-Legendre quadrature: `gyrobeam_numerics`' rule under the names this crate has
//! always exported.

/// Nodes and weights of the $n$-point Gauss-Legendre rule on $[-1, 1]$ (exact for
/// polynomials of degree $2n-1$).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    gyrobeam_numerics::gauss_legendre(n)
}

/// $\int_a^b f$ by the composite `points`-point Gauss rule on `panels` equal panels.
pub fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize, points: usize) -> f64 {
    gyrobeam_numerics::integrate_gauss_n(f, a, b, panels, points)
}
