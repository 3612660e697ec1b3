//! Complex mode shapes from the null vector of the dynamic matrix, recovered inside every
//! member from its exact solution.
//!
//! At a natural frequency $\omega$ the null vector of the (rigid-scaled, pole-augmented)
//! matrix of [`crate::dynamic`] is found by two steps of inverse iteration on its
//! $LDL^H$ factors. It gives the joint amplitudes and, for every member block moved to an
//! extra coordinate, the block's end force $z$ directly (so a member vibrating in its own
//! clamped mode, whose end displacements vanish, is still recovered). Inside a member the
//! exact solution is fitted to both ends' displacements and forces (rods: $\cos ky$,
//! $\sin ky$; bending: $\cos\beta\xi$, $\sin\beta\xi$, $e^{-\beta\xi}$,
//! $e^{-\beta(L-\xi)}$, well conditioned at any $\beta L$), a consistent overdetermined
//! system solved by least squares. The real motion is $\mathrm{Re}(\hat q e^{i\omega t})$.

use gyrobeam_structure::ShaftEllipse;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64 as C64;

use crate::dynamic::DynamicFactor;
use crate::dynamic::ExactModel;
use crate::error::ExactError;
use crate::spectrum::RootFactor;

/// One complex mode.
#[derive(Debug, Clone)]
pub struct ExactMode {
    /// Natural frequency [rad/s].
    pub omega_rad_s: f64,
    /// Per joint: $(u_x, u_y, u_z, r_x, r_y, r_z)$ in global axes (fixed dofs zero),
    /// normalised so the largest entry of the joint amplitudes has modulus 1.
    pub joints: Vec<[C64; 6]>,
    /// Gimbal angle of each CMG \[rad\].
    pub gimbals: Vec<C64>,
    /// Shaft-tip ellipse of each rotor (then each CMG), whirl about its own axis.
    pub ellipses: Vec<ShaftEllipse>,
    /// Member end forces (local axes, the joints' action on the member, both ends).
    member_forces: Vec<[C64; 12]>,
    /// Members with a pole coordinate at this frequency (with the end forces only).
    at_pole: Vec<usize>,
}

impl ExactMode {
    /// Multiplies the mode by the complex factor `f` (amplitudes, end forces, ellipses).
    pub fn scale(&mut self, f: C64) {
        for j in self.joints.iter_mut() {
            j.iter_mut().for_each(|v| *v *= f);
        }
        self.gimbals.iter_mut().for_each(|v| *v *= f);
        for m in self.member_forces.iter_mut() {
            m.iter_mut().for_each(|v| *v *= f);
        }
        let a = f.norm();
        for e in self.ellipses.iter_mut() {
            e.semi_major_rad *= a;
            e.semi_minor_rad *= a;
        }
    }
}

impl ExactModel {
    /// The complex mode at natural frequency `omega_rad_s` (> 0, a root from
    /// [`ExactModel::natural_frequencies`]).
    pub fn mode(&self, omega_rad_s: f64) -> Result<ExactMode, ExactError> {
        Ok(self.modes_at(omega_rad_s, 1)?.remove(0))
    }

    /// `multiplicity` independent complex modes at a natural frequency of that multiplicity
    /// (block inverse iteration, the iterates orthonormalised in the coordinates of the
    /// factorised matrix after every step; for a simple root this is [`ExactModel::mode`]).
    pub fn modes_at(
        &self,
        omega_rad_s: f64,
        multiplicity: usize,
    ) -> Result<Vec<ExactMode>, ExactError> {
        self.modes_with(omega_rad_s, multiplicity, true)
    }

    /// [`ExactModel::modes_at`], with the member end forces only if `forces` (without them,
    /// joint amplitudes, gimbals and ellipses only: no member is evaluated again after the
    /// factorisation, and the modes cannot be sampled inside the members).
    pub(crate) fn joint_modes_at(
        &self,
        omega_rad_s: f64,
        multiplicity: usize,
        forces: bool,
    ) -> Result<Vec<ExactMode>, ExactError> {
        self.modes_with(omega_rad_s, multiplicity, forces)
    }

    /// The scale of the whirl rule ([`gyrobeam_numerics::largest_rotation`]): the largest
    /// rotation amplitude of `mode` over its joints, the chords of its members
    /// ($e\times\Delta u/L$: by the mean value theorem the real and imaginary parts of a
    /// member's deflection take the chord's slope somewhere inside it, so its rotations
    /// reach at least $1/\sqrt2$ of the chord's) and, with the end forces, points inside each member at
    /// a pole of its clamped frequencies (two a half wave of its shortest wave). Away from
    /// its poles a member's motion follows its ends with bounded gain; at a pole it can be
    /// a clamped-clamped mode with its ends (and every joint) at rest to rounding, whose
    /// joint amplitudes alone would make noise the scale. The finite-element rule takes
    /// every mesh point.
    pub(crate) fn largest_rotation(&self, mode: &ExactMode) -> Result<f64, ExactError> {
        let frame = self.frame();
        let joints = &mode.joints;
        let mut r = gyrobeam_numerics::largest_rotation(joints.iter().map(|j| [j[3], j[4], j[5]]));
        for (i, mem) in frame.members.iter().enumerate() {
            let (m, _) = self.member(i);
            let e = m.axes[0];
            let du: [C64; 3] = std::array::from_fn(|k| joints[mem.to][k] - joints[mem.from][k]);
            let l = m.length_m;
            let chord = [
                (du[2] * e[1] - du[1] * e[2]) / l,
                (du[0] * e[2] - du[2] * e[0]) / l,
                (du[1] * e[0] - du[0] * e[1]) / l,
            ];
            r = r.max(gyrobeam_numerics::largest_rotation([chord]));
        }
        for &i in &mode.at_pole {
            let k = 2 * (1 + self.half_waves(i, mode.omega_rad_s));
            let s: Vec<f64> = (0..=k).map(|j| j as f64 / k as f64).collect();
            let pts = self.member_points(mode, i, &s)?;
            r = r.max(gyrobeam_numerics::largest_rotation(
                pts.iter().map(|p| [p[3], p[4], p[5]]),
            ));
        }
        Ok(r)
    }

    /// The composite 8-point Gauss rule over member `i`'s length fractions with a panel per
    /// half wave of its shortest wave at `omega_rad_s` (and two more).
    pub(crate) fn member_rule(&self, i: usize, omega_rad_s: f64) -> Vec<(f64, f64)> {
        gyrobeam_numerics::composite_rule(0.0, 1.0, 2 + self.half_waves(i, omega_rad_s))
    }

    /// Half waves of member `i`'s shortest wave at `omega_rad_s`, rounded up.
    fn half_waves(&self, i: usize, omega_rad_s: f64) -> usize {
        let top = self
            .member(i)
            .0
            .wavenumbers(omega_rad_s)
            .iter()
            .copied()
            .fold(0.0, f64::max);
        (top / std::f64::consts::PI).ceil() as usize
    }

    fn modes_with(
        &self,
        omega_rad_s: f64,
        multiplicity: usize,
        forces: bool,
    ) -> Result<Vec<ExactMode>, ExactError> {
        if !(omega_rad_s.is_finite() && omega_rad_s > 0.0) {
            return Err(ExactError::InvalidArgument {
                name: "omega_rad_s",
                value: omega_rad_s,
                requirement: "finite and > 0",
            });
        }
        let (_, f, extra) = self.evaluate_with_extra(omega_rad_s);
        Ok(self.modes_from_factor(omega_rad_s, multiplicity, &f, extra, forces))
    }

    /// The joint modes ([`ExactModel::joint_modes_at`]) of a simple root from the
    /// factorisation of a polish evaluation next to it ([`RootFactor`]), without a new one.
    pub(crate) fn joint_mode_from(
        &self,
        omega_rad_s: f64,
        root: &RootFactor,
        forces: bool,
    ) -> Vec<ExactMode> {
        self.modes_from_factor(omega_rad_s, 1, &root.factor, root.extra, forces)
    }

    /// Block inverse iteration on the factorisation `f` (its last `extra` coordinates the
    /// member extra coordinates).
    fn modes_from_factor(
        &self,
        omega_rad_s: f64,
        multiplicity: usize,
        f: &DynamicFactor,
        extra: usize,
        forces: bool,
    ) -> Vec<ExactMode> {
        let n = f.order();
        let m = multiplicity.clamp(1, n.max(1));
        let mut block: Vec<Vec<C64>> = (0..m)
            .map(|k| {
                (0..n)
                    .map(|i| {
                        let p = (i + 7 * k) as f64;
                        C64::new(1.0 + 0.37 * p.sin(), 0.21 * (1.3 * p).cos())
                    })
                    .collect()
            })
            .collect();
        for _ in 0..3 {
            for x in block.iter_mut() {
                f.solve(x);
                let s = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
                if s.is_finite() && s > 0.0 {
                    x.iter_mut().for_each(|v| *v /= s);
                }
            }
            orthonormalise(&mut block);
        }
        block
            .iter()
            .map(|x| self.mode_from_vector(omega_rad_s, x, n - extra, forces))
            .collect()
    }

    fn mode_from_vector(
        &self,
        omega_rad_s: f64,
        x: &[C64],
        no_nr: usize,
        forces: bool,
    ) -> ExactMode {
        let q = self.to_joint_coordinates(&x[..no_nr], omega_rad_s);
        let z = &x[no_nr..];
        let frame = self.frame();
        let nj = frame.joints.len();
        let mut joints = vec![[C64::new(0.0, 0.0); 6]; nj];
        for j in 0..nj {
            for d in 0..6 {
                if let Some(i) = self.dof_index(j, d) {
                    joints[j][d] = q[i];
                }
            }
        }
        let gimbals: Vec<C64> = (0..frame.cmgs.len())
            .map(|c| self.gimbal_index(c).map_or(C64::new(0.0, 0.0), |i| q[i]))
            .collect();
        // Normalise on the joint amplitudes.
        let scale = joints
            .iter()
            .flatten()
            .chain(gimbals.iter())
            .map(|v| v.norm())
            .fold(0.0, f64::max);
        let inv = if scale > 0.0 { 1.0 / scale } else { 1.0 };
        let joints: Vec<[C64; 6]> = joints.iter().map(|j| j.map(|v| v * inv)).collect();
        let gimbals: Vec<C64> = gimbals.iter().map(|v| v * inv).collect();
        let mut ellipses = Vec::new();
        for r in &frame.rotors {
            let th = joints[r.joint];
            let n = crate::frame::norm(&r.axis);
            ellipses.push(ShaftEllipse::new(
                [th[3], th[4], th[5]],
                r.axis.map(|v| v / n),
            ));
        }
        for c in &frame.cmgs {
            let th = joints[c.joint];
            ellipses.push(ShaftEllipse::new([th[3], th[4], th[5]], c.axes().1));
        }
        let (member_forces, at_pole) = if forces {
            let z: Vec<C64> = z.iter().map(|v| v * inv).collect();
            self.member_end_forces(omega_rad_s, &joints, &z)
        } else {
            (Vec::new(), Vec::new())
        };
        ExactMode {
            omega_rad_s,
            joints,
            gimbals,
            ellipses,
            member_forces,
            at_pole,
        }
    }

    /// Local end forces of every member: $(K_s + \omega^2\Delta + X)d + \sum_k c_k z_k$, and
    /// the members with pole coordinates.
    fn member_end_forces(
        &self,
        w: f64,
        joints: &[[C64; 6]],
        z: &[C64],
    ) -> (Vec<[C64; 12]>, Vec<usize>) {
        let mut out = Vec::new();
        let mut at_pole = Vec::new();
        let mut k_aug = 0;
        for i in 0..self.frame().members.len() {
            let (m, _) = self.member(i);
            let d = self.local_end_values(i, joints);
            let parts = m.local_parts(w);
            let ks = m.static_local_matrix();
            let mut f = [C64::new(0.0, 0.0); 12];
            for a in 0..12 {
                for b in 0..12 {
                    let k = ks[a][b] + w * w * parts.dl[a][b] + parts.extra[a][b];
                    f[a] += d[b] * k;
                }
            }
            for (c, _) in &parts.aug {
                let zk = z.get(k_aug).copied().unwrap_or_default();
                for a in 0..12 {
                    f[a] += zk * c[a];
                }
                k_aug += 1;
            }
            if !parts.aug.is_empty() {
                at_pole.push(i);
            }
            out.push(f);
        }
        (out, at_pole)
    }

    /// End values of member `i` in its local axes.
    fn local_end_values(&self, i: usize, joints: &[[C64; 6]]) -> [C64; 12] {
        let mem = &self.frame().members[i];
        let (m, _) = self.member(i);
        let lam = m.axes;
        let mut d = [C64::new(0.0, 0.0); 12];
        for (e, j) in [mem.from, mem.to].into_iter().enumerate() {
            for blk in 0..2 {
                for r in 0..3 {
                    let mut acc = C64::new(0.0, 0.0);
                    for k in 0..3 {
                        acc += joints[j][3 * blk + k] * lam[r][k];
                    }
                    d[6 * e + 3 * blk + r] = acc;
                }
            }
        }
        d
    }

    /// Displacement and rotation $(u, v, w, \theta_x, \theta_y, \theta_z)$ in global axes at
    /// fraction `s` $\in [0, 1]$ along member `member` of `mode`, from the exact member
    /// solution.
    pub fn member_point(
        &self,
        mode: &ExactMode,
        member: usize,
        s: f64,
    ) -> Result<[C64; 6], ExactError> {
        Ok(self.member_points(mode, member, &[s])?[0])
    }

    /// [`ExactModel::member_point`] at each of the fractions `s` (the member solution is
    /// fitted once).
    pub fn member_points(
        &self,
        mode: &ExactMode,
        member: usize,
        s: &[f64],
    ) -> Result<Vec<[C64; 6]>, ExactError> {
        if member >= self.frame().members.len() {
            return Err(ExactError::InvalidArgument {
                name: "member",
                value: member as f64,
                requirement: "an index of the frame's members",
            });
        }
        if let Some(&bad) = s.iter().find(|v| !(0.0..=1.0).contains(*v)) {
            return Err(ExactError::InvalidArgument {
                name: "s",
                value: bad,
                requirement: "in [0, 1]",
            });
        }
        let (m, _) = self.member(member);
        let d = self.local_end_values(member, &mode.joints);
        let f = &mode.member_forces[member];
        let sec = m.section;
        let l = m.length_m;
        let [ya, yt, xy, xz] = m.wavenumbers(mode.omega_rad_s);
        let axial = Rod::fit(ya, sec.ea_n / l, [d[0], d[6]], [f[0], f[6]]);
        let torsion = Rod::fit(yt, sec.gj_n_m2 / l, [d[3], d[9]], [f[3], f[9]]);
        let bend_y = Bend::fit(
            xy,
            sec.ei_y_n_m2,
            l,
            [d[1], d[5], d[7], d[11]],
            [f[1], f[5], f[7], f[11]],
        );
        // xz plane: theta_y = -w', moments likewise of opposite sign in the pattern.
        let bend_z = Bend::fit(
            xz,
            sec.ei_z_n_m2,
            l,
            [d[2], -d[4], d[8], -d[10]],
            [f[2], -f[4], f[8], -f[10]],
        );
        let lam = m.axes;
        Ok(s.iter()
            .map(|&s| {
                let mut local = [C64::new(0.0, 0.0); 6];
                local[0] = axial.at(s);
                local[3] = torsion.at(s);
                let (v, vp) = bend_y.at(s);
                local[1] = v;
                local[5] = vp;
                let (wv, wp) = bend_z.at(s);
                local[2] = wv;
                local[4] = -wp;
                let mut out = [C64::new(0.0, 0.0); 6];
                for blk in 0..2 {
                    for k in 0..3 {
                        let mut acc = C64::new(0.0, 0.0);
                        for r in 0..3 {
                            acc += local[3 * blk + r] * lam[r][k];
                        }
                        out[3 * blk + k] = acc;
                    }
                }
                out
            })
            .collect())
    }
}

/// Gram-Schmidt (twice) on the block; a vector that vanishes is left as it is.
fn orthonormalise(block: &mut [Vec<C64>]) {
    for k in 0..block.len() {
        let (head, tail) = block.split_at_mut(k);
        let x = &mut tail[0];
        for _ in 0..2 {
            for qj in head.iter() {
                let dot: C64 = qj.iter().zip(x.iter()).map(|(a, b)| a.conj() * b).sum();
                for (xi, qi) in x.iter_mut().zip(qj) {
                    *xi -= dot * qi;
                }
            }
        }
        let nrm = x.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
        if nrm.is_finite() && nrm > 0.0 {
            x.iter_mut().for_each(|v| *v /= nrm);
        }
    }
}

/// Least-squares fit of a real basis to complex data.
fn fit(rows: DMatrix<f64>, data: &[C64]) -> (DVector<f64>, DVector<f64>) {
    let re = DVector::from_iterator(data.len(), data.iter().map(|c| c.re));
    let im = DVector::from_iterator(data.len(), data.iter().map(|c| c.im));
    let svd = rows.svd(true, true);
    (
        svd.solve(&re, 1e-14).unwrap_or_else(|_| DVector::zeros(0)),
        svd.solve(&im, 1e-14).unwrap_or_else(|_| DVector::zeros(0)),
    )
}

/// Rod (axial or torsion): $u = a\cos ys + b\,\sin(ys)/y$ (well conditioned as
/// $y \to 0$), fitted to $u_1$, $u_2$ and the end forces $N_1 = -k\,du/ds(0)$,
/// $N_2 = k\,du/ds(1)$ ($k = EA/L$ or $GJ/L$).
struct Rod {
    y: f64,
    /// Coefficients $(a, b)$, or `None` for the linear fallback through the end values.
    c: Option<[C64; 2]>,
    u: [C64; 2],
}

fn sinc(t: f64) -> f64 {
    if t.abs() < 1e-8 {
        1.0 - t * t / 6.0
    } else {
        t.sin() / t
    }
}

impl Rod {
    fn fit(y: f64, k: f64, u: [C64; 2], n: [C64; 2]) -> Rod {
        let (sy, cy) = y.sin_cos();
        let rows = DMatrix::from_row_slice(4, 2, &[1.0, 0.0, cy, sinc(y), 0.0, -1.0, -y * sy, cy]);
        let data = [u[0], u[1], n[0] / k, n[1] / k];
        let (a, b) = fit(rows, &data);
        let c = (a.len() == 2).then(|| [C64::new(a[0], b[0]), C64::new(a[1], b[1])]);
        Rod { y, c, u }
    }

    fn at(&self, s: f64) -> C64 {
        match self.c {
            None => self.u[0] * (1.0 - s) + self.u[1] * s,
            Some(c) => c[0] * (self.y * s).cos() + c[1] * (s * sinc(self.y * s)),
        }
    }
}

/// Four solutions of $\phi^{(4)} = x^4\phi$ on $t \in [0, 1]$ and their first three
/// $t$-derivatives: for $x \ge 2$ $\cos xt$, $\sin xt$, $e^{-xt}$, $e^{-x(1-t)}$; below, the
/// Krylov functions $\sum_k (xt)^{4k} t^j/(4k+j)!$, $j = 0..3$ (no cancellation at small $x$).
fn bend_basis(x: f64, t: f64) -> [[f64; 4]; 4] {
    if x >= 2.0 {
        let (sn, cs) = (x * t).sin_cos();
        let e0 = (-x * t).exp();
        let e1 = (-x * (1.0 - t)).exp();
        let raw = [
            [cs, sn, e0, e1],
            [-sn, cs, -e0, e1],
            [-cs, -sn, e0, e1],
            [sn, -cs, -e0, e1],
        ];
        let mut out = raw;
        for k in 0..4 {
            for j in 0..4 {
                out[k][j] = raw[k][j] * x.powi(k as i32);
            }
        }
        return out;
    }
    // K_j(t) = t^j sum_k (x t)^{4k} / (4k + j)!; K_j' = K_{j-1}, K_0' = x^4 K_3.
    let z = (x * t).powi(4);
    let mut k = [0.0; 4];
    for (j, kj) in k.iter_mut().enumerate() {
        let mut term = 1.0 / crate::series::factorial(j);
        let mut sum = 0.0;
        for m in 0..20 {
            sum += term;
            let n = 4 * m + j;
            term *= z / (((n + 1) * (n + 2) * (n + 3) * (n + 4)) as f64);
        }
        *kj = t.powi(j as i32) * sum;
    }
    let x4 = x.powi(4);
    let deriv = |v: [f64; 4]| [x4 * v[3], v[0], v[1], v[2]];
    let d1 = deriv(k);
    let d2 = deriv(d1);
    let d3 = deriv(d2);
    [k, d1, d2, d3]
}

/// Bending: value and slope $(v, v')$ fitted to $(v_1, \theta_1, v_2, \theta_2)$ and
/// $(F_1, M_1, F_2, M_2)$ ($F_1 = EIv'''(0)$, $M_1 = -EIv''(0)$, $F_2 = -EIv'''(L)$,
/// $M_2 = EIv''(L)$).
struct Bend {
    x: f64,
    l: f64,
    /// Coefficients of [`bend_basis`], or `None` for the linear fallback.
    c: Option<[C64; 4]>,
    d: [C64; 4],
}

impl Bend {
    fn fit(x: f64, ei: f64, l: f64, d: [C64; 4], f: [C64; 4]) -> Bend {
        let (p0, p1) = (bend_basis(x, 0.0), bend_basis(x, 1.0));
        let mut rows = DMatrix::zeros(8, 4);
        for j in 0..4 {
            rows[(0, j)] = p0[0][j];
            rows[(1, j)] = p0[1][j];
            rows[(2, j)] = p1[0][j];
            rows[(3, j)] = p1[1][j];
            rows[(4, j)] = p0[3][j];
            rows[(5, j)] = -p0[2][j];
            rows[(6, j)] = -p1[3][j];
            rows[(7, j)] = p1[2][j];
        }
        let (fs, ms) = (l * l * l / ei, l * l / ei);
        let data = [
            d[0],
            d[1] * l,
            d[2],
            d[3] * l,
            f[0] * fs,
            f[1] * ms,
            f[2] * fs,
            f[3] * ms,
        ];
        let (cr, ci) = fit(rows, &data);
        let c = (cr.len() == 4).then(|| std::array::from_fn(|j| C64::new(cr[j], ci[j])));
        Bend { x, l, c, d }
    }

    fn at(&self, s: f64) -> (C64, C64) {
        let Some(c) = self.c else {
            let d = &self.d;
            return (d[0] * (1.0 - s) + d[2] * s, (d[2] - d[0]) / self.l);
        };
        let p = bend_basis(self.x, s);
        let mut v = C64::new(0.0, 0.0);
        let mut vp = C64::new(0.0, 0.0);
        for j in 0..4 {
            v += c[j] * p[0][j];
            vp += c[j] * p[1][j] / self.l;
        }
        (v, vp)
    }
}
