//! The function $S(z)$ that makes the simplified boundary conditions homogeneous
//! (eqs. 5.30-5.32), and its effect.
//!
//! Writing $u_2 = w + S(z)\,T(t)$ with $T = I_S\dot\Omega$ and $S$ satisfying
//! $S''(0) = S'''(0) = 0$, $EI\,S''(L) = 1$, $S'''(L) = 0$ (eq. 5.32), $w$ has homogeneous
//! free-free conditions and obeys eq. 5.33. Projecting on the free-free modes with
//! $\langle g_n, g_n\rangle = \int m g_n^2 = 1$ and integrating the $S''''$ term by parts
//! (the step of eq. 5.37), the forcing is
//! $$N_n = g_n'(L)\,T - c_n(\omega_n^2 T + \ddot T),\qquad c_n = \int_0^L m\,g_n S\,dz,$$
//! and the convolution (eq. 5.38) of the $\ddot T$ term integrates by parts twice to
//! $$\mu_n(t) = q_n(t) - c_n T(t),\qquad \ddot q_n + \omega_n^2 q_n = g_n'(L)\,T,$$
//! $q_n$ being the plain modal response to the tip moment. Hence (eq. 5.39)
//! $$u_2 = \sum_n g_n q_n + T(t)\Bigl(S - \sum_n c_n g_n\Bigr).$$
//! With all modes the bracket vanishes (completeness), so **the exact solution does not
//! depend on $S$ or $\varepsilon$ at all**; with $N$ modes the $S$ term adds the part of
//! $S$ the truncated series misses. The choice $S'' = (3\xi^2 - 2\xi^3)/EI$ over the whole
//! beam ($\varepsilon = L$) is, up to rigid-body modes, the inertia-relieved static shape
//! under a unit tip moment (derived: $EI F'''' = -12(z - L/2)/L^3$ integrates to exactly
//! this $F''$), so it turns the sum into the mode-acceleration method, the fastest-
//! converging choice. The thesis' $S = z^2/(2EI)$ on $[L-\varepsilon, L]$ (eq. 5.31) is
//! discontinuous at $L-\varepsilon$ (a jump of $(L-\varepsilon)^2/2EI$), which is the
//! "spatial continuity" worry voiced after eq. 5.39.
//!
//! Caveat (measured): right after a jump of $\dot\Omega$ the exact $u_2$ is continuous
//! in time, but the $S$ term jumps by $\Delta T\,(S - \sum c_n g_n)$, the static residual
//! the missing high modes would cancel; the $S$ term helps only once those modes have
//! had time to matter (beyond a few periods of the $N$-th mode).

use serde::Serialize;

use crate::tip_beam::{Mode, TipLoadedBeam};
use crate::OutOfPlaneError;
use gyrobeam_numerics::integrate_gauss;

/// The shape of $S$ on $[L-\varepsilon, L]$ (zero before).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    /// The thesis' eq. 5.31, $S = z^2/2EI$: discontinuous at $L-\varepsilon$.
    Thesis,
    /// $S = (z-L+\varepsilon)^2/2EI$: $S, S'$ continuous, $S''$ jumps.
    Quadratic,
    /// $S'' = (3\xi^2-2\xi^3)/EI$, $\xi = (z-L+\varepsilon)/\varepsilon$: $C^3$.
    Smoothstep,
}

/// $S$ with its width $\varepsilon$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Correction {
    /// The shape.
    pub kind: ShapeKind,
    /// Width $\varepsilon$ \[m\], $0 < \varepsilon < L$ ($\le L$ for smoothstep).
    pub epsilon_m: f64,
}

impl Correction {
    /// Validates the width against the beam length.
    pub fn new(kind: ShapeKind, epsilon_m: f64, length_m: f64) -> Result<Self, OutOfPlaneError> {
        let ok = epsilon_m.is_finite()
            && epsilon_m > 0.0
            && match kind {
                ShapeKind::Smoothstep => epsilon_m <= length_m,
                _ => epsilon_m < length_m,
            };
        if !ok {
            return Err(OutOfPlaneError::InvalidArgument {
                name: "epsilon_m".into(),
                value: epsilon_m,
                requirement: "in (0, L) (smoothstep: (0, L]); eq. 5.32 needs S''(0) = 0",
            });
        }
        Ok(Correction { kind, epsilon_m })
    }

    /// $(S, S')$ at `z` for flexural rigidity `ei` and length `l`.
    pub fn eval(&self, z: f64, ei: f64, l: f64) -> [f64; 2] {
        let e = self.epsilon_m;
        let a = l - e;
        if z < a {
            return [0.0, 0.0];
        }
        match self.kind {
            ShapeKind::Thesis => [z * z / (2.0 * ei), z / ei],
            ShapeKind::Quadratic => [(z - a).powi(2) / (2.0 * ei), (z - a) / ei],
            ShapeKind::Smoothstep => {
                let x = (z - a) / e;
                [
                    e * e / ei * (x.powi(4) / 4.0 - x.powi(5) / 10.0),
                    e / ei * (x.powi(3) - x.powi(4) / 2.0),
                ]
            }
        }
    }

    /// $c_n = \int m\,g_n S\,dz$ for each mode (uniform beam, no tip inertia).
    pub fn coefficients(&self, beam: &TipLoadedBeam, modes: &[Mode]) -> Vec<f64> {
        let (l, ei, m) = (beam.length_m, beam.ei_n_m2, beam.mass_per_length_kg_m);
        modes
            .iter()
            .map(|g| {
                let panels = TipLoadedBeam::panels_for(g.beta_l.max(1.0));
                integrate_gauss(
                    |z| m * g.eval(z)[0] * self.eval(z, ei, l)[0],
                    l - self.epsilon_m,
                    l,
                    panels,
                )
            })
            .collect()
    }
}
