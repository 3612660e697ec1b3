//! The section 2.4 example: two uniform rigid bars joined by a hinge (Figures 2.1, 2.2).
//!
//! Body one: length $l$, mass per length $m$, along $x(\cos\alpha, \sin\alpha)$ from the
//! hinge. Body two: length $l/\sqrt2$, mass per length $2m$, along $-\hat b_1$ (eq. 2.24).
//! Axes $\hat b$ are fixed in body two with the origin at the hinge. In units of $ml^3$
//! (and $l$ for lengths) the quantities used below are, derived here:
//!
//! * second moments about the hinge $J_1 = 1/3$, $J_2 = 2(1/\sqrt2)^3/3 = 1/(3\sqrt2)$;
//! * first moments $\tfrac12\hat e(\alpha)$ and $-\tfrac12\hat b_1$ (equal and opposite,
//!   so the undeformed centre of mass is at the hinge, as the thesis says);
//! * total mass $\mathcal M = (1+\sqrt2)\,ml$, hence the hinge relative to the centre of
//!   mass is $R = \kappa\,l\,\bigl((1-\cos\alpha)\hat b_1 - \sin\alpha\,\hat b_2\bigr)$ with
//!   $\kappa = 1/(2(1+\sqrt2)) = 0.2071$. **The thesis' eq. 2.25 has $\kappa = 1/4$**,
//!   which would need $\mathcal M = 2ml$; with $\mathcal M = (1+\sqrt2)ml$ it violates the
//!   centre-of-mass condition 2.23 (checked in the tests);
//! * Tisserand Pfaffian (eq. 2.30 re-derived):
//!   $(J_1 - \tfrac\kappa2 + \tfrac\kappa2\cos\alpha)\,\dot\alpha -
//!   (J_1 + J_2 - \kappa + \kappa\cos\alpha)\,\dot\beta = 0$, i.e.
//!   $(0.2298 + 0.1036\cos\alpha)\dot\alpha - (0.3619 + 0.2071\cos\alpha)\dot\beta = 0$.
//!   The printed $(0.2342 + 0.0991\cos\alpha)\dot\alpha - (0.3333 + 0.1982\cos\alpha)\dot\beta$
//!   gives $\dot\beta/\dot\alpha = 0.627$ at $\alpha = 0$, contradicting its own eq. 2.31;
//! * its integral $\beta_T = \tfrac\alpha2 + \frac{J_1 - J_2}{\sqrt{(c-\kappa)(c+\kappa)}}
//!   \arctan\Bigl(\sqrt{\tfrac{c-\kappa}{c+\kappa}}\tan\tfrac\alpha2\Bigr)$,
//!   $c = J_1+J_2-\kappa$;
//! * Buckens (eq. 2.35 integrated): $\sin(\alpha-\beta) = \tfrac1{\sqrt2}\sin\beta$, i.e.
//!   $\tan\beta_B = \sin\alpha/(\cos\alpha + 1/\sqrt2)$ (agrees with the printed 2.35);
//! * principal axes: $\beta_P = \tfrac12\operatorname{atan2}(2J_{12}, J_{11}-J_{22})$ with
//!   $J_{11} = J_1\cos^2\alpha + J_2 - \tfrac\kappa2(1-\cos\alpha)^2$,
//!   $J_{22} = (J_1 - \tfrac\kappa2)\sin^2\alpha$,
//!   $J_{12} = J_1\sin\alpha\cos\alpha + \tfrac\kappa2(1-\cos\alpha)\sin\alpha$;
//! * first order, all three: $\beta/\alpha = J_1/(J_1+J_2) = 2-\sqrt2 = 0.585786$.
//!   The thesis prints 0.586 for Tisserand and Buckens (agrees) but 0.476 for the principal
//!   axes (eq. 2.40). That is wrong: its own eq. 2.39 linearises to
//!   $\beta/\alpha = 0.3332/0.5690 = 0.5856$ ([`thesis_eq_2_39_first_order`]), and for any
//!   body whose undeformed stations are collinear the principal-axis and Tisserand frames
//!   agree to first order (see [`crate::principal`]). They differ only at finite $\alpha$.

use serde::Serialize;

use crate::body::{DeformationPath, MassElement, PlanarBody};
use gyrobeam_numerics::gauss_legendre;

/// $\kappa = 1/(2(1+\sqrt2))$: hinge offset from the centre of mass per unit $l$ and
/// unit $(1-\cos\alpha, -\sin\alpha)$.
pub const KAPPA: f64 = 0.207_106_781_186_547_5;

/// The example system with physical size: $l$ and the mass per length $m$ of body one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HingeExample {
    /// Length $l$ of body one \[m\] (body two is $l/\sqrt2$).
    pub length_m: f64,
    /// Mass per length $m$ of body one [kg/m] (body two has $2m$).
    pub mass_per_length_kg_m: f64,
}

/// Gauss points per bar in [`HingeExample::body`]; 2 already integrate the quadratic
/// moments exactly, 4 leave margin.
pub const POINTS_PER_BAR: usize = 4;

impl HingeExample {
    /// The nondimensional example, $l = 1$ m, $m = 1$ kg/m.
    pub fn unit() -> Self {
        HingeExample {
            length_m: 1.0,
            mass_per_length_kg_m: 1.0,
        }
    }

    fn j1(&self) -> f64 {
        1.0 / 3.0
    }
    fn j2(&self) -> f64 {
        1.0 / (3.0 * std::f64::consts::SQRT_2)
    }

    /// The bars as mass elements at Gauss-Legendre points: the first
    /// [`POINTS_PER_BAR`] belong to body one, the rest to body two.
    pub fn body(&self) -> PlanarBody {
        let (x, w) = gauss_legendre(POINTS_PER_BAR);
        let l = self.length_m;
        let m = self.mass_per_length_kg_m;
        let mut el = Vec::new();
        for (len, mpl, dir) in [(l, m, 1.0), (l / std::f64::consts::SQRT_2, 2.0 * m, -1.0)] {
            for (xi, wi) in x.iter().zip(&w) {
                el.push(MassElement {
                    x_m: dir * 0.5 * len * (1.0 + xi),
                    y_m: 0.0,
                    mass_kg: mpl * 0.5 * len * wi,
                });
            }
        }
        PlanarBody { elements: el }
    }

    /// The elements of body two (for the locally attached frame of the thesis).
    pub fn body_two(&self) -> Vec<usize> {
        (POINTS_PER_BAR..2 * POINTS_PER_BAR).collect()
    }

    /// The deformation path $\alpha \in [0, \alpha_{max}]$ (parameter $s = \alpha$).
    pub fn path(&self, alpha_max_rad: f64) -> HingePath {
        let body = self.body();
        HingePath {
            distance_m: body.elements[..POINTS_PER_BAR]
                .iter()
                .map(|e| e.x_m)
                .collect(),
            others: POINTS_PER_BAR,
            alpha_max_rad,
        }
    }

    /// Hinge position relative to the centre of mass, eq. 2.25 re-derived:
    /// $R = \kappa l\,(1-\cos\alpha,\,-\sin\alpha)$ \[m\].
    pub fn hinge_from_centre_m(&self, alpha: f64) -> [f64; 2] {
        let k = KAPPA * self.length_m;
        [k * (1.0 - alpha.cos()), -k * alpha.sin()]
    }

    /// Coefficients $(a(\alpha), I(\alpha))$ of the Tisserand Pfaffian
    /// $a\,\dot\alpha - I\,\dot\beta = 0$ (eq. 2.30) in units of $ml^3$.
    pub fn pfaffian_coefficients(&self, alpha: f64) -> (f64, f64) {
        let k = KAPPA;
        (
            self.j1() - 0.5 * k + 0.5 * k * alpha.cos(),
            self.j1() + self.j2() - k + k * alpha.cos(),
        )
    }

    /// First-order $\beta/\alpha = J_1/(J_1+J_2) = 2-\sqrt2$ (Tisserand, Buckens and
    /// principal axes alike).
    pub fn first_order_closed_form(&self) -> f64 {
        self.j1() / (self.j1() + self.j2())
    }

    /// Closed-form Tisserand angle, the integral of eq. 2.30 (re-derived), $|\alpha| < \pi$.
    pub fn tisserand_closed_form(&self, alpha: f64) -> f64 {
        let c = self.j1() + self.j2() - KAPPA;
        let (lo, hi) = (c - KAPPA, c + KAPPA);
        0.5 * alpha
            + (self.j1() - self.j2()) / (lo * hi).sqrt()
                * ((lo / hi).sqrt() * (0.5 * alpha).tan()).atan()
    }

    /// Closed-form Buckens angle, $\tan\beta = \sin\alpha/(\cos\alpha + J_2/J_1)$.
    pub fn buckens_closed_form(&self, alpha: f64) -> f64 {
        alpha.sin().atan2(alpha.cos() + self.j2() / self.j1())
    }

    /// Closed-form principal-axis angle (see the module docs).
    pub fn principal_closed_form(&self, alpha: f64) -> f64 {
        let (c, s, k) = (alpha.cos(), alpha.sin(), 0.5 * KAPPA);
        let j1 = self.j1();
        let xx = j1 * c * c + self.j2() - k * (1.0 - c) * (1.0 - c);
        let yy = (j1 - k) * s * s;
        let xy = j1 * s * c + k * (1.0 - c) * s;
        0.5 * (2.0 * xy).atan2(xx - yy)
    }
}

/// The thesis' printed eq. 2.39, $-0.1367\sin\beta\cos\beta + 0.0991\sin(\alpha-2\beta)
/// + 0.2341\sin(\alpha-\beta)\cos(\alpha-\beta)$, as a residual.
pub fn thesis_eq_2_39(alpha: f64, beta: f64) -> f64 {
    -0.1367 * beta.sin() * beta.cos()
        + 0.0991 * (alpha - 2.0 * beta).sin()
        + 0.2341 * (alpha - beta).sin() * (alpha - beta).cos()
}

/// $\beta/\alpha$ implied by the thesis' own eq. 2.39 at small angles:
/// $(0.0991 + 0.2341)/(0.1367 + 2\cdot0.0991 + 0.2341) = 0.5856$ (not its 0.476).
pub fn thesis_eq_2_39_first_order() -> f64 {
    (0.0991 + 0.2341) / (0.1367 + 2.0 * 0.0991 + 0.2341)
}

/// $\dot\beta/\dot\alpha$ implied by the thesis' printed eq. 2.30 at $\alpha$:
/// $(0.2342 + 0.0991\cos\alpha)/(0.3333 + 0.1982\cos\alpha)$; 0.627 at $\alpha = 0$.
pub fn thesis_eq_2_30_rate(alpha: f64) -> f64 {
    (0.2342 + 0.0991 * alpha.cos()) / (0.3333 + 0.1982 * alpha.cos())
}

/// The hinge deformation path: body one turns by $\alpha$ about the hinge, body two is
/// fixed in $\hat b$.
#[derive(Debug, Clone, PartialEq)]
pub struct HingePath {
    distance_m: Vec<f64>,
    others: usize,
    alpha_max_rad: f64,
}

impl DeformationPath for HingePath {
    fn end(&self) -> f64 {
        self.alpha_max_rad
    }
    fn displacement(&self, a: f64, out: &mut [[f64; 2]]) {
        for (o, x) in out.iter_mut().zip(&self.distance_m) {
            *o = [x * (a.cos() - 1.0), x * a.sin()];
        }
        for o in out.iter_mut().skip(self.distance_m.len()).take(self.others) {
            *o = [0.0, 0.0];
        }
    }
    fn tangent(&self, a: f64, out: &mut [[f64; 2]]) {
        for (o, x) in out.iter_mut().zip(&self.distance_m) {
            *o = [-x * a.sin(), x * a.cos()];
        }
        for o in out.iter_mut().skip(self.distance_m.len()).take(self.others) {
            *o = [0.0, 0.0];
        }
    }
}
