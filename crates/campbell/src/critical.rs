//! Critical speeds: the spins at which a natural frequency equals an excitation order
//! times the spin, $\omega_k(\Omega) = h\,\Omega$ (a crossing of branch $k$ with the
//! excitation line $h$X of the Campbell diagram).
//!
//! The search itself, [`crossings`], is generic over where the branches come from (this
//! crate's closed form, a finite-element model, a tabulated diagram).
//!
//! Each root is bracketed on a grid of [`GRID_INTERVALS`] spins and polished with
//! [`zeroin`](crate::zeroin()) on $g(\Omega) = \omega_k(\Omega) - h\Omega$, every
//! evaluation a guaranteed-count root search ([`crate::natural_frequencies`]). A branch
//! varies much more slowly with spin than $h\Omega$ does for the example's orders
//! ($|d\omega_k/d\Omega| < 0.01$ over 0-1000 rad/s: the steepest of the first ten, mode 4,
//! falls by 1 Hz = 6.3 rad/s), so $g$ falls monotonically through at most one zero per
//! branch and order. The nutation branch's zero at rest ($\omega_1(0) = 0$) is not
//! a crossing and is not reported.

use gyrobeam_pde::{Model, Whirl};

use crate::error::CampbellError;
use crate::spectrum::natural_frequencies;
use crate::zeroin::zeroin;

/// Grid intervals over the spin range on which crossings are bracketed.
pub const GRID_INTERVALS: usize = 64;

/// A critical speed: branch `mode` meets the excitation line `order` X.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalSpeed {
    /// Excitation order $h$ (1 for 1X, synchronous).
    pub order: f64,
    /// Mode number of the branch, 1-based (1 = nutation).
    pub mode: usize,
    /// Spin at the crossing \[rad/s\].
    pub spin_rad_s: f64,
    /// Natural frequency at the crossing, $h\Omega/2\pi$ \[Hz\].
    pub frequency_hz: f64,
    /// Whirl of the mode at the crossing.
    pub whirl: Whirl,
}

/// The crossings of the first `modes` closed-form branches with the excitation lines
/// `orders` over `spin_range` = (lowest, highest) spin \[rad/s\], ordered by order, then
/// spin.
pub fn critical_speeds(
    model: &Model,
    orders: &[f64],
    modes: usize,
    spin_range: (f64, f64),
) -> Result<Vec<CriticalSpeed>, CampbellError> {
    let (lo, hi) = spin_range;
    for v in [lo, hi] {
        if !v.is_finite() {
            return Err(CampbellError::InvalidSpin { value: v });
        }
    }
    if modes == 0 {
        return Err(CampbellError::InvalidModeCount { value: 0 });
    }
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    let grid: Vec<f64> = (0..=GRID_INTERVALS)
        .map(|i| lo + (hi - lo) * i as f64 / GRID_INTERVALS as f64)
        .collect();
    let omegas: Vec<Vec<f64>> = grid
        .iter()
        .map(|&s| {
            natural_frequencies(model, s, modes)
                .map(|v| v.iter().map(|f| f.omega_rad_s).collect::<Vec<f64>>())
        })
        .collect::<Result<_, _>>()?;
    let found = crossings(
        &grid,
        &omegas,
        orders,
        modes,
        ExcitationLine::Signed,
        1e-13,
        |s, k| natural_frequencies(model, s, k + 1).map(|v| Some(v[k].omega_rad_s)),
    )?;
    let mut out = found
        .into_iter()
        .map(|c| {
            let f = natural_frequencies(model, c.spin_rad_s, c.mode)?;
            Ok(CriticalSpeed {
                order: c.order,
                mode: c.mode,
                spin_rad_s: c.spin_rad_s,
                frequency_hz: c.order * c.spin_rad_s / std::f64::consts::TAU,
                whirl: f[c.mode - 1].whirl,
            })
        })
        .collect::<Result<Vec<_>, CampbellError>>()?;
    out.sort_by(|a, b| {
        a.order
            .total_cmp(&b.order)
            .then(a.spin_rad_s.total_cmp(&b.spin_rad_s))
    });
    Ok(out)
}

/// How the excitation line of order $h$ depends on the spin.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ExcitationLine {
    /// $\omega = h\,\Omega$ (signed spin: a negative spin meets no positive frequency).
    Signed,
    /// $\omega = h\,|\Omega|$ (the line mirrored to negative spins).
    Magnitude,
}

impl ExcitationLine {
    /// The line's frequency at `spin_rad_s` for order `order` \[rad/s\].
    pub fn omega_rad_s(self, order: f64, spin_rad_s: f64) -> f64 {
        match self {
            Self::Signed => order * spin_rad_s,
            Self::Magnitude => order * spin_rad_s.abs(),
        }
    }
}

/// A crossing of branch `mode` with the excitation line `order` found by [`crossings`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// Excitation order $h$.
    pub order: f64,
    /// Mode number of the branch, 1-based.
    pub mode: usize,
    /// Spin at the crossing \[rad/s\].
    pub spin_rad_s: f64,
    /// Whether [`zeroin`](crate::zeroin()) met the tolerance (a grid zero always has).
    pub converged: bool,
}

/// The crossings of branches with excitation lines, bracketed on a spin grid and polished
/// with [`zeroin`](crate::zeroin()) on $g(\Omega) = \omega_k(\Omega) - h\Omega$ (or
/// $h|\Omega|$, per `line`).
///
/// `grid` holds the ascending spins \[rad/s\] and `samples[i]` the listed branch frequencies
/// \[rad/s\] at `grid[i]` (a row may be shorter than `modes`: a missing branch is skipped
/// there). `branch(Ω, k)` evaluates branch `k` (0-based) at any spin while polishing
/// (`None`: not available). A bracket is a strict sign change of $g$ between neighbours;
/// a grid point where $g = 0$ exactly is a crossing in itself, except at zero spin (the
/// nutation branch meets every line there trivially). The result runs order by order,
/// mode by mode, then along the grid; a bracket the polish cannot close (non-finite
/// values) is dropped.
pub fn crossings<E, F>(
    grid: &[f64],
    samples: &[Vec<f64>],
    orders: &[f64],
    modes: usize,
    line: ExcitationLine,
    rtol: f64,
    mut branch: F,
) -> Result<Vec<Crossing>, E>
where
    F: FnMut(f64, usize) -> Result<Option<f64>, E>,
{
    let mut out = Vec::new();
    for &h in orders {
        for k in 0..modes {
            let g = |i: usize| {
                samples
                    .get(i)
                    .and_then(|row| row.get(k))
                    .map(|w| w - line.omega_rad_s(h, grid[i]))
            };
            for i in 0..grid.len() {
                let Some(ga) = g(i) else { continue };
                if ga == 0.0 && grid[i] != 0.0 {
                    out.push(Crossing {
                        order: h,
                        mode: k + 1,
                        spin_rad_s: grid[i],
                        converged: true,
                    });
                }
                let Some(gb) = (i + 1 < grid.len()).then(|| g(i + 1)).flatten() else {
                    continue;
                };
                if !((ga > 0.0 && gb < 0.0) || (ga < 0.0 && gb > 0.0)) {
                    continue;
                }
                let mut failure = None;
                let root = zeroin(
                    |s| match branch(s, k) {
                        Ok(w) => w.map_or(f64::NAN, |w| w - line.omega_rad_s(h, s)),
                        Err(e) => {
                            failure = Some(e);
                            f64::NAN
                        }
                    },
                    grid[i],
                    ga,
                    grid[i + 1],
                    gb,
                    rtol,
                    200,
                );
                if let Some(e) = failure {
                    return Err(e);
                }
                if let Some(r) = root {
                    out.push(Crossing {
                        order: h,
                        mode: k + 1,
                        spin_rad_s: r.x,
                        converged: r.converged,
                    });
                }
            }
        }
    }
    Ok(out)
}
