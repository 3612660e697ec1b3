//! Finite-element assembly of a [`StructureModel`]: mesh, dof numbering (reverse
//! Cuthill-McKee, supported dofs eliminated), sparse $M$, $K$, the gyroscopic matrices per
//! unit speed of each spinning part, and the CMG servo damping.
//!
//! # Equations of motion
//! $M q'' + (D + \sum_r \Omega_r G_r) q' + K q = 0$ with $q$ the node displacements and
//! small rotations (global axes) plus one gimbal angle $\delta$ per CMG.
//!
//! **Rotor** (axis $a$, spin $\Omega$ relative to its node, held by its motor): node mass
//! $m$ on the translations, $I_T(1 - aa^T) + I_S aa^T$ on the rotations, and
//! $G_r = -I_S \[a\]_\times$ on the node rotations (the schema's sign: $G q'$ appears on the
//! left).
//!
//! **CMG** (gimbal axis $g$, spin axis $s = s_0 + \delta c$, $c = g \times s_0$). With the
//! node's body angular velocity $\omega_b = \theta' - \tfrac12 \theta\times\theta'$ to
//! second order and the gimbal frame's $\omega_g = \omega_b + \delta' g$, the kinetic
//! energy is
//! $T = \tfrac12 \omega_g^T J_r \omega_g + I_S\Omega\, s\cdot\omega_g + \tfrac12 J_g (g\cdot\omega_g)^2 + \text{const}$,
//! $J_r = I_T(1 - s s^T) + I_S s s^T$. To second order in $(\theta, \delta)$:
//! * $\tfrac12\omega_g^T J_r\omega_g$ with $J_r$ at $s_0$ (the $\delta$ dependence of
//!   $J_r$ is third order) and $g^T J_r g = I_T$, $J_r g = I_T g$ (as $g \perp s_0$);
//! * $I_S\Omega\, s_0\cdot\omega_b = I_S\Omega(s_0\cdot\theta' - \tfrac12 \theta'^T\[s_0\]_\times\theta)$:
//!   a total derivative plus the rotor's gyroscopic term $-I_S\Omega\[s_0\]_\times$ on $\theta$;
//! * $I_S\Omega\,\delta\, c\cdot\omega_g = I_S\Omega\,\delta\, c\cdot\theta'$ (since $c\cdot g = 0$):
//!   Lagrange's equations give $G_{\theta\delta} = I_S\Omega c$, $G_{\delta\theta} = -I_S\Omega c^T$;
//! * $s_0\cdot g = 0$ removes the $\delta'$ term of $I_S\Omega\, s_0\cdot\omega_g$.
//!
//! Hence the mass blocks $M_{\theta\theta} = J_r + J_g gg^T$, $M_{\theta\delta} = (I_T + J_g) g$,
//! $M_{\delta\delta} = I_T + J_g$, the servo $k_g$ on $K_{\delta\delta}$ and $c_g$ on
//! $D_{\delta\delta}$. A locked gimbal ($\delta \equiv 0$) leaves a rotor plus the rigid
//! inertia $J_g g g^T$; that limit is tested.

use std::ops::AddAssign;

use nalgebra::{Matrix3, Matrix6, Vector3};

use crate::element::{local_matrices, rotation, Matrix12};
use crate::model::StructureModel;
use crate::sparse::{reverse_cuthill_mckee, CsrMatrix};
use crate::spec::Dof;
use crate::StructureError;

pub(crate) fn skew(v: [f64; 3]) -> Matrix3<f64> {
    Matrix3::new(0.0, -v[2], v[1], v[2], 0.0, -v[0], -v[1], v[0], 0.0)
}

/// The 6x6 mass of everything attached to node `node` (rigid bodies, rotors, CMGs with
/// their gimbal frames), on the node's (ux, uy, uz, rx, ry, rz), global axes.
///
/// A rigid body of mass $m$ and inertia $J$ with centre of mass at offset $d$ contributes
/// $\begin{pmatrix} m 1 & -m\[d\]_\times \\ m\[d\]_\times & J + m\[d\]_\times^T\[d\]_\times\end{pmatrix}$;
/// a rotor $m 1$ and $I_T(1 - aa^T) + I_S aa^T$; a CMG in addition $J_g g g^T$.
pub fn node_lumped_mass(model: &StructureModel, node: usize) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for b in model.rigid_bodies().iter().filter(|b| b.node == node) {
        m += rigid_body_mass(b);
    }
    for r in model.rotors().iter().filter(|r| r.node == node) {
        m += spinner_mass(
            r.axis,
            r.mass_kg,
            r.spin_inertia_kg_m2,
            r.transverse_inertia_kg_m2,
        );
    }
    for c in model.cmgs().iter().filter(|c| c.node == node) {
        m += spinner_mass(
            c.spin_axis,
            c.mass_kg,
            c.spin_inertia_kg_m2,
            c.transverse_inertia_kg_m2,
        );
        let g = Vector3::from(c.gimbal_axis);
        m.fixed_view_mut::<3, 3>(3, 3)
            .add_assign(&(g * g.transpose() * c.gimbal_inertia_kg_m2));
    }
    m
}

pub(crate) fn rigid_body_mass(b: &crate::RigidBody) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    let d = skew(b.offset_m);
    let j = Matrix3::from_fn(|r, c| b.inertia_kg_m2[r][c]);
    let mm = b.mass_kg;
    m.fixed_view_mut::<3, 3>(0, 0)
        .add_assign(&(Matrix3::identity() * mm));
    m.fixed_view_mut::<3, 3>(0, 3).add_assign(&(-d * mm));
    m.fixed_view_mut::<3, 3>(3, 0).add_assign(&(d * mm));
    m.fixed_view_mut::<3, 3>(3, 3)
        .add_assign(&(j + d.transpose() * d * mm));
    m
}

pub(crate) fn spinner_mass(axis: [f64; 3], mass: f64, is: f64, it: f64) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    let eye = Matrix3::identity();
    let a = Vector3::from(axis);
    let aa = a * a.transpose();
    m.fixed_view_mut::<3, 3>(0, 0).add_assign(&(eye * mass));
    m.fixed_view_mut::<3, 3>(3, 3)
        .add_assign(&((eye - aa) * it + aa * is));
    m
}

/// What a coordinate of the assembled system is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coordinate {
    /// A dof of mesh point `point` (see [`AssembledSystem::points`]).
    Node {
        /// Mesh point index.
        point: usize,
        /// Which dof.
        dof: Dof,
    },
    /// The gimbal angle of CMG `cmg` (index into [`StructureModel::cmgs`]).
    Gimbal {
        /// CMG index.
        cmg: usize,
    },
}

/// A point of the mesh: a model node or a point inside a beam member.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshPoint {
    /// Position \[m\].
    pub position_m: [f64; 3],
    /// The model node it is, if any.
    pub node: Option<usize>,
    /// The beam member it lies inside, if it is not a model node.
    pub beam: Option<usize>,
}

/// One beam element of the mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshElement {
    /// Its member (index into [`StructureModel::beams`]).
    pub beam: usize,
    /// Start and end mesh points.
    pub points: [usize; 2],
    /// Length \[m\].
    pub length_m: f64,
}

/// The assembled finite-element system of a structure.
#[derive(Debug, Clone)]
pub struct AssembledSystem {
    /// Mesh points (model nodes first, in file order).
    pub points: Vec<MeshPoint>,
    /// Beam elements.
    pub elements: Vec<MeshElement>,
    /// The free coordinates (supported dofs eliminated), in solver order.
    pub coordinates: Vec<Coordinate>,
    /// `index[point][dof]`: the coordinate number of a mesh point's dof, if free.
    pub index: Vec<[Option<usize>; 6]>,
    /// Coordinate of each CMG's gimbal angle.
    pub gimbal_index: Vec<usize>,
    /// Mass matrix $M$.
    pub mass: CsrMatrix,
    /// Stiffness matrix $K$.
    pub stiffness: CsrMatrix,
    /// Damping (CMG servos) $D$.
    pub damping: CsrMatrix,
    /// Gyroscopic matrix per unit speed of each spinning part (rotors, then CMGs).
    pub gyroscopic: Vec<CsrMatrix>,
    /// The imported structure's mass on the system coordinates (its part of $M$), if the
    /// model has `imported` matrices.
    pub imported_mass: Option<CsrMatrix>,
}

impl AssembledSystem {
    /// Refuses a mesh with no free coordinate (every degree of freedom of every mesh node
    /// supported, no CMG gimbal): nothing can move, so there is no natural frequency and no
    /// response to compute. The exact method still has the members' own clamped modes.
    pub fn check_moves(&self) -> Result<(), StructureError> {
        if self.coordinates.is_empty() {
            return Err(StructureError::invalid(
                "supports",
                "every degree of freedom of the mesh is supported, so nothing moves (no \
                 natural frequency, no response); free a degree of freedom, give a beam \
                 more `elements`, or use the exact method, which keeps each member's \
                 clamped modes",
            ));
        }
        self.check_factor_size()
    }

    /// Refuses a mesh whose sparse factor would hold more than
    /// [`MAX_FACTOR_ENTRIES`](crate::limits::MAX_FACTOR_ENTRIES) entries or take more than
    /// [`MAX_FACTOR_WORK`](crate::limits::MAX_FACTOR_WORK) multiply-adds (members coupling
    /// almost every node to every other), naming `beams`.
    pub fn check_factor_size(&self) -> Result<(), StructureError> {
        let pattern = self.stiffness.combine(1.0, &self.mass, 1.0);
        let (entries, work) = crate::SparseLdlt::factor_size(&pattern);
        crate::limits::check_factor(entries, work, "the mesh", "")
    }

    /// Assembles `model`.
    pub fn new(model: &StructureModel) -> Self {
        let mut points: Vec<MeshPoint> = model
            .nodes()
            .iter()
            .enumerate()
            .map(|(i, n)| MeshPoint {
                position_m: n.position_m,
                node: Some(i),
                beam: None,
            })
            .collect();
        let mut elements = Vec::new();
        for (bi, b) in model.beams().iter().enumerate() {
            let (p0, p1) = (
                model.nodes()[b.from].position_m,
                model.nodes()[b.to].position_m,
            );
            let ne = b.elements;
            let mut prev = b.from;
            for e in 0..ne {
                let next = if e + 1 == ne {
                    b.to
                } else {
                    let t = (e + 1) as f64 / ne as f64;
                    points.push(MeshPoint {
                        position_m: [0, 1, 2].map(|k| p0[k] + t * (p1[k] - p0[k])),
                        node: None,
                        beam: Some(bi),
                    });
                    points.len() - 1
                };
                elements.push(MeshElement {
                    beam: bi,
                    points: [prev, next],
                    length_m: b.length_m / ne as f64,
                });
                prev = next;
            }
        }
        // Ordering: reverse Cuthill-McKee on the mesh graph, CMG angles after their node.
        let mut adjacency = vec![Vec::new(); points.len()];
        for e in &elements {
            adjacency[e.points[0]].push(e.points[1]);
            adjacency[e.points[1]].push(e.points[0]);
        }
        if let Some(imp) = model.imported() {
            for (r, c, _) in imp.stiffness.triplets().chain(imp.mass.triplets()) {
                let (a, b) = (imp.rows[r].0, imp.rows[c].0);
                if a != b {
                    adjacency[a].push(b);
                }
            }
            for list in &mut adjacency {
                list.sort_unstable();
                list.dedup();
            }
        }
        let order = reverse_cuthill_mckee(&adjacency);
        // Dofs that do not exist (imported nodes with fewer than six rows) count as fixed.
        let mut fixed = vec![[false; 6]; points.len()];
        for (p, f) in fixed.iter_mut().enumerate().take(model.nodes().len()) {
            let present = model.node_dofs(p);
            for k in 0..6 {
                f[k] = !present[k];
            }
        }
        for s in model.supports() {
            for k in 0..6 {
                fixed[s.node][k] |= s.fixed[k];
            }
        }
        let mut coordinates = Vec::new();
        let mut index = vec![[None; 6]; points.len()];
        let mut gimbal_index = vec![0; model.cmgs().len()];
        for &p in &order {
            for (k, dof) in Dof::ALL.into_iter().enumerate() {
                if !fixed[p][k] {
                    index[p][k] = Some(coordinates.len());
                    coordinates.push(Coordinate::Node { point: p, dof });
                }
            }
            for (ci, c) in model.cmgs().iter().enumerate() {
                if c.node == p {
                    gimbal_index[ci] = coordinates.len();
                    coordinates.push(Coordinate::Gimbal { cmg: ci });
                }
            }
        }
        let n = coordinates.len();
        let mut tm = Vec::new();
        let mut tk = Vec::new();
        let mut td = Vec::new();
        for e in &elements {
            let (ke, me) = element_global(model, e);
            let dofs: Vec<Option<usize>> = (0..12).map(|i| index[e.points[i / 6]][i % 6]).collect();
            for r in 0..12 {
                let Some(gr) = dofs[r] else { continue };
                for c in 0..12 {
                    let Some(gc) = dofs[c] else { continue };
                    tk.push((gr, gc, ke[(r, c)]));
                    tm.push((gr, gc, me[(r, c)]));
                }
            }
        }
        let mut imported_mass = None;
        if let Some(imp) = model.imported() {
            let at = |row: usize| {
                let (node, dof) = imp.rows[row];
                index[node][dof.index()]
            };
            let mut ti = Vec::new();
            for (r, c, v) in imp.mass.triplets() {
                if let (Some(i), Some(j)) = (at(r), at(c)) {
                    tm.push((i, j, v));
                    ti.push((i, j, v));
                }
            }
            for (r, c, v) in imp.stiffness.triplets() {
                if let (Some(i), Some(j)) = (at(r), at(c)) {
                    tk.push((i, j, v));
                }
            }
            imported_mass = Some(CsrMatrix::from_triplets(n, ti));
        }
        for node in 0..model.nodes().len() {
            let m6 = node_lumped_mass(model, node);
            for r in 0..6 {
                let Some(gr) = index[node][r] else { continue };
                for c in 0..6 {
                    if let Some(gc) = index[node][c] {
                        if m6[(r, c)] != 0.0 {
                            tm.push((gr, gc, m6[(r, c)]));
                        }
                    }
                }
            }
        }
        let mut gyroscopic = Vec::new();
        for r in model.rotors() {
            let g = skew(r.axis) * (-r.spin_inertia_kg_m2);
            let mut t = Vec::new();
            push_rot(&mut t, &index[r.node], &g);
            gyroscopic.push(CsrMatrix::from_triplets(n, t));
        }
        for (ci, c) in model.cmgs().iter().enumerate() {
            let d = gimbal_index[ci];
            let is = c.spin_inertia_kg_m2;
            let g = skew(c.spin_axis) * (-is);
            let cv = crate::geometry::cross(c.gimbal_axis, c.spin_axis);
            let mut t = Vec::new();
            push_rot(&mut t, &index[c.node], &g);
            let coupling = c.transverse_inertia_kg_m2 + c.gimbal_inertia_kg_m2;
            for k in 0..3 {
                if let Some(i) = index[c.node][3 + k] {
                    t.push((i, d, is * cv[k]));
                    t.push((d, i, -is * cv[k]));
                    tm.push((i, d, coupling * c.gimbal_axis[k]));
                    tm.push((d, i, coupling * c.gimbal_axis[k]));
                }
            }
            tm.push((d, d, coupling));
            tk.push((d, d, c.gimbal_stiffness_n_m_rad));
            td.push((d, d, c.gimbal_damping_n_m_s_rad));
            gyroscopic.push(CsrMatrix::from_triplets(n, t));
        }
        AssembledSystem {
            points,
            elements,
            coordinates,
            index,
            gimbal_index,
            mass: CsrMatrix::from_triplets(n, tm),
            stiffness: CsrMatrix::from_triplets(n, tk),
            damping: CsrMatrix::from_triplets(n, td),
            gyroscopic,
            imported_mass,
        }
    }

    /// Number of free coordinates.
    pub fn dim(&self) -> usize {
        self.coordinates.len()
    }

    /// $G = \sum_r \Omega_r G_r$ for the spins of the spinning parts.
    pub fn gyroscopic_at(&self, spins_rad_s: &[f64]) -> CsrMatrix {
        let t = self
            .gyroscopic
            .iter()
            .zip(spins_rad_s)
            .flat_map(|(g, &w)| {
                g.triplets()
                    .map(move |(r, c, v)| (r, c, w * v))
                    .collect::<Vec<_>>()
            })
            .collect();
        CsrMatrix::from_triplets(self.dim(), t)
    }
}

fn push_rot(t: &mut Vec<(usize, usize, f64)>, idx: &[Option<usize>; 6], g: &Matrix3<f64>) {
    for r in 0..3 {
        for c in 0..3 {
            if let (Some(i), Some(j)) = (idx[3 + r], idx[3 + c]) {
                if g[(r, c)] != 0.0 {
                    t.push((i, j, g[(r, c)]));
                }
            }
        }
    }
}

/// Global stiffness and mass of one element.
pub(crate) fn element_global(model: &StructureModel, e: &MeshElement) -> (Matrix12, Matrix12) {
    let b = &model.beams()[e.beam];
    let (kl, ml) = local_matrices(
        e.length_m,
        b.mass_per_length_kg_m,
        b.ea_n,
        b.ei_y_n_m2,
        b.ei_z_n_m2,
        b.gj_n_m2,
        b.polar_inertia_per_length_kg_m,
    );
    let t = rotation(&b.axes);
    (t.transpose() * kl * t, t.transpose() * ml * t)
}
