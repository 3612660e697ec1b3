//! The null vector of a boundary matrix: SVD, separation check, recomputation of the
//! subdominant part, and the phase that makes the bending coefficients real.

use num_complex::Complex64;

use crate::PdeError;

/// The unit phase that makes the bending coefficients of a null vector real (then the
/// torsion coefficient is imaginary and $g = i a_t$ real); for a pure-torsion mode, the one
/// that makes $g$ real.
fn real_phase(bending: &[Complex64], torsion: Complex64) -> Complex64 {
    let big = bending
        .iter()
        .copied()
        .fold(Complex64::new(0.0, 0.0), |a, z| {
            if z.norm() > a.norm() {
                z
            } else {
                a
            }
        });
    if big.norm() > 1e-12 * torsion.norm() {
        big.conj() / big.norm()
    } else {
        let t = Complex64::new(0.0, 1.0) * torsion;
        t.conj() / t.norm()
    }
}

/// The null vector of a boundary matrix whose last (torsion) column was multiplied by
/// `col_scale`: smallest right singular vector, checked to be well separated (ratio to the
/// next singular value below $10^{-5}$), its subdominant part recomputed
/// ([`refine_subdominant`]), unscaled, and turned to real bending coefficients
/// ([`real_phase`]).
pub(super) fn scaled_null_vector(
    a: nalgebra::DMatrix<Complex64>,
    col_scale: f64,
    noise: &[f64],
    omega_rad_s: f64,
) -> Result<Vec<Complex64>, PdeError> {
    let n = a.ncols();
    let t = n - 1;
    // An overflowed entry (a spin near f64::MAX) would reach the SVD as NaN and panic there.
    if a.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
        return Err(PdeError::NotAnEigenvalue {
            omega_rad_s,
            ratio: f64::NAN,
        });
    }
    let svd =
        a.clone()
            .try_svd(false, true, f64::EPSILON, 10_000)
            .ok_or(PdeError::NotAnEigenvalue {
                omega_rad_s,
                ratio: f64::NAN,
            })?;
    let sv = &svd.singular_values;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&p, &q| sv[p].total_cmp(&sv[q]));
    let ratio = sv[order[0]] / sv[order[1]];
    if ratio.is_nan() || ratio >= 1e-5 {
        return Err(PdeError::NotAnEigenvalue { omega_rad_s, ratio });
    }
    let vt = svd.v_t.expect("requested");
    let mut v: Vec<Complex64> = vt.row(order[0]).iter().map(|z| z.conj()).collect();
    refine_subdominant(&a, &mut v, t, noise);
    v[t] *= col_scale;
    let phase = real_phase(&v[..t], v[t]);
    Ok(v.into_iter().map(|z| z * phase).collect())
}

/// Recomputes the subdominant part of a null vector from the dominant one.
///
/// The SVD null vector is accurate to $\epsilon\|v\|$ in every component, so a part that is
/// many orders smaller than the other (the torsion of a bending mode at low spin, where the
/// coupling is $\propto I_S\Omega$; the bending of a tip-constrained torsion mode at huge
/// spin, $\propto 1/I_S\Omega$) has no correct digits. The torsion unknown is last (index
/// `t`); rows with a zero torsion entry are bending-only conditions, and of the two coupled
/// rows (tip moment and tip torque) the better determined one is used: `noise[r]` is the
/// rounding uncertainty of the torsion entry of row `r` (its trigonometric factor evaluated
/// at a rounded frequency). If bending dominates, the torsion coefficient follows from the
/// coupled row with the smallest error bound; otherwise the bending coefficients follow
/// from the bending-only rows and the coupled row whose torsion entry is the least
/// uncertain relative to its size, a square system with the torsion as forcing.
fn refine_subdominant<M>(a: &M, v: &mut [Complex64], t: usize, noise: &[f64])
where
    M: std::ops::Index<(usize, usize), Output = Complex64>,
{
    let rows = noise.len();
    let coupled: Vec<usize> = (0..rows).filter(|&r| a[(r, t)].norm() > 0.0).collect();
    let bending = v[..t].iter().map(|z| z.norm()).fold(0.0, f64::max);
    if bending >= v[t].norm() {
        let bound = |r: usize| {
            let terms: f64 = (0..t).map(|k| (a[(r, k)] * v[k]).norm()).sum();
            f64::EPSILON * terms / (a[(r, t)].norm() - noise[r]).max(f64::MIN_POSITIVE)
        };
        let Some(&r) = coupled
            .iter()
            .min_by(|&&p, &&q| bound(p).total_cmp(&bound(q)))
        else {
            return;
        };
        let mut sum = Complex64::new(0.0, 0.0);
        for (k, vk) in v[..t].iter().enumerate() {
            sum += a[(r, k)] * vk;
        }
        v[t] = -sum / a[(r, t)];
    } else {
        let rel = |r: usize| noise[r] / a[(r, t)].norm();
        let Some(&chosen) = coupled.iter().min_by(|&&p, &&q| rel(p).total_cmp(&rel(q))) else {
            return;
        };
        let use_rows: Vec<usize> = (0..rows)
            .filter(|&r| r == chosen || !coupled.contains(&r))
            .collect();
        if use_rows.len() != t {
            return;
        }
        let mut m = nalgebra::DMatrix::<Complex64>::zeros(t, t);
        let mut rhs = nalgebra::DVector::<Complex64>::zeros(t);
        for (i, &r) in use_rows.iter().enumerate() {
            for c in 0..t {
                m[(i, c)] = a[(r, c)];
            }
            rhs[i] = -a[(r, t)] * v[t];
        }
        if let Some(sol) = m.lu().solve(&rhs) {
            v[..t].copy_from_slice(sol.as_slice());
        }
    }
}
