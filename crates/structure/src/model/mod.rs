//! The validated structure model: names resolved to indices, axes normalised, local beam
//! axes built, every property checked. A [`StructureModel`] cannot exist unvalidated.

use std::collections::HashMap;
use std::path::Path;

use crate::imported::ImportedStructure;

use crate::parse::parse_spec;
use crate::spec::{Dof, StructureSpec};
use crate::StructureError;

mod checks;
use checks::{
    check_dof_count, check_frequency_scales, finite, inertia_tensor, non_negative, positive, unique,
};

/// A node of the model.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    /// Its name.
    pub name: String,
    /// Position \[m\].
    pub position_m: [f64; 3],
}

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
    /// `fixed[d.index()]` for each [`Dof`].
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

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}

fn unit(v: [f64; 3], field: &str) -> Result<[f64; 3], StructureError> {
    let n = norm(v);
    if !(n.is_finite() && n > 0.0) {
        return Err(StructureError::invalid(
            field,
            "zero vector (an axis needs a direction)",
        ));
    }
    Ok(scale(v, 1.0 / n))
}

/// The range of a beam's natural frequency scales, $\sqrt{EI/m}/L^2$ (both planes),
/// $\sqrt{EA/m}/L$ and $\sqrt{GJ/I_P}/L$, in which the structure solvers (shifted sparse
/// Cholesky, Lanczos, speed sweeps, time steps) are used \[rad/s\]: it spans every
/// spacecraft member from a 1 mm wire to a 1 km boom. A mass or stiffness 1e300 or 1e-300
/// away from it is refused by field here rather than left to a singular shift or a search
/// that never ends.
pub const BEAM_FREQUENCY_SCALE_RANGE_RAD_S: (f64, f64) = (1e-8, 1e10);

impl StructureModel {
    /// Validates a model file's content.
    ///
    /// ```
    /// use gyrobeam_structure::StructureModel;
    /// let bad = gyrobeam_structure::examples::l_frame().replace("[0.0, 1.0, 0.0]", "[3.0, 0.0, 0.0]");
    /// let err = StructureModel::from_json_str(&bad).unwrap_err();
    /// assert_eq!(err.to_string(), "beams[0].section_y: parallel to the beam axis");
    /// ```
    pub fn new(spec: StructureSpec) -> Result<Self, StructureError> {
        Self::new_in(spec, Path::new("."))
    }

    /// Validates a model file's content whose `imported` paths are relative to `dir`.
    pub fn new_in(spec: StructureSpec, dir: &Path) -> Result<Self, StructureError> {
        let imported = match &spec.imported {
            Some(files) => Some(ImportedStructure::read(files, dir)?),
            None => None,
        };
        if spec.nodes.is_empty() && imported.is_none() {
            return Err(StructureError::invalid(
                "nodes",
                "empty: a structure needs at least one node (or `imported` matrices)",
            ));
        }
        let imported_nodes: &[Node] = imported.as_ref().map_or(&[], |i| &i.nodes);
        unique(
            imported_nodes
                .iter()
                .map(|n| ("imported.dofs".to_string(), n.name.as_str()))
                .chain(
                    spec.nodes
                        .iter()
                        .enumerate()
                        .map(|(i, n)| (format!("nodes[{i}].name"), n.name.as_str())),
                ),
        )?;
        unique(
            spec.beams
                .iter()
                .enumerate()
                .map(|(i, n)| (format!("beams[{i}].name"), n.name.as_str())),
        )?;
        unique(
            spec.rigid_bodies
                .iter()
                .enumerate()
                .map(|(i, n)| (format!("rigid_bodies[{i}].name"), n.name.as_str())),
        )?;
        unique(
            spec.rotors
                .iter()
                .enumerate()
                .map(|(i, n)| (format!("rotors[{i}].name"), n.name.as_str()))
                .chain(
                    spec.cmgs
                        .iter()
                        .enumerate()
                        .map(|(i, n)| (format!("cmgs[{i}].name"), n.name.as_str())),
                ),
        )?;
        let mut index: HashMap<&str, usize> = HashMap::new();
        let mut nodes = Vec::with_capacity(imported_nodes.len() + spec.nodes.len());
        for (i, n) in imported_nodes.iter().enumerate() {
            index.insert(n.name.as_str(), i);
            nodes.push(n.clone());
        }
        for (i, n) in spec.nodes.iter().enumerate() {
            for (k, x) in n.position_m.iter().enumerate() {
                finite(*x, format!("nodes[{i}].position_m[{k}]"))?;
            }
            index.insert(n.name.as_str(), i);
            nodes.push(Node {
                name: n.name.clone(),
                position_m: n.position_m,
            });
        }
        let node = |name: &str, field: String| -> Result<usize, StructureError> {
            index
                .get(name)
                .copied()
                .ok_or_else(|| StructureError::invalid(field, format!("unknown node \"{name}\"")))
        };
        let extent = nodes
            .iter()
            .flat_map(|n| n.position_m)
            .fold(0.0f64, |a, x| a.max(x.abs()));
        let mut beams = Vec::with_capacity(spec.beams.len());
        for (i, b) in spec.beams.iter().enumerate() {
            let p = format!("beams[{i}]");
            let from = node(&b.from, format!("{p}.from"))?;
            let to = node(&b.to, format!("{p}.to"))?;
            let (a, c) = (nodes[from].position_m, nodes[to].position_m);
            let d = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let length_m = norm(d);
            if length_m.is_nan() || length_m <= 1e-12 * extent.max(f64::MIN_POSITIVE) {
                return Err(StructureError::invalid(
                    format!("{p}.to"),
                    format!(
                        "zero length: nodes \"{}\" and \"{}\" coincide",
                        b.from, b.to
                    ),
                ));
            }
            let x = scale(d, 1.0 / length_m);
            let ys = b.section_y;
            let ny = norm(ys);
            if !(ny.is_finite() && ny > 0.0) {
                return Err(StructureError::invalid(
                    format!("{p}.section_y"),
                    "zero vector (an axis needs a direction)",
                ));
            }
            let along = dot(ys, x);
            let yp = [
                ys[0] - along * x[0],
                ys[1] - along * x[1],
                ys[2] - along * x[2],
            ];
            if norm(yp) <= 1e-9 * ny {
                return Err(StructureError::invalid(
                    format!("{p}.section_y"),
                    "parallel to the beam axis",
                ));
            }
            let y = scale(yp, 1.0 / norm(yp));
            let z = cross(x, y);
            beams.push(Beam {
                name: b.name.clone(),
                from,
                to,
                length_m,
                axes: [x, y, z],
                mass_per_length_kg_m: positive(
                    b.mass_per_length_kg_m,
                    format!("{p}.mass_per_length_kg_m"),
                )?,
                ea_n: positive(b.ea_n, format!("{p}.ea_n"))?,
                ei_y_n_m2: positive(b.ei_y_n_m2, format!("{p}.ei_y_n_m2"))?,
                ei_z_n_m2: positive(b.ei_z_n_m2, format!("{p}.ei_z_n_m2"))?,
                gj_n_m2: positive(b.gj_n_m2, format!("{p}.gj_n_m2"))?,
                polar_inertia_per_length_kg_m: positive(
                    b.polar_inertia_per_length_kg_m,
                    format!("{p}.polar_inertia_per_length_kg_m"),
                )?,
                elements: b.elements,
            });
            if b.elements == 0 {
                return Err(StructureError::invalid(
                    format!("{p}.elements"),
                    "must be >= 1",
                ));
            }
            check_frequency_scales(beams.last().expect("pushed"), &p)?;
        }
        check_dof_count(&spec, imported.as_ref().map_or(0, |i| i.rows.len()))?;
        let mut rigid_bodies = Vec::new();
        for (i, r) in spec.rigid_bodies.iter().enumerate() {
            let p = format!("rigid_bodies[{i}]");
            for (k, x) in r.offset_m.iter().enumerate() {
                finite(*x, format!("{p}.offset_m[{k}]"))?;
            }
            rigid_bodies.push(RigidBody {
                name: r.name.clone(),
                node: node(&r.node, format!("{p}.node"))?,
                mass_kg: positive(r.mass_kg, format!("{p}.mass_kg"))?,
                inertia_kg_m2: inertia_tensor(r.inertia_kg_m2, &format!("{p}.inertia_kg_m2"))?,
                offset_m: r.offset_m,
            });
        }
        let mut rotors = Vec::new();
        for (i, r) in spec.rotors.iter().enumerate() {
            let p = format!("rotors[{i}]");
            rotors.push(Rotor {
                name: r.name.clone(),
                node: node(&r.node, format!("{p}.node"))?,
                axis: unit(r.axis, &format!("{p}.axis"))?,
                mass_kg: positive(r.mass_kg, format!("{p}.mass_kg"))?,
                spin_inertia_kg_m2: positive(
                    r.spin_inertia_kg_m2,
                    format!("{p}.spin_inertia_kg_m2"),
                )?,
                transverse_inertia_kg_m2: positive(
                    r.transverse_inertia_kg_m2,
                    format!("{p}.transverse_inertia_kg_m2"),
                )?,
                spin_rad_s: finite(r.spin_rad_s, format!("{p}.spin_rad_s"))?,
            });
        }
        let mut cmgs = Vec::new();
        for (i, c) in spec.cmgs.iter().enumerate() {
            let p = format!("cmgs[{i}]");
            let g = unit(c.gimbal_axis, &format!("{p}.gimbal_axis"))?;
            let s = unit(c.spin_axis, &format!("{p}.spin_axis"))?;
            let gs = dot(g, s);
            if gs.abs() > 1e-6 {
                return Err(StructureError::invalid(
                    format!("{p}.spin_axis"),
                    format!("not normal to the gimbal axis (cosine {gs:.3e})"),
                ));
            }
            let sp = [s[0] - gs * g[0], s[1] - gs * g[1], s[2] - gs * g[2]];
            cmgs.push(Cmg {
                name: c.name.clone(),
                node: node(&c.node, format!("{p}.node"))?,
                gimbal_axis: g,
                spin_axis: scale(sp, 1.0 / norm(sp)),
                mass_kg: positive(c.mass_kg, format!("{p}.mass_kg"))?,
                spin_inertia_kg_m2: positive(
                    c.spin_inertia_kg_m2,
                    format!("{p}.spin_inertia_kg_m2"),
                )?,
                transverse_inertia_kg_m2: positive(
                    c.transverse_inertia_kg_m2,
                    format!("{p}.transverse_inertia_kg_m2"),
                )?,
                gimbal_inertia_kg_m2: non_negative(
                    c.gimbal_inertia_kg_m2,
                    format!("{p}.gimbal_inertia_kg_m2"),
                )?,
                gimbal_stiffness_n_m_rad: non_negative(
                    c.gimbal_stiffness_n_m_rad,
                    format!("{p}.gimbal_stiffness_n_m_rad"),
                )?,
                gimbal_damping_n_m_s_rad: non_negative(
                    c.gimbal_damping_n_m_s_rad,
                    format!("{p}.gimbal_damping_n_m_s_rad"),
                )?,
                spin_rad_s: finite(c.spin_rad_s, format!("{p}.spin_rad_s"))?,
            });
        }
        let mut supports = Vec::new();
        for (i, s) in spec.supports.iter().enumerate() {
            let p = format!("supports[{i}]");
            let mut fixed = [false; 6];
            if s.dofs.is_empty() {
                return Err(StructureError::invalid(
                    format!("{p}.dofs"),
                    "empty: name at least one of ux uy uz rx ry rz",
                ));
            }
            for d in &s.dofs {
                fixed[Dof::index(*d)] = true;
            }
            supports.push(Support {
                node: node(&s.node, format!("{p}.node"))?,
                fixed,
            });
        }
        crate::response_keys::check(&spec)?;
        let model = StructureModel {
            spec,
            nodes,
            beams,
            rigid_bodies,
            rotors,
            cmgs,
            supports,
            imported,
        };
        model.check_connected()?;
        model.check_file_spins()?;
        model.check_lone_node_mass()?;
        model.check_imported_dofs()?;
        model.check_imported_mass()?;
        Ok(model)
    }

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

    /// Refuses `spin_rad_s` for the parts named in `names` (all if empty; unknown names are
    /// left to the selection) above their [`StructureModel::spin_limit_rad_s`], naming
    /// `option`.
    pub fn check_spin(
        &self,
        option: &str,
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
                    option: option.to_string(),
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

    /// Parses and validates a model file's text whose `imported` paths are relative to
    /// `dir` (the model file's directory).
    pub fn from_json_str_in(text: &str, dir: &Path) -> Result<Self, StructureError> {
        Self::new_in(parse_spec(text)?, dir)
    }

    /// Reads, parses and validates a model file (`imported` paths relative to it).
    pub fn from_file(path: &Path) -> Result<Self, StructureError> {
        let text = std::fs::read_to_string(path).map_err(|e| StructureError::Io {
            field: "model".into(),
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_json_str_in(&text, path.parent().unwrap_or(Path::new(".")))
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

    /// Parses and validates a model file's text; errors name the field.
    pub fn from_json_str(text: &str) -> Result<Self, StructureError> {
        Self::new(parse_spec(text)?)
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
