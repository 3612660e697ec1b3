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
