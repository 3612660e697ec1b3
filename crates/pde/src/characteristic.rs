//! The characteristic function of the coupled bending-torsion problem (thesis eq. 5.63,
//! re-derived) and its Wittrick-Williams root count.
//!
//! # Derivation
//!
//! With $u_1 = f(z)e^{i\omega t}$, $\psi = h(z)e^{i\omega t}$ the field equations (5.40) give
//! $f'''' = \beta_1^4 f$, $h'' = -\beta_2^2 h$ with $\beta_1^4 = m\omega^2/EI_1$,
//! $\beta_2^2 = I_P\omega^2/GJ$ (eq. 5.62). The free end $f''(0) = f'''(0) = h'(0) = 0$ leaves
//! (eq. 5.60) $f = A(\sin\beta_1 z + \sinh\beta_1 z) + B(\cos\beta_1 z + \cosh\beta_1 z)$ and
//! $h = C\cos\beta_2 z$. The tip conditions (eq. 5.59, with $\Omega$ the spin rate) are
//!
//! $$EI_1 f''(L) - \omega^2 I_T f'(L) + i\omega I_S\Omega\, h(L) = 0,\quad
//!   EI_1 f'''(L) + \omega^2 M_R f(L) = 0,\quad
//!   GJ h'(L) - \omega^2 I_T h(L) - i\omega I_S \Omega f'(L) = 0.$$
//!
//! Their $3\times3$ matrix in $(A, B, C)$ is [`crate::boundary_matrix`] (eq. 5.61). With
//! $x = \beta_1 L$, $y = \beta_2 L$, $c, s = \cos x, \sin x$, $ch, sh = \cosh x, \sinh x$,
//! expanding along the torsion column gives $\det = 2\beta_1\,\Delta(\omega)$ where
//!
//! $$\Delta = \mathcal B\,\mathcal T - (\omega I_S\Omega)^2 \cos y\;\mathcal Q,$$
//!
//! $$\mathcal B = EI_1\, m\omega^2 (1 - c\,ch) + EI_1\beta_1^3\omega^2 I_T (s\,ch + c\,sh) +
//!   EI_1\beta_1\omega^2 M_R (s\,ch - c\,sh) + \omega^4 M_R I_T (1 + c\,ch),$$
//!
//! $$\mathcal Q = EI_1\beta_1^3 (s\,ch + c\,sh) + \omega^2 M_R (1 + c\,ch),\qquad
//!   \mathcal T = GJ\beta_2 \sin y + \omega^2 I_T \cos y.$$
//!
//! $\mathcal B = 0$ is the frequency equation of a free beam with tip mass and rotary inertia,
//! $\mathcal T = 0$ that of a free shaft with tip inertia, $\tan y = -I_T\omega/\sqrt{I_P GJ}$;
//! the spin couples them through the last term, which depends on $\Omega^2$ only, so the
//! frequencies are even in the spin. The thesis' printed eq. (5.63) equals
//! $-(\beta_1/\omega^3)\Delta$ except that its trigonometric combinations are garbled
//! ($\cos(\sin+\sinh)$ for $s\,ch + c\,sh$, and $\cos^2 + c\,ch - s\,sh$ for $1 + c\,ch$).
//!
//! # Numerics
//!
//! With $\omega^2 = EI_1 x^4/(mL^4)$ every term of $\mathcal B$ carries $EI_1\omega^2x^4$, of
//! $\mathcal Q$ $EI_1x^4$ and of $\mathcal T$ $\omega^2$, so
//!
//! $$\Delta = EI_1\,\omega^4 x^4 \cosh x\; F,\qquad
//!   F = \hat{\mathcal B}\,\hat{\mathcal T} - (I_S\Omega/\omega)^2\cos y\;\hat{\mathcal Q},$$
//! $$\hat{\mathcal B} = m S_1 + \frac{I_T}{L^3} S_3 + \frac{M_R}{L} S_2 + \frac{M_R I_T}{mL^4} S_d,\quad
//!   \hat{\mathcal Q} = \frac{S_3}{L^3} + \frac{M_R}{mL^4} S_d,\quad
//!   \hat{\mathcal T} = I_P L\,\frac{\sin y}{y} + I_T\cos y,$$
//!
//! with $S_1 = (1 - c\,ch)/(x^4 ch)$, $S_2 = (s\,ch - c\,sh)/(x^3 ch)$,
//! $S_3 = (s\,ch + c\,sh)/(x\,ch)$, $S_d = (1 + c\,ch)/ch$
//! ([`crate::functions::ScaledBeamFunctions`]). [`Characteristic::evaluate`] returns $F$.
//! It is bounded for every mode number (no $\cosh$ overflow), needs no power of $\omega$
//! (no underflow: the nutation root at $10^{-300}$ rad/s spin is as accurate as any), and the
//! two combinations that cancel at low frequency are summed from series below $x = 1.5$.
//! The remaining cancellation is the one that defines the root.
//!
//! # Counting roots (Wittrick-Williams)
//!
//! Condensing the beam onto the tip coordinates $q = (f(L), f'(L), h(L))$ gives the
//! dynamic stiffness [`crate::dynamic_stiffness`] $H(\omega) = D(\omega) + R(\omega)$,
//! Hermitian because the gyroscopic term enters as $i\omega I_S\Omega$. For the discretised
//! system $K - \omega^2 M + i\omega G$ every eigenvalue $\mu(\omega)$ crosses zero downward
//! at $\omega > 0$: $d\mu/d\omega = -(\omega^2 v^*Mv + v^*Kv)/\omega < 0$. Hence the number of
//! natural frequencies in $(0, \omega)$ is, by Sylvester's law of inertia on the Schur
//! complement,
//!
//! $$N(\omega) = J_0(\omega) + s\{H(\omega)\} - s\{H(0^+)\},$$
//!
//! where $J_0$ counts the frequencies with the tip clamped (cantilever bending roots of
//! $1 + c\,ch = 0$, one in each interval $((j-1)\pi, j\pi)$, and torsion roots
//! $y = (k - 1/2)\pi$), $s\{\cdot\}$ is the number of negative eigenvalues, and
//! $s\{H(0^+)\} = 2$ (translation plus one of the two gyroscopically paired rigid rotations;
//! at zero spin both rotations are negative and mode 1 sits at 0 Hz). $H$ is tridiagonal, so
//! $s\{H\}$ is the number of negative Sturm pivots $-\mathcal Q/(1 + c\,ch)$,
//! $-\mathcal B/\mathcal Q$ and $-\Delta/(\mathcal B \cos y)$, all formed from the same
//! scaled values as $\Delta$: one evaluation yields the value and the exact count.

use crate::functions::ScaledBeamFunctions;
use crate::{Model, PdeError};

/// The characteristic function of one model at one spin rate, with its constants
/// precomputed.
#[derive(Debug, Clone, Copy)]
pub struct Characteristic {
    /// $(m/EI_1)^{1/4}$, so that $\beta_1 = k_b\sqrt\omega$.
    kb: f64,
    /// $\sqrt{I_P/GJ}$, so that $\beta_2 = k_t\,\omega$.
    kt: f64,
    length: f64,
    /// Coefficients of $\hat{\mathcal B}$: $m$, $I_T/L^3$, $M_R/L$, $M_RI_T/(mL^4)$.
    b_coef: [f64; 4],
    /// Coefficients of $\hat{\mathcal Q}$: $1/L^3$, $M_R/(mL^4)$.
    q_coef: [f64; 2],
    /// $I_P L$ [kg m^2].
    ip_l: f64,
    it: f64,
    /// $EI_1$, the dropped positive factor (for [`Characteristic::delta_unscaled`]).
    ei: f64,
    /// $I_S\Omega$ [kg m^2/s].
    h_spin: f64,
    spin: f64,
}

/// One evaluation of the characteristic function.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Frequency $\omega$ [rad/s].
    pub omega_rad_s: f64,
    /// $\Delta(\omega)/\cosh(\beta_1 L)$ (see the module docs); changes sign at every
    /// simple natural frequency. Units are irrelevant: only its sign and zeros are used.
    pub value: f64,
    /// $N(\omega)$: the number of natural frequencies in $(0, \omega)$, counted with
    /// multiplicity, mode 1 at 0 Hz included when the spin is zero.
    pub count: usize,
}

/// Whirl direction of a mode: the sense in which the rotor-shaft tip travels round its
/// ellipse about the fixed axis $+\hat b_1$. Forward is counter-clockwise seen from
/// $+\hat b_1$ ($\hat b_2 \to \hat b_3$), the sense of a positive spin; so for a negative
/// spin (rotor turning the other way) the labels flip, and a mode whirling with the rotor is
/// labelled backward. The sense relative to the rotor is the label times $\mathrm{sign}\,\Omega$.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Whirl {
    /// The tip travels counter-clockwise about $+\hat b_1$ (with a positive spin).
    Forward,
    /// The tip travels clockwise about $+\hat b_1$ (against a positive spin).
    Backward,
    /// No whirl: the ellipse degenerates to a line (zero spin, zero $I_S$) or a point.
    None,
}

impl Whirl {
    /// `"forward"`, `"backward"` or `"none"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
            Whirl::None => "none",
        }
    }
}

/// The whirl of a tip ellipse's sense (`gyrobeam_numerics::ellipse_sense`, the one whirl
/// rule): counter-clockwise about $+\hat b_1$ is forward.
impl From<gyrobeam_numerics::EllipseSense> for Whirl {
    fn from(s: gyrobeam_numerics::EllipseSense) -> Self {
        match s {
            gyrobeam_numerics::EllipseSense::CounterClockwise => Whirl::Forward,
            gyrobeam_numerics::EllipseSense::Clockwise => Whirl::Backward,
            gyrobeam_numerics::EllipseSense::Degenerate => Whirl::None,
        }
    }
}

impl std::fmt::Display for Whirl {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

impl Characteristic {
    /// Prepares the characteristic function of `model` at spin `spin_rad_s` (any sign).
    pub fn new(model: &Model, spin_rad_s: f64) -> Result<Self, PdeError> {
        if !spin_rad_s.is_finite() {
            return Err(PdeError::InvalidArgument {
                name: "spin_rad_s",
                value: spin_rad_s,
                requirement: "finite",
            });
        }
        let b = &model.beam;
        let r = &model.rotor;
        let l = b.length_m;
        let m = b.mass_per_length_kg_m;
        let l4 = l.powi(4);
        Ok(Characteristic {
            kb: (m / b.ei_in_plane_n_m2).powf(0.25),
            kt: (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt(),
            length: l,
            b_coef: [
                m,
                r.transverse_inertia_kg_m2 / l.powi(3),
                r.mass_kg / l,
                r.mass_kg * r.transverse_inertia_kg_m2 / (m * l4),
            ],
            q_coef: [1.0 / l.powi(3), r.mass_kg / (m * l4)],
            ip_l: b.polar_inertia_per_length_kg_m * l,
            it: r.transverse_inertia_kg_m2,
            ei: b.ei_in_plane_n_m2,
            h_spin: r.spin_inertia_kg_m2 * spin_rad_s,
            spin: spin_rad_s,
        })
    }

    /// The spin rate $\Omega$ [rad/s].
    pub fn spin_rad_s(&self) -> f64 {
        self.spin
    }

    /// $x = \beta_1 L$ and $y = \beta_2 L$ at frequency `omega_rad_s`.
    pub fn wavenumbers(&self, omega_rad_s: f64) -> (f64, f64) {
        (
            self.kb * omega_rad_s.sqrt() * self.length,
            self.kt * omega_rad_s * self.length,
        )
    }

    /// The reduced blocks $(\hat{\mathcal B}, \hat{\mathcal Q}, \hat{\mathcal T}, S_d, \cos y)$.
    fn blocks(&self, w: f64) -> (f64, f64, f64, f64, f64) {
        let (x, y) = self.wavenumbers(w);
        let f = ScaledBeamFunctions::new(x);
        let [b1, b2, b3, b4] = self.b_coef;
        let bb = b1 * f.one_minus_cc_x4
            + b2 * f.sc_plus_cs_x
            + b3 * f.sc_minus_cs_x3
            + b4 * f.one_plus_cc;
        let q = self.q_coef[0] * f.sc_plus_cs_x + self.q_coef[1] * f.one_plus_cc;
        let (sy, cy) = y.sin_cos();
        let sinc = if y > 1e-4 { sy / y } else { 1.0 - y * y / 6.0 };
        let t = self.ip_l * sinc + self.it * cy;
        (bb, q, t, f.one_plus_cc, cy)
    }

    fn combine(&self, w: f64, bb: f64, q: f64, t: f64, cy: f64) -> f64 {
        let r = self.h_spin / w;
        bb * t - r * r * cy * q
    }

    /// Evaluates $F = \Delta/(EI_1\omega^4x^4\cosh x)$ and the root count $N(\omega)$ at
    /// `omega_rad_s > 0`.
    pub fn evaluate(&self, omega_rad_s: f64) -> Sample {
        let w = omega_rad_s;
        let (bb, q, t, d, cy) = self.blocks(w);
        let value = self.combine(w, bb, q, t, cy);
        let (x, y) = self.wavenumbers(w);
        // Clamped-tip counts J0, consistent with the signs of the same computed values.
        // Arithmetic in f64 (exact below 2^53; beyond, x and y carry no phase anyway) and a
        // saturating conversion: no integer overflow at absurd frequencies.
        let nb = (x / std::f64::consts::PI).floor();
        let parity_b = if nb % 2.0 == 0.0 { 1.0 } else { -1.0 };
        let j0b = nb + f64::from(u8::from(d * parity_b < 0.0));
        let nt = (y / std::f64::consts::PI).floor();
        let parity_t = if nt % 2.0 == 0.0 { 1.0 } else { -1.0 };
        let j0t = nt + f64::from(u8::from(cy * parity_t < 0.0));
        // Negative Sturm pivots of the tridiagonal H.
        let neg = u8::from(q * d > 0.0) + u8::from(bb * q > 0.0) + u8::from(value * bb * cy > 0.0);
        // `as` saturates: negative (never, for valid input) -> 0, huge -> usize::MAX.
        let count = (j0b + j0t + f64::from(neg) - 2.0) as usize;
        Sample {
            omega_rad_s: w,
            value,
            count,
        }
    }

    /// $F(\omega)$ alone.
    pub fn value(&self, omega_rad_s: f64) -> f64 {
        let (bb, q, t, _, cy) = self.blocks(omega_rad_s);
        self.combine(omega_rad_s, bb, q, t, cy)
    }

    /// The unscaled $\Delta(\omega)$ (overflows for $\beta_1 L \gtrsim 710$); for tests and
    /// comparison with the direct determinant, $\det = 2\beta_1\Delta$.
    pub fn delta_unscaled(&self, omega_rad_s: f64) -> f64 {
        let w = omega_rad_s;
        let (x, _) = self.wavenumbers(w);
        self.ei * w.powi(4) * x.powi(4) * x.cosh() * self.value(w)
    }

    /// The frequency function of the bending part alone, $\hat{\mathcal B} =
    /// \mathcal B/(EI_1\omega^2x^4\cosh x)$ (free beam with tip mass and tip rotary inertia).
    pub fn bending_value(&self, omega_rad_s: f64) -> f64 {
        self.blocks(omega_rad_s).0
    }

    /// The frequency function of the torsion part alone, $\hat{\mathcal T} = \mathcal T/\omega^2$
    /// (free shaft with tip inertia).
    pub fn torsion_value(&self, omega_rad_s: f64) -> f64 {
        self.blocks(omega_rad_s).2
    }

    /// Whirl direction of the mode at natural frequency `omega_rad_s`
    /// (with $\hat{\mathcal T}$ in place of $\mathcal T$, a positive multiple).
    ///
    /// From the torsion tip condition the tip twist is
    /// $h(L) = -i\omega I_S\Omega\, f'(L)\cos y/\mathcal T$; in the real motion
    /// $u_1 = f\cos\omega t$, $\psi = g\sin\omega t$ (eq. 5.68) the shaft tip moves by
    /// $(\psi(L), -u_1'(L))$ in $(\hat b_2, \hat b_3)$, whose sense about $\hat b_1$ is the sign of
    /// $f'(L) g(L) = \omega I_S\Omega f'(L)^2\cos y/\mathcal T$. So the tip travels counter-clockwise about
    /// $+\hat b_1$ (labelled forward, the sense of a positive spin) iff
    /// $\Omega\,\mathcal T\cos y > 0$. [`Whirl::None`] when the ellipse is degenerate to
    /// rounding: zero spin, or $\cos y$ or $\mathcal T$ negligible against their terms (the
    /// tip twist or the tip slope vanishes).
    pub fn whirl(&self, omega_rad_s: f64) -> Whirl {
        let (_, _, t, _, cy) = self.blocks(omega_rad_s);
        let (x, y) = self.wavenumbers(omega_rad_s);
        let sinc = if y > 1e-4 { y.sin() / y } else { 1.0 };
        let t_scale = self.ip_l * sinc.abs() + self.it * cy.abs();
        let s = self.h_spin * t * cy;
        let degenerate = cy.abs() <= 1e-12 || t.abs() <= 1e-12 * t_scale || !x.is_finite();
        if self.h_spin == 0.0 || omega_rad_s <= 0.0 || !s.is_finite() || s == 0.0 || degenerate {
            Whirl::None
        } else if s > 0.0 {
            Whirl::Forward
        } else {
            Whirl::Backward
        }
    }
}
