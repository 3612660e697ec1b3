//! Ratios of power series in $z$, with their value at $0$ subtracted exactly.
//!
//! Every member dynamic-stiffness coefficient is $f = N(z)/D(z)$ with $N$, $D$ entire in
//! $z$ ($z = x^4$ for bending, $z = y^2$ for axial and torsion waves). The dynamic part
//! $g = (f - f(0))/z$ is needed without cancellation at small $z$ (it carries the rigid-body
//! inertia); from the coefficients, $g = \sum_k (N_{k+1} - f_0 D_{k+1}) z^k / D(z)$ with
//! $f_0 = N_0/D_0$, the constant terms cancelling analytically.

/// Number of series terms kept; enough for $|z| \le 16$ ($x \le 2$ in bending) to
/// full precision, the terms falling like $4^k z^k/(4k)!$ or $z^k/(2k)!$.
pub(crate) const TERMS: usize = 18;

/// A ratio $N(z)/D(z)$ of two power series with precomputed coefficients.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SeriesRatio {
    num: [f64; TERMS],
    den: [f64; TERMS],
    /// Coefficients of $(N - f_0 D)/z$.
    reduced: [f64; TERMS],
}

fn horner(c: &[f64; TERMS], z: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * z + ck)
}

impl SeriesRatio {
    /// Builds the ratio from coefficient functions $k \mapsto N_k$, $k \mapsto D_k$.
    pub(crate) fn new(num: impl Fn(usize) -> f64, den: impl Fn(usize) -> f64) -> Self {
        let mut n = [0.0; TERMS];
        let mut d = [0.0; TERMS];
        for k in 0..TERMS {
            n[k] = num(k);
            d[k] = den(k);
        }
        let f0 = n[0] / d[0];
        let mut reduced = [0.0; TERMS];
        for k in 0..TERMS - 1 {
            reduced[k] = n[k + 1] - f0 * d[k + 1];
        }
        SeriesRatio {
            num: n,
            den: d,
            reduced,
        }
    }

    /// The denominator $D(z)$.
    pub(crate) fn den_at(&self, z: f64) -> f64 {
        horner(&self.den, z)
    }

    /// $(f(z), (f(z) - f_0)/z)$.
    pub(crate) fn eval(&self, z: f64) -> (f64, f64) {
        let d = horner(&self.den, z);
        (horner(&self.num, z) / d, horner(&self.reduced, z) / d)
    }
}

/// $n!$ as a float.
pub(crate) fn factorial(n: usize) -> f64 {
    (1..=n).map(|k| k as f64).product()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cotangent_ratio_matches_closed_form() {
        // y cot y = [sum (-1)^k y^{2k}/(2k)!] / [sum (-1)^k y^{2k}/(2k+1)!], z = y^2.
        let r = SeriesRatio::new(
            |k| (-1f64).powi(k as i32) / factorial(2 * k),
            |k| (-1f64).powi(k as i32) / factorial(2 * k + 1),
        );
        for y in [0.3_f64, 1.0, 1.9] {
            let (f, g) = r.eval(y * y);
            let exact = y / y.tan();
            assert!((f - exact).abs() < 2e-16 * 4.0, "{y}: {f} {exact}");
            // g = (y cot y - 1)/y^2 from the direct form is accurate at y ~ 1.
            if y > 0.9 {
                assert!((g - (exact - 1.0) / (y * y)).abs() < 1e-15);
            }
        }
        // -1/3 at z -> 0 (the consistent axial mass, mL/3).
        assert!((r.eval(0.0).1 + 1.0 / 3.0).abs() < 1e-16);
    }
}
