//! Evenly spaced samples.

/// `count` evenly spaced values from `start` to `stop`, both included (the last value is
/// `stop` exactly, not `start + (count - 1) * step`). `count <= 1` gives `[start]`.
///
/// Each value is $x_i = x_0 + (x_1 - x_0)\,i/(n-1)$, formed from the index (no accumulated
/// step), so every sample is within one rounding of the exact grid point. When the span
/// $x_1 - x_0$ overflows (ends near $\pm$`f64::MAX`) the weighted form
/// $x_0(1 - t) + x_1 t$ is used instead, which stays finite.
pub fn linspace(start: f64, stop: f64, count: usize) -> Vec<f64> {
    if count <= 1 {
        return vec![start];
    }
    (0..count)
        .map(|i| {
            if i + 1 == count {
                stop
            } else {
                let t = i as f64 / (count - 1) as f64;
                let span = stop - start;
                if span.is_finite() {
                    start + span * i as f64 / (count - 1) as f64
                } else {
                    start * (1.0 - t) + stop * t
                }
            }
        })
        .collect()
}
