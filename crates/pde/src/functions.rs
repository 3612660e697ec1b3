//! Cancellation-free combinations of circular and hyperbolic functions.
//!
//! Every bending quantity of the characteristic function is linear in $\cosh x$,
//! $\sinh x$ and 1 (with $x = \beta_1 L$), so dividing by $\cosh x$ leaves bounded
//! functions that cannot overflow for any mode number. Two of them, $1 - \cos x\cosh x$
//! ($= x^4/6 + \dots$) and $\sin x\cosh x - \cos x \sinh x$ ($= 2x^3/3 + \dots$), lose
//! all significance at small $x$ when formed directly; they are summed from their
//! Taylor series below $x = 1.5$.

/// Below this $x$ the two cancelling combinations are summed from their series.
pub(crate) const SERIES_THRESHOLD: f64 = 1.5;

/// The scaled combinations at one $x = \beta_1 L \ge 0$; every field is divided by $\cosh x$
/// except `cos`, `sin` and `cosh_inv` itself.
#[derive(Debug, Clone, Copy)]
pub struct ScaledBeamFunctions {
    /// $\cos x$.
    pub cos: f64,
    /// $\sin x$.
    pub sin: f64,
    /// $\operatorname{sech} x = 1/\cosh x$ (underflows gracefully to 0).
    pub cosh_inv: f64,
    /// $\tanh x$.
    pub tanh: f64,
    /// $(1 + \cos x \cosh x)/\cosh x$: zero at the clamped-free (cantilever) roots.
    pub one_plus_cc: f64,
    /// $(1 - \cos x \cosh x)/\cosh x$: zero at the free-free roots.
    pub one_minus_cc: f64,
    /// $(\sin x \cosh x + \cos x \sinh x)/\cosh x$.
    pub sc_plus_cs: f64,
    /// $(\sin x \cosh x - \cos x \sinh x)/\cosh x$.
    pub sc_minus_cs: f64,
    /// $\sin x \sinh x / \cosh x$.
    pub ss: f64,
    /// $(1 - \cos x\cosh x)/(x^4\cosh x)$, $\to 1/6$ as $x \to 0$ (no underflow).
    pub one_minus_cc_x4: f64,
    /// $(\sin x\cosh x - \cos x\sinh x)/(x^3\cosh x)$, $\to 2/3$ as $x \to 0$.
    pub sc_minus_cs_x3: f64,
    /// $(\sin x\cosh x + \cos x\sinh x)/(x\cosh x)$, $\to 2$ as $x \to 0$.
    pub sc_plus_cs_x: f64,
}

/// $1 - \cos x \cosh x = -\sum_{k\ge1} (-4)^k x^{4k}/(4k)!$, accurate for $|x| \lesssim 2$.
pub fn one_minus_cos_cosh_series(x: f64) -> f64 {
    let x4 = x.powi(4);
    let mut term = 1.0; // k = 0 term of cos x cosh x
    let mut sum = 0.0;
    let mut k = 0.0_f64;
    loop {
        term *= -4.0 * x4 / ((4.0 * k + 1.0) * (4.0 * k + 2.0) * (4.0 * k + 3.0) * (4.0 * k + 4.0));
        k += 1.0;
        sum -= term;
        if term.abs() <= 1e-18 * sum.abs() || k > 40.0 {
            break;
        }
    }
    sum
}

/// $\sin x \cosh x - \cos x \sinh x = -\sum_{k\ge1} (-4)^k x^{4k-1}/(4k-1)!$, accurate for
/// $|x| \lesssim 2$.
pub fn sin_cosh_minus_cos_sinh_series(x: f64) -> f64 {
    let x4 = x.powi(4);
    // k = 1 term: 4 x^3 / 3! = 2x^3/3
    let mut term = -4.0 * x.powi(3) / 6.0; // (-4)^1 x^3 / 3!
    let mut sum = -term;
    let mut k = 1.0_f64;
    loop {
        term *= -4.0 * x4 / ((4.0 * k) * (4.0 * k + 1.0) * (4.0 * k + 2.0) * (4.0 * k + 3.0));
        k += 1.0;
        sum -= term;
        if term.abs() <= 1e-18 * sum.abs() || k > 40.0 {
            break;
        }
    }
    sum
}

/// $(1 - \cos x\cosh x)/x^4 = -\sum_{k\ge1} (-4)^k x^{4k-4}/(4k)!$ (no underflow at tiny $x$).
pub fn one_minus_cos_cosh_over_x4_series(x: f64) -> f64 {
    series(x, |k| 1.0 / factorial(4 * k), 1)
}

/// $(\sin x\cosh x - \cos x\sinh x)/x^3 = -\sum_{k\ge1} (-4)^k x^{4k-4}/(4k-1)!$.
pub fn sin_cosh_minus_cos_sinh_over_x3_series(x: f64) -> f64 {
    series(x, |k| 1.0 / factorial(4 * k - 1), 1)
}

/// $(\sin x\cosh x + \cos x\sinh x)/x = 2\sum_{k\ge0} (-4)^k x^{4k}/(4k+1)!$.
pub fn sin_cosh_plus_cos_sinh_over_x_series(x: f64) -> f64 {
    -2.0 * series(x, |k| 1.0 / factorial(4 * k + 1), 0)
}

fn factorial(n: u32) -> f64 {
    (1..=n).map(f64::from).product()
}

/// $-\sum_{k \ge k_0} (-4)^k c_k x^{4(k - k_0)}$ for $|x| \lesssim 2$, summed until the terms
/// no longer matter.
fn series(x: f64, coefficient: impl Fn(u32) -> f64, k0: u32) -> f64 {
    let x4 = x.powi(4);
    let mut sum = 0.0;
    let mut power = 1.0; // x^{4(k - k0)}
    let mut sign4 = (-4.0_f64).powi(k0 as i32);
    for k in k0..k0 + 24 {
        let term = sign4 * coefficient(k) * power;
        sum -= term;
        if term.abs() <= 1e-18 * sum.abs() {
            break;
        }
        power *= x4;
        sign4 *= -4.0;
    }
    sum
}

/// The number of roots of $1 + \cos x\cosh x = 0$ (the clamped-free beam) in $(0, x)$,
/// $x \ge 0$: exactly one root lies in each $((j-1)\pi, j\pi)$ (at $x = j\pi$ the function
/// has the sign $(-1)^j$ and at $0$ the value 2), so with $i = \lfloor x/\pi\rfloor$ the count
/// is $i$, plus one if the sign at $x$ differs from $(-1)^i$. The sign is taken from the
/// scaled $(1 + \cos x\cosh x)/\cosh x$, which cannot overflow.
pub fn clamped_free_count(x: f64) -> usize {
    let i = (x / std::f64::consts::PI).floor();
    let parity = if i % 2.0 == 0.0 { 1.0 } else { -1.0 };
    let d = sech(x) + x.cos();
    // `as` saturates: no overflow at absurd arguments.
    (i + f64::from(u8::from(d * parity < 0.0))) as usize
}

/// $\operatorname{sech} x$ without overflow.
pub fn sech(x: f64) -> f64 {
    let e = (-x.abs()).exp();
    2.0 * e / (1.0 + e * e)
}

impl ScaledBeamFunctions {
    /// Evaluates all combinations at $x \ge 0$.
    pub fn new(x: f64) -> Self {
        let (sin, cos) = x.sin_cos();
        let (cosh_inv, tanh, one_minus_cc_x4, sc_minus_cs_x3, sc_plus_cs_x) =
            if x < SERIES_THRESHOLD {
                let cosh_inv = sech(x);
                (
                    cosh_inv,
                    x.tanh(),
                    one_minus_cos_cosh_over_x4_series(x) * cosh_inv,
                    sin_cosh_minus_cos_sinh_over_x3_series(x) * cosh_inv,
                    sin_cosh_plus_cos_sinh_over_x_series(x) * cosh_inv,
                )
            } else {
                // One exponential for both: no cancellation in 1 - e^{-2x} for x >= 1.5.
                let e = (-x).exp();
                let e2 = e * e;
                let cosh_inv = 2.0 * e / (1.0 + e2);
                let tanh = (1.0 - e2) / (1.0 + e2);
                (
                    cosh_inv,
                    tanh,
                    (cosh_inv - cos) / x.powi(4),
                    (sin - cos * tanh) / x.powi(3),
                    (sin + cos * tanh) / x,
                )
            };
        let (x3, x4) = (x.powi(3), x.powi(4));
        ScaledBeamFunctions {
            cos,
            sin,
            cosh_inv,
            tanh,
            one_plus_cc: cosh_inv + cos,
            one_minus_cc: one_minus_cc_x4 * x4,
            sc_plus_cs: sc_plus_cs_x * x,
            sc_minus_cs: sc_minus_cs_x3 * x3,
            ss: sin * tanh,
            one_minus_cc_x4,
            sc_minus_cs_x3,
            sc_plus_cs_x,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn series_match_direct_forms_where_direct_is_accurate() {
        // At x = 1.4 the direct forms lose at most a factor ~10 of their precision.
        for &x in &[0.9_f64, 1.2, 1.4, 1.49] {
            let direct = 1.0 - x.cos() * x.cosh();
            assert_relative_eq!(one_minus_cos_cosh_series(x), direct, max_relative = 1e-13);
            let direct = x.sin() * x.cosh() - x.cos() * x.sinh();
            assert_relative_eq!(
                sin_cosh_minus_cos_sinh_series(x),
                direct,
                max_relative = 1e-13
            );
        }
    }

    #[test]
    fn reduced_series_match_full_series_and_survive_underflow() {
        for &x in &[0.3_f64, 1.0, 1.49] {
            assert_relative_eq!(
                one_minus_cos_cosh_over_x4_series(x) * x.powi(4),
                one_minus_cos_cosh_series(x),
                max_relative = 1e-15
            );
            assert_relative_eq!(
                sin_cosh_minus_cos_sinh_over_x3_series(x) * x.powi(3),
                sin_cosh_minus_cos_sinh_series(x),
                max_relative = 1e-15
            );
            assert_relative_eq!(
                sin_cosh_plus_cos_sinh_over_x_series(x) * x,
                x.sin() * x.cosh() + x.cos() * x.sinh(),
                max_relative = 1e-15
            );
        }
        // x^4 underflows at 1e-100; the reduced functions do not.
        let f = ScaledBeamFunctions::new(1e-100);
        assert_relative_eq!(f.one_minus_cc_x4, 1.0 / 6.0, max_relative = 1e-15);
        assert_relative_eq!(f.sc_minus_cs_x3, 2.0 / 3.0, max_relative = 1e-15);
        assert_relative_eq!(f.sc_plus_cs_x, 2.0, max_relative = 1e-15);
    }

    #[test]
    fn series_leading_terms_at_tiny_x() {
        // Leading Taylor terms x^4/6 and 2x^3/3 (next terms are O(x^8), O(x^7)).
        let x = 1e-4_f64;
        assert_relative_eq!(
            one_minus_cos_cosh_series(x),
            x.powi(4) / 6.0,
            max_relative = 1e-15
        );
        assert_relative_eq!(
            sin_cosh_minus_cos_sinh_series(x),
            2.0 * x.powi(3) / 3.0,
            max_relative = 1e-15
        );
    }

    #[test]
    fn exponential_forms_match_libm() {
        for &x in &[1.5, 2.0, 7.3, 30.0, 400.0] {
            let f = ScaledBeamFunctions::new(x);
            assert_relative_eq!(f.tanh, x.tanh(), max_relative = 4e-16);
            assert_relative_eq!(f.cosh_inv, 1.0 / x.cosh(), max_relative = 4e-16);
        }
    }

    #[test]
    fn scaled_functions_are_finite_far_beyond_cosh_overflow() {
        let f = ScaledBeamFunctions::new(2000.0);
        for v in [
            f.one_plus_cc,
            f.one_minus_cc,
            f.sc_plus_cs,
            f.sc_minus_cs,
            f.ss,
        ] {
            assert!(v.is_finite() && v.abs() <= 2.0);
        }
    }

    #[test]
    fn both_forms_agree_at_the_series_threshold() {
        // At the switch-over both the series and the direct (scaled) forms are accurate, so
        // they must agree to a few ulps at the same x (no jump in the function).
        for x in [
            0.99 * SERIES_THRESHOLD,
            SERIES_THRESHOLD,
            1.01 * SERIES_THRESHOLD,
        ] {
            let sech_x = sech(x);
            let series = one_minus_cos_cosh_series(x) * sech_x;
            assert_relative_eq!(series, sech_x - x.cos(), max_relative = 1e-14);
            let series = sin_cosh_minus_cos_sinh_series(x) * sech_x;
            assert_relative_eq!(series, x.sin() - x.cos() * x.tanh(), max_relative = 1e-14);
        }
    }
}
