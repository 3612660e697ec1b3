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

use nalgebra::{DMatrix, Matrix3, SymmetricEigen};
use num_complex::Complex64;

use crate::element::{bending_stiffness, consistent_mass, derivative_gram};
use crate::roots::bisect_roots;
use crate::FeError;

const BW: usize = 7;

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
}

impl BandedGyroscopicModel {
    /// Assembles `elements` Hermite elements of `model` (the matrices of
    /// [`crate::consistent`], interleaved).
    pub fn new(model: &gyrobeam_pde::Model, elements: usize) -> Result<Self, FeError> {
        model.validate()?;
        if elements == 0 {
            return Err(FeError::InvalidArgument {
                name: "elements",
                value: 0.0,
                requirement: ">= 1",
            });
        }
        let b = &model.beam;
        let r = &model.rotor;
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
        })
    }

    /// Number of physical coordinates ($4(N + 1)$).
    pub fn dofs(&self) -> usize {
        self.k.len() + 3
    }

    /// $\nu(H(\omega))$, the number of negative eigenvalues of the dynamic stiffness.
    pub fn negative_eigenvalues(&self, spin_rad_s: f64, omega_rad_s: f64) -> usize {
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
        // H_er = -w^2 M_er + i w G_er; G R: rotation column -hs e_psi, twist column hs e_theta.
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
        let her = x.clone();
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
        // Solve H_ee X = H_er: forward (unit lower), diagonal, backward with L^H.
        for i in 0..ne {
            let j0 = i.saturating_sub(BW);
            for j in j0..i {
                let lij = l[i][i - j];
                for c in 0..3 {
                    let v = x[j][c];
                    x[i][c] -= lij * v;
                }
            }
        }
        for i in 0..ne {
            for c in 0..3 {
                x[i][c] /= dvec[i];
            }
        }
        for i in (0..ne).rev() {
            for j in i + 1..(i + BW + 1).min(ne) {
                let lji = l[j][j - i].conj();
                for c in 0..3 {
                    let v = x[j][c];
                    x[i][c] -= lji * v;
                }
            }
        }
        // S_rr = H_rr - H_er^H X.
        let mut s = [[Complex64::new(0.0, 0.0); 3]; 3];
        for a in 0..3 {
            for c in 0..3 {
                s[a][c] = Complex64::new(-w2 * self.m_rr[(a, c)], 0.0);
            }
        }
        s[1][2] += Complex64::new(0.0, w * hs);
        s[2][1] += Complex64::new(0.0, -w * hs);
        for i in 0..ne {
            for a in 0..3 {
                let ha = her[i][a].conj();
                for c in 0..3 {
                    s[a][c] -= ha * x[i][c];
                }
            }
        }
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
