//! The governing equations (5.40) evaluated on a separated solution, term by term.

use crate::{ModeShape, Model};

/// Relative residuals of the boundary conditions (5.40) for the real motion
/// $u_1 = f\cos\omega t$, $\psi = g\sin\omega t$ of a [`ModeShape`]. Each entry is the
/// residual divided by the largest term in its equation; all vanish for an exact mode. (The
/// field equations hold identically: the shape basis consists of their solutions.)
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldResiduals {
    /// $f''(0)$, relative to $\beta_1^2 \max|f|$.
    pub free_moment: f64,
    /// $f'''(0)$, relative to $\beta_1^3 \max|f|$.
    pub free_shear: f64,
    /// $g'(0)$, relative to $\beta_2 |g(0)|$ (zero by construction).
    pub free_torque: f64,
    /// Tip moment: $EI_1 f''(L) - \omega^2 I_T f'(L) + \omega I_S\Omega\, g(L)$.
    pub tip_moment: f64,
    /// Tip shear: $EI_1 f'''(L) + \omega^2 M_R f(L)$.
    pub tip_shear: f64,
    /// Tip torque: $GJ g'(L) - \omega^2 I_T g(L) + \omega I_S\Omega f'(L)$.
    pub tip_torque: f64,
}

impl FieldResiduals {
    /// The largest of all entries.
    pub fn max(&self) -> f64 {
        [
            self.free_moment,
            self.free_shear,
            self.free_torque,
            self.tip_moment,
            self.tip_shear,
            self.tip_torque,
        ]
        .into_iter()
        .fold(0.0, f64::max)
    }
}

fn rel(terms: &[f64]) -> f64 {
    let sum: f64 = terms.iter().sum();
    let scale = terms.iter().fold(0.0_f64, |a, t| a.max(t.abs()));
    if scale > 0.0 {
        sum.abs() / scale
    } else {
        0.0
    }
}

/// Evaluates [`FieldResiduals`] for `mode` of `model` (eqs. 5.40, with the sign
/// conventions of the crate docs).
pub fn field_residuals(model: &Model, mode: &ModeShape) -> FieldResiduals {
    let b = &model.beam;
    let r = &model.rotor;
    let l = b.length_m;
    let w = mode.omega_rad_s();
    let w2 = w * w;
    let g_s = r.spin_inertia_kg_m2 * mode.spin_rad_s();
    let beta1 = (b.mass_per_length_kg_m * w2 / b.ei_in_plane_n_m2).powf(0.25);
    let beta2 = w * (b.polar_inertia_per_length_kg_m / b.gj_n_m2).sqrt();
    let fmax = (0..=32)
        .map(|k| mode.bending(l * k as f64 / 32.0).abs())
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let gl = mode.tip_twist();
    FieldResiduals {
        free_moment: mode.bending_curvature(0.0).abs() / (beta1 * beta1 * fmax),
        free_shear: mode.bending_third_derivative(0.0).abs() / (beta1.powi(3) * fmax),
        free_torque: mode.torsion_slope(0.0).abs()
            / (beta2 * mode.torsion(0.0).abs()).max(f64::MIN_POSITIVE),
        tip_moment: rel(&[
            b.ei_in_plane_n_m2 * mode.bending_curvature(l),
            -w2 * r.transverse_inertia_kg_m2 * mode.tip_slope(),
            w * g_s * gl,
        ]),
        tip_shear: rel(&[
            b.ei_in_plane_n_m2 * mode.bending_third_derivative(l),
            w2 * r.mass_kg * mode.bending(l),
        ]),
        tip_torque: rel(&[
            b.gj_n_m2 * mode.torsion_slope(l),
            -w2 * r.transverse_inertia_kg_m2 * gl,
            w * g_s * mode.tip_slope(),
        ]),
    }
}
