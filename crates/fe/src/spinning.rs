//! The spinning eigenproblem $M\ddot q + G\dot q + Kq = 0$ on the frozen modes (modal
//! reduction).
//!
//! # The gyroscopic matrix, from the kinetic energy
//!
//! The rotor's kinetic energy (eq. 4.15, in the continuum form 5.18) contains the cross
//! term $I_S\Omega\,\psi_R\,\dot\theta_R$, with $\theta_R = u_1'$ the rotor's bending rotation
//! about $\hat b_2$ and $\psi_R$ its twist about $\hat b_3$. Lagrange's equations give, for
//! $\theta_R$, $\frac{d}{dt}\partial T/\partial\dot\theta_R = \dots + I_S\Omega\dot\psi_R$ and, for
//! $\psi_R$, $-\partial T/\partial\psi_R = -I_S\Omega\dot\theta_R$, so
//!
//! $$G = I_S\Omega\,(e_\theta e_\psi^T - e_\psi e_\theta^T),$$
//!
//! skew-symmetric. Its natural boundary conditions are those of `gyrobeam_pde`:
//! $EI u_1''(L) = -I_T\ddot u_1'(L) - I_S\Omega\dot\psi(L)$ and
//! $GJ\psi'(L) = -I_T\ddot\psi(L) + I_S\Omega\dot u_1'(L)$.
//!
//! # Reduction and root count
//!
//! With $q = \Phi\eta$ over the frozen modes ($\Phi^TM\Phi = E$, $\Phi^TK\Phi = \Lambda$) the
//! modal gyroscopic matrix is rank two, $\Phi^TG\Phi = h\,(ab^T - ba^T)$, where $h = I_S\Omega$,
//! $a_j$ is the tip slope of bending mode $j$ and $b_j$ the tip twist of torsion mode $j$
//! (bending modes have no twist and torsion modes no slope). For $e^{i\omega t}$ the
//! Hermitian dynamic stiffness is $H(\omega) = \Lambda - \omega^2E + i\omega h(ab^T - ba^T)
//! = D + UCU^T$ with $D = \Lambda - \omega^2 E$, $U = [a\ b]$,
//! $C = \begin{pmatrix}0 & i\omega h\\ -i\omega h & 0\end{pmatrix}$. Sylvester's law on the
//! bordered matrix $\begin{pmatrix}D & U\\ U^T & -C^{-1}\end{pmatrix}$, eliminated both ways, gives
//!
//! $$\nu(H) = \nu(D) + \nu(S) - 1,\qquad
//! S = \begin{pmatrix}-P_a & -i/(\omega h)\\ i/(\omega h) & -P_b\end{pmatrix},\quad
//! P_a = \sum_j \frac{a_j^2}{\lambda_j - \omega^2},\ P_b = \sum_j\frac{b_j^2}{\lambda_j - \omega^2},$$
//!
//! where $\nu$ counts negative eigenvalues ($-C^{-1}$ has one). Every eigenvalue of
//! $H(\omega)$ crosses zero downward ($d\mu/d\omega = -(\omega v^*Mv + v^*Kv/\omega) < 0$), and at
//! $\omega = 0^+$ two are negative (the translation, and one of the two gyroscopically paired
//! rigid rotations), so the number of natural frequencies in $(0, \omega)$ is
//! $N(\omega) = \nu(H(\omega)) - 2$: exact, $O(n)$ per evaluation, and free of the
//! cancellation a physical-coordinate factorisation suffers near the rigid modes. The
//! characteristic equation is $\det S = P_aP_b - 1/(\omega h)^2 = 0$. With all modes kept this
//! is the full discretised model; keeping fewer is the truncated modal model.
//!
//! # Mode shapes and whirl
//!
//! $H\eta = 0$ with $c = CU^T\eta$ gives $Sc = 0$ and $\eta = -D^{-1}Uc$; taking $c_1 = 1$,
//! $c_2 = i\omega hP_a$: the bending part is real and the torsion part imaginary, as in
//! `gyrobeam_pde` ($u_1 = f\cos\omega t$, $\psi = g\sin\omega t$, $h = -ig$). Then
//! $f'(L) = -P_a$, $g(L) = \omega hP_aP_b$ and $f'(L)g(L) = -\omega hP_a^2P_b$: the whirl is
//! forward (tip travelling about $+\hat b_1$) iff $hP_b < 0$, the same test
//! ($f'(L)g(L) > 0$) as the closed form's.

use gyrobeam_pde::Whirl;

use crate::frozen::FrozenModes;

/// Eigenvalues, tip couplings and frozen-mode indices of a kept set of one family.
type Picked = (Vec<f64>, Vec<f64>, Vec<usize>);
use crate::FeError;

/// How many elastic frozen modes a modal model keeps (the rigid modes are always kept).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Keep {
    /// Elastic bending modes kept (lowest first); `usize::MAX` keeps all.
    pub bending: usize,
    /// Elastic torsion modes kept (lowest first); `usize::MAX` keeps all.
    pub torsion: usize,
}

impl Keep {
    /// Every mode: the modal model is then the full discretised model.
    pub const ALL: Keep = Keep {
        bending: usize::MAX,
        torsion: usize::MAX,
    };
}

/// The modal model of the spinning system: frozen eigenvalues and tip couplings.
#[derive(Debug, Clone, PartialEq)]
pub struct GyroscopicModalModel {
    /// $\lambda_j = \omega_j^2$ of the kept bending modes (rigid first) [rad^2/s^2].
    pub bending_eigenvalues: Vec<f64>,
    /// $a_j$: tip slope of each kept bending mode.
    pub tip_slope: Vec<f64>,
    /// $\lambda_j$ of the kept torsion modes (rigid first).
    pub torsion_eigenvalues: Vec<f64>,
    /// $b_j$: tip twist of each kept torsion mode.
    pub tip_twist: Vec<f64>,
    /// Rotor spin inertia $I_S$ [kg m^2].
    pub spin_inertia_kg_m2: f64,
    rigid: usize,
    /// Stations of the structural model \[m\].
    stations_m: Vec<f64>,
    /// $u_1$ of each kept bending mode at the stations (one column per mode).
    bending_shapes: nalgebra::DMatrix<f64>,
    /// $\psi$ of each kept torsion mode at the stations.
    torsion_shapes: nalgebra::DMatrix<f64>,
}

/// One complex mode of the spinning system.
#[derive(Debug, Clone, PartialEq)]
pub struct SpinningMode {
    /// Mode number, 1-based (1 = nutation branch).
    pub index: usize,
    /// Circular frequency $\omega$ [rad/s].
    pub omega_rad_s: f64,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// Whirl direction, as in `gyrobeam_pde`.
    pub whirl: Whirl,
    /// Real modal amplitudes of the bending modes: $u_1 = \sum_j \phi_j\eta_j\cos\omega t$.
    pub bending_coordinates: Vec<f64>,
    /// Real modal amplitudes of the torsion modes: $\psi = \sum_j\phi_j\zeta_j\sin\omega t$.
    pub torsion_coordinates: Vec<f64>,
    /// $f'(L) = \sum_j a_j\eta_j$ \[rad\].
    pub tip_slope_rad: f64,
    /// $g(L) = \sum_j b_j\zeta_j$ \[rad\].
    pub tip_twist_rad: f64,
    /// The structural model's stations \[m\].
    pub z_m: Vec<f64>,
    /// $f$ at the stations \[m\].
    pub bending_m: Vec<f64>,
    /// $g$ at the stations \[rad\].
    pub torsion_rad: Vec<f64>,
}

impl GyroscopicModalModel {
    /// Keeps the rigid modes plus the lowest `keep` elastic modes of `frozen`.
    pub fn new(frozen: &FrozenModes, spin_inertia_kg_m2: f64, keep: Keep) -> Self {
        let nb = (frozen.bending.rigid + keep.bending.min(usize::MAX - 2))
            .min(frozen.bending.eigenvalues.len());
        let nt = (frozen.torsion.rigid + keep.torsion.min(usize::MAX - 2))
            .min(frozen.torsion.eigenvalues.len());
        GyroscopicModalModel {
            bending_eigenvalues: frozen.bending.eigenvalues[..nb].to_vec(),
            tip_slope: frozen.tip_slope[..nb].to_vec(),
            torsion_eigenvalues: frozen.torsion.eigenvalues[..nt].to_vec(),
            tip_twist: frozen.tip_twist[..nt].to_vec(),
            spin_inertia_kg_m2,
            rigid: frozen.bending.rigid + frozen.torsion.rigid,
            stations_m: frozen.stations_m.clone(),
            bending_shapes: frozen.bending_at_stations.columns(0, nb).into_owned(),
            torsion_shapes: frozen.torsion_at_stations.columns(0, nt).into_owned(),
        }
    }

    /// Keeps the rigid modes plus the elastic modes listed (indices into
    /// [`FrozenModes::bending`] and [`FrozenModes::torsion`], each `>=` the number of rigid
    /// modes; duplicates and rigid indices are ignored, the order is kept). This is the
    /// truncated modal model of an arbitrary mode set ([`crate::truncation`]).
    pub fn with_modes(
        frozen: &FrozenModes,
        spin_inertia_kg_m2: f64,
        bending: &[usize],
        torsion: &[usize],
    ) -> Result<Self, FeError> {
        let pick = |modes: &crate::frozen::RealModes,
                    tip: &[f64],
                    list: &[usize],
                    name: &'static str|
         -> Result<Picked, FeError> {
            let mut idx: Vec<usize> = (0..modes.rigid).collect();
            for &j in list {
                if j >= modes.eigenvalues.len() {
                    return Err(FeError::InvalidArgument {
                        name,
                        value: j as f64,
                        requirement: "an existing frozen mode index",
                    });
                }
                if !idx.contains(&j) {
                    idx.push(j);
                }
            }
            Ok((
                idx.iter().map(|&j| modes.eigenvalues[j]).collect(),
                idx.iter().map(|&j| tip[j]).collect(),
                idx,
            ))
        };
        let (bl, a, bi) = pick(&frozen.bending, &frozen.tip_slope, bending, "bending mode")?;
        let (tl, b, ti) = pick(&frozen.torsion, &frozen.tip_twist, torsion, "torsion mode")?;
        Ok(GyroscopicModalModel {
            bending_eigenvalues: bl,
            tip_slope: a,
            torsion_eigenvalues: tl,
            tip_twist: b,
            spin_inertia_kg_m2,
            rigid: frozen.bending.rigid + frozen.torsion.rigid,
            stations_m: frozen.stations_m.clone(),
            bending_shapes: frozen.bending_at_stations.select_columns(&bi),
            torsion_shapes: frozen.torsion_at_stations.select_columns(&ti),
        })
    }

    /// Number of natural frequencies of this model at nonzero spin (the nutation branch
    /// plus one per kept elastic mode): $n_b + n_t - 2$.
    pub fn frequency_count(&self) -> usize {
        (self.bending_eigenvalues.len() + self.torsion_eigenvalues.len()).saturating_sub(2)
    }

    fn sums(&self, omega: f64) -> (f64, f64) {
        let w2 = omega * omega;
        let pa = self
            .bending_eigenvalues
            .iter()
            .zip(&self.tip_slope)
            .map(|(l, a)| a * a / (l - w2))
            .sum();
        let pb = self
            .torsion_eigenvalues
            .iter()
            .zip(&self.tip_twist)
            .map(|(l, b)| b * b / (l - w2))
            .sum();
        (pa, pb)
    }

    /// $N(\omega)$: natural frequencies in $(0, \omega)$ at spin `spin_rad_s`, counting the
    /// 0 Hz mode 1 at zero spin.
    pub fn count(&self, spin_rad_s: f64, omega_rad_s: f64) -> usize {
        let w2 = omega_rad_s * omega_rad_s;
        let below = self
            .bending_eigenvalues
            .iter()
            .chain(&self.torsion_eigenvalues)
            .filter(|&&l| l < w2)
            .count();
        let h = self.spin_inertia_kg_m2 * spin_rad_s;
        let rigid = self.rigid;
        if h == 0.0 {
            // Uncoupled: the rigid modes sit at 0; mode 1 (0 Hz) is counted as below.
            return below + 1 - rigid;
        }
        let (pa, pb) = self.sums(omega_rad_s);
        let g = 1.0 / (omega_rad_s * h);
        let det = pa * pb - g * g;
        let neg_s = if det < 0.0 {
            1
        } else if pa + pb > 0.0 {
            2
        } else {
            0
        };
        // nu(H) = below + neg_s - 1; N = nu(H) - 2 (rigid = 3 for the translation and
        // the two rotations).
        (below + neg_s + 1).saturating_sub(rigid + 1)
    }

    /// The first `n` natural frequencies at `spin_rad_s` with their complex modes.
    pub fn modes(&self, spin_rad_s: f64, n: usize) -> Result<Vec<SpinningMode>, FeError> {
        if !spin_rad_s.is_finite() {
            return Err(FeError::InvalidArgument {
                name: "spin_rad_s",
                value: spin_rad_s,
                requirement: "finite",
            });
        }
        let h = self.spin_inertia_kg_m2 * spin_rad_s;
        // Bisection on the exact count, each root to 4 eps relative.
        let roots = gyrobeam_numerics::first_roots(|w| self.count(spin_rad_s, w), n, h == 0.0)
            .map_err(crate::integrate::from_numerics)?;
        Ok(roots
            .iter()
            .enumerate()
            .map(|(k, &w)| self.mode_at(k + 1, spin_rad_s, w))
            .collect())
    }

    fn mode_at(&self, index: usize, spin: f64, w: f64) -> SpinningMode {
        let h = self.spin_inertia_kg_m2 * spin;
        let nb = self.bending_eigenvalues.len();
        let nt = self.torsion_eigenvalues.len();
        let mut eta = vec![0.0; nb];
        let mut zeta = vec![0.0; nt];
        let whirl;
        if h == 0.0 || w <= 0.0 {
            // Uncoupled: a frozen mode (or the 0 Hz rigid rotation).
            whirl = Whirl::None;
            let w2 = w * w;
            let nearest = |ls: &[f64]| {
                ls.iter()
                    .enumerate()
                    .map(|(j, l)| (j, (l - w2).abs()))
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
            };
            if w <= 0.0 {
                eta[1] = 1.0;
            } else {
                let (jb, db) = nearest(&self.bending_eigenvalues);
                let (jt, dt) = nearest(&self.torsion_eigenvalues);
                if db <= dt {
                    eta[jb] = 1.0;
                } else {
                    zeta[jt] = 1.0;
                }
            }
        } else {
            let (pa, pb) = self.sums(w);
            let w2 = w * w;
            // c1 = 1, c2 = i w h P_a; eta = -D^{-1} U c: bending real, torsion imaginary.
            // With psi = Re(i_part e^{iwt}), the real torsion amplitude g = i * (i-part).
            let c2 = w * h * pa; // imaginary part of c2
            for j in 0..nb {
                eta[j] = -self.tip_slope[j] / (self.bending_eigenvalues[j] - w2);
            }
            for j in 0..nt {
                // zeta (complex) = -b_j i c2 / d_j; g = i * zeta = b_j c2 / d_j.
                zeta[j] = self.tip_twist[j] * c2 / (self.torsion_eigenvalues[j] - w2);
            }
            let _ = pb;
            let fp: f64 = eta.iter().zip(&self.tip_slope).map(|(e, a)| e * a).sum();
            let g: f64 = zeta.iter().zip(&self.tip_twist).map(|(z, b)| z * b).sum();
            // The tip moves by (psi(L), -u_1'(L)) = Re((-i g, -f') e^{iwt}) in (b_2, b_3).
            whirl = Whirl::from(gyrobeam_numerics::ellipse_sense(
                num_complex::Complex64::new(0.0, -g),
                num_complex::Complex64::new(-fp, 0.0),
            ));
        }
        // Unit modal mass: the frozen modes are mass-normalised, so q^T M q = |eta|^2 + |zeta|^2.
        let norm = (eta.iter().chain(&zeta).map(|x| x * x).sum::<f64>()).sqrt();
        if norm > 0.0 {
            eta.iter_mut()
                .chain(zeta.iter_mut())
                .for_each(|x| *x /= norm);
        }
        let dot = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(x, y)| x * y).sum::<f64>();
        let at_stations = |shapes: &nalgebra::DMatrix<f64>, c: &[f64]| -> Vec<f64> {
            (shapes * nalgebra::DVector::from_column_slice(c))
                .iter()
                .copied()
                .collect()
        };
        SpinningMode {
            tip_slope_rad: dot(&eta, &self.tip_slope),
            tip_twist_rad: dot(&zeta, &self.tip_twist),
            z_m: self.stations_m.clone(),
            bending_m: at_stations(&self.bending_shapes, &eta),
            torsion_rad: at_stations(&self.torsion_shapes, &zeta),
            index,
            omega_rad_s: w,
            frequency_hz: w / std::f64::consts::TAU,
            whirl,
            bending_coordinates: eta,
            torsion_coordinates: zeta,
        }
    }
}
