//! Bisection on an exact eigenvalue count.

use crate::FeError;

/// The first `n` roots of a counting function: `count(w)` is the number of natural
/// frequencies in $(0, w)$ [rad/s], including a 0 Hz mode 1 if `zero_mode` is set (then
/// the first root returned is 0). Each root is bisected to $4\epsilon$ relative.
pub fn bisect_roots(
    count: impl Fn(f64) -> usize,
    n: usize,
    zero_mode: bool,
) -> Result<Vec<f64>, FeError> {
    let mut out = Vec::with_capacity(n);
    let mut lo = 0.0_f64;
    for k in 1..=n {
        if k == 1 && zero_mode {
            out.push(0.0);
            continue;
        }
        let mut hi = if lo > 0.0 { 2.0 * lo } else { 1.0 };
        let mut tries = 0;
        while count(hi) < k {
            lo = lo.max(hi);
            hi *= 2.0;
            tries += 1;
            if tries > 200 || !hi.is_finite() {
                return Err(FeError::NoBracket {
                    mode: k,
                    omega_max_rad_s: hi,
                });
            }
        }
        // Tighten lo for this mode: lo is below root k-1 or at it; keep as is.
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
