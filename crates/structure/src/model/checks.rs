//! The model-file checks that need more than one field: frequency scales, the dof count,
//! inertia tensors, name uniqueness, connectivity, file speeds and imported matrices.

use std::collections::HashMap;

use super::{Beam, StructureModel, BEAM_FREQUENCY_SCALE_RANGE_RAD_S};
use crate::assembly::{node_lumped_mass, AssembledSystem, Coordinate};
use crate::ldlt::SparseLdlt;
use crate::spec::{Dof, StructureSpec};
use crate::StructureError;

pub(super) fn check_frequency_scales(b: &Beam, p: &str) -> Result<(), StructureError> {
    let l = b.length_m;
    let m = b.mass_per_length_kg_m;
    let (lo, hi) = BEAM_FREQUENCY_SCALE_RANGE_RAD_S;
    for (stiffness, name, inertia, inertia_name, power) in [
        (b.ei_y_n_m2, "ei_y_n_m2", m, "mass_per_length_kg_m", 2),
        (b.ei_z_n_m2, "ei_z_n_m2", m, "mass_per_length_kg_m", 2),
        (b.ea_n, "ea_n", m, "mass_per_length_kg_m", 1),
        (
            b.gj_n_m2,
            "gj_n_m2",
            b.polar_inertia_per_length_kg_m,
            "polar_inertia_per_length_kg_m",
            1,
        ),
    ] {
        // sqrt(k / i) / l^power without overflow: in logarithms.
        let log_scale = 0.5 * (stiffness.ln() - inertia.ln()) - f64::from(power) * l.ln();
        if !(log_scale >= lo.ln() && log_scale <= hi.ln()) {
            return Err(StructureError::invalid(
                format!("{p}.{inertia_name}"),
                format!(
                    "with {p}.{name} and the length gives a frequency scale of {:.3e} rad/s, outside [{lo:e}, {hi:e}] rad/s",
                    log_scale.exp()
                ),
            ));
        }
    }
    Ok(())
}

/// Refuses, before anything is assembled, a model whose members couple its nodes so densely
/// that the sparse factor of its mesh would exceed
/// [`MAX_FACTOR_ENTRIES`](crate::limits::MAX_FACTOR_ENTRIES) or
/// [`MAX_FACTOR_WORK`](crate::limits::MAX_FACTOR_WORK): the factor of the graph of the
/// model's nodes (an edge per member; a beam's interior mesh nodes are a chain, eliminated
/// without fill) in 6 x 6 blocks, $36\times$ its entries and $216\times$ its work (the
/// complete graph of 700 nodes: 8,817,900 entries, as the assembled mesh's factor has,
/// where assembling 244,650 members had taken 20 s before the same refusal).
pub(super) fn check_fill(nodes: usize, beams: &[Beam]) -> Result<(), StructureError> {
    let mut t: Vec<(usize, usize, f64)> = (0..nodes).map(|i| (i, i, 1.0)).collect();
    for b in beams {
        t.push((b.from, b.to, 1.0));
        t.push((b.to, b.from, 1.0));
    }
    let graph = crate::sparse::CsrMatrix::from_triplets(nodes, t);
    let (entries, work) = crate::SparseLdlt::factor_size(&graph);
    let (entries, work) = (entries.saturating_mul(36), work * 216.0);
    crate::limits::check_factor(entries, work, "the nodes", "about ")
}

/// Refuses a mesh of more than [`MAX_DOF`](crate::limits::MAX_DOF) coordinates before it is
/// built, naming the beam with the most elements.
pub(super) fn check_dof_count(
    spec: &StructureSpec,
    imported_rows: usize,
) -> Result<(), StructureError> {
    let limit = crate::limits::MAX_DOF;
    let interior = spec.beams.iter().fold(0usize, |a, b| {
        a.saturating_add(b.elements.saturating_sub(1))
    });
    let dof = spec
        .nodes
        .len()
        .saturating_add(interior)
        .saturating_mul(6)
        .saturating_add(spec.cmgs.len())
        .saturating_add(imported_rows);
    // Each spinning part's gyroscopic matrix is a sparse matrix over every coordinate
    // (its row pointers alone are 8 bytes a coordinate).
    let parts = spec.rotors.len().saturating_add(spec.cmgs.len());
    let entries = parts.saturating_mul(dof);
    if dof <= limit && entries > crate::limits::MAX_PART_COORDINATES {
        let field = if spec.cmgs.len() >= spec.rotors.len() {
            "cmgs"
        } else {
            "rotors"
        };
        return Err(StructureError::invalid(
            field,
            format!(
                "{parts} rotors and CMGs x {dof} coordinates = {entries} exceeds the limit of {} \
                 (README: Input domain)",
                crate::limits::MAX_PART_COORDINATES
            ),
        ));
    }
    if dof <= limit {
        return Ok(());
    }
    let field = match spec
        .beams
        .iter()
        .enumerate()
        .max_by_key(|(_, b)| b.elements)
    {
        Some((i, b)) if b.elements > 1 => format!("beams[{i}].elements"),
        _ => "nodes".to_string(),
    };
    Err(StructureError::invalid(
        field,
        format!(
            "the mesh would have {dof} coordinates, above the limit of {limit} (6 per node, \
             beams add elements - 1 nodes each; README: Input domain)"
        ),
    ))
}

/// A CMG servo's frequency $\sqrt{k_g/(J_g + I_T)}$ (the gimbal's inertia about its axis:
/// frame and rotor, the axis normal to the spin) at most the top of
/// [`BEAM_FREQUENCY_SCALE_RANGE_RAD_S`], $10^{10}$ rad/s: a stiffer servo is a locked
/// gimbal (model it as a rotor). Far beyond it the stiffness swamps the structure's in the
/// frozen-mode solve: the l-frame's CMG at $k_g = 10^{80}$ N m/rad gave 3077 Hz for its
/// 1.1387 Hz mode, at $10^{300}$ $3\cdot10^{111}$ Hz, and at `f64::MAX` the solver panicked.
pub(super) fn check_servo_frequency(c: &super::Cmg, p: &str) -> Result<(), StructureError> {
    let (_, hi) = BEAM_FREQUENCY_SCALE_RANGE_RAD_S;
    let w =
        (c.gimbal_stiffness_n_m_rad / (c.gimbal_inertia_kg_m2 + c.transverse_inertia_kg_m2)).sqrt();
    if w <= hi {
        return Ok(());
    }
    Err(StructureError::invalid(
        format!("{p}.gimbal_stiffness_n_m_rad"),
        format!(
            "the servo frequency sqrt(k_g / (gimbal_inertia_kg_m2 + transverse_inertia_kg_m2)) \
             = {} rad/s exceeds {hi:e} rad/s (a servo that stiff is a locked gimbal: model \
             the CMG as a rotor; README: Input domain)",
            gyrobeam_numerics::compact(w)
        ),
    ))
}

/// A member's length resolved by its end nodes' positions
/// ([`MIN_LENGTH_TO_POSITION_RATIO`](super::MIN_LENGTH_TO_POSITION_RATIO)); the refusal names
/// the largest coordinate (`nodes[k].position_m[j]`, or `imported.dofs` for an imported
/// node: `imported` nodes come first in `nodes`).
pub(super) fn check_resolution(
    nodes: &[crate::geometry::Node],
    ends: [usize; 2],
    length_m: f64,
    beam: &str,
    imported: usize,
) -> Result<(), StructureError> {
    let ratio = super::MIN_LENGTH_TO_POSITION_RATIO;
    let (mut at, mut big) = ((ends[0], 0), 0.0f64);
    for &n in &ends {
        for (j, x) in nodes[n].position_m.iter().enumerate() {
            if x.abs() > big {
                (at, big) = ((n, j), x.abs());
            }
        }
    }
    if length_m >= ratio * big {
        return Ok(());
    }
    let (n, j) = at;
    let field = match n.checked_sub(imported) {
        Some(k) => format!("nodes[{k}].position_m[{j}]"),
        None => "imported.dofs".to_string(),
    };
    Err(StructureError::invalid(
        field,
        format!(
            "|{}| m at node \"{}\" is more than {:e} times the length of {beam} ({} m): \
             positions hold 16 significant digits, so that length would be lost to rounding \
             (give positions relative to a point near the structure; README: Input domain)",
            gyrobeam_numerics::compact(big),
            nodes[n].name,
            1.0 / ratio,
            gyrobeam_numerics::compact(length_m)
        ),
    ))
}

pub(super) fn positive(v: f64, field: String) -> Result<f64, StructureError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(StructureError::invalid(
            field,
            format!("must be > 0, got {}", gyrobeam_numerics::compact(v)),
        ))
    }
}

pub(super) fn non_negative(v: f64, field: String) -> Result<f64, StructureError> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(StructureError::invalid(
            field,
            format!("must be >= 0, got {}", gyrobeam_numerics::compact(v)),
        ))
    }
}

pub(super) fn finite(v: f64, field: String) -> Result<f64, StructureError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(StructureError::invalid(
            field,
            format!("must be finite, got {}", gyrobeam_numerics::compact(v)),
        ))
    }
}

/// The characters a name in a model file may hold: [`NAME_RULE`]. Names become CSV
/// fields (`dofs.csv`), file names (`G_<part>.mtx`), response keys (`NODE.ux`,
/// `ROTOR.radial_force`, `<member>#<k>` for points inside a member) and command-line
/// values, so separators, path characters, white space and a leading `-` are refused.
pub fn check_name(path: &str, name: &str) -> Result<(), StructureError> {
    let ok = !name.is_empty()
        && name.len() <= MAX_NAME_LEN
        && !name.starts_with('-')
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-');
    if ok {
        Ok(())
    } else if name.is_empty() {
        Err(StructureError::invalid(path, "empty name"))
    } else {
        Err(StructureError::invalid(
            path,
            format!("{:?} is not a valid name ({NAME_RULE})", shown(name)),
        ))
    }
}

/// Longest name accepted, in bytes.
pub const MAX_NAME_LEN: usize = 64;

/// What [`check_name`] accepts, as its messages say it.
pub const NAME_RULE: &str = "1 to 64 ASCII letters, digits, '_' and '-', not starting with '-'";

/// A name as a message shows it: at most 40 characters.
fn shown(name: &str) -> String {
    if name.chars().count() <= 40 {
        name.to_string()
    } else {
        name.chars().take(37).collect::<String>() + "..."
    }
}

/// A node name of an imported `dofs.csv`: a name ([`check_name`]), or the name of a point
/// inside a member as gyrobeam's own export writes it, `<member>#<k>` with `k` a positive
/// integer.
pub(super) fn check_point_name(path: &str, name: &str) -> Result<(), StructureError> {
    match name.split_once('#') {
        Some((member, k))
            if check_name(path, member).is_ok()
                && !k.is_empty()
                && k.bytes().all(|b| b.is_ascii_digit()) =>
        {
            Ok(())
        }
        _ => check_name(path, name).map_err(|_| {
            StructureError::invalid(
                path,
                format!(
                    "{:?} is not a valid name ({NAME_RULE}; or <member>#<k> for a point inside a member)",
                    shown(name)
                ),
            )
        }),
    }
}

/// Checks that `names` are valid ([`check_name`], or [`check_point_name`] for the rows of
/// an imported `dofs.csv`, whose path is `imported.dofs`) and unique.
pub(super) fn unique<'a>(
    names: impl Iterator<Item = (String, &'a str)>,
) -> Result<(), StructureError> {
    let mut seen: HashMap<&str, String> = HashMap::new();
    for (path, name) in names {
        if path == "imported.dofs" {
            check_point_name(&path, name)?;
        } else {
            check_name(&path, name)?;
        }
        if let Some(first) = seen.get(name) {
            return Err(StructureError::invalid(
                path,
                format!("duplicate name \"{name}\" (first used at {first})"),
            ));
        }
        seen.insert(name, path.trim_end_matches(".name").to_string());
    }
    Ok(())
}

pub(super) fn inertia_tensor(
    j: [[f64; 3]; 3],
    field: &str,
) -> Result<[[f64; 3]; 3], StructureError> {
    let size = j.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    for (r, c) in [(0, 1), (0, 2), (1, 2)] {
        if (j[r][c] - j[c][r]).abs() > 1e-9 * size {
            return Err(StructureError::invalid(
                format!("{field}[{r}][{c}]"),
                format!(
                    "inertia tensor not symmetric ({} vs {})",
                    gyrobeam_numerics::compact(j[r][c]),
                    gyrobeam_numerics::compact(j[c][r])
                ),
            ));
        }
    }
    let mut s = j;
    for (r, c) in [(0, 1), (0, 2), (1, 2)] {
        let m = 0.5 * (j[r][c] + j[c][r]);
        s[r][c] = m;
        s[c][r] = m;
    }
    let e = nalgebra::Matrix3::from_fn(|r, c| s[r][c]).symmetric_eigenvalues();
    let tol = 1e-12 * size;
    let (a, b, c) = (e[0], e[1], e[2]);
    if a < -tol || b < -tol || c < -tol {
        return Err(StructureError::invalid(
            field,
            format!("not positive semidefinite (principal moments {a:e}, {b:e}, {c:e})"),
        ));
    }
    if a > b + c + tol || b > a + c + tol || c > a + b + tol {
        return Err(StructureError::invalid(
            field,
            format!("principal moments {a:e}, {b:e}, {c:e} violate the triangle inequality of a physical body"),
        ));
    }
    Ok(s)
}

impl StructureModel {
    /// Every file speed within its part's [`StructureModel::spin_limit_rad_s`].
    pub(super) fn check_file_spins(&self) -> Result<(), StructureError> {
        let speeds = self
            .rotors
            .iter()
            .map(|r| r.spin_rad_s)
            .chain(self.cmgs.iter().map(|c| c.spin_rad_s));
        for (part, w) in speeds.enumerate() {
            let limit = self.spin_limit_rad_s(part);
            if w.abs() > limit {
                let (list, k, is, it) = match part.checked_sub(self.rotors.len()) {
                    None => {
                        let r = &self.rotors[part];
                        (
                            "rotors",
                            part,
                            r.spin_inertia_kg_m2,
                            r.transverse_inertia_kg_m2,
                        )
                    }
                    Some(c) => {
                        let g = &self.cmgs[c];
                        ("cmgs", c, g.spin_inertia_kg_m2, g.transverse_inertia_kg_m2)
                    }
                };
                // The limit is set by the speed and the inertia ratio together: both named.
                return Err(StructureError::invalid(
                    format!("{list}[{k}].spin_rad_s"),
                    format!(
                        "|{}| rad/s exceeds the limit of {limit:.3e} rad/s that \
                         {list}[{k}].spin_inertia_kg_m2 = {} over transverse_inertia_kg_m2 = {} \
                         allows (I_S |W| / I_T at most {:e} x the structure's frequency scale; \
                         README: Input domain)",
                        gyrobeam_numerics::compact(w),
                        gyrobeam_numerics::compact(is),
                        gyrobeam_numerics::compact(it),
                        crate::limits::MAX_GYROSCOPIC_RATIO
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Attachments need every dof of their node; supports name existing dofs.
    pub(super) fn check_imported_dofs(&self) -> Result<(), StructureError> {
        if self.imported.is_none() {
            return Ok(());
        }
        let need_all = |node: usize, field: String, what: &str| -> Result<(), StructureError> {
            let d = self.node_dofs(node);
            match Dof::ALL.into_iter().find(|x| !d[x.index()]) {
                Some(missing) => Err(StructureError::invalid(
                    field,
                    format!(
                        "imported node \"{}\" has no {} row in the dof table ({what} needs all six dofs of its node)",
                        self.nodes[node].name,
                        missing.name()
                    ),
                )),
                None => Ok(()),
            }
        };
        for (i, b) in self.rigid_bodies.iter().enumerate() {
            need_all(b.node, format!("rigid_bodies[{i}].node"), "a rigid body")?;
        }
        for (i, r) in self.rotors.iter().enumerate() {
            need_all(r.node, format!("rotors[{i}].node"), "a rotor")?;
        }
        for (i, c) in self.cmgs.iter().enumerate() {
            need_all(c.node, format!("cmgs[{i}].node"), "a CMG")?;
        }
        for (i, s) in self.supports.iter().enumerate() {
            let d = self.node_dofs(s.node);
            if let Some(k) = (0..6).find(|&k| s.fixed[k] && !d[k]) {
                return Err(StructureError::invalid(
                    format!("supports[{i}].dofs"),
                    format!(
                        "imported node \"{}\" has no {} row in the dof table",
                        self.nodes[s.node].name,
                        Dof::ALL[k].name()
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The assembled mass (attachments included) must be positive definite; a failure
    /// names the imported dof.
    pub(super) fn check_imported_mass(&self) -> Result<(), StructureError> {
        let Some(imp) = &self.imported else {
            return Ok(());
        };
        let sys = AssembledSystem::new(self);
        let Err(i) = SparseLdlt::factor_checked(&sys.mass, 1e-13) else {
            return Ok(());
        };
        let where_ = match sys.coordinates[i] {
            Coordinate::Node { point, dof } if point < imp.nodes.len() => imp
                .rows
                .iter()
                .position(|&(n, d)| n == point && d == dof)
                .map(|row| imp.describe(row)),
            _ => None,
        };
        Err(StructureError::invalid(
            "imported.mass_matrix",
            format!(
                "{}: the mass (attachments included) is singular or not positive definite at {} (give every dof mass, or condense massless dofs before import)",
                self.spec.imported.as_ref().map_or("", |f| f.mass_matrix.as_str()),
                where_.unwrap_or_else(|| format!("coordinate {i}"))
            ),
        ))
    }

    pub(super) fn check_connected(&self) -> Result<(), StructureError> {
        let beams = self.beams.iter().map(|b| (b.from, b.to));
        // Imported nodes are joined by the imported matrices' off-diagonal couplings.
        let imported = self.imported.iter().flat_map(|imp| {
            imp.stiffness
                .triplets()
                .chain(imp.mass.triplets())
                .filter(|&(_, _, v)| v != 0.0)
                .map(move |(r, c, _)| (imp.rows[r].0, imp.rows[c].0))
                .filter(|(a, b)| a != b)
        });
        let n_imported = self.imported.as_ref().map_or(0, |i| i.nodes.len());
        match gyrobeam_numerics::first_unconnected(self.nodes.len(), beams.chain(imported)) {
            Some(i) => {
                let field = if i < n_imported {
                    "imported.dofs".to_string()
                } else {
                    format!("nodes[{}]", i - n_imported)
                };
                Err(StructureError::invalid(
                    field,
                    format!(
                        "node \"{}\" is not connected to node \"{}\" by beams{} (the structure is in several pieces)",
                        self.nodes[i].name,
                        self.nodes[0].name,
                        if n_imported > 0 { " or imported matrices" } else { "" }
                    ),
                ))
            }
            None => Ok(()),
        }
    }

    /// A structure of one node and no beams must carry its own mass and inertia.
    pub(super) fn check_lone_node_mass(&self) -> Result<(), StructureError> {
        if !self.beams.is_empty() || self.imported.is_some() {
            return Ok(());
        }
        let m = node_lumped_mass(self, 0);
        let translation = m[(0, 0)];
        let rot = m.fixed_view::<3, 3>(3, 3).into_owned();
        let pd = translation > 0.0 && rot.cholesky().is_some();
        if pd {
            Ok(())
        } else {
            Err(StructureError::invalid(
                "rigid_bodies",
                "a structure without beams needs a rigid body (or rotor) giving its node positive mass and inertia",
            ))
        }
    }
}
