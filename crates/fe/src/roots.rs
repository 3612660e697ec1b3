//! Bisection on an exact eigenvalue count (the algorithm is
//! `gyrobeam_numerics::first_roots`).

use crate::FeError;

/// The first `n` roots of a counting function: `count(w)` is the number of natural
/// frequencies in $(0, w)$ [rad/s], including a 0 Hz mode 1 if `zero_mode` is set (then
/// the first root returned is 0). Each root is bisected to $4\epsilon$ relative.
pub fn bisect_roots(
    count: impl Fn(f64) -> usize,
    n: usize,
    zero_mode: bool,
) -> Result<Vec<f64>, FeError> {
    gyrobeam_numerics::first_roots(count, n, zero_mode).map_err(crate::integrate::from_numerics)
}
