//! Composite Gauss-Legendre quadrature (8 points per panel, exact to degree 15).

/// 8-point Gauss-Legendre nodes on $[-1, 1]$ (Abramowitz & Stegun table 25.4).
const X8: [f64; 8] = [
    -0.960_289_856_497_536_3,
    -0.796_666_477_413_626_7,
    -0.525_532_409_916_329,
    -0.183_434_642_495_649_8,
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
/// The matching weights.
const W8: [f64; 8] = [
    0.101_228_536_290_376_26,
    0.222_381_034_453_374_47,
    0.313_706_645_877_887_3,
    0.362_683_783_378_362,
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_47,
    0.101_228_536_290_376_26,
];

/// $\int_a^b f$ with `panels` equal panels of the 8-point rule.
pub fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    rule(a, b, panels).iter().map(|&(x, w)| w * f(x)).sum()
}

/// The nodes and weights of `panels` equal panels on $[a, b]$.
pub fn rule(a: f64, b: f64, panels: usize) -> Vec<(f64, f64)> {
    let h = (b - a) / panels as f64;
    let mut out = Vec::with_capacity(8 * panels);
    for p in 0..panels {
        let mid = a + (p as f64 + 0.5) * h;
        for (x, w) in X8.iter().zip(&W8) {
            out.push((mid + 0.5 * h * x, 0.5 * h * w));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn degree_fifteen_exact() {
        // Reference: \int_0^2 x^15 dx = 2^16/16 = 4096 exactly.
        let s: f64 = super::rule(0.0, 2.0, 1)
            .iter()
            .map(|(x, w)| w * x.powi(15))
            .sum();
        assert!((s - 4096.0).abs() < 1e-11);
    }
}
