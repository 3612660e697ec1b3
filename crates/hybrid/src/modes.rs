//! Assumed modes: the clamped-free (cantilever) eigenfunctions of the uniform beam.
//!
//! $\phi_n(r) = \cosh\beta_n r - \cos\beta_n r - \sigma_n(\sinh\beta_n r - \sin\beta_n r)$,
//! $1 + \cos\beta_n l\cosh\beta_n l = 0$, $\sigma_n = (\cosh\beta_n l + \cos\beta_n l) /
//! (\sinh\beta_n l + \sin\beta_n l)$, normalised as in the tables (Blevins), $\int_0^l
//! \phi_n^2\,dr = l$, $\phi_n(l) = \pm 2$. The hyperbolic part is evaluated as
//! $\tfrac12(1-\sigma)e^{x} + \tfrac12(1+\sigma)e^{-x}$ with $1-\sigma$ formed without
//! cancellation, so the shapes stay accurate at any mode number. They satisfy the
//! cantilever conditions $\phi(0) = \phi'(0) = 0$ (the appendage is clamped to the hub)
//! and $\phi''(l) = \phi'''(l) = 0$. Any admissible set could be used (appendix D needs no
//! orthogonality); these are orthogonal in $\int m\phi_i\phi_j$ and $\int EI\phi_i''\phi_j''$,
//! but *not* in the system's mass matrix $X_2 - X_1^TX_1/\mathcal M$, which couples them.

use gyrobeam_numerics::{isolate_root, IsolationParams};
use gyrobeam_pde::functions::clamped_free_count;
use serde::Serialize;

/// One cantilever mode on $[0, l]$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CantileverMode {
    /// $\beta_n l$.
    pub beta_l: f64,
    /// $\sigma_n$.
    pub sigma: f64,
    /// $l$ \[m\].
    pub length_m: f64,
    /// $\tfrac12(1-\sigma_n)e^{\beta_n l}$, formed stably.
    p: f64,
}

/// The `n`-th root ($n \ge 1$) of $\cos x + 1/\cosh x = 0$ (the cantilever equation
/// divided by $\cosh x$), certified by the exact root count
/// `gyrobeam_pde::functions::clamped_free_count` (one root in each
/// $[(n-1)\pi, n\pi]$) and bisected to full precision on the sign.
pub fn cantilever_root(n: usize) -> f64 {
    let f = |x: f64| x.cos() + 1.0 / x.cosh();
    let (a, b) = (
        (n as f64 - 1.0) * std::f64::consts::PI,
        n as f64 * std::f64::consts::PI,
    );
    isolate_root(
        clamped_free_count,
        Some(f),
        n,
        a,
        b,
        &IsolationParams::default(),
    )
    .map(|r| r.x)
    // The count is exact on [(n-1) pi, n pi] for every n >= 1; n = 0 has no root.
    .unwrap_or(f64::NAN)
}

impl CantileverMode {
    /// Mode `n >= 1` of a beam of length `length_m`.
    pub fn new(n: usize, length_m: f64) -> Self {
        let x = cantilever_root(n);
        let e = (-x).exp();
        let den = 1.0 - e * e + 2.0 * x.sin() * e;
        let sigma = (1.0 + e * e + 2.0 * x.cos() * e) / den;
        // (1 - sigma) e^X / 2 with 1 - sigma = (sin X - cos X - e^{-X}) / (sinh X + sin X).
        let p = (x.sin() - x.cos() - e) / den;
        CantileverMode {
            beta_l: x,
            sigma,
            length_m,
            p,
        }
    }

    /// The first `k` modes.
    pub fn first(k: usize, length_m: f64) -> Vec<Self> {
        (1..=k).map(|n| Self::new(n, length_m)).collect()
    }

    /// $\beta_n$ [1/m].
    pub fn beta(&self) -> f64 {
        self.beta_l / self.length_m
    }

    /// $(\phi, \phi', \phi'', \phi''')$ at $r \in [0, l]$.
    pub fn eval(&self, r: f64) -> [f64; 4] {
        let b = self.beta();
        let x = b * r;
        let ep = self.p * (x - self.beta_l).exp();
        let em = 0.5 * (1.0 + self.sigma) * (-x).exp();
        let (c, s, sg) = (x.cos(), x.sin(), self.sigma);
        [
            ep + em - c + sg * s,
            b * (ep - em + s + sg * c),
            b * b * (ep + em + c - sg * s),
            b * b * b * (ep - em - s - sg * c),
        ]
    }

    /// Clamped natural frequency $\beta_n^2\sqrt{EI/m}$ [rad/s].
    pub fn cantilever_omega_rad_s(&self, ei_n_m2: f64, mass_per_length_kg_m: f64) -> f64 {
        self.beta().powi(2) * (ei_n_m2 / mass_per_length_kg_m).sqrt()
    }
}
