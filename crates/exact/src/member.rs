//! The exact dynamic stiffness of one uniform member, in local and global axes.
//!
//! # Local axes and degrees of freedom
//!
//! Local $x$ runs from end 1 to end 2, local $y$ is the section direction made orthogonal
//! to $x$, $z = x \times y$. The twelve local degrees of freedom are
//! $(u, v, w, \theta_x, \theta_y, \theta_z)$ at end 1, then at end 2; $EI_y$ resists the
//! deflection $v$ (bending about $z$, $\theta_z = v'$), $EI_z$ the deflection $w$
//! ($\theta_y = -w'$). End forces are those the joints apply to the member, positive along
//! the degrees of freedom.
//!
//! # The four wave families
//!
//! Axial ($EA$, $m$) and torsion ($GJ$, $I_P$): with $y = \omega L\sqrt{m/EA}$ (or
//! $\sqrt{I_P/GJ}$), $k = \frac{EA}{L}\begin{pmatrix} y\cot y & -y\csc y\\ -y\csc y & y\cot y
//! \end{pmatrix}$. Bending: with $x = \beta L$, $\beta^4 = m\omega^2/EI$, $c, s, ch, sh$ the
//! circular and hyperbolic functions of $x$ and $\delta = 1 - c\,ch$, on $(v_1, \theta_1,
//! v_2, \theta_2)$
//!
//! $$k = \frac{EI}{L^3}\begin{pmatrix} f_{11} & Lf_{12} & f_{13} & Lf_{14}\\ & L^2f_{22} &
//! -Lf_{14} & L^2 f_{24}\\ & & f_{11} & -Lf_{12}\\ \mathrm{sym} & & & L^2 f_{22}\end{pmatrix},$$
//! $f_{11} = x^3(s\,ch + c\,sh)/\delta$, $f_{12} = x^2 s\,sh/\delta$,
//! $f_{13} = -x^3(s + sh)/\delta$, $f_{14} = x^2(ch - c)/\delta$,
//! $f_{22} = x(s\,ch - c\,sh)/\delta$, $f_{24} = x(sh - s)/\delta$ (static limits 12, 6,
//! $-12$, 6, 4, 2). For $x \ge 2$ numerator and denominator are divided by $\cosh x$, which
//! leaves bounded combinations of $\sin$, $\cos$, $\tanh$ and $\operatorname{sech}$: no
//! overflow and no loss of digits for any $x$ (tested to $x = 600$). Below $x = 2$ (and
//! $y = 2$) every coefficient is the ratio of two series in $z = x^4$ ($z = y^2$).
//!
//! # Static and dynamic parts
//!
//! Each coefficient is split $f = f_0 + z\,g(z)$, so $k(\omega) = K_s + \omega^2\Delta(\omega)$
//! with $K_s$ the static stiffness and $\Delta$ ($\to -M$, the consistent mass, as
//! $\omega \to 0$) computed without cancellation. Rigid motions satisfy $K_s r = 0$
//! exactly, so the rigid-body blocks of the assembled matrix are formed from $\Delta$
//! alone ([`crate::dynamic`]).
//!
//! # Clamped-member count
//!
//! $J_0$ counts the natural frequencies of the member with both ends clamped below
//! $\omega$: axial and torsion $y_n = n\pi$, bending $\cos x\cosh x = 1$ (one root in each
//! $(n\pi, (n+1)\pi)$, $n \ge 1$). Each count is read from the sign of the same computed
//! denominator that enters $k$, so the count and the matrix can never disagree.

use std::sync::OnceLock;

use crate::blocks::{bend_basis, BendBlocks, RodBlocks, AUGMENT_BELOW};
use crate::series::{factorial, SeriesRatio};

/// Below this wavenumber ($x = \beta L$ or $y$) the coefficients are summed from series.
pub(crate) const SERIES_LIMIT: f64 = 2.0;

/// Uniform member properties (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Axial stiffness $EA$ \[N\].
    pub ea_n: f64,
    /// Bending stiffness against deflection along local $y$ [N m^2].
    pub ei_y_n_m2: f64,
    /// Bending stiffness against deflection along local $z$ [N m^2].
    pub ei_z_n_m2: f64,
    /// Torsional stiffness $GJ$ [N m^2].
    pub gj_n_m2: f64,
    /// Mass per length $m$ [kg/m].
    pub mass_per_length_kg_m: f64,
    /// Polar mass moment of inertia per length $I_P$ [kg m].
    pub polar_inertia_per_length_kg_m: f64,
}

struct Ratios {
    rod_cot: SeriesRatio,
    rod_csc: SeriesRatio,
    bend: [SeriesRatio; 6],
}

fn ratios() -> &'static Ratios {
    static R: OnceLock<Ratios> = OnceLock::new();
    R.get_or_init(|| {
        let sgn = |k: usize| if k % 2 == 0 { 1.0 } else { -1.0 };
        let m4 = |k: usize| (-4f64).powi(k as i32);
        let rod_den = move |k: usize| sgn(k) / factorial(2 * k + 1);
        let bend_den = move |k: usize| -m4(k + 1) / factorial(4 * k + 4);
        Ratios {
            rod_cot: SeriesRatio::new(move |k| sgn(k) / factorial(2 * k), rod_den),
            rod_csc: SeriesRatio::new(|k| if k == 0 { -1.0 } else { 0.0 }, rod_den),
            bend: [
                SeriesRatio::new(move |k| 2.0 * m4(k) / factorial(4 * k + 1), bend_den),
                SeriesRatio::new(move |k| 2.0 * m4(k) / factorial(4 * k + 2), bend_den),
                SeriesRatio::new(|k| -2.0 / factorial(4 * k + 1), bend_den),
                SeriesRatio::new(|k| 2.0 / factorial(4 * k + 2), bend_den),
                SeriesRatio::new(move |k| -m4(k + 1) / factorial(4 * k + 3), bend_den),
                SeriesRatio::new(|k| 2.0 / factorial(4 * k + 3), bend_den),
            ],
        }
    })
}

/// Series-region coefficients of one wave family: dynamic parts $g = (f - f_0)/z$ and the
/// smooth positive pole factor $d$ ($\sin y/y$ or $(1 - c\,ch)/(x^4 ch)$; no clamped
/// frequency lies below the series limit).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Family<const N: usize> {
    pub g: [f64; N],
    /// $\ln d$.
    pub ln_pole: f64,
}

/// Axial or torsion coefficients $(y\cot y, -y\csc y)$ at $0 \le y < 2$, from their series.
pub(crate) fn rod(y: f64) -> Family<2> {
    debug_assert!(y < SERIES_LIMIT);
    let r = ratios();
    let z = y * y;
    let (_, g11) = r.rod_cot.eval(z);
    let (_, g12) = r.rod_csc.eval(z);
    let sinc = if y > 0.0 { y.sin() / y } else { 1.0 };
    Family {
        g: [g11, g12],
        ln_pole: sinc.ln(),
    }
}

/// Bending coefficients $(f_{11}, f_{12}, f_{13}, f_{14}, f_{22}, f_{24})$ at $0 \le x < 2$,
/// from their series (static parts $f_0 = (12, 6, -12, 6, 4, 2)$, [`BENDING_STATIC`]).
pub(crate) fn bending(x: f64) -> Family<6> {
    debug_assert!(x < SERIES_LIMIT);
    let r = ratios();
    let z = x.powi(4);
    let mut g = [0.0; 6];
    for (gi, ri) in g.iter_mut().zip(r.bend.iter()) {
        *gi = ri.eval(z).1;
    }
    // (1 - c ch)/x^4 from its series, times sech x.
    let e = (-x).exp();
    let d = r.bend[0].den_at(z) * 2.0 * e / (1.0 + e * e);
    Family { g, ln_pole: d.ln() }
}

/// Static limits $f_0$ of the six bending coefficients.
pub(crate) const BENDING_STATIC: [f64; 6] = [12.0, 6.0, -12.0, 6.0, 4.0, 2.0];

/// The 4x4 bending pattern on $(v_1, \theta_1, v_2, \theta_2)$ from six coefficients, with the
/// length powers of the module docs (multiply by $EI/L^3$ or $mL$).
pub(crate) fn bending_pattern(f: &[f64; 6], l: f64) -> [[f64; 4]; 4] {
    let [f11, f12, f13, f14, f22, f24] = *f;
    let l2 = l * l;
    [
        [f11, l * f12, f13, l * f14],
        [l * f12, l2 * f22, -l * f14, l2 * f24],
        [f13, -l * f14, f11, -l * f12],
        [l * f14, l2 * f24, -l * f12, l2 * f22],
    ]
}

/// Local dofs of the two bending planes: (v, theta_z) and (w, theta_y), and the sign of each
/// dof relative to the pattern ($\theta_y = -w'$).
const BEND_Y: ([usize; 4], [f64; 4]) = ([1, 5, 7, 11], [1.0, 1.0, 1.0, 1.0]);
const BEND_Z: ([usize; 4], [f64; 4]) = ([2, 4, 8, 10], [1.0, -1.0, 1.0, -1.0]);

/// A 12x12 real matrix, row-major.
pub(crate) type Mat12 = [[f64; 12]; 12];

/// A member between two joints: geometry, section and its precomputed static stiffness.
#[derive(Debug, Clone)]
pub struct MemberStiffness {
    /// Length $L$ \[m\].
    pub length_m: f64,
    /// Rows: local $x$, $y$, $z$ in global axes.
    pub axes: [[f64; 3]; 3],
    /// Section properties.
    pub section: Section,
    /// Static stiffness in global axes.
    pub(crate) static_global: Mat12,
}

/// The dynamic parts of one member at one frequency, local axes.
#[derive(Debug, Clone)]
pub(crate) struct LocalParts {
    /// $\Delta$ of the blocks kept in end coordinates.
    pub dl: Mat12,
    /// Static parts of the blocks moved to extra coordinates (removed) and their regular
    /// parts $\alpha$ (added).
    pub extra: Mat12,
    /// Extra coordinates: column $c$ and diagonal $e$.
    pub aug: Vec<([f64; 12], f64)>,
    /// Clamped-member count.
    pub j0: usize,
    /// Smooth pole factor.
    pub ln_pole: f64,
}

/// Everything one frequency yields for one member.
#[derive(Debug, Clone)]
pub(crate) struct MemberSample {
    /// $\Delta(\omega)$ in global axes ($k = K_s + \omega^2\Delta + X - \dots$).
    pub delta_global: Mat12,
    /// $X$ in global axes, if any block is in an extra coordinate.
    pub extra_global: Option<Mat12>,
    /// Extra coordinates in global axes.
    pub aug_global: Vec<([f64; 12], f64)>,
    /// Clamped-member count $J_0$.
    pub j0: usize,
    /// $\sum \ln|d|$ over the four families.
    pub ln_pole: f64,
}

impl MemberStiffness {
    /// Prepares a member of length `length_m` with local axes `axes` (rows x, y, z).
    pub fn new(length_m: f64, axes: [[f64; 3]; 3], section: Section) -> Self {
        let mut m = MemberStiffness {
            length_m,
            axes,
            section,
            static_global: [[0.0; 12]; 12],
        };
        m.static_global = m.to_global(&m.static_local());
        m
    }

    /// Wavenumbers (axial $y$, torsion $y$, bending $x$ in the $y$ and $z$ planes) at $\omega$.
    pub fn wavenumbers(&self, omega_rad_s: f64) -> [f64; 4] {
        let s = &self.section;
        let l = self.length_m;
        let w = omega_rad_s.abs();
        let m = s.mass_per_length_kg_m;
        [
            w * l * (m / s.ea_n).sqrt(),
            w * l * (s.polar_inertia_per_length_kg_m / s.gj_n_m2).sqrt(),
            l * w.sqrt() * (m / s.ei_y_n_m2).powf(0.25),
            l * w.sqrt() * (m / s.ei_z_n_m2).powf(0.25),
        ]
    }

    /// Static stiffness (local axes).
    pub(crate) fn static_local_matrix(&self) -> Mat12 {
        self.static_local()
    }

    /// Static stiffness (local axes), from the static limits of every family.
    fn static_local(&self) -> Mat12 {
        let s = &self.section;
        let l = self.length_m;
        let mut ks = [[0.0; 12]; 12];
        for (dofs, stiff) in [([0usize, 6usize], s.ea_n / l), ([3, 9], s.gj_n_m2 / l)] {
            ks[dofs[0]][dofs[0]] = stiff;
            ks[dofs[1]][dofs[1]] = stiff;
            ks[dofs[0]][dofs[1]] = -stiff;
            ks[dofs[1]][dofs[0]] = -stiff;
        }
        let p0 = bending_pattern(&BENDING_STATIC, l);
        for ((dofs, sign), ei) in [(BEND_Y, s.ei_y_n_m2), (BEND_Z, s.ei_z_n_m2)] {
            let stiff = ei / (l * l * l);
            for a in 0..4 {
                for b in 0..4 {
                    ks[dofs[a]][dofs[b]] = sign[a] * sign[b] * stiff * p0[a][b];
                }
            }
        }
        ks
    }

    /// The dynamic parts at $\omega$ in local axes: $k = K_s + \omega^2\Delta + X -
    /// \sum_k c_kc_k^T/e_k$ with the extra coordinates $(c_k, e_k)$ of [`crate::blocks`].
    pub(crate) fn local_parts(&self, omega_rad_s: f64) -> LocalParts {
        let s = &self.section;
        let l = self.length_m;
        let m = s.mass_per_length_kg_m;
        let [ya, yt, xy, xz] = self.wavenumbers(omega_rad_s);
        let mut out = LocalParts {
            dl: [[0.0; 12]; 12],
            extra: [[0.0; 12]; 12],
            aug: Vec::new(),
            j0: 0,
            ln_pole: 0.0,
        };
        let add = |mat: &mut Mat12, scale: f64, a: &[f64; 12], b: &[f64; 12]| {
            for i in 0..12 {
                if a[i] == 0.0 {
                    continue;
                }
                for j in 0..12 {
                    mat[i][j] += scale * a[i] * b[j];
                }
            }
        };
        for (dofs, y, stiff, inertia) in [
            ([0usize, 6usize], ya, s.ea_n / l, m * l),
            (
                [3, 9],
                yt,
                s.gj_n_m2 / l,
                s.polar_inertia_per_length_kg_m * l,
            ),
        ] {
            if y < SERIES_LIMIT {
                let fam = rod(y);
                out.ln_pole += fam.ln_pole;
                for a in 0..2 {
                    for b in 0..2 {
                        out.dl[dofs[a]][dofs[b]] = inertia * fam.g[usize::from(a != b)];
                    }
                }
                continue;
            }
            let rb = RodBlocks::new(y);
            out.j0 += rb.j0;
            out.ln_pole += rb.ln_pole;
            for b in 0..2 {
                let e2 = RodBlocks::basis(b);
                let mut e = [0.0; 12];
                e[dofs[0]] = e2[0];
                e[dofs[1]] = e2[1];
                if rb.sigma[b].abs() < AUGMENT_BELOW {
                    add(&mut out.extra, -stiff * rb.p0[b], &e, &e);
                    let col = e.map(|v| stiff * v);
                    out.aug.push((col, stiff * rb.pole_diagonal(b, y)));
                } else {
                    add(
                        &mut out.dl,
                        inertia * (rb.p[b] - rb.p0[b]) / (y * y),
                        &e,
                        &e,
                    );
                }
            }
        }
        for ((dofs, sign), x, ei) in [(BEND_Y, xy, s.ei_y_n_m2), (BEND_Z, xz, s.ei_z_n_m2)] {
            if x < SERIES_LIMIT {
                let fam = bending(x);
                out.ln_pole += fam.ln_pole;
                let pg = bending_pattern(&fam.g, l);
                for a in 0..4 {
                    for b in 0..4 {
                        out.dl[dofs[a]][dofs[b]] = sign[a] * sign[b] * m * l * pg[a][b];
                    }
                }
                continue;
            }
            let bb = BendBlocks::new(x);
            out.j0 += bb.j0;
            out.ln_pole += bb.ln_pole;
            let stiff = ei / (l * l * l);
            let scale = [1.0, l, 1.0, l];
            for blk in 0..2 {
                let basis = bend_basis(blk);
                let p: [[f64; 12]; 2] = std::array::from_fn(|i| {
                    let mut v = [0.0; 12];
                    for a in 0..4 {
                        v[dofs[a]] = sign[a] * scale[a] * basis[i][a];
                    }
                    v
                });
                let [fa, fb, fc] = bb.f[blk];
                let [a0, b0, c0] = bb.f0[blk];
                if bb.sigma[blk].abs() < AUGMENT_BELOW {
                    add(&mut out.extra, -stiff * a0, &p[0], &p[0]);
                    add(&mut out.extra, -stiff * b0, &p[0], &p[1]);
                    add(&mut out.extra, -stiff * b0, &p[1], &p[0]);
                    add(&mut out.extra, -stiff * c0, &p[1], &p[1]);
                    let (gamma, alpha, dinv) = bb.pole_split(blk, x);
                    add(&mut out.extra, stiff * alpha, &p[0], &p[0]);
                    let col: [f64; 12] =
                        std::array::from_fn(|i| stiff * (p[1][i] + gamma * p[0][i]));
                    out.aug.push((col, stiff * dinv));
                } else {
                    let x4 = x.powi(4);
                    let ml = m * l;
                    add(&mut out.dl, ml * (fa - a0) / x4, &p[0], &p[0]);
                    add(&mut out.dl, ml * (fb - b0) / x4, &p[0], &p[1]);
                    add(&mut out.dl, ml * (fb - b0) / x4, &p[1], &p[0]);
                    add(&mut out.dl, ml * (fc - c0) / x4, &p[1], &p[1]);
                }
            }
        }
        out
    }

    /// The full local dynamic stiffness $k(\omega)$ (local axes), formed directly (for
    /// checks; the assembly never forms it near a pole).
    pub fn local_dynamic_stiffness(&self, omega_rad_s: f64) -> [[f64; 12]; 12] {
        let parts = self.local_parts(omega_rad_s);
        let ks = self.static_local();
        let w2 = omega_rad_s * omega_rad_s;
        let mut k = ks;
        for i in 0..12 {
            for j in 0..12 {
                k[i][j] += w2 * parts.dl[i][j] + parts.extra[i][j];
            }
        }
        for (c, e) in &parts.aug {
            for i in 0..12 {
                for j in 0..12 {
                    k[i][j] -= c[i] * c[j] / e;
                }
            }
        }
        k
    }

    /// Clamped-clamped count $J_0(\omega)$ of this member.
    pub fn clamped_count(&self, omega_rad_s: f64) -> usize {
        self.local_parts(omega_rad_s).j0
    }

    /// The dynamic parts in global axes.
    pub(crate) fn sample(&self, omega_rad_s: f64) -> MemberSample {
        let parts = self.local_parts(omega_rad_s);
        let has_extra = !parts.aug.is_empty();
        MemberSample {
            delta_global: self.to_global(&parts.dl),
            extra_global: if has_extra {
                Some(self.to_global(&parts.extra))
            } else {
                None
            },
            aug_global: parts
                .aug
                .iter()
                .map(|(c, e)| (self.vector_to_global(c), *e))
                .collect(),
            j0: parts.j0,
            ln_pole: parts.ln_pole,
        }
    }

    /// $T^T c$ for a local 12-vector.
    pub(crate) fn vector_to_global(&self, c: &[f64; 12]) -> [f64; 12] {
        let lam = &self.axes;
        let mut out = [0.0; 12];
        for blk in 0..4 {
            for r in 0..3 {
                let mut acc = 0.0;
                for k2 in 0..3 {
                    acc += lam[k2][r] * c[3 * blk + k2];
                }
                out[3 * blk + r] = acc;
            }
        }
        out
    }

    /// $T^T k T$ with $T = \mathrm{diag}(\Lambda, \Lambda, \Lambda, \Lambda)$, $\Lambda$ the axes.
    pub(crate) fn to_global(&self, k: &Mat12) -> Mat12 {
        let lam = &self.axes;
        let mut out = [[0.0; 12]; 12];
        for bi in 0..4 {
            for bj in 0..4 {
                // block = Lambda^T K_ij Lambda
                let mut tmp = [[0.0; 3]; 3];
                for r in 0..3 {
                    for c in 0..3 {
                        let mut acc = 0.0;
                        for k2 in 0..3 {
                            acc += k[3 * bi + r][3 * bj + k2] * lam[k2][c];
                        }
                        tmp[r][c] = acc;
                    }
                }
                for r in 0..3 {
                    for c in 0..3 {
                        let mut acc = 0.0;
                        for k2 in 0..3 {
                            acc += lam[k2][r] * tmp[k2][c];
                        }
                        out[3 * bi + r][3 * bj + c] = acc;
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix4;

    /// Bending stiffness of a unit member ($L = EI = 1$) at $x = \beta$ from the general
    /// solution in the well-conditioned basis $\cos\beta\xi$, $\sin\beta\xi$,
    /// $e^{-\beta\xi}$, $e^{-\beta(1-\xi)}$ (an independent second method).
    fn bvp_bending(x: f64) -> Matrix4<f64> {
        let b = x;
        // value, slope, 2nd, 3rd derivative of each basis function at 0 and 1.
        let at = |xi: f64| -> [[f64; 4]; 4] {
            let (s, c) = (b * xi).sin_cos();
            let e0 = (-b * xi).exp();
            let e1 = (-b * (1.0 - xi)).exp();
            [
                [c, s, e0, e1],
                [-b * s, b * c, -b * e0, b * e1],
                [-b * b * c, -b * b * s, b * b * e0, b * b * e1],
                [
                    b.powi(3) * s,
                    -b.powi(3) * c,
                    -b.powi(3) * e0,
                    b.powi(3) * e1,
                ],
            ]
        };
        let (p0, p1) = (at(0.0), at(1.0));
        let cmat = Matrix4::from_fn(|i, j| match i {
            0 => p0[0][j],
            1 => p0[1][j],
            2 => p1[0][j],
            _ => p1[1][j],
        });
        let fmat = Matrix4::from_fn(|i, j| match i {
            0 => p0[3][j],
            1 => -p0[2][j],
            2 => -p1[3][j],
            _ => p1[2][j],
        });
        fmat * cmat.try_inverse().unwrap()
    }

    fn pattern_at(x: f64) -> [[f64; 4]; 4] {
        let fam = bending(x);
        let z = x.powi(4);
        let mut f = [0.0; 6];
        for i in 0..6 {
            f[i] = BENDING_STATIC[i] + z * fam.g[i];
        }
        bending_pattern(&f, 1.0)
    }

    #[test]
    fn series_bending_matches_the_general_solution() {
        for x in [0.3, 0.7, 1.3, 1.7, 1.999] {
            let k = pattern_at(x);
            let r = bvp_bending(x);
            let scale = r.abs().max();
            for i in 0..4 {
                for j in 0..4 {
                    let err = (k[i][j] - r[(i, j)]).abs() / scale;
                    // The second method solves a 4x4 system (condition ~ x^3 at low x).
                    assert!(
                        err < 1e-11,
                        "x = {x}, ({i},{j}): {} vs {}",
                        k[i][j],
                        r[(i, j)]
                    );
                }
            }
        }
    }

    #[test]
    fn block_form_with_extra_coordinates_matches_the_general_solution() {
        let section = Section {
            ea_n: 1.0,
            ei_y_n_m2: 1.0,
            ei_z_n_m2: 1.0,
            gj_n_m2: 1.0,
            mass_per_length_kg_m: 1.0,
            polar_inertia_per_length_kg_m: 1.0,
        };
        let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let member = MemberStiffness::new(1.0, axes, section);
        // x = sqrt(w) for L = EI = m = 1; includes x near both kinds of pole (extra
        // coordinates in use) but not on them.
        for x in [
            1.5, 1.999, 2.001, 2.5, 4.6, 4.9, 7.7, 8.0, 30.0, 200.0, 600.0,
        ] {
            let k = member.local_dynamic_stiffness(x * x);
            let r = bvp_bending(x);
            let scale = r.abs().max();
            let dofs = [1, 5, 7, 11];
            for i in 0..4 {
                for j in 0..4 {
                    let err = (k[dofs[i]][dofs[j]] - r[(i, j)]).abs() / scale;
                    assert!(
                        err < 1e-11,
                        "x = {x} ({i},{j}): {} vs {}",
                        k[dofs[i]][dofs[j]],
                        r[(i, j)]
                    );
                }
            }
            // Torsion/axial: y = x^2 here; the rod in closed form.
            let y = x * x;
            let k11 = y / y.tan();
            let err = (k[0][0] - k11).abs() / (1.0 + k11.abs() + (y / y.sin()).abs());
            assert!(err < 1e-12, "rod at y = {y}: {} vs {k11}", k[0][0]);
        }
    }

    #[test]
    fn dynamic_parts_tend_to_minus_the_consistent_mass() {
        // Consistent mass of the Hermite element mL/420 [156, 22L, 54, -13L; ., 4L^2, 13L,
        // -3L^2; ...] and of the linear rod mL/6 [2, 1; 1, 2] (Przemieniecki 1968).
        let fam = bending(1e-3);
        let expect = [-156.0, -22.0, -54.0, 13.0, -4.0, 3.0].map(|v| v / 420.0);
        for i in 0..6 {
            assert!((fam.g[i] - expect[i]).abs() < 1e-12, "{i}: {}", fam.g[i]);
        }
        let rod_f = rod(1e-7);

        assert!((rod_f.g[0] + 1.0 / 3.0).abs() < 1e-12);
        assert!((rod_f.g[1] + 1.0 / 6.0).abs() < 1e-12);
    }
}
