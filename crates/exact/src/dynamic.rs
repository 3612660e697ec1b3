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

use num_complex::Complex64 as C64;

use crate::error::{invalid, ExactError};
use crate::frame::{norm, Cmg, Frame, RigidBody, Rotor};
use crate::ldlh::{HermitianLdl, HermitianMatrix, Inertia};
use crate::member::MemberStiffness;
use crate::rigid::{skew_rows, RigidBasis, ZeroFrequencyRule};

/// The largest number of free joint freedoms the exact method takes: its dynamic matrix is
/// dense, about $56n^2$ bytes with the static stiffness, joint mass and gyroscopic arrays
/// and each evaluation's work arrays (224 MB at 2,000), and each evaluation factors it in
/// $n^3/3$ complex operations (several seconds at 2,000). Larger models are refused before
/// anything is allocated (by default the finite-element method answers them).
pub const MAX_DENSE_ORDER: usize = 2000;

#[derive(Debug, Clone)]
struct PreparedMember {
    dofs: [Option<usize>; 12],
    stiffness: MemberStiffness,
}

/// A frame prepared for the exact method: static stiffness, joint mass, gyroscopic matrix
/// and rigid basis over the free degrees of freedom.
#[derive(Debug, Clone)]
pub struct ExactModel {
    frame: Frame,
    members: Vec<PreparedMember>,
    dof: Vec<Option<usize>>,
    n_free: usize,
    ks: Vec<f64>,
    mj: Vec<f64>,
    g: Vec<f64>,
    rigid: RigidBasis,
    /// Nonzeros $(i, R_{ic})$ of each column $c$ of $R$.
    r_nz: Vec<Vec<(usize, f64)>>,
    /// $R^TG$ ($n_R\times n$, column-major) at the current spins.
    rg: Vec<f64>,
    rule: ZeroFrequencyRule,
}

struct DynamicPart {
    y: Vec<f64>,
    extra: Vec<f64>,
    j0: usize,
    ln_pole: f64,
    aug: Vec<(Vec<f64>, f64)>,
}

/// $T^HD(\omega)T$ with the member poles moved to extra coordinates (last).
#[derive(Debug, Clone)]
pub struct TransformedMatrix {
    /// The matrix, order (other coordinates, rigid coordinates, extra coordinates).
    pub matrix: HermitianMatrix,
    /// $\sum_m J_0$.
    pub clamped_count: usize,
    /// $\sum\ln|d_m| - \sum\ln|e_k|$.
    pub ln_pole: f64,
    /// Extra coordinates with a negative diagonal.
    pub negative_extra: usize,
    /// Number of extra coordinates.
    pub extra: usize,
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
    /// Validates `frame` and prepares it.
    pub fn new(frame: &Frame) -> Result<Self, ExactError> {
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
        if n_free > MAX_DENSE_ORDER {
            return Err(ExactError::Unsupported {
                field: "nodes".into(),
                reason: format!(
                    "{n_free} free joint freedoms (6 per node less the supported ones, plus one per CMG) exceed the {MAX_DENSE_ORDER} of its dense dynamic matrix"
                ),
            });
        }
        let mut members = Vec::with_capacity(frame.members.len());
        let mut ks = vec![0.0; n_free * n_free];
        for (i, m) in frame.members.iter().enumerate() {
            let (axes, l) = frame.member_axes(i)?;
            let stiffness = MemberStiffness::new(l, axes, m.section);
            let mut dofs = [None; 12];
            for d in 0..6 {
                dofs[d] = dof[6 * m.from + d];
                dofs[6 + d] = dof[6 * m.to + d];
            }
            scatter(&mut ks, n_free, &dofs, &stiffness.static_global, 1.0);
            members.push(PreparedMember { dofs, stiffness });
        }
        for (ci, c) in frame.cmgs.iter().enumerate() {
            if let Some(i) = dof[6 * nj + ci] {
                ks[i + i * n_free] += c.gimbal_stiffness_n_m_rad;
            }
        }
        let mj = joint_mass(frame, &dof, n_free);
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
        let mut model = ExactModel {
            frame: frame.clone(),
            members,
            dof,
            n_free,
            ks,
            mj,
            g: Vec::new(),
            rigid,
            r_nz,
            rg: Vec::new(),
            rule: ZeroFrequencyRule {
                rigid_motions: 0,
                negative_at_zero: 0,
                listed_zeros: 0,
            },
        };
        model.update_gyroscopic();
        Ok(model)
    }

    fn update_gyroscopic(&mut self) {
        let n = self.n_free;
        let mut g = vec![0.0; n * n];
        for r in &self.frame.rotors {
            let a = unit(&r.axis);
            let s = skew_rows(&a);
            let h = r.spin_inertia_kg_m2 * r.spin_rad_s;
            for p in 0..3 {
                for q in 0..3 {
                    if let (Some(i), Some(j)) =
                        (self.dof[6 * r.joint + 3 + p], self.dof[6 * r.joint + 3 + q])
                    {
                        g[i + j * n] -= h * s[p][q];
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
                        g[i + j * n] -= h * sk[p][q];
                    }
                }
                if let Some(dd) = d {
                    g[i + dd * n] += h * cv[p];
                    g[dd + i * n] -= h * cv[p];
                }
            }
        }
        self.rg = project(&self.r_nz, &g, n);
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

    /// $\hat D(\omega)$ (the dynamic part, without the static stiffness), column-major,
    /// and the member sums of $J_0$ and $\ln|d_m|$.
    fn dynamic_part(&self, w: f64) -> DynamicPart {
        let n = self.n_free;
        let mut j0 = 0;
        let mut ln_pole = 0.0;
        let mut y = vec![0.0; n * n];
        let mut extra = vec![0.0; n * n];
        let mut aug = Vec::new();
        for m in &self.members {
            let s = m.stiffness.sample(w);
            j0 += s.j0;
            ln_pole += s.ln_pole;
            scatter(&mut y, n, &m.dofs, &s.delta_global, 1.0);
            if let Some(x) = &s.extra_global {
                scatter(&mut extra, n, &m.dofs, x, 1.0);
            }
            for (c, e) in &s.aug_global {
                let mut col = vec![0.0; n];
                for (a, dof) in m.dofs.iter().enumerate() {
                    if let Some(i) = dof {
                        col[*i] += c[a];
                    }
                }
                aug.push((col, *e));
            }
        }
        for i in 0..n * n {
            y[i] -= self.mj[i];
        }
        DynamicPart {
            y,
            extra,
            j0,
            ln_pole,
            aug,
        }
    }

    /// $T^H D(\omega) T$, rigid coordinates scaled by $1/\omega$, in the order (other
    /// coordinates, rigid coordinates, extra coordinates).
    ///
    /// With $\hat D = \omega^2 Y + X + i\omega G$ ($Y = \sum\Delta_m - M_J$, $X$ the
    /// pole-block corrections), the rigid blocks are $R^TYR + R^TXR/\omega^2 +
    /// iR^TGR/\omega$ and $\omega R^TYE + R^TXE/\omega + iR^TGE$: no power of $\omega$ that
    /// could underflow multiplies the rigid-body inertia.
    pub fn transformed_matrix(&self, omega_rad_s: f64) -> TransformedMatrix {
        let w = omega_rad_s;
        let w2 = w * w;
        let n = self.n_free;
        let part = self.dynamic_part(w);
        let rb = &self.rigid;
        let no = rb.others.len();
        let nr = rb.n_r;
        let na = part.aug.len();
        let mut a = HermitianMatrix::zeros(no + nr + na);
        for (jj, &j) in rb.others.iter().enumerate() {
            for (ii, &i) in rb.others.iter().enumerate().skip(jj) {
                let k = i + j * n;
                a.set(
                    ii,
                    jj,
                    C64::new(self.ks[k] + w2 * part.y[k] + part.extra[k], w * self.g[k]),
                );
            }
        }
        // R^T Y, R^T X (nr x n), over the nonzeros of R; R^T G is kept per spin.
        // X is zero unless a member block sits in an extra coordinate.
        let ry = project(&self.r_nz, &part.y, n);
        let rx = if part.aug.is_empty() {
            None
        } else {
            Some(project(&self.r_nz, &part.extra, n))
        };
        let rg = &self.rg;
        for c in 0..nr {
            for (jj, &j) in rb.others.iter().enumerate() {
                let k = c + j * nr;
                let x = rx.as_ref().map_or(0.0, |rx| rx[k] / w);
                a.set(no + c, jj, C64::new(w * ry[k] + x, rg[k]));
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
                a.set(no + c, no + c2, C64::new(re, im / w));
            }
        }
        let mut negative_extra = 0;
        let mut ln_extra = 0.0;
        for (k, (col, e)) in part.aug.iter().enumerate() {
            let row = no + nr + k;
            for (ii, &i) in rb.others.iter().enumerate() {
                if col[i] != 0.0 {
                    a.set(row, ii, C64::new(col[i], 0.0));
                }
            }
            for c in 0..nr {
                let mut acc = 0.0;
                for &(i, r) in &self.r_nz[c] {
                    acc += r * col[i];
                }
                a.set(row, no + c, C64::new(acc / w, 0.0));
            }
            a.set(row, row, C64::new(*e, 0.0));
            negative_extra += usize::from(*e < 0.0);
            ln_extra += e.abs().ln();
        }
        TransformedMatrix {
            matrix: a,
            clamped_count: part.j0,
            ln_pole: part.ln_pole - ln_extra + 2.0 * nr as f64 * w.ln(),
            negative_extra,
            extra: part.aug.len(),
        }
    }

    /// Maps coordinates of [`ExactModel::transformed_matrix`] back to free joint dofs.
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
    pub fn evaluate_with_factor(&self, omega_rad_s: f64) -> (Evaluation, HermitianLdl) {
        let (e, f, _) = self.evaluate_with_extra(omega_rad_s);
        (e, f)
    }

    /// [`ExactModel::evaluate_with_factor`] and the number of extra coordinates (last in
    /// the factorised matrix).
    pub(crate) fn evaluate_with_extra(
        &self,
        omega_rad_s: f64,
    ) -> (Evaluation, HermitianLdl, usize) {
        let t = self.transformed_matrix(omega_rad_s);
        let (j0, ln_pole) = (t.clamped_count, t.ln_pole);
        let f = HermitianLdl::factor(t.matrix);
        let mut inertia = f.inertia();
        inertia.negative = inertia.negative.saturating_sub(t.negative_extra);
        inertia.positive = inertia.positive.saturating_sub(t.extra - t.negative_extra);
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
            t.extra,
        )
    }
}

/// $R^TA$ ($n_R\times n$, column-major) for a column-major $n\times n$ $A$, summing over
/// the nonzeros of $R$ (the same terms, in the same order, as a dense sum skipping zeros).
fn project(r_nz: &[Vec<(usize, f64)>], m: &[f64], n: usize) -> Vec<f64> {
    let nr = r_nz.len();
    let mut out = vec![0.0; nr * n];
    if n == 0 {
        // Every joint freedom supported: no joint coordinate, only the members' own
        // clamped modes (the count's J0).
        return out;
    }
    for (j, col) in m.chunks_exact(n).enumerate() {
        for (c, col_nz) in r_nz.iter().enumerate() {
            let mut acc = 0.0;
            for &(i, rv) in col_nz {
                acc += col[i] * rv;
            }
            out[c + j * nr] = acc;
        }
    }
    out
}

fn unit(a: &[f64; 3]) -> [f64; 3] {
    let n = norm(a);
    [a[0] / n, a[1] / n, a[2] / n]
}

fn scatter(out: &mut [f64], n: usize, dofs: &[Option<usize>; 12], k: &[[f64; 12]; 12], s: f64) {
    for a in 0..12 {
        let Some(i) = dofs[a] else { continue };
        for b in 0..12 {
            if let Some(j) = dofs[b] {
                out[i + j * n] += s * k[a][b];
            }
        }
    }
}

/// The $6\times6$ joint mass block of a rigid body (offset centre of mass).
pub(crate) fn rigid_body_block(b: &RigidBody) -> [[f64; 6]; 6] {
    let c = skew_rows(&b.offset_m);
    let mut blk = [[0.0; 6]; 6];
    for p in 0..3 {
        blk[p][p] = b.mass_kg;
        for q in 0..3 {
            blk[p][3 + q] = -b.mass_kg * c[p][q];
            blk[3 + p][q] = b.mass_kg * c[p][q];
            // I - m [c]x [c]x
            let mut cc = 0.0;
            for k in 0..3 {
                cc += c[p][k] * c[k][q];
            }
            blk[3 + p][3 + q] = b.inertia_kg_m2[p][q] - b.mass_kg * cc;
        }
    }
    blk
}

/// The $6\times6$ joint mass block of a rotor.
pub(crate) fn rotor_block(r: &Rotor) -> [[f64; 6]; 6] {
    let a = unit(&r.axis);
    let mut blk = [[0.0; 6]; 6];
    for p in 0..3 {
        blk[p][p] = r.mass_kg;
        for q in 0..3 {
            let delta = if p == q { 1.0 } else { 0.0 };
            blk[3 + p][3 + q] = r.transverse_inertia_kg_m2 * (delta - a[p] * a[q])
                + r.spin_inertia_kg_m2 * a[p] * a[q];
        }
    }
    blk
}

/// The $6\times6$ joint mass block of a CMG, its gimbal coupling $I_T + J_g$ and unit
/// gimbal axis ($M_{\theta\delta} = (I_T + J_g)g$, $M_{\delta\delta} = I_T + J_g$).
pub(crate) fn cmg_block(c: &Cmg) -> ([[f64; 6]; 6], f64, [f64; 3]) {
    let (gax, s0, _) = c.axes();
    let mut blk = [[0.0; 6]; 6];
    for p in 0..3 {
        blk[p][p] = c.mass_kg;
        for q in 0..3 {
            let delta = if p == q { 1.0 } else { 0.0 };
            blk[3 + p][3 + q] = c.transverse_inertia_kg_m2 * (delta - s0[p] * s0[q])
                + c.spin_inertia_kg_m2 * s0[p] * s0[q]
                + c.gimbal_inertia_kg_m2 * gax[p] * gax[q];
        }
    }
    (
        blk,
        c.transverse_inertia_kg_m2 + c.gimbal_inertia_kg_m2,
        gax,
    )
}

/// Joint mass matrix: rigid bodies with offsets, rotor masses and inertias.
fn joint_mass(frame: &Frame, dof: &[Option<usize>], n: usize) -> Vec<f64> {
    let mut m = vec![0.0; n * n];
    let add = |m: &mut Vec<f64>, joint: usize, blk: &[[f64; 6]; 6]| {
        for p in 0..6 {
            for q in 0..6 {
                if let (Some(i), Some(j)) = (dof[6 * joint + p], dof[6 * joint + q]) {
                    m[i + j * n] += blk[p][q];
                }
            }
        }
    };
    for b in &frame.rigid_bodies {
        add(&mut m, b.joint, &rigid_body_block(b));
    }
    for r in &frame.rotors {
        add(&mut m, r.joint, &rotor_block(r));
    }
    let nj = frame.joints.len();
    for (ci, c) in frame.cmgs.iter().enumerate() {
        let (blk, coupling, gax) = cmg_block(c);
        add(&mut m, c.joint, &blk);
        if let Some(d) = dof[6 * nj + ci] {
            m[d + d * n] += coupling;
            for p in 0..3 {
                if let Some(i) = dof[6 * c.joint + 3 + p] {
                    m[i + d * n] += coupling * gax[p];
                    m[d + i * n] += coupling * gax[p];
                }
            }
        }
    }
    m
}
