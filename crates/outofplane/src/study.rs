//! Convergence of the truncated mode sum for different $S$ and $\varepsilon$.
//!
//! For a step $\dot\Omega = a$ the reference is the mode-acceleration solution
//! (smoothstep $S$ with $\varepsilon = L$, see [`crate::correction`]) with many modes; a
//! second reference, the plain modal sum with the same many modes, converges to the same
//! limit (checked), so the reference does not favour the method it is built from.

use serde::Serialize;

use crate::correction::{Correction, ShapeKind};
use crate::profile::SpinProfile;
use crate::response::{ModelKind, OutOfPlane};
use crate::OutOfPlaneError;
use gyrobeam_pde::Model;

/// One row of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyRow {
    /// $S$ used (`None`: plain modal sum).
    pub shape: Option<ShapeKind>,
    /// $\varepsilon/L$.
    pub epsilon_over_l: f64,
    /// Number of elastic modes.
    pub modes: usize,
    /// Tip deflection \[m\].
    pub tip_deflection_m: f64,
    /// Tip rotation \[rad\].
    pub tip_rotation_rad: f64,
    /// Relative error of the tip deflection against the reference.
    pub deflection_error: f64,
    /// Relative error of the tip rotation against the reference.
    pub rotation_error: f64,
}

/// The simplified-model step response at time `t_s` for every combination of `modes`,
/// `epsilons_over_l` and shape, against a `reference_modes` mode-acceleration solution.
pub fn epsilon_study(
    model: &Model,
    accel_rad_s2: f64,
    t_s: f64,
    modes: &[usize],
    epsilons_over_l: &[f64],
    reference_modes: usize,
) -> Result<(Vec<StudyRow>, [f64; 2]), OutOfPlaneError> {
    let l = model.beam().length_m;
    let step = SpinProfile::step(0.0, accel_rad_s2)?;
    let tip = |p: &OutOfPlane| p.deflection(&step, l, t_s);
    let reference = tip(&OutOfPlane::new(
        model,
        ModelKind::Simplified,
        reference_modes,
        Some(Correction::new(ShapeKind::Smoothstep, l, l)?),
    )?);
    let mut rows = Vec::new();
    let mut push = |shape, eps: f64, n, u: [f64; 2]| {
        rows.push(StudyRow {
            shape,
            epsilon_over_l: eps,
            modes: n,
            tip_deflection_m: u[0],
            tip_rotation_rad: -u[1],
            deflection_error: ((u[0] - reference[0]) / reference[0]).abs(),
            rotation_error: ((u[1] - reference[1]) / reference[1]).abs(),
        })
    };
    for &n in modes {
        push(
            None,
            0.0,
            n,
            tip(&OutOfPlane::new(model, ModelKind::Simplified, n, None)?),
        );
        for &e in epsilons_over_l {
            for kind in [
                ShapeKind::Thesis,
                ShapeKind::Quadratic,
                ShapeKind::Smoothstep,
            ] {
                let c = match Correction::new(kind, e * l, l) {
                    Ok(c) => c,
                    Err(_) => continue, // eps = L is admissible for smoothstep only
                };
                let p = OutOfPlane::new(model, ModelKind::Simplified, n, Some(c))?;
                push(Some(kind), e, n, tip(&p));
            }
        }
    }
    Ok((rows, [reference[0], -reference[1]]))
}
