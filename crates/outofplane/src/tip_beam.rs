//! Free-free modes of a uniform beam with a tip mass and a tip rotary inertia.
//!
//! The eigenproblem of eqs. 5.26-5.27 with $\dot\Omega = 0$ and $u_2 = g(z)e^{i\omega t}$:
//! $$EI g'''' = \omega^2 m g,\quad g''(0) = g'''(0) = 0,\quad
//!   EI g''(L) = \omega^2 I_S\,g'(L),\quad EI g'''(L) = -\omega^2 M_R\,g(L).$$
//! With $\beta^4 = \omega^2 m/EI$, $x = \beta L$, $\mu = M_R/(mL)$, $j = I_S/(mL^3)$ the
//! tip rows read $g''/\beta^2 - jx^3\,g'/\beta = 0$ and $g'''/\beta^3 + \mu x\,g = 0$.
//! The shape is written in the overflow-free basis
//! $\{\cos\beta z, \sin\beta z, e^{-\beta z}, e^{-\beta(L-z)}\}$, so every entry of the
//! $4\times4$ boundary matrix is $O(1)$ at any mode number; its determinant is scanned for
//! sign changes and each root refined by bisection, the shape taken from the SVD null
//! vector. The eigenfunctions are orthogonal in the inner product that includes the
//! boundary inertia,
//! $$\langle f, g\rangle = \int_0^L m f g\,dz + M_R f(L)g(L) + I_S f'(L)g'(L),$$
//! (derived from the self-adjoint form of the problem; tested), and normalised to
//! $\langle g_n, g_n\rangle = 1$ by quadrature. The two rigid-body modes, $1$ and
//! $z - z_c$ ($z_c$ the centre of mass), are included.

use nalgebra::{Matrix4, SVD};
use serde::Serialize;

use crate::quadrature::integrate;
use crate::OutOfPlaneError;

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

    /// Inner product $\langle f, g\rangle$ including the boundary inertia, by quadrature
    /// with `panels` panels.
    pub fn inner(&self, f: &Mode, g: &Mode, panels: usize) -> f64 {
        let l = self.length_m;
        let m = self.mass_per_length_kg_m;
        let (fl, gl) = (f.eval(l), g.eval(l));
        integrate(|z| m * f.eval(z)[0] * g.eval(z)[0], 0.0, l, panels)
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
        let limit = (elastic as f64 + 2.0) * std::f64::consts::PI + 10.0;
        let step = 0.01;
        let mut x0 = step;
        let mut f0 = self.characteristic(x0);
        while out.len() < elastic + 2 {
            let x1 = x0 + step;
            if x1 > limit {
                return Err(OutOfPlaneError::ModesNotFound {
                    found: out.len() - 2,
                    requested: elastic,
                    limit,
                });
            }
            let f1 = self.characteristic(x1);
            if f0 == 0.0 || f0.signum() != f1.signum() {
                let root = self.bisect(x0, x1, f0);
                out.push(self.elastic_mode(root));
            }
            x0 = x1;
            f0 = f1;
        }
        Ok(out)
    }

    fn bisect(&self, mut a: f64, mut b: f64, mut fa: f64) -> f64 {
        for _ in 0..200 {
            let mid = 0.5 * (a + b);
            if mid <= a || mid >= b {
                break;
            }
            let fm = self.characteristic(mid);
            if fm.signum() == fa.signum() && fm != 0.0 {
                a = mid;
                fa = fm;
            } else {
                b = mid;
            }
        }
        0.5 * (a + b)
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
