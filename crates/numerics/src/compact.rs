//! Numbers in messages: short for any magnitude.

use std::borrow::Borrow;
use std::fmt;

/// A number written for a message: the shortest round-trip decimal (`0.25`, `1000`) where
/// that is short, scientific notation (`1e-15`, `1.7976931348623157e308`) for magnitudes
/// below $10^{-4}$ or from $10^{16}$ on, so that `1e300` is never written as 301 digits.
///
/// ```
/// use gyrobeam_numerics::Compact;
/// assert_eq!(Compact(0.25).to_string(), "0.25");
/// assert_eq!(Compact(1e300).to_string(), "1e300");
/// assert_eq!(Compact(-1e-15).to_string(), "-1e-15");
/// assert_eq!(Compact(f64::NAN).to_string(), "NaN");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compact(pub f64);

/// [`Compact`] of a number or a reference to one (for `#[error(...)]` arguments).
pub fn compact(x: impl Borrow<f64>) -> Compact {
    Compact(*x.borrow())
}

impl fmt::Display for Compact {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let a = x.abs();
        if !x.is_finite() || a == 0.0 || (1e-4..1e16).contains(&a) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}
