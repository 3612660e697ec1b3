//! Campbell continuation from extrapolated guesses.
//!
//! Along a sweep of speeds, each natural frequency at the next speed is predicted by
//! Lagrange extrapolation through the last (up to four) speeds ([`extrapolate_roots`]),
//! with a half-width from the difference between that prediction and the one of a degree
//! less (cubic and quadratic from four speeds: the bracket is then about $\Delta\Omega$
//! times narrower than from three, and zeroin starts closer to the root).
//! [`ExactModel::natural_frequencies_near`] then certifies a bracket $(a, b)$ around each
//! guess by the count, $N(a) = k - 1$, $N(b) = k$, and polishes it with zeroin. A bracket
//! end that fails is repaired, never trusted: a lower end with $N(a) > k - 1$ moves down
//! (by factors of 8 in width); one with $N(a) < k - 1$ is replaced by the previous root's
//! upper end (whose count is $k - 1$); an upper end with $N(b) < k$ moves up, one with
//! $N(b) > k$ is bisected against $a$. Only if that fails (a multiple root, a change of the
//! zero listing) is the whole search redone cold, so the result is always that of
//! [`ExactModel::natural_frequencies`] to the polishing tolerance.

use crate::dynamic::{Evaluation, ExactModel};
use crate::error::ExactError;
use crate::spectrum::{
    NaturalFrequency, RootFactor, Search, SearchStats, CLUSTER_RTOL, CONTINUATION_WIDTH,
};

/// A guessed natural frequency and the half-width of the bracket to try around it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootGuess {
    /// Guessed circular frequency [rad/s].
    pub omega_rad_s: f64,
    /// Half-width of the first bracket tried [rad/s].
    pub half_width_rad_s: f64,
}

/// Smallest relative half-width of a guessed bracket (above the count's rounding band).
pub const MIN_GUESS_RTOL: f64 = 1e-9;

/// Guesses of the positive roots (indices $z_0 + 1..n$) at `speed` from the roots at
/// earlier speeds (`history`, oldest first; the last four are used): linear extrapolation
/// from two speeds, quadratic from three, cubic from four, half-width twice the difference
/// between that prediction and the one of a degree less (linear, quadratic); from one
/// speed: the previous roots with half-width [`CONTINUATION_WIDTH`].
/// `None` if the history is empty or holds a multiple positive root or too few roots.
pub fn extrapolate_roots(
    history: &[(f64, &[NaturalFrequency])],
    speed: f64,
    n: usize,
) -> Option<Vec<RootGuess>> {
    let last = history.len().checked_sub(1)?;
    let pts = &history[last.saturating_sub(3)..];
    let (_, newest) = pts[pts.len() - 1];
    if pts.iter().any(|(_, r)| {
        r.len() < n
            || r.iter()
                .take(n)
                .any(|f| f.multiplicity != 1 && f.omega_rad_s != 0.0)
    }) {
        return None;
    }
    let z0 = newest
        .iter()
        .take(n)
        .filter(|f| f.omega_rad_s == 0.0)
        .count();
    if pts
        .iter()
        .any(|(_, r)| r.iter().take(n).filter(|f| f.omega_rad_s == 0.0).count() != z0)
    {
        return None;
    }
    let s: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let mut out = Vec::with_capacity(n - z0);
    for k in z0..n {
        let w: Vec<f64> = pts.iter().map(|p| p.1[k].omega_rad_s).collect();
        let m = w.len();
        let wl = w[m - 1];
        let (g, h) = match m {
            1 => (wl, CONTINUATION_WIDTH * wl),
            _ => {
                let lin = lagrange(&s[m - 2..], &w[m - 2..], speed);
                if m == 2 {
                    // No curvature known: allow a tenth of the last step.
                    (lin, 0.1 * (lin - wl).abs())
                } else {
                    let quad = lagrange(&s[m - 3..], &w[m - 3..], speed);
                    if m == 3 {
                        (quad, 2.0 * (quad - lin).abs())
                    } else {
                        let cubic = lagrange(&s, &w, speed);
                        (cubic, 2.0 * (cubic - quad).abs())
                    }
                }
            }
        };
        if !(g.is_finite() && g > 0.0) {
            return None;
        }
        out.push(RootGuess {
            omega_rad_s: g,
            half_width_rad_s: h.max(MIN_GUESS_RTOL * g),
        });
    }
    Some(out)
}

fn lagrange(s: &[f64], w: &[f64], x: f64) -> f64 {
    let mut acc = 0.0;
    for i in 0..s.len() {
        let mut l = 1.0;
        for j in 0..s.len() {
            if j != i {
                l *= (x - s[j]) / (s[i] - s[j]);
            }
        }
        acc += l * w[i];
    }
    acc
}

/// Tries of the bracket repair before a cold search.
const MAX_REPAIRS: usize = 60;

impl ExactModel {
    /// The first `n` listed natural frequencies from guesses of the positive ones
    /// (`guesses[i]` for index $z_0 + i + 1$, e.g. from [`extrapolate_roots`]): each is
    /// certified and polished as in the module docs; any failure gives the cold search of
    /// [`ExactModel::natural_frequencies_with_stats`] (its evaluations added).
    pub fn natural_frequencies_near(
        &self,
        n: usize,
        guesses: &[RootGuess],
    ) -> Result<(Vec<NaturalFrequency>, SearchStats), ExactError> {
        let (roots, stats, _) = self.near_keeping(n, guesses, false)?;
        Ok((roots, stats))
    }

    /// [`ExactModel::natural_frequencies_near`]; with `keep`, also the factorisation kept
    /// by the polish of each root ([`RootFactor`]; `None` for a 0 Hz entry, a root whose
    /// polish ended away from an evaluation, or all of them after a cold search).
    pub(crate) fn near_keeping(
        &self,
        n: usize,
        guesses: &[RootGuess],
        keep: bool,
    ) -> Result<NearRoots, ExactError> {
        let z0 = self.zero_frequency_rule().listed_zeros;
        let mut s = Search::new(self);
        s.keep_factors = keep;
        let mut out = Vec::with_capacity(n);
        s.zeros(&mut out);
        let mut factors: Vec<Option<RootFactor>> = Vec::with_capacity(n);
        factors.resize_with(out.len(), || None);
        let ok = z0 <= n && guesses.len() == n - z0 && {
            let mut prev_b: Option<Evaluation> = None;
            let mut ok = true;
            for (i, g) in guesses.iter().enumerate() {
                let k = z0 + i + 1;
                match certify(&mut s, k, *g, prev_b) {
                    Some((a, b)) => {
                        let (r, f) = s.polish(a, b);
                        out.push(r);
                        factors.push(f);
                        prev_b = Some(b);
                    }
                    None => {
                        ok = false;
                        break;
                    }
                }
            }
            ok
        };
        if !ok {
            let (cold, stats) = self.natural_frequencies_with_stats(n)?;
            let none = (0..cold.len()).map(|_| None).collect();
            return Ok((
                cold,
                SearchStats {
                    evaluations: stats.evaluations + s.stats.evaluations,
                    roots: stats.roots,
                },
                none,
            ));
        }
        s.stats.roots = out.len();
        Ok((out, s.stats, factors))
    }
}

/// Roots, statistics and the kept factorisations of [`ExactModel::near_keeping`].
pub(crate) type NearRoots = (Vec<NaturalFrequency>, SearchStats, Vec<Option<RootFactor>>);

/// A bracket with $N(a) = k - 1$, $N(b) = k$ near the guess, or `None`.
fn certify(
    s: &mut Search<'_>,
    k: usize,
    g: RootGuess,
    prev_b: Option<Evaluation>,
) -> Option<(Evaluation, Evaluation)> {
    let w = g.omega_rad_s;
    let floor = prev_b.map_or(0.0, |p| p.omega_rad_s);
    let mut h = g.half_width_rad_s;
    let mut a = s.eval((w - h).max(0.5 * (w + floor).min(w)));
    let mut tries = 0;
    loop {
        if a.count + 1 == k {
            break;
        }
        if a.count + 1 < k {
            a = prev_b?;
            break;
        }
        tries += 1;
        if tries > MAX_REPAIRS {
            return None;
        }
        h *= 8.0;
        let lo = w - h;
        if lo <= floor {
            a = prev_b?;
            break;
        }
        a = s.eval(lo);
    }
    let mut h = g.half_width_rad_s;
    let mut b = s.eval((w + h).max(a.omega_rad_s * (1.0 + MIN_GUESS_RTOL)));
    let mut tries = 0;
    while b.count != k {
        tries += 1;
        if tries > MAX_REPAIRS || !b.omega_rad_s.is_finite() {
            return None;
        }
        if b.count < k {
            a = b;
            h *= 8.0;
            b = s.eval(w + h);
        } else {
            let (wa, wb) = (a.omega_rad_s, b.omega_rad_s);
            if wb - wa <= CLUSTER_RTOL * wb {
                return None;
            }
            let m = s.eval(0.5 * (wa + wb));
            if m.count >= k {
                b = m;
            } else {
                a = m;
            }
        }
    }
    Some((a, b))
}
