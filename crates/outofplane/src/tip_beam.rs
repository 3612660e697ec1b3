//! Free-free modes of a uniform beam with a tip mass and a tip rotary inertia.
//!
//! The eigenproblem of eqs. 5.26-5.27 with $\dot\Omega = 0$ and $u_2 = g(z)e^{i\omega t}$:
//! $$EI g'''' = \omega^2 m g,\quad g''(0) = g'''(0) = 0,\quad
//!   EI g''(L) = \omega^2 I_S\,g'(L),\quad EI g'''(L) = -\omega^2 M_R\,g(L).$$
//! With $\beta^4 = \omega^2 m/EI$, $x = \beta L$, $\mu = M_R/(mL)$, $j = I_S/(mL^3)$ the
//! tip rows read $g''/\beta^2 - jx^3\,g'/\beta = 0$ and $g'''/\beta^3 + \mu x\,g = 0$.
//! The shape is written in the overflow-free basis
//! $\{\cos\beta z, \sin\beta z, e^{-\beta z}, e^{-\beta(L-z)}\}$, so every entry of the
//! $4\times4$ boundary matrix is $O(1)$ at any mode number. Its roots are isolated by an
//! exact root count ([`TipLoadedBeam::count`], below) and each refined by bisection on the
//! sign of the determinant, the shape taken from the SVD null vector. The eigenfunctions
//! are orthogonal in the inner product that includes the boundary inertia,
//! $$\langle f, g\rangle = \int_0^L m f g\,dz + M_R f(L)g(L) + I_S f'(L)g'(L),$$
//! (derived from the self-adjoint form of the problem; tested), and normalised to
//! $\langle g_n, g_n\rangle = 1$ by quadrature. The two rigid-body modes, $1$ and
//! $z - z_c$ ($z_c$ the centre of mass), are included.
//!
//! # Counting roots (Wittrick-Williams)
//!
//! Condense the beam onto its tip coordinates $q = (g(L), L g'(L))$: for a solution of
//! $EIg'''' = \omega^2mg$ with the free end $g''(0) = g'''(0) = 0$,
//! $g = A(\sin\beta z + \sinh\beta z) + B(\cos\beta z + \cosh\beta z)$, integration by parts
//! gives $\int_0^L EIg''^2 - \omega^2\int_0^L mg^2 = EI\,(g''(L)g'(L) - g'''(L)g(L))$, so the
//! tip forces conjugate to $q$ are $D(\omega)q = EI\,(-g'''(L),\ g''(L)/L)$. Eliminating
//! $A, B$ (with $c, s, ch, sh$ of $x = \beta L$) gives, in units of $EI/L^3$,
//! $$D = \frac{1}{1 + c\,ch}\begin{pmatrix} -x^3(s\,ch + c\,sh) & x^2 s\,sh \\
//!   x^2 s\,sh & -x(s\,ch - c\,sh)\end{pmatrix}
//!   \;\xrightarrow{x \to 0}\; -x^4\begin{pmatrix}1 & -\tfrac12\\ -\tfrac12 & \tfrac13\end{pmatrix},$$
//! the limit being $-\omega^2$ times the rigid-body mass of the beam seen from the tip, as
//! it must. The tip inertia adds $-\omega^2\operatorname{diag}(M_R, I_S/L^2)$, i.e.
//! $-x^4\operatorname{diag}(\mu, j)$, and $H(\omega)q = 0$ is exactly the pair of tip
//! conditions above. $H$ is the exact dynamic stiffness of the whole structure on $q$, its
//! eigenvalues decrease with $\omega$, so by the Wittrick-Williams theorem (the argument of
//! `gyrobeam_pde`'s characteristic function, here without torsion and spin) the number of
//! natural frequencies below $\omega$, both rigid modes included, is
//! $$N(\omega) = J_0(\omega) + s\{H(\omega)\},$$
//! $J_0$ the number of frequencies of the beam with the tip clamped, the cantilever roots of
//! $1 + c\,ch = 0$ below $x$ (`gyrobeam_pde::functions::clamped_free_count`), and
//! $s\{H\}$ the number of negative eigenvalues of the $2\times2$ $H$. As $x \to 0^+$,
//! $J_0 = 0$ and $H \approx -x^4\times$(a positive definite mass), so $N = 2$: the rigid
//! modes. The entries are formed from the cancellation-free scaled combinations of
//! `gyrobeam_pde::functions` (all divided by $x^4\cosh x$), bounded at every mode number.

use gyrobeam_numerics::{isolate_root, IsolationParams};
use gyrobeam_pde::functions::{clamped_free_count, ScaledBeamFunctions};
use nalgebra::{Matrix4, SVD};
use serde::Serialize;

use crate::OutOfPlaneError;
use gyrobeam_numerics::integrate_gauss;

/// A beam with tip mass and tip rotary inertia (about the bending axis) at $z = L$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TipLoadedBeam {
    /// Length $L$ \[m\].
    pub length_m: f64,
    /// Mass per length $m$ [kg/m].
    pub mass_per_length_kg_m: f64,
    /// Flexural rigidity $EI_2$ [N m^2].
    pub ei_n_m2: f64,
    /// Tip mass $M_R$ \[kg\].
    pub tip_mass_kg: f64,
    /// Tip rotary inertia $I_S$ [kg m^2] (the rotor's spin-axis inertia).
    pub tip_inertia_kg_m2: f64,
}

/// What kind of mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ModeKind {
    /// Rigid translation $g = $ const.
    Translation,
    /// Rigid rotation $g \propto z - z_c$.
    Rotation,
    /// Deformational mode, $\omega > 0$.
    Elastic,
}

/// One normalised mode $g_n$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mode {
    /// Kind.
    pub kind: ModeKind,
    /// Natural frequency $\omega_n$ [rad/s] (0 for rigid modes).
    pub omega_rad_s: f64,
    /// $\beta_n L$ (0 for rigid modes).
    pub beta_l: f64,
    coef: [f64; 4],
    length_m: f64,
}

impl Mode {
    /// $(g, g', g'')$ at `z` \[m\].
    pub fn eval(&self, z: f64) -> [f64; 3] {
        match self.kind {
            ModeKind::Translation => [self.coef[0], 0.0, 0.0],
            ModeKind::Rotation => [self.coef[0] * (z - self.coef[1]), self.coef[0], 0.0],
            ModeKind::Elastic => {
                let b = self.beta_l / self.length_m;
                let (c, s) = ((b * z).cos(), (b * z).sin());
                let e1 = (-b * z).exp();
                let e2 = (-b * (self.length_m - z)).exp();
                let [a0, a1, a2, a3] = self.coef;
                [
                    a0 * c + a1 * s + a2 * e1 + a3 * e2,
                    b * (-a0 * s + a1 * c - a2 * e1 + a3 * e2),
                    b * b * (-a0 * c - a1 * s + a2 * e1 + a3 * e2),
                ]
            }
        }
    }
}

impl TipLoadedBeam {
    fn mu(&self) -> f64 {
        self.tip_mass_kg / (self.mass_per_length_kg_m * self.length_m)
    }
    fn j(&self) -> f64 {
        self.tip_inertia_kg_m2 / (self.mass_per_length_kg_m * self.length_m.powi(3))
    }

    /// Total mass $mL + M_R$ \[kg\].
    pub fn mass_kg(&self) -> f64 {
        self.mass_per_length_kg_m * self.length_m + self.tip_mass_kg
    }

    /// Centre of mass $z_c$ \[m\].
    pub fn centre_m(&self) -> f64 {
        let ml = self.mass_per_length_kg_m * self.length_m;
        (0.5 * ml * self.length_m + self.tip_mass_kg * self.length_m) / self.mass_kg()
    }

    /// Moment of inertia $J$ of beam and tip mass about the centre of mass [kg m^2]
    /// (not including $I_S$): $mL^3/12 + mL(L/2-z_c)^2 + M_R(L-z_c)^2$.
    pub fn moment_about_centre_kg_m2(&self) -> f64 {
        let (l, m, zc) = (self.length_m, self.mass_per_length_kg_m, self.centre_m());
        m * l.powi(3) / 12.0 + m * l * (0.5 * l - zc).powi(2) + self.tip_mass_kg * (l - zc).powi(2)
    }

    /// The boundary matrix at $x = \beta L$ (rows: $g''(0), g'''(0)$, moment and shear at
    /// $L$), each row scaled to $O(1)$.
    pub fn boundary_matrix(&self, x: f64) -> Matrix4<f64> {
        let (c, s, e) = (x.cos(), x.sin(), (-x).exp());
        let (jx, mx) = (self.j() * x.powi(3), self.mu() * x);
        // d_k of each basis function at L, k = 0..3.
        let d = [
            [c, -s, -c, s],
            [s, c, -s, -c],
            [e, -e, e, -e],
            [1.0, 1.0, 1.0, 1.0],
        ];
        let mut m = Matrix4::zeros();
        let row0 = [-1.0, 0.0, 1.0, e];
        let row1 = [0.0, -1.0, -1.0, e];
        for i in 0..4 {
            m[(0, i)] = row0[i];
            m[(1, i)] = row1[i];
            m[(2, i)] = (d[i][2] - jx * d[i][1]) / (1.0 + jx);
            m[(3, i)] = (d[i][3] + mx * d[i][0]) / (1.0 + mx);
        }
        m
    }

    /// The characteristic function $\det$ of [`Self::boundary_matrix`].
    pub fn characteristic(&self, x: f64) -> f64 {
        self.boundary_matrix(x).determinant()
    }

    /// $N(x)$: the number of natural frequencies with $\beta L < x$, the two rigid modes
    /// included (module docs, Wittrick-Williams), for $x > 0$.
    pub fn count(&self, x: f64) -> usize {
        let f = ScaledBeamFunctions::new(x);
        // H / (x^4 EI / L^3) times the pole factor (1 + c ch)/ch: no division by it.
        let den = f.one_plus_cc;
        let h11 = -f.sc_plus_cs_x - self.mu() * den;
        let h12 = f.ss / (x * x);
        let h22 = -f.sc_minus_cs_x3 - self.j() * den;
        let det = h11 * h22 - h12 * h12;
        let trace = h11 + h22;
        // Negative and zero eigenvalues of the symmetric 2x2.
        let (neg, zero) = if det < 0.0 {
            (1, 0)
        } else if det > 0.0 {
            (if trace < 0.0 { 2 } else { 0 }, 0)
        } else {
            (usize::from(trace < 0.0), 1)
        };
        // Multiplying by den < 0 swapped negative and positive eigenvalues.
        let s = if den >= 0.0 { neg } else { 2 - neg - zero };
        clamped_free_count(x) + s
    }

    /// Inner product $\langle f, g\rangle$ including the boundary inertia, by quadrature
    /// with `panels` panels.
    pub fn inner(&self, f: &Mode, g: &Mode, panels: usize) -> f64 {
        let l = self.length_m;
        let m = self.mass_per_length_kg_m;
        let (fl, gl) = (f.eval(l), g.eval(l));
        integrate_gauss(|z| m * f.eval(z)[0] * g.eval(z)[0], 0.0, l, panels)
            + self.tip_mass_kg * fl[0] * gl[0]
            + self.tip_inertia_kg_m2 * fl[1] * gl[1]
    }

    /// Quadrature panels adequate for modes up to $\beta L = x$.
    pub fn panels_for(x: f64) -> usize {
        2 * (x / std::f64::consts::PI).ceil() as usize + 4
    }

    /// The two rigid modes and the first `elastic` deformational modes, normalised.
    pub fn modes(&self, elastic: usize) -> Result<Vec<Mode>, OutOfPlaneError> {
        let l = self.length_m;
        let mut out = vec![
            Mode {
                kind: ModeKind::Translation,
                omega_rad_s: 0.0,
                beta_l: 0.0,
                coef: [1.0 / self.mass_kg().sqrt(), 0.0, 0.0, 0.0],
                length_m: l,
            },
            Mode {
                kind: ModeKind::Rotation,
                omega_rad_s: 0.0,
                beta_l: 0.0,
                coef: [1.0, self.centre_m(), 0.0, 0.0],
                length_m: l,
            },
        ];
        // Normalise the rotation mode by quadrature (not by the closed-form J, which the
        // tests use as an independent reference).
        let n2 = self.inner(&out[1], &out[1], 4);
        out[1].coef[0] = 1.0 / n2.sqrt();
        // Root k + 2 of the count (k = 1..elastic) in (X0, limit): the elastic roots lie
        // above the cantilever's first root 1.875 (the limit of infinite tip inertia), so
        // N(X0) = 2 at X0 = 0.01.
        const X0: f64 = 0.01;
        let limit = (elastic as f64 + 2.0) * std::f64::consts::PI + 10.0;
        let found = self.count(limit).saturating_sub(2);
        if found < elastic {
            return Err(OutOfPlaneError::ModesNotFound {
                found,
                requested: elastic,
                limit,
            });
        }
        let params = IsolationParams::default();
        let mut lo = X0;
        for k in 1..=elastic {
            let root = isolate_root(
                |x| self.count(x),
                Some(|x| self.characteristic(x)),
                k + 2,
                lo,
                limit,
                &params,
            )
            .map_err(|_| OutOfPlaneError::ModesNotFound {
                found: k - 1,
                requested: elastic,
                limit,
            })?;
            lo = root.bracket.0;
            out.push(self.elastic_mode(root.x));
        }
        Ok(out)
    }

    fn elastic_mode(&self, x: f64) -> Mode {
        let svd = SVD::new(self.boundary_matrix(x), false, true);
        let vt = svd.v_t.expect("requested V^T");
        let k = (0..4)
            .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
            .expect("four singular values");
        let l = self.length_m;
        let mut mode = Mode {
            kind: ModeKind::Elastic,
            omega_rad_s: (x / l).powi(2) * (self.ei_n_m2 / self.mass_per_length_kg_m).sqrt(),
            beta_l: x,
            coef: [vt[(k, 0)], vt[(k, 1)], vt[(k, 2)], vt[(k, 3)]],
            length_m: l,
        };
        let n2 = self.inner(&mode, &mode, Self::panels_for(x));
        let mut scale = 1.0 / n2.sqrt();
        // Sign convention: positive tip deflection.
        if mode.eval(l)[0] < 0.0 {
            scale = -scale;
        }
        for c in mode.coef.iter_mut() {
            *c *= scale;
        }
        mode
    }
}
