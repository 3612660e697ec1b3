//! Complex mode shapes $f(z)$, $h(z)$ (eq. 5.64), the real motion (eq. 5.68) and the
//! rotor-shaft tip ellipse.
//!
//! # Conventions
//!
//! * A mode at frequency $\omega > 0$ is $u_1 = \mathrm{Re}[f(z)e^{i\omega t}]$,
//!   $\psi = \mathrm{Re}[h(z)e^{i\omega t}]$ with $f$ real and $h = -i\,g$, $g$ real: the real
//!   motion is $u_1 = f(z)\cos\omega t$, $\psi = g(z)\sin\omega t$ (eq. 5.68), bending and
//!   torsion a quarter period apart.
//! * Normalisation: $\int_0^L (m f^2 + I_P g^2)\,dz + M_R f(L)^2 + I_T(f'(L)^2 + g(L)^2)
//!   = 1$ kg m^2 (unit modal mass of the kinetic energy, $f$ in m, $g$ in rad), sign such that
//!   $f(L) > 0$ (or $f'(L) > 0$, or $g(L) > 0$ when the earlier ones vanish).
//! * The rotor-shaft tip (unit distance along $\hat b_1$) moves by $(0, \psi(L,t), -u_1'(L,t))$
//!   in $(\hat b_1, \hat b_2, \hat b_3)$: an ellipse with semi-axes $|g(L)|$ along $\hat b_2$
//!   and $|f'(L)|$ along $\hat b_3$, travelled forward (counter-clockwise about $+\hat b_1$, the sense
//!   of a positive spin; see [`crate::Whirl`]) iff
//!   $f'(L)\,g(L) > 0$.
//!
//! # Evaluation
//!
//! The thesis' basis $\sin + \sinh$, $\cos + \cosh$ (eq. 5.64) has $R_1 \to -1$ for high modes
//! and cancels catastrophically; shapes are therefore evaluated in the equivalent bounded
//! basis $f = a_1\cos\beta z + a_2\sin\beta z + a_3 e^{-\beta z} + a_4 e^{-\beta(L - z)}$, with
//! the coefficients from the null vector (SVD) of the $5\times5$ boundary matrix.
//! [`ModeShape::thesis_constants`] gives the thesis' $R_1$, $R_2$ (eq. 5.65, re-derived).

use nalgebra::{Matrix3, Matrix5};
use num_complex::Complex64;

use crate::{Model, PdeError, Whirl};

mod null_vector;

use null_vector::scaled_null_vector;

/// Below this $\beta_1 L$ the bounded exponential basis degenerates (its four functions
/// tend to one another) and the free-end basis of eq. (5.64), in reduced form, is used.
const SMALL_X: f64 = 3.0;

/// Which bending basis the coefficients refer to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Basis {
    /// $a_1\cos\beta z + a_2\sin\beta z + a_3e^{-\beta z} + a_4e^{-\beta(L-z)}$.
    Exponential,
    /// $A(\sin\beta z + \sinh\beta z)/(2\beta) + B(\cos\beta z + \cosh\beta z)/2$.
    FreeEnd,
}

/// $(\sinh u - \sin u)/u^3$, $(\cosh u - \cos u)/u^2$, $(\sinh u + \sin u)/u$, without
/// cancellation or underflow at small $u$.
fn reduced_hyperbolic(u: f64) -> (f64, f64, f64) {
    if u < 1.5 {
        let u4 = u.powi(4);
        let (mut sa, mut sb, mut sc) = (0.0, 0.0, 0.0);
        let mut p = 1.0;
        for k in 0..20 {
            let k4 = 4.0 * f64::from(k);
            let f1 = (1..=(4 * k + 1)).map(f64::from).product::<f64>();
            sc += 2.0 * p / f1;
            sb += 2.0 * p / (f1 * (k4 + 2.0));
            sa += 2.0 * p / (f1 * (k4 + 2.0) * (k4 + 3.0));
            p *= u4;
            if p < 1e-18 * f1 {
                break;
            }
        }
        (sa, sb, sc)
    } else {
        let (s, c) = u.sin_cos();
        let (sh, ch) = (u.sinh(), u.cosh());
        ((sh - s) / u.powi(3), (ch - c) / (u * u), (sh + s) / u)
    }
}

/// A natural mode of the coupled bending-torsion problem at one spin rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeShape {
    basis: Basis,
    omega: f64,
    spin: f64,
    beta1: f64,
    beta2: f64,
    length: f64,
    /// Coefficients of the bending basis ($a_1..a_4$, or $A, B, 0, 0$) \[m\].
    bending: [f64; 4],
    /// $g(z) = a_5\cos\beta_2 z$ \[rad\].
    torsion: f64,
}

impl ModeShape {
    /// Computes the mode at the natural frequency `omega_rad_s` of `model` spinning at
    /// `spin_rad_s`. Fails with [`PdeError::NotAnEigenvalue`] if the boundary matrix has no
    /// clear one-dimensional null space there (not a root, or a double root).
    pub fn new(model: &Model, spin_rad_s: f64, omega_rad_s: f64) -> Result<Self, PdeError> {
        if !(omega_rad_s.is_finite() && omega_rad_s > 0.0) {
            return Err(PdeError::InvalidArgument {
                name: "omega_rad_s",
                value: omega_rad_s,
                requirement: "finite and > 0",
            });
        }
        if !spin_rad_s.is_finite() {
            return Err(PdeError::InvalidArgument {
                name: "spin_rad_s",
                value: spin_rad_s,
                requirement: "finite",
            });
        }
        let b = &model.beam;
        let w = omega_rad_s;
        let beta = (b.mass_per_length_kg_m * w * w / b.ei_in_plane_n_m2).powf(0.25);
        let beta2 = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
        let x = beta * b.length_m;
        if x < SMALL_X {
            let mut mode = Self::free_end_basis(model, spin_rad_s, w, beta, beta2)?;
            mode.normalise(model);
            return Ok(mode);
        }
        let mut mode = Self::exponential_basis(model, spin_rad_s, w, beta, beta2)?;
        mode.normalise(model);
        Ok(mode)
    }

    /// The 0 Hz mode of the non-spinning system ($I_S\Omega = 0$): the rigid rotation in
    /// bending about the centre of mass $z_c$, $f = (z - z_c)/\sqrt{I_{rigid}}$, $g = 0$,
    /// scaled to unit modal mass like every other mode ([`Model::bending_rigid_inertia_kg_m2`]
    /// is its modal mass at unit slope), $f(L) > 0$. Its period is infinite and it has no
    /// whirl. It is found from the geometry and mass, not from the boundary matrix (which is
    /// singular in every direction at $\omega = 0$).
    ///
    /// ```
    /// use gyrobeam_pde::{Model, ModeShape, Whirl};
    /// let m = Model::thesis();
    /// let r = ModeShape::rigid_rotation(&m, 0.0).unwrap();
    /// assert_eq!(r.frequency_hz(), 0.0);
    /// assert_eq!(r.whirl(), Whirl::None);
    /// assert!((r.bending(m.centre_of_mass_m())).abs() < 1e-15);
    /// ```
    pub fn rigid_rotation(model: &Model, spin_rad_s: f64) -> Result<Self, PdeError> {
        if !spin_rad_s.is_finite() {
            return Err(PdeError::InvalidArgument {
                name: "spin_rad_s",
                value: spin_rad_s,
                requirement: "finite",
            });
        }
        let scale = 1.0 / model.bending_rigid_inertia_kg_m2().sqrt();
        // In the free-end basis with beta = 0, phi_A = z and phi_B = 1: f = A z + B.
        Ok(ModeShape {
            basis: Basis::FreeEnd,
            omega: 0.0,
            spin: spin_rad_s,
            beta1: 0.0,
            beta2: 0.0,
            length: model.beam.length_m,
            bending: [scale, -model.centre_of_mass_m() * scale, 0.0, 0.0],
            torsion: 0.0,
        })
    }

    /// The mode in the bounded exponential basis (any $\beta_1 L$ not too small).
    fn exponential_basis(
        model: &Model,
        spin_rad_s: f64,
        w: f64,
        beta: f64,
        beta2: f64,
    ) -> Result<Self, PdeError> {
        let omega_rad_s = w;
        let b = &model.beam;
        let l = b.length_m;
        let (x, y) = (beta * l, beta2 * l);
        let (s, c) = x.sin_cos();
        let e = (-x).exp();
        let ei = b.ei_in_plane_n_m2;
        let gj = b.gj_n_m2;
        let mr = model.rotor.mass_kg;
        let it = model.rotor.transverse_inertia_kg_m2;
        // The moment and torque rows are divided by q = max(|w I_S|, 1) max(|spin|, 1)
        // before they are formed (`div`), so that g = w I_S spin near or beyond f64::MAX
        // does not overflow; `g` below is g / q.
        let ga = (w * model.rotor.spin_inertia_kg_m2).abs();
        let div = |v: f64| v / ga.max(1.0) / spin_rad_s.abs().max(1.0);
        let g = spin_rad_s.signum()
            * (ga / ga.max(1.0))
            * (spin_rad_s.abs() / spin_rad_s.abs().max(1.0));
        let (ei, gj, mr, it) = (div(ei), div(gj), mr, div(it));
        let w2 = w * w;
        let (sy, cy) = y.sin_cos();
        let r = |v: f64| Complex64::new(v, 0.0);
        let i = |v: f64| Complex64::new(0.0, v);
        // Basis values at z = L: f, f'/beta, f''/beta^2, f'''/beta^3.
        let f_l = [c, s, e, 1.0];
        let f1_l = [-s, c, -e, 1.0];
        let f2_l = [-c, -s, e, 1.0];
        let f3_l = [s, -c, -e, 1.0];
        let s3 = ei * beta * beta + w2 * it * beta + g.abs();
        let ei4 = b.ei_in_plane_n_m2;
        let s4 = ei4 * beta.powi(3) + w2 * mr;
        let s5 = gj * beta2 + w2 * it + g.abs() * beta;
        let mut a = Matrix5::<Complex64>::zeros();
        // f''(0) = 0 and f'''(0) = 0.
        a[(0, 0)] = r(-1.0);
        a[(0, 2)] = r(1.0);
        a[(0, 3)] = r(e);
        a[(1, 1)] = r(-1.0);
        a[(1, 2)] = r(-1.0);
        a[(1, 3)] = r(e);
        for k in 0..4 {
            a[(2, k)] = r((ei * beta * beta * f2_l[k] - w2 * it * beta * f1_l[k]) / s3);
            a[(3, k)] = r((ei4 * beta.powi(3) * f3_l[k] + w2 * mr * f_l[k]) / s4);
            a[(4, k)] = i(-g * beta * f1_l[k] / s5);
        }
        a[(2, 4)] = i(g * cy / s3);
        a[(4, 4)] = r(-(gj * beta2 * sy + w2 * it * cy) / s5);
        // Scale the torsion column by the size of its terms (not of their sum, which
        // vanishes at a pure-torsion root), with the trigonometric factors at their bound 1:
        // at a tip-constrained torsion root ($\cos\beta_2L = 0$, huge spin) the computed
        // $\cos\beta_2L$ is rounding noise, and scaling by it would blow that noise up to
        // an O(1) entry; bounded, the column is small there and the mode pure torsion.
        let col_scale = {
            let n = (g.abs() / s3).max((gj * beta2 + w2 * it) / s5);
            if n > 0.0 {
                1.0 / n
            } else {
                1.0
            }
        };
        for k in 0..5 {
            a[(k, 4)] *= col_scale;
        }
        // Rounding uncertainty of the torsion entries: cos, sin of y = beta_2 L evaluated
        // at a rounded frequency, |d cos y| <= eps y.
        let dy = f64::EPSILON * y.max(1.0);
        let mut noise = [0.0; 5];
        noise[2] = dy * g.abs() / s3 * col_scale;
        noise[4] = dy * (gj * beta2 + w2 * it) / s5 * col_scale;
        let v = scaled_null_vector(
            nalgebra::DMatrix::from_iterator(5, 5, a.iter().copied()),
            col_scale,
            &noise,
            omega_rad_s,
        )?;
        Ok(ModeShape {
            basis: Basis::Exponential,
            omega: w,
            spin: spin_rad_s,
            beta1: beta,
            beta2,
            length: l,
            bending: [v[0].re, v[1].re, v[2].re, v[3].re],
            torsion: (Complex64::new(0.0, 1.0) * v[4]).re,
        })
    }

    /// The mode in the free-end basis for small $\beta_1 L$: the three tip conditions in
    /// $(A, B, C)$, each divided analytically by its leading power of $\omega$ (moment and
    /// shear by $EI_1x^4$, torque by $\omega^2$, using $\omega^2 = EI_1x^4/(mL^4)$), so that no
    /// entry underflows even at $\omega \sim 10^{-300}$ rad/s.
    fn free_end_basis(
        model: &Model,
        spin_rad_s: f64,
        w: f64,
        beta: f64,
        beta2: f64,
    ) -> Result<Self, PdeError> {
        let b = &model.beam;
        let r = &model.rotor;
        let l = b.length_m;
        let m = b.mass_per_length_kg_m;
        let ml4 = m * l.powi(4);
        let (x, y) = (beta * l, beta2 * l);
        let (sa, sb, sc) = reduced_hyperbolic(x);
        let cc = 0.5 * (x.cos() + x.cosh());
        let hw = r.spin_inertia_kg_m2 * spin_rad_s / w;
        let (sy, cy) = y.sin_cos();
        let sinc = if y > 1e-4 { sy / y } else { 1.0 - y * y / 6.0 };
        let t = b.polar_inertia_per_length_kg_m * l * sinc + r.transverse_inertia_kg_m2 * cy;
        let x4 = x.powi(4);
        let it = r.transverse_inertia_kg_m2;
        let re = |v: f64| Complex64::new(v, 0.0);
        let im = |v: f64| Complex64::new(0.0, v);
        // The torque row is divided by q = max(|hw|, 1) before it is formed, so that a spin
        // near f64::MAX (hw x^4 beyond the largest double) does not overflow.
        let q = hw.abs().max(1.0);
        let hq = hw / q;
        let mut a = Matrix3::new(
            re(sa / (2.0 * l) - it * cc / ml4),
            re(sb / (2.0 * l * l) - it * x4 * sa / (2.0 * ml4 * l)),
            im(hw * cy / ml4),
            re(sb / (2.0 * l * l) + r.mass_kg * l * sc / (2.0 * ml4)),
            re(sc / (2.0 * l.powi(3)) + r.mass_kg * cc / ml4),
            re(0.0),
            im(-hq * cc),
            im(-hq * x4 * sa / (2.0 * l)),
            re(-t / q),
        );
        // Equilibrate rows by the size of their terms, and the torsion column likewise.
        // (Trigonometric factors at their bound 1, as in the exponential basis.)
        let row_scale = [
            sa / (2.0 * l) + it * cc / ml4 + hw.abs() / ml4,
            sb / (2.0 * l * l) + r.mass_kg * l * sc / (2.0 * ml4) + sc / (2.0 * l.powi(3)),
            hq.abs() * cc + (b.polar_inertia_per_length_kg_m * l + it) / q,
        ];
        for (k, s) in row_scale.iter().enumerate() {
            for c in 0..3 {
                a[(k, c)] /= *s;
            }
        }
        let col = (hw.abs() / ml4 / row_scale[0])
            .max((b.polar_inertia_per_length_kg_m * l + it) / q / row_scale[2]);
        let col = if col > 0.0 { 1.0 / col } else { 1.0 };
        for k in 0..3 {
            a[(k, 2)] *= col;
        }
        let dy = f64::EPSILON * y.max(1.0);
        let noise = [
            dy * hw.abs() / ml4 / row_scale[0] * col,
            0.0,
            dy * (b.polar_inertia_per_length_kg_m * l + it) / q / row_scale[2] * col,
        ];
        let v = scaled_null_vector(
            nalgebra::DMatrix::from_iterator(3, 3, a.iter().copied()),
            col,
            &noise,
            w,
        )?;
        Ok(ModeShape {
            basis: Basis::FreeEnd,
            omega: w,
            spin: spin_rad_s,
            beta1: beta,
            beta2,
            length: l,
            bending: [v[0].re, v[1].re, 0.0, 0.0],
            torsion: (Complex64::new(0.0, 1.0) * v[2]).re,
        })
    }

    fn normalise(&mut self, model: &Model) {
        let b = &model.beam;
        let l = self.length;
        let panels = ((self.beta1.max(self.beta2) * l / 2.0).ceil() as usize).max(8);
        let integral = gyrobeam_numerics::integrate_gauss(
            |z| {
                let (f, g) = (self.bending(z), self.torsion(z));
                b.mass_per_length_kg_m * f * f + b.polar_inertia_per_length_kg_m * g * g
            },
            0.0,
            l,
            panels,
        );
        let r = &model.rotor;
        let (fl, sl, gl) = (self.bending(l), self.bending_slope(l), self.torsion(l));
        let mu = integral + r.mass_kg * fl * fl + r.transverse_inertia_kg_m2 * (sl * sl + gl * gl);
        let fmax = (0..=16)
            .map(|k| self.bending(l * k as f64 / 16.0).abs())
            .fold(0.0, f64::max);
        let sign = if fl.abs() > 1e-9 * fmax {
            fl.signum()
        } else if sl.abs() * l > 1e-9 * fmax && fmax > 0.0 {
            sl.signum()
        } else if fmax > 0.0 {
            1.0
        } else {
            gl.signum()
        };
        let scale = sign / mu.sqrt();
        for a in &mut self.bending {
            *a *= scale;
        }
        self.torsion *= scale;
    }

    /// Natural frequency $\omega$ [rad/s].
    pub fn omega_rad_s(&self) -> f64 {
        self.omega
    }

    /// Natural frequency \[Hz\].
    pub fn frequency_hz(&self) -> f64 {
        self.omega / (2.0 * std::f64::consts::PI)
    }

    /// Period $2\pi/\omega$ \[s\].
    pub fn period_s(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.omega
    }

    /// Spin rate $\Omega$ [rad/s] the mode belongs to.
    pub fn spin_rad_s(&self) -> f64 {
        self.spin
    }

    /// Beam length $L$ \[m\].
    pub fn length_m(&self) -> f64 {
        self.length
    }

    fn basis(&self, z: f64, derivative: u32) -> f64 {
        let b = self.beta1;
        match self.basis {
            Basis::Exponential => {
                let (s, c) = (b * z).sin_cos();
                let e0 = (-b * z).exp();
                let el = (-b * (self.length - z)).exp();
                let [a1, a2, a3, a4] = self.bending;
                let v = match derivative % 4 {
                    0 => a1 * c + a2 * s + a3 * e0 + a4 * el,
                    1 => -a1 * s + a2 * c - a3 * e0 + a4 * el,
                    2 => -a1 * c - a2 * s + a3 * e0 + a4 * el,
                    _ => a1 * s - a2 * c - a3 * e0 + a4 * el,
                };
                v * b.powi(derivative as i32)
            }
            Basis::FreeEnd => {
                let [a, bb, _, _] = self.bending;
                let u = b * z;
                let (sa, sb, sc) = reduced_hyperbolic(u);
                let cc = 0.5 * (u.cos() + u.cosh());
                // phi_A = z S_c/2, phi_B = (cos + cosh)/2 and their derivatives, each written
                // with the reduced functions (u^3 S_a = sinh - sin, u^2 S_b = cosh - cos).
                match derivative {
                    0 => a * 0.5 * z * sc + bb * cc,
                    1 => a * cc + bb * 0.5 * b * u.powi(3) * sa,
                    2 => a * 0.5 * b * u.powi(3) * sa + bb * 0.5 * b * b * u * u * sb,
                    _ => a * 0.5 * b * b * u * u * sb + bb * 0.5 * b.powi(3) * u * sc,
                }
            }
        }
    }

    /// In-plane bending shape $f(z)$ \[m\] (eq. 5.64).
    pub fn bending(&self, z_m: f64) -> f64 {
        self.basis(z_m, 0)
    }

    /// Bending slope $f'(z)$ \[rad\].
    pub fn bending_slope(&self, z_m: f64) -> f64 {
        self.basis(z_m, 1)
    }

    /// Bending curvature $f''(z)$ [1/m].
    pub fn bending_curvature(&self, z_m: f64) -> f64 {
        self.basis(z_m, 2)
    }

    /// $f'''(z)$ [1/m^2].
    pub fn bending_third_derivative(&self, z_m: f64) -> f64 {
        self.basis(z_m, 3)
    }

    /// Torsion shape $g(z) = g_0\cos\beta_2 z$ \[rad\], so $h = -i g$ (eq. 5.64).
    pub fn torsion(&self, z_m: f64) -> f64 {
        self.torsion * (self.beta2 * z_m).cos()
    }

    /// Torsion derivative $g'(z)$ [rad/m].
    pub fn torsion_slope(&self, z_m: f64) -> f64 {
        -self.torsion * self.beta2 * (self.beta2 * z_m).sin()
    }

    /// The complex torsion shape $h(z) = -i\,g(z)$ of the separated solution.
    pub fn complex_torsion(&self, z_m: f64) -> Complex64 {
        Complex64::new(0.0, -self.torsion(z_m))
    }

    /// Tip slope $f'(L)$ \[rad\]: the semi-axis of the tip ellipse along $\hat b_3$.
    pub fn tip_slope(&self) -> f64 {
        self.bending_slope(self.length)
    }

    /// Tip twist $g(L)$ \[rad\]: the semi-axis of the tip ellipse along $\hat b_2$.
    pub fn tip_twist(&self) -> f64 {
        self.torsion(self.length)
    }

    /// Whirl direction: forward iff $f'(L) g(L) > 0$ (see the module docs).
    pub fn whirl(&self) -> Whirl {
        if self.spin == 0.0 || self.omega == 0.0 {
            return Whirl::None;
        }
        // The tip moves by (psi(L), -u_1'(L)) = Re((-i g, -f') e^{iwt}) in (b_2, b_3).
        Whirl::from(gyrobeam_numerics::ellipse_sense(
            Complex64::new(0.0, -self.tip_twist()),
            Complex64::new(-self.tip_slope(), 0.0),
        ))
    }

    /// The real motion of eq. (5.68) at time `t_s`: $(u_1(z,t), \psi(z,t))$ = $(f\cos\omega t,
    /// g\sin\omega t)$ [m, rad].
    pub fn displacement(&self, z_m: f64, t_s: f64) -> (f64, f64) {
        let (s, c) = (self.omega * t_s).sin_cos();
        (self.bending(z_m) * c, self.torsion(z_m) * s)
    }

    /// Position of the rotor-shaft tip (unit distance along $\hat b_1$) at time `t_s` in the
    /// $(\hat b_2, \hat b_3)$ plane: $(\psi(L,t), -u_1'(L,t))$ \[rad\].
    pub fn tip_path(&self, t_s: f64) -> (f64, f64) {
        let (s, c) = (self.omega * t_s).sin_cos();
        (self.tip_twist() * s, -self.tip_slope() * c)
    }

    /// The thesis' real constants $(R_1, R_2)$ of eq. (5.65), re-derived: with
    /// $f = C_1[\sin\beta_1 z + \sinh\beta_1 z + R_1(\cos\beta_1 z + \cosh\beta_1 z)]$ and
    /// $g = C_1 R_2\cos\beta_2 z$,
    ///
    /// $$R_1 = -\frac{EI\beta^3(ch - c) + \omega^2M_R(s + sh)}{EI\beta^3(s + sh) + \omega^2M_R(c + ch)},\quad
    /// R_2 = \frac{\omega I_S\Omega\,\beta\,[(c + ch) + R_1(sh - s)]}{GJ\beta_2\sin y + \omega^2 I_T\cos y}.$$
    ///
    /// The printed (5.65) drops $\omega^{-1/2}$ from the $M_R$ terms of $R_1$. The moment
    /// condition gives the equivalent $R_2 = -[EI\beta^2(sh - s + R_1(ch - c)) - \omega^2I_T\beta(c + ch
    /// + R_1(sh - s))]/(\omega I_S\Omega\cos y)$ at a root. Only usable while $\beta_1L \lesssim 30$.
    pub fn thesis_constants(model: &Model, spin_rad_s: f64, omega_rad_s: f64) -> (f64, f64) {
        let b = &model.beam;
        let w = omega_rad_s;
        let beta = (b.mass_per_length_kg_m * w * w / b.ei_in_plane_n_m2).powf(0.25);
        let beta2 = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
        let (x, y) = (beta * b.length_m, beta2 * b.length_m);
        let (s, c) = x.sin_cos();
        let (sh, ch) = (x.sinh(), x.cosh());
        let k = b.ei_in_plane_n_m2 * beta.powi(3);
        let mr = model.rotor.mass_kg * w * w;
        let r1 = -(k * (ch - c) + mr * (s + sh)) / (k * (s + sh) + mr * (c + ch));
        let t =
            b.gj_n_m2 * beta2 * y.sin() + w * w * model.rotor.transverse_inertia_kg_m2 * y.cos();
        let g = w * model.rotor.spin_inertia_kg_m2 * spin_rad_s;
        let r2 = g * beta * ((c + ch) + r1 * (sh - s)) / t;
        (r1, r2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two bases are independent evaluations of the same mode: where both are well
    /// conditioned (1 < beta L < 8) they must give the same normalised shape.
    #[test]
    fn free_end_and_exponential_bases_agree() {
        let model = Model::thesis();
        let ch = crate::Characteristic::new(&model, 1000.0).unwrap();
        // Thesis model at 1000 rad/s: modes 1-4 (beta L from 2.0 to 7.6), from a fine scan.
        let mut roots = Vec::new();
        let mut prev = ch.evaluate(0.5);
        for i in 1..=20_000 {
            let w = 0.5 + 40.0 * f64::from(i) / 20_000.0;
            let s = ch.evaluate(w);
            if s.count > prev.count {
                let (mut a, mut b) = (prev.omega_rad_s, w);
                for _ in 0..100 {
                    let m = 0.5 * (a + b);
                    if ch.evaluate(m).count > prev.count {
                        b = m
                    } else {
                        a = m
                    }
                }
                roots.push(0.5 * (a + b));
            }
            prev = s;
        }
        assert!(roots.len() >= 4);
        let b = &model.beam;
        for &w in &roots[..4] {
            let beta = (b.mass_per_length_kg_m * w * w / b.ei_in_plane_n_m2).powf(0.25);
            let beta2 = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
            let mut p = ModeShape::free_end_basis(&model, 1000.0, w, beta, beta2).unwrap();
            let mut q = ModeShape::exponential_basis(&model, 1000.0, w, beta, beta2).unwrap();
            p.normalise(&model);
            q.normalise(&model);
            for k in 0..=10 {
                let z = f64::from(k);
                for d in 0..4 {
                    let (u, v) = (p.basis(z, d), q.basis(z, d));
                    let scale = (0..=10)
                        .map(|j| q.basis(f64::from(j), d).abs())
                        .fold(0.0, f64::max);
                    assert!(
                        (u - v).abs() < 1e-9 * scale,
                        "w {w} z {z} d {d}: {u} vs {v}"
                    );
                }
                assert!(
                    (p.torsion(z) - q.torsion(z)).abs() < 1e-9 * q.torsion(0.0).abs().max(1e-9)
                );
            }
        }
    }
}
