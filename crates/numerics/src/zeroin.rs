//! Brent's zeroin on a sign-change bracket, with a relative tolerance.
//!
//! The characteristic function's magnitude varies over hundreds of decades between the
//! nutation root ($\sim10^{-6}$ rad/s at low spin) and high modes, so any test on $|f|$ or an
//! absolute $|\Delta x|$ is meaningless: convergence here is declared only on the bracket
//! width relative to the root, $|b - a| \le 2\epsilon|b| + r_{tol}|b|$. This is the classic
//! Forsythe-Malcolm-Moler `zeroin` (Brent 1973, ch. 4). It takes the already-evaluated
//! bracket ends, so a root polished after a bracketing search costs no extra evaluations
//! for the ends.
//!
//! [`zeroin_with`] takes a [`ZeroinParams`]; besides the tolerance and the evaluation limit
//! it can stop early on a small interpolation step ([`ZeroinParams::step_stop`]), for
//! functions whose every evaluation is expensive and whose last digits are rounding noise.
//! Without that option [`zeroin_with`] is [`zeroin`], iterate for iterate.

/// A root found by [`zeroin`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bracketed {
    /// The root estimate (the bracket end with the smaller |f|).
    pub x: f64,
    /// Final bracket, containing a sign change.
    pub bracket: (f64, f64),
    /// Function evaluations spent inside [`zeroin`] (the two end values are not counted).
    pub evaluations: usize,
    /// Whether the tolerance was met (false: `max_evaluations` ran out first).
    pub converged: bool,
}

/// The early stop of [`ZeroinParams::step_stop`]: an accepted interpolation step $d$ from
/// the iterate $b$ with $|d| \le$ `step_rtol` $|b|$, taken when $|b - a|$ (the iterate's
/// distance to zeroin's previous point $a$) is below `trust_rtol` $|b|$, ends the
/// iteration at $b + d$ without evaluating it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepStop {
    /// Relative size of an interpolation step below which the stepped point is the root.
    pub step_rtol: f64,
    /// Relative length of the last step below which a small step is trusted (the function
    /// is then nearly linear over the bracket).
    pub trust_rtol: f64,
}

/// Parameters of [`zeroin_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct ZeroinParams {
    /// Relative tolerance on the bracket width (default $10^{-15}$).
    pub rtol: f64,
    /// Evaluation limit inside the iteration (default 200).
    pub max_evaluations: usize,
    /// Early stop on a small interpolation step (default none).
    pub step_stop: Option<StepStop>,
}

impl Default for ZeroinParams {
    fn default() -> Self {
        ZeroinParams {
            rtol: 1e-15,
            max_evaluations: 200,
            step_stop: None,
        }
    }
}

impl ZeroinParams {
    /// Sets the relative tolerance.
    pub fn rtol(mut self, rtol: f64) -> Self {
        self.rtol = rtol;
        self
    }
    /// Sets the evaluation limit.
    pub fn max_evaluations(mut self, n: usize) -> Self {
        self.max_evaluations = n;
        self
    }
    /// Stops once an interpolation step is below `step_rtol` of the iterate after a last
    /// step below `trust_rtol` of it ([`StepStop`]).
    pub fn step_stop(mut self, step_rtol: f64, trust_rtol: f64) -> Self {
        self.step_stop = Some(StepStop {
            step_rtol,
            trust_rtol,
        });
        self
    }
}

/// Finds a zero of `f` in $[a, b]$ given $f(a) = f_a$ and $f(b) = f_b$ of opposite sign (or
/// zero). Stops when the bracket is narrower than $4\epsilon|x| + r_{tol}|x|$ or after
/// `max_evaluations`. Returns `None` if the end values do not bracket a sign change.
pub fn zeroin<F: FnMut(f64) -> f64>(
    f: F,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    rtol: f64,
    max_evaluations: usize,
) -> Option<Bracketed> {
    zeroin_with(
        f,
        a,
        fa,
        b,
        fb,
        &ZeroinParams {
            rtol,
            max_evaluations,
            step_stop: None,
        },
    )
}

/// [`zeroin`] with its parameters in a [`ZeroinParams`]. With a [`StepStop`] the iteration
/// can also end on a small interpolation step: the result is then the stepped point $x$
/// (not evaluated), `converged` is true and `bracket` is the sign-change bracket around it.
pub fn zeroin_with<F: FnMut(f64) -> f64>(
    mut f: F,
    a: f64,
    fa: f64,
    b: f64,
    fb: f64,
    params: &ZeroinParams,
) -> Option<Bracketed> {
    let (rtol, max_evaluations) = (params.rtol, params.max_evaluations);
    if fa == 0.0 {
        return Some(Bracketed {
            x: a,
            bracket: (a, a),
            evaluations: 0,
            converged: true,
        });
    }
    if fb == 0.0 {
        return Some(Bracketed {
            x: b,
            bracket: (b, b),
            evaluations: 0,
            converged: true,
        });
    }
    if (fa > 0.0) == (fb > 0.0) || !fa.is_finite() || !fb.is_finite() {
        return None;
    }
    let (mut a, mut fa, mut b, mut fb) = (a, fa, b, fb);
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    let mut evaluations = 0;
    loop {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * rtol * b.abs();
        let m = 0.5 * (c - b);
        let converged = m.abs() <= tol || fb == 0.0;
        if converged || evaluations >= max_evaluations {
            let (lo, hi) = if b < c { (b, c) } else { (c, b) };
            return Some(Bracketed {
                x: b,
                bracket: (lo, hi),
                evaluations,
                converged,
            });
        }
        if e.abs() < tol || fa.abs() <= fb.abs() {
            d = m;
            e = m;
        } else {
            let s = fb / fa;
            let (mut p, mut q);
            if a.to_bits() == c.to_bits() {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < 3.0 * m * q - (tol * q).abs() && p < (0.5 * e * q).abs() {
                e = d;
                d = p / q;
                // Inside the bracket by the acceptance test.
                if let Some(stop) = params.step_stop {
                    if d.abs() <= stop.step_rtol * b.abs()
                        && (b - a).abs() <= stop.trust_rtol * b.abs()
                    {
                        let (lo, hi) = if b < c { (b, c) } else { (c, b) };
                        return Some(Bracketed {
                            x: b + d,
                            bracket: (lo, hi),
                            evaluations,
                            converged: true,
                        });
                    }
                }
            } else {
                d = m;
                e = m;
            }
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        evaluations += 1;
    }
}
