//! Campbell diagrams: natural frequencies against spin rate, by continuation.
//!
//! Each spin's roots predict the next spin's (linear extrapolation from the two previous
//! spins); [`Spectrum::refine`] certifies every predicted bracket with two root counts, so a
//! bad prediction costs time, never a wrong or missing root. Modes are numbered by
//! ascending frequency at every spin, the thesis' convention (mode 1 = nutation branch).
//! Near-approaches of two neighbouring branches are reported as [`BranchEvent`]s rather
//! than silently relabelled: a *veering* is a local minimum of the relative gap
//! below [`VEERING_GAP`], a *crossing* a gap at the root tolerance (a double root).
//! Long sweeps run in parallel, one continuation per contiguous block of spins.

use gyrobeam_pde::{Model, Whirl};
use rayon::prelude::*;

use crate::spectrum::{NaturalFrequency, SearchStats, Spectrum};
use crate::CampbellError;

/// Relative gap below which a local minimum of the gap between two neighbouring branches
/// is reported as a veering.
pub const VEERING_GAP: f64 = 0.02;

/// The most spins one specification may list (a diagram of this many spins and a few modes
/// takes minutes and hundreds of megabytes; split larger sweeps).
pub const MAX_SPIN_COUNT: usize = 1_000_000;

/// The most modes one Campbell diagram lists (`gyrobeam campbell --modes`, also for
/// structure models, and `Model.campbell` in Python): each mode at each spin is its own
/// certified root search.
pub const MAX_MODES: usize = 100_000;

/// The most frequencies (spins times modes) one sweep may compute: its table alone takes
/// about 40 bytes per entry, and a sweep at this limit (200,000 spins x 10 modes of the
/// thesis model) takes a few seconds (10^7 entries took more than 10 s of CPU under load).
pub const MAX_SWEEP_ENTRIES: usize = 2_000_000;

/// A spin specification: one value, or COUNT evenly spaced values from START to STOP
/// inclusive (`START:STOP:COUNT`, descending allowed, COUNT at most [`MAX_SPIN_COUNT`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SpinSpec {
    values: Vec<f64>,
}

impl SpinSpec {
    /// Parses `"1000"` or `"START:STOP:COUNT"`.
    ///
    /// ```
    /// use gyrobeam_campbell::SpinSpec;
    /// assert_eq!(SpinSpec::parse("0:1000:3").unwrap().values(), &[0.0, 500.0, 1000.0]);
    /// assert!(SpinSpec::parse("0:1000:0").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Self, CampbellError> {
        let err = |reason: &str| CampbellError::SpinSpec {
            spec: text.to_string(),
            reason: reason.to_string(),
        };
        let num = |s: &str, what: &str| -> Result<f64, CampbellError> {
            let v: f64 = s
                .trim()
                .parse()
                .map_err(|_| err(&format!("{what} {s:?} is not a number")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(err(&format!("{what} must be finite")))
            }
        };
        let parts: Vec<&str> = text.split(':').collect();
        match parts.as_slice() {
            [w] => Ok(SpinSpec {
                values: vec![num(w, "spin")?],
            }),
            [a, b, n] => {
                let start = num(a, "START")?;
                let stop = num(b, "STOP")?;
                let n = n.trim();
                let count: usize = match n.parse::<u128>() {
                    Ok(c) => usize::try_from(c).unwrap_or(usize::MAX),
                    Err(_) => return Err(err(&format!("COUNT {n:?} is not a whole number"))),
                };
                if count == 0 {
                    return Err(err("COUNT must be >= 1"));
                }
                if count > MAX_SPIN_COUNT {
                    return Err(err(&format!(
                        "COUNT must be at most {MAX_SPIN_COUNT}, got {n}"
                    )));
                }
                if count == 1 && (start - stop).abs() > 0.0 {
                    return Err(err("COUNT must be >= 2 when START != STOP"));
                }
                Ok(Self::linspace(start, stop, count))
            }
            _ => Err(err("expected one value or three fields")),
        }
    }

    /// `count >= 1` evenly spaced values from `start` to `stop` inclusive
    /// (`gyrobeam_numerics::linspace`).
    pub fn linspace(start: f64, stop: f64, count: usize) -> Self {
        SpinSpec {
            values: gyrobeam_numerics::linspace(start, stop, count),
        }
    }

    /// The spin rates [rad/s].
    pub fn values(&self) -> &[f64] {
        &self.values
    }
}

/// What happens between two neighbouring branches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum EventKind {
    /// The branches approach and separate again (local minimum of the gap).
    Veering,
    /// The branches touch (a double root at the root tolerance).
    Crossing,
}

/// A close approach of modes `lower` and `lower + 1`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BranchEvent {
    /// Veering or crossing.
    pub kind: EventKind,
    /// The lower mode number (1-based); the other is `lower + 1`.
    pub lower: usize,
    /// Spin rate of the closest approach on the sweep grid [rad/s].
    pub spin_rad_s: f64,
    /// The gap there \[Hz\].
    pub gap_hz: f64,
    /// The gap relative to the upper frequency.
    pub relative_gap: f64,
}

/// Options of a sweep.
///
/// ```
/// use gyrobeam_campbell::SweepOptions;
/// let serial = SweepOptions::default().parallel_threshold(usize::MAX);
/// assert_eq!(serial.block, SweepOptions::default().block);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SweepOptions {
    /// Run blocks of spins on rayon's thread pool when there are at least this many spins.
    pub parallel_threshold: usize,
    /// Spins per continuation block in parallel runs.
    pub block: usize,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            parallel_threshold: 64,
            block: 256,
        }
    }
}

impl SweepOptions {
    /// Sets [`SweepOptions::parallel_threshold`] (`usize::MAX`: always serial).
    pub fn parallel_threshold(mut self, v: usize) -> Self {
        self.parallel_threshold = v;
        self
    }
    /// Sets [`SweepOptions::block`].
    pub fn block(mut self, v: usize) -> Self {
        self.block = v;
        self
    }
}

/// A Campbell diagram: the first `modes` natural frequencies at each spin.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CampbellDiagram {
    /// Spin rates [rad/s], in the order given.
    pub spin_rad_s: Vec<f64>,
    /// `frequencies[j][k]`: mode `k + 1` at spin `j`.
    pub frequencies: Vec<Vec<NaturalFrequency>>,
    /// Veerings and crossings found along the sweep.
    pub events: Vec<BranchEvent>,
    /// Characteristic-function evaluations spent.
    pub evaluations: usize,
    /// Roots that needed the bisection fallback.
    pub fallbacks: usize,
}

impl CampbellDiagram {
    /// `frequency_hz()[j][k]`: mode `k + 1` at spin `j` \[Hz\].
    pub fn frequency_hz(&self) -> Vec<Vec<f64>> {
        self.frequencies
            .iter()
            .map(|row| row.iter().map(|f| f.frequency_hz).collect())
            .collect()
    }

    /// `whirl()[j][k]`: whirl of mode `k + 1` at spin `j`.
    pub fn whirl(&self) -> Vec<Vec<Whirl>> {
        self.frequencies
            .iter()
            .map(|row| row.iter().map(|f| f.whirl).collect())
            .collect()
    }
}

fn block_sweep(
    model: &Model,
    spins: &[f64],
    modes: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<(Vec<Vec<NaturalFrequency>>, SearchStats), CampbellError> {
    let mut stats = SearchStats::default();
    let mut rows: Vec<Vec<NaturalFrequency>> = Vec::with_capacity(spins.len());
    for (j, &spin) in spins.iter().enumerate() {
        let spectrum = Spectrum::new(model, spin)?;
        let row = if j == 0 {
            spectrum.first_with_stats(modes, &mut stats)?
        } else {
            let prev = &rows[j - 1];
            // Predict by extrapolating the last three (or two) spins; the bracket half-width
            // is the disagreement between the quadratic and linear predictions, an estimate of
            // the prediction error (the bracket is certified anyway).
            let (guess, width): (Vec<f64>, Vec<f64>) = if j >= 2 {
                let pp = &rows[j - 2];
                let (s0, s1, s2) = (spins[j - 2], spins[j - 1], spin);
                (0..modes)
                    .map(|k| {
                        let (w0, w1) = (pp[k].omega_rad_s, prev[k].omega_rad_s);
                        let lin = w1 + (w1 - w0) * (s2 - s1) / (s1 - s0);
                        let (quad, spread) = if j >= 3 {
                            let w_m = rows[j - 3][k].omega_rad_s;
                            let s_m = spins[j - 3];
                            // Lagrange through (s_m, w_m), (s0, w0), (s1, w1) at s2.
                            let l0 = (s2 - s0) * (s2 - s1) / ((s_m - s0) * (s_m - s1));
                            let l1 = (s2 - s_m) * (s2 - s1) / ((s0 - s_m) * (s0 - s1));
                            let l2 = (s2 - s_m) * (s2 - s0) / ((s1 - s_m) * (s1 - s0));
                            let q = l0 * w_m + l1 * w0 + l2 * w1;
                            (q, (q - lin).abs())
                        } else {
                            (lin, (w1 - w0).abs())
                        };
                        let g = if quad.is_finite() && quad > 0.0 {
                            quad
                        } else {
                            w1
                        };
                        (g, 2.0 * spread / g.max(f64::MIN_POSITIVE) + 1e-12)
                    })
                    .unzip()
            } else {
                prev.iter().map(|a| (a.omega_rad_s, 1e-3)).unzip()
            };
            spectrum.refine(&guess, &width, &mut stats)?
        };
        rows.push(row);
        progress(1);
    }
    Ok((rows, stats))
}

/// Sweeps `spins` and returns the first `modes` frequencies at each, with veerings and
/// crossings; `progress` is called with the number of spins just finished.
pub fn sweep_with_progress(
    model: &Model,
    spins: &[f64],
    modes: usize,
    options: SweepOptions,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<CampbellDiagram, CampbellError> {
    if modes == 0 {
        return Err(CampbellError::InvalidModeCount { value: 0 });
    }
    if let Some(&bad) = spins.iter().find(|s| !s.is_finite()) {
        return Err(CampbellError::InvalidSpin { value: bad });
    }
    let entries = spins.len().saturating_mul(modes);
    if entries > MAX_SWEEP_ENTRIES {
        return Err(CampbellError::TooLarge {
            spins: spins.len(),
            modes,
            limit: MAX_SWEEP_ENTRIES,
        });
    }
    let (frequencies, stats) = if spins.len() >= options.parallel_threshold {
        let threads = rayon::current_num_threads().max(1);
        let block = options.block.min(spins.len().div_ceil(threads)).max(2);
        let parts: Result<Vec<_>, _> = spins
            .par_chunks(block)
            .map(|chunk| block_sweep(model, chunk, modes, progress))
            .collect();
        let mut rows = Vec::with_capacity(spins.len());
        let mut stats = SearchStats::default();
        for (r, s) in parts? {
            rows.extend(r);
            stats.evaluations += s.evaluations;
            stats.fallbacks += s.fallbacks;
        }
        (rows, stats)
    } else {
        block_sweep(model, spins, modes, progress)?
    };
    let events = branch_events(spins, &frequencies);
    Ok(CampbellDiagram {
        spin_rad_s: spins.to_vec(),
        frequencies,
        events,
        evaluations: stats.evaluations,
        fallbacks: stats.fallbacks,
    })
}

/// [`sweep_with_progress`] without progress reporting.
///
/// ```
/// use gyrobeam_campbell::{sweep, SpinSpec, SweepOptions};
/// use gyrobeam_pde::Model;
/// let spins = SpinSpec::parse("0:1000:11").unwrap();
/// let d = sweep(&Model::thesis(), spins.values(), 4, SweepOptions::default()).unwrap();
/// assert_eq!(d.frequency_hz()[0][0], 0.0); // mode 1 starts at 0 Hz
/// assert!(d.frequency_hz()[10][0] > 0.17); // and rises with spin (0.174 Hz at 1000 rad/s)
/// ```
pub fn sweep(
    model: &Model,
    spins: &[f64],
    modes: usize,
    options: SweepOptions,
) -> Result<CampbellDiagram, CampbellError> {
    sweep_with_progress(model, spins, modes, options, &|_| {})
}

/// The veerings of tracked branches: `freq_hz[j][k]` is branch `k + 1` at `spins[j]`, every
/// row at least `modes` long. A veering is a strict local minimum in spin of the gap
/// $f_{k+1} - f_k$ whose relative gap $(f_{k+1} - f_k)/f_{k+1}$ lies in $(0,$
/// [`VEERING_GAP`]$)$. For solvers that track branches by shape, which report crossings
/// (identity exchanges) themselves; the events come sorted by spin, then by lower branch,
/// merged with `events`.
pub fn add_veerings(
    events: &mut Vec<BranchEvent>,
    spins: &[f64],
    freq_hz: &[Vec<f64>],
    modes: usize,
) {
    for k in 0..modes.saturating_sub(1) {
        for j in 1..freq_hz.len().saturating_sub(1) {
            let gap = |j: usize| freq_hz[j][k + 1] - freq_hz[j][k];
            let rel = gap(j) / freq_hz[j][k + 1];
            if gap(j) < gap(j - 1) && gap(j) < gap(j + 1) && rel < VEERING_GAP && rel > 0.0 {
                events.push(BranchEvent {
                    kind: EventKind::Veering,
                    lower: k + 1,
                    spin_rad_s: spins[j],
                    gap_hz: gap(j),
                    relative_gap: rel,
                });
            }
        }
    }
    events.sort_by(|a, b| {
        a.spin_rad_s
            .total_cmp(&b.spin_rad_s)
            .then(a.lower.cmp(&b.lower))
    });
}

/// The veerings and crossings of a table of branches: `rows[j][k]` is mode `k + 1` at
/// `spins[j]`, every row the same length (the rule of the module docs). Used by [`sweep()`]
/// and by any other solver's Campbell diagram (e.g. a finite-element one), so both report
/// events the same way.
#[allow(clippy::needless_range_loop)] // k and j index two nested grids
pub fn branch_events(spins: &[f64], rows: &[Vec<NaturalFrequency>]) -> Vec<BranchEvent> {
    let mut events = Vec::new();
    let Some(first) = rows.first() else {
        return events;
    };
    let modes = first.len();
    let gap = |j: usize, k: usize| -> (f64, f64) {
        let a = rows[j][k].omega_rad_s;
        let b = rows[j][k + 1].omega_rad_s;
        let g = b - a;
        (g, if b > 0.0 { g / b } else { f64::INFINITY })
    };
    for k in 0..modes.saturating_sub(1) {
        for j in 0..spins.len() {
            let (g, rel) = gap(j, k);
            if rows[j][k].omega_rad_s <= 0.0 {
                continue;
            }
            let crossing = rows[j][k].multiplicity > 1 || rel <= 64.0 * f64::EPSILON;
            let left = if j > 0 {
                gap(j - 1, k).1
            } else {
                f64::INFINITY
            };
            let right = if j + 1 < spins.len() {
                gap(j + 1, k).1
            } else {
                f64::INFINITY
            };
            let local_min =
                rel < left && rel <= right && spins.len() >= 3 && j > 0 && j + 1 < spins.len();
            if crossing || (local_min && rel < VEERING_GAP) {
                events.push(BranchEvent {
                    kind: if crossing {
                        EventKind::Crossing
                    } else {
                        EventKind::Veering
                    },
                    lower: k + 1,
                    spin_rad_s: spins[j],
                    gap_hz: g / (2.0 * std::f64::consts::PI),
                    relative_gap: rel,
                });
            }
        }
    }
    events
}
