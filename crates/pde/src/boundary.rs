//! The tip boundary matrix of eq. (5.61) and the tip dynamic stiffness.
//!
//! Both are direct transcriptions of the boundary conditions (eq. 5.59); they exist for
//! readers who want to match code to the thesis and as an independent check of the
//! closed-form determinant in [`crate::Characteristic`] (for $\beta_1 L \lesssim 30$,
//! beyond which the raw hyperbolic entries swamp the trigonometric ones).

use nalgebra::Matrix3;
use num_complex::Complex64;

use crate::Model;

/// The quantities both matrices are built from, at one frequency and spin.
struct TipTerms {
    beta: f64,
    beta2: f64,
    y: f64,
    s: f64,
    c: f64,
    sh: f64,
    ch: f64,
    ei: f64,
    gj: f64,
    mr: f64,
    it: f64,
    /// $\omega I_S \Omega$.
    g: f64,
    w2: f64,
}

impl TipTerms {
    fn new(model: &Model, spin_rad_s: f64, w: f64) -> Self {
        let b = &model.beam;
        let beta = (b.mass_per_length_kg_m * w * w / b.ei_in_plane_n_m2).powf(0.25);
        let beta2 = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
        let x = beta * b.length_m;
        let (s, c) = x.sin_cos();
        TipTerms {
            beta,
            beta2,
            y: beta2 * b.length_m,
            s,
            c,
            sh: x.sinh(),
            ch: x.cosh(),
            ei: b.ei_in_plane_n_m2,
            gj: b.gj_n_m2,
            mr: model.rotor.mass_kg,
            it: model.rotor.transverse_inertia_kg_m2,
            g: w * model.rotor.spin_inertia_kg_m2 * spin_rad_s,
            w2: w * w,
        }
    }
}

/// The $3\times3$ complex matrix of the tip conditions in the unknowns $(A, B, C)$ of
/// $f = A(\sin\beta_1 z + \sinh\beta_1 z) + B(\cos\beta_1 z + \cosh\beta_1 z)$,
/// $h = C\cos\beta_2 z$ (eqs. 5.59-5.61). Rows: tip moment, tip shear, tip torque:
///
/// $$\begin{pmatrix}
/// EI\beta^2(sh - s) - \omega^2 I_T\beta(c + ch) & EI\beta^2(ch - c) - \omega^2 I_T\beta(sh - s) & i\omega I_S\Omega\cos y\\
/// EI\beta^3(ch - c) + \omega^2 M_R(s + sh) & EI\beta^3(s + sh) + \omega^2 M_R(c + ch) & 0\\
/// -i\omega I_S\Omega\beta(c + ch) & -i\omega I_S\Omega\beta(sh - s) & -GJ\beta_2\sin y - \omega^2 I_T\cos y
/// \end{pmatrix}$$
///
/// Its determinant is $2\beta_1\Delta(\omega)$ (see [`crate::characteristic`]).
pub fn boundary_matrix(model: &Model, spin_rad_s: f64, omega_rad_s: f64) -> Matrix3<Complex64> {
    let TipTerms {
        beta,
        beta2,
        y,
        s,
        c,
        sh,
        ch,
        ei,
        gj,
        mr,
        it,
        g,
        w2,
    } = TipTerms::new(model, spin_rad_s, omega_rad_s);
    let re = |v: f64| Complex64::new(v, 0.0);
    let im = |v: f64| Complex64::new(0.0, v);
    Matrix3::new(
        re(ei * beta * beta * (sh - s) - w2 * it * beta * (c + ch)),
        re(ei * beta * beta * (ch - c) - w2 * it * beta * (sh - s)),
        im(g * y.cos()),
        re(ei * beta.powi(3) * (ch - c) + w2 * mr * (s + sh)),
        re(ei * beta.powi(3) * (s + sh) + w2 * mr * (c + ch)),
        re(0.0),
        im(-g * beta * (c + ch)),
        im(-g * beta * (sh - s)),
        re(-gj * beta2 * y.sin() - w2 * it * y.cos()),
    )
}

/// The Hermitian tip dynamic stiffness $H(\omega)$ in the tip coordinates
/// $q = (f(L), f'(L), h(L))$: the beam condensed onto its tip (free end at $z=0$) plus the
/// rotor's $-\omega^2 M_R$, $-\omega^2 I_T$ and gyroscopic $\pm i\omega I_S\Omega$ terms.
///
/// $H q = 0$ is the set of tip conditions, and $q^* H q$ equals
/// $\int_0^L (EI|f''|^2 + GJ|h'|^2 - \omega^2 m|f|^2 - \omega^2 I_P|h|^2)\,dz$ plus the rotor's
/// terms, which is why its inertia gives the Wittrick-Williams count. With
/// $d = 1 + c\,ch$:
///
/// $$D_{11} = -EI\beta^3\frac{s\,ch + c\,sh}{d},\quad D_{12} = EI\beta^2\frac{s\,sh}{d},\quad
/// D_{22} = -EI\beta\frac{s\,ch - c\,sh}{d},\quad D_{33} = -GJ\beta_2\tan y.$$
///
/// It has poles at the clamped-tip frequencies ($d = 0$, $\cos y = 0$).
pub fn dynamic_stiffness(model: &Model, spin_rad_s: f64, omega_rad_s: f64) -> Matrix3<Complex64> {
    let TipTerms {
        beta,
        beta2,
        y,
        s,
        c,
        sh,
        ch,
        ei,
        gj,
        mr,
        it,
        g,
        w2,
    } = TipTerms::new(model, spin_rad_s, omega_rad_s);
    let d = 1.0 + c * ch;
    let d11 = -ei * beta.powi(3) * (s * ch + c * sh) / d - w2 * mr;
    let d12 = ei * beta * beta * s * sh / d;
    let d22 = -ei * beta * (s * ch - c * sh) / d - w2 * it;
    let d33 = -gj * beta2 * y.tan() - w2 * it;
    let re = |v: f64| Complex64::new(v, 0.0);
    Matrix3::new(
        re(d11),
        re(d12),
        re(0.0),
        re(d12),
        re(d22),
        Complex64::new(0.0, g),
        re(0.0),
        Complex64::new(0.0, -g),
        re(d33),
    )
}
