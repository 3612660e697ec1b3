//! Continuous tracking of an angle that a formula only gives modulo a period.

use crate::FramesError;

/// Evaluates `angle(s)` (known modulo `period`) at each of `at`, unwrapped continuously
/// from $s = 0$ by stepping through `substeps` intermediate points between sorted targets,
/// and reported relative to its value at $s = 0$.
pub fn tracked(
    angle: &dyn Fn(f64) -> Result<f64, FramesError>,
    at: &[f64],
    period: f64,
    substeps: usize,
) -> Result<Vec<f64>, FramesError> {
    let mut order: Vec<usize> = (0..at.len()).collect();
    order.sort_by(|&i, &j| at[i].total_cmp(&at[j]));
    let start = angle(0.0)?;
    let mut prev_s = 0.0;
    let mut prev = start;
    let mut out = vec![0.0; at.len()];
    for i in order {
        let target = at[i];
        for k in 1..=substeps {
            let s = prev_s + (target - prev_s) * k as f64 / substeps as f64;
            let raw = angle(s)?;
            prev = raw + period * ((prev - raw) / period).round();
        }
        prev_s = target;
        out[i] = prev - start;
    }
    Ok(out)
}
