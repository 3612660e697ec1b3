//! Composite Gauss-Legendre quadrature (8 points per panel, exact to degree 15): the rule
//! of `gyrobeam_numerics`, under the names this crate has always exported.

/// $\int_a^b f$ with `panels` equal panels of the 8-point rule.
pub fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    gyrobeam_numerics::integrate_gauss(f, a, b, panels)
}

/// The nodes and weights of `panels` equal panels on $[a, b]$.
pub fn rule(a: f64, b: f64, panels: usize) -> Vec<(f64, f64)> {
    gyrobeam_numerics::composite_rule(a, b, panels)
}
