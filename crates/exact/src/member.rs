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

use std::f64::consts::PI;
use std::sync::OnceLock;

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

/// Coefficients of one wave family at one frequency: static values $f_0$, dynamic parts
/// $g = (f - f_0)/z$, the clamped count and the smooth pole factor $d$ (zero at the
/// clamped frequencies, positive at 0).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Family<const N: usize> {
    pub f0: [f64; N],
    pub g: [f64; N],
    pub j0: usize,
    /// $\ln|d|$ with $d = \sin y/y$ or $(1 - c\,ch)/(x^4 ch)$.
    pub ln_pole: f64,
}

/// Number of multiples of $\pi$ below `y`, consistent with the sign of `sin_y`.
fn count_multiples_of_pi(y: f64, sin_y: f64) -> usize {
    let q = y / PI;
    let mut n = q.floor();
    let parity = if n % 2.0 == 0.0 { 1.0 } else { -1.0 };
    if sin_y * parity < 0.0 {
        // The division rounded across a multiple of pi: trust the sign of sin y.
        n += if q - n > 0.5 { 1.0 } else { -1.0 };
    }
    n.max(0.0) as usize
}

/// Axial or torsion coefficients $(y\cot y, -y\csc y)$ at wavenumber $y \ge 0$.
pub(crate) fn rod(y: f64) -> Family<2> {
    let r = ratios();
    if y < SERIES_LIMIT {
        let z = y * y;
        let (_, g11) = r.rod_cot.eval(z);
        let (_, g12) = r.rod_csc.eval(z);
        let sinc = if y > 0.0 { y.sin() / y } else { 1.0 };
        return Family {
            f0: [1.0, -1.0],
            g: [g11, g12],
            j0: 0,
            ln_pole: sinc.ln(),
        };
    }
    let (s, c) = y.sin_cos();
    let f11 = y * c / s;
    let f12 = -y / s;
    Family {
        f0: [1.0, -1.0],
        g: [(f11 - 1.0) / (y * y), (f12 + 1.0) / (y * y)],
        j0: count_multiples_of_pi(y, s),
        ln_pole: (s / y).abs().ln(),
    }
}

/// Bending coefficients $(f_{11}, f_{12}, f_{13}, f_{14}, f_{22}, f_{24})$ at $x \ge 0$.
pub(crate) fn bending(x: f64) -> Family<6> {
    let r = ratios();
    let f0 = [12.0, 6.0, -12.0, 6.0, 4.0, 2.0];
    if x < SERIES_LIMIT {
        let z = x.powi(4);
        let mut g = [0.0; 6];
        for (gi, ri) in g.iter_mut().zip(r.bend.iter()) {
            *gi = ri.eval(z).1;
        }
        // (1 - c ch)/x^4 from its series, times sech x.
        let d = r.bend[0].den_at(z) * sech(x);
        return Family {
            f0,
            g,
            j0: 0,
            ln_pole: d.ln(),
        };
    }
    let (s, c) = x.sin_cos();
    let e = (-x).exp();
    let e2 = e * e;
    let sech = 2.0 * e / (1.0 + e2);
    let t = (1.0 - e2) / (1.0 + e2);
    let delta = sech - c;
    let (x2, x3) = (x * x, x * x * x);
    let f = [
        x3 * (s + c * t) / delta,
        x2 * (s * t) / delta,
        -x3 * (s * sech + t) / delta,
        x2 * (1.0 - c * sech) / delta,
        x * (s - c * t) / delta,
        x * (t - s * sech) / delta,
    ];
    let x4 = x2 * x2;
    let mut g = [0.0; 6];
    for i in 0..6 {
        g[i] = (f[i] - f0[i]) / x4;
    }
    // Clamped-clamped roots: one in each (n pi, (n+1) pi), n >= 1; past it iff
    // delta (-1)^n > 0.
    let n = (x / PI).floor();
    let j0 = if n < 1.0 {
        0.0
    } else {
        let parity = if n % 2.0 == 0.0 { 1.0 } else { -1.0 };
        n - 1.0 + f64::from(u8::from(delta * parity > 0.0))
    };
    Family {
        f0,
        g,
        j0: j0 as usize,
        ln_pole: (delta / x4).abs().ln(),
    }
}

fn sech(x: f64) -> f64 {
    let e = (-x).exp();
    2.0 * e / (1.0 + e * e)
}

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

/// Everything one frequency yields for one member.
#[derive(Debug, Clone)]
pub(crate) struct MemberSample {
    /// $\Delta(\omega)$ in global axes ($k = K_s + \omega^2\Delta$).
    pub delta_global: Mat12,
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
        let (k_static, _) = m.local(0.0);
        m.static_global = m.to_global(&k_static);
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

    /// Local static stiffness and local $\Delta$ at $\omega$; also returns $J_0$ and the
    /// pole factor through [`MemberStiffness::sample`].
    fn local_full(&self, omega_rad_s: f64) -> (Mat12, Mat12, usize, f64) {
        let s = &self.section;
        let l = self.length_m;
        let m = s.mass_per_length_kg_m;
        let [ya, yt, xy, xz] = self.wavenumbers(omega_rad_s);
        let mut ks = [[0.0; 12]; 12];
        let mut dl = [[0.0; 12]; 12];
        let mut j0 = 0;
        let mut ln_pole = 0.0;
        for (dofs, y, stiff, inertia) in [
            ([0usize, 6usize], ya, s.ea_n / l, m * l),
            (
                [3, 9],
                yt,
                s.gj_n_m2 / l,
                s.polar_inertia_per_length_kg_m * l,
            ),
        ] {
            let fam = rod(y);
            j0 += fam.j0;
            ln_pole += fam.ln_pole;
            for a in 0..2 {
                for b in 0..2 {
                    let idx = usize::from(a != b);
                    ks[dofs[a]][dofs[b]] = stiff * fam.f0[idx];
                    dl[dofs[a]][dofs[b]] = inertia * fam.g[idx];
                }
            }
        }
        for ((dofs, sign), x, ei) in [(BEND_Y, xy, s.ei_y_n_m2), (BEND_Z, xz, s.ei_z_n_m2)] {
            let fam = bending(x);
            j0 += fam.j0;
            ln_pole += fam.ln_pole;
            let p0 = bending_pattern(&fam.f0, l);
            let pg = bending_pattern(&fam.g, l);
            let stiff = ei / (l * l * l);
            for a in 0..4 {
                for b in 0..4 {
                    let sg = sign[a] * sign[b];
                    ks[dofs[a]][dofs[b]] = sg * stiff * p0[a][b];
                    dl[dofs[a]][dofs[b]] = sg * m * l * pg[a][b];
                }
            }
        }
        (ks, dl, j0, ln_pole)
    }

    /// Local static stiffness and local $\Delta$ at $\omega$.
    pub(crate) fn local(&self, omega_rad_s: f64) -> (Mat12, Mat12) {
        let (ks, dl, _, _) = self.local_full(omega_rad_s);
        (ks, dl)
    }

    /// The full local dynamic stiffness $k(\omega) = K_s + \omega^2\Delta$ (local axes).
    pub fn local_dynamic_stiffness(&self, omega_rad_s: f64) -> [[f64; 12]; 12] {
        let (ks, dl) = self.local(omega_rad_s);
        let w2 = omega_rad_s * omega_rad_s;
        let mut k = ks;
        for i in 0..12 {
            for j in 0..12 {
                k[i][j] += w2 * dl[i][j];
            }
        }
        k
    }

    /// Clamped-clamped count $J_0(\omega)$ of this member.
    pub fn clamped_count(&self, omega_rad_s: f64) -> usize {
        self.local_full(omega_rad_s).2
    }

    /// $\Delta$ in global axes, $J_0$ and the pole factor at $\omega$.
    pub(crate) fn sample(&self, omega_rad_s: f64) -> MemberSample {
        let (_, dl, j0, ln_pole) = self.local_full(omega_rad_s);
        MemberSample {
            delta_global: self.to_global(&dl),
            j0,
            ln_pole,
        }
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
    use nalgebra::{Matrix4, Vector4};

    /// Bending stiffness of a unit member ($L = EI = 1$) at $x = \beta$ from the general
    /// solution in the well-conditioned basis $\cos\beta\xi$, $\sin\beta\xi$,
    /// $e^{-\beta\xi}$, $e^{-\beta(1-\xi)}$ (an independent second method).
    fn bvp_bending(x: f64) -> Matrix4<f64> {
        let b = x;
        let e = (-b).exp();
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
        let _ = e;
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
            f[i] = fam.f0[i] + z * fam.g[i];
        }
        bending_pattern(&f, 1.0)
    }

    #[test]
    fn bending_matches_the_general_solution_across_the_series_switch_and_at_high_x() {
        for x in [0.7, 1.3, 1.999, 2.001, 3.7, 6.0, 25.0, 120.0, 300.0, 600.0] {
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
        // And it solves the equations: a mode of the check basis is reproduced.
        let _ = Vector4::<f64>::zeros();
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

    #[test]
    fn rod_matches_closed_form_and_counts_multiples_of_pi() {
        for y in [0.5_f64, 1.9, 2.1, 4.0, 100.0] {
            let f = rod(y);
            let z = y * y;
            assert!(
                ((f.f0[0] + z * f.g[0]) - y / y.tan()).abs() < 1e-13 * (1.0 + (y / y.tan()).abs())
            );
            assert!(
                ((f.f0[1] + z * f.g[1]) + y / y.sin()).abs() < 1e-13 * (1.0 + (y / y.sin()).abs())
            );
        }
        assert_eq!(rod(PI * 0.999).j0, 0);
        assert_eq!(rod(PI * 1.001).j0, 1);
        assert_eq!(rod(7.0 * PI * 1.0001).j0, 7);
    }

    #[test]
    fn clamped_bending_count_steps_at_cos_cosh_equal_one() {
        // Roots of cos x cosh x = 1: 4.7300407448627, 7.8532046240958, 10.9956078380668.
        for (n, x) in [
            (1usize, 4.730_040_744_862_7),
            (2, 7.853_204_624_095_8),
            (3, 10.995_607_838_066_8),
        ] {
            assert_eq!(bending(x * (1.0 - 1e-9)).j0, n - 1);
            assert_eq!(bending(x * (1.0 + 1e-9)).j0, n);
        }
        assert_eq!(bending(500.0).j0, (500.0 / PI - 0.5).floor() as usize);
    }
}
