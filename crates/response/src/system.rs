//! The generic linear gyroscopic system $M\ddot q + (D + \sum_r\Omega_r G_r)\dot q + Kq = f$.
//!
//! # Conventions (stated once)
//!
//! * Global right-handed axes; degree-of-freedom kinds `ux uy uz` (translations \[m\]) and
//!   `rx ry rz` (small rotations \[rad\], right-handed about the global axes), other kinds
//!   (e.g. the twist rate $\psi'$ of a Hermite torsion element) carry no load or output by
//!   direction.
//! * $G_r$ is the gyroscopic matrix of rotor $r$ per unit speed, skew-symmetric; on the
//!   rotations of the rotor's node it is $G_r = -I_S\[a\]_\times$ (the structure schema), so the
//!   gyroscopic force in the equation above is $+\Omega_rG_r\dot q$ on the left-hand side.
//! * Harmonic quantities are complex amplitudes with $e^{+i\omega t}$, $\omega > 0$: the real
//!   signal is $\mathrm{Re}[X e^{i\omega t}]$.
//! * Rigid-body motions are given from geometry (unit translations, unit rotations), never
//!   found from the spectrum; [`LinearGyroscopicSystem::new`] checks $Kr = 0$.

use std::sync::OnceLock;

use gyrobeam_structure::CsrMatrix;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::damping::Damping;
use crate::ResponseError;

/// The label of one degree of freedom: its node and its kind (`ux` ... `rz` or another).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct DofLabel {
    /// Node name.
    pub node: String,
    /// Kind: `ux`, `uy`, `uz`, `rx`, `ry`, `rz`, or a model-specific name.
    pub kind: String,
}

/// The physical degrees of freedom of a node present in the model (global axes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct NodeDofs {
    /// Indices of $u_x, u_y, u_z$ (`None`: the model has no such motion).
    pub translation: [Option<usize>; 3],
    /// Indices of $r_x, r_y, r_z$.
    pub rotation: [Option<usize>; 3],
}

/// A matrix of the system: dense, or sparse as a structure assembles it (a sparse system is
/// never copied densely by the modal analyses; only a direct solve asks for the dense form).
#[derive(Debug, Clone, PartialEq)]
pub enum SystemMatrix {
    /// Dense storage.
    Dense(DMatrix<f64>),
    /// Compressed rows.
    Sparse(CsrMatrix),
}

impl From<DMatrix<f64>> for SystemMatrix {
    fn from(m: DMatrix<f64>) -> Self {
        SystemMatrix::Dense(m)
    }
}

impl From<CsrMatrix> for SystemMatrix {
    fn from(m: CsrMatrix) -> Self {
        SystemMatrix::Sparse(m)
    }
}

impl SystemMatrix {
    /// `(rows, columns)`.
    pub fn shape(&self) -> (usize, usize) {
        match self {
            SystemMatrix::Dense(m) => m.shape(),
            SystemMatrix::Sparse(m) => (m.dim(), m.dim()),
        }
    }

    /// The dense copy.
    pub fn to_dense(&self) -> DMatrix<f64> {
        match self {
            SystemMatrix::Dense(m) => m.clone(),
            SystemMatrix::Sparse(a) => {
                let n = a.dim();
                let mut m = DMatrix::zeros(n, n);
                for (r, c, v) in a.triplets() {
                    m[(r, c)] += v;
                }
                m
            }
        }
    }

    /// $Ax$.
    pub fn mul_vec(&self, x: &DVector<f64>) -> DVector<f64> {
        match self {
            SystemMatrix::Dense(m) => m * x,
            SystemMatrix::Sparse(a) => {
                let mut y = DVector::zeros(a.dim());
                a.mul_vec(x.as_slice(), y.as_mut_slice());
                y
            }
        }
    }

    /// $AX$ for the columns of `x`.
    pub fn mul_mat(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        match self {
            SystemMatrix::Dense(m) => m * x,
            SystemMatrix::Sparse(a) => {
                let mut y = DMatrix::zeros(a.dim(), x.ncols());
                for j in 0..x.ncols() {
                    let col: Vec<f64> = x.column(j).iter().copied().collect();
                    let mut out = vec![0.0; a.dim()];
                    a.mul_vec(&col, &mut out);
                    y.column_mut(j).copy_from_slice(&out);
                }
                y
            }
        }
    }

    /// Frobenius norm.
    pub fn norm(&self) -> f64 {
        match self {
            SystemMatrix::Dense(m) => m.norm(),
            SystemMatrix::Sparse(a) => a.triplets().map(|(_, _, v)| v * v).sum::<f64>().sqrt(),
        }
    }
}

/// A rotor of the model: where it sits, its axis and its gyroscopic matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorPort {
    /// Rotor name.
    pub name: String,
    /// Node the rotor sits on.
    pub node: String,
    /// Unit spin axis (global).
    pub axis: [f64; 3],
    /// Spin inertia $I_S$ \[kg m^2\].
    pub spin_inertia_kg_m2: f64,
    /// Speed the model file gives \[rad/s\] (used when a sweep does not set it).
    pub spin_rad_s: f64,
    /// $G_r$ per unit speed, skew ($n\times n$).
    pub gyroscopic_per_unit_speed: SystemMatrix,
}

/// A named output: $y = c^Tq$ (a node's translation or rotation along a direction, or a
/// line of sight).
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// Name.
    pub name: String,
    /// The row $c$ over the degrees of freedom.
    pub row: DVector<f64>,
}

/// The linear gyroscopic model every analysis of this crate takes.
#[derive(Debug, Clone)]
pub struct LinearGyroscopicSystem {
    mass: SystemMatrix,
    stiffness: SystemMatrix,
    /// Dense copies of a sparse $M$ and $K$, made on first request.
    dense_mass: OnceLock<DMatrix<f64>>,
    dense_stiffness: OnceLock<DMatrix<f64>>,
    rigid: DMatrix<f64>,
    rigid_labels: Vec<String>,
    dofs: Vec<DofLabel>,
    rotors: Vec<RotorPort>,
    lines_of_sight: Vec<Output>,
    /// Damping applied by the analyses.
    pub damping: Damping,
}

impl PartialEq for LinearGyroscopicSystem {
    /// Equal models (the dense copies made on request are not part of the model).
    fn eq(&self, other: &Self) -> bool {
        self.mass == other.mass
            && self.stiffness == other.stiffness
            && self.rigid == other.rigid
            && self.rigid_labels == other.rigid_labels
            && self.dofs == other.dofs
            && self.rotors == other.rotors
            && self.lines_of_sight == other.lines_of_sight
            && self.damping == other.damping
    }
}

fn square(what: &str, m: &SystemMatrix, n: usize) -> Result<(), ResponseError> {
    let (rows, cols) = m.shape();
    for got in [rows, cols] {
        if got != n {
            return Err(ResponseError::DimensionMismatch {
                what: what.to_string(),
                expected: n,
                got,
            });
        }
    }
    Ok(())
}

impl LinearGyroscopicSystem {
    /// Builds and checks a system: `rigid` holds the rigid-body motions as columns (from
    /// geometry: unit translations and rotations; zero columns for a supported structure),
    /// with labels such as `translation_x`, `rotation_y`. Every degree of freedom is also an
    /// output named `node.kind`.
    pub fn new(
        mass: DMatrix<f64>,
        stiffness: DMatrix<f64>,
        rigid: DMatrix<f64>,
        rigid_labels: Vec<String>,
        dofs: Vec<DofLabel>,
        rotors: Vec<RotorPort>,
    ) -> Result<Self, ResponseError> {
        Self::with_matrices(
            mass.into(),
            stiffness.into(),
            rigid,
            rigid_labels,
            dofs,
            rotors,
        )
    }

    /// As [`LinearGyroscopicSystem::new`], with $M$ and $K$ (and the rotors' $G_r$) dense or
    /// sparse: a sparse system keeps its compressed rows, and the analyses that reduce it
    /// ([`crate::structure_modal_model`]) form no $n\times n$ dense matrix.
    pub fn with_matrices(
        mass: SystemMatrix,
        stiffness: SystemMatrix,
        rigid: DMatrix<f64>,
        rigid_labels: Vec<String>,
        dofs: Vec<DofLabel>,
        rotors: Vec<RotorPort>,
    ) -> Result<Self, ResponseError> {
        let n = dofs.len();
        square("mass", &mass, n)?;
        square("stiffness", &stiffness, n)?;
        if rigid.nrows() != n {
            return Err(ResponseError::DimensionMismatch {
                what: "rigid motions".into(),
                expected: n,
                got: rigid.nrows(),
            });
        }
        if rigid_labels.len() != rigid.ncols() {
            return Err(ResponseError::DimensionMismatch {
                what: "rigid labels".into(),
                expected: rigid.ncols(),
                got: rigid_labels.len(),
            });
        }
        for r in &rotors {
            square(
                &format!("rotors.{}.gyroscopic", r.name),
                &r.gyroscopic_per_unit_speed,
                n,
            )?;
        }
        let knorm = stiffness.norm().max(f64::MIN_POSITIVE);
        for (index, col) in rigid.column_iter().enumerate() {
            let residual = stiffness.mul_vec(&col.into_owned()).norm() / (knorm * col.norm());
            if residual.is_nan() || residual > 1e-9 {
                return Err(ResponseError::NotRigid { index, residual });
            }
        }
        Ok(LinearGyroscopicSystem {
            mass,
            stiffness,
            dense_mass: OnceLock::new(),
            dense_stiffness: OnceLock::new(),
            rigid,
            rigid_labels,
            dofs,
            rotors,
            lines_of_sight: Vec::new(),
            damping: Damping::default(),
        })
    }

    /// Number of degrees of freedom.
    pub fn dim(&self) -> usize {
        self.dofs.len()
    }
    /// Mass matrix $M$, dense (a sparse system makes its dense copy on the first call).
    pub fn mass(&self) -> &DMatrix<f64> {
        self.dense_mass.get_or_init(|| self.mass.to_dense())
    }
    /// Stiffness matrix $K$, dense (a sparse system makes its dense copy on the first call).
    pub fn stiffness(&self) -> &DMatrix<f64> {
        self.dense_stiffness
            .get_or_init(|| self.stiffness.to_dense())
    }
    /// $M$ as stored.
    pub fn mass_matrix(&self) -> &SystemMatrix {
        &self.mass
    }
    /// $K$ as stored.
    pub fn stiffness_matrix(&self) -> &SystemMatrix {
        &self.stiffness
    }
    /// Rigid-body motions (columns).
    pub fn rigid_motions(&self) -> &DMatrix<f64> {
        &self.rigid
    }
    /// Labels of the rigid motions.
    pub fn rigid_labels(&self) -> &[String] {
        &self.rigid_labels
    }
    /// Degree-of-freedom labels.
    pub fn dofs(&self) -> &[DofLabel] {
        &self.dofs
    }
    /// The rotors.
    pub fn rotors(&self) -> &[RotorPort] {
        &self.rotors
    }
    /// The lines of sight added ([`LinearGyroscopicSystem::add_line_of_sight`]); every
    /// degree of freedom is an output `node.kind` besides ([`LinearGyroscopicSystem::output`]).
    pub fn lines_of_sight(&self) -> &[Output] {
        &self.lines_of_sight
    }

    /// $\sum_r\Omega_rG_r$ for the speeds given (one per rotor).
    pub fn gyroscopic_at(&self, spins_rad_s: &[f64]) -> DMatrix<f64> {
        let n = self.dim();
        let mut g = DMatrix::zeros(n, n);
        for (r, &w) in self.rotors.iter().zip(spins_rad_s) {
            match &r.gyroscopic_per_unit_speed {
                SystemMatrix::Dense(m) => g += m * w,
                SystemMatrix::Sparse(a) => {
                    for (i, j, v) in a.triplets() {
                        g[(i, j)] += w * v;
                    }
                }
            }
        }
        g
    }

    /// The file speeds of the rotors, with rotor `rotor` (if any) set to `speed_rad_s`.
    pub fn spins_with(&self, rotor: Option<usize>, speed_rad_s: f64) -> Vec<f64> {
        self.rotors
            .iter()
            .enumerate()
            .map(|(i, r)| {
                if Some(i) == rotor {
                    speed_rad_s
                } else {
                    r.spin_rad_s
                }
            })
            .collect()
    }

    /// Index of the rotor named `name`; `field` names the flag for the error.
    pub fn rotor_index(&self, field: &str, name: &str) -> Result<usize, ResponseError> {
        self.rotors
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| ResponseError::UnknownName {
                field: field.into(),
                what: "rotor",
                name: name.to_string(),
                known: self
                    .rotors
                    .iter()
                    .map(|r| r.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// The degrees of freedom of node `node` (`field` names the flag for the error).
    pub fn node_dofs(&self, field: &str, node: &str) -> Result<NodeDofs, ResponseError> {
        let mut out = NodeDofs::default();
        let mut found = false;
        for (i, d) in self.dofs.iter().enumerate() {
            if d.node != node {
                continue;
            }
            found = true;
            match d.kind.as_str() {
                "ux" => out.translation[0] = Some(i),
                "uy" => out.translation[1] = Some(i),
                "uz" => out.translation[2] = Some(i),
                "rx" => out.rotation[0] = Some(i),
                "ry" => out.rotation[1] = Some(i),
                "rz" => out.rotation[2] = Some(i),
                _ => {}
            }
        }
        if found {
            Ok(out)
        } else {
            let mut nodes: Vec<&str> = self.dofs.iter().map(|d| d.node.as_str()).collect();
            nodes.dedup();
            Err(ResponseError::UnknownName {
                field: field.into(),
                what: "node",
                name: node.to_string(),
                known: nodes.join(", "),
            })
        }
    }

    /// The output named `name`: a degree of freedom `node.kind` (a unit row) or a line of
    /// sight.
    pub fn output(&self, field: &str, name: &str) -> Result<Output, ResponseError> {
        if let Some(i) = self.dofs.iter().position(|d| {
            name.len() == d.node.len() + 1 + d.kind.len()
                && name == format!("{}.{}", d.node, d.kind)
        }) {
            let mut row = DVector::zeros(self.dim());
            row[i] = 1.0;
            return Ok(Output {
                name: name.to_string(),
                row,
            });
        }
        self.lines_of_sight
            .iter()
            .find(|o| o.name == name)
            .cloned()
            .ok_or_else(|| ResponseError::UnknownName {
                field: field.into(),
                what: "output",
                name: name.to_string(),
                known: self
                    .dofs
                    .iter()
                    .map(|d| format!("{}.{}", d.node, d.kind))
                    .chain(self.lines_of_sight.iter().map(|o| o.name.clone()))
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    /// Adds a named output $y = \sum_k w_k y_k$ over existing outputs (a line of sight);
    /// `field` names the definition for errors. Needs at least one term.
    pub fn add_line_of_sight(
        &mut self,
        field: &str,
        name: &str,
        terms: &[(String, f64)],
    ) -> Result<(), ResponseError> {
        if terms.is_empty() {
            return Err(ResponseError::EmptyLineOfSight {
                field: field.into(),
            });
        }
        let mut row = DVector::zeros(self.dim());
        for (k, (out, w)) in terms.iter().enumerate() {
            crate::error::check_range(
                format!("{field}.terms[{k}]"),
                *w,
                f64::MIN,
                f64::MAX,
                "finite",
            )?;
            row += &self.output(&format!("{field}.terms[{k}]"), out)?.row * *w;
        }
        self.lines_of_sight.push(Output {
            name: name.to_string(),
            row,
        });
        Ok(())
    }

    /// A load vector: force (`torque = false`) or torque along the global `direction` at
    /// `node`. Components along motions the model lacks are dropped (it cannot respond to
    /// them).
    pub fn node_load(
        &self,
        field: &str,
        node: &str,
        direction: [f64; 3],
        torque: bool,
    ) -> Result<DVector<Complex64>, ResponseError> {
        let d = self.node_dofs(field, node)?;
        let idx = if torque { d.rotation } else { d.translation };
        let mut f = DVector::zeros(self.dim());
        for k in 0..3 {
            if let Some(i) = idx[k] {
                f[i] = Complex64::new(direction[k], 0.0);
            }
        }
        Ok(f)
    }

    /// A complex load $F(u - i s v)$ rotating in the plane normal to `axis` at `node`,
    /// forward (about $+a$) for `sense = 1`, backward for `-1`; $u, v$ are unit vectors with
    /// $u\times v = a$, so the real load is $u\cos\omega t + s\,v\sin\omega t$.
    pub fn rotating_load(
        &self,
        field: &str,
        node: &str,
        axis: [f64; 3],
        sense: f64,
        torque: bool,
    ) -> Result<DVector<Complex64>, ResponseError> {
        let (u, v) = plane_basis(axis);
        let d = self.node_dofs(field, node)?;
        let idx = if torque { d.rotation } else { d.translation };
        let mut f = DVector::zeros(self.dim());
        for k in 0..3 {
            if let Some(i) = idx[k] {
                f[i] = Complex64::new(u[k], -sense * v[k]);
            }
        }
        Ok(f)
    }
}

/// Unit vectors $u, v$ normal to the unit axis $a$ with $u\times v = a$.
pub fn plane_basis(a: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    // Start from the global axis least aligned with a.
    let k = (0..3)
        .min_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
        .unwrap_or(0);
    let mut e = [0.0; 3];
    e[k] = 1.0;
    let dot: f64 = (0..3).map(|i| e[i] * a[i]).sum();
    let mut u = [e[0] - dot * a[0], e[1] - dot * a[1], e[2] - dot * a[2]];
    let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    u.iter_mut().for_each(|x| *x /= n);
    let v = [
        a[1] * u[2] - a[2] * u[1],
        a[2] * u[0] - a[0] * u[2],
        a[0] * u[1] - a[1] * u[0],
    ];
    (u, v)
}
