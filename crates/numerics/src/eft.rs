//! Error-free transformations of floating-point sums and products: each returns the rounded
//! result and its exact rounding error, so that $a + b = s + e$ and $ab = p + e$ hold exactly
//! in binary64 (barring overflow). The building blocks of compensated sums and dot products
//! and of double-double arithmetic.

/// $a + b = s + e$ exactly (Knuth's TwoSum, no condition on $a$ and $b$).
#[inline]
pub fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// $a + b = s + e$ exactly when $|a| \ge |b|$ (Dekker's FastTwoSum).
#[inline]
pub fn quick_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

/// $a = h + l$ with $h$ and $l$ of 26 significant bits each (Veltkamp's split).
#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let h = c - (c - a);
    (h, a - h)
}

/// $ab = p + e$ exactly (Dekker's TwoProduct; no fused multiply-add needed).
#[inline]
pub fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, al * bl - (((p - ah * bh) - al * bh) - ah * bl))
}
