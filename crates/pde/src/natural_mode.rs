//! What every natural mode offers, whichever model computed it: the closed form's
//! [`ModeShape`], and the finite-element modes of `gyrobeam-fe` (modal and physical
//! coordinates). Conventions are those of [`crate::modes`]: the real motion is
//! $u_1 = f(z)\cos\omega t$, $\psi = g(z)\sin\omega t$, and the rotor-shaft tip moves by
//! $(\psi(L,t), -u_1'(L,t))$ in $(\hat b_2, \hat b_3)$.

use crate::{ModeShape, Whirl};

/// A mode shape sampled at stations along the beam.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SampledShape {
    /// Stations $z$ \[m\], ascending.
    pub z_m: Vec<f64>,
    /// $f(z)$ \[m\] at the stations.
    pub bending_m: Vec<f64>,
    /// $g(z)$ \[rad\] at the stations.
    pub torsion_rad: Vec<f64>,
}

/// The common interface of natural modes.
pub trait NaturalMode {
    /// Circular frequency $\omega \ge 0$ \[rad/s\].
    fn omega_rad_s(&self) -> f64;

    /// Frequency $\omega/2\pi$ \[Hz\].
    fn frequency_hz(&self) -> f64 {
        self.omega_rad_s() / std::f64::consts::TAU
    }

    /// Whirl direction (forward iff $f'(L)g(L) > 0$; none at zero spin).
    fn whirl(&self) -> Whirl;

    /// Tip slope $f'(L)$ \[rad\]: the semi-axis of the tip ellipse along $\hat b_3$.
    fn tip_slope(&self) -> f64;

    /// Tip twist $g(L)$ \[rad\]: the semi-axis of the tip ellipse along $\hat b_2$.
    fn tip_twist(&self) -> f64;

    /// Position of the rotor-shaft tip at time `t_s` in the $(\hat b_2, \hat b_3)$ plane:
    /// $(g(L)\sin\omega t, -f'(L)\cos\omega t)$ \[rad\].
    fn tip_path(&self, t_s: f64) -> (f64, f64) {
        let (s, c) = (self.omega_rad_s() * t_s).sin_cos();
        (self.tip_twist() * s, -self.tip_slope() * c)
    }

    /// The shape sampled along the beam. A continuous shape is sampled at `points >= 2`
    /// evenly spaced stations from $z = 0$ to $z = L$; a discretised mode returns its own
    /// stations (nodes or body centres), where it is defined, and ignores `points`.
    fn sampled_shape(&self, points: usize) -> SampledShape;
}

impl NaturalMode for ModeShape {
    fn omega_rad_s(&self) -> f64 {
        ModeShape::omega_rad_s(self)
    }

    fn whirl(&self) -> Whirl {
        ModeShape::whirl(self)
    }

    fn tip_slope(&self) -> f64 {
        ModeShape::tip_slope(self)
    }

    fn tip_twist(&self) -> f64 {
        ModeShape::tip_twist(self)
    }

    fn sampled_shape(&self, points: usize) -> SampledShape {
        let points = points.max(2);
        let l = self.length_m();
        let z_m: Vec<f64> = (0..points)
            .map(|i| l * i as f64 / (points - 1) as f64)
            .collect();
        SampledShape {
            bending_m: z_m.iter().map(|&z| self.bending(z)).collect(),
            torsion_rad: z_m.iter().map(|&z| self.torsion(z)).collect(),
            z_m,
        }
    }
}
