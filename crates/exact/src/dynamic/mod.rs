//! The assembled Hermitian dynamic matrix and the Wittrick-Williams count.
//!
//! # Sign convention
//!
//! The joint equations are $M\ddot q + G\dot q + Kq = 0$ (model-file convention, rotor
//! $G = -I_S\Omega\[a\]_\times$ on the joint rotations); with $q = x e^{i\omega t}$,
//! $\omega > 0$, they become $D(\omega)x = 0$ with
//! $$D(\omega) = K_{dyn}(\omega) - \omega^2 M_J + i\omega G_J,$$
//! $K_{dyn}$ the exact member dynamic stiffness ([`crate::member`]). $iG_J$ is Hermitian
//! ($G_J$ real skew), so $D$ is Hermitian.
//!
//! # Every eigenvalue crosses zero downward
//!
//! Let $\mu(\omega)$ be an eigenvalue of $D(\omega)$ with unit eigenvector $v$. For a member,
//! $v^H K_{dyn} v = 2U - \omega^2\,2T_m$ with $U \ge 0$ the strain energy and $T_m$ the
//! kinetic-energy integral ($\int m|w|^2/2$ and the like) of the exact member solution with
//! end values $v$, and $dK_{dyn}/d\omega$ gives $v^H K_{dyn}' v = -2\omega\,2T_m$ (the
//! end-value variation of the exact solution drops out by stationarity). With
//! $T = T_m + v^H M_J v/2$,
//! $$\mu' = v^H D' v = -4\omega T + i\,v^H G_J v.$$
//! At a crossing $\mu = 0$: $2U - 2\omega^2T + i\omega\,v^HG_Jv = 0$, so
//! $i\,v^H G_J v = -2(U - \omega^2 T)/\omega$ and
//! $$\mu' = -\frac{2(U + \omega^2T)}{\omega} < 0.$$
//! So the count of negative eigenvalues rises by one at each natural frequency (by $m$ at
//! an $m$-fold one) and changes otherwise only where a member pole passes, which $J_0$
//! compensates: $N(\omega) = J_0(\omega) + s\{D(\omega)\} - s\{D(0^+)\} + z_0$ counts the
//! listed natural frequencies in $[0, \omega)$ (rule at $0^+$ in [`crate::rigid`]).
//!
//! # Rigid motions deflated exactly
//!
//! $D$ is not factorised in joint coordinates, where the rigid-body block would be the
//! difference of stiffness terms $\sim EI/L^3$ that cancel to leave $-\omega^2 M$: at a
//! nutation of $10^{-13}$ rad/s every digit would be lost. Instead, with the rigid basis $R$
//! and the other coordinates $E$, $q = R\eta + E\xi$ (invertible: $R$ is square and
//! nonsingular on the reference coordinates), and since $K_sR = 0$ exactly,
//! $$T^HDT = \begin{pmatrix} E^TK_sE + E^T\hat D E & E^T\hat D R\\ R^T\hat D E & R^T\hat DR
//! \end{pmatrix},\qquad \hat D = \omega^2\textstyle\sum\Delta_m - \omega^2M_J + i\omega G_J,$$
//! every block formed without cancellation; it has the inertia of $D$ (Sylvester).
//!
//! # Storage and factorisation
//!
//! $K_s$, $M_J$, $G_J$ and each evaluation's member terms are kept on the structural
//! pattern of the free freedoms (`pattern.rs`), so memory grows with the members.
//! Small frames ([`DENSE_ORDER`]) are factorised dense ([`HermitianLdl`]); larger ones by
//! node blocks ([`crate::block_ldlh`]): a block per joint (its freedoms other than the
//! rigid coordinates), per CMG gimbal and per member pole coordinate, the rigid coordinates
//! a border eliminated last. Both give the inertia and $\ln|\det|$ of the same matrix.

use num_complex::Complex64 as C64;

mod factor;
mod joint_mass;

pub use factor::DynamicFactor;
mod node_blocks;

use joint_mass::{cliques, joint_mass, unit};
pub(crate) use joint_mass::{cmg_block, rigid_body_block, rotor_block};
use node_blocks::Blocks;

use crate::block_ldlh::BlockMatrix;
use crate::error::{invalid, ExactError};
use crate::frame::Frame;
use crate::ldlh::{HermitianLdl, HermitianMatrix, Inertia};
use crate::member::MemberStiffness;
use crate::pattern::FreePattern;
use crate::rigid::{skew_rows, RigidBasis, ZeroFrequencyRule};

/// The largest number of free joint freedoms the dense factorisation
/// ([`Factorisation::Dense`]) takes: its matrix is about $16n^2$ bytes and each evaluation
/// factors it in $n^3/3$ complex operations (several seconds at 2,000).
pub const MAX_DENSE_ORDER: usize = 2000;

/// Up to this many free joint freedoms and members together (a member's pole blocks add
/// coordinates of their own near its clamped frequencies) the dynamic matrix is factorised
/// dense (the choice of [`ExactModel::new`]); above it by node blocks
/// ([`Factorisation::Sparse`]), whose cost grows with the members and their fill instead of
/// $n^3$.
pub const DENSE_ORDER: usize = 200;

/// How the dynamic matrix is factorised. Both give the inertia and determinant of the same
/// matrix; they differ in cost and in where pivoting may look.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Factorisation {
    /// Dense Bunch-Kaufman $LDL^H$ over the whole matrix ([`HermitianLdl`]).
    Dense,
    /// Sparse $LDL^H$ by node blocks in a minimum-degree order, Bunch-Kaufman within each
    /// block ([`crate::block_ldlh`]).
    Sparse,
}

#[derive(Debug, Clone)]
struct PreparedMember {
    dofs: [Option<usize>; 12],
    stiffness: MemberStiffness,
    /// Entry index on the pattern of each pair of its end freedoms ([`FreePattern::slots`]).
    slots: Vec<usize>,
}

/// `out[slot] += k` over a member's entries.
fn scatter(out: &mut [f64], slots: &[usize], k: &crate::member::Mat12) {
    for (row, ks) in k.iter().zip(slots.chunks_exact(12)) {
        for (v, &t) in row.iter().zip(ks) {
            if t != usize::MAX {
                out[t] += v;
            }
        }
    }
}

/// A frame prepared for the exact method: static stiffness, joint mass, gyroscopic matrix
/// and rigid basis over the free degrees of freedom, stored on their structural pattern.
#[derive(Debug, Clone)]
pub struct ExactModel {
    frame: Frame,
    members: Vec<PreparedMember>,
    dof: Vec<Option<usize>>,
    n_free: usize,
    pattern: FreePattern,
    ks: Vec<f64>,
    mj: Vec<f64>,
    g: Vec<f64>,
    rigid: RigidBasis,
    /// Nonzeros $(i, R_{ic})$ of each column $c$ of $R$.
    r_nz: Vec<Vec<(usize, f64)>>,
    /// Nonzeros $(c, R_{ic})$ of each row $i$ of $R$.
    rt: Vec<Vec<(usize, f64)>>,
    /// Index among the other coordinates of each free freedom (`None`: a rigid one).
    other_index: Vec<Option<usize>>,
    /// $R^TG$ ($n_R\times n$, column-major) at the current spins.
    rg: Vec<f64>,
    rule: ZeroFrequencyRule,
    blocks: Option<Blocks>,
}

/// A member's extra coordinate at one frequency: its member, column over the member's
/// twelve end freedoms, and diagonal.
struct Extra {
    member: usize,
    col: [f64; 12],
    e: f64,
}

struct DynamicPart {
    y: Vec<f64>,
    extra: Vec<f64>,
    j0: usize,
    ln_pole: f64,
    aug: Vec<Extra>,
}

/// What [`ExactModel::transformed`] reports besides the entries.
struct Transformed {
    /// $\sum_m J_0$.
    clamped_count: usize,
    /// $\sum\ln|d_m| - \sum\ln|e_k|$.
    ln_pole: f64,
    /// Extra coordinates with a negative diagonal.
    negative_extra: usize,
    /// Number of extra coordinates.
    extra: usize,
}

/// One evaluation of the dynamic matrix at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// Frequency $\omega$ [rad/s].
    pub omega_rad_s: f64,
    /// $N(\omega)$: listed natural frequencies in $[0, \omega)$ with multiplicity.
    pub count: usize,
    /// $\sum_m J_0$ of the members.
    pub clamped_count: usize,
    /// Inertia of $D(\omega)$ (that of the augmented matrix less the extra coordinates').
    pub inertia: Inertia,
    /// $\ln|\det D \prod_m d_m|$ (member pole factors $d_m$ removed): smooth through the
    /// member poles, zero only at natural frequencies.
    pub ln_abs_scaled_det: f64,
}

impl Evaluation {
    /// A continuous function with a simple zero at each simple natural frequency:
    /// $(-1)^{N}\exp(\ln|\det D\prod d_m| - \text{ref})$.
    pub fn signed_value(&self, reference: f64) -> f64 {
        let mag = (self.ln_abs_scaled_det - reference)
            .clamp(-700.0, 700.0)
            .exp();
        let mag = if self.ln_abs_scaled_det == f64::NEG_INFINITY {
            0.0
        } else {
            mag
        };
        if self.count % 2 == 0 {
            mag
        } else {
            -mag
        }
    }
}

impl ExactModel {
    /// Validates `frame` and prepares it, factorised dense up to [`DENSE_ORDER`] free
    /// freedoms and members and by node blocks above.
    pub fn new(frame: &Frame) -> Result<Self, ExactError> {
        let mut model = Self::prepare(frame)?;
        if model.n_free + model.members.len() > DENSE_ORDER {
            model = model.with_factorisation(Factorisation::Sparse)?;
        }
        Ok(model)
    }

    /// The model factorised by `f`: [`Factorisation::Dense`] is refused above
    /// [`MAX_DENSE_ORDER`] free freedoms, [`Factorisation::Sparse`] where its factor would
    /// exceed the structure crate's factor limits (entries, multiply-adds).
    pub fn with_factorisation(mut self, f: Factorisation) -> Result<Self, ExactError> {
        match f {
            Factorisation::Dense => {
                if self.n_free > MAX_DENSE_ORDER {
                    return Err(ExactError::Unsupported {
                        field: "nodes".into(),
                        reason: format!(
                            "{} free joint freedoms (6 per node less the supported ones, plus one per CMG) exceed the {MAX_DENSE_ORDER} of the dense factorisation",
                            self.n_free
                        ),
                    });
                }
                self.blocks = None;
            }
            Factorisation::Sparse => {
                if self.blocks.is_none() {
                    self.blocks = Some(self.node_blocks()?);
                }
            }
        }
        Ok(self)
    }

    /// The factorisation in use.
    pub fn factorisation(&self) -> Factorisation {
        if self.blocks.is_some() {
            Factorisation::Sparse
        } else {
            Factorisation::Dense
        }
    }

    fn prepare(frame: &Frame) -> Result<Self, ExactError> {
        frame.validate()?;
        let nj = frame.joints.len();
        let mut dof = vec![Some(0); 6 * nj];
        for s in &frame.supports {
            for d in 0..6 {
                if s.fixed[d] {
                    dof[6 * s.joint + d] = None;
                }
            }
        }
        // One gimbal angle per CMG after the joint dofs.
        dof.extend(std::iter::repeat_n(Some(0), frame.cmgs.len()));
        let mut n_free = 0;
        for d in dof.iter_mut() {
            if d.is_some() {
                *d = Some(n_free);
                n_free += 1;
            }
        }
        let mut members = Vec::with_capacity(frame.members.len());
        for (i, m) in frame.members.iter().enumerate() {
            let (axes, l) = frame.member_axes(i)?;
            let stiffness = MemberStiffness::new(l, axes, m.section);
            let mut dofs = [None; 12];
            for d in 0..6 {
                dofs[d] = dof[6 * m.from + d];
                dofs[6 + d] = dof[6 * m.to + d];
            }
            members.push(PreparedMember {
                dofs,
                stiffness,
                slots: Vec::new(),
            });
        }
        let pattern = FreePattern::new(n_free, &cliques(frame, &dof, &members));
        let mut ks = vec![0.0; pattern.nnz()];
        for m in &mut members {
            m.slots = pattern.slots(&m.dofs);
            scatter(&mut ks, &m.slots, &m.stiffness.static_global);
        }
        for (ci, c) in frame.cmgs.iter().enumerate() {
            if let Some(i) = dof[6 * nj + ci] {
                ks[pattern.index(i, i)] += c.gimbal_stiffness_n_m_rad;
            }
        }
        let mj = joint_mass(frame, &dof, &pattern);
        let rigid = RigidBasis::new(frame, &dof, n_free);
        let r_nz = (0..rigid.n_r)
            .map(|c| {
                (0..n_free)
                    .filter_map(|i| {
                        let rv = rigid.r[i + c * n_free];
                        (rv != 0.0).then_some((i, rv))
                    })
                    .collect()
            })
            .collect();
        let nr = rigid.n_r;
        let rt = (0..n_free)
            .map(|i| {
                (0..nr)
                    .filter_map(|c| {
                        let rv = rigid.r[i + c * n_free];
                        (rv != 0.0).then_some((c, rv))
                    })
                    .collect()
            })
            .collect();
        let mut other_index = vec![None; n_free];
        for (ii, &i) in rigid.others.iter().enumerate() {
            other_index[i] = Some(ii);
        }
        let mut model = ExactModel {
            frame: frame.clone(),
            members,
            dof,
            n_free,
            pattern,
            ks,
            mj,
            g: Vec::new(),
            rigid,
            r_nz,
            rt,
            other_index,
            rg: Vec::new(),
            rule: ZeroFrequencyRule {
                rigid_motions: 0,
                negative_at_zero: 0,
                listed_zeros: 0,
            },
            blocks: None,
        };
        model.update_gyroscopic();
        Ok(model)
    }

    fn update_gyroscopic(&mut self) {
        let pat = &self.pattern;
        let mut g = vec![0.0; pat.nnz()];
        for r in &self.frame.rotors {
            let a = unit(&r.axis);
            let s = skew_rows(&a);
            let h = r.spin_inertia_kg_m2 * r.spin_rad_s;
            for p in 0..3 {
                for q in 0..3 {
                    if let (Some(i), Some(j)) =
                        (self.dof[6 * r.joint + 3 + p], self.dof[6 * r.joint + 3 + q])
                    {
                        g[pat.index(i, j)] -= h * s[p][q];
                    }
                }
            }
        }
        let nj = self.frame.joints.len();
        for (ci, c) in self.frame.cmgs.iter().enumerate() {
            let (_, s0, cv) = c.axes();
            let h = c.spin_inertia_kg_m2 * c.spin_rad_s;
            let sk = skew_rows(&s0);
            let d = self.dof[6 * nj + ci];
            for p in 0..3 {
                let Some(i) = self.dof[6 * c.joint + 3 + p] else {
                    continue;
                };
                for q in 0..3 {
                    if let Some(j) = self.dof[6 * c.joint + 3 + q] {
                        g[pat.index(i, j)] -= h * sk[p][q];
                    }
                }
                if let Some(dd) = d {
                    g[pat.index(i, dd)] += h * cv[p];
                    g[pat.index(dd, i)] -= h * cv[p];
                }
            }
        }
        self.rg = pat.project(&self.rt, self.rigid.n_r, &g);
        self.g = g;
        self.rule = self.rigid.rule(&self.frame.rotor_momentum_kg_m2_s());
    }

    /// Sets the spin of rotor `index` [rad/s].
    pub fn set_spin(&mut self, index: usize, spin_rad_s: f64) -> Result<(), ExactError> {
        if index >= self.frame.rotors.len() {
            return Err(invalid(format!("rotors[{index}]"), "no such rotor"));
        }
        if !spin_rad_s.is_finite() {
            return Err(invalid(format!("rotors[{index}].spin_rad_s"), "not finite"));
        }
        self.frame.rotors[index].spin_rad_s = spin_rad_s;
        self.update_gyroscopic();
        Ok(())
    }

    /// Sets the spin of CMG `index` [rad/s].
    pub fn set_cmg_spin(&mut self, index: usize, spin_rad_s: f64) -> Result<(), ExactError> {
        if index >= self.frame.cmgs.len() {
            return Err(invalid(format!("cmgs[{index}]"), "no such CMG"));
        }
        if !spin_rad_s.is_finite() {
            return Err(invalid(format!("cmgs[{index}].spin_rad_s"), "not finite"));
        }
        self.frame.cmgs[index].spin_rad_s = spin_rad_s;
        self.update_gyroscopic();
        Ok(())
    }

    /// The frame this model was built from (with the current spins).
    pub fn frame(&self) -> &Frame {
        &self.frame
    }

    /// Number of free joint degrees of freedom.
    pub fn free_dofs(&self) -> usize {
        self.n_free
    }

    /// Free-dof index of joint `joint`, dof `d` (`ux uy uz rx ry rz`), or `None` if fixed.
    pub fn dof_index(&self, joint: usize, d: usize) -> Option<usize> {
        self.dof[6 * joint + d]
    }

    /// Free-dof index of the gimbal angle of CMG `cmg`.
    pub fn gimbal_index(&self, cmg: usize) -> Option<usize> {
        self.dof
            .get(6 * self.frame.joints.len() + cmg)
            .copied()
            .flatten()
    }

    /// The rule at $\omega \to 0^+$ at the current spins.
    pub fn zero_frequency_rule(&self) -> ZeroFrequencyRule {
        self.rule
    }

    /// $\hat D(\omega)$ (the dynamic part, without the static stiffness) on the pattern,
    /// and the member sums of $J_0$ and $\ln|d_m|$.
    fn dynamic_part(&self, w: f64) -> DynamicPart {
        let nnz = self.pattern.nnz();
        let mut j0 = 0;
        let mut ln_pole = 0.0;
        let mut y = vec![0.0; nnz];
        let mut extra = vec![0.0; nnz];
        let mut aug = Vec::new();
        for (member, m) in self.members.iter().enumerate() {
            let s = m.stiffness.sample(w);
            j0 += s.j0;
            ln_pole += s.ln_pole;
            scatter(&mut y, &m.slots, &s.delta_global);
            if let Some(x) = &s.extra_global {
                scatter(&mut extra, &m.slots, x);
            }
            for (c, e) in &s.aug_global {
                aug.push(Extra {
                    member,
                    col: *c,
                    e: *e,
                });
            }
        }
        for (yk, mk) in y.iter_mut().zip(&self.mj) {
            *yk -= mk;
        }
        DynamicPart {
            y,
            extra,
            j0,
            ln_pole,
            aug,
        }
    }

    /// The lower triangle of $T^H D(\omega) T$, rigid coordinates scaled by $1/\omega$, in
    /// the order (other coordinates, rigid coordinates, extra coordinates), passed entry by
    /// entry to `set` (each once).
    ///
    /// With $\hat D = \omega^2 Y + X + i\omega G$ ($Y = \sum\Delta_m - M_J$, $X$ the
    /// pole-block corrections), the rigid blocks are $R^TYR + R^TXR/\omega^2 +
    /// iR^TGR/\omega$ and $\omega R^TYE + R^TXE/\omega + iR^TGE$: no power of $\omega$ that
    /// could underflow multiplies the rigid-body inertia.
    fn transformed(
        &self,
        omega_rad_s: f64,
        part: &DynamicPart,
        set: &mut dyn FnMut(usize, usize, C64),
    ) -> Transformed {
        let w = omega_rad_s;
        let w2 = w * w;
        let rb = &self.rigid;
        let no = rb.others.len();
        let nr = rb.n_r;
        let pat = &self.pattern;
        for (jj, &j) in rb.others.iter().enumerate() {
            let (rows, start) = pat.column(j);
            for (t, &i) in rows.iter().enumerate() {
                let Some(ii) = self.other_index[i] else {
                    continue;
                };
                if ii >= jj {
                    let k = start + t;
                    set(
                        ii,
                        jj,
                        C64::new(self.ks[k] + w2 * part.y[k] + part.extra[k], w * self.g[k]),
                    );
                }
            }
        }
        // R^T Y, R^T X (nr x n), over the nonzeros of R; R^T G is kept per spin.
        // X is zero unless a member block sits in an extra coordinate.
        let ry = pat.project(&self.rt, nr, &part.y);
        let rx = if part.aug.is_empty() {
            None
        } else {
            Some(pat.project(&self.rt, nr, &part.extra))
        };
        let rg = &self.rg;
        for c in 0..nr {
            for (jj, &j) in rb.others.iter().enumerate() {
                let k = c + j * nr;
                let x = rx.as_ref().map_or(0.0, |rx| rx[k] / w);
                set(no + c, jj, C64::new(w * ry[k] + x, rg[k]));
            }
            for c2 in 0..=c {
                let (mut re, mut im) = (0.0, 0.0);
                // Over the nonzeros of column c2 of R (the dense sum's nonzero terms).
                for &(j, r) in &self.r_nz[c2] {
                    let k = c + j * nr;
                    let x = rx.as_ref().map_or(0.0, |rx| rx[k] / w / w);
                    re += (ry[k] + x) * r;
                    im += rg[k] * r;
                }
                set(no + c, no + c2, C64::new(re, im / w));
            }
        }
        let mut negative_extra = 0;
        let mut ln_extra = 0.0;
        let n = self.n_free;
        for (k, x) in part.aug.iter().enumerate() {
            let row = no + nr + k;
            // The member's free end freedoms, ascending (each once).
            let mut col: Vec<(usize, f64)> = self.members[x.member]
                .dofs
                .iter()
                .zip(x.col)
                .filter_map(|(d, v)| d.map(|i| (i, v)))
                .collect();
            col.sort_unstable_by_key(|&(i, _)| i);
            for &(i, v) in &col {
                if let Some(ii) = self.other_index[i] {
                    if v != 0.0 {
                        set(row, ii, C64::new(v, 0.0));
                    }
                }
            }
            for c in 0..nr {
                let mut acc = 0.0;
                for &(i, v) in &col {
                    let r = rb.r[i + c * n];
                    if r != 0.0 {
                        acc += r * v;
                    }
                }
                set(row, no + c, C64::new(acc / w, 0.0));
            }
            set(row, row, C64::new(x.e, 0.0));
            negative_extra += usize::from(x.e < 0.0);
            ln_extra += x.e.abs().ln();
        }
        Transformed {
            clamped_count: part.j0,
            ln_pole: part.ln_pole - ln_extra + 2.0 * nr as f64 * w.ln(),
            negative_extra,
            extra: part.aug.len(),
        }
    }

    /// Maps coordinates of the factorised matrix back to free joint dofs.
    /// (The rigid coordinates of that matrix are $\omega\eta$.)
    pub(crate) fn to_joint_coordinates(&self, y: &[C64], omega_rad_s: f64) -> Vec<C64> {
        let n = self.n_free;
        let rb = &self.rigid;
        let no = rb.others.len();
        let mut q = vec![C64::new(0.0, 0.0); n];
        for (ii, &i) in rb.others.iter().enumerate() {
            q[i] = y[ii];
        }
        for c in 0..rb.n_r {
            for i in 0..n {
                q[i] += y[no + c] * (rb.r[i + c * n] / omega_rad_s);
            }
        }
        q
    }

    /// Prepared members (for mode recovery).
    pub(crate) fn member(&self, i: usize) -> (&MemberStiffness, &[Option<usize>; 12]) {
        (&self.members[i].stiffness, &self.members[i].dofs)
    }

    /// Factorises $D(\omega)$ and counts: one evaluation.
    pub fn evaluate(&self, omega_rad_s: f64) -> Evaluation {
        self.evaluate_with_factor(omega_rad_s).0
    }

    /// [`ExactModel::evaluate`] and the factorisation itself.
    pub fn evaluate_with_factor(&self, omega_rad_s: f64) -> (Evaluation, DynamicFactor) {
        let (e, f, _) = self.evaluate_with_extra(omega_rad_s);
        (e, f)
    }

    /// The factorisation of $T^HD(\omega)T$ and what [`ExactModel::transformed`] reports.
    fn factorise(&self, omega_rad_s: f64) -> (DynamicFactor, Transformed) {
        let part = self.dynamic_part(omega_rad_s);
        let order = self.rigid.others.len() + self.rigid.n_r + part.aug.len();
        match &self.blocks {
            None => {
                let mut a = HermitianMatrix::zeros(order);
                let t = self.transformed(omega_rad_s, &part, &mut |i, j, v| a.set(i, j, v));
                (DynamicFactor::Dense(HermitianLdl::factor(a)), t)
            }
            Some(b) => {
                let members: Vec<usize> = part.aug.iter().map(|x| x.member).collect();
                let group_of = self.coordinate_groups(b, &members);
                let mut a = BlockMatrix::zeros(&b.structure, &group_of);
                let t = self.transformed(omega_rad_s, &part, &mut |i, j, v| a.set(i, j, v));
                (DynamicFactor::Sparse(a.factor()), t)
            }
        }
    }

    /// [`ExactModel::evaluate_with_factor`] and the number of extra coordinates (last in
    /// the factorised matrix).
    pub(crate) fn evaluate_with_extra(
        &self,
        omega_rad_s: f64,
    ) -> (Evaluation, DynamicFactor, usize) {
        let (f, t) = self.factorise(omega_rad_s);
        let (j0, ln_pole) = (t.clamped_count, t.ln_pole);
        let extra = t.extra;
        let mut inertia = f.inertia();
        inertia.negative = inertia.negative.saturating_sub(t.negative_extra);
        inertia.positive = inertia.positive.saturating_sub(extra - t.negative_extra);
        let neg = j0 + inertia.negative + self.rule.listed_zeros;
        let count = neg.saturating_sub(self.rule.negative_at_zero);
        (
            Evaluation {
                omega_rad_s,
                count,
                clamped_count: j0,
                inertia,
                ln_abs_scaled_det: f.ln_abs_det() + ln_pole,
            },
            f,
            extra,
        )
    }
}
