//! Symmetric and antisymmetric blocks of a member, and its poles taken out exactly.
//!
//! # Why
//!
//! A uniform member's clamped-clamped frequencies (the poles of its dynamic stiffness)
//! coincide with natural frequencies of the free member: $\cos x\cosh x = 1$ for both, and
//! $y = n\pi$ for rods. At such a frequency one eigenvalue of the $12\times12$ matrix goes
//! through infinity while another goes through zero; formed in end coordinates, the small
//! one drowns in the rounding of the large one and the root is only found to
//! $\sqrt\epsilon$. Splitting each family into motions symmetric and antisymmetric about the
//! member's midpoint separates them, and the pole is then moved into one extra coordinate.
//!
//! # Blocks
//!
//! Rod ($v = y/2$): symmetric $(1, 1)/\sqrt2$ with $-y\tan v$, antisymmetric
//! $(1, -1)/\sqrt2$ with $y\cot v$. Bending ($u = x/2$, $s, c = \sin u, \cos u$, $t = \tanh u$,
//! $\sigma_s = s + ct$, $\sigma_a = s - ct$, on the dimensionless pattern coordinates
//! $(v, L\theta)$): symmetric $b_1 = (1, 0, 1, 0)/\sqrt2$, $b_2 = (0, 1, 0, -1)/\sqrt2$ with
//! $$F_s = \frac{1}{\sigma_s}\begin{pmatrix} -2x^3 s t & -x^2\sigma_a\\ -x^2\sigma_a & 2xc
//! \end{pmatrix},$$
//! antisymmetric $b_1 = (1, 0, -1, 0)/\sqrt2$, $b_2 = (0, 1, 0, 1)/\sqrt2$ with
//! $$F_a = \frac{1}{\sigma_a}\begin{pmatrix} 2x^3 c & x^2\sigma_s\\ x^2\sigma_s & 2xst
//! \end{pmatrix}$$
//! (from $1 - \cos x\cosh x = 2\cosh^2u\,\sigma_s\sigma_a$ and the half-angle forms of the
//! numerators; static limits $\mathrm{diag}(0, 2)$ and $((24, 12), (12, 6))$). Both have
//! $\det F = -x^4$.
//!
//! # The pole in an extra coordinate
//!
//! With $F = \begin{pmatrix} A & B\\ B & C\end{pmatrix}$ and $d = C$, $\gamma = B/C$,
//! $\alpha = -x^4/C$: $c^TFc = \alpha c_1^2 + d(c_2 + \gamma c_1)^2$, and $d(w^Tq)^2$ is the Schur
//! complement of $\begin{pmatrix} \cdot & sw\\ sw^T & -s/d\end{pmatrix}$ on an extra
//! coordinate. $\gamma$, $\alpha$ and $-s/d$ are entire through the pole ($-s/d \propto \sigma$),
//! so near it nothing large is formed. Sylvester on the Schur complement gives
//! $s\{D\} = s\{D_{\rm aug}\} - \#\{-s/d < 0\}$ and
//! $\det D = \det D_{\rm aug}/\prod(-s/d)$.

use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// A block is moved to an extra coordinate when its scaled denominator is below this.
pub(crate) const AUGMENT_BELOW: f64 = 0.25;

/// The two rod blocks at $y \ge 2$.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RodBlocks {
    /// $(-y\tan v, y\cot v)$ (dimensionless, times $EA/L$).
    pub p: [f64; 2],
    /// Static values $(0, 2)$.
    pub p0: [f64; 2],
    /// Denominators $(\cos v, \sin v)$.
    pub sigma: [f64; 2],
    pub j0: usize,
    pub ln_pole: f64,
}

/// Number of multiples of $\pi$ below `v`, consistent with the sign of `sin_v`.
pub(crate) fn multiples_of_pi_below(v: f64, sin_v: f64) -> usize {
    let q = v / PI;
    let mut n = q.floor();
    let parity = if n % 2.0 == 0.0 { 1.0 } else { -1.0 };
    if sin_v * parity < 0.0 {
        n += if q - n > 0.5 { 1.0 } else { -1.0 };
    }
    n.max(0.0) as usize
}

/// Number of odd multiples of $\pi/2$ below `v`, consistent with the sign of `cos_v`.
fn half_odd_multiples_below(v: f64, cos_v: f64) -> usize {
    // cos v has sign (-1)^k on ((k - 1/2) pi, (k + 1/2) pi).
    let q = v / PI + 0.5;
    let mut k = q.floor();
    let parity = if k % 2.0 == 0.0 { 1.0 } else { -1.0 };
    if cos_v * parity < 0.0 {
        k += if q - k > 0.5 { 1.0 } else { -1.0 };
    }
    k.max(0.0) as usize
}

impl RodBlocks {
    pub(crate) fn new(y: f64) -> Self {
        let v = 0.5 * y;
        let (s, c) = v.sin_cos();
        RodBlocks {
            p: [-y * s / c, y * c / s],
            p0: [0.0, 2.0],
            sigma: [c, s],
            j0: half_odd_multiples_below(v, c) + multiples_of_pi_below(v, s),
            ln_pole: (s * c).abs().ln(),
        }
    }

    /// Basis vectors on the two end dofs.
    pub(crate) fn basis(block: usize) -> [f64; 2] {
        if block == 0 {
            [FRAC_1_SQRT_2, FRAC_1_SQRT_2]
        } else {
            [FRAC_1_SQRT_2, -FRAC_1_SQRT_2]
        }
    }

    /// Extra-coordinate data of block `b`: diagonal $-1/p$ (per unit $EA/L$).
    pub(crate) fn pole_diagonal(&self, b: usize, y: f64) -> f64 {
        let [c, s] = self.sigma;
        if b == 0 {
            c / (y * s)
        } else {
            -s / (y * c)
        }
    }
}

/// The two bending blocks at $x \ge 2$.
#[derive(Debug, Clone, Copy)]
pub(crate) struct BendBlocks {
    /// $(A, B, C)$ of the symmetric and antisymmetric blocks.
    pub f: [[f64; 3]; 2],
    /// Static values.
    pub f0: [[f64; 3]; 2],
    /// $(\sigma_s, \sigma_a)$.
    pub sigma: [f64; 2],
    s: f64,
    c: f64,
    t: f64,
    pub j0: usize,
    pub ln_pole: f64,
}

/// Pattern-space basis vectors $(b_1, b_2)$ of the symmetric (0) and antisymmetric (1) block.
pub(crate) fn bend_basis(block: usize) -> [[f64; 4]; 2] {
    let h = FRAC_1_SQRT_2;
    if block == 0 {
        [[h, 0.0, h, 0.0], [0.0, h, 0.0, -h]]
    } else {
        [[h, 0.0, -h, 0.0], [0.0, h, 0.0, h]]
    }
}

impl BendBlocks {
    pub(crate) fn new(x: f64) -> Self {
        let u = 0.5 * x;
        let (s, c) = u.sin_cos();
        let e2 = (-x).exp();
        let t = (1.0 - e2) / (1.0 + e2);
        let ss = s + c * t;
        let sa = s - c * t;
        let (x2, x3) = (x * x, x * x * x);
        // Clamped roots: symmetric tan u = -tanh u, one in each ((k - 1/2) pi, k pi);
        // antisymmetric tan u = tanh u, one in each (k pi, (k + 1/2) pi), k >= 1.
        let ks = (u / PI + 0.5).floor();
        let j_s = if ks < 1.0 {
            0.0
        } else {
            let parity = if ks % 2.0 == 0.0 { 1.0 } else { -1.0 };
            ks - 1.0 + f64::from(u8::from(ss * parity > 0.0))
        };
        let ka = (u / PI).floor();
        let j_a = if ka < 1.0 {
            0.0
        } else {
            let parity = if ka % 2.0 == 0.0 { 1.0 } else { -1.0 };
            ka - 1.0 + f64::from(u8::from(sa * parity > 0.0))
        };
        BendBlocks {
            f: [
                [-2.0 * x3 * s * t / ss, -x2 * sa / ss, 2.0 * x * c / ss],
                [2.0 * x3 * c / sa, x2 * ss / sa, 2.0 * x * s * t / sa],
            ],
            f0: [[0.0, 0.0, 2.0], [24.0, 12.0, 6.0]],
            sigma: [ss, sa],
            s,
            c,
            t,
            j0: (j_s + j_a) as usize,
            ln_pole: (ss * sa).abs().ln(),
        }
    }

    /// $(\gamma, \alpha, -1/d)$ of block `b` at `x` (the last per unit $EI/L^3$).
    pub(crate) fn pole_split(&self, b: usize, x: f64) -> (f64, f64, f64) {
        let [ss, sa] = self.sigma;
        let (s, c, t) = (self.s, self.c, self.t);
        if b == 0 {
            (
                -x * sa / (2.0 * c),
                -x.powi(3) * ss / (2.0 * c),
                -ss / (2.0 * x * c),
            )
        } else {
            let st = s * t;
            (
                x * ss / (2.0 * st),
                -x.powi(3) * sa / (2.0 * st),
                -sa / (2.0 * x * st),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_have_determinant_minus_x4_and_split_exactly() {
        for x in [2.5, 4.73, 9.0, 40.0, 300.0] {
            let bb = BendBlocks::new(x);
            for b in 0..2 {
                let [a, bv, c] = bb.f[b];
                let det = a * c - bv * bv;
                assert!(
                    (det + x.powi(4)).abs() < 1e-12 * (a * c).abs().max(x.powi(4)),
                    "{x} {b}"
                );
                let (g, al, dinv) = bb.pole_split(b, x);
                let d = -1.0 / dinv;
                assert!((d - c).abs() < 1e-13 * c.abs());
                assert!((d * g - bv).abs() < 1e-12 * bv.abs().max(1.0));
                assert!((al + d * g * g - a).abs() < 1e-11 * a.abs().max(x.powi(3)));
            }
        }
    }

    #[test]
    fn clamped_counts_step_at_the_symmetric_and_antisymmetric_roots() {
        // cos x cosh x = 1: 4.7300407448627 (sym), 7.8532046240958 (anti), 10.99560783800167 (30-digit mpmath root; the often-quoted 10.99560783800167 is wrong past the 10th digit).
        for (n, x) in [
            (1usize, 4.730_040_744_862_7),
            (2, 7.853_204_624_095_8),
            (3, 10.995_607_838_001_67),
        ] {
            assert_eq!(BendBlocks::new(x * (1.0 - 1e-12)).j0, n - 1);
            assert_eq!(BendBlocks::new(x * (1.0 + 1e-12)).j0, n);
        }
        for n in 1..6 {
            let y = n as f64 * PI;
            assert_eq!(RodBlocks::new(y * (1.0 - 1e-13)).j0, n - 1);
            assert_eq!(RodBlocks::new(y * (1.0 + 1e-13)).j0, n);
        }
    }
}
