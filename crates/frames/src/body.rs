//! A planar deformable body as mass elements, and deformation paths through which it moves.
//!
//! All vectors are components in the *body reference axes* $\hat b$ (for the section 2.4
//! example: axes fixed in body two, origin at the hinge). A floating frame $f$ is then
//! described by its angle $\beta$ from $\hat b_1$ to $\hat f_1$ (positive anticlockwise),
//! exactly as in Figure 2.2 of the thesis.

use serde::{Deserialize, Serialize};

use crate::FramesError;

/// One point mass of a discretised body: undeformed station $\bar\rho$ and mass $dm$.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassElement {
    /// Undeformed position, first component \[m\].
    pub x_m: f64,
    /// Undeformed position, second component \[m\].
    pub y_m: f64,
    /// Mass \[kg\].
    pub mass_kg: f64,
}

/// A planar body: mass elements in their undeformed positions (eq. 2.10, $\bar\rho$).
///
/// Continuous bodies are represented exactly for every quantity in this crate (all are
/// quadratic in position) by placing elements at Gauss-Legendre points with the Gauss
/// weights as masses; see [`crate::hinge::HingeExample::body`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanarBody {
    /// The elements.
    pub elements: Vec<MassElement>,
}

/// Mass properties of a configuration about its centre of mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Total mass $\mathcal M$ \[kg\].
    pub mass_kg: f64,
    /// Centre of mass $\frac1{\mathcal M}\int\rho\,dm$ \[m\].
    pub centre_m: [f64; 2],
    /// Second moments $\int \rho_i\rho_j\,dm$ about the centre, `[xx, yy, xy]` [kg m^2].
    pub second_moments_kg_m2: [f64; 3],
}

impl MassProperties {
    /// Polar moment of inertia $I_{33} = \int(\rho_1^2+\rho_2^2)\,dm$ about the centre [kg m^2].
    pub fn polar_kg_m2(&self) -> f64 {
        self.second_moments_kg_m2[0] + self.second_moments_kg_m2[1]
    }
}

impl PlanarBody {
    /// Validates and builds a body: at least two elements, finite positions, masses $> 0$.
    pub fn new(elements: Vec<MassElement>) -> Result<Self, FramesError> {
        if elements.len() < 2 {
            return Err(FramesError::TooFewElements {
                required: 2,
                found: elements.len(),
            });
        }
        for (i, e) in elements.iter().enumerate() {
            finite(&format!("elements[{i}].x_m"), e.x_m)?;
            finite(&format!("elements[{i}].y_m"), e.y_m)?;
            if !(e.mass_kg.is_finite() && e.mass_kg > 0.0) {
                return Err(FramesError::InvalidValue {
                    field: format!("elements[{i}].mass_kg"),
                    value: e.mass_kg,
                    requirement: "finite and > 0",
                });
            }
        }
        Ok(PlanarBody { elements })
    }

    /// Number of elements.
    pub fn len(&self) -> usize {
        self.elements.len()
    }

    /// Always false for a validated body.
    pub fn is_empty(&self) -> bool {
        self.elements.is_empty()
    }

    /// Positions $\bar\rho + u$ of the elements for displacements `u`.
    pub fn positions(&self, u: &[[f64; 2]]) -> Vec<[f64; 2]> {
        self.elements
            .iter()
            .zip(u)
            .map(|(e, d)| [e.x_m + d[0], e.y_m + d[1]])
            .collect()
    }

    /// The undeformed positions $\bar\rho$.
    pub fn stations(&self) -> Vec<[f64; 2]> {
        self.elements.iter().map(|e| [e.x_m, e.y_m]).collect()
    }

    /// Mass properties of the configuration with element positions `r` (eq. 2.22, 2.7).
    pub fn mass_properties(&self, r: &[[f64; 2]]) -> MassProperties {
        mass_properties(&self.masses(), r)
    }

    /// The element masses.
    pub fn masses(&self) -> Vec<f64> {
        self.elements.iter().map(|e| e.mass_kg).collect()
    }
}

/// Mass properties of point masses `m` at positions `r`.
pub fn mass_properties(m: &[f64], r: &[[f64; 2]]) -> MassProperties {
    let total: f64 = m.iter().sum();
    let mut c = [0.0; 2];
    for (mi, ri) in m.iter().zip(r) {
        c[0] += mi * ri[0];
        c[1] += mi * ri[1];
    }
    c[0] /= total;
    c[1] /= total;
    let mut s = [0.0; 3];
    for (mi, ri) in m.iter().zip(r) {
        let (x, y) = (ri[0] - c[0], ri[1] - c[1]);
        s[0] += mi * x * x;
        s[1] += mi * y * y;
        s[2] += mi * x * y;
    }
    MassProperties {
        mass_kg: total,
        centre_m: c,
        second_moments_kg_m2: s,
    }
}

fn finite(field: &str, v: f64) -> Result<(), FramesError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(FramesError::InvalidValue {
            field: field.to_string(),
            value: v,
            requirement: "finite",
        })
    }
}

/// A one-parameter deformation path $u(s)$, $s \in [0, s_{end}]$, with $u(0) = 0$.
///
/// The Tisserand constraint (eq. 2.16) is a Pfaffian form in the deformation rates; its
/// integral depends on the path, so a path (not just an end state) is needed.
pub trait DeformationPath {
    /// The last parameter value $s_{end}$.
    fn end(&self) -> f64;
    /// Writes the displacements $u(s)$ of every element (components in $\hat b$) into `out`.
    fn displacement(&self, s: f64, out: &mut [[f64; 2]]);
    /// Writes the path tangent $du/ds$ into `out`.
    fn tangent(&self, s: f64, out: &mut [[f64; 2]]);
    /// Parameter values at which the tangent may jump (segment ends); the integrator
    /// never steps across one. Empty for smooth paths.
    fn breakpoints(&self) -> Vec<f64> {
        Vec::new()
    }
}

/// A path through given displacement states, linear between them: state $k$ is at $s = k$
/// and state 0 is the undeformed body (not listed).
#[derive(Debug, Clone, PartialEq)]
pub struct PiecewiseLinearPath {
    states: Vec<Vec<[f64; 2]>>,
}

impl PiecewiseLinearPath {
    /// Builds the path $0 \to$ `states[0]` $\to$ `states[1]` ... for a body of `n` elements.
    pub fn new(n: usize, states: Vec<Vec<[f64; 2]>>) -> Result<Self, FramesError> {
        if states.is_empty() {
            return Err(FramesError::TooFewElements {
                required: 1,
                found: 0,
            });
        }
        for (k, st) in states.iter().enumerate() {
            if st.len() != n {
                return Err(FramesError::LengthMismatch {
                    field: format!("path[{k}].displacements_m"),
                    found: st.len(),
                    expected: n,
                });
            }
            for (i, d) in st.iter().enumerate() {
                for (c, v) in d.iter().enumerate() {
                    finite(&format!("path[{k}].displacements_m[{i}][{c}]"), *v)?;
                }
            }
        }
        let mut all = vec![vec![[0.0; 2]; n]];
        all.extend(states);
        Ok(PiecewiseLinearPath { states: all })
    }

    fn segment(&self, s: f64) -> (usize, f64) {
        let last = self.states.len() - 2;
        let k = (s.floor().max(0.0) as usize).min(last);
        (k, s - k as f64)
    }
}

impl DeformationPath for PiecewiseLinearPath {
    fn end(&self) -> f64 {
        (self.states.len() - 1) as f64
    }
    fn displacement(&self, s: f64, out: &mut [[f64; 2]]) {
        let (k, t) = self.segment(s);
        for (i, o) in out.iter_mut().enumerate() {
            let (a, b) = (self.states[k][i], self.states[k + 1][i]);
            *o = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        }
    }
    fn tangent(&self, s: f64, out: &mut [[f64; 2]]) {
        let (k, _) = self.segment(s);
        for (i, o) in out.iter_mut().enumerate() {
            let (a, b) = (self.states[k][i], self.states[k + 1][i]);
            *o = [b[0] - a[0], b[1] - a[1]];
        }
    }
    fn breakpoints(&self) -> Vec<f64> {
        (1..self.states.len() - 1).map(|k| k as f64).collect()
    }
}

/// The JSON body file of `gyrobeam frames --body FILE`.
///
/// ```json
/// {"elements": [{"x_m": -1.0, "y_m": 0.0, "mass_kg": 2.0}, ...],
///  "attached": [0, 1],
///  "path": [{"displacements_m": [[0.0, 0.0], [0.0, 0.01], ...]}, ...]}
/// ```
///
/// `attached` lists the elements of the sub-body the locally attached frame follows
/// (default: all elements, i.e. the best-fit frame of the whole body); `path` lists the
/// deformed states, reached in order from the undeformed body along straight lines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BodyFile {
    /// Undeformed mass elements.
    pub elements: Vec<MassElement>,
    /// Indices of the elements the locally attached frame follows.
    #[serde(default)]
    pub attached: Option<Vec<usize>>,
    /// Deformed states along the path.
    pub path: Vec<PathState>,
}

/// One deformed state of a [`BodyFile`] path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathState {
    /// Displacement of each element, components in $\hat b$ \[m\].
    pub displacements_m: Vec<[f64; 2]>,
}

impl BodyFile {
    /// Parses and validates a body file, returning the body, the path and the attached set.
    pub fn parse(text: &str) -> Result<(PlanarBody, PiecewiseLinearPath, Vec<usize>), FramesError> {
        let f: BodyFile = serde_json::from_str(text).map_err(|e| FramesError::Parse {
            field: "body".into(),
            message: format!("line {}, column {}: {e}", e.line(), e.column()),
        })?;
        let n = f.elements.len();
        let body = PlanarBody::new(f.elements)?;
        let path =
            PiecewiseLinearPath::new(n, f.path.into_iter().map(|p| p.displacements_m).collect())?;
        let attached = f.attached.unwrap_or_else(|| (0..n).collect());
        if attached.len() < 2 {
            return Err(FramesError::TooFewElements {
                required: 2,
                found: attached.len(),
            });
        }
        for (k, &i) in attached.iter().enumerate() {
            if i >= n {
                return Err(FramesError::InvalidValue {
                    field: format!("attached[{k}]"),
                    value: i as f64,
                    requirement: "an element index",
                });
            }
        }
        // A frame fitted to elements that all sit at one station has no direction.
        let stations = body.stations();
        let first = stations[attached[0]];
        let spread = attached
            .iter()
            .map(|&i| (stations[i][0] - first[0]).hypot(stations[i][1] - first[1]))
            .fold(0.0, f64::max);
        if spread.is_nan() || spread <= 0.0 {
            return Err(FramesError::InvalidValue {
                field: "attached".into(),
                value: spread,
                requirement: "elements at two or more distinct stations (spread > 0 m)",
            });
        }
        Ok((body, path, attached))
    }
}
