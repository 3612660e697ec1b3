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

/// A rotor's tilt ellipse is no whirl when the rotor tilts less than this fraction of the
/// mode's largest rotation ([`tilt_ellipse`]).
pub const WHIRL_MIN_TILT: f64 = 1e-4;

/// A rotor's tilt ellipse is no whirl (a line) when its minor axis is at most this fraction
/// of the mode's largest rotation ([`tilt_ellipse`]).
pub const WHIRL_MIN_MINOR: f64 = 1e-8;

/// The ellipse a rotor's unit shaft tip travels in a mode, and its whirl sense by the
/// project's one rule ([`tilt_ellipse`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TiltEllipse {
    /// Semi-major axis \[rad\]: the tilt amplitude.
    pub semi_major_rad: f64,
    /// Semi-minor axis \[rad\].
    pub semi_minor_rad: f64,
    /// Sense about the rotor's $+a$ ([`EllipseSense::Degenerate`]: no whirl).
    pub sense: EllipseSense,
}

/// The largest rotation amplitude \[rad\] of a mode: $R = \max_p \lVert\hat\theta_p\rVert$
/// over the complex rotation amplitudes $\hat\theta_p \in \mathbb{C}^3$ of its points
/// (Euclidean norm, $\lVert\hat\theta\rVert^2 = \sum_c|\hat\theta_c|^2$); 0 for none.
pub fn largest_rotation(rotations: impl IntoIterator<Item = [Complex64; 3]>) -> f64 {
    rotations
        .into_iter()
        .map(|t| (t[0].norm_sqr() + t[1].norm_sqr() + t[2].norm_sqr()).sqrt())
        .fold(0.0, f64::max)
}

/// The thresholds of [`tilt_ellipse`] on an ellipse of semi-axes `semi_major_rad` $\ge$
/// `semi_minor_rad` (a rotor's tilt) in a mode whose largest rotation is
/// `largest_rotation_rad`: true when the ellipse has a whirl sense, false when it is no
/// whirl (nothing spins, the rotor hardly tilts, or the ellipse is a line).
pub fn whirls(
    semi_major_rad: f64,
    semi_minor_rad: f64,
    largest_rotation_rad: f64,
    spinning: bool,
) -> bool {
    spinning
        && semi_major_rad > WHIRL_MIN_TILT * largest_rotation_rad
        && semi_minor_rad > WHIRL_MIN_MINOR * largest_rotation_rad
        && semi_minor_rad > 0.0
}

/// The whirl rule for a rotor in a mode of a structure, the one every analysis uses.
///
/// The rotor's node rotates as $\mathrm{Re}(\hat\theta e^{i\omega t})$, $\omega > 0$; its
/// unit shaft tip moves as the tilt $\hat d = \hat\theta\times\hat a$ ($\hat a$ the unit
/// spin axis), an ellipse with semi-axes $d_1 \ge d_2$ (the singular values of
/// $[\mathrm{Re}\,\hat d, \mathrm{Im}\,\hat d]$). The sense is that of
/// [`orbit_sense`]$(\hat\theta, a)$ (the tip turns with $\hat\theta$ about $a$), and it is
/// [`EllipseSense::Degenerate`] (no whirl) when
///
/// * no part of the structure spins (`spinning` false: an undamped mode is then real), or
/// * the rotor hardly tilts: $d_1 \le$ [`WHIRL_MIN_TILT`]$\,R$, $R$ = `largest_rotation_rad`,
///   the mode's largest rotation amplitude over its points ([`largest_rotation`]; radians
///   against radians, so the rule does not depend on how the shape is normalised nor on
///   its translations in metres), or
/// * the ellipse is a line to the shape's precision: $d_2 \le$ [`WHIRL_MIN_MINOR`]$\,R$.
///
/// Both thresholds are ratios of rotations, so a labelled ellipse has $d_2 > 10^{-8}R$, far
/// above the rounding of an eigenvector ($\sim 10^{-12}R$): the label cannot flip with the
/// last digits of a solve, so it is the same on any sweep grid and by any method that
/// resolves the mode, while a genuinely flat ellipse (a slow spin, $d_2/d_1 \sim 10^{-5}$)
/// keeps its sense.
pub fn tilt_ellipse(
    theta: [Complex64; 3],
    axis: [f64; 3],
    largest_rotation_rad: f64,
    spinning: bool,
) -> TiltEllipse {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let a = axis.map(|x| x / n);
    let re = [theta[0].re, theta[1].re, theta[2].re];
    let im = [theta[0].im, theta[1].im, theta[2].im];
    let cross = |u: [f64; 3], v: [f64; 3]| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let dot = |u: [f64; 3], v: [f64; 3]| u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let (dr, di) = (cross(re, a), cross(im, a));
    // Semi-axes of t -> dr cos - di sin: singular values of [dr, di].
    let (p, q, r) = (dot(dr, dr), dot(di, di), dot(dr, di));
    let mean = 0.5 * (p + q);
    let dev = (0.25 * (p - q) * (p - q) + r * r).sqrt();
    let major = (mean + dev).max(0.0).sqrt();
    // The product of the semi-axes is the area |dr x di| (no cancellation, unlike
    // sqrt(mean - dev), which loses the minor axis below ~1e-8 of the major).
    let area = {
        let c = cross(dr, di);
        dot(c, c).sqrt()
    };
    let minor = if major > 0.0 {
        (area / major).min(major)
    } else {
        0.0
    };
    let whirls = n.is_finite() && n > 0.0 && whirls(major, minor, largest_rotation_rad, spinning);
    TiltEllipse {
        semi_major_rad: major,
        semi_minor_rad: minor,
        sense: if whirls {
            orbit_sense(theta, a)
        } else {
            EllipseSense::Degenerate
        },
    }
}
