//! Matrix Market export of an assembled structure: `M.mtx`, `K.mtx`, `G_<part>.mtx` (per
//! unit speed of each rotor / CMG) and `dofs.csv` (`node,dof,x_m,y_m,z_m`, one row per
//! matrix row). Points inside beam members are named `<member>#<k>` (k = 1.. from the
//! member's `from` end); a CMG's gimbal angle is the row `<cmg>,gimbal,...` at its node.
//!
//! [`export_structure_files`] writes the structure alone (beams and imported matrices,
//! unconstrained, no attachments): exactly what the model file's `imported` key reads,
//! with a `model.json` that imports it and attaches the original rigid bodies, rotors,
//! CMGs and supports again.

use std::fmt::Write as _;

use crate::assembly::{AssembledSystem, Coordinate};
use crate::model::StructureModel;
use crate::sparse::CsrMatrix;
use crate::spec::{ImportedSpec, StructureSpec};
use crate::StructureError;

/// A matrix in Matrix Market coordinate form: `symmetric` writes the lower triangle of a
/// symmetric matrix, otherwise every stored entry (`general`).
pub fn matrix_market(a: &CsrMatrix, symmetric: bool) -> String {
    let entries: Vec<(usize, usize, f64)> = a
        .triplets()
        .filter(|&(r, c, v)| v != 0.0 && (!symmetric || c <= r))
        .collect();
    let mut s = format!(
        "%%MatrixMarket matrix coordinate real {}\n{} {} {}\n",
        if symmetric { "symmetric" } else { "general" },
        a.dim(),
        a.dim(),
        entries.len()
    );
    for (r, c, v) in entries {
        let _ = writeln!(s, "{} {} {:e}", r + 1, c + 1, v);
    }
    s
}

/// The name of every mesh point of `sys` (`sys.points` order): a model node by its name,
/// a point inside a member as `<member>#<k>`, k = 1, 2, ... counted along that member.
/// These are the names of `dofs.csv` and of the response outputs (`<name>.ux` ...).
pub fn point_names(model: &StructureModel, sys: &AssembledSystem) -> Vec<String> {
    let mut counter = vec![0usize; model.beams().len()];
    sys.points
        .iter()
        .enumerate()
        .map(|(j, p)| match (p.node, p.beam) {
            (Some(i), _) => model.nodes()[i].name.clone(),
            (None, Some(b)) => {
                counter[b] += 1;
                format!("{}#{}", model.beams()[b].name, counter[b])
            }
            // Not built by the assembly (every point is a node or inside a member).
            (None, None) => format!("#{}", j + 1),
        })
        .collect()
}

/// The `dofs.csv` table of the coordinates of `sys`.
pub fn dof_table(model: &StructureModel, sys: &AssembledSystem) -> String {
    let names = point_names(model, sys);
    let mut s = String::from("node,dof,x_m,y_m,z_m\n");
    for c in &sys.coordinates {
        let (name, dof, x) = match *c {
            Coordinate::Node { point, dof } => (
                names[point].clone(),
                dof.name(),
                sys.points[point].position_m,
            ),
            Coordinate::Gimbal { cmg } => {
                let cm = &model.cmgs()[cmg];
                (cm.name.clone(), "gimbal", model.nodes()[cm.node].position_m)
            }
        };
        let _ = writeln!(s, "{name},{dof},{},{},{}", x[0], x[1], x[2]);
    }
    s
}

/// Every file of the export as `(file name, content)`.
pub fn export_files(model: &StructureModel, sys: &AssembledSystem) -> Vec<(String, String)> {
    let mut out = vec![
        ("M.mtx".to_string(), matrix_market(&sys.mass, true)),
        ("K.mtx".to_string(), matrix_market(&sys.stiffness, true)),
    ];
    for (name, g) in model.spinner_names().iter().zip(&sys.gyroscopic) {
        out.push((format!("G_{name}.mtx"), matrix_market(g, false)));
    }
    if sys.damping.triplets().any(|(_, _, v)| v != 0.0) {
        out.push(("D.mtx".to_string(), matrix_market(&sys.damping, true)));
    }
    out.push(("dofs.csv".to_string(), dof_table(model, sys)));
    out
}

/// The structure-only export of `model` as `(file name, content)`: `M.mtx`, `K.mtx` of
/// the structure's own beams and imported matrices (no rigid bodies, rotors, CMGs; no
/// supports: every dof free), `dofs.csv`, and `model.json`, a model file that imports
/// them and attaches the rigid bodies, rotors, CMGs and supports of `model` again (same
/// node names), so that it describes the same system.
pub fn export_structure_files(
    model: &StructureModel,
) -> Result<Vec<(String, String)>, StructureError> {
    let bare = model.without_attachments().ok_or_else(|| {
        StructureError::invalid(
            "beams",
            "empty: a model without beams or imported matrices has no structure of its own to export",
        )
    })?;
    let sys = AssembledSystem::new(&bare);
    let spec = model.spec();
    let attach = StructureSpec {
        rigid_bodies: spec.rigid_bodies.clone(),
        rotors: spec.rotors.clone(),
        cmgs: spec.cmgs.clone(),
        supports: spec.supports.clone(),
        imported: Some(ImportedSpec {
            mass_matrix: "M.mtx".into(),
            stiffness_matrix: "K.mtx".into(),
            dofs: "dofs.csv".into(),
        }),
        ..StructureSpec::default()
    };
    let mut json = serde_json::to_string_pretty(&attach).expect("plain data serialises");
    json.push('\n');
    Ok(vec![
        ("M.mtx".to_string(), matrix_market(&sys.mass, true)),
        ("K.mtx".to_string(), matrix_market(&sys.stiffness, true)),
        ("dofs.csv".to_string(), dof_table(&bare, &sys)),
        ("model.json".to_string(), json),
    ])
}
