//! A structure's own mass and stiffness read from Matrix Market files (the model file's
//! `imported` key), checked before any solver sees them.
//!
//! The contract (the model-file schema): `M` and `K` are the structure's own matrices,
//! unconstrained and without the attachments (rigid bodies, rotors, CMGs and supports are
//! named in the model file and attach to the imported nodes by name); `dofs.csv` gives
//! the node, global dof and node position of every matrix row. The checks:
//! * the files parse (every error names the model key, the file and the line);
//! * `M`, `K` and the dof table have one size;
//! * both matrices are symmetric (within [`crate::SYMMETRY_TOLERANCE`] for `general` files);
//! * the six rigid motions built from the dof positions ($u = e_j$; $u = e_j\times x$,
//!   $\theta = e_j$) are free of strain: $\|K r_j\|_\infty \le$ [`RIGID_STRAIN_TOLERANCE`]
//!   $\|K\|_\infty\|r_j\|_\infty$ (a constrained matrix, or positions that do not belong to
//!   the matrix, fail here);
//! * nothing else is: with the six dofs of one node fixed (a statically determinate
//!   support), the rest of $K$ must have a Cholesky factor whose pivots stay above
//!   [`PIVOT_TOLERANCE`] times their diagonal entries (a mechanism or a negative stiffness
//!   fails here, naming the dof where the factor broke down). Skipped when no node carries
//!   all six dofs;
//! * the assembled mass, attachments included, is positive definite (checked by the model,
//!   which names the imported dof where it is not).

use std::collections::HashMap;
use std::path::Path;

use crate::geometry::{cross, Node};
use crate::import::{read_dof_table, read_matrix_market_sized, DofRow};
use crate::ldlt::SparseLdlt;
use crate::sparse::CsrMatrix;
use crate::spec::{Dof, ImportedSpec};
use crate::StructureError;

/// Largest relative strain of a rigid motion accepted in an imported $K$.
pub const RIGID_STRAIN_TOLERANCE: f64 = 1e-6;

/// Smallest Cholesky pivot, relative to its diagonal entry, of an imported $K$ supported
/// at one node.
pub const PIVOT_TOLERANCE: f64 = 1e-10;

/// Imported structure matrices on their own rows (the order of `dofs.csv`).
#[derive(Debug, Clone, PartialEq)]
pub struct ImportedStructure {
    /// The imported nodes, in order of first appearance in `dofs.csv`.
    pub nodes: Vec<Node>,
    /// For each matrix row: the index into `nodes` and the dof.
    pub rows: Vec<(usize, Dof)>,
    /// Mass matrix.
    pub mass: CsrMatrix,
    /// Stiffness matrix.
    pub stiffness: CsrMatrix,
    /// `dofs.csv` line of each row.
    lines: Vec<usize>,
    /// File names as given in the model file.
    files: ImportedSpec,
}

fn read(field: &str, dir: &Path, name: &str) -> Result<String, StructureError> {
    let path = dir.join(name);
    crate::limits::read_text(&path).map_err(|message| StructureError::Io {
        field: field.into(),
        path: path.display().to_string(),
        message,
    })
}

impl ImportedStructure {
    /// Reads and checks the files of `spec`, relative to `dir`.
    pub fn read(spec: &ImportedSpec, dir: &Path) -> Result<Self, StructureError> {
        let (mf, kf, df) = (
            "imported.mass_matrix",
            "imported.stiffness_matrix",
            "imported.dofs",
        );
        let (mass, m_line) =
            read_matrix_market_sized(&read(mf, dir, &spec.mass_matrix)?, mf, &spec.mass_matrix)?;
        let (stiffness, k_line) = read_matrix_market_sized(
            &read(kf, dir, &spec.stiffness_matrix)?,
            kf,
            &spec.stiffness_matrix,
        )?;
        let table = read(df, dir, &spec.dofs)?;
        let dof_rows = read_dof_table(&table, df, &spec.dofs)?;
        if stiffness.dim() != mass.dim() {
            return Err(StructureError::invalid(
                kf,
                format!(
                    "{} line {k_line}: {n} x {n}, but {} is {m} x {m} (line {m_line})",
                    spec.stiffness_matrix,
                    spec.mass_matrix,
                    n = stiffness.dim(),
                    m = mass.dim()
                ),
            ));
        }
        if dof_rows.len() != mass.dim() {
            let last = dof_rows.last().map_or(1, |r| r.line);
            return Err(StructureError::invalid(
                df,
                format!(
                    "{} line {last}: {} rows, but the matrices are {n} x {n}",
                    spec.dofs,
                    dof_rows.len(),
                    n = mass.dim()
                ),
            ));
        }
        let mut index: HashMap<&str, usize> = HashMap::new();
        let mut nodes = Vec::new();
        let mut rows = Vec::with_capacity(dof_rows.len());
        for DofRow {
            node,
            dof,
            position_m,
            ..
        } in &dof_rows
        {
            let i = *index.entry(node.as_str()).or_insert_with(|| {
                nodes.push(Node {
                    name: node.clone(),
                    position_m: *position_m,
                });
                nodes.len() - 1
            });
            rows.push((i, *dof));
        }
        let out = ImportedStructure {
            nodes,
            rows,
            mass,
            stiffness,
            lines: dof_rows.iter().map(|r| r.line).collect(),
            files: spec.clone(),
        };
        out.check_rigid_motions()?;
        out.check_mechanisms()?;
        Ok(out)
    }

    /// The `dofs.csv` line of matrix row `row`.
    pub fn line(&self, row: usize) -> usize {
        self.lines[row]
    }

    /// `(node, dof) at dofs.csv line L` for messages.
    pub(crate) fn describe(&self, row: usize) -> String {
        let (node, dof) = self.rows[row];
        format!(
            "dof ({}, {}), {} line {}",
            self.nodes[node].name,
            dof.name(),
            self.files.dofs,
            self.lines[row]
        )
    }

    /// Which of node `node`'s six dofs the matrices have.
    pub fn node_dofs(&self, node: usize) -> [bool; 6] {
        let mut d = [false; 6];
        for &(n, dof) in &self.rows {
            if n == node {
                d[dof.index()] = true;
            }
        }
        d
    }

    fn check_rigid_motions(&self) -> Result<(), StructureError> {
        let k = &self.stiffness;
        let norm_k = (0..k.dim())
            .map(|r| k.row(r).map(|(_, v)| v.abs()).sum::<f64>())
            .fold(0.0f64, f64::max);
        if norm_k == 0.0 {
            return Err(StructureError::invalid(
                "imported.stiffness_matrix",
                format!("{}: all entries are zero", self.files.stiffness_matrix),
            ));
        }
        let names = [
            "translation along x",
            "translation along y",
            "translation along z",
            "rotation about x",
            "rotation about y",
            "rotation about z",
        ];
        let mut r = vec![0.0; k.dim()];
        let mut kr = vec![0.0; k.dim()];
        for (j, name) in names.iter().enumerate() {
            for (row, &(node, dof)) in self.rows.iter().enumerate() {
                let x = self.nodes[node].position_m;
                let d = dof.index();
                let mut e = [0.0; 3];
                e[j % 3] = 1.0;
                r[row] = match (j < 3, d < 3) {
                    (true, true) => e[d],
                    (true, false) => 0.0,
                    (false, true) => cross(e, x)[d],
                    (false, false) => e[d - 3],
                };
            }
            let size = r.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            if size == 0.0 {
                continue; // e.g. rotations on a model without rotation dofs at one point
            }
            k.mul_vec(&r, &mut kr);
            let strain = kr.iter().fold(0.0f64, |a, v| a.max(v.abs())) / (norm_k * size);
            if strain > RIGID_STRAIN_TOLERANCE {
                return Err(StructureError::invalid(
                    "imported.stiffness_matrix",
                    format!(
                        "{}: the rigid {name} strains the structure (|K r| = {strain:.1e} |K| |r|): the matrix is constrained or {} positions do not belong to it (import the unconstrained matrices and name supports under `supports`)",
                        self.files.stiffness_matrix, self.files.dofs
                    ),
                ));
            }
        }
        Ok(())
    }

    fn check_mechanisms(&self) -> Result<(), StructureError> {
        let n = self.rows.len();
        let Some(base) = (0..self.nodes.len()).find(|&i| self.node_dofs(i) == [true; 6]) else {
            return Ok(());
        };
        let keep: Vec<usize> = (0..n).filter(|&r| self.rows[r].0 != base).collect();
        if keep.is_empty() {
            return Ok(());
        }
        let mut local = vec![usize::MAX; n];
        for (i, &r) in keep.iter().enumerate() {
            local[r] = i;
        }
        let t = self
            .stiffness
            .triplets()
            .filter(|&(r, c, _)| local[r] != usize::MAX && local[c] != usize::MAX)
            .map(|(r, c, v)| (local[r], local[c], v))
            .collect();
        let a = CsrMatrix::from_triplets(keep.len(), t);
        match SparseLdlt::factor_checked(&a, PIVOT_TOLERANCE) {
            Ok(_) => Ok(()),
            Err(p) => Err(StructureError::invalid(
                "imported.stiffness_matrix",
                format!(
                    "{}: singular or indefinite beyond the rigid motions (a mechanism or a negative stiffness; supported at node \"{}\", the factor breaks down at {})",
                    self.files.stiffness_matrix,
                    self.nodes[base].name,
                    self.describe(keep[p])
                ),
            )),
        }
    }
}
