//! The validated structure model: names resolved to indices, axes normalised, local beam
//! axes built, every property checked. A [`StructureModel`] cannot exist unvalidated: its
//! constructors (`build`) run the checks (`checks`), some on the assembled mass.
//!
//! Layers: this module holds the model's types and what they answer; `checks` validates
//! parts of it (using the assembly for the mass checks); `build` makes a model from a
//! model file's content and is the only place that runs the checks.

pub use crate::geometry::Node;
use crate::imported::ImportedStructure;
use crate::spec::StructureSpec;
use crate::StructureError;

mod build;
mod checks;

pub use checks::{check_name, MAX_NAME_LEN, NAME_RULE};

/// A validated beam member.
#[derive(Debug, Clone, PartialEq)]
pub struct Beam {
    /// Member name.
    pub name: String,
    /// Index of the start node in [`StructureModel::nodes`].
    pub from: usize,
    /// Index of the end node.
    pub to: usize,
    /// Length \[m\] (> 0).
    pub length_m: f64,
    /// Local axes as rows in global components: `axes[0]` = x (from -> to), `axes[1]` = y
    /// (`section_y` made orthogonal to x), `axes[2]` = z = x cross y.
    pub axes: [[f64; 3]; 3],
    /// Mass per unit length [kg/m].
    pub mass_per_length_kg_m: f64,
    /// Axial stiffness \[N\].
    pub ea_n: f64,
    /// Rigidity for deflection along local y [N m^2].
    pub ei_y_n_m2: f64,
    /// Rigidity for deflection along local z [N m^2].
    pub ei_z_n_m2: f64,
    /// Torsional stiffness [N m^2].
    pub gj_n_m2: f64,
    /// Polar mass inertia per length [kg m].
    pub polar_inertia_per_length_kg_m: f64,
    /// Number of finite elements.
    pub elements: usize,
}

/// A validated rigid body.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidBody {
    /// Body name.
    pub name: String,
    /// Index of its node.
    pub node: usize,
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Inertia about its own centre of mass, global axes (symmetric) [kg m^2].
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Centre of mass relative to the node \[m\].
    pub offset_m: [f64; 3],
}

/// A validated rotor.
#[derive(Debug, Clone, PartialEq)]
pub struct Rotor {
    /// Rotor name.
    pub name: String,
    /// Index of its node.
    pub node: usize,
    /// Unit spin axis $a$.
    pub axis: [f64; 3],
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Spin inertia $I_S$ [kg m^2].
    pub spin_inertia_kg_m2: f64,
    /// Transverse inertia $I_T$ [kg m^2].
    pub transverse_inertia_kg_m2: f64,
    /// File spin [rad/s].
    pub spin_rad_s: f64,
}

/// A validated single-gimbal CMG.
#[derive(Debug, Clone, PartialEq)]
pub struct Cmg {
    /// CMG name.
    pub name: String,
    /// Index of its node.
    pub node: usize,
    /// Unit gimbal axis $g$.
    pub gimbal_axis: [f64; 3],
    /// Unit spin axis $s_0$, exactly orthogonal to $g$.
    pub spin_axis: [f64; 3],
    /// Mass \[kg\].
    pub mass_kg: f64,
    /// Spin inertia $I_S$ [kg m^2].
    pub spin_inertia_kg_m2: f64,
    /// Transverse inertia $I_T$ [kg m^2].
    pub transverse_inertia_kg_m2: f64,
    /// Gimbal frame inertia $J_g$ [kg m^2].
    pub gimbal_inertia_kg_m2: f64,
    /// Servo stiffness $k_g$ [N m/rad].
    pub gimbal_stiffness_n_m_rad: f64,
    /// Servo damping $c_g$ [N m s/rad].
    pub gimbal_damping_n_m_s_rad: f64,
    /// File spin [rad/s].
    pub spin_rad_s: f64,
}

/// A validated support: which of the node's six global dofs are fixed.
#[derive(Debug, Clone, PartialEq)]
pub struct Support {
    /// Index of the node.
    pub node: usize,
    /// `fixed[d.index()]` for each [`Dof`](crate::Dof).
    pub fixed: [bool; 6],
}

/// A structure model that has passed every check of the model-file contract.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureModel {
    spec: StructureSpec,
    nodes: Vec<Node>,
    beams: Vec<Beam>,
    rigid_bodies: Vec<RigidBody>,
    rotors: Vec<Rotor>,
    cmgs: Vec<Cmg>,
    supports: Vec<Support>,
    imported: Option<ImportedStructure>,
}

/// The range of a beam's natural frequency scales, $\sqrt{EI/m}/L^2$ (both planes),
/// $\sqrt{EA/m}/L$ and $\sqrt{GJ/I_P}/L$, in which the structure solvers (shifted sparse
/// Cholesky, Lanczos, speed sweeps, time steps) are used \[rad/s\]: it spans every
/// spacecraft member from a 1 mm wire to a 1 km boom. A mass or stiffness 1e300 or 1e-300
/// away from it is refused by field here rather than left to a singular shift or a search
/// that never ends.
pub const BEAM_FREQUENCY_SCALE_RANGE_RAD_S: (f64, f64) = (1e-8, 1e10);

/// The shortest member a model file may give, relative to the largest coordinate magnitude
/// of its two end nodes: $L \ge 10^{-10} \max|x_i|$. A position is held to 16 significant
/// digits, so rounding it moves a node by up to $1.1\cdot10^{-16}|x|$ and a member of
/// length $L$ changes by up to about $2\cdot10^{-16}\max|x|/L$ relative: at this ratio
/// $2\cdot10^{-6}$, which the frequencies inherit (bending scales as $L^{-2}$). The
/// finite-element solution itself also loses digits at a large offset (the l-frame, its
/// positions exact in binary, moved by $10^{10}$ m agreed with the unmoved one to
/// $5.7\cdot10^{-9}$, by $10^{12}$ m to $3.6\cdot10^{-7}$). A shorter member is refused naming
/// the coordinate; positions relative to a point near the structure avoid it.
pub const MIN_LENGTH_TO_POSITION_RATIO: f64 = 1e-10;

impl StructureModel {
    /// The highest frequency scale of the structure [rad/s]: over its beams
    /// $\sqrt{EA/m}/L$, $\sqrt{GJ/I_P}/L$ and $\sqrt{EI/m}/L^2$ (both planes), and for
    /// imported matrices $\sqrt{\max_i K_{ii}/M_{ii}}$; `None` for rigid bodies alone.
    pub fn frequency_scale_rad_s(&self) -> Option<f64> {
        let mut hi: Option<f64> = None;
        let mut take = |s: f64| {
            if s.is_finite() && s > 0.0 {
                hi = Some(hi.map_or(s, |h| h.max(s)));
            }
        };
        for b in &self.beams {
            let (l, m) = (b.length_m, b.mass_per_length_kg_m);
            take((b.ea_n / m).sqrt() / l);
            take((b.gj_n_m2 / b.polar_inertia_per_length_kg_m).sqrt() / l);
            take((b.ei_y_n_m2 / m).sqrt() / (l * l));
            take((b.ei_z_n_m2 / m).sqrt() / (l * l));
        }
        if let Some(imp) = &self.imported {
            for i in 0..imp.mass.dim() {
                let (k, m) = (imp.stiffness.get(i, i), imp.mass.get(i, i));
                if m > 0.0 {
                    take((k / m).sqrt());
                }
            }
        }
        hi
    }

    /// The largest speed magnitude [rad/s] of spinning part `part` (rotors first, then
    /// CMGs, as in [`StructureModel::spinner_names`]) that the solvers resolve:
    /// [`MAX_GYROSCOPIC_RATIO`](crate::limits::MAX_GYROSCOPIC_RATIO) times
    /// [`StructureModel::frequency_scale_rad_s`] times $I_T/I_S$ (infinite without a scale).
    pub fn spin_limit_rad_s(&self, part: usize) -> f64 {
        let (is, it) = match part.checked_sub(self.rotors.len()) {
            None => {
                let r = &self.rotors[part];
                (r.spin_inertia_kg_m2, r.transverse_inertia_kg_m2)
            }
            Some(c) => {
                let c = &self.cmgs[c];
                (c.spin_inertia_kg_m2, c.transverse_inertia_kg_m2)
            }
        };
        self.frequency_scale_rad_s().map_or(f64::INFINITY, |w| {
            crate::limits::MAX_GYROSCOPIC_RATIO * w * (it / is)
        })
    }

    /// The speed a request at the file speeds reports as its one row: the first spinning
    /// part's file speed, 0 without spinning parts.
    pub fn first_file_spin_rad_s(&self) -> f64 {
        self.file_spins_rad_s().first().copied().unwrap_or(0.0)
    }

    /// Refuses `spin_rad_s` for the parts named in `names` (all if empty; unknown names are
    /// left to the selection) above their [`StructureModel::spin_limit_rad_s`], naming
    /// `param`.
    pub fn check_spin(
        &self,
        param: impl Into<crate::Param>,
        names: &[String],
        spin_rad_s: f64,
    ) -> Result<(), StructureError> {
        for (part, name) in self.spinner_names().iter().enumerate() {
            if !names.is_empty() && !names.iter().any(|n| n == name) {
                continue;
            }
            let limit = self.spin_limit_rad_s(part);
            if spin_rad_s.abs() > limit {
                return Err(StructureError::Request {
                    param: param.into(),
                    reason: format!(
                        "|{}| rad/s exceeds the limit of {limit:.3e} rad/s for {name} ({:e} x the \
                         structure's frequency scale x I_T/I_S; README: Input domain)",
                        gyrobeam_numerics::compact(spin_rad_s),
                        crate::limits::MAX_GYROSCOPIC_RATIO
                    ),
                });
            }
        }
        Ok(())
    }

    /// Which of node `node`'s six global dofs exist: all six at a node of `nodes` or a
    /// beam end, the rows of `dofs.csv` at an imported node that no beam reaches.
    pub fn node_dofs(&self, node: usize) -> [bool; 6] {
        match &self.imported {
            Some(imp) if node < imp.nodes.len() => {
                if self.beams.iter().any(|b| b.from == node || b.to == node) {
                    [true; 6]
                } else {
                    imp.node_dofs(node)
                }
            }
            _ => [true; 6],
        }
    }

    /// The imported structure matrices, if the model file has `imported`.
    pub fn imported(&self) -> Option<&ImportedStructure> {
        self.imported.as_ref()
    }

    /// The structure alone: the same nodes, beams and imported matrices, without rigid
    /// bodies, rotors, CMGs and supports (what a structure-only export writes). `None` for
    /// a model without beams or imported matrices (it has no structure of its own).
    pub fn without_attachments(&self) -> Option<Self> {
        if self.beams.is_empty() && self.imported.is_none() {
            return None;
        }
        let mut spec = self.spec.clone();
        spec.rigid_bodies.clear();
        spec.rotors.clear();
        spec.cmgs.clear();
        spec.supports.clear();
        Some(StructureModel {
            spec,
            rigid_bodies: Vec::new(),
            rotors: Vec::new(),
            cmgs: Vec::new(),
            supports: Vec::new(),
            ..self.clone()
        })
    }

    /// The model file content it was built from.
    pub fn spec(&self) -> &StructureSpec {
        &self.spec
    }
    /// Nodes, in file order.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }
    /// Beam members, in file order.
    pub fn beams(&self) -> &[Beam] {
        &self.beams
    }
    /// Rigid bodies, in file order.
    pub fn rigid_bodies(&self) -> &[RigidBody] {
        &self.rigid_bodies
    }
    /// Rotors, in file order.
    pub fn rotors(&self) -> &[Rotor] {
        &self.rotors
    }
    /// CMGs, in file order.
    pub fn cmgs(&self) -> &[Cmg] {
        &self.cmgs
    }
    /// Supports, in file order.
    pub fn supports(&self) -> &[Support] {
        &self.supports
    }
    /// True if no degree of freedom is fixed.
    pub fn is_free_free(&self) -> bool {
        self.supports.is_empty()
    }
    /// Names of the spinning parts: rotors (file order), then CMGs (file order).
    pub fn spinner_names(&self) -> Vec<&str> {
        self.rotors
            .iter()
            .map(|r| r.name.as_str())
            .chain(self.cmgs.iter().map(|c| c.name.as_str()))
            .collect()
    }
    /// File spins of the spinning parts, in the order of [`StructureModel::spinner_names`].
    pub fn file_spins_rad_s(&self) -> Vec<f64> {
        self.rotors
            .iter()
            .map(|r| r.spin_rad_s)
            .chain(self.cmgs.iter().map(|c| c.spin_rad_s))
            .collect()
    }
    /// Index of a node by name.
    pub fn node_index(&self, name: &str) -> Option<usize> {
        self.nodes.iter().position(|n| n.name == name)
    }
    /// The model as pretty JSON in the model-file contract.
    pub fn to_json_pretty(&self) -> String {
        serde_json::to_string_pretty(&self.spec).expect("plain data serialises")
    }
}
