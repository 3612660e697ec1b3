//! The complex modes of [`BandedGyroscopicModel`] by inverse iteration on the deflated,
//! banded $H(\omega)$ (see the parent module's docs).

use gyrobeam_numerics::ellipse_sense;
use gyrobeam_pde::Whirl;
use num_complex::Complex64;

use super::BandedGyroscopicModel;
use crate::FeError;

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
    /// Whirl: forward iff $f'(L)g(L) > 0$, the closed form's test
    /// (`gyrobeam_numerics::ellipse_sense` on the tip amplitudes).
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
        // The tip moves by (psi(L), -u_1'(L)) = Re((-i g, -f') e^{iwt}) in (b_2, b_3).
        let tip = nodes - 1;
        let whirl = Whirl::from(ellipse_sense(
            Complex64::new(0.0, -g[tip]),
            Complex64::new(-fp[tip], 0.0),
        ));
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
}
