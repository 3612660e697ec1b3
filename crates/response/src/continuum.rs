//! The exact forced response of the continuum beam with its spinning tip rotor: the
//! independent reference for the FE-based frequency response.
//!
//! # Derivation
//!
//! Harmonic tip loads $Fe^{i\omega t}$ along $\hat b_1$ (on $u_1(L)$), $T_ye^{i\omega t}$ about
//! $\hat b_2$ (on $\theta_2 = u_1'(L)$) and $T_ze^{i\omega t}$ about $\hat b_3$ (on $\psi(L)$) add
//! their virtual work $F\delta u_1(L) + T_y\delta u_1'(L) + T_z\delta\psi(L)$ to the
//! variational statement of `gyrobeam_pde` (module docs there), so the field equations and
//! the free end $z = 0$ are unchanged and the tip conditions become, with
//! $u_1 = f(z)e^{i\omega t}$, $\psi = h(z)e^{i\omega t}$,
//!
//! $$EI_1f''(L) - \omega^2I_Tf'(L) + i\omega I_S\Omega\,h(L) = T_y,\qquad
//!   EI_1f'''(L) + \omega^2M_Rf(L) = -F,$$
//! $$GJh'(L) - \omega^2I_Th(L) - i\omega I_S\Omega\,f'(L) = T_z$$
//!
//! (the homogeneous rows are those of `gyrobeam_pde::characteristic`, eq. 5.59). The free
//! end leaves $f = A(\sin\beta z + \sinh\beta z) + B(\cos\beta z + \cosh\beta z)$,
//! $h = C\cos\beta_2z$, $\beta^4 = m\omega^2/EI_1$, $\beta_2 = \omega\sqrt{I_P/GJ}$ (eq. 5.60), and
//! the three tip conditions are a $3\times3$ complex linear system for $(A, B, C)$, solved
//! by LU with partial pivoting. In this basis the $\cosh\beta L$ growth costs about
//! $\log_{10}\cosh\beta L$ digits, so the reference is meant for $\beta L \lesssim 20$ (the
//! first several modes).

use nalgebra::{Matrix3, Vector3};
use num_complex::Complex64;

use crate::ResponseError;

/// The forced solution: $f(z)$ and $h(z)$ in closed form.
#[derive(Debug, Clone, Copy)]
pub struct ContinuumResponse {
    beta: f64,
    beta2: f64,
    coef: Vector3<Complex64>,
}

impl ContinuumResponse {
    /// Solves for tip loads `force_n` (along $\hat b_1$), `torque_y_n_m`, `torque_z_n_m`
    /// (complex amplitudes) at `omega_rad_s > 0` with the rotor at `spin_rad_s`.
    pub fn new(
        model: &gyrobeam_pde::Model,
        spin_rad_s: f64,
        omega_rad_s: f64,
        force_n: Complex64,
        torque_y_n_m: Complex64,
        torque_z_n_m: Complex64,
    ) -> Result<Self, ResponseError> {
        let w = omega_rad_s;
        crate::error::check_range("omega_rad_s", w, f64::MIN_POSITIVE, f64::INFINITY, "> 0")?;
        let b = model.beam();
        let r = model.rotor();
        let (ei, gj, l) = (b.ei_in_plane_n_m2, b.gj_n_m2, b.length_m);
        let beta = (b.mass_per_length_kg_m * w * w / ei).powf(0.25);
        let beta2 = w * (b.polar_inertia_per_length_kg_m / gj).sqrt();
        let x = beta * l;
        let y = beta2 * l;
        let (s, c) = x.sin_cos();
        let (sh, ch) = (x.sinh(), x.cosh());
        let (sy, cy) = y.sin_cos();
        let g = Complex64::new(0.0, w * r.spin_inertia_kg_m2 * spin_rad_s);
        let re = |v: f64| Complex64::new(v, 0.0);
        let (it, mr) = (r.transverse_inertia_kg_m2, r.mass_kg);
        let m = Matrix3::new(
            re(ei * beta * beta * (sh - s) - w * w * it * beta * (c + ch)),
            re(ei * beta * beta * (ch - c) - w * w * it * beta * (sh - s)),
            g * cy,
            re(ei * beta.powi(3) * (ch - c) + w * w * mr * (s + sh)),
            re(ei * beta.powi(3) * (s + sh) + w * w * mr * (c + ch)),
            re(0.0),
            -g * beta * (c + ch),
            -g * beta * (sh - s),
            re(-gj * beta2 * sy - w * w * it * cy),
        );
        let rhs = Vector3::new(torque_y_n_m, -force_n, torque_z_n_m);
        let coef = m
            .lu()
            .solve(&rhs)
            .ok_or(ResponseError::Singular { omega_rad_s: w })?;
        Ok(ContinuumResponse { beta, beta2, coef })
    }

    /// $(f(z), f'(z), h(z))$: bending displacement \[m\], slope \[rad\], twist \[rad\].
    pub fn at(&self, z_m: f64) -> [Complex64; 3] {
        let (a, b, c) = (self.coef[0], self.coef[1], self.coef[2]);
        let x = self.beta * z_m;
        let (s, co) = x.sin_cos();
        let (sh, ch) = (x.sinh(), x.cosh());
        [
            a * (s + sh) + b * (co + ch),
            (a * (co + ch) + b * (sh - s)) * self.beta,
            c * (self.beta2 * z_m).cos(),
        ]
    }
}
