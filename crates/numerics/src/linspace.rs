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

#[cfg(test)]
mod tests {
    use super::linspace;

    #[test]
    fn ends_are_exact_and_steps_even() {
        let v = linspace(0.1, 0.7, 7);
        assert_eq!(v.len(), 7);
        assert_eq!(v[0].to_bits(), 0.1f64.to_bits());
        assert_eq!(v[6].to_bits(), 0.7f64.to_bits());
        for w in v.windows(2) {
            assert!((w[1] - w[0] - 0.1).abs() < 1e-15);
        }
        assert_eq!(linspace(3.0, 5.0, 1), vec![3.0]);
        assert_eq!(linspace(3.0, 5.0, 0), vec![3.0]);
        // Descending grids work the same way.
        assert_eq!(linspace(1.0, -1.0, 3), vec![1.0, 0.0, -1.0]);
    }

    #[test]
    fn a_span_beyond_f64_max_stays_finite() {
        // stop - start = 2e308 overflows; the samples are the exact grid -1e308, 0, 1e308.
        assert_eq!(linspace(-1e308, 1e308, 3), vec![-1e308, 0.0, 1e308]);
        let v = linspace(f64::MAX, -f64::MAX, 5);
        assert!(v.iter().all(|x| x.is_finite()));
        assert!(v.windows(2).all(|w| w[1] < w[0]));
    }
}
