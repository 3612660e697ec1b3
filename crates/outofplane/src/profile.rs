//! Spin-rate histories $\Omega(t)$ of the rotor relative to the beam tip.
//!
//! Every history is held as an initial rate plus jumps of the acceleration,
//! $\dot\Omega(t) = \sum_k \Delta a_k\,H(t - t_k)$, i.e. a piecewise-linear spin rate. For
//! that class the modal convolution (eq. 5.38) is evaluated exactly (see
//! [`crate::response`]); a sinusoid or a CSV history is represented by its piecewise-
//! linear interpolant through the samples, and the response is exact for that interpolant.

use serde::Serialize;

use crate::OutOfPlaneError;

/// A piecewise-linear spin-rate history.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpinProfile {
    /// $\Omega(0)$ [rad/s].
    pub initial_rad_s: f64,
    /// Times $t_k$ of acceleration jumps \[s\], increasing, $\ge 0$.
    pub jump_times_s: Vec<f64>,
    /// Jumps $\Delta a_k$ of $\dot\Omega$ [rad/s^2].
    pub jumps_rad_s2: Vec<f64>,
}

fn check(name: &str, v: f64, ok: bool, requirement: &'static str) -> Result<(), OutOfPlaneError> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(OutOfPlaneError::InvalidArgument {
            name: name.to_string(),
            value: v,
            requirement,
        })
    }
}

impl SpinProfile {
    /// A step in acceleration at $t = 0$: $\dot\Omega = a$ for $t > 0$.
    pub fn step(initial_rad_s: f64, accel_rad_s2: f64) -> Result<Self, OutOfPlaneError> {
        check("initial_rad_s", initial_rad_s, true, "finite")?;
        check("accel_rad_s2", accel_rad_s2, true, "finite")?;
        Ok(SpinProfile {
            initial_rad_s,
            jump_times_s: vec![0.0],
            jumps_rad_s2: vec![accel_rad_s2],
        })
    }

    /// Spin-up from $\Omega_0$ to $\Omega_1$ at constant acceleration over `duration_s`.
    pub fn ramp(from_rad_s: f64, to_rad_s: f64, duration_s: f64) -> Result<Self, OutOfPlaneError> {
        check("from_rad_s", from_rad_s, true, "finite")?;
        check("to_rad_s", to_rad_s, true, "finite")?;
        check("duration_s", duration_s, duration_s > 0.0, "finite and > 0")?;
        let change = to_rad_s - from_rad_s;
        check(
            "to_rad_s",
            to_rad_s,
            change.is_finite(),
            "within f64::MAX of from_rad_s",
        )?;
        let a = change / duration_s;
        check(
            "duration_s",
            duration_s,
            a.is_finite(),
            "long enough for a finite acceleration (to - from)/duration",
        )?;
        Ok(SpinProfile {
            initial_rad_s: from_rad_s,
            jump_times_s: vec![0.0, duration_s],
            jumps_rad_s2: vec![a, -a],
        })
    }

    /// Through samples $(t_k, \Omega_k)$, linear between them, constant after the last.
    /// Times must start at 0 and increase strictly.
    pub fn from_samples(samples: &[(f64, f64)]) -> Result<Self, OutOfPlaneError> {
        if samples.len() < 2 {
            return Err(OutOfPlaneError::Csv {
                line: samples.len() + 1,
                message: "need at least two samples (t_s, spin_rad_s)".into(),
            });
        }
        if samples[0].0.abs() > 0.0 || samples[0].0.is_nan() {
            return Err(OutOfPlaneError::Csv {
                line: 1,
                message: format!(
                    "the first time must be 0, got {}",
                    gyrobeam_numerics::compact(samples[0].0)
                ),
            });
        }
        if !samples[0].1.is_finite() {
            return Err(OutOfPlaneError::Csv {
                line: 1,
                message: format!(
                    "the spin must be finite, got {}",
                    gyrobeam_numerics::compact(samples[0].1)
                ),
            });
        }
        let mut times = Vec::new();
        let mut jumps = Vec::new();
        let mut prev_a = 0.0;
        for (k, w) in samples.windows(2).enumerate() {
            let dt = w[1].0 - w[0].0;
            if !(dt.is_finite() && dt > 0.0 && w[1].1.is_finite()) {
                return Err(OutOfPlaneError::Csv {
                    line: k + 2,
                    message: "times must increase strictly and values be finite".into(),
                });
            }
            let a = (w[1].1 - w[0].1) / dt;
            if !(a.is_finite() && (a - prev_a).is_finite()) {
                return Err(OutOfPlaneError::Csv {
                    line: k + 2,
                    message: format!(
                        "the spin acceleration from the previous sample overflows f64 ({a:e} rad/s^2)"
                    ),
                });
            }
            times.push(w[0].0);
            jumps.push(a - prev_a);
            prev_a = a;
        }
        times.push(samples[samples.len() - 1].0);
        jumps.push(-prev_a);
        Ok(SpinProfile {
            initial_rad_s: samples[0].1,
            jump_times_s: times,
            jumps_rad_s2: jumps,
        })
    }

    /// $\Omega(t) = \Omega_m + A\sin(2\pi f t)$ on $[0, t_{end}]$ (then constant), sampled
    /// at `per_period` points per period.
    pub fn sine(
        mean_rad_s: f64,
        amplitude_rad_s: f64,
        frequency_hz: f64,
        t_end_s: f64,
        per_period: usize,
    ) -> Result<Self, OutOfPlaneError> {
        check("mean_rad_s", mean_rad_s, true, "finite")?;
        check("amplitude_rad_s", amplitude_rad_s, true, "finite")?;
        check(
            "frequency_hz",
            frequency_hz,
            frequency_hz > 0.0,
            "finite and > 0",
        )?;
        check("t_end_s", t_end_s, t_end_s > 0.0, "finite and > 0")?;
        let n = ((t_end_s * frequency_hz * per_period as f64).ceil() as usize).clamp(2, 1_000_000);
        let w = std::f64::consts::TAU * frequency_hz;
        let samples: Vec<(f64, f64)> = (0..=n)
            .map(|i| {
                let t = t_end_s * i as f64 / n as f64;
                (t, mean_rad_s + amplitude_rad_s * (w * t).sin())
            })
            .collect();
        Self::from_samples(&samples)
    }

    /// Parses `t_s,spin_rad_s` lines (a header line and `#` comments anywhere are skipped);
    /// error lines are counted from the file's first line.
    pub fn from_csv(text: &str) -> Result<Self, OutOfPlaneError> {
        let mut samples = Vec::new();
        let mut file_lines = Vec::new();
        let mut header_seen = false;
        for (i, line) in text.lines().enumerate() {
            let t = line.trim();
            if t.is_empty() || t.starts_with('#') {
                continue;
            }
            let parts: Vec<&str> = t.split(',').map(str::trim).collect();
            let parsed = (parts.len() == 2)
                .then(|| Some((parts[0].parse::<f64>().ok()?, parts[1].parse::<f64>().ok()?)))
                .flatten();
            match parsed {
                Some(p) => {
                    samples.push(p);
                    file_lines.push(i + 1);
                }
                None if samples.is_empty() && !header_seen => header_seen = true,
                None => {
                    return Err(OutOfPlaneError::Csv {
                        line: i + 1,
                        message: format!("expected `t_s,spin_rad_s`, got {t:?}"),
                    })
                }
            }
        }
        let total = text.lines().count();
        Self::from_samples(&samples).map_err(|e| match e {
            OutOfPlaneError::Csv { line, message } => OutOfPlaneError::Csv {
                line: file_lines.get(line - 1).copied().unwrap_or(total + 1),
                message,
            },
            other => other,
        })
    }

    /// $\dot\Omega(t)$ [rad/s^2] (right-continuous).
    pub fn acceleration(&self, t: f64) -> f64 {
        self.jump_times_s
            .iter()
            .zip(&self.jumps_rad_s2)
            .filter(|(tk, _)| t >= **tk)
            .map(|(_, a)| a)
            .sum()
    }

    /// $\Omega(t)$ [rad/s].
    pub fn rate(&self, t: f64) -> f64 {
        self.initial_rad_s
            + self
                .jump_times_s
                .iter()
                .zip(&self.jumps_rad_s2)
                .map(|(tk, a)| a * (t - tk).max(0.0))
                .sum::<f64>()
    }
}
