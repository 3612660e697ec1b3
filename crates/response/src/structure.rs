//! Adapter: a general structure (`gyrobeam_structure`, the model-file schema) as a
//! [`LinearGyroscopicSystem`].
//!
//! The assembled $M$, $K$ and $G_r$ per unit speed (rotors, then CMGs) are kept sparse as
//! assembled ([`crate::system::SystemMatrix::Sparse`]): the sparse reduction of
//! [`structure_modal_model`] forms no $n\times n$ dense matrix; only the dense modal
//! reduction of [`crate::ModalModel::new`] and a direct solve make dense copies. Degrees of
//! freedom are labelled by node name (`<member>#<k>` for the k-th point inside a member, as
//! in `dofs.csv`: [`gyrobeam_structure::point_names`]) and `ux` ... `rz`, CMG gimbal angles as
//! `CMG.gimbal`. The rigid motions of a free structure (no supports) are its unit motions
//! about the centre of mass ([`gyrobeam_structure::MeanAxes`], from geometry and mass),
//! labelled `x_cm y_cm z_cm` \[m\], `theta_x theta_y theta_z` \[rad\] and `CMG.gimbal` for a
//! free gimbal: the rigid amplitudes of the modal model and the state space are then the
//! Tisserand frame coordinates of eq. 4.54, $a = (R_g^TMR_g)^{-1}R_g^TMq$. The M-orthonormal
//! basis the reduction works in ([`gyrobeam_structure::RigidModes`]) is $R = R_gT$ with the
//! exact $T$ of [`crate::modal::rigid_scale_of`]. A supported structure keeps the
//! M-orthonormal motions that survive its supports (`rigid1` ..., M-normalised units; none
//! when the supports hold the body). The CMG servo damping of the assembly is not carried
//! over (damping here is modal or Rayleigh only).

use nalgebra::DMatrix;

use gyrobeam_structure::{
    point_names, AssembledSystem, Coordinate, CsrMatrix, FeOptions, MeanAxes, RigidModes,
    SparseLdlt, StructureAnalysis, StructureModel,
};

use crate::damping::{Damping, ModalDamping};
use crate::modal::{rigid_scale_of, Flexibility, ModalModel};
use crate::system::{DofLabel, LinearGyroscopicSystem, RotorPort};
use crate::ResponseError;

/// The structure `model` as a system (rotor and CMG speeds from the file).
/// The damping and lines of sight of the model file are applied
/// ([`gyrobeam_structure::DampingSpec`], [`gyrobeam_structure::LineOfSightSpec`]).
pub fn structure_system(model: &StructureModel) -> Result<LinearGyroscopicSystem, ResponseError> {
    Ok(StructureParts::new(model)?.system)
}

/// Frozen elastic modes a structure's modal model keeps when the caller names none (the
/// command line's `--modes` default for structures and Python's `modes=None`; all of them
/// for a structure with fewer); the rest enter as the static correction.
pub const STRUCTURE_MODES: usize = 60;

/// A structure assembled once: its system ([`structure_system`]) and the assembly and
/// rigid motions its sparse reduction starts from, so that a caller that needs the system
/// before the modal model (to check names and speeds, or set damping) does not assemble
/// the model a second time in [`structure_modal_model`].
#[derive(Debug, Clone)]
pub struct StructureParts {
    /// The system, as [`structure_system`] gives it.
    pub system: LinearGyroscopicSystem,
    assembled: AssembledSystem,
    rigid: RigidModes,
}

impl StructureParts {
    /// Assembles `model` and finds its rigid motions.
    pub fn new(model: &StructureModel) -> Result<Self, ResponseError> {
        let assembled = AssembledSystem::new(model);
        assembled.check_moves()?;
        let rigid = RigidModes::new(model, &assembled);
        let system = system_of(model, &assembled, &rigid)?;
        Ok(StructureParts {
            system,
            assembled,
            rigid,
        })
    }

    /// The elastic modes the structure has: its coordinates less its rigid motions (the
    /// most [`StructureParts::modal_model`] keeps).
    pub fn elastic_modes(&self) -> usize {
        self.system.dim().saturating_sub(self.rigid.count())
    }

    /// The modes to keep for a request of `modes` (`None`: [`STRUCTURE_MODES`], or all the
    /// structure has if fewer); more than [`StructureParts::elastic_modes`] is refused
    /// ([`ResponseError::TooManyModes`]).
    pub fn modes_to_keep(&self, modes: Option<usize>) -> Result<usize, ResponseError> {
        crate::modal::check_mode_count(modes, self.system.dim(), self.rigid.count())?;
        Ok(modes.unwrap_or_else(|| STRUCTURE_MODES.min(self.elastic_modes())))
    }

    /// [`structure_modal_model`] of `model` (the model these parts were made from), on
    /// this system.
    pub fn modal_model(
        self,
        model: &StructureModel,
        modes: usize,
    ) -> Result<ModalModel, ResponseError> {
        let StructureParts {
            system,
            assembled,
            rigid,
        } = self;
        crate::modal::check_mode_count(Some(modes), system.dim(), rigid.count())?;
        let a = StructureAnalysis::from_assembly(
            model,
            assembled,
            rigid,
            modes,
            &FeOptions::default().keep(modes.max(1)),
        )?;
        modal_of(&system, &a)
    }
}

fn system_of(
    model: &StructureModel,
    sys: &AssembledSystem,
    rigid: &RigidModes,
) -> Result<LinearGyroscopicSystem, ResponseError> {
    const KINDS: [&str; 6] = ["ux", "uy", "uz", "rx", "ry", "rz"];
    let names = point_names(model, sys);
    let dofs = sys
        .coordinates
        .iter()
        .map(|c| match *c {
            Coordinate::Node { point, dof } => DofLabel {
                node: names[point].clone(),
                kind: KINDS[dof.index()].into(),
            },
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
            gyroscopic_per_unit_speed: sys.gyroscopic[i].clone().into(),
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
            gyroscopic_per_unit_speed: sys.gyroscopic[nr + j].clone().into(),
        });
    }
    let (motions, labels) = frame_motions(model, sys, rigid);
    let mut out = LinearGyroscopicSystem::with_matrices(
        sys.mass.clone().into(),
        sys.stiffness.clone().into(),
        motions,
        labels,
        dofs,
        rotors,
    )?;
    let spec = model.spec();
    if let Some(d) = &spec.damping {
        let modal = match (d.modal_ratio, d.modal_ratios.is_empty()) {
            (Some(z), _) => ModalDamping::Uniform(z),
            (None, false) => ModalDamping::PerMode(d.modal_ratios.clone()),
            (None, true) => ModalDamping::None,
        };
        out.damping = Damping {
            modal,
            ..Damping::default()
        }
        .with_rayleigh(d.rayleigh_alpha_per_s, d.rayleigh_beta_s);
    }
    for (i, l) in spec.lines_of_sight.iter().enumerate() {
        let terms: Vec<(String, f64)> = l
            .terms
            .iter()
            .map(|t| (format!("{}.{}", t.node, t.dof.name()), t.weight))
            .collect();
        out.add_line_of_sight(&format!("lines_of_sight[{i}]"), &l.name, &terms)?;
    }
    Ok(out)
}

/// The labels of the Tisserand frame coordinates of a free structure, in the column order
/// of [`MeanAxes::motions`]: centre-of-mass translations \[m\], frame angles \[rad\], then
/// the free gimbal angles `CMG.gimbal` \[rad\].
pub const FRAME_LABELS: [&str; 6] = ["x_cm", "y_cm", "z_cm", "theta_x", "theta_y", "theta_z"];

/// The rigid motions a structure system carries and their labels: for a free structure the
/// unit motions about the centre of mass ([`MeanAxes`], labels [`FRAME_LABELS`] and
/// `CMG.gimbal`), so that the rigid amplitudes are the Tisserand frame coordinates; for a
/// supported one the M-orthonormal rigid motions that survive the supports (`rigid1` ...,
/// in M-normalised units; none when the supports hold every rigid motion).
fn frame_motions(
    model: &StructureModel,
    sys: &AssembledSystem,
    rigid: &RigidModes,
) -> (DMatrix<f64>, Vec<String>) {
    match MeanAxes::new(model, sys) {
        Some(axes) => {
            let mut labels: Vec<String> = FRAME_LABELS.iter().map(|l| l.to_string()).collect();
            labels.extend(
                axes.free_gimbals
                    .iter()
                    .map(|&c| format!("{}.gimbal", model.cmgs()[c].name)),
            );
            (axes.motions, labels)
        }
        None => (
            rigid.vectors.clone(),
            (1..=rigid.count()).map(|k| format!("rigid{k}")).collect(),
        ),
    }
}

/// One coordinate per rigid motion to hold for inertia relief: greedy pivoting on the
/// rows of the rigid motions (each pick the row of largest norm after the directions of
/// the rows already picked are removed), so that the held rows are independent.
fn relief_coordinates(rigid: &DMatrix<f64>) -> Vec<usize> {
    let (n, k) = rigid.shape();
    let mut rows = rigid.clone();
    let mut picked = Vec::with_capacity(k);
    for _ in 0..k {
        let Some(best) = (0..n)
            .filter(|i| !picked.contains(i))
            .max_by(|&a, &b| rows.row(a).norm().total_cmp(&rows.row(b).norm()))
        else {
            break;
        };
        let d = rows.row(best).transpose();
        let nd = d.norm();
        if nd == 0.0 {
            break;
        }
        let d = d / nd;
        for i in 0..n {
            let c = rows.row(i).dot(&d.transpose());
            let mut row = rows.row_mut(i);
            row -= d.transpose() * c;
        }
        picked.push(best);
    }
    picked
}

/// The inertia-relief flexibility of a sparse structure ([`Flexibility::InertiaRelief`]).
pub fn inertia_relief(
    sys: &AssembledSystem,
    rigid: &RigidModes,
) -> Result<Flexibility, ResponseError> {
    let fixed = relief_coordinates(&rigid.vectors);
    let n = sys.dim();
    let mut held = vec![false; n];
    for &i in &fixed {
        held[i] = true;
    }
    let mut t: Vec<(usize, usize, f64)> = sys
        .stiffness
        .triplets()
        .filter(|&(r, c, _)| !held[r] && !held[c])
        .collect();
    t.extend(fixed.iter().map(|&i| (i, i, 1.0)));
    let factor = SparseLdlt::factor(&CsrMatrix::from_triplets(n, t)).ok_or(
        ResponseError::DimensionMismatch {
            what: "stiffness with the rigid motions held (not positive definite)".into(),
            expected: n,
            got: fixed.len(),
        },
    )?;
    Ok(Flexibility::InertiaRelief {
        factor,
        mass: sys.mass.clone(),
        fixed,
    })
}

/// The modal model of a structure from its sparse reduction: rigid motions from geometry,
/// the lowest `modes` frozen-rotor modes (with the attachment vectors at the rotor nodes of
/// [`gyrobeam_structure::FrozenModes::with_attachments`]), the reduced gyroscopic matrices
/// of the deflated spinning problem, and the inertia-relief static correction. No dense
/// eigen-solve or $n\times n$ product: this is the path for large models.
pub fn structure_modal_model(
    model: &StructureModel,
    modes: usize,
) -> Result<ModalModel, ResponseError> {
    StructureParts::new(model)?.modal_model(model, modes)
}

/// The modal model of the reduction `a` of the structure whose system is `system`.
fn modal_of(
    system: &LinearGyroscopicSystem,
    a: &StructureAnalysis,
) -> Result<ModalModel, ResponseError> {
    let flex = inertia_relief(&a.system, &a.rigid)?;
    let scale = rigid_scale_of(system, &a.rigid.vectors)?;
    ModalModel::from_reduction(
        system,
        a.rigid.vectors.clone(),
        scale,
        a.frozen.vectors.clone(),
        a.frozen.eigenvalues.clone(),
        a.reduced.gyroscopic.clone(),
        Some(flex),
    )
}
