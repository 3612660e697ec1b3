//! The locally attached frame: axes that follow a sub-body (section 2.3).
//!
//! For a rigid sub-body the frame is that sub-body's own axes; for a deformable one it
//! is the best-fit (Buckens-type, see [`crate::buckens::fit_angle`]) frame of the chosen
//! elements about their own centroid. For the section 2.4 example attached to body two
//! the angle is identically zero (the body axes $\hat b$ are that frame).

use crate::body::{DeformationPath, PlanarBody};
use crate::buckens::fit_angle;
use crate::track::tracked;
use crate::FramesError;

/// Angles \[rad\] of the frame attached to the elements `subset`, at each of `at`.
pub fn angles(
    body: &PlanarBody,
    path: &dyn DeformationPath,
    subset: &[usize],
    at: &[f64],
) -> Result<Vec<f64>, FramesError> {
    if subset.len() < 2 {
        return Err(FramesError::TooFewElements {
            required: 2,
            found: subset.len(),
        });
    }
    tracked(
        &|s| Ok(fit_angle(body, path, subset, s)),
        at,
        std::f64::consts::TAU,
        16,
    )
}
