//! Double-double arithmetic (about 106 bits) for the Schur updates of the node-block
//! factorisation ([`crate::block_ldlh`]): error-free sums and products (Knuth's two-sum,
//! the fused multiply-add product) carried in an unevaluated pair $hi + lo$, $|lo| \le
//! \tfrac12\,\mathrm{ulp}(hi)$ (Dekker 1971; Hida, Li and Bailey 2001).

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

use num_complex::Complex64 as C64;

/// A real double-double number $hi + lo$.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

use gyrobeam_numerics::eft::{quick_two_sum, two_sum};

impl Dd {
    /// The double `x`.
    #[inline]
    pub(crate) fn new(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The nearest double.
    #[inline]
    pub(crate) fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// $1/x$ to double-double accuracy (one Newton step on the double reciprocal).
    #[inline]
    pub(crate) fn recip(self) -> Dd {
        let q1 = 1.0 / self.hi;
        // r = 1 - x q1, exactly enough: x q1 in double-double.
        let r = Dd::new(1.0) - self * Dd::new(q1);
        let q2 = r.hi / self.hi;
        let (s, e) = quick_two_sum(q1, q2);
        Dd { hi: s, lo: e }
    }
}

impl Add for Dd {
    type Output = Dd;
    #[inline]
    fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = quick_two_sum(s, e + t);
        let (hi, lo) = quick_two_sum(s, e + f);
        Dd { hi, lo }
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline]
    fn sub(self, b: Dd) -> Dd {
        self + (-b)
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline]
    fn mul(self, b: Dd) -> Dd {
        let p = self.hi * b.hi;
        let e = self.hi.mul_add(b.hi, -p);
        let e = e + (self.hi * b.lo + self.lo * b.hi);
        let (hi, lo) = quick_two_sum(p, e);
        Dd { hi, lo }
    }
}

/// A complex double-double number.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Cdd {
    pub re: Dd,
    pub im: Dd,
}

impl Cdd {
    /// The complex double `z`.
    #[inline]
    pub(crate) fn new(z: C64) -> Cdd {
        Cdd {
            re: Dd::new(z.re),
            im: Dd::new(z.im),
        }
    }

    /// The nearest complex double.
    #[inline]
    pub(crate) fn to_c64(self) -> C64 {
        C64::new(self.re.to_f64(), self.im.to_f64())
    }

    /// The conjugate.
    #[inline]
    pub(crate) fn conj(self) -> Cdd {
        Cdd {
            re: self.re,
            im: -self.im,
        }
    }

    /// $|\mathrm{Re}| + |\mathrm{Im}|$ of the leading parts (for pivot choices).
    #[inline]
    pub(crate) fn size(self) -> f64 {
        self.re.hi.abs() + self.im.hi.abs()
    }

    /// $|z|^2$.
    #[inline]
    pub(crate) fn norm_sqr(self) -> Dd {
        self.re * self.re + self.im * self.im
    }

    /// $z\,x$ for a real double-double $x$.
    #[inline]
    pub(crate) fn scale(self, x: Dd) -> Cdd {
        Cdd {
            re: self.re * x,
            im: self.im * x,
        }
    }
}

impl Add for Cdd {
    type Output = Cdd;
    #[inline]
    fn add(self, b: Cdd) -> Cdd {
        Cdd {
            re: self.re + b.re,
            im: self.im + b.im,
        }
    }
}

impl Sub for Cdd {
    type Output = Cdd;
    #[inline]
    fn sub(self, b: Cdd) -> Cdd {
        Cdd {
            re: self.re - b.re,
            im: self.im - b.im,
        }
    }
}

impl Mul for Cdd {
    type Output = Cdd;
    #[inline]
    fn mul(self, b: Cdd) -> Cdd {
        Cdd {
            re: self.re * b.re - self.im * b.im,
            im: self.re * b.im + self.im * b.re,
        }
    }
}

impl AddAssign for Cdd {
    #[inline]
    fn add_assign(&mut self, b: Cdd) {
        *self = *self + b;
    }
}

impl SubAssign for Cdd {
    #[inline]
    fn sub_assign(&mut self, b: Cdd) {
        *self = *self - b;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// $(1 + 2^{-30})^2 - 1 = 2^{-29} + 2^{-60}$: double keeps only $2^{-29}$ (the
    /// $2^{-60}$ is below the unit roundoff of 1), double-double both terms exactly (the
    /// difference is itself a double); and
    /// $3 \cdot (1/3) = 1$ to $10^{-31}$.
    #[test]
    // Exact equality is the point: these sums and products are error-free.
    #[allow(clippy::float_cmp)]
    fn double_double_keeps_what_double_loses() {
        let x = 1.0 + 2f64.powi(-30);
        assert_eq!(x * x - 1.0, 2f64.powi(-29));
        let a = Dd::new(x);
        let d = a * a - Dd::new(1.0);
        // The difference is a double again, so double-double holds it in `hi` alone.
        assert_eq!(d.hi, 2f64.powi(-29) + 2f64.powi(-60));
        assert_eq!(d.lo, 0.0);
        let third = Dd::new(3.0).recip();
        let one = third * Dd::new(3.0) - Dd::new(1.0);
        assert!(one.to_f64().abs() < 1e-31, "{one:?}");
        let z = Cdd::new(C64::new(1.0, 2.0)) * Cdd::new(C64::new(3.0, -1.0));
        assert_eq!(z.to_c64(), C64::new(5.0, 5.0));
    }
}
