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

/// Where $|v|$ formed directly is exact to rounding: its squares neither overflow nor
/// fall into the subnormals (the largest component between about $10^{-150}$ and
/// $10^{150}$).
fn plain_norm_ok(n: f64) -> bool {
    n.is_finite() && n > 1e-150 && n < 1e150
}

/// $|v|$ without overflow or underflow: formed directly where that is exact to rounding
/// (every ordinary vector, bit for bit as before), else as $m\,|v/m|$ with $m$ the largest
/// component magnitude. 0 for the zero vector, infinite for a non-finite component.
pub(crate) fn safe_norm(v: [f64; 3]) -> f64 {
    let n = norm(v);
    if plain_norm_ok(n) {
        return n;
    }
    let m = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    if !m.is_finite() {
        return f64::INFINITY;
    }
    if m == 0.0 {
        return 0.0;
    }
    m * norm(v.map(|x| x / m))
}

/// `v` itself if its norm is formed exactly ([`safe_norm`]), else `v` divided by its
/// largest component magnitude (one component $\pm 1$), so that a direction given as
/// `[1e200, 0, 0]` or `[1e-200, 0, 0]` is the x axis. `None` for the zero vector or a
/// non-finite component.
pub(crate) fn direction(v: [f64; 3]) -> Option<[f64; 3]> {
    if plain_norm_ok(norm(v)) {
        return Some(v);
    }
    let m = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    (m.is_finite() && m > 0.0).then(|| v.map(|x| x / m))
}

/// `v` normalised (by way of [`direction`], so any nonzero finite magnitude is a
/// direction); a zero or non-finite vector is refused naming `field`.
pub(crate) fn unit(v: [f64; 3], field: &str) -> Result<[f64; 3], StructureError> {
    let Some(w) = direction(v) else {
        return Err(StructureError::invalid(
            field,
            "zero vector (an axis needs a direction)",
        ));
    };
    Ok(scale(w, 1.0 / norm(w)))
}
