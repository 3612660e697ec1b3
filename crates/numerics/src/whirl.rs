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

/// The sense of a point moving as $\mathrm{Re}(\hat p\,e^{i\omega t})$ in space,
/// $\omega > 0$, seen from the tip of `axis` (any nonzero length): [`ellipse_sense`] of
/// the motion projected on the plane normal to the axis, in axes $(\hat e_2, \hat e_3)$
/// with $\hat e_2 \times \hat e_3 = \hat a$. The sign it tests is that of
/// $-\hat a\cdot(\mathrm{Re}\,\hat p \times \mathrm{Im}\,\hat p)$. A zero or
/// non-finite axis gives [`EllipseSense::Degenerate`].
pub fn orbit_sense(p: [Complex64; 3], axis: [f64; 3]) -> EllipseSense {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    if !(n.is_finite() && n > 0.0) {
        return EllipseSense::Degenerate;
    }
    let a = axis.map(|x| x / n);
    // e2: the unit vector along the coordinate axis least aligned with a, made normal to a.
    let k = (0..3)
        .min_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
        .unwrap_or(0);
    let mut e2 = [0.0; 3];
    e2[k] = 1.0;
    let d = a[k];
    e2 = [e2[0] - d * a[0], e2[1] - d * a[1], e2[2] - d * a[2]];
    let m = (e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]).sqrt();
    e2 = e2.map(|x| x / m);
    let e3 = [
        a[1] * e2[2] - a[2] * e2[1],
        a[2] * e2[0] - a[0] * e2[2],
        a[0] * e2[1] - a[1] * e2[0],
    ];
    let dot = |e: [f64; 3]| p[0] * e[0] + p[1] * e[1] + p[2] * e[2];
    ellipse_sense(dot(e2), dot(e3))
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

    #[test]
    fn orbit_sense_is_the_plane_rule_about_any_axis() {
        let i = Complex64::new(0.0, 1.0);
        let one = Complex64::new(1.0, 0.0);
        let zero = Complex64::new(0.0, 0.0);
        // (cos wt, sin wt, 0): counter-clockwise about +z, clockwise about -z.
        let p = [one, -i, zero];
        assert_eq!(
            orbit_sense(p, [0.0, 0.0, 1.0]),
            EllipseSense::CounterClockwise
        );
        assert_eq!(orbit_sense(p, [0.0, 0.0, -2.0]), EllipseSense::Clockwise);
        // The same circle about +x in the (y, z) plane: ellipse_sense directly.
        for (a, b) in [
            (Complex64::new(0.3, -1.2), Complex64::new(-0.7, 0.4)),
            (Complex64::new(-2.0, 0.1), Complex64::new(0.5, 0.9)),
        ] {
            assert_eq!(
                orbit_sense([zero, a, b], [3.0, 0.0, 0.0]),
                ellipse_sense(a, b)
            );
        }
        // A tilted axis: the sign of -a.(Re p x Im p).
        let axis = [0.6, -0.48, 0.64];
        for p in [
            [
                Complex64::new(0.2, 0.9),
                Complex64::new(-0.4, 0.1),
                Complex64::new(1.0, -0.3),
            ],
            [
                Complex64::new(-0.7, 0.2),
                Complex64::new(0.5, 0.5),
                Complex64::new(0.1, -1.1),
            ],
        ] {
            let (re, im) = (p.map(|z| z.re), p.map(|z| z.im));
            let c = [
                re[1] * im[2] - re[2] * im[1],
                re[2] * im[0] - re[0] * im[2],
                re[0] * im[1] - re[1] * im[0],
            ];
            let s = -(axis[0] * c[0] + axis[1] * c[1] + axis[2] * c[2]);
            let want = if s > 0.0 {
                EllipseSense::CounterClockwise
            } else {
                EllipseSense::Clockwise
            };
            assert_eq!(orbit_sense(p, axis), want);
        }
        // Motion along the axis only, or a zero axis: degenerate.
        assert_eq!(
            orbit_sense([zero, zero, one], [0.0, 0.0, 1.0]),
            EllipseSense::Degenerate
        );
        assert_eq!(orbit_sense(p, [0.0; 3]), EllipseSense::Degenerate);
    }
}
