//! Natural frequencies by bisection on the count and zeroin on the scaled determinant.
//!
//! The $k$-th listed frequency is $\omega_k = \inf\{\omega : N(\omega) \ge k\}$ with $N$ the
//! count of [`crate::dynamic`]. Bisection on $N$ (geometric while the bracket spans more
//! than a factor 2) splits $(\omega_{lo}, \omega_{hi})$ until each piece holds one
//! frequency; there $(-1)^N|\det D\prod_m d_m|$ ([`Evaluation::signed_value`]) is continuous
//! through the member poles and changes sign at the root, and Brent's zeroin
//! ([`gyrobeam_numerics::zeroin_with`], purely relative tolerance [`ROOT_RTOL`]) polishes
//! it, stopping early ([`gyrobeam_numerics::StepStop`]) once an interpolation step is below [`STEP_RTOL`] of the root, the step
//! before it below $10^{-6}$ (that step
//! is taken without a further evaluation: the superlinear iteration's error after a step
//! of relative size $10^{-14}$ is far below the rounding floor of the next paragraph, so
//! closing zeroin's own bracket to $10^{-15}$ would only spend evaluations in the noise;
//! the search benchmark's polish went from 5.4 to 3.3 evaluations a root). Every
//! reported root carries its certificate: counts $N(a) = k - 1$ and $N(b) = k + m - 1$ at the
//! ends of its final bracket (for a simple root any sign-change sub-bracket of a certified
//! bracket is certified, the count being monotone). Pieces narrower than
//! [`CLUSTER_RTOL`] that still hold $m \ge 2$ frequencies are one root of multiplicity $m$
//! (a symmetric structure, a crossing). The isolated roots are polished in
//! parallel (rayon); each polish is independent, so the result does not depend on the
//! threads.
//!
//! # Clusters
//!
//! Inside the rounding band of the next section the computed count need not be monotone:
//! at an $m$-fold root (the $N - 3$ copies of a spoke's cantilever frequency in a star of
//! $N$ identical spokes) $m$ eigenvalues of $D$ pass zero together, and rounding of order
//! the band decides their signs independently. A midpoint sampled there may count more
//! roots than the bracket's upper end or fewer than its lower end. The isolation
//! therefore credits every piece with its evaluated counts clamped into its parent's
//! range: the two halves share out exactly the parent's roots, so no two pieces claim the
//! same index and no piece holds more roots than its parent's counts allow. Away from a
//! band the clamp changes nothing (the count is exact there). Finally, neighbouring roots
//! within [`ExactModel::cluster_rtol`] of the first of their group, which the model cannot
//! tell apart, are listed as one root of the group's multiplicity at the mean of their
//! values, its bracket from the first's lower end to the last's upper end and its
//! certificate the counts credited there. A root's `counts` are thus the evaluated
//! counts, except within a band, where they are those credited by the clamp.
//!
//! # Accuracy
//!
//! The matrix is assembled in global axes, where a member's stiff axial terms ($EA/L$) and
//! soft bending terms ($EI/L^3$) share entries; rounding of the former perturbs the latter by
//! $\sim\epsilon\,EAL^2/EI$ relative, and that is the floor of a root's relative accuracy
//! (e.g. $4\cdot10^{-12}$ for $EAL^2/EI = 2\cdot10^4$; the thesis beam's roots agree with the
//! beam solver to $10^{-15}$). Inside that band the computed count may flicker; the
//! certificate is therefore the isolating bracket, whose two counts were evaluated.

use gyrobeam_numerics::{zeroin_with, ZeroinParams};
use rayon::prelude::*;

use crate::dynamic::DynamicFactor;
use crate::dynamic::{Evaluation, ExactModel};
use crate::error::ExactError;

/// Relative tolerance of polished roots (beyond zeroin's $4\epsilon$ floor).
pub const ROOT_RTOL: f64 = 1e-15;

/// Relative size of an interpolation step of the polish below which the stepped point is
/// the root (see the module docs).
pub const STEP_RTOL: f64 = 1e-14;

/// Relative length of the last step of the polish below which a small interpolation step is
/// trusted ([`STEP_RTOL`]).
const TRUST_RTOL: f64 = 1e-6;

/// Relative width below which a bracket still holding several roots is a multiple root
/// (neighbours within [`ExactModel::cluster_rtol`] are merged into one afterwards).
pub const CLUSTER_RTOL: f64 = 64.0 * f64::EPSILON;

/// One listed natural frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NaturalFrequency {
    /// Position in the listing, 1-based.
    pub index: usize,
    /// Circular frequency [rad/s] (0 for the nutation branch at zero coupling).
    pub omega_rad_s: f64,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// How many listed frequencies coincide here.
    pub multiplicity: usize,
    /// The certified bracket $(a, b)$, $a \le \omega \le b$: the counts below were
    /// evaluated at exactly these two frequencies (within a cluster's rounding band,
    /// clamped into the enclosing bracket's range: module docs, "Clusters").
    pub bracket: (f64, f64),
    /// Certificate: $(N(a), N(b))$, equal to $(k - 1, k + m - 1)$ for the first index $k$
    /// of the cluster (both $(0, z_0)$ by the rule at $0^+$ for listed zeros).
    pub counts: (usize, usize),
}

/// Evaluation counts of one search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Factorisations of $D(\omega)$.
    pub evaluations: usize,
    /// Roots found (with multiplicity).
    pub roots: usize,
}

/// The factorisation of the polish evaluation nearest a root (within
/// [`FACTOR_REUSE_RTOL`] of it), kept so the root's mode needs no factorisation of its own.
#[derive(Debug, Clone)]
pub(crate) struct RootFactor {
    /// The factorised $T^HD(\omega)T$.
    pub(crate) factor: DynamicFactor,
    /// Its number of member extra coordinates (last).
    pub(crate) extra: usize,
}

/// Relative distance from a root within which the factorisation of a polish evaluation
/// stands for the root's own in the inverse iteration for its mode: the polish ends on an
/// evaluated point or on a step below [`STEP_RTOL`] from one, so the shift is that close
/// to the root and the iteration's vector is the null vector's to rounding.
const FACTOR_REUSE_RTOL: f64 = 1e-13;

pub(crate) struct Search<'a> {
    pub(crate) model: &'a ExactModel,
    pub(crate) stats: SearchStats,
    /// Whether [`Search::polish`] keeps the factorisation nearest the root.
    pub(crate) keep_factors: bool,
}

/// A bracket of the isolation and the counts it is credited with.
#[derive(Debug, Clone, Copy)]
struct Piece {
    a: Evaluation,
    b: Evaluation,
    /// $(N(a), N(b))$ as evaluated, clamped into the parent piece's range.
    counts: (usize, usize),
}

impl<'a> Search<'a> {
    pub(crate) fn new(model: &'a ExactModel) -> Self {
        Search {
            model,
            stats: SearchStats::default(),
            keep_factors: false,
        }
    }

    pub(crate) fn eval(&mut self, w: f64) -> Evaluation {
        self.stats.evaluations += 1;
        self.model.evaluate(w)
    }

    /// All roots with index in `(lo.count, min(hi.count, want)]` between the two samples.
    ///
    /// Each piece carries the counts it is credited with: those evaluated at its ends,
    /// a midpoint's clamped into its parent's range (module docs, "Clusters"), so the
    /// pieces always share out exactly the parent's roots.
    fn isolate(
        &mut self,
        lo: Evaluation,
        hi: Evaluation,
        want: usize,
        out: &mut Vec<NaturalFrequency>,
    ) {
        let mut isolated = Vec::new();
        let mut stack = vec![Piece {
            a: lo,
            b: hi,
            counts: (lo.count, hi.count.max(lo.count)),
        }];
        while let Some(p) = stack.pop() {
            let (ca, cb) = p.counts;
            let k = cb - ca;
            if k == 0 || ca >= want {
                continue;
            }
            let (wa, wb) = (p.a.omega_rad_s, p.b.omega_rad_s);
            if k == 1 {
                isolated.push(p);
                continue;
            }
            if wb - wa <= CLUSTER_RTOL * wb {
                let w = 0.5 * (wa + wb);
                for i in 0..k {
                    out.push(NaturalFrequency {
                        index: ca + i + 1,
                        omega_rad_s: w,
                        frequency_hz: w / (2.0 * std::f64::consts::PI),
                        multiplicity: k,
                        bracket: (wa, wb),
                        counts: (ca, cb),
                    });
                }
                continue;
            }
            let mid = if wb > 2.0 * wa {
                (wa * wb).sqrt()
            } else {
                0.5 * (wa + wb)
            };
            let m = self.eval(mid);
            let cm = m.count.clamp(ca, cb);
            // Upper half first on the stack so the lower half is done first.
            stack.push(Piece {
                a: m,
                b: p.b,
                counts: (cm, cb),
            });
            stack.push(Piece {
                a: p.a,
                b: m,
                counts: (ca, cm),
            });
        }
        // Isolated simple roots are independent: polish them in parallel.
        let model = self.model;
        let polished: Vec<(NaturalFrequency, usize)> = isolated
            .par_iter()
            .map(|p| {
                let mut s = Search::new(model);
                let (r, _) = s.polish_credited(p.a, p.b, p.counts);
                (r, s.stats.evaluations)
            })
            .collect();
        for (r, e) in polished {
            self.stats.evaluations += e;
            out.push(r);
        }
    }

    /// Polishes the root in the certified bracket `(a, b)`; with
    /// [`Search::keep_factors`] also returns the factorisation of the polish evaluation
    /// nearest the root if it is within [`FACTOR_REUSE_RTOL`] of it.
    pub(crate) fn polish(
        &mut self,
        a: Evaluation,
        b: Evaluation,
    ) -> (NaturalFrequency, Option<RootFactor>) {
        self.polish_credited(a, b, (a.count, b.count))
    }

    /// [`Search::polish`] of a piece credited with `counts` (its evaluated counts clamped
    /// into its parent's range): the root's index and certificate are the credited ones.
    fn polish_credited(
        &mut self,
        a: Evaluation,
        b: Evaluation,
        counts: (usize, usize),
    ) -> (NaturalFrequency, Option<RootFactor>) {
        let reference = a.ln_abs_scaled_det.max(b.ln_abs_scaled_det);
        let (fa, fb) = (a.signed_value(reference), b.signed_value(reference));
        let model = self.model;
        let keep = self.keep_factors;
        let mut kept: Vec<(f64, RootFactor)> = Vec::new();
        let mut n = 0;
        let params = ZeroinParams::default()
            .rtol(ROOT_RTOL)
            .max_evaluations(200)
            .step_stop(STEP_RTOL, TRUST_RTOL);
        let (wa, wb) = (a.omega_rad_s, b.omega_rad_s);
        // A bracket without a sign change (not reached from a certified one) gives its
        // midpoint.
        let w = zeroin_with(
            |w| {
                n += 1;
                if keep {
                    let (e, factor, extra) = model.evaluate_with_extra(w);
                    kept.push((w, RootFactor { factor, extra }));
                    e.signed_value(reference)
                } else {
                    model.evaluate(w).signed_value(reference)
                }
            },
            wa,
            fa,
            wb,
            fb,
            &params,
        )
        .map_or(0.5 * (wa + wb), |r| r.x);
        self.stats.evaluations += n;
        // The certificate is the isolating bracket, whose counts were evaluated; the
        // polish's own iterates are certified by sign only.
        let bracket = (a.omega_rad_s, b.omega_rad_s);
        let factor = kept
            .into_iter()
            .min_by(|x, y| (x.0 - w).abs().total_cmp(&(y.0 - w).abs()))
            .filter(|(we, _)| (we - w).abs() <= FACTOR_REUSE_RTOL * w)
            .map(|(_, f)| f);
        (
            NaturalFrequency {
                index: counts.1,
                omega_rad_s: w,
                frequency_hz: w / (2.0 * std::f64::consts::PI),
                multiplicity: 1,
                bracket,
                counts,
            },
            factor,
        )
    }

    /// A frequency below every positive root ($N = z_0$).
    fn floor(&mut self) -> Result<Evaluation, ExactError> {
        let z0 = self.model.zero_frequency_rule().listed_zeros;
        let mut w = self.model.frequency_scale_rad_s();
        loop {
            let e = self.eval(w);
            if e.count <= z0 {
                return Ok(e);
            }
            if w < 1e-290 {
                return Err(ExactError::TooFewRoots {
                    requested: 0,
                    found: e.count,
                    omega_max_rad_s: w,
                });
            }
            w *= 1e-4;
        }
    }

    pub(crate) fn zeros(&self, out: &mut Vec<NaturalFrequency>) {
        let z0 = self.model.zero_frequency_rule().listed_zeros;
        for i in 0..z0 {
            out.push(NaturalFrequency {
                index: i + 1,
                omega_rad_s: 0.0,
                frequency_hz: 0.0,
                multiplicity: z0,
                bracket: (0.0, 0.0),
                counts: (0, z0),
            });
        }
    }
}

impl ExactModel {
    /// A frequency of the order of the lowest member resonances (a starting point).
    pub fn frequency_scale_rad_s(&self) -> f64 {
        let mut w = f64::INFINITY;
        for i in 0..self.frame().members.len() {
            let (m, _) = self.member(i);
            // First clamped bending root x = 4.73 in the softer plane, and the first rod pole.
            let [ya, yt, xy, xz] = m.wavenumbers(1.0);
            let xb = xy.max(xz);
            w = w
                .min((4.73 / xb).powi(2))
                .min(std::f64::consts::PI / ya.max(yt));
        }
        if w.is_finite() && w > 0.0 {
            w
        } else {
            1.0
        }
    }

    /// Relative width below which neighbouring roots are one root of multiplicity $m$:
    /// the rounding floor $\epsilon\max_m \max(EA, GJ)L^2/\min(EI_y, EI_z)$ of the
    /// module docs ("Accuracy"), at least [`CLUSTER_RTOL`].
    pub fn cluster_rtol(&self) -> f64 {
        let mut ratio: f64 = 0.0;
        for i in 0..self.frame().members.len() {
            let (m, _) = self.member(i);
            let s = &m.section;
            let r = s.ea_n.max(s.gj_n_m2) * m.length_m * m.length_m / s.ei_y_n_m2.min(s.ei_z_n_m2);
            if r.is_finite() {
                ratio = ratio.max(r);
            }
        }
        (f64::EPSILON * ratio).max(CLUSTER_RTOL)
    }

    /// The first `n` listed natural frequencies, ascending (listing rule of
    /// [`crate::rigid`]), with search statistics.
    pub fn natural_frequencies_with_stats(
        &self,
        n: usize,
    ) -> Result<(Vec<NaturalFrequency>, SearchStats), ExactError> {
        let mut s = Search::new(self);
        let mut out = Vec::with_capacity(n);
        s.zeros(&mut out);
        if out.len() >= n {
            out.truncate(n);
            return Ok((out, s.stats));
        }
        let lo = s.floor()?;
        let mut w = 4.0 * lo.omega_rad_s.max(self.frequency_scale_rad_s());
        let hi = loop {
            let e = s.eval(w);
            if e.count >= n {
                break e;
            }
            if !w.is_finite() || w > 1e300 {
                return Err(ExactError::TooFewRoots {
                    requested: n,
                    found: e.count,
                    omega_max_rad_s: w,
                });
            }
            w *= 4.0;
        };
        s.isolate(lo, hi, n, &mut out);
        out.sort_by_key(|r| r.index);
        merge_clusters(&mut out, self.cluster_rtol());
        out.truncate(n);
        s.stats.roots = out.len();
        Ok((out, s.stats))
    }

    /// The first `n` listed natural frequencies, ascending.
    pub fn natural_frequencies(&self, n: usize) -> Result<Vec<NaturalFrequency>, ExactError> {
        Ok(self.natural_frequencies_with_stats(n)?.0)
    }

    /// Every listed natural frequency below `omega_max_rad_s`.
    pub fn below(&self, omega_max_rad_s: f64) -> Result<Vec<NaturalFrequency>, ExactError> {
        if !(omega_max_rad_s.is_finite() && omega_max_rad_s > 0.0) {
            return Err(ExactError::InvalidArgument {
                name: "omega_max_rad_s",
                value: omega_max_rad_s,
                requirement: "finite and > 0",
            });
        }
        let mut s = Search::new(self);
        let mut out = Vec::new();
        s.zeros(&mut out);
        let hi = s.eval(omega_max_rad_s);
        if hi.count > out.len() {
            let mut lo = s.floor()?;
            if lo.omega_rad_s >= omega_max_rad_s {
                lo = s.eval(omega_max_rad_s * 1e-300_f64.max(f64::MIN_POSITIVE));
            }
            s.isolate(lo, hi, hi.count, &mut out);
        }
        out.sort_by_key(|r| r.index);
        merge_clusters(&mut out, self.cluster_rtol());
        Ok(out)
    }
}

/// Lists neighbouring positive roots of `out` (sorted by index) that lie within `tol`
/// (relative) of the first of their group as one root of the group's size, at the mean of
/// their values: the bracket runs from the first's lower end to the last's upper end and
/// the certificate is the counts there (module docs, "Clusters").
fn merge_clusters(out: &mut [NaturalFrequency], tol: f64) {
    let mut i = 0;
    while i < out.len() {
        let w0 = out[i].omega_rad_s;
        let mut j = i + 1;
        while w0 > 0.0 && j < out.len() && out[j].omega_rad_s - w0 <= tol * out[j].omega_rad_s {
            j += 1;
        }
        let group = &mut out[i..j];
        let distinct = group.iter().any(|r| r.bracket != group[0].bracket);
        if group.len() > 1 && distinct {
            let mean = group.iter().map(|r| r.omega_rad_s).sum::<f64>() / group.len() as f64;
            let bracket = (group[0].bracket.0, group[group.len() - 1].bracket.1);
            let counts = (group[0].counts.0, group[group.len() - 1].counts.1);
            let m = group.len();
            for r in group.iter_mut() {
                r.omega_rad_s = mean;
                r.frequency_hz = mean / (2.0 * std::f64::consts::PI);
                r.multiplicity = m;
                r.bracket = bracket;
                r.counts = counts;
            }
        }
        i = j;
    }
}

/// Relative half-width of the guessed bracket of [`ExactModel::natural_frequencies_continued`].
pub const CONTINUATION_WIDTH: f64 = 2e-3;

impl ExactModel {
    /// The first `n` listed natural frequencies given those at a nearby speed (Campbell
    /// continuation): each guess $\omega_k$ gets the bracket $\omega_k(1 \pm \delta)$,
    /// $\delta$ = [`CONTINUATION_WIDTH`], certified by $N(a) = k - 1$, $N(b) = k$ from the two
    /// evaluations that start zeroin. If any bracket fails its certificate (a crossing, a
    /// fast branch, a change of the zero listing), the whole search is redone from scratch,
    /// so the result is always that of [`ExactModel::natural_frequencies`].
    pub fn natural_frequencies_continued(
        &self,
        n: usize,
        previous: &[NaturalFrequency],
    ) -> Result<(Vec<NaturalFrequency>, SearchStats), ExactError> {
        let z0 = self.zero_frequency_rule().listed_zeros;
        let usable = previous.len() >= n
            && previous
                .iter()
                .take(n)
                .all(|r| r.multiplicity == 1 || r.omega_rad_s == 0.0)
            && previous
                .iter()
                .take(n)
                .filter(|r| r.omega_rad_s == 0.0)
                .count()
                == z0;
        if !usable {
            return self.natural_frequencies_with_stats(n);
        }
        let mut s = Search::new(self);
        let mut out = Vec::with_capacity(n);
        s.zeros(&mut out);
        for prev in previous.iter().take(n).skip(z0) {
            let k = prev.index;
            let w = prev.omega_rad_s;
            let a = s.eval(w * (1.0 - CONTINUATION_WIDTH));
            let b = s.eval(w * (1.0 + CONTINUATION_WIDTH));
            if a.count != k - 1 || b.count != k {
                let (cold, stats) = self.natural_frequencies_with_stats(n)?;
                return Ok((
                    cold,
                    SearchStats {
                        evaluations: stats.evaluations + s.stats.evaluations,
                        roots: stats.roots,
                    },
                ));
            }
            out.push(s.polish(a, b).0);
        }
        s.stats.roots = out.len();
        Ok((out, s.stats))
    }
}
