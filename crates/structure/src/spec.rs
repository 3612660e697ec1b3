//! The model file as written: plain serde types of the JSON contract, before validation.
//!
//! These mirror the file one to one (SI units in the key names). A value of these types
//! has not been checked; [`crate::StructureModel::new`] is the only way to a usable model.
//!
//! The same types give the file's JSON Schema (`gyrobeam model --schema`, [`JsonSchema`]):
//! the `schemars` attributes state the per-field ranges that the validation enforces
//! (`exclusiveMinimum` 0 for a field that must be > 0, `minimum` 0 for >= 0), and
//! [`NAME_PATTERN`] the name rule. What a schema cannot say (references between parts,
//! frequency scales, work limits) is checked only when the model is built.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The names a model defines ([`crate::NAME_RULE`]), as a JSON Schema pattern.
pub const NAME_PATTERN: &str = "^[A-Za-z0-9_][A-Za-z0-9_-]{0,63}$";

/// A named point of the structure (global axes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct NodeSpec {
    /// Unique node name.
    #[schemars(pattern(NAME_PATTERN))]
    pub name: String,
    /// Position \[m\].
    pub position_m: [f64; 3],
}

/// A uniform straight Euler-Bernoulli beam member between two nodes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    /// Unique member name.
    #[schemars(pattern(NAME_PATTERN))]
    pub name: String,
    /// Start node (local x points from `from` to `to`).
    pub from: String,
    /// End node.
    pub to: String,
    /// Mass per unit length [kg/m].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub mass_per_length_kg_m: f64,
    /// Axial stiffness $EA$ \[N\].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub ea_n: f64,
    /// A vector in the local x-y plane (made orthogonal to local x to give local y).
    pub section_y: [f64; 3],
    /// Flexural rigidity for deflection along local y (bending about local z) [N m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub ei_y_n_m2: f64,
    /// Flexural rigidity for deflection along local z (bending about local y) [N m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub ei_z_n_m2: f64,
    /// Torsional stiffness $GJ$ [N m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub gj_n_m2: f64,
    /// Polar mass moment of inertia per unit length [kg m].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub polar_inertia_per_length_kg_m: f64,
    /// Number of finite elements of the member.
    #[schemars(range(min = 1))]
    pub elements: usize,
}

/// A rigid body attached to a node, its centre of mass at node position + `offset_m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RigidBodySpec {
    /// Unique body name.
    #[schemars(pattern(NAME_PATTERN))]
    pub name: String,
    /// The node it is attached to.
    pub node: String,
    /// Mass \[kg\].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub mass_kg: f64,
    /// Inertia tensor about its own centre of mass, global axes [kg m^2].
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Centre of mass relative to the node \[m\] (zero if absent).
    #[serde(default)]
    pub offset_m: [f64; 3],
}

/// An axisymmetric balanced rotor (momentum wheel) at a node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// Unique rotor name (shared namespace with CMGs).
    #[schemars(pattern(NAME_PATTERN))]
    pub name: String,
    /// The node it sits at (its centre of mass).
    pub node: String,
    /// Spin axis, fixed in the node (normalised on validation).
    pub axis: [f64; 3],
    /// Mass \[kg\].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub mass_kg: f64,
    /// Moment of inertia about the spin axis $I_S$ [kg m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub spin_inertia_kg_m2: f64,
    /// Transverse moment of inertia $I_T$ [kg m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub transverse_inertia_kg_m2: f64,
    /// Spin relative to the node $\Omega$ [rad/s] (zero if absent).
    #[serde(default)]
    pub spin_rad_s: f64,
}

/// A single-gimbal control moment gyro at a node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CmgSpec {
    /// Unique name (shared namespace with rotors).
    #[schemars(pattern(NAME_PATTERN))]
    pub name: String,
    /// The node it sits at.
    pub node: String,
    /// Gimbal axis $g$, fixed in the node.
    pub gimbal_axis: [f64; 3],
    /// Spin axis $s_0$ at zero gimbal angle, normal to the gimbal axis.
    pub spin_axis: [f64; 3],
    /// Mass of rotor and gimbal \[kg\].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub mass_kg: f64,
    /// Rotor spin inertia $I_S$ [kg m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub spin_inertia_kg_m2: f64,
    /// Rotor transverse inertia $I_T$ [kg m^2].
    #[schemars(extend("exclusiveMinimum" = 0))]
    pub transverse_inertia_kg_m2: f64,
    /// Gimbal frame inertia about the gimbal axis $J_g$ [kg m^2].
    #[schemars(range(min = 0.0))]
    pub gimbal_inertia_kg_m2: f64,
    /// Servo stiffness $k_g$ [N m/rad] (zero: free gimbal).
    #[schemars(range(min = 0.0))]
    pub gimbal_stiffness_n_m_rad: f64,
    /// Servo damping $c_g$ [N m s/rad].
    #[serde(default)]
    #[schemars(range(min = 0.0))]
    pub gimbal_damping_n_m_s_rad: f64,
    /// Rotor spin relative to the gimbal frame [rad/s] (zero if absent).
    #[serde(default)]
    pub spin_rad_s: f64,
}

/// A degree of freedom of a node in global axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Dof {
    /// Displacement along x.
    Ux,
    /// Displacement along y.
    Uy,
    /// Displacement along z.
    Uz,
    /// Rotation about x.
    Rx,
    /// Rotation about y.
    Ry,
    /// Rotation about z.
    Rz,
}

impl Dof {
    /// All six, in the order of the node's coordinates.
    pub const ALL: [Dof; 6] = [Dof::Ux, Dof::Uy, Dof::Uz, Dof::Rx, Dof::Ry, Dof::Rz];

    /// Position in the node's coordinate block (0..6).
    pub fn index(self) -> usize {
        self as usize
    }

    /// The file's name of the dof (`ux` ... `rz`).
    pub fn name(self) -> &'static str {
        ["ux", "uy", "uz", "rx", "ry", "rz"][self as usize]
    }

    /// Parses `ux` ... `rz`.
    pub fn parse(text: &str) -> Option<Dof> {
        Dof::ALL.into_iter().find(|d| d.name() == text)
    }
}

/// Fixed degrees of freedom of a node (global axes).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SupportSpec {
    /// The node.
    pub node: String,
    /// The fixed dofs.
    pub dofs: Vec<Dof>,
}

/// Mass and stiffness matrices of a structure assembled elsewhere (Matrix Market files).
///
/// Matrix Market coordinate files (real, symmetric or general) in SI units; the dof table
/// is a CSV file with the header `node,dof,x_m,y_m,z_m` and one row per matrix row, `dof`
/// one of `ux uy uz rx ry rz` in global axes. Paths are relative to the model file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ImportedSpec {
    /// Mass matrix file, relative to the model file.
    pub mass_matrix: String,
    /// Stiffness matrix file, relative to the model file.
    pub stiffness_matrix: String,
    /// The dof table (`node,dof,x_m,y_m,z_m`), relative to the model file.
    pub dofs: String,
}

/// A whole model file.
///
/// A structure file has at least one of `nodes`, `beams` and `imported` (that is how it is
/// told from a beam model file, [`crate::detect_kind`]); its schema says so.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
#[schemars(
    rename = "StructureModel",
    description = "A spacecraft structure: nodes, uniform beam members, rigid bodies, rotors, single-gimbal CMGs, supports and imported matrices. SI units in the key names, global right-handed axes x, y, z; free-free unless supports are given. Names are unique across nodes, across members and across rigid bodies; rotors and CMGs share one namespace. References (from, to, node) name a node of the file or of the imported dof table.",
    extend("anyOf" = [{"required": ["nodes"]}, {"required": ["beams"]}, {"required": ["imported"]}])
)]
pub struct StructureSpec {
    /// The nodes (may be empty when `imported` gives them).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub nodes: Vec<NodeSpec>,
    /// Beam members.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub beams: Vec<BeamSpec>,
    /// Rigid bodies.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rigid_bodies: Vec<RigidBodySpec>,
    /// Rotors.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub rotors: Vec<RotorSpec>,
    /// Single-gimbal CMGs.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cmgs: Vec<CmgSpec>,
    /// Supports (free-free if empty).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub supports: Vec<SupportSpec>,
    /// Imported matrices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub imported: Option<ImportedSpec>,
    /// Damping for forced response (optional; [`crate::DampingSpec`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<crate::DampingSpec>,
    /// Lines of sight, outputs of forced response (optional; [`crate::LineOfSightSpec`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub lines_of_sight: Vec<crate::LineOfSightSpec>,
}
