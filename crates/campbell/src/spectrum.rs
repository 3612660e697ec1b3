//! All natural frequencies at one spin rate, none missed and none counted twice.
//!
//! # Method
//!
//! [`Characteristic::evaluate`] returns, with the value of the scaled characteristic
//! function, the exact number $N(\omega)$ of natural frequencies in $(0, \omega)$
//! (Wittrick-Williams; the proof is in [`gyrobeam_pde::characteristic`]). The $k$-th
//! frequency is $\omega_k = \inf\{\omega : N(\omega) \ge k\}$. Bisection on $N$ (geometric
//! while the bracket spans more than a factor 2, so the nutation root at $10^{-7}$ Hz costs
//! no more than any other) splits $(\omega_{lo}, \omega_{hi})$ until each sub-interval holds
//! exactly one frequency; there $\Delta$ changes sign and [`zeroin`] polishes it to
//! $\sim 4\epsilon$ relative. Intervals narrower than $8\epsilon$ that still hold several
//! frequencies are reported as a multiple root (a crossing). Because every bracket is
//! certified by two counts, a root can neither be skipped nor found twice, however close
//! two frequencies are.
//!
//! With a guess for each frequency (continuation in spin), a tight bracket
//! $\omega_k(1 \pm \delta)$ is certified by $N(a) = k - 1$, $N(b) = k$ from the same two
//! evaluations that start [`zeroin`]; a failed certificate widens the bracket and finally
//! falls back to bisection.

use gyrobeam_pde::{Characteristic, ModeShape, Model, Sample, Whirl};

use crate::zeroin::zeroin;
use crate::CampbellError;

/// The lowest frequency searched \[rad/s\]: a root below it is reported as
/// [`CampbellError::FrequencyUnderflow`] (well above the subnormals, so that the geometric
/// bisection and the polish keep full relative precision).
pub const FLOOR_RAD_S: f64 = 4.0 * f64::MIN_POSITIVE;

/// The highest frequency searched \[rad/s\].
pub const CEILING_RAD_S: f64 = 1e300;

/// Relative tolerance of the polished roots (beyond the $4\epsilon$ floor of [`zeroin`]).
pub const ROOT_RTOL: f64 = 1e-15;

/// One natural frequency at one spin rate.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct NaturalFrequency {
    /// Mode number, 1-based (mode 1 is the nutation branch).
    pub index: usize,
    /// Circular frequency $\omega$ [rad/s].
    pub omega_rad_s: f64,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// Whirl direction of the mode.
    pub whirl: Whirl,
    /// How many frequencies coincide here (1 unless two branches cross).
    pub multiplicity: usize,
}

/// Statistics of one root search, for benchmarks and the README's cost figures.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Evaluations of the characteristic function (each also yields the count).
    pub evaluations: usize,
    /// Roots whose guessed bracket failed certification and went to bisection.
    pub fallbacks: usize,
}

/// The root finder for one model at one spin.
#[derive(Debug, Clone, Copy)]
pub struct Spectrum {
    ch: Characteristic,
    model: Model,
    /// Whether mode 1 sits exactly at 0 Hz ($I_S\Omega = 0$).
    zero_mode: bool,
}

impl Spectrum {
    /// Prepares the search for `model` spinning at `spin_rad_s` (any finite sign).
    pub fn new(model: &Model, spin_rad_s: f64) -> Result<Self, CampbellError> {
        if !spin_rad_s.is_finite() {
            return Err(CampbellError::InvalidSpin { value: spin_rad_s });
        }
        let ch = Characteristic::new(model, spin_rad_s)?;
        Ok(Spectrum {
            ch,
            model: *model,
            zero_mode: ch.is_uncoupled(),
        })
    }

    /// The mode shape of a frequency this spectrum listed (from [`Spectrum::first`],
    /// [`Spectrum::below`] or a sweep at the same spin): the 0 Hz mode 1 of a non-spinning
    /// rotor ($I_S\Omega = 0$) is the rigid rotation ([`ModeShape::rigid_rotation`]), every
    /// other the null vector of the boundary matrix ([`ModeShape::new`]). At an exact
    /// crossing (`multiplicity > 1`) the shape is not unique and this fails with
    /// [`gyrobeam_pde::PdeError::NotAnEigenvalue`].
    ///
    /// ```
    /// use gyrobeam_campbell::Spectrum;
    /// use gyrobeam_pde::Model;
    /// let s = Spectrum::new(&Model::thesis(), 0.0).unwrap();
    /// for f in s.first(3).unwrap() {
    ///     let shape = s.mode_shape(&f).unwrap();
    ///     assert_eq!(shape.omega_rad_s(), f.omega_rad_s);
    /// }
    /// ```
    pub fn mode_shape(&self, frequency: &NaturalFrequency) -> Result<ModeShape, CampbellError> {
        let spin = self.ch.spin_rad_s();
        if frequency.omega_rad_s == 0.0 && self.zero_mode {
            return Ok(ModeShape::rigid_rotation(&self.model, spin)?);
        }
        Ok(ModeShape::new(&self.model, spin, frequency.omega_rad_s)?)
    }

    /// The underlying characteristic function.
    pub fn characteristic(&self) -> &Characteristic {
        &self.ch
    }

    /// A frequency below mode 1 ($N = 0$ there), or `None` when mode 1 is at 0 Hz.
    fn floor_sample(&self, stats: &mut SearchStats) -> Result<Option<Sample>, CampbellError> {
        if self.zero_mode {
            return Ok(None);
        }
        // Mode 1 lies below the rigid nutation frequency and below the first elastic one
        // (at huge spin it tends to the tip-constrained limit, not to the rigid estimate).
        let nutation = self.model.rigid_nutation_rad_s(self.ch.spin_rad_s());
        let elastic = self.upper_guess(1);
        let start = if nutation.is_finite() && nutation > 0.0 {
            nutation.min(elastic)
        } else {
            elastic
        };
        let mut w = (1e-3 * start).max(FLOOR_RAD_S);
        loop {
            let s = self.eval(w, stats);
            if s.count == 0 {
                return Ok(Some(s));
            }
            if w <= FLOOR_RAD_S {
                return Err(CampbellError::FrequencyUnderflow {
                    index: 1,
                    spin_rad_s: self.ch.spin_rad_s(),
                    bound_rad_s: FLOOR_RAD_S,
                });
            }
            w = (w * 1e-3).max(FLOOR_RAD_S);
        }
    }

    fn eval(&self, w: f64, stats: &mut SearchStats) -> Sample {
        stats.evaluations += 1;
        self.ch.evaluate(w)
    }

    /// A crude upper estimate of the $n$-th frequency, from the uncoupled bare beam and shaft
    /// (formed from the wavenumbers, so representable for every accepted model).
    fn upper_guess(&self, n: usize) -> f64 {
        let k = (n as f64 + 1.0) * std::f64::consts::PI;
        let wb = self.ch.bending_omega_rad_s(k);
        let wt = self.ch.torsion_omega_rad_s(k);
        wb.min(wt).max(FLOOR_RAD_S)
    }

    /// The first `n` natural frequencies in ascending order (mode 1 first).
    pub fn first(&self, n: usize) -> Result<Vec<NaturalFrequency>, CampbellError> {
        self.first_with_stats(n, &mut SearchStats::default())
    }

    /// [`Spectrum::first`], accumulating search statistics.
    pub fn first_with_stats(
        &self,
        n: usize,
        stats: &mut SearchStats,
    ) -> Result<Vec<NaturalFrequency>, CampbellError> {
        if n == 0 {
            return Err(CampbellError::InvalidModeCount { value: 0 });
        }
        let mut hi_w = self.upper_guess(n);
        let mut hi = self.eval(hi_w, stats);
        while hi.count < n {
            hi_w *= 2.0;
            if !hi_w.is_finite() || hi_w > CEILING_RAD_S {
                return Err(CampbellError::TooFewRoots {
                    requested: n,
                    found: hi.count,
                    omega_max_rad_s: hi_w,
                });
            }
            hi = self.eval(hi_w, stats);
        }
        let mut out = vec![f64::NAN; n];
        self.isolate_from_floor(hi, 1, n, &mut out, stats)?;
        self.all_found(&out, 1)?;
        Ok(self.finish(&out))
    }

    /// Every natural frequency in $(0, \omega_{max})$, ascending (mode 1 at 0 Hz included
    /// when the spin is zero).
    pub fn below(&self, omega_max_rad_s: f64) -> Result<Vec<NaturalFrequency>, CampbellError> {
        if !(omega_max_rad_s.is_finite() && omega_max_rad_s > 0.0) {
            return Err(CampbellError::InvalidBound {
                value: omega_max_rad_s,
            });
        }
        let mut stats = SearchStats::default();
        let hi = self.eval(omega_max_rad_s, &mut stats);
        let n = hi.count;
        let mut out = vec![f64::NAN; n];
        if n > 0 {
            self.isolate_from_floor(hi, 1, n, &mut out, &mut stats)?;
            self.all_found(&out, 1)?;
        }
        Ok(self.finish(&out))
    }

    /// The first `guesses.len()` frequencies, using `guesses[k]` [rad/s] as a prediction of
    /// mode `k + 1` and `widths[k]` as its relative uncertainty.
    pub fn refine(
        &self,
        guesses: &[f64],
        widths: &[f64],
        stats: &mut SearchStats,
    ) -> Result<Vec<NaturalFrequency>, CampbellError> {
        let n = guesses.len();
        if n == 0 {
            return Err(CampbellError::InvalidModeCount { value: 0 });
        }
        let mut out = vec![f64::NAN; n];
        let mut pending: Vec<usize> = Vec::new();
        for k in 1..=n {
            let p = guesses[k - 1];
            if self.zero_mode && k == 1 {
                out[0] = 0.0;
                continue;
            }
            let mut delta = widths[k - 1].clamp(1e-13, 0.05);
            let mut done = false;
            if p.is_finite() && p > 0.0 {
                for _ in 0..3 {
                    let a = self.eval(p * (1.0 - delta), stats);
                    let b = self.eval(p * (1.0 + delta), stats);
                    if a.count == k - 1 && b.count == k {
                        if let Some(x) = self.polish(a, b, stats) {
                            out[k - 1] = x;
                            done = true;
                        }
                        break;
                    }
                    if a.count >= k || b.count < k - 1 {
                        // The guess is off by more than a neighbouring root: give up early.
                        break;
                    }
                    delta = (delta * 8.0).min(0.5);
                }
            }
            if !done {
                stats.fallbacks += 1;
                pending.push(k);
            }
        }
        if !pending.is_empty() {
            let kmax = *pending.last().expect("non-empty");
            let mut hi_w = self.upper_guess(kmax).max(guesses[kmax - 1] * 1.5);
            let mut hi = self.eval(hi_w, stats);
            while hi.count < kmax {
                hi_w *= 2.0;
                if !hi_w.is_finite() || hi_w > CEILING_RAD_S {
                    return Err(CampbellError::TooFewRoots {
                        requested: kmax,
                        found: hi.count,
                        omega_max_rad_s: hi_w,
                    });
                }
                hi = self.eval(hi_w, stats);
            }
            let mut all = vec![f64::NAN; kmax];
            let kmin = pending[0];
            self.isolate_from_floor(hi, kmin, kmax, &mut all, stats)?;
            self.all_found(&all[kmin - 1..], kmin)?;
            for k in pending {
                out[k - 1] = all[k - 1];
            }
        }
        Ok(self.finish(&out))
    }

    /// Every entry of `out` (mode `first` onwards) was filled.
    fn all_found(&self, out: &[f64], first: usize) -> Result<(), CampbellError> {
        match out.iter().position(|w| !w.is_finite()) {
            None => Ok(()),
            Some(i) => Err(CampbellError::TooFewRoots {
                requested: first + out.len() - 1,
                found: first + i - 1,
                omega_max_rad_s: CEILING_RAD_S,
            }),
        }
    }

    fn isolate_from_floor(
        &self,
        hi: Sample,
        kmin: usize,
        kmax: usize,
        out: &mut [f64],
        stats: &mut SearchStats,
    ) -> Result<(), CampbellError> {
        match self.floor_sample(stats)? {
            Some(lo) => self.isolate(lo, hi, kmin, kmax, out, stats),
            None => {
                // Mode 1 at exactly 0 Hz; N(0+) = 1.
                out[0] = 0.0;
                let mut w = (hi.omega_rad_s * 1e-12).max(FLOOR_RAD_S);
                let lo = loop {
                    let s = self.eval(w, stats);
                    if s.count <= 1 {
                        break s;
                    }
                    if w <= FLOOR_RAD_S {
                        return Err(CampbellError::FrequencyUnderflow {
                            index: 2,
                            spin_rad_s: self.ch.spin_rad_s(),
                            bound_rad_s: FLOOR_RAD_S,
                        });
                    }
                    w = (w * 1e-6).max(FLOOR_RAD_S);
                };
                self.isolate(lo, hi, kmin.max(2), kmax, out, stats);
            }
        }
        Ok(())
    }

    /// Bisection on the count, with an explicit stack (its depth is bounded by the number
    /// of bisection levels, about 64 plus the decades spanned); fills `out[k-1]` for
    /// `kmin <= k <= kmax`.
    fn isolate(
        &self,
        lo: Sample,
        hi: Sample,
        kmin: usize,
        kmax: usize,
        out: &mut [f64],
        stats: &mut SearchStats,
    ) {
        // Depth-first, lower half first, so the stack holds one pending bracket per level.
        let mut stack = vec![(lo, hi)];
        while let Some((lo, hi)) = stack.pop() {
            // Roots in [lo, hi) have indices lo.count+1 ..= hi.count.
            let first = lo.count.saturating_add(1);
            let last = hi.count;
            if last < first || last < kmin || first > kmax {
                continue;
            }
            let (a, b) = (lo.omega_rad_s, hi.omega_rad_s);
            if a >= b || a.is_nan() || b.is_nan() {
                continue;
            }
            // Polish only brackets within a factor 4: Brent's bisection steps are
            // arithmetic, so a bracket spanning decades (the nutation root at tiny spin) is
            // first narrowed geometrically by the count.
            if last == first && b <= 4.0 * a {
                if let Some(x) = self.polish(lo, hi, stats) {
                    out[first - 1] = x;
                    continue;
                }
            }
            // Geometric mean as sqrt(a) sqrt(b): a * b underflows for tiny nutation roots.
            let mid = if b > 2.0 * a {
                a.sqrt() * b.sqrt()
            } else {
                0.5 * (a + b)
            };
            // A bracket of 8 ulps, or one with no representable interior point, holds a
            // multiple root (a crossing).
            if b - a <= 8.0 * f64::EPSILON * b || !(a < mid && mid < b) {
                let mid = 0.5 * a + 0.5 * b;
                for k in first.max(kmin)..=last.min(kmax) {
                    out[k - 1] = mid;
                }
                continue;
            }
            let m = self.eval(mid, stats);
            stack.push((m, hi));
            stack.push((lo, m));
        }
    }

    fn polish(&self, a: Sample, b: Sample, stats: &mut SearchStats) -> Option<f64> {
        let ch = self.ch;
        let r = zeroin(
            |w| {
                stats.evaluations += 1;
                ch.value(w)
            },
            a.omega_rad_s,
            a.value,
            b.omega_rad_s,
            b.value,
            ROOT_RTOL,
            200,
        )?;
        r.converged.then_some(r.x)
    }

    fn finish(&self, roots: &[f64]) -> Vec<NaturalFrequency> {
        let mut out: Vec<NaturalFrequency> = roots
            .iter()
            .enumerate()
            .map(|(i, &w)| NaturalFrequency {
                index: i + 1,
                omega_rad_s: w,
                frequency_hz: w / (2.0 * std::f64::consts::PI),
                whirl: if w > 0.0 {
                    self.ch.whirl(w)
                } else {
                    Whirl::None
                },
                multiplicity: 1,
            })
            .collect();
        for i in 0..out.len() {
            let m = out
                .iter()
                .filter(|o| {
                    (o.omega_rad_s - out[i].omega_rad_s).abs()
                        <= 16.0 * f64::EPSILON * out[i].omega_rad_s
                })
                .count();
            out[i].multiplicity = m;
        }
        out
    }
}

/// The first `n` natural frequencies of `model` at `spin_rad_s`; see [`Spectrum`].
///
/// ```
/// use gyrobeam_campbell::natural_frequencies;
/// use gyrobeam_pde::{Model, Whirl};
/// let f = natural_frequencies(&Model::thesis(), 1000.0, 3).unwrap();
/// assert_eq!(f[0].whirl, Whirl::Forward); // the nutation branch
/// assert!(f[0].frequency_hz < f[1].frequency_hz);
/// ```
pub fn natural_frequencies(
    model: &Model,
    spin_rad_s: f64,
    n: usize,
) -> Result<Vec<NaturalFrequency>, CampbellError> {
    Spectrum::new(model, spin_rad_s)?.first(n)
}
