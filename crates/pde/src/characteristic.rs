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
///
/// Every constant is held as a mantissa with an unbounded power-of-two exponent, so that the model's
/// parameters may each lie anywhere in the positive `f64` range: products such as
/// $M_R I_T/(mL^4)$ or $(I_S\Omega)^2$ are formed without overflow, and each block of the
/// characteristic function is divided by an exact power of two that brings its largest
/// coefficient to order one.
#[derive(Debug, Clone, Copy)]
pub struct Characteristic {
    /// $(m/EI_1)^{1/4} L$, so that $x = \beta_1 L = k_{bL}\sqrt\omega$.
    kbl: Wide,
    /// $\sqrt{I_P/GJ}\,L$, so that $y = \beta_2 L = k_{tL}\,\omega$.
    ktl: Wide,
    /// $(m/EI_1)^{1/4}$, $\sqrt{I_P/GJ}$ and $L$ when all three are normal `f64` numbers.
    ordinary: Option<(f64, f64, f64)>,
    /// Coefficients of $\hat{\mathcal B}$: $m$, $I_T/L^3$, $M_R/L$, $M_RI_T/(mL^4)$, each
    /// divided by `scale_b`.
    b_coef: [f64; 4],
    /// Coefficients of $\hat{\mathcal Q}$: $1/L^3$, $M_R/(mL^4)$, divided by `scale_q`.
    q_coef: [f64; 2],
    /// $I_P L$ and $I_T$ [kg m^2], divided by `scale_t`.
    t_coef: [f64; 2],
    /// The powers of two dividing the three blocks.
    scale_b: Wide,
    scale_q: Wide,
    scale_t: Wide,
    /// $|I_S\Omega|$ [kg m^2/s].
    h_spin: Wide,
    /// $(I_S\Omega)^2\,s_Q/(s_B s_T)$: the coupling term is this over $\omega^2$.
    coupling: Wide,
    /// The sign of $I_S\Omega$ (0 when it vanishes).
    spin_sign: f64,
    /// $EI_1$, the dropped positive factor (for [`Characteristic::delta_unscaled`]).
    ei: f64,
    spin: f64,
}

/// Above this coupling $\kappa$ the value is divided by $\kappa$ (the two terms of $F$ are
/// then far apart in size, and their product with $\kappa$ could overflow).
const KAPPA_SWITCH: f64 = 1e150;

/// The range of the natural frequency scales $\sqrt{EI_1/m}/L^2$ and $\sqrt{GJ/I_P}/L$ over
/// which [`Characteristic::new`] accepts a model \[rad/s\]: wide enough for every model whose
/// frequencies are ordinary `f64` numbers, with room for $10^5$ modes above the scale and the
/// nutation root far below it.
pub const FREQUENCY_SCALE_RANGE_RAD_S: (f64, f64) = (1e-280, 1e280);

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
    ///
    /// Refuses a model whose bending or torsion frequency scale lies outside
    /// [`FREQUENCY_SCALE_RANGE_RAD_S`], naming the parameter that contributes most to the
    /// excess.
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
        let l = Wide::new(b.length_m);
        let m = Wide::new(b.mass_per_length_kg_m);
        let ei = Wide::new(b.ei_in_plane_n_m2);
        let gj = Wide::new(b.gj_n_m2);
        let ip = Wide::new(b.polar_inertia_per_length_kg_m);
        let mr = Wide::new(r.mass_kg);
        let it = Wide::new(r.transverse_inertia_kg_m2);
        let is = Wide::new(r.spin_inertia_kg_m2);
        let kbl = m.div(ei).sqrt().sqrt().mul(l);
        let ktl = ip.div(gj).sqrt().mul(l);
        check_scale(
            kbl.mul(kbl).recip(),
            "such that sqrt(EI/m)/L^2 lies in [1e-280, 1e280] rad/s",
            &[
                ("beam.ei_in_plane_n_m2", 0.5, b.ei_in_plane_n_m2),
                ("beam.mass_per_length_kg_m", -0.5, b.mass_per_length_kg_m),
                ("beam.length_m", -2.0, b.length_m),
            ],
        )?;
        check_scale(
            ktl.recip(),
            "such that sqrt(GJ/I_P)/L lies in [1e-280, 1e280] rad/s",
            &[
                ("beam.gj_n_m2", 0.5, b.gj_n_m2),
                (
                    "beam.polar_inertia_per_length_kg_m",
                    -0.5,
                    b.polar_inertia_per_length_kg_m,
                ),
                ("beam.length_m", -1.0, b.length_m),
            ],
        )?;
        let kb = (b.mass_per_length_kg_m / b.ei_in_plane_n_m2).powf(0.25);
        let kt = (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
        let ordinary = (kb.is_normal() && kt.is_normal()).then_some((kb, kt, b.length_m));
        let l3 = l.mul(l).mul(l);
        let l4 = l3.mul(l);
        let (b_coef, scale_b) = normalise([m, it.div(l3), mr.div(l), mr.mul(it).div(m.mul(l4))]);
        let (q_coef, scale_q) = normalise([l3.recip(), mr.div(m.mul(l4))]);
        let (t_coef, scale_t) = normalise([ip.mul(l), it]);
        let h_spin = is.mul(Wide::new(spin_rad_s.abs()));
        let coupling = h_spin.mul(h_spin).mul(scale_q).div(scale_b.mul(scale_t));
        let spin_sign = if h_spin.is_zero() {
            0.0
        } else {
            spin_rad_s.signum()
        };
        Ok(Characteristic {
            kbl,
            ktl,
            ordinary,
            b_coef,
            q_coef,
            t_coef,
            scale_b,
            scale_q,
            scale_t,
            h_spin,
            coupling,
            spin_sign,
            ei: b.ei_in_plane_n_m2,
            spin: spin_rad_s,
        })
    }

    /// The spin rate $\Omega$ [rad/s].
    pub fn spin_rad_s(&self) -> f64 {
        self.spin
    }

    /// Whether the gyroscopic coupling $I_S\Omega$ vanishes (then mode 1 sits at 0 Hz).
    pub fn is_uncoupled(&self) -> bool {
        self.h_spin.is_zero()
    }

    /// $x = \beta_1 L$ and $y = \beta_2 L$ at frequency `omega_rad_s`.
    pub fn wavenumbers(&self, omega_rad_s: f64) -> (f64, f64) {
        let w = omega_rad_s.abs();
        if let Some((kb, kt, l)) = self.ordinary {
            // In range: the plain products, rounded as the closed form is written.
            let (x, y) = (kb * w.sqrt() * l, kt * w * l);
            if x.is_normal() && y.is_normal() && x < 1e300 && y < 1e300 {
                return (x, y);
            }
        }
        let w = Wide::new(w);
        (w.sqrt().mul(self.kbl).to_f64(), w.mul(self.ktl).to_f64())
    }

    /// The frequency at which the bending wavenumber $\beta_1 L$ equals `x` \[rad/s\]
    /// (saturating to 0 or infinity outside the `f64` range).
    pub fn bending_omega_rad_s(&self, x: f64) -> f64 {
        let r = Wide::new(x.abs()).div(self.kbl);
        r.mul(r).to_f64()
    }

    /// The frequency at which the torsion wavenumber $\beta_2 L$ equals `y` \[rad/s\]
    /// (saturating to 0 or infinity outside the `f64` range).
    pub fn torsion_omega_rad_s(&self, y: f64) -> f64 {
        Wide::new(y.abs()).div(self.ktl).to_f64()
    }

    /// The reduced blocks $(\hat{\mathcal B}/s_B, \hat{\mathcal Q}/s_Q,
    /// \hat{\mathcal T}/s_T, S_d, \cos y)$ and the wavenumbers.
    fn blocks(&self, w: f64) -> Blocks {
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
        let t = self.t_coef[0] * sinc + self.t_coef[1] * cy;
        Blocks {
            bb,
            q,
            t,
            d: f.one_plus_cc,
            cy,
            sinc,
            x,
            y,
        }
    }

    /// $\kappa = (I_S\Omega/\omega)^2 s_Q/(s_B s_T)$, saturating.
    fn kappa(&self, w: f64) -> f64 {
        let hw = self.h_spin.div(Wide::new(w));
        hw.mul(hw)
            .mul(self.scale_q)
            .div(self.scale_b.mul(self.scale_t))
            .to_f64()
    }

    /// $F/s_B s_T$, or $F/(s_B s_T\kappa)$ where the coupling $\kappa$ exceeds
    /// [`KAPPA_SWITCH`] (a positive factor either way, so the same zeros and signs; bounded
    /// whatever the size of the coupling).
    fn combine(&self, w: f64, k: &Blocks) -> f64 {
        let kappa = self.kappa_at(w);
        let bt = k.bb * k.t;
        let cq = k.cy * k.q;
        if kappa <= KAPPA_SWITCH {
            bt - kappa * cq
        } else {
            bt / kappa - cq
        }
    }

    fn kappa_at(&self, w: f64) -> f64 {
        if self.coupling.is_zero() {
            0.0
        } else {
            self.kappa(w)
        }
    }

    /// Evaluates the characteristic function (a positive multiple of
    /// $F = \Delta/(EI_1\omega^4x^4\cosh x)$, bounded for every input) and the root count
    /// $N(\omega)$ at `omega_rad_s > 0`.
    pub fn evaluate(&self, omega_rad_s: f64) -> Sample {
        let w = omega_rad_s;
        let k = self.blocks(w);
        let value = self.combine(w, &k);
        let (x, y, d, cy, bb, q) = (k.x, k.y, k.d, k.cy, k.bb, k.q);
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
        // `as` saturates: negative (never, for valid input) -> 0, huge or NaN -> MAX or 0;
        // `Sample::count` is meaningful only where x and y are below 2^52.
        let count = (j0b + j0t + f64::from(neg) - 2.0) as usize;
        Sample {
            omega_rad_s: w,
            value,
            count,
        }
    }

    /// The value of [`Characteristic::evaluate`] alone.
    pub fn value(&self, omega_rad_s: f64) -> f64 {
        let k = self.blocks(omega_rad_s);
        self.combine(omega_rad_s, &k)
    }

    /// The unscaled $\Delta(\omega)$ (overflows for $\beta_1 L \gtrsim 710$ or extreme
    /// parameters); for tests and comparison with the direct determinant,
    /// $\det = 2\beta_1\Delta$.
    pub fn delta_unscaled(&self, omega_rad_s: f64) -> f64 {
        let w = omega_rad_s;
        let (x, _) = self.wavenumbers(w);
        let kappa = self.kappa_at(w);
        let rescale = if kappa <= KAPPA_SWITCH { 1.0 } else { kappa };
        let scale = self.scale_b.mul(self.scale_t).to_f64() * rescale;
        self.ei * w.powi(4) * x.powi(4) * x.cosh() * scale * self.value(w)
    }

    /// The frequency function of the bending part alone, $\hat{\mathcal B} =
    /// \mathcal B/(EI_1\omega^2x^4\cosh x)$ (free beam with tip mass and tip rotary inertia).
    pub fn bending_value(&self, omega_rad_s: f64) -> f64 {
        self.blocks(omega_rad_s).bb * self.scale_b.to_f64()
    }

    /// The frequency function of the torsion part alone, $\hat{\mathcal T} = \mathcal T/\omega^2$
    /// (free shaft with tip inertia).
    pub fn torsion_value(&self, omega_rad_s: f64) -> f64 {
        self.blocks(omega_rad_s).t * self.scale_t.to_f64()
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
        let k = self.blocks(omega_rad_s);
        let (t, cy) = (k.t, k.cy);
        let t_scale = self.t_coef[0] * k.sinc.abs() + self.t_coef[1] * cy.abs();
        let s = self.spin_sign * t * cy;
        let degenerate = cy.abs() <= 1e-12 || t.abs() <= 1e-12 * t_scale || !k.x.is_finite();
        if self.spin_sign == 0.0 || omega_rad_s <= 0.0 || !s.is_finite() || s == 0.0 || degenerate {
            Whirl::None
        } else if s > 0.0 {
            Whirl::Forward
        } else {
            Whirl::Backward
        }
    }
}

/// The blocks of one evaluation.
struct Blocks {
    bb: f64,
    q: f64,
    t: f64,
    d: f64,
    cy: f64,
    sinc: f64,
    x: f64,
    y: f64,
}

/// Divides `c` by the power of two at or below its largest entry; returns the scaled
/// entries (in $[0, 2)$, exact unless far smaller than the largest) and the divisor.
fn normalise<const N: usize>(c: [Wide; N]) -> ([f64; N], Wide) {
    let e = c
        .iter()
        .filter(|w| !w.is_zero())
        .map(|w| w.e)
        .max()
        .unwrap_or(0);
    let s = Wide { m: 1.0, e };
    (c.map(|w| w.div(s).to_f64()), s)
}

/// Refuses a frequency scale outside [`FREQUENCY_SCALE_RANGE_RAD_S`], naming the parameter
/// whose power (`(field, exponent, value)`) moves the scale furthest in the wrong direction.
fn check_scale(
    scale: Wide,
    requirement: &'static str,
    parts: &[(&'static str, f64, f64)],
) -> Result<(), PdeError> {
    let (lo, hi) = FREQUENCY_SCALE_RANGE_RAD_S;
    let l = scale.log2();
    let too_high = l > hi.log2();
    if !(too_high || l < lo.log2()) {
        return Ok(());
    }
    let push = |&(_, p, v): &(&str, f64, f64)| {
        let c = p * v.log2();
        if too_high {
            c
        } else {
            -c
        }
    };
    let worst = parts
        .iter()
        .max_by(|a, b| push(a).total_cmp(&push(b)))
        .expect("non-empty");
    Err(PdeError::InvalidParameter {
        field: worst.0.to_string(),
        value: worst.2,
        requirement,
    })
}

/// A non-negative number $m\,2^e$ with $m \in [1, 2)$ (or $m = 0$) and an unbounded
/// exponent: products and quotients of model parameters without overflow or underflow,
/// rounded exactly as the same `f64` operations would be in range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Wide {
    m: f64,
    e: i64,
}

impl Wide {
    /// `v` (finite, >= 0; the sign is dropped).
    pub(crate) fn new(v: f64) -> Self {
        let v = v.abs();
        if v == 0.0 || !v.is_finite() {
            return Wide {
                m: if v == 0.0 { 0.0 } else { f64::INFINITY },
                e: 0,
            };
        }
        // Subnormals: scale into the normal range first (exact).
        let (v, shift) = if v < f64::MIN_POSITIVE {
            (v * 2f64.powi(64), -64)
        } else {
            (v, 0)
        };
        let bits = v.to_bits();
        let e = ((bits >> 52) & 0x7ff) as i64 - 1023;
        let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
        Wide { m, e: e + shift }
    }

    fn normalised(m: f64, e: i64) -> Self {
        if m == 0.0 || !m.is_finite() {
            return Wide { m, e: 0 };
        }
        let w = Wide::new(m);
        Wide { m: w.m, e: w.e + e }
    }

    pub(crate) fn is_zero(self) -> bool {
        self.m == 0.0
    }

    pub(crate) fn mul(self, o: Wide) -> Self {
        Wide::normalised(self.m * o.m, self.e.saturating_add(o.e))
    }

    pub(crate) fn div(self, o: Wide) -> Self {
        Wide::normalised(self.m / o.m, self.e.saturating_sub(o.e))
    }

    pub(crate) fn recip(self) -> Self {
        Wide { m: 1.0, e: 0 }.div(self)
    }

    pub(crate) fn sqrt(self) -> Self {
        let odd = self.e.rem_euclid(2);
        Wide::normalised(
            (self.m * if odd == 1 { 2.0 } else { 1.0 }).sqrt(),
            self.e.div_euclid(2),
        )
    }

    /// $\log_2$ (minus infinity for 0).
    pub(crate) fn log2(self) -> f64 {
        self.e as f64 + self.m.log2()
    }

    /// The nearest `f64`: 0 below the subnormal range, infinity above `f64::MAX`.
    pub(crate) fn to_f64(self) -> f64 {
        if self.m == 0.0 || !self.m.is_finite() {
            return self.m;
        }
        if self.e > 1023 {
            f64::INFINITY
        } else if self.e >= -1022 {
            self.m * f64::from_bits(((self.e + 1023) as u64) << 52)
        } else if self.e < -1080 {
            0.0
        } else {
            // Two steps, the second rounding once into the subnormals.
            self.m * f64::from_bits(((self.e + 600 + 1023) as u64) << 52) * 2f64.powi(-600)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Wide;

    #[test]
    fn wide_round_trips_and_rounds_like_f64_in_range() {
        for v in [
            1.0,
            0.5818,
            11820.0,
            1e-300,
            1e300,
            5e-324,
            f64::MAX,
            f64::MIN_POSITIVE,
        ] {
            assert_eq!((Wide::new(v).to_f64()).to_bits(), (v).to_bits());
        }
        let (a, b) = (0.2909_f64, 1e3_f64);
        assert_eq!(
            (Wide::new(a).mul(Wide::new(b)).to_f64()).to_bits(),
            (a * b).to_bits()
        );
        assert_eq!(
            (Wide::new(a).div(Wide::new(b)).to_f64()).to_bits(),
            (a / b).to_bits()
        );
        assert_eq!(
            (Wide::new(b).sqrt().to_f64()).to_bits(),
            (b.sqrt()).to_bits()
        );
        assert_eq!(
            (Wide::new(8.0 * b).sqrt().to_f64()).to_bits(),
            ((8.0 * b).sqrt()).to_bits()
        );
    }

    #[test]
    fn wide_spans_beyond_f64() {
        // (1e300)^2 / 1e300 = 1e300 although the square overflows f64.
        let big = Wide::new(1e300);
        let r = big.mul(big).div(big).to_f64();
        assert!((r - 1e300).abs() <= 1e300 * f64::EPSILON);
        assert_eq!((big.mul(big).to_f64()).to_bits(), (f64::INFINITY).to_bits());
        let tiny = Wide::new(1e-300);
        assert_eq!((tiny.mul(tiny).to_f64()).to_bits(), 0f64.to_bits());
        assert!((tiny.mul(tiny).log2() - 2.0 * 1e-300f64.log2()).abs() < 1e-9);
    }
}
