//! Gauss-Legendre quadrature: the $n$-point rule and its composite form on equal panels.

/// Nodes and weights of the $n$-point Gauss-Legendre rule on $[-1, 1]$, nodes descending.
///
/// Exact for polynomials of degree $2n-1$; nodes from Newton's method on the Legendre
/// recurrence (Tricomi's initial guess), converged to machine precision.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * z * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { z } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (z * pn - pm) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// The 8-point nodes on $[-1, 1]$, ascending (Abramowitz & Stegun table 25.4, to the last
/// digit of a double; [`gauss_legendre`]`(8)` agrees to 2e-16 in the nodes and 1e-15 in
/// the weights, whose Newton formula loses a few bits; tested).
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

/// The nodes and weights `(x, w)` of the composite 8-point rule (exact to degree 15 on each
/// panel) on `panels` equal panels of $[a, b]$.
pub fn composite_rule(a: f64, b: f64, panels: usize) -> Vec<(f64, f64)> {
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

/// $\int_a^b f$ by the composite 8-point rule on `panels` equal panels.
pub fn integrate_gauss(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    composite_rule(a, b, panels)
        .iter()
        .map(|&(x, w)| w * f(x))
        .sum()
}

/// $\int_a^b f$ by the composite `points`-point rule on `panels` equal panels.
pub fn integrate_gauss_n(
    f: impl Fn(f64) -> f64,
    a: f64,
    b: f64,
    panels: usize,
    points: usize,
) -> f64 {
    let (x, w) = gauss_legendre(points);
    let h = (b - a) / panels as f64;
    let mut sum = 0.0;
    for p in 0..panels {
        let mid = a + (p as f64 + 0.5) * h;
        for (xi, wi) in x.iter().zip(&w) {
            sum += wi * f(mid + 0.5 * h * xi);
        }
    }
    0.5 * h * sum
}
