//! The whirl rule: the sense in which a point travels round its ellipse.
//!
//! A harmonic motion in a plane with axes $(\hat b_2, \hat b_3)$ is
//! $(X, Y) = \mathrm{Re}\,\bigl((a, b)\,e^{i\omega t}\bigr)$ with complex amplitudes $a$, $b$,
//! $\omega > 0$. Its areal rate $X\dot Y - Y\dot X$ averages to
//! $\omega\,\mathrm{Im}(a\bar b)$, so the point travels counter-clockwise seen from
//! $+\hat b_1 = \hat b_2 \times \hat b_3$ ($\hat b_2 \to \hat b_3$) iff
//! $\mathrm{Im}(a\bar b) > 0$. This is the project's convention for whirl: *forward* is
//! counter-clockwise about $+\hat b_1$, the sense of a positive spin. For the rotor-shaft
//! tip the amplitudes are $a = $ the tip twist $\psi(L)$ and $b = -u_1'(L)$; with the
//! continuum's real motion $u_1 = f\cos\omega t$, $\psi = g\sin\omega t$ ($a = -ig(L)$,
//! $b = -f'(L)$) the rule reads: forward iff $f'(L)\,g(L) > 0$.

use num_complex::Complex64;

/// The sense of travel round the ellipse of [`ellipse_sense`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum EllipseSense {
    /// Counter-clockwise about $+\hat b_1$ ($\hat b_2 \to \hat b_3$): forward whirl.
    CounterClockwise,
    /// Clockwise about $+\hat b_1$: backward whirl.
    Clockwise,
    /// The ellipse is a line or a point to rounding:
    /// $|\mathrm{Im}(a\bar b)| \le 10^{-12}\max(|a|, |b|)^2$.
    Degenerate,
}

/// The sense of $(X, Y) = \mathrm{Re}((a, b)e^{i\omega t})$, $\omega > 0$, from the complex
/// amplitudes along $\hat b_2$ (`a`) and $\hat b_3$ (`b`) (module docs).
pub fn ellipse_sense(a: Complex64, b: Complex64) -> EllipseSense {
    let p = (a * b.conj()).im;
    let scale = a.norm().max(b.norm());
    if !p.is_finite() || p.abs() <= 1e-12 * scale * scale {
        EllipseSense::Degenerate
    } else if p > 0.0 {
        EllipseSense::CounterClockwise
    } else {
        EllipseSense::Clockwise
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sense of a sampled orbit: the sign of the shoelace area of one period.
    fn sampled(a: Complex64, b: Complex64) -> f64 {
        let n = 64;
        let pts: Vec<(f64, f64)> = (0..n)
            .map(|k| {
                let e = Complex64::from_polar(1.0, std::f64::consts::TAU * k as f64 / n as f64);
                ((a * e).re, (b * e).re)
            })
            .collect();
        (0..n)
            .map(|k| {
                let (p, q) = (pts[k], pts[(k + 1) % n]);
                p.0 * q.1 - q.0 * p.1
            })
            .sum()
    }

    #[test]
    fn agrees_with_the_sampled_orbit_and_the_real_rule() {
        let i = Complex64::new(0.0, 1.0);
        // (cos wt, sin wt): counter-clockwise.
        assert_eq!(
            ellipse_sense(Complex64::new(1.0, 0.0), -i),
            EllipseSense::CounterClockwise
        );
        for (a, b) in [
            (Complex64::new(0.3, -1.2), Complex64::new(-0.7, 0.4)),
            (Complex64::new(-2.0, 0.1), Complex64::new(0.5, 0.9)),
            (Complex64::new(0.0, 1.0), Complex64::new(3.0, 0.0)),
        ] {
            let s = sampled(a, b);
            let want = if s > 0.0 {
                EllipseSense::CounterClockwise
            } else {
                EllipseSense::Clockwise
            };
            assert_eq!(ellipse_sense(a, b), want, "{a} {b}");
        }
        // The rotor-shaft tip: forward iff f'(L) g(L) > 0.
        for (fp, g) in [(0.4, 2.0), (-0.4, 2.0), (0.4, -2.0), (-1.0, -1.0)] {
            let sense = ellipse_sense(-i * g, Complex64::new(-fp, 0.0));
            let forward = fp * g > 0.0;
            assert_eq!(sense == EllipseSense::CounterClockwise, forward, "{fp} {g}");
        }
        // In phase: a line.
        assert_eq!(
            ellipse_sense(Complex64::new(1.0, 0.0), Complex64::new(2.0, 0.0)),
            EllipseSense::Degenerate
        );
    }
}
