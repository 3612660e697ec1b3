//! An independent arbitrary-precision reference for the characteristic equation.
//!
//! The f64 root finder of `gyrobeam-campbell` is checked against a determinant that this
//! module builds from the boundary conditions alone, in `astro-float` arithmetic, without
//! using any formula of the `gyrobeam-pde` crate.
//!
//! # The determinant
//!
//! With $u_1 = f(z)e^{i\omega t}$ and $\psi = h(z)e^{i\omega t}$ the field equations are
//! $f'''' = \beta^4 f$, $\beta^4 = m\omega^2/EI$, and $h'' = -\beta_2^2 h$,
//! $\beta_2 = \omega\sqrt{I_P/GJ}$. The free end $z = 0$ ($f'' = f''' = 0$, $h' = 0$) leaves
//! $f = A(\sin\beta z + \sinh\beta z) + B(\cos\beta z + \cosh\beta z)$ and
//! $h = C\cos\beta_2 z$. The three tip conditions at $z = L$,
//!
//! $$EI f'' - \omega^2 I_T f' + i\omega I_S\Omega h = 0,\qquad
//!   EI f''' + \omega^2 M_R f = 0,\qquad
//!   GJ h' - \omega^2 I_T h - i\omega I_S\Omega f' = 0,$$
//!
//! are linear in $(A, B, C)$; the natural frequencies are the positive zeros of the
//! determinant $D(\omega)$ of that complex $3\times3$ matrix. The entries are used raw
//! (no scaling by $e^{-\beta L}$), so products of two $\cosh\beta L \sim 10^{58}$ cancel to
//! leave a result of order $\cosh\beta L$: about $\beta L/\ln 2 \approx 190$ bits are lost
//! at mode 200, which the 512-bit mantissa absorbs with over 300 bits to spare.
//!
//! # Error bound and certified signs
//!
//! Every quantity carries, besides its value, a magnitude $|x|_b$: the sum of the
//! absolute values of all the terms it was built from ($|a \pm b|_b = |a|_b + |b|_b$,
//! $|ab|_b = |a|_b|b|_b$, and $|x|_b = |x|$ for an input or a correctly rounded function
//! value). Each correctly rounded operation errs by at most $2^{-p}$ of its result, which
//! is below $2^{-p}$ of its magnitude, so the rounding error of $D$ is a modest multiple of
//! $2^{-p}|D|_b$; the propagated input error of $\beta L \le 140$ adds a factor of at most
//! a few hundred. The test uses the generous bound $2^{32-p}|D|_b$:
//!
//! * a sign of $\mathrm{Re}\,D$ counts only if $|\mathrm{Re}\,D| > 2^{32-p}|D|_b$, else the
//!   point is re-evaluated with twice the precision;
//! * $D$ is real for real $\omega$ (the imaginary entries pair up as $i\cdot(-i)$), and
//!   the test asserts $|\mathrm{Im}\,D| \le 2^{32-p}|D|_b$ at every evaluation.
//!
//! # Checks
//!
//! Each f64 root is bracketed by $\omega(1 \pm 10^{-8})$ (widened tenfold until the sign
//! of $D$ changes) and refined by the Illinois method to a relative bracket width below
//! $10^{-30}$. Independently, the sign changes of $D$ are counted on a uniform grid from
//! $0^+$ to just above root 200 whose spacing is a small fraction of the smallest gap
//! between consecutive f64 roots; there must be exactly 200 of them, the $k$-th grid cell
//! with a sign change must contain refined root $k$, and the scan is done at a cheaper
//! precision whose every sign is certified by the bound above.

use astro_float::{BigFloat, Consts, Radix, RoundingMode, Sign};
use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::Model;
use std::time::Instant;

/// Rounding mode of every operation.
const RM: RoundingMode = RoundingMode::ToEven;
/// Mantissa bits of the reference evaluation and root refinement.
const PREC: usize = 512;
/// Mantissa bits of the sign-change scan (see [`scan_precision_is_adequate`]).
const SCAN_PREC: usize = 320;
/// Slack of the rounding-error bound: errors are taken as at most `2^(SLACK - p) |D|_b`.
const SLACK: i32 = 32;

/// The thesis' section 5.4 parameters, as decimal strings (SI units). They are parsed
/// directly into high precision, so the reference does not inherit any f64 rounding of
/// the inputs (which would move a root by about 1e-16 relative, far below the tolerance).
const L: &str = "10";
const MASS_PER_LENGTH: &str = "15";
const EI: &str = "11820";
const GJ: &str = "25000";
const I_P: &str = "2.5";
const M_R: &str = "5.236";
const I_S: &str = "0.2909";
const I_T: &str = "0.5818";

/// A high-precision arithmetic context: mantissa bits and the constants cache.
struct Hp {
    p: usize,
    cc: Consts,
}

/// A complex value with its magnitude bound `mag` (see the module docs).
#[derive(Clone)]
struct Cx {
    re: BigFloat,
    im: BigFloat,
    mag: BigFloat,
}

/// The determinant at one frequency.
struct Det {
    re: BigFloat,
    im: BigFloat,
    /// The magnitude bound $|D|_b$.
    mag: BigFloat,
}

/// The model's parameters in high precision, with the two derived constants.
struct Params {
    l: BigFloat,
    ei: BigFloat,
    gj: BigFloat,
    m_r: BigFloat,
    i_s: BigFloat,
    i_t: BigFloat,
    /// $\sqrt{m/EI}$, so that $\beta = \sqrt{\omega\sqrt{m/EI}}$.
    sqrt_m_over_ei: BigFloat,
    /// $\sqrt{I_P/GJ}$, so that $\beta_2 = \omega\sqrt{I_P/GJ}$.
    sqrt_ip_over_gj: BigFloat,
}

impl Hp {
    fn new(p: usize) -> Self {
        Hp {
            p,
            cc: Consts::new().expect("astro-float constants cache"),
        }
    }

    fn parse(&mut self, s: &str) -> BigFloat {
        let v = BigFloat::parse(s, Radix::Dec, self.p, RM, &mut self.cc);
        assert!(!v.is_nan(), "cannot parse {s}");
        v
    }

    fn f(&self, v: f64) -> BigFloat {
        BigFloat::from_f64(v, self.p)
    }

    fn add(&self, a: &BigFloat, b: &BigFloat) -> BigFloat {
        a.add(b, self.p, RM)
    }

    fn sub(&self, a: &BigFloat, b: &BigFloat) -> BigFloat {
        a.sub(b, self.p, RM)
    }

    fn mul(&self, a: &BigFloat, b: &BigFloat) -> BigFloat {
        a.mul(b, self.p, RM)
    }

    fn div(&self, a: &BigFloat, b: &BigFloat) -> BigFloat {
        a.div(b, self.p, RM)
    }

    fn sqrt(&self, a: &BigFloat) -> BigFloat {
        a.sqrt(self.p, RM)
    }

    /// A real value as a complex one; its magnitude bound is its absolute value.
    fn real(&self, v: BigFloat) -> Cx {
        Cx {
            mag: v.abs(),
            re: v,
            im: BigFloat::new(self.p),
        }
    }

    /// `i v` for real `v`.
    fn imag(&self, v: BigFloat) -> Cx {
        Cx {
            mag: v.abs(),
            re: BigFloat::new(self.p),
            im: v,
        }
    }

    fn cadd(&self, a: &Cx, b: &Cx) -> Cx {
        Cx {
            re: self.add(&a.re, &b.re),
            im: self.add(&a.im, &b.im),
            mag: self.add(&a.mag, &b.mag),
        }
    }

    fn csub(&self, a: &Cx, b: &Cx) -> Cx {
        Cx {
            re: self.sub(&a.re, &b.re),
            im: self.sub(&a.im, &b.im),
            mag: self.add(&a.mag, &b.mag),
        }
    }

    fn cmul(&self, a: &Cx, b: &Cx) -> Cx {
        Cx {
            re: self.sub(&self.mul(&a.re, &b.re), &self.mul(&a.im, &b.im)),
            im: self.add(&self.mul(&a.re, &b.im), &self.mul(&a.im, &b.re)),
            mag: self.mul(&a.mag, &b.mag),
        }
    }

    /// `2^(SLACK - p) * mag`: the rounding-error bound of a value with magnitude `mag`.
    fn error_bound(&self, mag: &BigFloat) -> BigFloat {
        let mut e = mag.clone();
        if let Some(x) = mag.exponent() {
            e.set_exponent(x + SLACK - self.p as i32);
        }
        e
    }

    fn params(&mut self) -> Params {
        let m = self.parse(MASS_PER_LENGTH);
        let ei = self.parse(EI);
        let gj = self.parse(GJ);
        let i_p = self.parse(I_P);
        Params {
            l: self.parse(L),
            sqrt_m_over_ei: self.sqrt(&self.div(&m, &ei)),
            sqrt_ip_over_gj: self.sqrt(&self.div(&i_p, &gj)),
            ei,
            gj,
            m_r: self.parse(M_R),
            i_s: self.parse(I_S),
            i_t: self.parse(I_T),
        }
    }

    /// $\beta L$ at frequency `w`.
    fn beta_l(&self, par: &Params, w: &BigFloat) -> BigFloat {
        self.mul(&self.sqrt(&self.mul(w, &par.sqrt_m_over_ei)), &par.l)
    }

    /// The determinant of the tip conditions at frequency `w` and spin `spin` (rad/s).
    fn det(&mut self, par: &Params, w: &BigFloat, spin: &BigFloat) -> Det {
        let p = self.p;
        let beta = self.sqrt(&self.mul(w, &par.sqrt_m_over_ei));
        let beta2 = self.mul(w, &par.sqrt_ip_over_gj);
        let x = self.mul(&beta, &par.l);
        let y = self.mul(&beta2, &par.l);
        let cc = &mut self.cc;
        let (s, c) = (x.sin(p, RM, cc), x.cos(p, RM, cc));
        let (sh, ch) = (x.sinh(p, RM, cc), x.cosh(p, RM, cc));
        let (sy, cy) = (y.sin(p, RM, cc), y.cos(p, RM, cc));
        let (s, c, sh, ch) = (self.real(s), self.real(c), self.real(sh), self.real(ch));
        let (sy, cy) = (self.real(sy), self.real(cy));

        // f(L)/.., f'(L)/beta, f''(L)/beta^2, f'''(L)/beta^3 as [A, B] coefficients.
        let f0 = [self.cadd(&s, &sh), self.cadd(&c, &ch)];
        let f1 = [self.cadd(&c, &ch), self.csub(&sh, &s)];
        let f2 = [self.csub(&sh, &s), self.csub(&ch, &c)];
        let f3 = [self.csub(&ch, &c), self.cadd(&s, &sh)];

        let w2 = self.mul(w, w);
        let beta_sq = self.mul(&beta, &beta);
        let ei_b2 = self.real(self.mul(&par.ei, &beta_sq));
        let ei_b3 = self.real(self.mul(&self.mul(&par.ei, &beta_sq), &beta));
        let w2_it_b = self.real(self.mul(&self.mul(&w2, &par.i_t), &beta));
        let w2_it = self.real(self.mul(&w2, &par.i_t));
        let w2_mr = self.real(self.mul(&w2, &par.m_r));
        let gj_b2 = self.real(self.mul(&par.gj, &beta2));
        // g = w I_S Omega: i g in the moment row, -i g beta in the torsion row.
        let g = self.mul(&self.mul(w, &par.i_s), spin);
        let ig = self.imag(g.clone());
        let minus_ig_beta = self.imag(self.mul(&g, &beta).neg());

        let mut a: Vec<Vec<Cx>> = Vec::with_capacity(3);
        // Moment: EI f'' - w^2 I_T f' + i w I_S Omega h.
        a.push(vec![
            self.csub(&self.cmul(&ei_b2, &f2[0]), &self.cmul(&w2_it_b, &f1[0])),
            self.csub(&self.cmul(&ei_b2, &f2[1]), &self.cmul(&w2_it_b, &f1[1])),
            self.cmul(&ig, &cy),
        ]);
        // Shear: EI f''' + w^2 M_R f.
        a.push(vec![
            self.cadd(&self.cmul(&ei_b3, &f3[0]), &self.cmul(&w2_mr, &f0[0])),
            self.cadd(&self.cmul(&ei_b3, &f3[1]), &self.cmul(&w2_mr, &f0[1])),
            self.real(BigFloat::new(p)),
        ]);
        // Torsion: GJ h' - w^2 I_T h - i w I_S Omega f', with h' = -beta2 C sin y.
        let torsion_c = self.cadd(&self.cmul(&gj_b2, &sy), &self.cmul(&w2_it, &cy));
        a.push(vec![
            self.cmul(&minus_ig_beta, &f1[0]),
            self.cmul(&minus_ig_beta, &f1[1]),
            self.csub(&self.real(BigFloat::new(p)), &torsion_c),
        ]);

        // Leibniz formula: sum over the six permutations.
        let perms: [([usize; 3], bool); 6] = [
            ([0, 1, 2], false),
            ([1, 2, 0], false),
            ([2, 0, 1], false),
            ([0, 2, 1], true),
            ([2, 1, 0], true),
            ([1, 0, 2], true),
        ];
        let mut d = self.real(BigFloat::new(p));
        for (sigma, odd) in perms {
            let t = self.cmul(
                &self.cmul(&a[0][sigma[0]], &a[1][sigma[1]]),
                &a[2][sigma[2]],
            );
            d = if odd {
                self.csub(&d, &t)
            } else {
                self.cadd(&d, &t)
            };
        }
        let det = Det {
            re: d.re,
            im: d.im,
            mag: d.mag,
        };
        let bound = self.error_bound(&det.mag);
        assert!(
            det.im.abs().cmp(&bound).is_some_and(|o| o <= 0),
            "Im D = {} is not within rounding error {} of zero at w = {} rad/s",
            to_f64(&det.im),
            to_f64(&bound),
            to_f64(w)
        );
        det
    }

    /// The sign of $D$ at `w` (true if positive), certified by the error bound, and the
    /// binary order of $|D|/|D|_b$ (how many bits cancelled). The sign is `None` if the value
    /// does not exceed the bound, in which case a higher precision must decide.
    fn certified_sign(
        &mut self,
        par: &Params,
        w: &BigFloat,
        spin: &BigFloat,
    ) -> (Option<bool>, i32) {
        let d = self.det(par, w, spin);
        let bound = self.error_bound(&d.mag);
        let order = match (d.re.exponent(), d.mag.exponent()) {
            (Some(a), Some(b)) => a - b,
            _ => i32::MIN,
        };
        if d.re.abs().cmp(&bound).is_some_and(|o| o > 0) {
            (Some(d.re.is_positive()), order)
        } else {
            (None, order)
        }
    }
}

/// The nearest f64 to `x` (up to one unit in the last place; used for reporting and for
/// choosing grids, never for the reference values themselves).
fn to_f64(x: &BigFloat) -> f64 {
    if x.is_zero() {
        return 0.0;
    }
    let (m, _, sign, e, _) = x.as_raw_parts().expect("finite BigFloat");
    // The value is 0.m * 2^e with the most significant word last.
    let top = m[m.len() - 1] as f64;
    let v = top * 2f64.powi(e - 64);
    if sign == Sign::Neg {
        -v
    } else {
        v
    }
}

/// Refines the root of $D$ near the f64 root `w64` in high precision.
///
/// The bracket $w_{64}(1 \pm \delta)$ starts at $\delta = 10^{-8}$ and widens tenfold
/// until $D$ changes sign (at most to $\delta = 10^{-3}$); the Illinois variant of
/// regula falsi then shrinks it until its relative width is below $10^{-30}$. Returns the
/// root and the half-width $\delta$ of the bracket that was used.
fn refine(hp: &mut Hp, par: &Params, spin: &BigFloat, w64: f64) -> (BigFloat, f64) {
    let mut delta = 1e-8;
    let (mut a, mut b, mut fa, mut fb) = loop {
        let a = hp.f(w64 * (1.0 - delta));
        let b = hp.f(w64 * (1.0 + delta));
        let fa = hp.det(par, &a, spin).re;
        let fb = hp.det(par, &b, spin).re;
        if fa.is_positive() != fb.is_positive() {
            break (a, b, fa, fb);
        }
        delta *= 10.0;
        assert!(
            delta <= 1e-3,
            "no sign change of D within 1e-3 relative of the f64 root {w64} rad/s"
        );
    };
    let tol = hp.f(1e-30);
    let half = hp.f(0.5);
    let mut side = 0i8;
    for _ in 0..200 {
        let width = hp.sub(&b, &a);
        if hp.div(&width, &b).cmp(&tol).is_some_and(|o| o < 0) {
            return (hp.mul(&hp.add(&a, &b), &half), delta);
        }
        // Regula falsi point, kept strictly inside the bracket.
        let mut x = hp.sub(&b, &hp.div(&hp.mul(&fb, &width), &hp.sub(&fb, &fa)));
        let inside = x.cmp(&a).is_some_and(|o| o > 0) && x.cmp(&b).is_some_and(|o| o < 0);
        if !inside {
            x = hp.mul(&hp.add(&a, &b), &half);
        }
        let fx = hp.det(par, &x, spin).re;
        if fx.is_zero() {
            return (x, delta);
        }
        if fx.is_positive() == fb.is_positive() {
            // x replaces b; if b was also replaced last time, halve the stale f(a).
            b = x;
            fb = fx;
            if side == 1 {
                fa = hp.mul(&fa, &half);
            }
            side = 1;
        } else {
            a = x;
            fa = fx;
            if side == -1 {
                fb = hp.mul(&fb, &half);
            }
            side = -1;
        }
    }
    panic!("Illinois iteration did not converge near {w64} rad/s");
}

/// Compares the first `n` f64 natural frequencies at `spin_rad_s` with their
/// high-precision refinements. Returns the refined roots, the worst relative error and
/// the largest $\beta L$.
fn compare(
    hp: &mut Hp,
    par: &Params,
    spin_rad_s: f64,
    n: usize,
    tol: f64,
) -> (Vec<BigFloat>, f64, f64) {
    let f64_roots = natural_frequencies(&Model::thesis(), spin_rad_s, n).expect("f64 roots");
    assert_eq!(f64_roots.len(), n);
    let spin = hp.f(spin_rad_s);
    let mut worst = (0.0f64, 0usize);
    let mut max_beta_l = 0.0f64;
    let mut widened = Vec::new();
    let mut refs: Vec<BigFloat> = Vec::with_capacity(n);
    for (k, root) in f64_roots.iter().enumerate() {
        assert_eq!(root.index, k + 1, "f64 roots out of order");
        // Reference value: the high-precision zero of D bracketing this f64 root.
        let (w_hp, delta) = refine(hp, par, &spin, root.omega_rad_s);
        if delta > 1e-8 {
            widened.push((k + 1, delta));
        }
        let err = hp.div(&hp.sub(&hp.f(root.omega_rad_s), &w_hp), &w_hp);
        let rel = to_f64(&err).abs();
        assert!(
            rel <= tol,
            "mode {} at spin {spin_rad_s} rad/s: f64 {} rad/s, high precision {} rad/s, \
             relative error {rel:e} > {tol:e}",
            k + 1,
            root.omega_rad_s,
            to_f64(&w_hp)
        );
        if let Some(prev) = refs.last() {
            assert!(
                w_hp.cmp(prev).is_some_and(|o| o > 0),
                "modes {} and {} refine to the same or decreasing roots",
                k,
                k + 1
            );
        }
        if rel > worst.0 {
            worst = (rel, k + 1);
        }
        max_beta_l = max_beta_l.max(to_f64(&hp.beta_l(par, &w_hp)));
        refs.push(w_hp);
    }
    println!(
        "spin {spin_rad_s} rad/s, modes 1..{n}: worst relative error {:.3e} (mode {}), \
         largest beta*L {max_beta_l:.2}, brackets widened: {widened:?}",
        worst.0, worst.1
    );
    (refs, worst.0, max_beta_l)
}

/// Why [`SCAN_PREC`] bits suffice for the scan, checked rather than assumed.
///
/// The entries are of order $\cosh\beta L$ and $D$ is a sum of products of two of them
/// that cancel down to order $\cosh\beta L$ times a factor that vanishes at the roots, so
/// a point at relative distance $\epsilon$ from a root has
/// $|D|/|D|_b \gtrsim \epsilon\, e^{-\beta L}$. With $\beta L \le 140$ that is
/// $2^{-202}\epsilon$, which exceeds the bound $2^{32-320} = 2^{-288}$ unless $\epsilon$ is
/// below about $2^{-86}$; the certification catches any such point and re-evaluates it at
/// [`PREC`] bits (and beyond). This function asserts the premise $\beta L \le 140$.
fn scan_precision_is_adequate(max_beta_l: f64) {
    assert!(
        max_beta_l <= 140.0,
        "beta*L = {max_beta_l} exceeds the range the {SCAN_PREC}-bit scan was sized for"
    );
}

/// Modes 1..200 at 1000 rad/s, and the sign-change count of $D$ up to just above root 200.
#[test]
fn modes_1_to_200_at_1000_rad_s_and_sign_change_count() {
    let t0 = Instant::now();
    let spin_rad_s = 1000.0;
    let mut hp = Hp::new(PREC);
    let par = hp.params();
    let (refs, worst, max_beta_l) = compare(&mut hp, &par, spin_rad_s, 200, 1e-10);
    println!(
        "check 1: worst relative error {worst:.3e}, largest beta*L {max_beta_l:.3} ({:.2?})",
        t0.elapsed()
    );

    // Check 3: sign changes on a uniform grid. The f64 roots 1..201 only choose the grid:
    // its spacing is a fraction of the smallest gap (including the gap from 0 to root 1),
    // and it ends halfway between roots 200 and 201.
    let t1 = Instant::now();
    let roots = natural_frequencies(&Model::thesis(), spin_rad_s, 201).expect("f64 roots");
    let w: Vec<f64> = roots.iter().map(|r| r.omega_rad_s).collect();
    let mut min_gap = (w[0], 0usize);
    for k in 1..w.len() {
        if w[k] - w[k - 1] < min_gap.0 {
            min_gap = (w[k] - w[k - 1], k);
        }
    }
    let inner_gap = w
        .windows(2)
        .enumerate()
        .map(|(k, p)| (p[1] - p[0], k + 1))
        .fold((f64::INFINITY, 0), |a, b| if b.0 < a.0 { b } else { a });
    println!(
        "f64 roots: smallest gap between consecutive roots {:.4e} rad/s (roots {} and {})",
        inner_gap.0,
        inner_gap.1,
        inner_gap.1 + 1
    );
    let end = 0.5 * (w[199] + w[200]);
    let cells_per_gap = 8.0;
    let n_cells = (end * cells_per_gap / min_gap.0).ceil() as usize;
    let h = end / n_cells as f64;
    println!(
        "scan: smallest f64 gap {:.4e} rad/s (below root {}), {n_cells} cells of {h:.4e} rad/s \
         up to {end:.3} rad/s",
        min_gap.0,
        min_gap.1 + 1
    );
    scan_precision_is_adequate(max_beta_l);

    let mut lo = Hp::new(SCAN_PREC);
    let par_lo = lo.params();
    let spin_lo = lo.f(spin_rad_s);
    let mut refined_at_prec = Vec::new();
    let mut min_order = 0i32;
    let mut sign_at = |k: usize| -> bool {
        let wk = h * k as f64;
        let (sign, order) = lo.certified_sign(&par_lo, &lo.f(wk), &spin_lo);
        min_order = min_order.min(order);
        if let Some(s) = sign {
            return s;
        }
        let mut p = PREC;
        loop {
            let mut hi = Hp::new(p);
            let par_hi = hi.params();
            let spin_hi = hi.f(spin_rad_s);
            if let (Some(s), _) = hi.certified_sign(&par_hi, &hi.f(wk), &spin_hi) {
                refined_at_prec.push((wk, p));
                return s;
            }
            p *= 2;
            assert!(p <= 8192, "sign of D at {wk} rad/s undecided at 8192 bits");
        }
    };
    let mut changes: Vec<usize> = Vec::new();
    let mut prev = sign_at(1);
    for k in 2..=n_cells {
        let s = sign_at(k);
        if s != prev {
            // D changes sign in the cell [(k-1) h, k h].
            changes.push(k);
        }
        prev = s;
    }
    println!(
        "check 3: {} sign changes in {n_cells} cells; |D|/|D|_b >= 2^{min_order} on the grid \
         (certification threshold 2^{}); points re-evaluated in higher precision: \
         {refined_at_prec:?} ({:.2?})",
        changes.len(),
        SLACK - SCAN_PREC as i32,
        t1.elapsed()
    );
    assert_eq!(
        changes.len(),
        200,
        "D has {} sign changes in (0, {end}] rad/s, expected 200",
        changes.len()
    );
    // The k-th sign change must hold the k-th refined root: none missed, none doubled.
    for (i, &k) in changes.iter().enumerate() {
        let (a, b) = (h * (k - 1) as f64, h * k as f64);
        let r = to_f64(&refs[i]);
        assert!(
            a <= r && r <= b,
            "sign change {} is in [{a}, {b}] rad/s but refined root {} is {r} rad/s",
            i + 1,
            i + 1
        );
    }
    println!("total {:.2?}", t0.elapsed());
}

/// The nutation root at a spin of 1e-3 rad/s, and modes 1..10 at 10 rad/s.
#[test]
fn nutation_at_low_spin_and_first_modes_at_10_rad_s() {
    let t0 = Instant::now();
    let mut hp = Hp::new(PREC);
    let par = hp.params();
    let (nut, worst_nut, _) = compare(&mut hp, &par, 1e-3, 1, 1e-10);
    let nut_hz = to_f64(&nut[0]) / (2.0 * std::f64::consts::PI);
    println!(
        "check 2a: nutation at spin 1e-3 rad/s: {nut_hz:.6e} Hz, relative error {worst_nut:.3e}"
    );
    let (_, worst_10, _) = compare(&mut hp, &par, 10.0, 10, 1e-10);
    println!(
        "check 2b: modes 1..10 at spin 10 rad/s: worst relative error {worst_10:.3e} ({:.2?})",
        t0.elapsed()
    );
}

/// The parameters above are those of `Model::thesis()`.
#[test]
fn parameters_match_the_thesis_model() {
    let model = Model::thesis();
    let (b, r) = (&model.beam(), &model.rotor());
    let pairs = [
        (L, b.length_m),
        (MASS_PER_LENGTH, b.mass_per_length_kg_m),
        (EI, b.ei_in_plane_n_m2),
        (EI, b.ei_out_of_plane_n_m2),
        (GJ, b.gj_n_m2),
        (I_P, b.polar_inertia_per_length_kg_m),
        (M_R, r.mass_kg),
        (I_S, r.spin_inertia_kg_m2),
        (I_T, r.transverse_inertia_kg_m2),
    ];
    for (text, value) in pairs {
        let expected: f64 = text.parse().expect("decimal");
        assert!(
            (value - expected).abs() <= 1e-15 * expected.abs(),
            "Model::thesis() has {value}, this reference uses {text}"
        );
    }
}
