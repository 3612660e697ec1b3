//! The located summary of a sweep (module docs of [`crate::jitter`]): the peaks of every
//! curve and the band integral of the RMS.

use super::{band_of, JitterModel, JitterPeak, JitterSummary, JitterSweep};
use crate::peaks::{integrate, locate_peaks, Resonance};

impl JitterModel<'_> {
    /// The located local maxima of every curve of `sweep` (computed by this model): each
    /// harmonic's amplitude (searches seeded from its poles), then the RMS (seeded from
    /// the harmonics' located maxima, where its narrow peaks lie, each with the half-width
    /// of the nearest pole of its harmonic), per output.
    pub fn peaks(&self, sweep: &JitterSweep) -> Vec<Vec<JitterPeak>> {
        let s = &sweep.speed_rad_s;
        let band = band_of(s);
        let poles: Vec<Vec<Resonance>> = (0..self.harmonics.len())
            .map(|i| self.resonances(Some(i)))
            .collect();
        (0..self.outputs)
            .map(|o| {
                let mut out = Vec::new();
                let mut seeds = Vec::new();
                for (i, h) in self.harmonics.iter().enumerate() {
                    let grid: Vec<(f64, f64)> = s
                        .iter()
                        .copied()
                        .zip(sweep.amplitude[o][i].iter().copied())
                        .collect();
                    let amp = |x: f64| self.run(&[x], Some(i)).0[o][i][0];
                    for p in locate_peaks(amp, band, &poles[i], &grid) {
                        let nearest = poles[i]
                            .iter()
                            .min_by(|a, b| {
                                (a.centre - p.x).abs().total_cmp(&(b.centre - p.x).abs())
                            })
                            .map_or(1e-6 * p.x.abs(), |r| r.half_width);
                        seeds.push(Resonance {
                            centre: p.x,
                            half_width: nearest,
                        });
                        out.push(JitterPeak {
                            order: Some(h.order),
                            speed_rad_s: p.x,
                            value: p.value,
                        });
                    }
                }
                let grid: Vec<(f64, f64)> = s
                    .iter()
                    .copied()
                    .zip(sweep.rms[o].iter().copied())
                    .collect();
                let rms = |x: f64| self.run(&[x], None).1[o][0];
                let mut rms_peaks: Vec<JitterPeak> = locate_peaks(rms, band, &seeds, &grid)
                    .into_iter()
                    .map(|p| JitterPeak {
                        order: None,
                        speed_rad_s: p.x,
                        value: p.value,
                    })
                    .collect();
                rms_peaks.append(&mut out);
                rms_peaks
            })
            .collect()
    }

    /// The located worst RMS and the integral RMS over the band of each output (module
    /// docs), with the grid's values beside them.
    pub(super) fn located_summary(&self, sweep: &JitterSweep) -> Vec<JitterSummary> {
        let s = &sweep.speed_rad_s;
        let (a, b) = band_of(s);
        let grid = sweep.grid_summary(None);
        // An output with an unbounded peak has an infinite integral (a double pole); the
        // others are integrated together.
        let finite: Vec<usize> = (0..self.outputs)
            .filter(|&o| sweep.peaks[o].iter().all(|p| p.value.is_finite()))
            .collect();
        let mut mean_square = vec![f64::INFINITY; self.outputs];
        if b > a && !finite.is_empty() {
            // Breakpoints at every located RMS peak of every output, where the narrow features
            // are (a pole that shows no peak adds nothing narrow to the integrand).
            let marks: Vec<f64> = sweep
                .peaks
                .iter()
                .flatten()
                .filter(|p| p.order.is_none())
                .map(|p| p.speed_rad_s)
                .collect();
            let f = |xs: &[f64]| -> Vec<Vec<f64>> {
                let rms = self.evaluate(xs).1;
                finite
                    .iter()
                    .map(|&o| rms[o].iter().map(|v| v * v).collect())
                    .collect()
            };
            let integral = integrate(f, finite.len(), a, b, &marks);
            for (k, &o) in finite.iter().enumerate() {
                mean_square[o] = integral.value[k] / (b - a);
            }
        } else if b <= a {
            for &o in &finite {
                mean_square[o] = grid[o].grid_worst_rms.powi(2);
            }
        }
        grid.into_iter()
            .enumerate()
            .map(|(o, g)| {
                // Candidates: the band's ends (grid points) and the located RMS maxima.
                let ends = [(a, rms_at(sweep, o, a)), (b, rms_at(sweep, o, b))];
                let located = sweep.peaks[o]
                    .iter()
                    .filter(|p| p.order.is_none())
                    .map(|p| (p.speed_rad_s, p.value));
                let worst = ends.into_iter().chain(located).fold(
                    (g.grid_worst_speed_rad_s, f64::NEG_INFINITY),
                    |w, c| {
                        if c.1 > w.1 {
                            c
                        } else {
                            w
                        }
                    },
                );
                JitterSummary {
                    worst_speed_rad_s: worst.0,
                    worst_rms: worst.1,
                    rms_over_speeds: mean_square[o].sqrt(),
                    ..g
                }
            })
            .collect()
    }
}

/// The grid RMS of output `o` at the grid speed `x`.
fn rms_at(sweep: &JitterSweep, o: usize, x: f64) -> f64 {
    let k = sweep
        .speed_rad_s
        .iter()
        .position(|v| v.to_bits() == x.to_bits())
        .unwrap_or(0);
    sweep.rms[o][k]
}
