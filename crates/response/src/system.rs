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
    pub gyroscopic_per_unit_speed: DMatrix<f64>,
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
#[derive(Debug, Clone, PartialEq)]
pub struct LinearGyroscopicSystem {
    mass: DMatrix<f64>,
    stiffness: DMatrix<f64>,
    rigid: DMatrix<f64>,
    rigid_labels: Vec<String>,
    dofs: Vec<DofLabel>,
    rotors: Vec<RotorPort>,
    outputs: Vec<Output>,
    /// Damping applied by the analyses.
    pub damping: Damping,
}

fn square(what: &str, m: &DMatrix<f64>, n: usize) -> Result<(), ResponseError> {
    for got in [m.nrows(), m.ncols()] {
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
            let residual = (&stiffness * col).norm() / (knorm * col.norm());
            if residual.is_nan() || residual > 1e-9 {
                return Err(ResponseError::NotRigid { index, residual });
            }
        }
        let outputs = dofs
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let mut row = DVector::zeros(n);
                row[i] = 1.0;
                Output {
                    name: format!("{}.{}", d.node, d.kind),
                    row,
                }
            })
            .collect();
        Ok(LinearGyroscopicSystem {
            mass,
            stiffness,
            rigid,
            rigid_labels,
            dofs,
            rotors,
            outputs,
            damping: Damping::default(),
        })
    }

    /// Number of degrees of freedom.
    pub fn dim(&self) -> usize {
        self.dofs.len()
    }
    /// Mass matrix $M$.
    pub fn mass(&self) -> &DMatrix<f64> {
        &self.mass
    }
    /// Stiffness matrix $K$.
    pub fn stiffness(&self) -> &DMatrix<f64> {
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
    /// The named outputs (every `node.kind`, then the lines of sight added).
    pub fn outputs(&self) -> &[Output] {
        &self.outputs
    }

    /// $\sum_r\Omega_rG_r$ for the speeds given (one per rotor).
    pub fn gyroscopic_at(&self, spins_rad_s: &[f64]) -> DMatrix<f64> {
        let n = self.dim();
        let mut g = DMatrix::zeros(n, n);
        for (r, &w) in self.rotors.iter().zip(spins_rad_s) {
            g += &r.gyroscopic_per_unit_speed * w;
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
                field: field.to_string(),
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
                field: field.to_string(),
                what: "node",
                name: node.to_string(),
                known: nodes.join(", "),
            })
        }
    }

    /// The output named `name`.
    pub fn output(&self, field: &str, name: &str) -> Result<&Output, ResponseError> {
        self.outputs
            .iter()
            .find(|o| o.name == name)
            .ok_or_else(|| ResponseError::UnknownName {
                field: field.to_string(),
                what: "output",
                name: name.to_string(),
                known: self
                    .outputs
                    .iter()
                    .map(|o| o.name.as_str())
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
                field: field.to_string(),
            });
        }
        let mut row = DVector::zeros(self.dim());
        for (k, (out, w)) in terms.iter().enumerate() {
            crate::error::check_range(
                &format!("{field}.terms[{k}]"),
                *w,
                f64::MIN,
                f64::MAX,
                "finite",
            )?;
            row += &self.output(&format!("{field}.terms[{k}]"), out)?.row * *w;
        }
        self.outputs.push(Output {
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
