//! The spinning eigenproblem of the consistent model in physical coordinates
//! (issue point 6, full model): a root count of the Hermitian
//! $H(\omega) = K - \omega^2M + i\omega G$ by a banded $LDL^H$ factorisation, independent of
//! the frozen modes.
//!
//! # Rigid-body deflation without cancellation
//!
//! $K$ is singular (translation, rotation, twist), and near $\omega \to 0$ (the nutation
//! branch is $\sim 10^{-3}$ Hz at 10 rad/s) the small eigenvalues of $H$ are differences
//! of entries $\sim EI/h^3$: a plain factorisation loses them. Instead the coordinates are
//! changed, $q = Ep + R\alpha$, with $R$ the exact rigid motions (translation $u_1 = 1$;
//! rotation $u_1 = z$, $u_1' = 1$; twist $\psi = 1$) and $E$ the identity with the three
//! node-0 coordinates $(u_1, u_1', \psi)(0)$ removed. $T = [E\ R]$ is nonsingular (its node-0
//! block is the identity), $KR = 0$ exactly, so by Sylvester's law
//! $\nu(H) = \nu(H_{ee}) + \nu(S_{rr})$ with the banded, well-conditioned
//! $H_{ee} = K_{ee} - \omega^2M_{ee} + i\omega G_{ee}$ ($K_{ee}$ is the beam clamped at
//! $z = 0$) and the $3\times3$ Schur complement
//! $S_{rr} = H_{rr} - H_{er}^H H_{ee}^{-1}H_{er}$, where $H_{er} = -\omega^2 E^TMR + i\omega E^TGR$
//! and $H_{rr} = -\omega^2R^TMR + i\omega R^TGR$ are $O(\omega)$: no cancellation. Then
//! $N(\omega) = \nu(H) - 2$ as in [`crate::spinning`]. Degrees of freedom are interleaved
//! per node $(u_1, u_1', \psi, \psi')$, half-bandwidth 7.
//!
//! # Complex modes
//!
//! [`BandedGyroscopicModel::modes`] adds the complex mode of each certified root by inverse
//! iteration on the same deflated, banded $H(\omega)$ (solve by $LDL^H$ of $H_{ee}$ and the
//! $3\times3$ Schur complement), so mode shapes and whirl of the full model no longer depend
//! on the frozen modal basis.

use gyrobeam_pde::Whirl;
use nalgebra::{DMatrix, Matrix3, SymmetricEigen};
use num_complex::Complex64;

use crate::element::{bending_stiffness, consistent_mass, derivative_gram};
use crate::roots::bisect_roots;
use crate::FeError;

const BW: usize = 7;

/// A factorisation of $H(\omega)$ in the coordinates $(p, \alpha)$ (module docs).
struct Factored {
    /// Unit lower band of $L$ (`l[i][d]` $= L_{i,i-d}$, `d >= 1`).
    l: Vec<[Complex64; BW + 1]>,
    /// $D$.
    d: Vec<f64>,
    /// $X = H_{ee}^{-1}H_{er}$.
    x: Vec<[Complex64; 3]>,
    /// $H_{er}$.
    her: Vec<[Complex64; 3]>,
    /// $S_{rr}$.
    s: [[Complex64; 3]; 3],
    /// Negative entries of $D$.
    neg: usize,
}

impl Factored {
    /// $b \leftarrow H_{ee}^{-1}b$ for `C` right-hand sides: forward (unit lower), diagonal,
    /// backward with $L^H$.
    fn solve_ee<const C: usize>(&self, x: &mut [[Complex64; C]]) {
        let ne = self.d.len();
        let l = &self.l;
        for i in 0..ne {
            let j0 = i.saturating_sub(BW);
            for j in j0..i {
                let lij = l[i][i - j];
                for c in 0..C {
                    let v = x[j][c];
                    x[i][c] -= lij * v;
                }
            }
        }
        for i in 0..ne {
            for c in 0..C {
                x[i][c] /= self.d[i];
            }
        }
        for i in (0..ne).rev() {
            for j in i + 1..(i + BW + 1).min(ne) {
                let lji = l[j][j - i].conj();
                for c in 0..C {
                    let v = x[j][c];
                    x[i][c] -= lji * v;
                }
            }
        }
    }

    /// Solves $H(p, \alpha) = (b_e, b_r)$ by the Schur complement; `None` if $S_{rr}$ is
    /// exactly singular.
    fn solve(
        &self,
        be: &[Complex64],
        br: [Complex64; 3],
    ) -> Option<(Vec<Complex64>, [Complex64; 3])> {
        let mut y: Vec<[Complex64; 1]> = be.iter().map(|v| [*v]).collect();
        self.solve_ee(&mut y);
        let mut rhs = nalgebra::Vector3::from_column_slice(&br);
        for (i, yi) in y.iter().enumerate() {
            for a in 0..3 {
                rhs[a] -= self.her[i][a].conj() * yi[0];
            }
        }
        let s = nalgebra::Matrix3::from_fn(|a, c| self.s[a][c]);
        let alpha = s.lu().solve(&rhs)?;
        let p = y
            .iter()
            .zip(&self.x)
            .map(|(yi, xi)| yi[0] - (0..3).map(|c| xi[c] * alpha[c]).sum::<Complex64>())
            .collect();
        Some((p, [alpha[0], alpha[1], alpha[2]]))
    }
}

/// The consistent model assembled in banded form for the physical-coordinate root count.
#[derive(Debug, Clone, PartialEq)]
pub struct BandedGyroscopicModel {
    /// Lower band of $K_{ee}$: `k[i][d]` $= K_{i,i-d}$.
    k: Vec<[f64; BW + 1]>,
    /// Lower band of $M_{ee}$.
    m: Vec<[f64; BW + 1]>,
    /// $E^TMR$, one row per elastic coordinate.
    m_er: Vec<[f64; 3]>,
    /// $R^TMR$.
    m_rr: Matrix3<f64>,
    theta_tip: usize,
    psi_tip: usize,
    spin_inertia: f64,
    /// Element length \[m\].
    h_m: f64,
}

/// One complex mode of the full consistent model, in physical coordinates at the nodes:
/// $u_1 = f(z)\cos\omega t$, $\psi = g(z)\sin\omega t$ as in `gyrobeam_pde`, scaled so that
/// the largest of the node values $|f|$ \[m\] and $|g|$ \[rad\] is positive and the largest
/// modulus of all coordinates is 1.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FullSpinningMode {
    /// Mode number, 1-based (1 = nutation branch).
    pub index: usize,
    /// Circular frequency [rad/s] (the certified root of [`BandedGyroscopicModel::count`]).
    pub omega_rad_s: f64,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// Whirl: forward iff $f'(L)g(L) > 0$, the closed form's test.
    pub whirl: Whirl,
    /// Node positions \[m\].
    pub z_m: Vec<f64>,
    /// $f$ at the nodes \[m\].
    pub bending_m: Vec<f64>,
    /// $f'$ at the nodes \[rad\].
    pub bending_slope_rad: Vec<f64>,
    /// $g$ at the nodes \[rad\].
    pub torsion_rad: Vec<f64>,
    /// $g'$ at the nodes [rad/m].
    pub torsion_slope_rad_m: Vec<f64>,
    /// $\|H(\omega)q\| / (\max_i |H_{ii}|\,\|q\|)$, the relative residual of the vector.
    pub residual: f64,
    /// Largest $|\mathrm{Im}\,f|$, $|\mathrm{Re}\,g|$ left after the phase normalisation,
    /// relative to the largest entry (zero in exact arithmetic: bending and torsion are in
    /// quadrature).
    pub quadrature_residue: f64,
}

impl BandedGyroscopicModel {
    /// Assembles `elements` Hermite elements of `model` (the matrices of
    /// [`crate::consistent`], interleaved).
    pub fn new(model: &gyrobeam_pde::Model, elements: usize) -> Result<Self, FeError> {
        crate::error::require_elements(elements)?;
        let b = &model.beam();
        let r = &model.rotor();
        let n = elements;
        let h = b.length_m / n as f64;
        let nf = 4 * (n + 1);
        let ne = nf - 3;
        let mut k = vec![[0.0; BW + 1]; ne];
        let mut m = vec![[0.0; BW + 1]; ne];
        // Full-coordinate M R.
        let mut mr = vec![[0.0; 3]; nf];
        // Rigid motions in full coordinates.
        let rigid = |p: usize| -> [f64; 3] {
            let node = p / 4;
            let z = node as f64 * h;
            match p % 4 {
                0 => [1.0, z, 0.0],
                1 => [0.0, 1.0, 0.0],
                2 => [0.0, 0.0, 1.0],
                _ => [0.0, 0.0, 0.0],
            }
        };
        let mut add = |kk: f64, mm: f64, p: usize, q: usize| {
            if p >= 3 && q >= 3 && p >= q {
                k[p - 3][p - q] += kk;
                m[p - 3][p - q] += mm;
            }
            let rq = rigid(q);
            for c in 0..3 {
                mr[p][c] += mm * rq[c];
            }
        };
        let (kb, mb) = (
            bending_stiffness(b.ei_in_plane_n_m2, h),
            consistent_mass(b.mass_per_length_kg_m, h),
        );
        let (kt, mt) = (
            derivative_gram(b.gj_n_m2, h),
            consistent_mass(b.polar_inertia_per_length_kg_m, h),
        );
        for e in 0..n {
            let bd = [4 * e, 4 * e + 1, 4 * e + 4, 4 * e + 5];
            let td = [4 * e + 2, 4 * e + 3, 4 * e + 6, 4 * e + 7];
            for i in 0..4 {
                for j in 0..4 {
                    add(kb[i][j], mb[i][j], bd[i], bd[j]);
                    add(kt[i][j], mt[i][j], td[i], td[j]);
                }
            }
        }
        let (wn, tn, pn) = (4 * n, 4 * n + 1, 4 * n + 2);
        add(0.0, r.mass_kg, wn, wn);
        add(0.0, r.transverse_inertia_kg_m2, tn, tn);
        add(0.0, r.transverse_inertia_kg_m2, pn, pn);
        let mut m_rr = Matrix3::zeros();
        for (p, row) in mr.iter().enumerate() {
            let rp = rigid(p);
            for a in 0..3 {
                for c in 0..3 {
                    m_rr[(a, c)] += rp[a] * row[c];
                }
            }
        }
        Ok(BandedGyroscopicModel {
            k,
            m,
            m_er: mr[3..].to_vec(),
            m_rr,
            theta_tip: tn - 3,
            psi_tip: pn - 3,
            spin_inertia: r.spin_inertia_kg_m2,
            h_m: h,
        })
    }

    /// Rigid motions $(1, z, 0)$, $(0, 1, 0)$, $(0, 0, 1)$ of full coordinate `p`.
    fn rigid(&self, p: usize) -> [f64; 3] {
        let z = (p / 4) as f64 * self.h_m;
        match p % 4 {
            0 => [1.0, z, 0.0],
            1 => [0.0, 1.0, 0.0],
            2 => [0.0, 0.0, 1.0],
            _ => [0.0, 0.0, 0.0],
        }
    }

    /// $H(\omega)$ applied to $(p, \alpha)$ (exact, from the stored bands).
    fn apply(
        &self,
        spin_rad_s: f64,
        w: f64,
        p: &[Complex64],
        alpha: [Complex64; 3],
    ) -> (Vec<Complex64>, [Complex64; 3]) {
        let ne = self.k.len();
        let w2 = w * w;
        let hs = self.spin_inertia * spin_rad_s;
        let her = self.h_er(spin_rad_s, w);
        let hrr = self.h_rr(spin_rad_s, w);
        let mut re = vec![Complex64::new(0.0, 0.0); ne];
        for i in 0..ne {
            for d in 0..=BW.min(i) {
                let j = i - d;
                let v = self.k[i][d] - w2 * self.m[i][d];
                re[i] += v * p[j];
                if d > 0 {
                    re[j] += v * p[i];
                }
            }
        }
        re[self.theta_tip] += Complex64::new(0.0, w * hs) * p[self.psi_tip];
        re[self.psi_tip] += Complex64::new(0.0, -w * hs) * p[self.theta_tip];
        let mut rr = [Complex64::new(0.0, 0.0); 3];
        for i in 0..ne {
            for a in 0..3 {
                re[i] += her[i][a] * alpha[a];
                rr[a] += her[i][a].conj() * p[i];
            }
        }
        for a in 0..3 {
            for c in 0..3 {
                rr[a] += hrr[a][c] * alpha[c];
            }
        }
        (re, rr)
    }

    /// The complex mode at the natural frequency `omega_rad_s` (a root from
    /// [`BandedGyroscopicModel::frequencies_rad_s`]), by inverse iteration on the Hermitian
    /// $H(\omega)$: $z_{k+1} = H^{-1}z_k/\|\cdot\|$, three steps from a fixed start. At a root
    /// certified to $4\epsilon$ relative $H$ is singular to rounding, so one step already
    /// amplifies the null vector by $\sim 1/\epsilon$; the eigenvector error is
    /// $O(\epsilon\|H\|/\text{gap})$ (Hermitian, so no non-normal growth). The solve reuses the
    /// rigid-body deflation of the count (module docs).
    pub fn mode_at(&self, index: usize, spin_rad_s: f64, omega_rad_s: f64) -> FullSpinningMode {
        let ne = self.k.len();
        let nodes = self.dofs() / 4;
        let mut w = omega_rad_s;
        let mut p: Vec<Complex64> = (0..ne)
            .map(|i| Complex64::new((0.7 + 1.3 * i as f64).sin(), 0.0))
            .collect();
        let mut alpha = [
            Complex64::new(0.3, 0.0),
            Complex64::new(0.5, 0.0),
            Complex64::new(0.7, 0.0),
        ];
        if w > 0.0 {
            let mut f = self.factor(spin_rad_s, w);
            for _ in 0..3 {
                let next = match f.solve(&p, alpha) {
                    Some(v) => v,
                    None => {
                        // Exactly singular S_rr: move off the root by a few ulps.
                        w *= 1.0 + 8.0 * f64::EPSILON;
                        f = self.factor(spin_rad_s, w);
                        continue;
                    }
                };
                let norm = next
                    .0
                    .iter()
                    .chain(&next.1)
                    .map(|v| v.norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                p = next.0.iter().map(|v| v / norm).collect();
                alpha = [next.1[0] / norm, next.1[1] / norm, next.1[2] / norm];
            }
        } else {
            // The 0 Hz mode at zero spin: the rigid rotation.
            p.iter_mut().for_each(|v| *v = Complex64::new(0.0, 0.0));
            alpha = [
                Complex64::new(0.0, 0.0),
                Complex64::new(1.0, 0.0),
                Complex64::new(0.0, 0.0),
            ];
        }
        let (re, rr) = self.apply(spin_rad_s, omega_rad_s, &p, alpha);
        let scale = (0..ne)
            .map(|i| (self.k[i][0] + w * w * self.m[i][0]).abs())
            .fold(0.0, f64::max);
        let zn = p
            .iter()
            .chain(&alpha)
            .map(|v| v.norm_sqr())
            .sum::<f64>()
            .sqrt();
        let rn = re
            .iter()
            .chain(&rr)
            .map(|v| v.norm_sqr())
            .sum::<f64>()
            .sqrt();
        // Physical coordinates q = E p + R alpha.
        let q: Vec<Complex64> = (0..4 * nodes)
            .map(|c| {
                let r = self.rigid(c);
                let rigid: Complex64 = (0..3).map(|a| alpha[a] * r[a]).sum();
                if c >= 3 {
                    p[c - 3] + rigid
                } else {
                    rigid
                }
            })
            .collect();
        // Phase and sign: the largest of the |f| and |g| node values real and positive
        // (f = u_1 directly; psi = Re(c e^{iwt}) with c = -i g).
        let jmax = (0..2 * nodes)
            .map(|j| 4 * (j / 2) + 2 * (j % 2))
            .max_by(|&a, &b| q[a].norm().total_cmp(&q[b].norm()))
            .unwrap_or(0);
        let c = q[jmax];
        let unit = c.conj() / c.norm().max(f64::MIN_POSITIVE);
        let mut phase = if jmax % 4 == 0 {
            unit
        } else {
            Complex64::new(0.0, -1.0) * unit
        };
        let big = q.iter().map(|v| v.norm()).fold(0.0, f64::max);
        phase /= big.max(f64::MIN_POSITIVE);
        let q: Vec<Complex64> = q.iter().map(|v| v * phase).collect();
        let (mut f, mut fp, mut g, mut gp) = (vec![], vec![], vec![], vec![]);
        let mut residue = 0.0_f64;
        for i in 0..nodes {
            f.push(q[4 * i].re);
            fp.push(q[4 * i + 1].re);
            // psi = Re(c e^{iwt}) with c = -i g: g = Re(i c) = -Im(c).
            g.push(-q[4 * i + 2].im);
            gp.push(-q[4 * i + 3].im);
            residue = residue
                .max(q[4 * i].im.abs())
                .max(q[4 * i + 1].im.abs())
                .max(q[4 * i + 2].re.abs())
                .max(q[4 * i + 3].re.abs());
        }
        let tip = nodes - 1;
        let prod = fp[tip] * g[tip];
        let sc = fp[tip].abs().max(g[tip].abs());
        let whirl = if prod.abs() <= 1e-12 * sc * sc {
            Whirl::None
        } else if prod > 0.0 {
            Whirl::Forward
        } else {
            Whirl::Backward
        };
        FullSpinningMode {
            index,
            omega_rad_s,
            frequency_hz: omega_rad_s / std::f64::consts::TAU,
            whirl,
            z_m: (0..nodes).map(|i| i as f64 * self.h_m).collect(),
            bending_m: f,
            bending_slope_rad: fp,
            torsion_rad: g,
            torsion_slope_rad_m: gp,
            residual: if zn > 0.0 && scale > 0.0 {
                rn / (scale * zn)
            } else {
                0.0
            },
            quadrature_residue: residue,
        }
    }

    /// The first `n` natural frequencies at `spin_rad_s` with their complex modes
    /// ([`BandedGyroscopicModel::mode_at`]).
    pub fn modes(&self, spin_rad_s: f64, n: usize) -> Result<Vec<FullSpinningMode>, FeError> {
        let w = self.frequencies_rad_s(spin_rad_s, n)?;
        Ok(w.iter()
            .enumerate()
            .map(|(k, &w)| self.mode_at(k + 1, spin_rad_s, w))
            .collect())
    }

    /// Number of physical coordinates ($4(N + 1)$).
    pub fn dofs(&self) -> usize {
        self.k.len() + 3
    }

    /// $LDL^H$ of $H_{ee}(\omega)$, $X = H_{ee}^{-1}H_{er}$ and the Schur complement $S_{rr}$.
    fn factor(&self, spin_rad_s: f64, omega_rad_s: f64) -> Factored {
        let ne = self.k.len();
        let w = omega_rad_s;
        let w2 = w * w;
        let hs = self.spin_inertia * spin_rad_s;
        // Lower band of H_ee, complex.
        let mut l: Vec<[Complex64; BW + 1]> = (0..ne)
            .map(|i| {
                let mut row = [Complex64::new(0.0, 0.0); BW + 1];
                for d in 0..=BW {
                    row[d] = Complex64::new(self.k[i][d] - w2 * self.m[i][d], 0.0);
                }
                row
            })
            .collect();
        // G_ee: G[theta, psi] = hs, G[psi, theta] = -hs; psi = theta + 1, so the lower entry
        // H[psi][theta] = i w G[psi, theta] = -i w hs.
        debug_assert_eq!(self.psi_tip, self.theta_tip + 1);
        l[self.psi_tip][1] += Complex64::new(0.0, -w * hs);
        let her = self.h_er(spin_rad_s, omega_rad_s);
        // LDL^H in place: l[i][0] holds d_i (real), l[i][d] holds L_{i,i-d}.
        let mut neg = 0;
        let mut dvec = vec![0.0; ne];
        for i in 0..ne {
            let j0 = i.saturating_sub(BW);
            // Row i: L_{i,j} for j < i, then d_i.
            for j in j0..i {
                let mut s = l[i][i - j];
                let k0 = j0.max(j.saturating_sub(BW));
                for kk in k0..j {
                    s -= l[i][i - kk] * l[j][j - kk].conj() * dvec[kk];
                }
                l[i][i - j] = s / dvec[j];
            }
            let mut d = l[i][0].re;
            for kk in j0..i {
                d -= l[i][i - kk].norm_sqr() * dvec[kk];
            }
            if d == 0.0 {
                d = f64::MIN_POSITIVE;
            }
            dvec[i] = d;
            if d < 0.0 {
                neg += 1;
            }
        }
        let mut f = Factored {
            l,
            d: dvec,
            x: Vec::new(),
            her,
            s: [[Complex64::new(0.0, 0.0); 3]; 3],
            neg,
        };
        let mut x = f.her.clone();
        f.solve_ee(&mut x);
        // S_rr = H_rr - H_er^H X.
        let mut s = self.h_rr(spin_rad_s, omega_rad_s);
        for i in 0..ne {
            for a in 0..3 {
                let ha = f.her[i][a].conj();
                for c in 0..3 {
                    s[a][c] -= ha * x[i][c];
                }
            }
        }
        f.x = x;
        f.s = s;
        f
    }

    /// $H_{er} = -\omega^2E^TMR + i\omega E^TGR$; $GR$: rotation column $-h e_\psi$, twist
    /// column $h e_\theta$.
    fn h_er(&self, spin_rad_s: f64, w: f64) -> Vec<[Complex64; 3]> {
        let hs = self.spin_inertia * spin_rad_s;
        let w2 = w * w;
        let mut x: Vec<[Complex64; 3]> = self
            .m_er
            .iter()
            .map(|r| {
                [
                    Complex64::new(-w2 * r[0], 0.0),
                    Complex64::new(-w2 * r[1], 0.0),
                    Complex64::new(-w2 * r[2], 0.0),
                ]
            })
            .collect();
        x[self.psi_tip][1] += Complex64::new(0.0, -w * hs);
        x[self.theta_tip][2] += Complex64::new(0.0, w * hs);
        x
    }

    /// $H_{rr} = -\omega^2R^TMR + i\omega R^TGR$.
    fn h_rr(&self, spin_rad_s: f64, w: f64) -> [[Complex64; 3]; 3] {
        let hs = self.spin_inertia * spin_rad_s;
        let mut s = [[Complex64::new(0.0, 0.0); 3]; 3];
        for a in 0..3 {
            for c in 0..3 {
                s[a][c] = Complex64::new(-w * w * self.m_rr[(a, c)], 0.0);
            }
        }
        s[1][2] += Complex64::new(0.0, w * hs);
        s[2][1] += Complex64::new(0.0, -w * hs);
        s
    }

    /// $\nu(H(\omega))$, the number of negative eigenvalues of the dynamic stiffness.
    pub fn negative_eigenvalues(&self, spin_rad_s: f64, omega_rad_s: f64) -> usize {
        let f = self.factor(spin_rad_s, omega_rad_s);
        let (neg, s) = (f.neg, f.s);
        // Inertia of the Hermitian 3x3 via its real 6x6 form [[B, -C], [C, B]].
        let mut big = DMatrix::<f64>::zeros(6, 6);
        for a in 0..3 {
            for c in 0..3 {
                let v = 0.5 * (s[a][c] + s[c][a].conj());
                big[(a, c)] = v.re;
                big[(a + 3, c + 3)] = v.re;
                big[(a, c + 3)] = -v.im;
                big[(a + 3, c)] = v.im;
            }
        }
        let eig = SymmetricEigen::new(big);
        let neg_s = eig.eigenvalues.iter().filter(|&&e| e < 0.0).count() / 2;
        neg + neg_s
    }

    /// $N(\omega)$: natural frequencies in $(0, \omega)$ (the 0 Hz mode 1 at zero spin
    /// included).
    pub fn count(&self, spin_rad_s: f64, omega_rad_s: f64) -> usize {
        let nu = self.negative_eigenvalues(spin_rad_s, omega_rad_s);
        if self.spin_inertia * spin_rad_s == 0.0 {
            (nu + 1).saturating_sub(3)
        } else {
            nu.saturating_sub(2)
        }
    }

    /// The first `n` natural frequencies [rad/s] at `spin_rad_s`.
    pub fn frequencies_rad_s(&self, spin_rad_s: f64, n: usize) -> Result<Vec<f64>, FeError> {
        if !spin_rad_s.is_finite() {
            return Err(FeError::InvalidArgument {
                name: "spin_rad_s",
                value: spin_rad_s,
                requirement: "finite",
            });
        }
        let zero = self.spin_inertia * spin_rad_s == 0.0;
        bisect_roots(|w| self.count(spin_rad_s, w), n, zero)
    }
}
