//! The spinning eigenproblem of the consistent model in physical coordinates: a root
//! count of the Hermitian $H(\omega) = K - \omega^2M + i\omega G$ by a banded $LDL^H$
//! factorisation (`gyrobeam_numerics::BandedLdlh`), independent of the frozen modes.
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
//! [`BandedGyroscopicModel::modes`] (module `mode`) adds the complex mode of each certified root by inverse
//! iteration on the same deflated, banded $H(\omega)$ (solve by $LDL^H$ of $H_{ee}$ and the
//! $3\times3$ Schur complement), so mode shapes and whirl of the full model no longer depend
//! on the frozen modal basis.

use gyrobeam_numerics::{scatter_elements, BandedHermitian, BandedLdlh};
use nalgebra::{DMatrix, Matrix3, SymmetricEigen};
use num_complex::Complex64;

use crate::FeError;
use gyrobeam_numerics::{bending_stiffness, consistent_mass, derivative_gram};

mod mode;

pub use mode::FullSpinningMode;

const BW: usize = 7;

/// A factorisation of $H(\omega)$ in the coordinates $(p, \alpha)$ (module docs).
struct Factored {
    /// $H_{ee} = LDL^H$.
    ldl: BandedLdlh,
    /// $X = H_{ee}^{-1}H_{er}$.
    x: Vec<[Complex64; 3]>,
    /// $H_{er}$.
    her: Vec<[Complex64; 3]>,
    /// $S_{rr}$.
    s: [[Complex64; 3]; 3],
}

impl Factored {
    /// Solves $H(p, \alpha) = (b_e, b_r)$ by the Schur complement; `None` if $S_{rr}$ is
    /// exactly singular.
    fn solve(
        &self,
        be: &[Complex64],
        br: [Complex64; 3],
    ) -> Option<(Vec<Complex64>, [Complex64; 3])> {
        let mut y: Vec<[Complex64; 1]> = be.iter().map(|v| [*v]).collect();
        self.ldl.solve_in_place(&mut y);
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
        let mut add_k = |p: usize, q: usize, v: f64| {
            if p >= 3 && q >= 3 && p >= q {
                k[p - 3][p - q] += v;
            }
        };
        let mut add_m = |p: usize, q: usize, v: f64| {
            if p >= 3 && q >= 3 && p >= q {
                m[p - 3][p - q] += v;
            }
            let rq = rigid(q);
            for c in 0..3 {
                mr[p][c] += v * rq[c];
            }
        };
        // Bending and torsion interleaved per node: (u_1, u_1', psi, psi').
        let bending = |e: usize| [4 * e, 4 * e + 1, 4 * e + 4, 4 * e + 5];
        let torsion = |e: usize| [4 * e + 2, 4 * e + 3, 4 * e + 6, 4 * e + 7];
        scatter_elements(
            n,
            &bending_stiffness(b.ei_in_plane_n_m2, h),
            bending,
            &mut add_k,
        );
        scatter_elements(n, &derivative_gram(b.gj_n_m2, h), torsion, &mut add_k);
        let mass = consistent_mass(b.mass_per_length_kg_m, h);
        scatter_elements(n, &mass, bending, &mut add_m);
        let polar = consistent_mass(b.polar_inertia_per_length_kg_m, h);
        scatter_elements(n, &polar, torsion, &mut add_m);
        let (wn, tn, pn) = (4 * n, 4 * n + 1, 4 * n + 2);
        add_m(wn, wn, r.mass_kg);
        add_m(tn, tn, r.transverse_inertia_kg_m2);
        add_m(pn, pn, r.transverse_inertia_kg_m2);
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
        let mut hee = BandedHermitian::zeros(ne, BW);
        for i in 0..ne {
            for d in 0..=BW {
                *hee.lower_mut(i, d) = Complex64::new(self.k[i][d] - w2 * self.m[i][d], 0.0);
            }
        }
        // G_ee: G[theta, psi] = hs, G[psi, theta] = -hs; psi = theta + 1, so the lower entry
        // H[psi][theta] = i w G[psi, theta] = -i w hs.
        debug_assert_eq!(self.psi_tip, self.theta_tip + 1);
        *hee.lower_mut(self.psi_tip, 1) += Complex64::new(0.0, -w * hs);
        let her = self.h_er(spin_rad_s, omega_rad_s);
        let ldl = hee.factor();
        let mut x = her.clone();
        ldl.solve_in_place(&mut x);
        // S_rr = H_rr - H_er^H X.
        let mut s = self.h_rr(spin_rad_s, omega_rad_s);
        for i in 0..ne {
            for a in 0..3 {
                let ha = her[i][a].conj();
                for c in 0..3 {
                    s[a][c] -= ha * x[i][c];
                }
            }
        }
        Factored { ldl, x, her, s }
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
        let (neg, s) = (f.ldl.negative_pivots(), f.s);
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
        // Bisection on the exact count, each root to 4 eps relative.
        gyrobeam_numerics::first_roots(|w| self.count(spin_rad_s, w), n, zero)
            .map_err(crate::integrate::from_numerics)
    }
}
