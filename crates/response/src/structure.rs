//! Adapter: a general structure (`gyrobeam_structure`, the model-file schema) as a
//! [`LinearGyroscopicSystem`].
//!
//! The assembled $M$, $K$ and $G_r$ per unit speed (rotors, then CMGs) are taken as they
//! are (dense copies: the dense modal reduction of [`crate::ModalModel::new`] bounds the
//! size to a few thousand degrees of freedom). Degrees of freedom are labelled by node name
//! (`beam#point` for points inside a member) and `ux` ... `rz`, CMG gimbal angles as
//! `CMG.gimbal`. The rigid motions are the structure's own ([`gyrobeam_structure::RigidModes`],
//! from geometry and mass, already M-orthonormal), labelled `rigid1` ...; their state-space
//! amplitudes are therefore in M-normalised units (kg^{1/2} m). The CMG servo damping of
//! the assembly is not carried over (damping here is modal or Rayleigh only).

use nalgebra::DMatrix;

use gyrobeam_structure::{AssembledSystem, Coordinate, CsrMatrix, RigidModes, StructureModel};

use crate::system::{DofLabel, LinearGyroscopicSystem, RotorPort};
use crate::ResponseError;

fn dense(a: &CsrMatrix) -> DMatrix<f64> {
    let n = a.dim();
    let mut m = DMatrix::zeros(n, n);
    for (r, c, v) in a.triplets() {
        m[(r, c)] += v;
    }
    m
}

/// The structure `model` as a system (rotor and CMG speeds from the file).
pub fn structure_system(model: &StructureModel) -> Result<LinearGyroscopicSystem, ResponseError> {
    let sys = AssembledSystem::new(model);
    let rigid = RigidModes::new(model, &sys);
    const KINDS: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];
    let dofs = sys
        .coordinates
        .iter()
        .map(|c| match *c {
            Coordinate::Node { point, dof } => {
                let p = &sys.points[point];
                let node = match (p.node, p.beam) {
                    (Some(i), _) => model.nodes()[i].name.clone(),
                    (None, Some(b)) => format!("{}#{point}", model.beams()[b].name),
                    (None, None) => format!("#{point}"),
                };
                DofLabel {
                    node,
                    kind: KINDS[dof.index()].into(),
                }
            }
            Coordinate::Gimbal { cmg } => DofLabel {
                node: model.cmgs()[cmg].name.clone(),
                kind: "gimbal".into(),
            },
        })
        .collect();
    let mut rotors = Vec::new();
    for (i, r) in model.rotors().iter().enumerate() {
        rotors.push(RotorPort {
            name: r.name.clone(),
            node: model.nodes()[r.node].name.clone(),
            axis: r.axis,
            spin_inertia_kg_m2: r.spin_inertia_kg_m2,
            spin_rad_s: r.spin_rad_s,
            gyroscopic_per_unit_speed: dense(&sys.gyroscopic[i]),
        });
    }
    let nr = model.rotors().len();
    for (j, c) in model.cmgs().iter().enumerate() {
        rotors.push(RotorPort {
            name: c.name.clone(),
            node: model.nodes()[c.node].name.clone(),
            axis: c.spin_axis,
            spin_inertia_kg_m2: c.spin_inertia_kg_m2,
            spin_rad_s: c.spin_rad_s,
            gyroscopic_per_unit_speed: dense(&sys.gyroscopic[nr + j]),
        });
    }
    let labels = (1..=rigid.count()).map(|k| format!("rigid{k}")).collect();
    LinearGyroscopicSystem::new(
        dense(&sys.mass),
        dense(&sys.stiffness),
        rigid.vectors.clone(),
        labels,
        dofs,
        rotors,
    )
}
