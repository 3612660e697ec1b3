//! Small 3-vector geometry and the model's nodes, shared by the model, the imported
//! matrices, the assembly and the rigid motions.

use crate::StructureError;

/// A node of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Its name.
    pub name: String,
    /// Position \[m\].
    pub position_m: [f64; 3],
}

/// $a \cdot b$.
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// $a \times b$.
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// $|a|$.
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// $s\,a$.
pub(crate) fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// `v` normalised; a zero or non-finite vector is refused naming `field`.
pub(crate) fn unit(v: [f64; 3], field: &str) -> Result<[f64; 3], StructureError> {
    let n = norm(v);
    if !(n.is_finite() && n > 0.0) {
        return Err(StructureError::invalid(
            field,
            "zero vector (an axis needs a direction)",
        ));
    }
    Ok(scale(v, 1.0 / n))
}
