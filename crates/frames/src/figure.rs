//! Plain data for figures: the example system with its frames (Figures 2.1/2.2) and the
//! mode shapes of section 3.3 (Figure 3.2). No plotting here.

use serde::Serialize;

use crate::hinge::HingeExample;
use crate::mode_shape_constraint::FreeFreeModes;
use crate::{FrameHistory, FramesError};

/// One floating frame drawn on the figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrameAxes {
    /// `tisserand`, `buckens`, `principal_axis`, `rigid_body_mode` or `locally_attached`.
    pub name: &'static str,
    /// Origin in body axes $\hat b$ \[m\].
    pub origin_m: [f64; 2],
    /// Angle $\beta$ of $\hat f_1$ from $\hat b_1$ \[rad\].
    pub beta_rad: f64,
    /// Unit vector $\hat f_1$ in $\hat b$.
    pub f1: [f64; 2],
    /// Unit vector $\hat f_2$ in $\hat b$.
    pub f2: [f64; 2],
}

/// The deformed example at one $\alpha$, in body axes (hinge at the origin).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HingeFigure {
    /// Hinge angle $\alpha$ \[rad\].
    pub alpha_rad: f64,
    /// Body one from the hinge to its free end \[m\].
    pub body_one_m: [[f64; 2]; 2],
    /// Body two from the hinge to its free end \[m\].
    pub body_two_m: [[f64; 2]; 2],
    /// Centre of mass \[m\].
    pub centre_of_mass_m: [f64; 2],
    /// The frames.
    pub frames: Vec<FrameAxes>,
}

/// Sampled mode shapes $\phi(x)$ over $-l/\sqrt2 \le x \le l$ (Figure 3.2).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeShapeFigure {
    /// Stations $x$ \[m\].
    pub x_m: Vec<f64>,
    /// Translation mode.
    pub translation: Vec<f64>,
    /// Rigid rotation $\phi^0 = x/l$.
    pub rotation: Vec<f64>,
    /// Deformational mode $\phi^1$ ($\alpha = 1$).
    pub deformational: Vec<f64>,
}

impl HingeExample {
    /// Figure data at the `k`-th entry of a computed [`FrameHistory`] of this example.
    pub fn figure(&self, history: &FrameHistory, k: usize) -> Result<HingeFigure, FramesError> {
        let alpha = *history
            .parameter
            .get(k)
            .ok_or(FramesError::TooFewElements {
                required: k + 1,
                found: history.parameter.len(),
            })?;
        let l = self.length_m;
        let r = self.hinge_from_centre_m(alpha);
        let cm = [-r[0], -r[1]];
        let axes = |name, origin_m, b: f64| FrameAxes {
            name,
            origin_m,
            beta_rad: b,
            f1: [b.cos(), b.sin()],
            f2: [-b.sin(), b.cos()],
        };
        Ok(HingeFigure {
            alpha_rad: alpha,
            body_one_m: [[0.0, 0.0], [l * alpha.cos(), l * alpha.sin()]],
            body_two_m: [[0.0, 0.0], [-l / std::f64::consts::SQRT_2, 0.0]],
            centre_of_mass_m: cm,
            frames: vec![
                axes("tisserand", cm, history.tisserand_beta_rad[k]),
                axes("buckens", cm, history.buckens_beta_rad[k]),
                axes("principal_axis", cm, history.principal_axis_beta_rad[k]),
                axes("rigid_body_mode", cm, history.rigid_body_mode_beta_rad[k]),
                axes(
                    "locally_attached",
                    [0.0, 0.0],
                    history.locally_attached_beta_rad[k],
                ),
            ],
        })
    }

    /// Mode shapes sampled at `points` stations (>= 2).
    pub fn mode_shape_figure(&self, modes: &FreeFreeModes, points: usize) -> ModeShapeFigure {
        let (a, b) = (-self.length_m / std::f64::consts::SQRT_2, self.length_m);
        let n = points.max(2);
        let x_m: Vec<f64> = (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect();
        let f = |q: &[f64; 3]| x_m.iter().map(|&x| self.mode_value(q, x)).collect();
        ModeShapeFigure {
            translation: f(&modes.translation),
            rotation: f(&modes.rotation),
            deformational: f(&modes.deformational),
            x_m: x_m.clone(),
        }
    }
}
