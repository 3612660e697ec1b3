//! Maxima located, not sampled, and integrals over a band computed, not averaged on a grid.
//!
//! A lightly damped resonance is narrower than a user's grid (its half-power band is about
//! $2\zeta\omega$), so the largest sample of a response curve under-reads its peak, and a
//! grid mean mis-weights it. Here:
//!
//! * A **resonance** is a pole of the response in the swept variable $x$ (frequency or
//!   wheel speed): centre $c$ (real part of the pole, the curve's peak lies within a few
//!   half-widths of it) and half-width $\gamma > 0$ (the pole's distance from the real
//!   axis). The analyses take them from the eigenvalues of their Schur forms, so a peak
//!   between two grid points with neither showing it is still found.
//! * [`locate_peaks`] finds the local maxima of a curve $f \ge 0$ on a band $[a, b]$: one
//!   search per resonance on $[c - 4\gamma, c + 4\gamma]\cap[a, b]$ from $c$ (unless the
//!   curve at $c$ lies below its value at an end: a shoulder of a stronger peak), one per
//!   interior grid maximum between its two neighbours; each search is Brent's method
//!   (golden section with parabolic steps, [`maximise`]) to a position tolerance
//!   [`X_RTOL`]$\cdot\gamma$ (the grid spacing for a grid bracket), which puts the
//!   amplitude within $(10^{-8})^2$ of the peak's: well inside [`AMPLITUDE_RTOL`]. A search
//!   that ends on an interior bracket end found no maximum there and is dropped; a grid
//!   maximum within $10^{-6}$ relative of a resonance's is the same peak, and the
//!   resonance's search (which does not depend on the grid) is kept, so the located values
//!   are the same for every grid. A resonance with $\gamma \le 10^{-10}|c|$ whose curve
//!   grows like $1/|x - c|$ there is undamped: its peak is infinite.
//! * [`integrate`] is adaptive Gauss-Kronrod (7-point Gauss, 15-point Kronrod) of several
//!   curves at once, with breakpoints given by the caller (the located peaks); the panel with the largest estimate $|K_{15} - G_7|$ relative to
//!   its curve's integral is halved until the sum of the estimates is at most
//!   [`INTEGRAL_RTOL`] of every curve's integral ($|K_{15} - G_7|$ bounds the error of
//!   the 7-point rule; the 15-point value returned is far more accurate), or
//!   [`MAX_PANELS`] panels.

/// Relative accuracy of a located maximum's amplitude.
pub const AMPLITUDE_RTOL: f64 = 1e-9;
/// Position tolerance of a search, relative to the resonance's half-width.
pub const X_RTOL: f64 = 1e-8;
/// Target of the summed Gauss-Kronrod error estimates, relative to each integral.
pub const INTEGRAL_RTOL: f64 = 1e-9;
/// Most panels of one adaptive integral.
pub const MAX_PANELS: usize = 5_000;

/// A pole of a response curve in its swept variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resonance {
    /// Centre (the pole's real part in the swept variable).
    pub centre: f64,
    /// Half-width (the pole's distance from the real axis), $> 0$ unless undamped.
    pub half_width: f64,
}

/// A located local maximum.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Peak {
    /// Where \[the swept variable's unit\].
    pub x: f64,
    /// The curve's value there (infinite at an undamped resonance).
    pub value: f64,
}

/// Brent's method for a local maximum of `f` on $(a, b)$ from `x0` (Brent 1973, ch. 5,
/// `localmin` on $-f$), to the position tolerance `xtol` plus $4\epsilon|x|$.
// Exact equality of iterates is part of the algorithm's bookkeeping.
#[allow(clippy::float_cmp)]
pub fn maximise<F: FnMut(f64) -> f64>(mut f: F, a: f64, b: f64, x0: f64, xtol: f64) -> Peak {
    let golden = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = x0.clamp(a, b);
    let (mut v, mut w) = (x, x);
    let mut fx = -f(x);
    let (mut fv, mut fw) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..500 {
        let m = 0.5 * (a + b);
        let tol = xtol + 4.0 * f64::EPSILON * x.abs();
        let t2 = 2.0 * tol;
        if (x - m).abs() <= t2 - 0.5 * (b - a) {
            break;
        }
        let (mut p, mut q) = (0.0, 0.0);
        if e.abs() > tol {
            let r = (x - w) * (fx - fv);
            q = (x - v) * (fx - fw);
            p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
        }
        let r = e;
        if p.abs() < (0.5 * q * r).abs() && p > q * (a - x) && p < q * (b - x) {
            e = d;
            d = p / q;
            let u = x + d;
            if u - a < t2 || b - u < t2 {
                d = if x < m { tol } else { -tol };
            }
        } else {
            e = if x < m { b - x } else { a - x };
            d = golden * e;
        }
        let u = x + if d.abs() >= tol { d } else { tol.copysign(d) };
        let fu = -f(u);
        if !fu.is_finite() {
            return Peak {
                x: u,
                value: f64::INFINITY,
            };
        }
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Peak { x, value: -fx }
}

/// One search of [`locate_peaks`]: bracket, start, tolerance, and whether it comes from a
/// resonance.
#[derive(Debug, Clone, Copy)]
struct Search {
    lo: f64,
    hi: f64,
    x0: f64,
    xtol: f64,
    seeded: bool,
}

/// The local maxima of `f` on `band` (module docs): searches from the `resonances` and from
/// the interior maxima of the samples `grid` (`(x, f(x))`, any order), sorted by position.
/// `f` must be safe to call from several threads at once (the searches run in parallel).
pub fn locate_peaks<F>(
    f: F,
    band: (f64, f64),
    resonances: &[Resonance],
    grid: &[(f64, f64)],
) -> Vec<Peak>
where
    F: Fn(f64) -> f64 + Sync,
{
    use rayon::prelude::*;
    let (a, b) = (band.0.min(band.1), band.0.max(band.1));
    if b <= a {
        return Vec::new();
    }
    let mut searches = Vec::new();
    let mut unbounded = Vec::new();
    for r in resonances {
        let c = r.centre;
        if !(a..=b).contains(&c) {
            continue;
        }
        let mut g = r.half_width.abs();
        if g <= 1e-10 * c.abs() {
            // Numerically undamped: infinite if the curve grows like 1/|x - c|.
            let near = f(c * (1.0 + 1e-8)).max(f(c * (1.0 - 1e-8)));
            let far = f(c * (1.0 + 1e-5)).max(f(c * (1.0 - 1e-5)));
            if !near.is_finite() || near > 100.0 * far {
                unbounded.push(Peak {
                    x: c,
                    value: f64::INFINITY,
                });
                continue;
            }
            g = 1e-5 * c.abs();
        }
        searches.push(Search {
            lo: (c - 4.0 * g).max(a),
            hi: (c + 4.0 * g).min(b),
            x0: c,
            xtol: X_RTOL * g,
            seeded: true,
        });
    }
    let mut samples: Vec<(f64, f64)> = grid.to_vec();
    samples.sort_by(|p, q| p.0.total_cmp(&q.0));
    for k in 1..samples.len().saturating_sub(1) {
        let (l, m, r) = (samples[k - 1], samples[k], samples[k + 1]);
        if m.1 >= l.1 && m.1 > r.1 {
            searches.push(Search {
                lo: l.0,
                hi: r.0,
                x0: m.0,
                xtol: X_RTOL * (r.0 - l.0) * 1e-2,
                seeded: false,
            });
        }
    }
    let found: Vec<(Peak, bool)> = searches
        .par_iter()
        .filter_map(|s| {
            // A resonance whose centre lies below an end of its bracket shows no peak of
            // its own there (it is a shoulder of a stronger one, which has its own search).
            if s.seeded && s.hi > s.lo {
                let centre = f(s.x0);
                if centre < f(s.lo).max(f(s.hi)) {
                    return None;
                }
            }
            let p = maximise(&f, s.lo, s.hi, s.x0, s.xtol);
            let edge = |end: f64, band_end: f64| {
                end.to_bits() != band_end.to_bits()
                    && (p.x - end).abs() <= 8.0 * (s.xtol + 4.0 * f64::EPSILON * end.abs())
            };
            let interior_end = edge(s.lo, a) || edge(s.hi, b);
            (!interior_end && p.value.is_finite()).then_some((p, s.seeded))
        })
        .collect();
    let same =
        |p: &Peak, q: &Peak| (p.x - q.x).abs() <= 1e-6 * p.x.abs().max(q.x.abs()) + 1e-12 * (b - a);
    let mut out: Vec<Peak> = unbounded;
    for (p, _) in found.iter().filter(|(_, s)| *s) {
        match out.iter_mut().find(|q| same(p, q)) {
            Some(q) if q.value < p.value => *q = *p,
            Some(_) => {}
            None => out.push(*p),
        }
    }
    let seeded = out.len();
    for (p, _) in found.iter().filter(|(_, s)| !*s) {
        if out[..seeded].iter().any(|q| same(p, q)) {
            continue;
        }
        match out[seeded..].iter_mut().find(|q| same(p, q)) {
            Some(q) if q.value < p.value => *q = *p,
            Some(_) => {}
            None => out.push(*p),
        }
    }
    out.sort_by(|p, q| p.x.total_cmp(&q.x));
    out
}

/// Nodes of the 15-point Kronrod rule on $[-1, 1]$, $x_0 > \dots > x_7 = 0$ (the odd
/// indices are the 7-point Gauss nodes); Piessens et al., QUADPACK (1983), `qk15`.
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights of the nodes [`XGK`].
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_18,
    0.140_653_259_715_525_92,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_83,
];
/// Gauss weights of the nodes `XGK[1]`, `XGK[3]`, `XGK[5]`, `XGK[7]`.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// The 15 nodes of a panel $[l, r]$.
fn panel_nodes(l: f64, r: f64) -> [f64; 15] {
    let (c, h) = (0.5 * (l + r), 0.5 * (r - l));
    std::array::from_fn(|k| match k {
        0..=7 => c - h * XGK[k],
        _ => c + h * XGK[14 - k],
    })
}

/// (Kronrod, |Kronrod - Gauss|) of one curve's 15 values on a panel of half-width `h`.
fn panel_rule(v: &[f64], h: f64) -> (f64, f64) {
    let (mut k, mut g) = (0.0, 0.0);
    for j in 0..15 {
        let i = if j <= 7 { j } else { 14 - j };
        k += WGK[i] * v[j];
        if i % 2 == 1 {
            g += WG[i / 2] * v[j];
        }
    }
    (h * k, (h * (k - g)).abs())
}

/// An adaptive integral's result per curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Integral {
    /// $\int_a^b f_c\,dx$ per curve `c`.
    pub value: Vec<f64>,
    /// The summed $|K_{15} - G_7|$ estimates per curve.
    pub error: Vec<f64>,
    /// Panels used.
    pub panels: usize,
}

/// $\int_a^b f_c(x)\,dx$ of `curves` curves at once (module docs): `f(xs)` returns
/// `values[c][k]` for the points `xs`; `breakpoints` outside $(a, b)$ are ignored. A
/// non-finite value makes that curve's integral infinite.
pub fn integrate<F>(f: F, curves: usize, a: f64, b: f64, breakpoints: &[f64]) -> Integral
where
    F: Fn(&[f64]) -> Vec<Vec<f64>>,
{
    let mut edges: Vec<f64> = std::iter::once(a)
        .chain(breakpoints.iter().copied().filter(|&x| x > a && x < b))
        .chain(std::iter::once(b))
        .collect();
    edges.sort_by(f64::total_cmp);
    edges.dedup();
    // Panels: (left, right, per-curve (value, error)).
    type Panel = (f64, f64, Vec<(f64, f64)>);
    let eval = |ps: &[(f64, f64)]| -> Vec<Panel> {
        let xs: Vec<f64> = ps.iter().flat_map(|&(l, r)| panel_nodes(l, r)).collect();
        let v = f(&xs);
        ps.iter()
            .enumerate()
            .map(|(k, &(l, r))| {
                let est = (0..curves)
                    .map(|c| panel_rule(&v[c][15 * k..15 * k + 15], 0.5 * (r - l)))
                    .collect();
                (l, r, est)
            })
            .collect()
    };
    let first: Vec<(f64, f64)> = edges.windows(2).map(|w| (w[0], w[1])).collect();
    let mut panels = eval(&first);
    loop {
        let total = |j: usize| -> (f64, f64) {
            panels
                .iter()
                .fold((0.0, 0.0), |s, p| (s.0 + p.2[j].0, s.1 + p.2[j].1))
        };
        let sums: Vec<(f64, f64)> = (0..curves).map(total).collect();
        let done = sums
            .iter()
            .all(|&(v, e)| !v.is_finite() || e <= INTEGRAL_RTOL * v.abs());
        if done || panels.len() >= MAX_PANELS {
            return Integral {
                value: sums
                    .iter()
                    .map(|s| if s.0.is_finite() { s.0 } else { f64::INFINITY })
                    .collect(),
                error: sums.iter().map(|s| s.1).collect(),
                panels: panels.len(),
            };
        }
        // Halve the panels carrying the largest share of the error (up to 16 at once, so
        // the evaluations batch).
        let score = |p: &Panel| -> f64 {
            (0..curves)
                .map(|c| p.2[c].1 / sums[c].0.abs().max(f64::MIN_POSITIVE))
                .fold(0.0, f64::max)
        };
        let mut order: Vec<usize> = (0..panels.len()).collect();
        order.sort_by(|&i, &j| score(&panels[j]).total_cmp(&score(&panels[i])));
        let worst = score(&panels[order[0]]);
        let splittable = |i: &usize| {
            let (l, r) = (panels[*i].0, panels[*i].1);
            let m = 0.5 * (l + r);
            m > l && m < r
        };
        let chosen: Vec<usize> = order
            .into_iter()
            .filter(splittable)
            .take(16)
            .take_while(|&i| score(&panels[i]) >= 0.25 * worst)
            .collect();
        let mut halves = Vec::with_capacity(2 * chosen.len());
        for &i in &chosen {
            let (l, r) = (panels[i].0, panels[i].1);
            let m = 0.5 * (l + r);
            halves.push((l, m));
            halves.push((m, r));
        }
        if halves.is_empty() {
            // Panels at the resolution of the doubles: nothing left to refine.
            let s = sums;
            return Integral {
                value: s.iter().map(|s| s.0).collect(),
                error: s.iter().map(|s| s.1).collect(),
                panels: panels.len(),
            };
        }
        let mut keep: Vec<Panel> = panels
            .into_iter()
            .enumerate()
            .filter(|(i, _)| !chosen.contains(i))
            .map(|(_, p)| p)
            .collect();
        keep.extend(eval(&halves));
        panels = keep;
    }
}
