//! Evenly spaced samples.

/// `count` evenly spaced values from `start` to `stop`, both included (the last value is
/// `stop` exactly, not `start + (count - 1) * step`). `count <= 1` gives `[start]`.
///
/// Each value is $x_i = x_0 + (x_1 - x_0)\,i/(n-1)$, formed from the index (no accumulated
/// step), so every sample is within one rounding of the exact grid point.
pub fn linspace(start: f64, stop: f64, count: usize) -> Vec<f64> {
    if count <= 1 {
        return vec![start];
    }
    (0..count)
        .map(|i| {
            if i + 1 == count {
                stop
            } else {
                start + (stop - start) * i as f64 / (count - 1) as f64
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
}
