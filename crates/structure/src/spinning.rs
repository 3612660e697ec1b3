//! The spinning problem with the rigid motions deflated exactly.
//!
//! # Reduced coordinates
//! $q = R\rho + \Phi\eta$ with $R$ the M-orthonormal rigid motions ($KR = 0$) and $\Phi$
//! the unit-modal-mass frozen modes ($\Phi^T K\Phi = \Lambda$, $\Phi^T M R = 0$). With
//! $G = \sum_r\Omega_r G_r$ reduced to $G_{RR}, G_{Re}, G_{ee}$ ($G_{eR} = -G_{Re}^T$) and
//! rigid rates $u = \rho'$, the state $s = (u, \Lambda^{1/2}\eta, \eta')$ obeys $s' = As$,
//!
//! $$A = \begin{pmatrix} -G_{RR} & 0 & -G_{Re} \\ 0 & 0 & \Lambda^{1/2} \\ -G_{eR} & -\Lambda^{1/2} & -G_{ee}\end{pmatrix},$$
//!
//! real and skew-symmetric, so $-iA$ is Hermitian and its eigenvalues $\pm w$ are the
//! natural frequencies. $As = 0$ forces $\eta' = 0$ (second row), $G_{RR}u = 0$ (first) and
//! $\Lambda^{1/2}\eta = -\Lambda^{-1/2}G_{eR}u$ (third): the null space is exactly
//! $\{(u, -\Lambda^{-1/2}G_{eR}u, 0) : G_{RR}u = 0\}$. It is removed by a Householder
//! reflector (the range of a skew matrix is the orthogonal complement of its null space,
//! hence invariant), leaving $k + 2n - \mathrm{null}(G_{RR})$ nonzero eigenvalues in
//! $\pm$ pairs: the listed frequencies are the upper half, $n + \mathrm{rank}(G_{RR})/2$
//! of them, taken by position, never by a cutoff.
//!
//! Whether $G_{RR}$ vanishes is decided geometrically: its null space is taken from the
//! small matrix $G_{RR}$ itself with the tolerance $10^{-10}\sum_r|\Omega_r|\,\|G_{RR,r}\|$
//! (for the three rotations $G_{RR} = -\[h\]_\times$ in the M-orthonormal basis, with
//! $h = \sum I_S\Omega a$: zero total rigid-body angular momentum means cancelling
//! wheels). Translations give zero rows ($G t = 0$) and drop out. At $G_{RR} = 0$ the
//! listing rule adds $\lfloor k_{rot}/2\rfloor$ modes at 0 Hz (the zero-momentum limit of
//! the nutation branch).
//!
//! # Root count
//! $Q(w) = K - w^2M + iwG$ in the reduced coordinates is Hermitian. At an eigenvalue
//! crossing zero, $v^HQv = 0$ gives $d\mu/dw = v^H(-2wM + iG)v = -(w^2 v^HMv + v^HKv)/w < 0$,
//! so every eigenvalue of $Q$ crosses zero downwards and the number of natural frequencies
//! in $(0, w)$ is $N(w) = \mathrm{neg}\,Q(w) - N_0$. With the elastic block
//! $E = \Lambda - w^2 + iwG_{ee}$ and the Schur complement onto the rigid block
//! $S/w = iG_{RR} - w(1 - G_{Re}E^{-1}G_{eR})$ (Haynsworth: inertia adds),
//! $\mathrm{neg}\,Q = \mathrm{neg}\,E + \mathrm{neg}(S/w)$; as $w \to 0^+$, $E$ is positive
//! definite and $S/w \to iG_{RR}$, except on the null space of $G_{RR}$ where
//! $-w(1 + G_{Re}\Lambda^{-1}G_{Re}^T) < 0$: hence $N_0 = \mathrm{neg}(iG_{RR}) + \mathrm{null}(iG_{RR})$.
//! Working with $S/w$ keeps the count exact for nutation roots of $10^{-9}$ rad/s, where an
//! eigenvalue of $A$ carries an absolute error $\varepsilon\|A\|$: such roots are polished
//! by bisection on $N(w)$.

use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

use crate::frozen::FrozenModes;
use crate::rigid::RigidModes;
use crate::AssembledSystem;

/// The reduced gyroscopic system: rigid rates plus frozen elastic modes.
#[derive(Debug, Clone)]
pub struct ReducedSystem {
    /// Number of rigid motions $k$.
    pub rigid: usize,
    /// How many rigid motions move rotations or gimbals ($k_{rot}$).
    pub rigid_rotational: usize,
    /// Frozen eigenvalues $\Lambda$ [rad^2/s^2].
    pub eigenvalues: Vec<f64>,
    /// $[R\ \Phi]$: the full coordinates of the reduced ones.
    pub basis: DMatrix<f64>,
    /// $[R\ \Phi]^T G_r [R\ \Phi]$ per unit speed of each spinning part.
    pub gyroscopic: Vec<DMatrix<f64>>,
}

/// The natural frequencies at one set of spins with their shapes.
#[derive(Debug, Clone)]
pub struct SpinSpectrum {
    /// Listed frequencies $w$ [rad/s], ascending (0 Hz entries first when listed).
    pub omega_rad_s: Vec<f64>,
    /// Complex amplitude of each mode in the reduced coordinates $(\rho, \eta)$, motion
    /// $\mathrm{Re}(x e^{iwt})$. For 0 Hz entries: a rigid rotation.
    pub shapes: Vec<DVector<Complex64>>,
    /// Unit state vector $s$ of each mode (for shape correlation across speeds).
    pub states: Vec<DVector<Complex64>>,
    /// Number of 0 Hz entries at the front.
    pub zero_listed: usize,
}

impl ReducedSystem {
    /// Reduces `sys` on its rigid motions and frozen modes.
    pub fn new(sys: &AssembledSystem, rigid: &RigidModes, frozen: &FrozenModes) -> Self {
        let n = sys.dim();
        let k = rigid.count();
        let ne = frozen.count();
        let mut basis = DMatrix::zeros(n, k + ne);
        basis.columns_mut(0, k).copy_from(&rigid.vectors);
        basis.columns_mut(k, ne).copy_from(&frozen.vectors);
        let gyroscopic = sys
            .gyroscopic
            .iter()
            .map(|g| {
                let mut out = DMatrix::zeros(k + ne, k + ne);
                for (r, c, v) in g.triplets() {
                    let br = basis.row(r).transpose();
                    let bc = basis.row(c);
                    out += br * bc * v;
                }
                (&out - out.transpose()) * 0.5
            })
            .collect();
        ReducedSystem {
            rigid: k,
            rigid_rotational: rigid.rotational,
            eigenvalues: frozen.eigenvalues.clone(),
            basis,
            gyroscopic,
        }
    }

    /// Number of elastic modes $n$.
    pub fn elastic(&self) -> usize {
        self.eigenvalues.len()
    }

    /// $G$ reduced at these spins.
    pub fn gyroscopic_at(&self, spins_rad_s: &[f64]) -> DMatrix<f64> {
        let d = self.rigid + self.elastic();
        let mut g = DMatrix::zeros(d, d);
        for (gr, &w) in self.gyroscopic.iter().zip(spins_rad_s) {
            if w != 0.0 {
                g += gr * w;
            }
        }
        g
    }

    /// Orthonormal basis of the null space of $G_{RR}$, decided geometrically.
    pub fn rigid_null_space(&self, spins_rad_s: &[f64]) -> DMatrix<f64> {
        let k = self.rigid;
        if k == 0 {
            return DMatrix::zeros(0, 0);
        }
        let g = self.gyroscopic_at(spins_rad_s);
        let grr = g.view((0, 0), (k, k)).into_owned();
        let scale: f64 = self
            .gyroscopic
            .iter()
            .zip(spins_rad_s)
            .map(|(gr, &w)| w.abs() * gr.view((0, 0), (k, k)).norm())
            .sum();
        let tol = 1e-10 * scale;
        // Singular values (accurate to eps |G_RR|), not eigenvalues of G^T G (which would
        // square the rounding).
        let svd = grr.svd(false, true);
        let vt = svd.v_t.expect("requested");
        let keep: Vec<usize> = (0..k).filter(|&i| svd.singular_values[i] <= tol).collect();
        DMatrix::from_fn(k, keep.len(), |r, c| vt[(keep[c], r)])
    }

    /// The skew state matrix $A$ (module docs) at these spins.
    pub fn state_matrix(&self, spins_rad_s: &[f64]) -> DMatrix<f64> {
        let (k, n) = (self.rigid, self.elastic());
        let g = self.gyroscopic_at(spins_rad_s);
        let dim = k + 2 * n;
        let mut a = DMatrix::zeros(dim, dim);
        a.view_mut((0, 0), (k, k))
            .copy_from(&(-g.view((0, 0), (k, k))));
        a.view_mut((0, k + n), (k, n))
            .copy_from(&(-g.view((0, k), (k, n))));
        a.view_mut((k + n, 0), (n, k))
            .copy_from(&(-g.view((k, 0), (n, k))));
        a.view_mut((k + n, k + n), (n, n))
            .copy_from(&(-g.view((k, k), (n, n))));
        for i in 0..n {
            let s = self.eigenvalues[i].sqrt();
            a[(k + i, k + n + i)] = s;
            a[(k + n + i, k + i)] = -s;
        }
        a
    }

    /// All listed natural frequencies and their shapes at these spins (one per spinning
    /// part, in the order of [`crate::StructureModel::spinner_names`]).
    pub fn spectrum(&self, spins_rad_s: &[f64]) -> SpinSpectrum {
        self.spectrum_first(spins_rad_s, usize::MAX)
    }

    /// [`ReducedSystem::spectrum`] limited to the lowest `count` positive frequencies (the
    /// 0 Hz entries of the listing rule come in addition).
    pub fn spectrum_first(&self, spins_rad_s: &[f64], count: usize) -> SpinSpectrum {
        let (k, n) = (self.rigid, self.elastic());
        let u0 = self.rigid_null_space(spins_rad_s);
        let m0 = u0.ncols();
        let g = self.gyroscopic_at(spins_rad_s);
        let a = self.state_matrix(spins_rad_s);
        let dim = k + 2 * n;
        // Null vectors of A: (u, -Lambda^{-1/2} G_eR u, 0).
        let mut z = DMatrix::zeros(dim, m0);
        z.view_mut((0, 0), (k, m0)).copy_from(&u0);
        let ger_u = g.view((k, 0), (n, k)) * &u0;
        for i in 0..n {
            let s = self.eigenvalues[i].sqrt();
            for c in 0..m0 {
                z[(k + i, c)] = -ger_u[(i, c)] / s;
            }
        }
        let (refl, ad) = crate::skew::deflate(&a, &z);
        let (values, vectors) = crate::skew::lowest_positive(&ad, count);
        let norm_a = a.norm();
        let mut omega = Vec::new();
        let mut shapes = Vec::new();
        let mut states = Vec::new();
        // G_RR = 0 (zero total rigid-body angular momentum): the listing rule's 0 Hz modes.
        let zero_listed = if k > 0 && m0 == k {
            self.rigid_rotational / 2
        } else {
            0
        };
        for i in 0..zero_listed {
            // A rigid rotation of the null space (beyond the translations).
            let col = DVector::from_fn(k, |r, _| if r == k - 1 - i { 1.0 } else { 0.0 });
            let mut x = DVector::zeros(k + n);
            x.rows_mut(0, k)
                .copy_from(&col.map(|v| Complex64::new(v, 0.0)));
            omega.push(0.0);
            shapes.push(x);
            let mut s = DVector::zeros(dim);
            s.rows_mut(0, k)
                .copy_from(&col.map(|v| Complex64::new(v, 0.0)));
            states.push(s);
        }
        for (mut w, sd) in values.into_iter().zip(vectors) {
            let mut s = DVector::zeros(dim);
            s.rows_mut(m0, dim - m0).copy_from(&sd);
            refl.apply(&mut s);
            if w < 1e-8 * norm_a {
                w = self.polish(spins_rad_s, w, omega.len() - zero_listed + 1, norm_a);
            }
            // Displacement amplitude: rho = u / (i w), eta = Lambda^{-1/2} y.
            let mut x = DVector::zeros(k + n);
            let iw = Complex64::new(0.0, w);
            for r in 0..k {
                x[r] = s[r] / iw;
            }
            for e in 0..n {
                x[k + e] = s[k + e] / self.eigenvalues[e].sqrt();
            }
            if w >= 1e-8 * norm_a {
                w = self.rayleigh_functional(&g, &x, w, norm_a);
            }
            omega.push(w);
            shapes.push(x);
            states.push(s);
        }
        // The refined values of a (near-)degenerate group may swap by a rounding: ascending.
        let found: Vec<_> = omega
            .drain(zero_listed..)
            .zip(shapes.drain(zero_listed..))
            .zip(states.drain(zero_listed..))
            .collect();
        let mut found = found;
        found.sort_by(|a, b| a.0 .0.total_cmp(&b.0 .0));
        for ((w, x), s) in found {
            omega.push(w);
            shapes.push(x);
            states.push(s);
        }
        SpinSpectrum {
            omega_rad_s: omega,
            shapes,
            states,
            zero_listed,
        }
    }

    /// The Rayleigh functional of the reduced shape $x$: the positive root of
    /// $x^H(\Lambda - w^2 + iwG)x = 0$ (reduced $M = 1$, $K = \mathrm{diag}(0, \Lambda)$),
    /// $w = (g + \sqrt{g^2 + 4mk})/(2m)$ with $m = x^Hx$, $k = \sum_e\lambda_e|\eta_e|^2$,
    /// $g = x^H(iG)x$. It is stationary at an eigenvector, so its error is quadratic in the
    /// shape's, where the skew solver's eigenvalue carries the absolute error
    /// $\varepsilon\|A\|$ of its tridiagonal reduction: $\|A\| \ge \sqrt{\lambda_{max}}$,
    /// and a locked servo or a light member puts $\lambda_{max}$ twenty decades above
    /// $\lambda_1$ (it split the degenerate pair of an axisymmetric rotor by 6e-11). The
    /// root `w` of the solver is kept if the functional moves it by more than
    /// $10^{-8}\|A\|$ (far outside that error: the shape is not an eigenvector's).
    fn rayleigh_functional(
        &self,
        g: &DMatrix<f64>,
        x: &DVector<Complex64>,
        w: f64,
        norm_a: f64,
    ) -> f64 {
        let k = self.rigid;
        let m = x.norm_squared();
        let stiff: f64 = (0..self.elastic())
            .map(|e| self.eigenvalues[e] * x[k + e].norm_sqr())
            .sum();
        let gx = g.map(|v| Complex64::new(v, 0.0)) * x;
        // x^H (iG) x = i x^H G x, real as G is skew.
        let gyro = -x.dotc(&gx).im;
        let refined = (gyro + (gyro * gyro + 4.0 * m * stiff).sqrt()) / (2.0 * m);
        if refined.is_finite() && (refined - w).abs() <= 1e-8 * norm_a {
            refined
        } else {
            w
        }
    }

    /// $N_0 = \mathrm{neg}(iG_{RR}) + \mathrm{null}(iG_{RR})$.
    fn count_at_zero(&self, spins_rad_s: &[f64]) -> usize {
        let k = self.rigid;
        if k == 0 {
            return 0;
        }
        let null = self.rigid_null_space(spins_rad_s).ncols();
        let rank = k - null;
        null + rank / 2
    }

    /// The number of natural frequencies in $(0, w)$ (module docs), from the inertia of
    /// the Hermitian $Q(w)$, independent of the eigen-solution.
    ///
    /// With $T = \mathrm{diag}(I/(iw), I)$, $T^HQT$ is the Hermitian
    /// $W = \begin{pmatrix} E & G_{eR} \\ G_{eR}^T & iG_{RR}/w - I\end{pmatrix}$ (elastic
    /// block first), so $\mathrm{neg}\,Q = \mathrm{neg}\,W$ (Sylvester) for every $w > 0$;
    /// eliminating $E$ first leaves the Schur complement $(S/w)/w$ (Haynsworth), so the
    /// count is taken from one Bunch-Kaufman factorisation of $W$.
    pub fn count_below(&self, spins_rad_s: &[f64], w: f64) -> usize {
        let (k, n) = (self.rigid, self.elastic());
        let g = self.gyroscopic_at(spins_rad_s);
        let mut h = crate::inertia::Hermitian::zeros(n + k);
        for c in 0..n {
            h.set(c, c, Complex64::new(self.eigenvalues[c] - w * w, 0.0));
            for r in c + 1..n {
                h.set(r, c, Complex64::new(0.0, w * g[(k + r, k + c)]));
            }
            for i in 0..k {
                h.set(n + i, c, Complex64::new(g[(k + c, i)], 0.0));
            }
        }
        for c in 0..k {
            h.set(n + c, n + c, Complex64::new(-1.0, 0.0));
            for r in c + 1..k {
                h.set(n + r, n + c, Complex64::new(0.0, g[(r, c)] / w));
            }
        }
        let neg = h.negative_count(n);
        neg - self.count_at_zero(spins_rad_s).min(neg)
    }

    /// Polishes a tiny root (listed as number `index` among the positive ones) by
    /// bisection on the count: the smallest $w$ with $N(w^+) \ge$ `index`.
    fn polish(&self, spins: &[f64], w: f64, index: usize, norm_a: f64) -> f64 {
        let slack = 1e3 * f64::EPSILON * norm_a;
        let mut hi = w.abs() + slack;
        let mut lo = (w.abs() - slack).max(hi * 1e-12);
        if self.count_below(spins, lo) >= index || self.count_below(spins, hi) < index {
            return w.abs();
        }
        for _ in 0..200 {
            let mid = (lo * hi).sqrt();
            if self.count_below(spins, mid) >= index {
                hi = mid;
            } else {
                lo = mid;
            }
            if hi - lo <= 4.0 * f64::EPSILON * hi {
                break;
            }
        }
        0.5 * (lo + hi)
    }
}
