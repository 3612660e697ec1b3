//! Root isolation certified by an exact root count.
//!
//! A *counting function* $N(x)$ is the number of roots below $x$ (counted with
//! multiplicity), non-decreasing, and exact: a Sturm count, the inertia of a dynamic
//! stiffness matrix (Wittrick-Williams), or the number of negative pivots of a banded
//! $LDL^H$. With it, the $k$-th root ($k \ge 1$) is the point where $N$ steps from below
//! $k$ to at least $k$, and bisection on $N$ can neither miss a root nor take one root for
//! two, however close the roots are. Sign changes alone cannot see a close pair inside a
//! sampling cell.
//!
//! * [`isolate_root`]: the $k$-th root in a bracket $[a, b]$ with $N(a) < k \le N(b)$.
//!   Bisects on the count until the bracket holds exactly one root, then (if a continuous
//!   function that changes sign at the root is given) polishes it ([`Polish`]). If the
//!   bracket shrinks to rounding width with more than one root inside, the root is
//!   multiple to working precision: the midpoint is returned with that multiplicity. A
//!   count evaluated inside the bracket is clamped into $[N(a), N(b)]$ (a computed count
//!   need not be monotone within the rounding band of a cluster), so the multiplicity
//!   never exceeds the roots the bracket holds.
//! * [`first_roots`]: the first $n$ positive roots of a count on $(0, \infty)$, found by
//!   doubling an upper bound and bisecting the count to $4\epsilon$ relative.
//! * [`bisect_sign`]: plain bisection on a sign change, to full precision.

use crate::zeroin::zeroin;
use crate::NumericsError;

/// How [`isolate_root`] refines an isolated simple root.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum Polish {
    /// Keep bisecting the count to $4\epsilon$ relative (no function needed).
    Count,
    /// Bisection on the sign of the function, to the last bit.
    Bisection,
    /// Brent's [`zeroin`] on the function with this relative tolerance.
    Zeroin {
        /// Relative tolerance on the bracket width.
        rtol: f64,
    },
}

/// A root located by [`isolate_root`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CountedRoot {
    /// The root estimate.
    pub x: f64,
    /// A bracket with $N(a) \le k - 1$ and $N(b) \ge k$ (after a polish by the function it
    /// is the function's final sign-change bracket).
    pub bracket: (f64, f64),
    /// Number of roots in the final bracket: 1 for an isolated root, more when the count
    /// jumps by more than one over a bracket shrunk to rounding width.
    pub multiplicity: usize,
}

/// Parameters of [`isolate_root`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct IsolationParams {
    /// How an isolated root is refined (default [`Polish::Bisection`]).
    pub polish: Polish,
    /// Evaluation limit of a [`Polish::Zeroin`] polish (default 200).
    pub max_evaluations: usize,
}

impl Default for IsolationParams {
    fn default() -> Self {
        IsolationParams {
            polish: Polish::Bisection,
            max_evaluations: 200,
        }
    }
}

impl IsolationParams {
    /// Sets the polish.
    pub fn polish(mut self, polish: Polish) -> Self {
        self.polish = polish;
        self
    }
    /// Sets the evaluation limit of a zeroin polish.
    pub fn max_evaluations(mut self, n: usize) -> Self {
        self.max_evaluations = n;
        self
    }
}

/// Whether $[a, b]$ is narrower than rounding: $b - a \le 4\epsilon\max(|a|, |b|)$ or no
/// double lies strictly between.
fn at_rounding(a: f64, b: f64) -> bool {
    let m = 0.5 * (a + b);
    b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()) || m <= a || m >= b
}

/// The `k`-th root ($k \ge 1$) of the counting function `count` in $[a, b]$, which must
/// satisfy $N(a) < k \le N(b)$. `f`, if given, must be continuous and change sign at every
/// simple root (it is used only once the bracket holds exactly one root, and only if its
/// end values differ in sign; otherwise the count is bisected to rounding).
pub fn isolate_root<C, F>(
    mut count: C,
    mut f: Option<F>,
    k: usize,
    a: f64,
    b: f64,
    params: &IsolationParams,
) -> Result<CountedRoot, NumericsError>
where
    C: FnMut(f64) -> usize,
    F: FnMut(f64) -> f64,
{
    if k == 0 {
        return Err(NumericsError::InvalidArgument {
            name: "k",
            value: 0.0,
            requirement: ">= 1",
        });
    }
    if !(a.is_finite() && b.is_finite() && a < b) {
        return Err(NumericsError::InvalidArgument {
            name: "bracket",
            value: b - a,
            requirement: "finite with a < b",
        });
    }
    let (mut na, mut nb) = (count(a), count(b));
    if na >= k || nb < k {
        return Err(NumericsError::NoBracket { root: k, x_max: b });
    }
    let (mut a, mut b) = (a, b);
    loop {
        if na + 1 == k && nb == k {
            if let Some(g) = f.as_mut() {
                let (fa, fb) = (g(a), g(b));
                if fa.is_finite() && fb.is_finite() && ((fa > 0.0) != (fb > 0.0) || fb == 0.0) {
                    match params.polish {
                        Polish::Bisection => {
                            let x = bisect_sign(&mut *g, a, fa, b, usize::MAX);
                            return Ok(CountedRoot {
                                x,
                                bracket: (a, b),
                                multiplicity: 1,
                            });
                        }
                        Polish::Zeroin { rtol } => {
                            // Out of evaluations: bisect the count further and retry.
                            if let Some(r) =
                                zeroin(&mut *g, a, fa, b, fb, rtol, params.max_evaluations)
                                    .filter(|r| r.converged)
                            {
                                return Ok(CountedRoot {
                                    x: r.x,
                                    bracket: r.bracket,
                                    multiplicity: 1,
                                });
                            }
                        }
                        Polish::Count => {}
                    }
                }
            }
        }
        if at_rounding(a, b) {
            return Ok(CountedRoot {
                x: 0.5 * (a + b),
                bracket: (a, b),
                multiplicity: nb - na,
            });
        }
        let m = 0.5 * (a + b);
        // Clamped into the bracket's range: a count that is not monotone (inside the
        // rounding band of a cluster) can neither credit the bracket with roots it did not
        // hold nor lose the ones it did.
        let nm = count(m).clamp(na, nb);
        if nm >= k {
            b = m;
            nb = nm;
        } else {
            a = m;
            na = nm;
        }
    }
}

/// The most doublings [`first_roots`] takes to bracket one root: enough to cross the whole
/// `f64` range, from the least subnormal ($2^{-1074}$) to above `f64::MAX` ($2^{1024}$), so
/// that a spectrum spanning hundreds of decades (a torsion family at $10^{-77}$ rad/s below
/// bending modes near 1 rad/s) is bracketed; the search stays bounded.
const MAX_DOUBLINGS: usize = 2100;

/// The first `n` roots in $[0, \infty)$ of a count `count(x)` = number of roots in
/// $(0, x)$. If `zero_root` is set, root 1 is $x = 0$ itself (not seen by the count, which
/// then counts it among the roots in $(0, x)$) and is returned as 0.
///
/// For each root in turn an upper bound is found by doubling from the previous root (or
/// from 1), then the count is bisected to $4\epsilon$ relative and the midpoint returned.
pub fn first_roots(
    count: impl Fn(f64) -> usize,
    n: usize,
    zero_root: bool,
) -> Result<Vec<f64>, NumericsError> {
    let mut out = Vec::with_capacity(n);
    let mut lo = 0.0_f64;
    for k in 1..=n {
        if k == 1 && zero_root {
            out.push(0.0);
            continue;
        }
        let mut hi = if lo > 0.0 { 2.0 * lo } else { 1.0 };
        let mut tries = 0;
        while count(hi) < k {
            lo = lo.max(hi);
            hi *= 2.0;
            tries += 1;
            if tries > MAX_DOUBLINGS || !hi.is_finite() {
                return Err(NumericsError::NoBracket { root: k, x_max: hi });
            }
        }
        let (mut a, mut b) = (lo, hi);
        while b - a > 4.0 * f64::EPSILON * b {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            if count(m) >= k {
                b = m;
            } else {
                a = m;
            }
        }
        out.push(0.5 * (a + b));
        lo = a;
    }
    Ok(out)
}

/// Bisection on a sign change of `f` in $[a, b]$ given $f(a) = f_a$: halves until no double
/// lies between the ends or `max_iterations` halvings are done, and returns the midpoint.
/// An exactly zero midpoint value moves the upper end.
pub fn bisect_sign(
    mut f: impl FnMut(f64) -> f64,
    mut a: f64,
    fa: f64,
    mut b: f64,
    max_iterations: usize,
) -> f64 {
    let positive = fa > 0.0;
    let mut done = 0;
    while done < max_iterations {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if (fm > 0.0) == positive && fm != 0.0 {
            a = m;
        } else {
            b = m;
        }
        done += 1;
    }
    0.5 * (a + b)
}
