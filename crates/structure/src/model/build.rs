//! Making a [`StructureModel`] from a model file's content: names resolved, axes
//! normalised, every check run.

use std::collections::HashMap;
use std::path::Path;

use super::checks::{
    check_dof_count, check_fill, check_frequency_scales, check_resolution, check_servo_frequency,
    finite, inertia_tensor, non_negative, positive, unique,
};
use super::{Beam, Cmg, RigidBody, Rotor, StructureModel, Support};
use crate::geometry::{cross, direction, dot, norm, safe_norm, scale, unit, Node};
use crate::imported::ImportedStructure;
use crate::parse::parse_spec;
use crate::spec::{Dof, StructureSpec};
use crate::StructureError;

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
            // The model file's nodes follow the imported ones in `nodes`.
            index.insert(n.name.as_str(), nodes.len());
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
        let mut beams = Vec::with_capacity(spec.beams.len());
        for (i, b) in spec.beams.iter().enumerate() {
            let p = format!("beams[{i}]");
            let from = node(&b.from, format!("{p}.from"))?;
            let to = node(&b.to, format!("{p}.to"))?;
            let (a, c) = (nodes[from].position_m, nodes[to].position_m);
            let d = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let length_m = safe_norm(d);
            if !d.iter().all(|x| x.is_finite()) || length_m.is_infinite() {
                return Err(StructureError::invalid(
                    format!("{p}.to"),
                    format!(
                        "nodes \"{}\" and \"{}\" are farther apart than an f64 holds",
                        b.from, b.to
                    ),
                ));
            }
            if length_m.is_nan() || length_m <= 0.0 {
                return Err(StructureError::invalid(
                    format!("{p}.to"),
                    format!(
                        "zero length: nodes \"{}\" and \"{}\" coincide",
                        b.from, b.to
                    ),
                ));
            }
            check_resolution(&nodes, [from, to], length_m, &p, imported_nodes.len())?;
            let x = scale(d, 1.0 / length_m);
            let Some(ys) = direction(b.section_y) else {
                return Err(StructureError::invalid(
                    format!("{p}.section_y"),
                    "zero vector (an axis needs a direction)",
                ));
            };
            let ny = norm(ys);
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
        check_fill(nodes.len(), &beams)?;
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
            check_servo_frequency(cmgs.last().expect("pushed"), &p)?;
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
        let by_name: HashMap<&str, usize> = (model.nodes.iter().enumerate())
            .map(|(i, n)| (n.name.as_str(), i))
            .collect();
        crate::response_keys::check(&model.spec, |name| {
            by_name.get(name).map(|&i| model.node_dofs(i))
        })?;
        model.check_connected()?;
        model.check_file_spins()?;
        model.check_lone_node_mass()?;
        model.check_imported_dofs()?;
        model.check_imported_mass()?;
        Ok(model)
    }

    /// Parses and validates a model file's text whose `imported` paths are relative to
    /// `dir` (the model file's directory).
    pub fn from_json_str_in(text: &str, dir: &Path) -> Result<Self, StructureError> {
        Self::new_in(parse_spec(text)?, dir)
    }

    /// Reads, parses and validates a model file (`imported` paths relative to it).
    pub fn from_file(path: &Path) -> Result<Self, StructureError> {
        let text = crate::limits::read_text(path).map_err(|message| StructureError::Io {
            field: "model".into(),
            path: path.display().to_string(),
            message,
        })?;
        Self::from_json_str_in(&text, path.parent().unwrap_or(Path::new(".")))
    }

    /// Parses and validates a model file's text; errors name the field.
    pub fn from_json_str(text: &str) -> Result<Self, StructureError> {
        Self::new(parse_spec(text)?)
    }
}
